"""Kwakernaak's frequency-minimax design, §3.2 of [Thesis]_, eqs. (3.16)–(3.34).

For a SISO plant P = Ψ/Φ and weights V = α₁/β₁, W = α₂/β₂ (3.21), the
compensator G = ρ/σ minimising ``sup_ω |VS|² + |WT|²`` (3.19) is, under
assumptions a)–d) and Theorem 3.2, the unique *stabilising* equalizer
``Z(jω) = |VS|² + |WT|² = λ²`` (3.20) of order n − 1.

Two solvers of the equalizer equation are provided:

* :func:`minimax_direct` — the direct method (3.22)–(3.23): unknowns are the
  coefficients of θ (monic) and ξ and λ;
* :func:`minimax_parametrized` — the search of §3.2.3: χ_cl is parametrised as
  a stable polynomial (Remark 2, χ = (s + r²) Π[(s + g_i²)² + h_i²], or every
  stable polynomial as (s + r²) Π(s² + u_i² s + v_i²)); σ, ρ follow from the
  Diophantine equation (3.29) via S(Φ, Ψ)⁻¹ (3.34); unknowns r, g, h and λ.

Both solve the same equations, written as Z(jω_k)/λ² − 1 = 0 at deg χ + 1
frequencies ω_k: since ``|VS|² + |WT|² − λ²`` has a numerator that is a polynomial
of degree deg χ in ω², vanishing at deg χ + 1 distinct points is the
polynomial identity (3.23)/(3.28).  Every result carries a certificate
(:class:`MinimaxResult`): λ, the closed-loop polynomial and its roots, the
maximum deviation ``|Z(jω)/λ² − 1|`` on a dense logarithmic grid and the relative
coefficient residual of the identity (3.28).

References
----------
.. [Thesis] ``shared/seeds/000_42def49a44f32580.txt``, §3.2.
"""
from __future__ import annotations

import functools
from dataclasses import dataclass, field
from typing import NamedTuple

import numpy as np

from .errors import AssumptionError, FlexsymError
from .polynomials import _adjoint_of as _adj
from .polynomials import _stripped
from .polynomials import (
    AXIS_TOL,
    adjoint,
    as_poly,
    cancel_common_roots,
    polyadd,
    polymul,
    solve_diophantine,
    spectral_factor,
    split_by_axis,
    sylvester,
    sylvester_report,
)

__all__ = [
    "Weights",
    "stable_params_from_poly",
    "check_assumptions",
    "flexible_weights",
    "double_integrator_weights",
    "lambda0",
    "MinimaxResult",
    "equalizer_certificate",
    "equalizer_cost",
    "DirectStructure",
    "direct_structure",
    "minimax_parametrized",
    "minimax_direct",
    "minimax_design",
    "minimax_track",
    "stable_poly",
    "MixedStructure",
    "mixed_sensitivity_structure",
    "MixedBounds",
    "mixed_sensitivity_bounds",
    "mixed_sensitivity",
]

_ON = ("T", "KS")
_EQ_DEV_TOL = 1e-6
"""Certificate: an equalizer has max |Z(jω)/λ² − 1| ≤ this on the dense grid."""
_EQ_RES_TOL = 1e-9
"""Certificate: relative coefficient residual of the polynomial identity (3.28) ≤ this."""


@dataclass(frozen=True)
class Weights:
    """V = α₁/β₁ and W = α₂/β₂ of (3.21) (descending coefficient arrays)."""

    alpha1: np.ndarray
    beta1: np.ndarray
    alpha2: np.ndarray
    beta2: np.ndarray
    label: str = ""

    def __post_init__(self) -> None:
        for k in ("alpha1", "beta1", "alpha2", "beta2"):
            object.__setattr__(self, k, as_poly(getattr(self, k)))

    def V(self, s):
        """V(s) evaluated at complex points."""
        return np.polyval(self.alpha1, s) / np.polyval(self.beta1, s)

    def W(self, s):
        """W(s) evaluated at complex points."""
        return np.polyval(self.alpha2, s) / np.polyval(self.beta2, s)


def _roots(p) -> np.ndarray:
    p = as_poly(p)
    return np.roots(p) if p.size > 1 else np.zeros(0, complex)


def _share_root(p, q, tol=1e-6) -> bool:
    rp, rq = _roots(p), _roots(q)
    return bool(rp.size and rq.size and
                np.min(np.abs(rp[:, None] - rq[None, :]) / np.maximum(1, np.abs(rp[:, None]))) <= tol)


def _divides(d, p, tol=1e-6) -> bool:
    """Every root of d (with multiplicity) is a root of p."""
    rp = list(_roots(p))
    for r in _roots(d):
        j = next((k for k, q in enumerate(rp) if abs(q - r) <= tol * max(1.0, abs(r))), None)
        if j is None:
            return False
        rp.pop(j)
    return True


def _normalise_plant(num, den) -> tuple[np.ndarray, np.ndarray]:
    Psi, Phi = as_poly(num), as_poly(den)
    if Phi.size < 2:
        raise ValueError("plant denominator Φ must have degree ≥ 1")
    if Psi.size >= Phi.size:
        raise ValueError("plant must be strictly proper (deg Ψ < deg Φ)")
    if not np.any(Psi):
        raise ValueError("plant numerator Ψ is zero")
    lead = Phi[0]
    return Psi / lead, Phi / lead


def check_assumptions(num, den, weights: Weights, tol: float = 1e-6) -> dict[str, str]:
    """Check assumptions a)–d) of §3.2.1 of [Thesis]_.

    Read as: a) a₁ ≤ b₁, a₂ = b₂ + e (e = n − m); b) α₁, α₂, β₁, β₂ have their
    roots in the closed LHP, β₁, β₂ have no common root, (α₁, β₁) and (α₂, β₂)
    coprime; c) γ = α₁α₁*β₂β₂* + α₂α₂*β₁β₁* has no imaginary-axis root;
    d) β₁ = β₁'Φ₀, β₂ = β₂'Ψ₀ (3.21) and the roots of β₁, β₂ are roots of
    Φ₀Φ₋, Ψ₀Ψ₋ (the printed "Φ₀Φ₁" is read as Φ₀Φ₋).

    Parameters
    ----------
    num, den : array_like
        Plant numerator Ψ and denominator Φ (descending powers), deg Ψ < deg Φ = n.
    weights : Weights
        V, W of (3.21).
    tol : float
        Relative tolerance of the root tests (common roots, axis, half-plane).

    Returns
    -------
    dict
        Assumption (``"a"`` … ``"d"``) → evidence, when all hold; the first that
        fails raises :class:`~flexsym.errors.AssumptionError`.

    Examples
    --------
    Example 3.2 (P = 1/s²) satisfies them; a weight V whose denominator lacks the
    plant's double pole at 0 violates d):

    >>> w = double_integrator_weights(1.0, 0.5)
    >>> sorted(check_assumptions([1], [1, 0, 0], w))
    ['a', 'b', 'c', 'd']
    >>> check_assumptions([1], [1, 0, 0], Weights(w.alpha1, [1, 1, 0], w.alpha2, w.beta2))
    Traceback (most recent call last):
        ...
    flexsym.errors.AssumptionError: assumption d) violated: beta1 must contain the imaginary-axis factor Phi0 of the plant denominator (3.21)
    """
    Psi, Phi = _normalise_plant(num, den)
    w = weights
    n, m = Phi.size - 1, Psi.size - 1
    e = n - m
    a1, b1, a2, b2 = (p.size - 1 for p in (w.alpha1, w.beta1, w.alpha2, w.beta2))
    out = {}
    if not (a1 <= b1 and a2 == b2 + e):
        raise AssumptionError(f"assumption a) violated: need a1 ≤ b1 and a2 = b2 + e, got "
                              f"a1={a1}, b1={b1}, a2={a2}, b2={b2}, e={e}")
    out["a"] = f"a1={a1} ≤ b1={b1}, a2={a2} = b2+e={b2}+{e}"
    for name, p in (("alpha1", w.alpha1), ("alpha2", w.alpha2), ("beta1", w.beta1), ("beta2", w.beta2)):
        r = _roots(p)
        if r.size and np.max(r.real) > tol * max(1.0, np.max(np.abs(r))):
            raise AssumptionError(f"assumption b) violated: {name} has a root in the open RHP "
                                  f"({r[np.argmax(r.real)]:.4g})")
    for (x, y, txt) in ((w.beta1, w.beta2, "beta1 and beta2 have a common root"),
                        (w.alpha1, w.beta1, "alpha1 and beta1 have a common root"),
                        (w.alpha2, w.beta2, "alpha2 and beta2 have a common root")):
        if _share_root(x, y, tol):
            raise AssumptionError(f"assumption b) violated: {txt}")
    out["b"] = "weights' roots in the closed LHP; beta1, beta2 coprime; alpha_i, beta_i coprime"
    gam = _gamma(w)
    rg = _roots(gam)
    # γ(jω) = |α₁β₂|² + |α₂β₁|² ≥ 0 vanishes only at a common imaginary-axis root of α₁β₂ and α₂β₁
    p1, p2 = polymul(w.alpha1, w.beta2), polymul(w.alpha2, w.beta1)
    ax1 = [r for r in _roots(p1) if abs(r.real) <= tol * max(1.0, abs(r))]
    ax2 = [r for r in _roots(p2) if abs(r.real) <= tol * max(1.0, abs(r))]
    if any(abs(a - b) <= tol * max(1.0, abs(a)) for a in ax1 for b in ax2):
        raise AssumptionError("assumption c) violated: gamma has a root on the imaginary axis")
    out["c"] = f"min |Re| of gamma's roots = {np.min(np.abs(rg.real)) if rg.size else np.inf:.3g}"
    sPhi, sPsi = split_by_axis(Phi), split_by_axis(Psi)
    if not _divides(sPhi.zero, w.beta1, tol):
        raise AssumptionError("assumption d) violated: beta1 must contain the imaginary-axis "
                              "factor Phi0 of the plant denominator (3.21)")
    if not _divides(sPsi.zero, w.beta2, tol):
        raise AssumptionError("assumption d) violated: beta2 must contain the imaginary-axis "
                              "factor Psi0 of the plant numerator (3.21)")
    if not _divides(w.beta1 / w.beta1[0], polymul(sPhi.zero, sPhi.minus), tol):
        raise AssumptionError("assumption d) violated: the roots of beta1 must be roots of Phi0 Phi-")
    if not _divides(w.beta2 / w.beta2[0], polymul(sPsi.zero, sPsi.minus), tol):
        raise AssumptionError("assumption d) violated: the roots of beta2 must be roots of Psi0 Psi-")
    out["d"] = "Phi0 | beta1 | Phi0 Phi-, Psi0 | beta2 | Psi0 Psi-"
    return out


def _gamma(w: Weights) -> np.ndarray:
    return polyadd(polymul(w.alpha1, adjoint(w.alpha1), w.beta2, adjoint(w.beta2)),
                   polymul(w.alpha2, adjoint(w.alpha2), w.beta1, adjoint(w.beta1)))


def flexible_weights(num, den, tau1: float, tau2: float, *, reading: str = "power") -> Weights:
    """Weights (3.26) of [Thesis]_ for a plant with imaginary-axis poles and zeros.

    V = (1 + τ₁s)/(τ₁²Φ) and, with ``reading="power"``, W = (τ₂s)^{m+2}/Ψ;
    with ``reading="printed"``, W = τ₂ s^{m+2}/Ψ as printed in (3.26).  The
    "power" reading is the one that reproduces Table 3.2 (see the claims).

    Parameters
    ----------
    num, den : array_like
        Plant numerator Ψ (degree m) and denominator Φ, descending powers.
    tau1, tau2 : float
        The weights' time constants (> 0).
    reading : {"power", "printed"}
        How the exponent of (3.26) is read.

    Returns
    -------
    Weights

    Examples
    --------
    Example 3.3's reduced plant P₄ = 0.0121(s² + 6.67)/(s²(s² + 17.24)), m = 2; the
    weights evaluated at s = j against the formulas:

    >>> num, den = [0.0121, 0, 0.0121 * 6.67], [1, 0, 17.24, 0, 0]
    >>> w = flexible_weights(num, den, 1.5, 0.08)
    >>> s = 1j
    >>> bool(np.isclose(w.V(s), (1 + 1.5 * s) / (1.5**2 * np.polyval(den, s))))
    True
    >>> bool(np.isclose(w.W(s), (0.08 * s) ** 4 / np.polyval(num, s)))
    True
    """
    if reading not in ("power", "printed"):
        raise ValueError("reading must be 'power' or 'printed'")
    if not (tau1 > 0 and tau2 > 0):
        raise ValueError("tau1 and tau2 must be positive")
    Psi, Phi = _normalise_plant(num, den)
    m = Psi.size - 1
    a2 = np.zeros(m + 3)
    a2[0] = tau2 ** (m + 2) if reading == "power" else tau2
    return Weights(np.array([tau1, 1.0]), tau1**2 * Phi, a2, Psi,
                   label=f"(3.26) {reading}: tau1={tau1:g}, tau2={tau2:g}")


def double_integrator_weights(tau1: float, tau2: float) -> Weights:
    """Weights of Example 3.2 of [Thesis]_: VV* = (1 + (τ₁s)⁴)/(τ₁s)⁴, W = (τ₂s)².

    V = q/(τ₁s)² with q the Hurwitz spectral factor of 1 + (τ₁s)⁴
    (q = τ₁²s² + √2τ₁s + 1).

    Parameters
    ----------
    tau1, tau2 : float
        Time constants (> 0).

    Returns
    -------
    Weights

    Examples
    --------
    On the axis ``|V(jω)|² = (1 + (τ₁ω)⁴)/(τ₁ω)⁴`` and ``|W(jω)| = (τ₂ω)²``:

    >>> w = double_integrator_weights(2.0, 0.5)
    >>> om = np.array([0.1, 1.0, 7.0])
    >>> bool(np.allclose(np.abs(w.V(1j * om))**2, (1 + (2 * om)**4) / (2 * om)**4))
    True
    >>> bool(np.allclose(np.abs(w.W(1j * om)), (0.5 * om)**2))
    True
    """
    if not (tau1 > 0 and tau2 > 0):
        raise ValueError("tau1 and tau2 must be positive")
    q, _ = spectral_factor([tau1**4, 0.0, 0.0, 0.0, 1.0])
    return Weights(q, [tau1**2, 0.0, 0.0], [tau2**2, 0.0, 0.0], [1.0],
                   label=f"Example 3.2: tau1={tau1:g}, tau2={tau2:g}")


def lambda0(weights: Weights) -> float:
    """λ₀ of (3.24) of [Thesis]_: the largest λ at which π_λπ_λ* = γ − η/λ² loses
    degree or acquires an imaginary-axis root.

    On s = jω, γ(jω) = ``|α₁β₂|² + |α₂β₁|²`` > 0 and η(jω) = ``|α₁α₂|²`` ≥ 0, so
    λ₀² = sup_{0 ≤ ω ≤ ∞} η(jω)/γ(jω) (the value at ω = ∞ is the degree-loss
    case).  The supremum is located exactly among the real non-negative
    roots in u = ω² of η'γ − ηγ'.

    Parameters
    ----------
    weights : Weights
        V = α₁/β₁ and W = α₂/β₂.

    Returns
    -------
    float

    Examples
    --------
    Against the supremum of η/γ sampled on a dense grid:

    >>> w = double_integrator_weights(1.0, 0.5)
    >>> s = 1j * np.logspace(-3, 3, 20001)
    >>> eta = np.abs(np.polyval(w.alpha1, s) * np.polyval(w.alpha2, s))**2
    >>> gam = (np.abs(np.polyval(w.alpha1, s) * np.polyval(w.beta2, s))**2
    ...        + np.abs(np.polyval(w.alpha2, s) * np.polyval(w.beta1, s))**2)
    >>> l0 = lambda0(w)
    >>> bool(np.isclose(l0, np.sqrt(np.max(eta / gam)), rtol=1e-6)), bool(l0**2 >= np.max(eta / gam))
    (True, True)
    """
    w = weights
    val, _ = _pointwise_sup(w.alpha1, w.alpha2, w.beta2, w.beta1)
    return float(np.sqrt(val))


def _pointwise_sup(A, B, C, D) -> tuple[float, float]:
    """sup_{ω ≥ 0} f(jω), f = |AB|²/(|AC|² + |BD|²) = 1/(|C/B|² + |D/A|²), and its argument.

    With A = α₁, B = α₂, C = β₂, D = β₁, f = η/γ of (3.24) of [Thesis]_.  The
    candidates are ω = 0, ω = ∞ (from the degrees and leading coefficients), the
    real positive roots in u = ω² of η'γ − ηγ' (expanded polynomials, used only to
    *locate* the critical points) and the imaginary-axis roots of C and D (where f
    takes the limit |A/D|² or |B/C|²: a maximum there is a kink that the critical
    points miss).  f is *evaluated* in the factored form at each candidate:
    evaluating the expanded η/γ near a near-double root of γ loses up to
    ~ε·‖γ‖/|γ(jω)| (1.8e-8 relative in λ₀ on a lightly damped plant zero).
    """
    A, B, C, D = (as_poly(x) for x in (A, B, C, D))
    eta = polymul(A, adjoint(A), B, adjoint(B))
    gam = polyadd(polymul(A, adjoint(A), C, adjoint(C)), polymul(B, adjoint(B), D, adjoint(D)))
    eu, gu = _even_to_u(eta), _even_to_u(gam)
    crit = polyadd(np.polymul(np.polyder(eu), gu), -np.polymul(eu, np.polyder(gu))) \
        if eu.size > 1 or gu.size > 1 else np.zeros(1)
    cand = [0.0]
    if crit.size > 1 and np.any(crit):
        r = np.roots(as_poly(crit))
        cand += [float(x.real) for x in r if abs(x.imag) <= 1e-9 * max(1, abs(x)) and x.real > 0]
    for q in (C, D):
        cand += [float(abs(x.imag)) ** 2 for x in _roots(q)
                 if abs(x.real) <= AXIS_TOL * max(1.0, abs(x)) and abs(x.imag) > 0]

    def f(u):
        s = 1j * np.sqrt(u)
        a, b, c, d = (abs(np.polyval(x, s)) for x in (A, B, C, D))
        if a == 0 or b == 0:
            return 0.0
        with np.errstate(divide="ignore"):
            return float(1.0 / ((c / b) ** 2 + (d / a) ** 2))

    vals = [f(u) for u in cand]
    inf_val = (eu[0] / gu[0]) if eu.size == gu.size else (np.inf if eu.size > gu.size else 0.0)
    k = int(np.argmax(vals))
    if inf_val > vals[k]:
        return float(inf_val), np.inf
    return vals[k], float(np.sqrt(cand[k]))


def _even_to_u(p) -> np.ndarray:
    """p(jω) for an even p as a polynomial in u = ω² (descending)."""
    a = as_poly(p)
    deg = a.size - 1
    if deg % 2:
        raise ValueError("expected an even polynomial")
    co = a[::2]  # coefficients of s^{deg}, s^{deg-2}, ...
    k = np.arange(deg // 2, -1, -1)
    return as_poly(co * (-1.0) ** k)


def stable_poly(params, n_real: int, form: str = "remark2") -> np.ndarray:
    """Monic Hurwitz polynomial from free real parameters (Remark 2 of §3.2.3 of [Thesis]_).

    ``form="remark2"``: Π_{i≤n_real}(s + r_i²) Π_j[(s + g_j²)² + h_j²]
    (parameters r…, g…, h…); ``form="quadratic"``: Π(s + r_i²) Π(s² + u_j²s + v_j²)
    (every Hurwitz polynomial with n_real odd-count real roots; parameters r…, u…, v…).

    Parameters
    ----------
    params : array_like
        n_real real-root parameters, then the pairs' first parameters, then the
        pairs' second parameters.
    n_real : int
        Number of real roots.
    form : {"remark2", "quadratic"}
        The parametrisation.

    Returns
    -------
    numpy.ndarray
        The monic coefficients, degree n_real + 2·pairs; Hurwitz for any real
        parameters (a zero parameter puts a root on the axis).

    Examples
    --------
    r = 1, g = 0.5, h = 2: roots −r² = −1 and −g² ± jh = −0.25 ± 2j:

    >>> p = stable_poly([1.0, 0.5, 2.0], 1)
    >>> p
    array([1.    , 1.5   , 4.5625, 4.0625])
    >>> bool(np.allclose(np.polyval(p, [-1, -0.25 + 2j, -0.25 - 2j]), 0))
    True
    """
    p = np.asarray(params, float)
    npairs = (p.size - n_real) // 2
    if n_real + 2 * npairs != p.size:
        raise ValueError("stable_poly: need n_real + 2·pairs parameters")
    r, g, h = p[:n_real], p[n_real:n_real + npairs], p[n_real + npairs:]
    out = np.ones(1)  # every factor is monic: np.convolve is np.polymul here, bit for bit
    for ri in r:
        out = np.convolve(out, [1.0, ri * ri])
    for gi, hi in zip(g, h):
        if form == "remark2":
            out = np.convolve(out, [1.0, 2 * gi * gi, gi**4 + hi * hi])
        elif form == "quadratic":
            out = np.convolve(out, [1.0, gi * gi, hi * hi])
        else:
            raise ValueError("form must be 'remark2' or 'quadratic'")
    return out


def stable_params_from_poly(chi, form: str = "remark2") -> tuple[np.ndarray, int]:
    """Parameters ``(params, n_real)`` with ``stable_poly(params, n_real, form) == chi``.

    The inverse of :func:`stable_poly`, used to start a search from a known
    Hurwitz χ.  ``form="remark2"`` maps each real root to one parameter and
    each complex pair to (g, h); ``form="quadratic"`` keeps one real root
    (odd degree) and pairs the others into real quadratics.

    Parameters
    ----------
    chi : array_like
        A Hurwitz polynomial (``ValueError`` if it has a root with Re ≥ 0).
    form : {"remark2", "quadratic"}
        The parametrisation.

    Returns
    -------
    params : numpy.ndarray
        The parameters.
    n_real : int
        The number of real-root parameters.

    Examples
    --------
    The round trip gives back the polynomial:

    >>> chi = np.poly([-1, -2, -3 + 1j, -3 - 1j, -0.5])
    >>> for form in ("remark2", "quadratic"):
    ...     x, nr = stable_params_from_poly(chi, form)
    ...     print(form, nr, bool(np.allclose(stable_poly(x, nr, form), chi)))
    remark2 3 True
    quadratic 1 True
    """
    r = np.roots(chi)
    if np.any(r.real >= 0):
        raise ValueError("polynomial is not Hurwitz")
    real = np.sort(r[np.abs(r.imag) < 1e-12].real)
    cplx = r[r.imag >= 1e-12]
    if form == "remark2":
        rr = list(np.sqrt(-real))
        g = list(np.sqrt(-cplx.real)); h = list(cplx.imag)
        return np.array(rr + g + h), len(rr)
    # quadratic form: one real root (odd degree), the other real roots paired
    rr = [np.sqrt(-real[0])] if real.size % 2 else []
    rest = real[1:] if real.size % 2 else real
    u = [np.sqrt(-2 * c.real) for c in cplx] + [np.sqrt(-(a + b)) for a, b in zip(rest[::2], rest[1::2])]
    v = [abs(c) for c in cplx] + [np.sqrt(a * b) for a, b in zip(rest[::2], rest[1::2])]
    return np.array(rr + u + v), len(rr)


@dataclass(frozen=True)
class MinimaxResult:
    """Minimax compensator G = ρ/σ and its certificate (§3.2 of [Thesis]_)."""

    lam: float                   # λ (> 0); Z = λ² is the minimum of (3.19) if stable
    sigma: np.ndarray            # controller denominator (monic)
    rho: np.ndarray              # controller numerator
    chi: np.ndarray              # closed-loop polynomial Φσ + Ψρ (with the plant used)
    closed_loop_poles: np.ndarray
    stable: bool
    max_deviation: float         # max |Z(jω)/λ² − 1| on the dense grid
    identity_residual: float     # relative coefficient residual of (3.28)
    converged: bool              # certificate: max deviation ≤ 1e-6 and identity residual ≤ 1e-9
    method: str
    nfev: int
    x: np.ndarray = field(repr=False)
    lower_bound: float = np.nan  # a lower bound on the optimal λ (:func:`mixed_sensitivity_bounds`)
    starts_tried: int = 0        # starts run by the search (0: a single solve)
    starts_converged: int = 0    # of which reached a certified stable equalizer
    on: str = "T"                # the second weight multiplies T ("T") or C·S ("KS")
    notes: tuple = ()            # remarks: assumptions that fail, the method used instead

    @property
    def convergence_fraction(self) -> float:
        """starts_converged / starts_tried (nan for a single solve)."""
        return self.starts_converged / self.starts_tried if self.starts_tried else float("nan")

    @property
    def controller(self):
        """G = ρ/σ as a python-control TransferFunction."""
        import control

        return control.tf(self.rho, self.sigma)

    @property
    def n_coeffs(self) -> np.ndarray:
        """(n₁, …, n_{n−1}) of (3.31)."""
        return self.sigma[1:]

    @property
    def m_coeffs(self) -> np.ndarray:
        """(m₁, …, m_n) of (3.31)."""
        return self.rho


def _reduced_weights(Psi, Phi, w: Weights, on: str = "T"):
    """N_V/D_V = α₁Φ/β₁ and N_W/D_W = α₂Ψ/β₂ (α₂Φ/β₂ for ``on="KS"``), common roots cancelled."""
    if on not in _ON:
        raise ValueError(f"on must be 'T' or 'KS', got {on!r}")
    NV, DV = cancel_common_roots(polymul(w.alpha1, Phi), w.beta1)
    NW, DW = cancel_common_roots(polymul(w.alpha2, Psi if on == "T" else Phi), w.beta2)
    return NV, DV, NW, DW


def _proper_plant(num, den) -> tuple[np.ndarray, np.ndarray]:
    """Ψ, Φ with Φ monic, for a proper plant (deg Ψ ≤ deg Φ, deg Φ ≥ 1)."""
    Psi, Phi = as_poly(num), as_poly(den)
    if Phi.size < 2:
        raise ValueError("plant denominator Φ must have degree ≥ 1")
    if Psi.size > Phi.size:
        raise ValueError("plant must be proper (deg Ψ ≤ deg Φ)")
    if not np.any(Psi):
        raise ValueError("plant numerator Ψ is zero")
    return Psi / Phi[0], Phi / Phi[0]


def _Z(s, NV, DV, NW, DW, sigma, rho, chi):
    return _Z_at(s, *(np.polyval(p, s) for p in (NV, DV, NW, DW)), sigma, rho, chi)


def _Z_at(s, nv, dv, nw, dw, sigma, rho, chi):
    """:func:`_Z` with the weights' values nv, dv, nw, dw at ``s`` given (a solver's fixed points)."""
    return _Z_at_values(nv, dv, nw, dw, np.polyval(sigma, s), np.polyval(rho, s), np.polyval(chi, s))


def _Z_at_values(nv, dv, nw, dw, sv, rv, c):
    """:func:`_Z_at` from the values of σ, ρ, χ (rows of values: one row per compensator)."""
    return np.abs(nv * sv / (dv * c)) ** 2 + np.abs(nw * rv / (dw * c)) ** 2


def _frequency_band(Psi, Phi, w: Weights) -> tuple[float, float]:
    r = np.concatenate([_roots(p) for p in (Psi, Phi, w.alpha1, w.beta1, w.alpha2, w.beta2, _gamma(w))])
    a = np.abs(r[np.abs(r) > 1e-9])
    if a.size == 0:
        return 0.1, 10.0
    return float(a.min()) / 10.0, float(a.max()) * 10.0


def equalizer_certificate(num, den, weights: Weights, sigma, rho, lam: float,
                          n_grid: int = 4000, *, on: str = "T") -> tuple[float, float]:
    """Max ``|Z(jω)/λ² − 1|`` over a dense log grid and the relative residual of (3.28).

    The grid spans 10⁻³·ω_min … 10³·ω_max (ω from the roots of the data).
    The identity residual is ‖L − λ²R‖∞/(‖L‖∞ + ‖λ²R‖∞) with
    L = D_W D_W* N_V N_V* σσ* + D_V D_V* N_W N_W* ρρ* and R = D_V D_V* D_W D_W* χχ*
    (eq. (3.28) of [Thesis]_).

    Parameters
    ----------
    num, den : array_like
        Plant numerator Ψ and denominator Φ (descending powers), deg Ψ < deg Φ = n.
    weights : Weights
        V, W of (3.21).
    sigma, rho : array_like
        Compensator denominator and numerator (descending powers).
    lam : float
        The equalizer level λ.
    n_grid : int
        Number of grid frequencies.
    on : {"T", "KS"}
        Whether the second weight multiplies T (as in [Thesis]_) or C·S; for "KS",
        N_W/D_W = α₂Φ/β₂.

    Returns
    -------
    max_deviation : float
        ``max |Z(jω)/λ² − 1|`` on the grid.
    identity_residual : float
        The relative coefficient residual of (3.28).

    Examples
    --------
    The optimum of Example 3.2 is certified; the same compensator with a wrong λ
    is not:

    >>> w = double_integrator_weights(1.0, 0.5)
    >>> r = minimax_design([1], [1, 0, 0], w, starts=5)
    >>> dev, res = equalizer_certificate([1], [1, 0, 0], w, r.sigma, r.rho, r.lam)
    >>> dev < 1e-9, res < 1e-12
    (True, True)
    >>> equalizer_certificate([1], [1, 0, 0], w, r.sigma, r.rho, 1.01 * r.lam)[0] > 0.01
    True
    """
    Psi, Phi = _proper_plant(num, den)
    NV, DV, NW, DW = _reduced_weights(Psi, Phi, weights, on)
    sigma, rho = as_poly(sigma), as_poly(rho)
    chi = polyadd(polymul(Phi, sigma), polymul(Psi, rho))
    lo, hi = _frequency_band(Psi, Phi, weights)
    wgrid = np.logspace(np.log10(lo) - 2, np.log10(hi) + 2, n_grid)
    Z = _Z(1j * wgrid, NV, DV, NW, DW, sigma, rho, chi)
    dev = float(np.max(np.abs(Z / lam**2 - 1.0)))
    L = polyadd(polymul(DW, adjoint(DW), NV, adjoint(NV), sigma, adjoint(sigma)),
                polymul(DV, adjoint(DV), NW, adjoint(NW), rho, adjoint(rho)))
    R = lam**2 * polymul(DV, adjoint(DV), DW, adjoint(DW), chi, adjoint(chi))
    diff = polyadd(L, -R)
    res = float(np.max(np.abs(diff)) / (np.max(np.abs(L)) + np.max(np.abs(R))))
    return dev, res


def equalizer_cost(num, den, weights: Weights, sigma, rho, s, *, on: str = "T") -> np.ndarray:
    """``Z(s) = |V S|² + |W T|²`` of the compensator ρ/σ on P = Ψ/Φ, the cost of (3.16)–(3.17).

    Evaluated as ``|N_V σ/(D_V χ)|² + |N_W ρ/(D_W χ)|²``, χ = Φσ + Ψρ, with the
    imaginary-axis roots common to α₁Φ and β₁ (α₂Ψ and β₂) cancelled first, so
    the weights (3.26), which contain Φ's and Ψ's axis factors, cause no 0/0.
    An equalizer has Z(jω) = λ² for every ω.

    Parameters
    ----------
    num, den : array_like
        Plant numerator Ψ and denominator Φ, descending powers of s.
    weights : Weights
    sigma, rho : array_like
        Compensator denominator and numerator, descending.
    s : array_like
        Points of the complex plane (``1j * omega`` on the axis).
    on : {"T", "KS"}
        ``"KS"``: the second weight multiplies C·S, ``Z = |VS|² + |W_u CS|²``.

    Returns
    -------
    numpy.ndarray
        Z at ``s``, real, same shape.

    Examples
    --------
    The optimum of Example 3.2 of [Thesis]_ (P = 1/s², τ₁ = τ₂ = 1) equalizes:

    >>> w = double_integrator_weights(1.0, 1.0)
    >>> r = minimax_design([1.0], [1.0, 0.0, 0.0], w, starts=5, seed=0)
    >>> Z = equalizer_cost([1.0], [1.0, 0.0, 0.0], w, r.sigma, r.rho, 1j * np.logspace(-2, 2, 9))
    >>> bool(np.allclose(Z, r.lam**2, rtol=1e-8))
    True
    """
    Psi, Phi = _proper_plant(num, den)
    NV, DV, NW, DW = _reduced_weights(Psi, Phi, weights, on)
    sigma, rho = as_poly(sigma), as_poly(rho)
    chi = polyadd(polymul(Phi, sigma), polymul(Psi, rho))
    return _Z(np.asarray(s), NV, DV, NW, DW, sigma, rho, chi)


class DirectStructure(NamedTuple):
    """Factors and degrees of the direct method (3.22)–(3.23), from §3.2.1 of [Thesis]_.

    Φ = Φ₋Φ₀Φ₊ and Ψ = Ψ₋Ψ₀Ψ₊ split by the imaginary axis (left, on, right),
    β₁ = β₁'Φ₀, β₂ = β₂'Ψ₀; θ is monic of degree t − 1 and ξ of degree z − 1, with
    t = deg Ψ₊ + deg β₂ + e and z = deg Φ₊ + deg β₁ (e = deg Φ − deg Ψ), so the
    optimal χ_λ₀ has degree x = t + z.
    """

    Phi_minus: np.ndarray
    Phi_plus: np.ndarray
    Psi_minus: np.ndarray
    Psi_plus: np.ndarray
    beta1_plus: np.ndarray
    beta2_plus: np.ndarray
    t: int
    z: int


def direct_structure(num, den, weights: Weights) -> DirectStructure:
    """The factors and the degrees t, z of the direct method (3.22)–(3.23) for a plant and weights.

    Parameters
    ----------
    num, den : array_like
        Plant numerator Ψ and denominator Φ, descending powers of s.
    weights : Weights

    Returns
    -------
    DirectStructure

    Examples
    --------
    Example 3.2 of [Thesis]_, P = 1/s² with (3.26)-type weights of degree 1: the
    direct method has t − 1 + z + 1 = 4 unknowns (θ₂, ξ₁, ξ₂, λ of Table 3.1):

    >>> d = direct_structure([1.0], [1.0, 0.0, 0.0], double_integrator_weights(1.0, 1.0))
    >>> d.t, d.z, (d.t - 1) + d.z + 1
    (2, 2, 4)
    """
    Psi, Phi = _normalise_plant(num, den)
    return DirectStructure(*_direct_structure(Psi, Phi, weights))


def _finish(Psi, Phi, w, sigma, rho, lam, method, sol) -> MinimaxResult:
    chi = polyadd(polymul(Phi, sigma), polymul(Psi, rho))
    poles = np.roots(chi)
    dev, res = equalizer_certificate(Psi, Phi, w, sigma, rho, lam)
    stable = bool(np.all(poles.real < 0))
    # the certificate decides, not the solver's unscaled residual (an exact fit of the
    # "coefficients" equations can leave |residual| ~ 1e-8 on coefficients of size 1e6)
    conv = bool(dev <= _EQ_DEV_TOL and res <= _EQ_RES_TOL)
    return MinimaxResult(abs(lam), sigma, rho, chi, poles, stable, dev, res, conv, method,
                         int(sol.nfev), np.asarray(sol.x))


def _even_coeffs(p, deg):
    """Coefficients of s^deg, s^{deg-2}, …, s^0 of p (zero-padded)."""
    p = np.asarray(p, float)
    p = np.concatenate([np.zeros(max(0, deg + 1 - p.size)), p])[-(deg + 1):]
    return p[::2]


def _conv(*ps) -> np.ndarray:
    """:func:`~flexsym.polynomials.polymul` of stripped, finite factors, bit for bit, without
    its per-factor validation (the residuals below call it ~10⁵ times per design).

    Like ``polymul``, a product whose leading coefficients underflowed to 0 is stripped
    before the next factor: ``np.convolve`` sums in an order that depends on which operand
    is longer, so the length matters for the last bits.
    """
    out = ps[0]
    for p in ps[1:]:
        out = np.convolve(_stripped(out), p)
    return out


def _polymul_by(F):
    """``p ↦ polymul(F, p)`` bit for bit, ``F``'s own step of the product formed once.

    ``polymul`` convolves the running product, stripped, with each validated factor: here
    ``convolve([1.], F)`` once, then per call the finiteness check and the convolution with
    ``p`` stripped (anything but a non-empty 1-D array goes to ``polymul`` itself).
    """
    Fs = _stripped(np.convolve(np.ones(1), as_poly(F)))

    def mul(p):
        a = np.asarray(p, dtype=float)
        if a.ndim != 1 or a.size == 0:
            return polymul(F, p)
        _finite(a)
        return np.convolve(Fs, _stripped(a))

    return mul


def _polyadd2(P, Q) -> np.ndarray:
    """``polyadd(P, Q)`` bit for bit for non-empty 1-D float arrays, without validating each
    summand twice (the same ``np.polyadd`` calls on the same stripped values)."""
    _finite(P, Q)
    return as_poly(np.polyadd(np.polyadd(np.zeros(1), _stripped(P)), _stripped(Q)))


def _finite(*ps) -> None:
    """The ValueError :func:`~flexsym.polynomials.as_poly` raises for a non-finite polynomial."""
    for p in ps:
        if not np.isfinite(p).all():
            raise ValueError("polynomial coefficients must be finite")


def _even_residual(deg: int, plus, minus) -> np.ndarray:
    """``_even_coeffs(polyadd(polyadd(*plus), -minus), deg)`` bit for bit (up to the sign of
    zero): the sum formed in place, padded on the left as ``polyadd`` pads."""
    size = max(p.size for p in (*plus, minus))
    tot = np.zeros(size)
    for p in plus:
        tot[size - p.size:] += p
    tot[size - minus.size:] -= minus
    _finite(tot)
    return _even_coeffs(tot, deg)


def _polyvals(polys, x) -> np.ndarray:
    """``np.array([np.polyval(p, x) for p in polys])`` bit for bit, in one Horner sweep.

    ``x`` is 1-D.  The coefficient arrays are padded on the left with zeros to a common
    length.  Through the padding Horner's step y ← y·x + 0 keeps y = +0 exactly (x finite),
    the state ``np.polyval`` starts from, so from its first coefficient on each row runs
    ``np.polyval``'s operations in its order, and each operation's inner loop runs along the
    points with unit strides as in ``np.polyval`` — which matters: NumPy multiplies complex
    arrays with fused multiply-adds on that path and without them on strided ones, so the
    last bit depends on the layout.  A single point (where the rows would become the inner
    loop) is evaluated row by row.  A Hypothesis test compares every row bit for bit.
    """
    if x.ndim != 1 or x.size < 2:
        return np.array([np.polyval(p, x) for p in polys])
    L = max(p.size for p in polys)
    P = np.zeros((len(polys), L))
    for i, p in enumerate(polys):
        P[i, L - p.size:] = p
    y = np.zeros((len(polys),) + x.shape, dtype=np.result_type(x, P))
    for k in range(L):
        y = y * x + P[:, k:k + 1]
    return y


@functools.cache
def _has_workers() -> bool:
    """scipy ≥ 1.16: ``least_squares`` takes ``workers``, the map of its finite differences."""
    import inspect

    from scipy.optimize import least_squares
    return "workers" in inspect.signature(least_squares).parameters


class _BatchMap:
    """A ``workers`` map for ``least_squares``'s finite differences that evaluates the
    residual at all the points of a Jacobian at once.

    ``batch(X)`` returns the residuals of the rows of ``X``, each bit for bit the value of
    the function the map is handed (the solver's residual, wrapped by scipy), so the
    iterates are those of the sequential differences.  The first call checks that on its
    first row against the function itself; should they differ (a scipy that maps something
    else), the map warns and evaluates row by row from then on.
    """

    def __init__(self, batch):
        self.batch = batch
        self.checked = False

    def __call__(self, fun, xs):
        X = np.array(list(xs), dtype=float)
        if self.batch is None:
            return [fun(x) for x in X]
        out = self.batch(X)
        if not self.checked:
            self.checked = True
            if np.asarray(fun(X[0]), dtype=float).tobytes() != out[0].tobytes():
                import warnings

                warnings.warn("flexsym.minimax: the batched finite differences disagree with "
                              "the residual; evaluating them one by one", RuntimeWarning,
                              stacklevel=2)
                self.batch = None
                return [fun(x) for x in X]
        return list(out)


def _least_squares(fun, x0, max_nfev, batch=None):
    """Levenberg–Marquardt (MINPACK through scipy) as every solver here runs it; ``batch``
    (rows of a 2-D array ↦ their residuals, bit for bit ``fun``'s) evaluates each
    finite-difference Jacobian (:class:`_BatchMap`, where scipy takes a ``workers`` map)."""
    from scipy.optimize import least_squares

    extra = {"workers": _BatchMap(batch)} if batch is not None and _has_workers() else {}
    return least_squares(fun, np.asarray(x0, float), method="lm", xtol=1e-15, ftol=1e-15,
                         gtol=1e-15, max_nfev=max_nfev, **extra)


def _solve(fun, x0, max_nfev, batch=None):
    """:func:`_least_squares` with non-finite residuals replaced by 1e6 and floating-point
    warnings ignored (the parametrization's and the direct method's residuals)."""
    with np.errstate(all="ignore"):
        def safe(x):
            return _finite_or(fun(x), 1e6)
        return _least_squares(safe, x0, max_nfev,
                              None if batch is None else lambda X: _finite_or(batch(X), 1e6))


def _batched(equations: str, pts) -> bool:
    """Whether a solver's Jacobians are evaluated in one batch: for the residuals at points
    (the "coefficients" ones are convolutions, row by row anyway), and at two or more points —
    with one, the rows would become the arrays' inner loops, whose strides change NumPy's
    complex arithmetic in the last bit (see :func:`_polyvals`)."""
    return equations == "points" and np.size(pts) > 1


def _finite_or(r, value):
    return np.where(np.isfinite(r), r, value)


def _points(Psi, Phi, w, k):
    lo, hi = _frequency_band(Psi, Phi, w)
    # k frequencies, log-spaced and shifted off any root of the data
    return 1j * np.logspace(np.log10(lo), np.log10(hi), k) * 1.0137


def minimax_parametrized(num, den, weights: Weights, x0, *, form: str = "remark2",
                         n_real: int = 1, max_nfev: int = 4000,
                         check: bool = True, equations: str = "points") -> MinimaxResult:
    """Parametrization search of §3.2.3 of [Thesis]_, eqs. (3.28)–(3.34).

    Parameters
    ----------
    num, den : array_like
        Ψ and Φ (descending powers), deg Ψ < deg Φ = n.
    weights : Weights
        V, W of (3.21).
    x0 : array_like
        Starting point (r₁…r_{n_real}, g₁…, h₁…, λ); χ_cl = :func:`stable_poly`
        of degree 2n − 1 with ``n_real`` real roots.
    form : {"remark2", "quadratic"}
        Stable-polynomial parametrisation (see :func:`stable_poly`).
    n_real : int
        Number of real roots of χ_cl (parity of 2n − 1).
    max_nfev : int
        Budget of the least-squares solver.
    check : bool
        Check assumptions a)–d) of Theorem 3.2 first (:func:`check_assumptions`).
    equations : {"points", "coefficients"}
        How the equalizer identity (3.28) is imposed: ``"points"`` — the ratio
        ``(|VS|² + |WT|²)/λ² − 1`` at 2n frequencies (well scaled for the beam
        examples); ``"coefficients"`` — the even coefficients of the
        polynomial identity, unscaled (use it for plants whose roots are much
        smaller than 1, where the frequency points crowd together).

    Returns
    -------
    MinimaxResult
        The compensator ρ/σ, λ, χ and its roots, and the certificate
        (:func:`equalizer_certificate`); ``converged`` and ``stable`` say whether it
        is the stabilising equalizer.

    Examples
    --------
    Example 3.2 (P = 1/s²) from a rough start: the closed loop is Φσ + Ψρ = χ and
    ``|VS|² + |WT|²`` is flat at λ² (sampled independently of the solver's points):

    >>> w = double_integrator_weights(1.0, 0.5)
    >>> r = minimax_parametrized([1], [1, 0, 0], w, [1.5, 1.0, 1.0, 1.5], form="quadratic")
    >>> r.converged, r.stable, round(float(r.lam), 6)
    (True, True, 1.538818)
    >>> bool(np.allclose(polyadd(polymul([1, 0, 0], r.sigma), r.rho), r.chi))
    True
    >>> s = 1j * np.array([0.05, 0.7, 3.0, 40.0])
    >>> S = np.polyval([1, 0, 0], s) * np.polyval(r.sigma, s) / np.polyval(r.chi, s)
    >>> T = 1 - S
    >>> bool(np.allclose(np.abs(w.V(s) * S)**2 + np.abs(w.W(s) * T)**2, r.lam**2))
    True
    """
    if equations not in ("points", "coefficients"):
        raise ValueError(f"equations must be 'points' or 'coefficients', got {equations!r}")
    Psi, Phi = _normalise_plant(num, den)
    if check:
        check_assumptions(Psi, Phi, weights)
    n = Phi.size - 1
    N = 2 * n - 1
    if (N - n_real) % 2:
        raise ValueError("n_real must have the parity of 2n − 1")
    x0 = np.asarray(x0, float)
    if x0.size != N + 1:
        raise ValueError(f"x0 needs {N + 1} entries (2n−1 polynomial parameters and λ)")
    NV, DV, NW, DW = _reduced_weights(Psi, Phi, weights)
    pts = _points(Psi, Phi, weights, N + 1)
    solve = _diophantine_solver(Phi, Psi)

    def unpack(x):
        chi = stable_poly(x[:-1], n_real, form)
        sigma, rho = solve(chi)
        return sigma, rho, chi

    # the constant leading factors of (3.28)'s products, formed once (polymul multiplies
    # left to right, so polymul(F, σ, σ*) is polymul(DW, DW*, NV, NV*, σ, σ*) bit for bit)
    FL1 = polymul(DW, adjoint(DW), NV, adjoint(NV))
    FL2 = polymul(DV, adjoint(DV), NW, adjoint(NW))
    FR = polymul(DV, adjoint(DV), DW, adjoint(DW))
    at_pts = [np.polyval(p, pts) for p in (NV, DV, NW, DW)]

    def fun(x):
        sigma, rho, chi = unpack(x)
        if equations == "coefficients":   # (3.28) coefficient by coefficient, unscaled
            # polyadd(polymul(FL1, σ, σ*), polymul(FL2, ρ, ρ*)) − λ² polymul(FR, χ, χ*), bit for bit
            _finite(sigma, rho, chi)
            sigma, rho = as_poly(sigma) if sigma[0] == 0 else sigma, \
                as_poly(rho) if rho[0] == 0 else rho
            return _even_residual(2 * N, (_conv(FL1, sigma, _adj(sigma)), _conv(FL2, rho, _adj(rho))),
                                  x[-1] ** 2 * _conv(FR, chi, _adj(chi)))
        return _Z_at(pts, *at_pts, sigma, rho, chi) / x[-1] ** 2 - 1.0

    def batch(X):   # fun's rows at once ("points"): the polynomials' values in one sweep
        parts = [unpack(x) for x in X]
        Y = _polyvals([p for sigma, rho, chi in parts for p in (chi, sigma, rho)], pts)
        Y = Y.reshape(len(parts), 3, pts.size)
        lam2 = np.array([[x[-1] ** 2] for x in X])
        return _Z_at_values(*at_pts, Y[:, 1], Y[:, 2], Y[:, 0]) / lam2 - 1.0

    sol = _solve(fun, x0, max_nfev, batch=batch if _batched(equations, pts) else None)
    sigma, rho, _ = unpack(sol.x)
    return _finish(Psi, Phi, weights, sigma, rho, sol.x[-1], f"parametrization ({form})", sol)


def _diophantine_solver(Phi, Psi):
    """χ ↦ (σ, ρ) of (3.34) with S(Φ, Ψ) factorised once (Lemma 3.2 checked)."""
    import scipy.linalg

    n = Phi.size - 1
    if n == 1:
        return lambda chi: solve_diophantine(Phi, Psi, chi)
    rep = sylvester_report(Phi, Psi)
    if rep.singular:
        raise AssumptionError(f"S(Phi, Psi) is singular (cond = {rep.cond:.2e}): the plant is "
                              "not coprime (Lemma 3.2)")
    lu, piv = scipy.linalg.lu_factor(sylvester(Phi, Psi))
    # LAPACK's getrs, as scipy.linalg.lu_solve calls it, without its per-call checks (the
    # solvers call this for every residual); a non-finite χ raises as lu_solve would
    getrs, = scipy.linalg.get_lapack_funcs(("getrs",), (lu,))

    def solve(chi):
        W = np.concatenate([chi[1:n + 1] - Phi[1:], chi[n + 1:]])
        if not np.isfinite(W).all():
            raise ValueError("array must not contain infs or NaNs")
        G, info = getrs(lu, piv, W)
        if info:
            raise ValueError(f"illegal value in {-info}th argument of getrs")
        return np.concatenate([[1.0], G[:n - 1]]), G[n - 1:]

    return solve


def _direct_structure(Psi, Phi, w: Weights):
    sPhi, sPsi = split_by_axis(Phi), split_by_axis(Psi)
    gpsi = sPsi.gain
    Phi_m, Phi_p = sPhi.minus, sPhi.plus
    Psi_m, Psi_p = gpsi * sPsi.minus, sPsi.plus
    b1p, r1 = np.polydiv(w.beta1, sPhi.zero)
    b2p, r2 = np.polydiv(w.beta2, sPsi.zero)
    n, m = Phi.size - 1, Psi.size - 1
    e = n - m
    t = (Psi_p.size - 1) + (w.beta2.size - 1) + e
    z = (Phi_p.size - 1) + (w.beta1.size - 1)
    return Phi_m, Phi_p, Psi_m, Psi_p, as_poly(b1p), as_poly(b2p), t, z


def minimax_direct(num, den, weights: Weights, x0, *, max_nfev: int = 4000,
                   check: bool = True, equations: str = "points") -> MinimaxResult:
    """Direct method (3.22)–(3.23) of [Thesis]_.

    G = Φ₋β₂'ξ/(Ψ₋β₁'θ) with θ monic of degree t − 1 and ξ of degree z − 1
    (Theorem 3.2); the unknowns x = (θ₂…θ_t, ξ₁…ξ_z, λ) solve
    α₁α₁*Φ₊Φ₊*θθ* + α₂α₂*Ψ₊Ψ₊*ξξ* = λ²χχ* with χ = Φ₊β₁θ + Ψ₊β₂ξ
    (β₁, β₂ unprimed: with the printed β₁', β₂' the identity does not follow
    from (3.16), (3.21), (3.22)).

    Parameters
    ----------
    num, den : array_like
        Plant numerator Ψ and denominator Φ (descending powers), deg Ψ < deg Φ = n.
    weights : Weights
        V, W of (3.21).
    x0 : array_like
        Starting point (θ₂…θ_t, ξ₁…ξ_z, λ).
    max_nfev : int
        Budget of the least-squares solver.
    check : bool
        Check assumptions a)–d) first (:func:`check_assumptions`).
    equations : {"points", "coefficients"}
        How the identity (3.23) is imposed (as in :func:`minimax_parametrized`).

    Returns
    -------
    MinimaxResult
        The compensator and its certificate; the direct method may converge to an
        equalizer that does not stabilise (``stable`` False).

    Examples
    --------
    Started near the stabilising solution, the direct method finds the equalizer
    that the parametrization finds:

    >>> w = double_integrator_weights(1.0, 0.5)
    >>> rd = minimax_direct([1], [1, 0, 0], w, [4.0, 4.5, 2.5, 1.5])
    >>> rp = minimax_parametrized([1], [1, 0, 0], w, [1.5, 1.0, 1.0, 1.5], form="quadratic")
    >>> rd.converged, rd.stable, bool(np.isclose(rd.lam, rp.lam))
    (True, True, True)
    >>> bool(np.allclose(rd.sigma, rp.sigma)), bool(np.allclose(rd.rho, rp.rho))
    (True, True)
    """
    Psi, Phi = _normalise_plant(num, den)
    if check:
        check_assumptions(Psi, Phi, weights)
    Phi_m, Phi_p, Psi_m, Psi_p, b1p, b2p, t, z = _direct_structure(Psi, Phi, weights)
    x0 = np.asarray(x0, float)
    if x0.size != t + z:
        raise ValueError(f"x0 needs {t + z} entries (θ₂…θ_t, ξ₁…ξ_z, λ)")
    pts = _points(Psi, Phi, weights, t + z)
    A = polymul(weights.alpha1, Phi_p)
    B = polymul(weights.alpha2, Psi_p)
    C1 = polymul(Phi_p, weights.beta1)
    C2 = polymul(Psi_p, weights.beta2)

    def parts(x):
        theta = np.concatenate([[1.0], x[:t - 1]])
        xi = x[t - 1:t - 1 + z]
        return theta, xi

    AA, BB = polymul(A, adjoint(A)), polymul(B, adjoint(B))  # constant factors, formed once
    A_pts, B_pts = np.polyval(A, pts), np.polyval(B, pts)
    by_C1, by_C2 = _polymul_by(C1), _polymul_by(C2)

    def closed_loop(theta, xi):   # χ = C₁θ + C₂ξ: polyadd(polymul(C1, θ), polymul(C2, ξ)), bit for bit
        return _polyadd2(by_C1(theta), by_C2(xi))

    def fun(x):
        theta, xi = parts(x)
        chi = closed_loop(theta, xi)
        if equations == "coefficients":   # (3.23) coefficient by coefficient, unscaled
            # polyadd(polymul(AA, θ, θ*), polymul(BB, ξ, ξ*)) − λ² polymul(χ, χ*), bit for bit
            theta, xi = as_poly(theta), as_poly(xi)
            return _even_residual(2 * (t + z - 1),
                                  (_conv(AA, theta, _adj(theta)), _conv(BB, xi, _adj(xi))),
                                  x[-1] ** 2 * _conv(chi, _adj(chi)))
        return _direct_values(A_pts, B_pts, np.polyval(theta, pts), np.polyval(xi, pts),
                              np.polyval(chi, pts)) / x[-1] ** 2 - 1.0

    def batch(X):   # fun's rows at once ("points"): the polynomials' values in one sweep
        polys = []
        for x in X:
            theta, xi = parts(x)
            polys += [closed_loop(theta, xi), theta, xi]
        Y = _polyvals(polys, pts).reshape(len(X), 3, pts.size)
        lam2 = np.array([[x[-1] ** 2] for x in X])
        return _direct_values(A_pts, B_pts, Y[:, 1], Y[:, 2], Y[:, 0]) / lam2 - 1.0

    sol = _solve(fun, x0, max_nfev, batch=batch if _batched(equations, pts) else None)
    theta, xi = parts(sol.x)
    sigma = polymul(Psi_m, b1p, theta)
    rho = polymul(Phi_m, b2p, xi)
    lead = sigma[0]
    return _finish(Psi, Phi, weights, sigma / lead, rho / lead, sol.x[-1], "direct", sol)


def _direct_values(A_pts, B_pts, th, xi, c):
    """|Aθ/χ|² + |Bξ/χ|² of (3.23) from the values of θ, ξ, χ (rows: one per unknown vector)."""
    return np.abs(A_pts * th / c) ** 2 + np.abs(B_pts * xi / c) ** 2


def minimax_design(num, den, weights: Weights, *, starts: int = 50, seed: int = 0,
                   max_nfev: int = 200, all_starts: bool = False, progress=None) -> MinimaxResult:
    """The stabilising equalizer of §3.2 of [Thesis]_ (weight W on T), by a search that scales.

    Checks assumptions a)–d) of §3.2.1 (:func:`check_assumptions`) and says in
    ``notes`` whether they hold.  When they do, the problem is the one of §3.2.3
    (deg χ = 2n − 1, compensator of order n − 1 from (3.34)); when one fails
    — e.g. a weight pole that is not a plant pole, or W·P improper — the
    parametrization of §3.2.3 does not apply as printed and the general method
    takes over: :func:`mixed_sensitivity` (``on="T"``), which reduces the
    problem to the thesis's form on an augmented plant and needs none of a)–d)
    beyond regularity.  Either way the search, the starting points and the
    certificate are those of :func:`mixed_sensitivity`.

    Parameters
    ----------
    num, den : array_like
        Plant numerator Ψ and denominator Φ (descending powers), deg Ψ ≤ deg Φ = n.
    weights : Weights
        V, W of (3.21).
    starts : int
        Number of random starts after the structured ones.
    seed : int
        Seed of the random starts (the result is reproducible).
    max_nfev : int
        Solver budget per start.
    all_starts : bool
        Run every start and count how many converge.
    progress : None, bool or callable
        Progress display (see :func:`mixed_sensitivity`).

    Returns
    -------
    MinimaxResult
        The first converged, stable equalizer, with ``notes`` on the assumptions.

    Examples
    --------
    By Theorem 3.2 of [Thesis]_ λ² is the minimum of ``sup_ω |VS|² + |WT|²``, and
    λ ≥ λ₀ (3.24):

    >>> w = double_integrator_weights(1.0, 0.5)
    >>> r = minimax_design([1], [1, 0, 0], w)
    >>> r.converged, r.stable, bool(r.lam >= lambda0(w))
    (True, True, True)
    >>> bool(np.all(np.roots(r.chi).real < 0)), len(r.sigma) - 1   # controller order n − 1
    (True, 1)
    >>> r.notes[0][:32]
    'assumptions a)–d) of §3.2.1 hold'

    Skogestad & Postlethwaite's Example 2.11 with its weight pole at −10⁻³ (not a plant
    pole: assumption d) fails) as a T-form problem, W = Φ/200 (so W·T = C·S):

    >>> Pd = np.polymul([10, 1], np.polymul([0.05, 1], [0.05, 1]))
    >>> r = minimax_design([200.0], Pd, Weights([1 / 1.5, 10], [1, 1e-3], Pd, [200.0]))
    >>> round(r.lam, 6), r.stable, r.notes[0][:14]
    (1.365925, True, 'assumption d) ')
    """
    Psi, Phi = as_poly(num), as_poly(den)
    if Psi.size < Phi.size:
        try:
            check_assumptions(Psi, Phi, weights)
            note = ("assumptions a)–d) of §3.2.1 hold: the search solves (3.28) with χ of degree 2n − 1 "
                    "and the compensator of (3.34), as in §3.2.3")
        except AssumptionError as exc:
            note = (f"{exc}; the parametrization of §3.2.3 needs a)–d), so the general method "
                    "(mixed_sensitivity) solves the problem instead")
    else:
        note = "the plant is biproper (§3.2 assumes m < n): solved by the general method (mixed_sensitivity)"
    return mixed_sensitivity(Psi, Phi, weights, on="T", starts=starts, seed=seed, max_nfev=max_nfev,
                             all_starts=all_starts, progress=progress, notes=(note,))


def minimax_track(num, den, weights_path, start: MinimaxResult, *, form: str = "quadratic") -> MinimaxResult:
    """Follow the stable equalizer along a sequence of weights (homotopy / continuation).

    ``start`` is a converged stable result for ``weights_path[0]``; each step
    starts the parametrization search from the previous solution.  Raises
    ``RuntimeError`` when a step fails to converge to a stable equalizer.

    Parameters
    ----------
    num, den : array_like
        Plant numerator Ψ and denominator Φ.
    weights_path : sequence of Weights
        The weights, from those of ``start`` to the target.
    start : MinimaxResult
        The stable equalizer for ``weights_path[0]``.
    form : {"quadratic", "remark2"}
        The parametrisation of χ.

    Returns
    -------
    MinimaxResult
        The stable equalizer for ``weights_path[-1]``.

    Examples
    --------
    Continuation in τ₂ lands on the equalizer a fresh search finds:

    >>> path = [double_integrator_weights(1.0, t2) for t2 in (0.5, 0.6, 0.7)]
    >>> r0 = minimax_design([1], [1, 0, 0], path[0])
    >>> r = minimax_track([1], [1, 0, 0], path, r0)
    >>> r.converged, r.stable, bool(np.isclose(r.lam, minimax_design([1], [1, 0, 0], path[-1]).lam))
    (True, True, True)
    """
    x, nr = stable_params_from_poly(start.chi, form)
    x = np.concatenate([x, [start.lam]])
    res = start
    for k, w in enumerate(weights_path[1:], 1):
        res = minimax_parametrized(num, den, w, x, form=form, n_real=nr)
        if not (res.converged and res.stable):
            raise RuntimeError(f"continuation lost the stable equalizer at step {k} ({w.label})")
        x = res.x
    return res


# --------------------------------------------------------------------------
# General SISO mixed sensitivity: any proper plant, any weights (§3.2 generalised)
# --------------------------------------------------------------------------
_MAX_DEGREE = 40        # plant and weights: larger problems are refused (float64 coefficients)


class MixedStructure(NamedTuple):
    """The reduced data of a mixed-sensitivity problem and the degrees of its optimum.

    With S = Φσ/χ, T = Ψρ/χ and CS = Φρ/χ (χ = Φσ + Ψρ), the two blocks are
    ``VS = (VΦ)σ/χ`` and ``WT = (WΨ)ρ/χ`` (``on="T"``) or ``W_u CS = (W_uΦ)ρ/χ``
    (``on="KS"``).  With the common roots cancelled, VΦ = N₁/D₁ and WΨ (W_uΦ) =
    N₂/D₂; the compensator carries the weights' remaining poles,
    σ = D₁σ'' and ρ = D₂ρ'' (for D₁'s roots in the closed RHP this is forced by
    internal stability), and the equalizer identity becomes

        N₁N₁* σ''σ''* + N₂N₂* ρ''ρ''* = λ² χχ*,   χ = (ΦD₁)σ'' + (ΨD₂)ρ'',

    which is (3.28) of [Thesis]_ for the augmented plant ΨD₂/(ΦD₁): its weights
    satisfy assumption d), so the parametrization of §3.2.3 applies to it with a
    free Hurwitz χ of degree ``chi_degree`` = 2n + d₁ + d₂ − 1 + e and a
    compensator of order ``order`` = n + d₁ + d₂ − 1 + e (the order of the
    generalized plant minus one), e = ``excess`` ≥ 0 the relative degree of the
    compensator that an improper W·P (W_u) needs.
    """

    on: str
    N1: np.ndarray
    D1: np.ndarray
    N2: np.ndarray
    D2: np.ndarray
    order: int
    chi_degree: int
    excess: int
    axis: bool          # the plant or the reduced weights have roots on the imaginary axis


def _finite_poly(p, name: str) -> np.ndarray:
    try:
        a = np.asarray(p, dtype=float).ravel()
    except (TypeError, ValueError) as exc:
        raise ValueError(f"{name} must be a list of real coefficients, got {p!r}") from exc
    if a.size == 0:
        raise ValueError(f"{name} is empty")
    if not np.all(np.isfinite(a)):
        raise ValueError(f"{name} has a non-finite coefficient: {a.tolist()}")
    a = as_poly(a)
    if not np.any(a):
        raise ValueError(f"{name} is the zero polynomial")
    if a.size - 1 > _MAX_DEGREE:
        raise ValueError(f"{name} has degree {a.size - 1} > {_MAX_DEGREE}")
    return a


def _scale_poly(p, w: float) -> np.ndarray:
    """Coefficients of p(w·ŝ) (descending): frequency scaling s = w ŝ."""
    a = as_poly(p)
    return a * w ** np.arange(a.size - 1, -1, -1, dtype=float)


def _shift_axis(p, eps: float) -> np.ndarray:
    """p with its imaginary-axis factor p₀(s) replaced by p₀(s + ε) (the other roots kept)."""
    sp = split_by_axis(p)
    if sp.zero.size == 1 or eps == 0:
        return as_poly(p)
    z_eps = np.polyval(np.poly1d(sp.zero), np.poly1d([1.0, eps]))
    return polymul(sp.gain, sp.minus, np.asarray(np.poly1d(z_eps).coeffs, float), sp.plus)


def _near(r, roots, tol=1e-6) -> bool:
    return bool(len(roots)) and bool(np.min(np.abs(np.asarray(roots) - r)) <= tol * max(1.0, abs(r)))


class _General:
    """A mixed-sensitivity problem in scaled frequency ŝ = s/w, reduced as in :class:`MixedStructure`."""

    def __init__(self, Psi, Phi, w: Weights, on: str, scale: float | None = None, eps: float = 0.0):
        if on not in _ON:
            raise ValueError(f"on must be 'T' or 'KS', got {on!r}")
        Psi = _finite_poly(Psi, "plant numerator")
        Phi = _finite_poly(Phi, "plant denominator")
        a1, b1, a2, b2 = (_finite_poly(getattr(w, k), k) for k in ("alpha1", "beta1", "alpha2", "beta2"))
        if Phi.size < 2:
            raise ValueError("plant denominator must have degree >= 1")
        if Psi.size > Phi.size:
            raise ValueError(f"plant must be proper: deg num = {Psi.size - 1} > deg den = {Phi.size - 1}")
        if a1.size > b1.size:
            raise ValueError(f"V must be proper (deg alpha1 = {a1.size - 1} > deg beta1 = {b1.size - 1}), "
                             "else V·S is improper")
        if _share_root(Psi, Phi):
            raise AssumptionError("the plant numerator and denominator have a common root: cancel it "
                                  "first (in the closed RHP the plant cannot be stabilised)")
        if scale is None:
            r = np.concatenate([_roots(p) for p in (Psi, Phi, a1, b1, a2, b2)])
            r = np.abs(r[np.abs(r) > 1e-12])
            scale = float(np.exp(np.mean(np.log(r)))) if r.size else 1.0
        self.scale = w_ = float(scale)
        self.on, self.eps = on, float(eps)
        if eps:
            Psi, Phi, b1, b2 = (_shift_axis(p, eps) for p in (Psi, Phi, b1, b2))
        a1, b1, a2, b2 = (_scale_poly(p, w_) for p in (a1, b1, a2, b2))
        self.Psi0, self.Phi0 = Psi / Phi[0], Phi / Phi[0]   # the plant itself, Φ₀ monic
        Psi, Phi = (_scale_poly(p, w_) for p in (self.Psi0, self.Phi0))
        Psi, Phi = Psi / Phi[0], Phi / Phi[0]
        self.Psi, self.Phi = Psi, Phi
        N1, D1 = cancel_common_roots(polymul(a1, Phi), b1)
        N2, D2 = cancel_common_roots(polymul(a2, Psi if on == "T" else Phi), b2)
        self.N1, self.D1 = N1 / D1[0], D1 / D1[0]
        self.N2, self.D2 = N2 / D2[0], D2 / D2[0]
        self.Phip, self.Psip = polymul(Phi, self.D1), polymul(Psi, self.D2)
        n = Phi.size - 1
        d1, d2 = self.D1.size - 1, self.D2.size - 1
        self.p, self.q = self.Phip.size - 1, self.Psip.size - 1
        self.eB = (self.N2.size - 1) - (n + d2)
        blk = "W·P" if on == "T" else "W_u"
        if self.eB < 0:
            raise AssumptionError(
                f"singular problem: {blk} is strictly proper (relative degree {-self.eB}), so "
                f"|{'WT' if on == 'T' else 'W_u CS'}| → 0 at high frequency and the optimum is in "
                f"general neither an equalizer nor attained by a proper compensator; give "
                f"{blk} a nonzero value at infinity (assumption a) asks {blk} biproper)")
        self.N = 2 * n + d1 + d2 - 1 + self.eB
        self._check_coprime(d1, d2)
        self.gamma = polyadd(polymul(self.N1, adjoint(self.N1), self.Psip, adjoint(self.Psip)),
                             polymul(self.N2, adjoint(self.N2), self.Phip, adjoint(self.Phip)))
        self.eta = polymul(self.N1, adjoint(self.N1), self.N2, adjoint(self.N2))
        self._check_axis()
        self._factor()

    # -- checks -------------------------------------------------------------------
    def _check_coprime(self, d1, d2):
        rPsi, rPhi = _roots(self.Psi), _roots(self.Phi)
        rD1, rD2 = _roots(self.D1), _roots(self.D2)
        closed = lambda r: r.real >= -AXIS_TOL * max(1.0, abs(r))  # noqa: E731
        for r in rD1:
            if _near(r, rPsi):
                kind = "infeasible: S = 1 there, so V·S is unbounded" if closed(r) else \
                    "a degenerate case the general method does not handle (move the pole)"
                raise AssumptionError(f"V has a pole at the plant zero {r * self.scale:.6g}: {kind}")
        for r in rD2:
            if _near(r, rPhi):
                kind = "infeasible: T = 1 there" if closed(r) else \
                    "a degenerate case the general method does not handle (move the pole)"
                raise AssumptionError(f"W has a pole at the plant pole {r * self.scale:.6g}: {kind}")
            if _near(r, rD1):
                raise AssumptionError(f"V and the second weight share the pole {r * self.scale:.6g}: "
                                      "the general method needs them distinct (assumption b))")

    def _check_axis(self):
        # γ(jω) = |N₁Ψ'|² + |N₂Φ'|² vanishes exactly where N₁Ψ' and N₂Φ' have a common
        # imaginary-axis root; tested on the factors' roots, not on γ's (γ has roots within
        # ~√ε of the axis whenever one term is tiny near a root of the other, e.g. a lightly
        # weighted plant zero on the axis, without vanishing there)
        def axis(*ps):
            return [x for p in ps for x in _roots(p) if abs(x.real) <= AXIS_TOL * max(1.0, abs(x))]

        a1, a2 = axis(self.N1, self.Psi, self.D2), axis(self.N2, self.Phi, self.D1)
        on = [x for x in a1 if _near(x, a2)]
        if on:
            om = abs(on[0].imag) * self.scale
            raise AssumptionError(
                f"the polynomial γ = N₁N₁*Ψ'Ψ'* + N₂N₂*Φ'Φ'* vanishes on the imaginary axis at ω = {om:.6g} "
                "(assumption c), or an imaginary-axis pole of the plant missing from V / an imaginary-axis "
                "zero missing from W, assumption d)): then |VS|² + |WT|² takes at ω the same value for "
                "every compensator and the optimum is in general not an equalizer")

    def _factor(self):
        import scipy.linalg

        N, p, q = self.N, self.p, self.q
        self.dx = dx = N - p
        M = np.zeros((N + 1, N + 1))
        for j in range(dx + 1):
            M[j:j + p + 1, j] = self.Phip
        for k in range(p):
            end = N - (p - 1 - k)
            M[end - q:end + 1, dx + 1 + k] = self.Psip
        cond = np.linalg.cond(M)
        if not np.isfinite(cond) or cond > 1e14:
            raise AssumptionError(f"the Diophantine equation (Φ D₁)σ'' + (Ψ D₂)ρ'' = χ is singular to "
                                  f"working precision (cond = {cond:.2e}): Φ D₁ and Ψ D₂ are not coprime")
        self.cond = float(cond)
        self._lu = scipy.linalg.lu_factor(M)

    # -- the maps -----------------------------------------------------------------
    def dioph(self, chi):
        import scipy.linalg

        g = scipy.linalg.lu_solve(self._lu, chi, check_finite=False)
        return g[:self.dx + 1], g[self.dx + 1:]

    def Z(self, s, sig, rho, chi):
        c = np.polyval(chi, s)
        return (np.abs(np.polyval(self.N1, s) * np.polyval(sig, s)) ** 2
                + np.abs(np.polyval(self.N2, s) * np.polyval(rho, s)) ** 2) / np.abs(c) ** 2

    def band(self) -> tuple[float, float]:
        r = np.concatenate([_roots(p) for p in (self.N1, self.D1, self.N2, self.D2, self.Phip,
                                                 self.Psip, self.gamma)])
        a = np.abs(r[np.abs(r) > 1e-9])
        lo, hi = (float(a.min()) / 3.0, float(a.max()) * 3.0) if a.size else (0.1, 10.0)
        return (lo, hi) if hi > 10 * lo else (np.sqrt(lo * hi) / 4, np.sqrt(lo * hi) * 4)

    def certificate(self, sig, rho, chi, lam, band, n_grid=4000):
        lo, hi = band
        s = 1j * np.logspace(np.log10(lo) - 2, np.log10(hi) + 2, n_grid)
        dev = float(np.max(np.abs(self.Z(s, sig, rho, chi) / lam**2 - 1.0)))
        L = polyadd(polymul(self.N1, adjoint(self.N1), sig, adjoint(sig)),
                    polymul(self.N2, adjoint(self.N2), rho, adjoint(rho)))
        R = lam**2 * polymul(chi, adjoint(chi))
        res = float(np.max(np.abs(polyadd(L, -R))) / (np.max(np.abs(L)) + np.max(np.abs(R))))
        return dev, res

    def structure(self) -> MixedStructure:
        un = lambda p: _scale_poly(p, 1.0 / self.scale)  # noqa: E731
        axis = any(abs(x.real) <= AXIS_TOL * max(1.0, abs(x))
                   for p in (self.Phip, self.Psip, self.N1, self.N2) for x in _roots(p))
        # un(N₁)/un(D₁) = VΦ/(Φ_lead wⁿ) (Φ̂ = Φ(wŝ)/(Φ_lead wⁿ)): times wⁿ it is VΦ₀ with Φ₀
        # the monic plant denominator; D₁, D₂ made monic again after the unscaling
        c = self.scale ** (self.Phi.size - 1)

        def pair(N, D):
            Nu, Du = un(N) * c, un(D)
            return Nu / Du[0], Du / Du[0]

        N1, D1 = pair(self.N1, self.D1)
        N2, D2 = pair(self.N2, self.D2)
        return MixedStructure(self.on, N1, D1, N2, D2,
                              self.N - (self.Phi.size - 1), self.N, self.eB, bool(axis))


def _chi_from(x, N: int) -> np.ndarray:
    """Monic Hurwitz χ of degree N: (s + e^{c}) Π (s² + 2e^{b}e^{a}s + e^{2a}) (c only for odd N)."""
    e = np.exp(np.clip(np.asarray(x, float), -60.0, 60.0))
    out = np.ones(1)
    k = 0
    if N % 2:
        out = np.array([1.0, e[0]])
        k = 1
    while k < N:
        om, z = e[k], e[k + 1]
        out = np.convolve(out, [1.0, 2.0 * z * om, om * om])
        k += 2
    return out


def _params_from_roots(r) -> np.ndarray:
    """Inverse of :func:`_chi_from` for a conjugate-closed set of open-LHP roots."""
    r = np.asarray(r, complex)
    N = r.size
    tiny = 1e-9 * np.maximum(np.abs(r), 1e-300)
    real = sorted((-x.real for x in r[np.abs(r.imag) <= tiny]))
    cpx = r[r.imag > tiny]
    x = []
    if N % 2:
        x.append(np.log(max(real.pop(0), 1e-300)) if real else 0.0)
    for c in cpx:
        om = abs(c)
        x += [np.log(om), np.log(max(-c.real / om, 1e-12))]
    while len(real) >= 2:
        a, b = max(real.pop(0), 1e-300), max(real.pop(0), 1e-300)
        om = np.sqrt(a * b)
        x += [np.log(om), np.log((a + b) / (2 * om))]
    if len(x) != N:
        raise ValueError("roots are not conjugate-closed")
    return np.array(x)


def _stable_roots(r, N: int) -> np.ndarray | None:
    """N roots from a set of LHP roots (conjugate-closed), dropping the largest ones first."""
    r = np.asarray(r, complex)
    r = r[np.argsort(np.abs(r))]
    if r.size < N or np.any(r.real >= 0):
        return None
    out = list(r)
    while len(out) > N:
        c = out.pop()
        if abs(c.imag) > 1e-9 * abs(c):          # drop the pair, keep one real root of its size
            j = int(np.argmin([abs(z - np.conj(c)) for z in out]))
            out.pop(j)
            out.append(-abs(c))
            out.sort(key=abs)
    return np.array(out)


def _lm(G: _General, x0, pts, max_nfev: int):
    """Levenberg–Marquardt on (Z(jω_k) − λ²)/(Z(jω_k) + λ²) = 0, unknowns (χ parameters, log λ²)."""
    fun, batch = _lm_residuals(G, pts)
    return _least_squares(fun, x0, max_nfev, batch if _batched("points", pts) else None)


def _lm_lam2(x):
    """λ² of the general method's unknowns (log λ² last, clipped against overflow)."""
    return np.exp(np.clip(x[-1], -600.0, 600.0))


def _lm_ratio(n1, n2, sv, rv, cv, l2):
    """(Z − λ²)/(Z + λ²), Z = (n₁|σ|² + n₂|ρ|²)/|χ|², from the values of σ, ρ, χ (rows: one
    per unknown vector); 1 where it is not finite."""
    Z = (n1 * np.abs(sv) ** 2 + n2 * np.abs(rv) ** 2) / np.abs(cv) ** 2
    r = (Z - l2) / (Z + l2)
    return np.where(np.isfinite(r), r, 1.0)


def _lm_residuals(G: _General, pts):
    """The residual of :func:`_lm` at one unknown vector, and at the rows of a 2-D array
    (bit for bit the same values, the polynomials evaluated in one sweep)."""
    N = G.N
    n1, n2 = np.abs(np.polyval(G.N1, pts)) ** 2, np.abs(np.polyval(G.N2, pts)) ** 2

    def fun(x):
        with np.errstate(all="ignore"):
            try:
                chi = _chi_from(x[:-1], N)
                sig, rho = G.dioph(chi)
            except (ValueError, np.linalg.LinAlgError, FloatingPointError):
                return np.ones(pts.size)
            return _lm_ratio(n1, n2, np.polyval(sig, pts), np.polyval(rho, pts),
                             np.polyval(chi, pts), _lm_lam2(x))

    def batch(X):
        out = np.ones((len(X), pts.size))
        rows, polys = [], []
        with np.errstate(all="ignore"):
            for i, x in enumerate(X):
                try:
                    chi = _chi_from(x[:-1], N)
                    sig, rho = G.dioph(chi)
                except (ValueError, np.linalg.LinAlgError, FloatingPointError):
                    continue   # fun's ones
                rows.append(i)
                polys += [sig, rho, chi]
            if rows:
                Y = _polyvals(polys, pts).reshape(len(rows), 3, pts.size)
                l2 = np.array([[_lm_lam2(X[i])] for i in rows])
                out[rows] = _lm_ratio(n1, n2, Y[:, 0], Y[:, 1], Y[:, 2], l2)
        return out

    return fun, batch


def _with_lambda(G: _General, x, band) -> np.ndarray:
    """Append log λ² = log sup Z of the (stabilising) compensator that χ(x) defines."""
    chi = _chi_from(x, G.N)
    sig, rho = G.dioph(chi)
    lo, hi = band
    with np.errstate(all="ignore"):
        Z = G.Z(1j * np.logspace(np.log10(lo), np.log10(hi), 200), sig, rho, chi)
    zmax = float(np.max(Z)) if np.all(np.isfinite(Z)) and np.max(Z) > 0 else 1.0
    return np.concatenate([x, [np.log(zmax)]])


def _accept(G: _General, x, band):
    chi = _chi_from(x[:-1], G.N)
    sig, rho = G.dioph(chi)
    lam = float(np.sqrt(np.exp(x[-1])))
    dev, res = G.certificate(sig, rho, chi, lam, band)
    ok = dev <= _EQ_DEV_TOL and res <= _EQ_RES_TOL and bool(np.all(np.roots(chi).real < 0))
    return ok, (sig, rho, chi, lam, dev, res)


def _polish(G: _General, x, data, band, max_nfev: int):
    """One more Levenberg–Marquardt run on points spread over the certificate's whole grid.

    The search's points cover the band of the data's roots; the certificate's grid
    reaches two decades beyond, where Z is an extrapolation of the fit (a fit exact
    to 1e-13 on the points left max |Z/λ² − 1| = 2.4e-9 at 7·10³ rad/s on S&P's
    Example 2.11).  Kept only if the certificate improves and χ stays Hurwitz.
    """
    lo, hi = band
    pts = 1j * np.logspace(np.log10(lo) - 2, np.log10(hi) + 2, 4 * (G.N + 1)) * 1.0137
    sol = _lm(G, x, pts, max_nfev)
    ok, new = _accept(G, sol.x, band)
    if ok and new[4] < data[4]:
        return sol.x, new, int(sol.nfev)
    return x, data, int(sol.nfev)


def _shift_track(Psi, Phi, w, on, G0: _General, eps0: float, pts, band, max_nfev, steps=3):
    """Stable equalizer of the ε-shifted problem (γ start), continued to ε = 0; None if lost."""
    G = _General(Psi, Phi, w, on, scale=G0.scale, eps=eps0 * G0.scale)
    x = None
    for r in list(_gamma_starts(G))[:2]:
        sol = _lm(G, _with_lambda(G, _params_from_roots(r), band), pts, max_nfev)
        if _accept(G, sol.x, band)[0]:
            x = sol.x
            break
    if x is None:
        return None, 0
    nfev = 0
    path = list(eps0 * 10.0 ** (-np.arange(1, 3 * steps + 1) / steps)) + [0.0]
    for e in path:
        Ge = G0 if e == 0 else _General(Psi, Phi, w, on, scale=G0.scale, eps=e * G0.scale)
        sol = _lm(Ge, x, pts, max_nfev)
        nfev += int(sol.nfev)
        if not _accept(Ge, sol.x, band)[0]:
            return None, nfev
        x = sol.x
    return x, nfev


def _gamma_starts(G: _General):
    """Closed-loop roots of ``|λ| = ∞`` (Remark 1 of §3.2.1 of [Thesis]_): the Hurwitz roots of γ.

    γ has deg χ + 1 Hurwitz roots; one start drops each of them (largest first;
    a dropped complex pair is replaced by one real root of its modulus).
    """
    try:
        q, _ = spectral_factor(G.gamma)
    except ValueError:
        return
    r = np.roots(q)
    r = r[np.argsort(-np.abs(r))]
    seen = set()
    for k in range(r.size):
        c = r[k]
        rest = np.delete(r, k)
        if abs(c.imag) > 1e-9 * abs(c):
            j = int(np.argmin(np.abs(rest - np.conj(c))))
            rest = np.concatenate([np.delete(rest, j), [-abs(c)]])
        cand = _stable_roots(rest, G.N)
        if cand is None:
            continue
        key = tuple(np.round(np.sort_complex(cand), 9))
        if key not in seen:
            seen.add(key)
            yield cand


def _random_start(G: _General, rng, band) -> np.ndarray:
    lo, hi = band
    N = G.N
    out = []
    if N % 2:
        out.append(-np.exp(rng.uniform(np.log(lo), np.log(hi))))
    for _ in range(N // 2):
        om = np.exp(rng.uniform(np.log(lo), np.log(hi)))
        z = np.exp(rng.uniform(np.log(0.05), np.log(2.0)))
        if z < 1:
            c = om * (-z + 1j * np.sqrt(1 - z * z))
            out += [c, np.conj(c)]
        else:
            out += [-om * (z - np.sqrt(z * z - 1)), -om * (z + np.sqrt(z * z - 1))]
    return np.array(out)


def _slycot_start(num, den, w, on, G: _General):
    """Closed-loop roots of slycot's H∞ design of the ε-shifted problem (scaled), or None."""
    try:
        from .hinf import HAVE_SLYCOT, mixsyn_closed_loop
    except ImportError:   # pragma: no cover - hinf is part of the package
        return None
    if not HAVE_SLYCOT:
        return None
    eps = 1e-3 * G.scale if G.structure().axis else 0.0
    try:
        chi = mixsyn_closed_loop(num, den, w, eps, on=on)
    except (FlexsymError, ValueError, ArithmeticError, np.linalg.LinAlgError):
        return None
    r = np.roots(chi) / G.scale
    return _stable_roots(r, G.N)


def _progress(progress, total):
    if progress is None or progress is False:
        return lambda k, kind: None, lambda: None
    if callable(progress):
        return (lambda k, kind: progress(k, total, kind)), (lambda: None)
    from tqdm import tqdm

    bar = tqdm(total=total, unit="start", leave=False, mininterval=0.5, dynamic_ncols=True,
               desc="equalizer search")

    def step(k, kind):
        bar.n = k
        bar.set_postfix_str(kind, refresh=False)
        bar.refresh()

    return step, bar.close


def mixed_sensitivity_structure(num, den, weights: Weights, *, on: str = "T") -> MixedStructure:
    """The reduced data and the degrees of the general mixed-sensitivity problem.

    Parameters
    ----------
    num, den : array_like
        Plant numerator and denominator, descending powers of s (proper: deg num ≤ deg den).
    weights : Weights
        V = α₁/β₁ and the second weight α₂/β₂ (W on T, or W_u on CS).
    on : {"T", "KS"}
        Whether the second weight multiplies T or C·S.

    Returns
    -------
    MixedStructure
        N₁/D₁ = VΦ and N₂/D₂ = WΨ (W_uΦ) reduced, the compensator order and deg χ.

    Raises
    ------
    AssumptionError
        When the general method does not apply (the message says which condition fails).

    Examples
    --------
    Skogestad & Postlethwaite's Example 2.11: the performance weight's pole at −10⁻³
    is not a plant pole, so it becomes a compensator pole (D₁ = s + 10⁻³) and
    the optimal compensator has order n + 1 − 1 = 3 (generalized plant of order 4):

    >>> Pd = np.polymul([10, 1], np.polymul([0.05, 1], [0.05, 1]))
    >>> st = mixed_sensitivity_structure([200.0], Pd, Weights([1 / 1.5, 10], [1, 1e-3], [1.0], [1.0]),
    ...                                  on="KS")
    >>> st.D1, st.order, st.chi_degree
    (array([1.   , 0.001]), 3, 6)

    The reduction leaves the rational function unchanged, VΦ = N₁/D₁:

    >>> s = 0.3 + 2.0j
    >>> V = (s / 1.5 + 10) / (s + 1e-3)
    >>> bool(np.isclose(np.polyval(st.N1, s) / np.polyval(st.D1, s), V * np.polyval(Pd, s) / Pd[0]))
    True
    """
    return _General(num, den, weights, on).structure()


class MixedBounds(NamedTuple):
    """Lower bounds on the optimal λ of a mixed-sensitivity problem."""

    lower_bound: float        # the largest of the two below
    pointwise: float          # sup_ω of the pointwise minimum over S (S + T = 1)
    omega_pointwise: float    # where it is attained (inf for ω → ∞)
    interpolation: float      # Nevanlinna–Pick bound from the RHP poles and zeros (0 if none)


def _pick_bound(points) -> float:
    """min ‖F‖∞ over F ∈ H∞ (2×1, open RHP) with x_i F(s_i) = y_i: √λ_max(P₀⁻¹P₁) (Pick).

    P₀ = [x_i x_jᴴ/(s_i + s̄_j)], P₁ = [y_i ȳ_j/(s_i + s̄_j)]; ‖F‖∞ ≤ γ implies
    γ²P₀ − P₁ ⪰ 0 (the kernel (γ² − F(s)F(w)ᴴ)/(s + w̄) is positive), so the
    largest generalized eigenvalue bounds γ² from below.
    """
    if not points:
        return 0.0
    s = np.array([p[0] for p in points], complex)
    X = np.array([p[1] for p in points], complex)
    y = np.array([p[2] for p in points], complex)
    den = s[:, None] + np.conj(s)[None, :]
    P0 = (X @ X.conj().T) / den
    P1 = np.outer(y, y.conj()) / den
    ev, U = np.linalg.eigh(0.5 * (P0 + P0.conj().T))
    keep = ev > 1e-12 * max(ev.max(), 1e-300)
    if not np.any(keep):
        return 0.0
    T = U[:, keep] / np.sqrt(ev[keep])
    M = T.conj().T @ P1 @ T
    return float(np.sqrt(max(0.0, np.linalg.eigvalsh(0.5 * (M + M.conj().T)).max())))


def _bounds(G: _General) -> MixedBounds:
    pw2, om = _pointwise_sup(G.N1, G.N2, G.Psip, G.Phip)
    pw = float(np.sqrt(max(pw2, 0.0)))
    rN1, rN2 = _roots(G.N1), _roots(G.N2)
    pts = []
    e1, e2 = np.array([1.0, 0.0]), np.array([0.0, 1.0])
    rhp = lambda p: [r for r in np.unique(np.round(_roots(p), 10))  # noqa: E731
                     if r.real > AXIS_TOL * max(1.0, abs(r))]
    for z in rhp(G.Psip):       # S(z) = 1: VS(z) = V(z); W T(z) = 0 if N₂(z) = 0
        pts.append((z, e1, np.polyval(G.N1, z) / np.polyval(G.Phip, z)))
        if _near(z, rN2):
            pts.append((z, e2, 0.0))
    for p in rhp(G.Phip):       # T(p) = 1: W T(p) = W(p); VS(p) = 0 if N₁(p) = 0
        pts.append((p, e2, np.polyval(G.N2, p) / np.polyval(G.Psip, p)))
        if _near(p, rN1):
            pts.append((p, e1, 0.0))
    ip = _pick_bound(pts)
    return MixedBounds(max(pw, ip), pw, om * G.scale if np.isfinite(om) else np.inf, ip)


def mixed_sensitivity_bounds(num, den, weights: Weights, *, on: str = "T") -> MixedBounds:
    """Lower bounds on min over stabilising C of sup_ω ``(|VS|² + |WT|²)^(1/2)`` (or with W_u C S).

    Two bounds, each valid for every stabilising compensator:

    * pointwise: S + T = 1 at every frequency, so ``|VS|² + |W_eff T|² ≥
      |V|²|W_eff|²/(|V|² + |W_eff|²)`` (W_eff = W, or W_u/P); its supremum over ω is
      λ₀² of (3.24) of [Thesis]_ (η/γ with the reduced data), computed exactly at
      the critical points in u = ω²;
    * interpolation (Nevanlinna–Pick): at an open-RHP plant zero z, S(z) = 1, so the
      stable F = [VS; W_eff T] has VS(z) = V(z) (and W T(z) = 0); at an open-RHP plant
      pole p, T(p) = 1; the smallest ‖F‖∞ meeting these values is the Pick bound.

    Parameters
    ----------
    num, den : array_like
        Plant, descending powers of s.
    weights : Weights
        V and the second weight.
    on : {"T", "KS"}
        Whether the second weight multiplies T or C·S.

    Returns
    -------
    MixedBounds
        ``lower_bound`` (the larger one), ``pointwise`` (with the frequency where it is
        attained) and ``interpolation``.

    Examples
    --------
    P = (1 − s)/((s + 1)(0.1s + 1)) has the RHP zero z = 1, where S(1) = 1: any
    stabilising C has ‖VS‖∞ ≥ ``|V(1)|`` (maximum modulus), which the Pick bound reproduces
    for a single interpolation point:

    >>> w = Weights([0.5, 1.0], [1.0, 1e-2], [0.2], [1.0])
    >>> b = mixed_sensitivity_bounds([-1.0, 1.0], np.polymul([1, 1], [0.1, 1]), w, on="KS")
    >>> bool(np.isclose(b.interpolation, abs((0.5 + 1) / (1 + 1e-2))))
    True

    The pointwise bound is the supremum of ``|V|²|W_eff|²/(|V|² + |W_eff|²)``, W_eff = W_u/P:

    >>> s = 1j * np.logspace(-4, 4, 20001)
    >>> V = (0.5 * s + 1) / (s + 1e-2)
    >>> Weff = 0.2 * (s + 1) * (0.1 * s + 1) / (1 - s)
    >>> grid = np.sqrt(np.max(np.abs(V * Weff)**2 / (np.abs(V)**2 + np.abs(Weff)**2)))
    >>> bool(b.pointwise >= grid), bool(np.isclose(b.pointwise, grid, rtol=1e-5))
    (True, True)

    Here it is approached as ω → ∞, where W_eff → ∞ and the bound tends to ``|V(∞)|`` = 0.5:

    >>> b.omega_pointwise, round(b.pointwise, 12)
    (inf, 0.5)
    """
    return _bounds(_General(num, den, weights, on))


def mixed_sensitivity(num, den, weights: Weights, *, on: str = "T", starts: int = 20, seed: int = 0,
                      all_starts: bool = False, max_nfev: int = 200, slycot: bool = False,
                      progress=None, notes: tuple[str, ...] = ()) -> MinimaxResult:
    """The optimal compensator of the SISO mixed-sensitivity problem, by the polynomial equalizer method.

    Minimises ``sup_ω |V S|² + |W T|²`` (``on="T"``) or ``sup_ω |V S|² + |W_u C S|²``
    (``on="KS"``) over all stabilising compensators C = ρ/σ of any proper plant —
    unstable, non-minimum-phase, with poles and zeros on the imaginary axis — for
    weights that make both blocks proper (W may be improper, as (3.26) of
    [Thesis]_; an improper W·P or W_u makes the compensator strictly proper).
    λ is the H∞ norm of the stacked [VS; WT] (or [VS; W_u CS]).

    The problem is reduced as in :class:`MixedStructure` to the thesis's setting
    on an augmented plant (assumption d) then holds by construction); the
    stabilising equalizer (3.20) is found by the parametrization of §3.2.3 —
    χ a free Hurwitz polynomial, (σ'', ρ'') from the Diophantine equation,
    Levenberg–Marquardt on ``Z(jω_k) = λ²`` at 2(deg χ + 1) frequencies — from
    starting points built from the problem (see Notes).  The result is certified
    as in :func:`equalizer_certificate` (flatness of Z on a dense grid and the
    polynomial identity) and carries the lower bounds of
    :func:`mixed_sensitivity_bounds`.  Work is bounded: at most ``starts``
    random starts of ``max_nfev`` evaluations after the structured ones.

    Parameters
    ----------
    num, den : array_like
        Plant numerator and denominator, descending powers of s (proper).
    weights : Weights
        V = α₁/β₁ and the second weight α₂/β₂.
    on : {"T", "KS"}
        Whether the second weight multiplies T or C·S.
    starts : int
        Number of random starts after the structured ones (≥ 0).
    seed : int
        Seed of the random starts (the result is reproducible).
    all_starts : bool
        Run every start (to measure the fraction that converge) instead of
        returning the first stable equalizer.
    max_nfev : int
        Solver budget per start (and per continuation step).
    slycot : bool
        Also start from slycot's H∞ design of the ε-shifted problem, when slycot
        is installed and applies.  Off by default: SB10AD's γ-iteration can run
        without end on a badly scaled problem (Example 3.3 with τ₁ = τ₂ = 10⁻³),
        which no timeout can interrupt in-process.
    progress : None, bool or callable
        True draws a tqdm bar on stderr; a callable gets ``(k, total, kind)``.
    notes : tuple of str
        Remarks to carry into the result (used by :func:`minimax_design`).

    Returns
    -------
    MinimaxResult
        The compensator ρ/σ (σ monic), λ, χ = Φσ + Ψρ and its roots, the
        certificate, ``lower_bound``, and ``starts_tried`` / ``starts_converged``.

    Raises
    ------
    AssumptionError
        When the problem is outside the method (singular, an axis root of γ, a
        degenerate coincidence of weight poles with plant roots).
    RuntimeError
        When no start reaches a certified stable equalizer.

    Notes
    -----
    Starting points, in this order: (1) the Hurwitz roots of γ (the closed loop
    for ``|λ| = ∞``, Remark 1 of §3.2.1), one root dropped (two variants first, the
    others after (2)); (2) for problems with
    imaginary-axis roots, the stable equalizer of the problem shifted by
    ε = (0.03, 0.1, 0.3)·ω_s (every axis root r → r − ε) from (1), continued to ε = 0;
    (3) with ``slycot=True``, the closed loop of slycot's H∞ compensator of the (ε-shifted) problem;
    (4) random closed-loop poles log-uniform over the band of the data's roots.
    All work in the frequency scaled by ω_s, the geometric mean of the data's
    root magnitudes, so the starts scale with the plant and the weights.

    Examples
    --------
    Skogestad & Postlethwaite's Example 2.11 (S/KS design, KS weight 1): the optimum
    λ ≈ 1.3659 (mixsyn's γ), a certified stable equalizer:

    >>> Pd = np.polymul([10, 1], np.polymul([0.05, 1], [0.05, 1]))
    >>> w = Weights([1 / 1.5, 10], [1, 1e-3], [1.0], [1.0])
    >>> r = mixed_sensitivity([200.0], Pd, w, on="KS")
    >>> round(r.lam, 6), r.converged, r.stable
    (1.365925, True, True)

    Independently of the solver: ``|VS|² + |W_u CS|² = λ²`` on a grid it never saw,
    and χ = Φσ + Ψρ is the closed loop:

    >>> s = 1j * np.geomspace(3.3e-5, 7.1e3, 997)
    >>> P, C = 200.0 / np.polyval(Pd, s), np.polyval(r.rho, s) / np.polyval(r.sigma, s)
    >>> S = 1 / (1 + P * C)
    >>> Z = np.abs(w.V(s) * S)**2 + np.abs(C * S)**2   # flat to the certificate's ~5e-10
    >>> bool(np.max(np.abs(Z / r.lam**2 - 1)) < 1e-8)
    True
    >>> chi = np.polyadd(np.polymul(Pd, r.sigma), 200 * r.rho) / Pd[0]   # Φ made monic
    >>> bool(np.allclose(chi, r.chi, rtol=1e-12, atol=0))
    True
    >>> bool(r.lower_bound <= r.lam)
    True
    """
    from ._validate import integer

    starts = integer(starts, "starts", 0, 100000)
    seed = integer(seed, "seed", 0)
    max_nfev = integer(max_nfev, "max_nfev", 1, 10**6)
    G = _General(num, den, weights, on)
    band = G.band()
    pts = 1j * np.logspace(np.log10(band[0]), np.log10(band[1]), 2 * (G.N + 1)) * 1.0137
    bounds = _bounds(G)
    st = G.structure()
    rng = np.random.default_rng(seed)
    gamma = [("gamma", r) for r in _gamma_starts(G)]
    plan = gamma[:2] + ([("shift", e) for e in (0.03, 0.1, 0.3)] if st.axis else []) + gamma[2:]
    if slycot:
        plan.append(("slycot", None))
    plan += [("random", None)] * starts
    step, close = _progress(progress, len(plan))
    tried = conv = nfev = 0
    best = first = None
    try:
        for k, (kind, item) in enumerate(plan):
            step(k, kind)
            if kind == "shift":
                x, nf = _shift_track(num, den, weights, on, G, item, pts, band, max_nfev)
                nfev += nf
                tried += 1
                if x is None:
                    continue
                ok, data = _accept(G, x, band)
            else:
                if kind == "gamma":
                    r0 = item
                elif kind == "slycot":
                    r0 = _slycot_start(num, den, weights, on, G)
                    if r0 is None:
                        continue
                else:
                    r0 = _random_start(G, rng, band)
                sol = _lm(G, _with_lambda(G, _params_from_roots(r0), band), pts, max_nfev)
                nfev += int(sol.nfev)
                tried += 1
                x = sol.x
                ok, data = _accept(G, x, band)
            if best is None or data[4] < best[1][4]:
                best = (x, data, kind)
            if ok:
                conv += 1
                if first is None:
                    first = (x, data, kind)
                    if not all_starts:
                        break
        step(len(plan), "done")
    finally:
        close()
    if first is None:
        raise RuntimeError(f"no stable equalizer found from {tried} starts (best max deviation "
                           f"{best[1][4]:.3g})" if best else "no start could be evaluated")
    x, data, kind = first
    x, data, nf = _polish(G, x, data, band, max_nfev)
    nfev += nf
    sig, rho, chi, lam, dev, res = data
    return _general_result(G, x, sig, rho, lam, dev, res, kind, nfev, bounds, tried, conv, notes)


def _general_result(G: _General, x, sig2, rho2, lam, dev, res, kind, nfev, bounds, tried, conv, notes):
    un = lambda p: _scale_poly(p, 1.0 / G.scale)  # noqa: E731
    sigma = un(polymul(G.D1, sig2))
    rho = un(polymul(G.D2, rho2))
    Psi, Phi = G.Psi0, G.Phi0
    lead = sigma[0]
    sigma, rho = sigma / lead, rho / lead
    chi = polyadd(polymul(Phi, sigma), polymul(Psi, rho))
    poles = np.roots(chi)
    stable = bool(np.all(poles.real < 0))
    conv_ok = bool(dev <= _EQ_DEV_TOL and res <= _EQ_RES_TOL)
    extra = list(notes)
    if lam < bounds.lower_bound * (1 - 1e-8):
        extra.append(f"λ = {lam:.10g} is below the lower bound {bounds.lower_bound:.10g}: "
                     "a numerical inconsistency")
    return MinimaxResult(float(lam), sigma, rho, chi, poles, stable, dev, res, conv_ok,
                         f"general mixed sensitivity ({kind} start)", int(nfev), np.asarray(x),
                         lower_bound=bounds.lower_bound, starts_tried=tried, starts_converged=conv,
                         on=G.on, notes=tuple(extra))
