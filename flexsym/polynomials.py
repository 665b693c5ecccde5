"""Univariate polynomial toolkit for the minimax design of §3.2 of [Thesis]_.

Conventions: a polynomial is a 1-D array of real coefficients in **descending**
powers of s (the python-control / :func:`numpy.polyval` convention).

* :func:`adjoint` — the para-Hermitian adjoint p*(s) = p(−s) used throughout
  (3.23)–(3.28);
* :func:`split_by_axis` — Φ = g Φ₋ Φ₀ Φ₊ (open LHP / imaginary axis / open RHP)
  of §3.2.1, with the tolerance rule stated there;
* :func:`spectral_factor` — q with q q* = p, q Hurwitz, for a para-Hermitian p
  without imaginary-axis roots, with a residual certificate;
* :func:`sylvester` — the (2n−1)×(2n−1) matrix S(Φ, Ψ) of (3.33);
* :func:`solve_diophantine` — σ, ρ of χ = Φσ + Ψρ (3.29) by (3.32)/(3.34);
* :func:`sylvester_report` — Lemma 3.2 made quantitative: S is singular iff Φ, Ψ
  share a root; the condition number and the smallest root distance are reported.

Exact arithmetic (SymPy) is used by :func:`sylvester_exact` for Lemma 3.2 on
rational data; everything else is float64 with residual checks.

References
----------
.. [Thesis] ``shared/seeds/000_42def49a44f32580.txt``, §3.2.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = [
    "as_poly",
    "adjoint",
    "polymul",
    "polyadd",
    "is_para_hermitian",
    "AxisSplit",
    "split_by_axis",
    "spectral_factor",
    "sylvester",
    "sylvester_exact",
    "solve_diophantine",
    "SylvesterReport",
    "sylvester_report",
    "cancel_common_roots",
    "AXIS_TOL",
]

AXIS_TOL = 1e-7
"""Default relative tolerance of the imaginary-axis test: a root r is on the axis
when |Re r| ≤ AXIS_TOL·max(1, |r|).  Roots of a float64 polynomial with a root of
multiplicity k carry an error ~ ε^{1/k}|r| (ε = 2.2e-16); 1e-7 accepts double roots
(error ~1.5e-8) and rejects the closest genuine off-axis roots of the plants here
(|Re r|/|r| ≥ 1e-3)."""


def as_poly(p) -> np.ndarray:
    """Float64 coefficient array (descending powers), leading zeros stripped."""
    a = np.atleast_1d(np.asarray(p, dtype=float))
    if a.ndim != 1 or a.size == 0:
        raise ValueError("a polynomial is a non-empty 1-D coefficient sequence")
    if not np.all(np.isfinite(a)):
        raise ValueError("polynomial coefficients must be finite")
    nz = np.flatnonzero(a)
    return a[nz[0]:].copy() if nz.size else np.zeros(1)


def adjoint(p) -> np.ndarray:
    """Para-Hermitian adjoint p*(s) = p(−s) (§3.2.1 of [Thesis]_).

    Examples
    --------
    >>> adjoint([1.0, 2.0, 3.0])          # s² + 2s + 3  ->  s² − 2s + 3
    array([ 1., -2.,  3.])
    >>> s = 0.7j; p = [2.0, -1.0, 0.5, 4.0]
    >>> bool(np.isclose(np.polyval(adjoint(p), s), np.polyval(p, -s)))
    True
    """
    a = as_poly(p)
    deg = a.size - 1
    signs = (-1.0) ** (deg - np.arange(a.size))
    return a * signs


def polymul(*ps) -> np.ndarray:
    """Product of polynomials."""
    out = np.ones(1)
    for p in ps:
        out = np.polymul(out, as_poly(p))
    return out


def polyadd(*ps) -> np.ndarray:
    """Sum of polynomials."""
    out = np.zeros(1)
    for p in ps:
        out = np.polyadd(out, as_poly(p))
    return as_poly(out)


def is_para_hermitian(p, rtol: float = 1e-12) -> bool:
    """True if p* = p within ``rtol`` relative to max |coefficient| (only even powers)."""
    a = as_poly(p)
    return bool(np.max(np.abs(a - adjoint(a))) <= rtol * np.max(np.abs(a)))


@dataclass(frozen=True)
class AxisSplit:
    """p = gain · minus · zero · plus with monic factors (§3.2.1 of [Thesis]_)."""

    gain: float
    minus: np.ndarray   # roots in the open LHP
    zero: np.ndarray    # roots on the imaginary axis
    plus: np.ndarray    # roots in the open RHP
    tol: float

    @property
    def degrees(self) -> tuple[int, int, int]:
        """(n₋, n₀, n₊)."""
        return (self.minus.size - 1, self.zero.size - 1, self.plus.size - 1)


def _from_roots(roots) -> np.ndarray:
    return np.real_if_close(np.poly(np.asarray(roots, dtype=complex)), tol=1e6).real \
        if len(roots) else np.ones(1)


def split_by_axis(p, tol: float = AXIS_TOL) -> AxisSplit:
    """Factor p = g Φ₋ Φ₀ Φ₊ into open-LHP, imaginary-axis and open-RHP parts.

    Tolerance rule: a computed root r is on the imaginary axis when
    |Re r| ≤ ``tol``·max(1, |r|) (see :data:`AXIS_TOL`); its real part is then
    set to zero (conjugate pairs kept).  Each factor is monic with real
    coefficients.

    Examples
    --------
    >>> sp = split_by_axis([1.0, 1.0, 17.24, 17.24, 0.0])   # s (s+1)(s²+17.24)
    >>> sp.degrees
    (1, 3, 0)
    >>> bool(np.allclose(polymul(sp.gain, sp.minus, sp.zero, sp.plus), [1, 1, 17.24, 17.24, 0]))
    True
    """
    a = as_poly(p)
    if a.size == 1:
        return AxisSplit(float(a[0]), np.ones(1), np.ones(1), np.ones(1), tol)
    r = np.roots(a)
    on = np.abs(r.real) <= tol * np.maximum(1.0, np.abs(r))
    r0 = 1j * r[on].imag
    return AxisSplit(float(a[0]), _from_roots(r[(~on) & (r.real < 0)]), _from_roots(r0),
                     _from_roots(r[(~on) & (r.real > 0)]), tol)


def spectral_factor(p, tol: float = AXIS_TOL) -> tuple[np.ndarray, float]:
    """Hurwitz q with q q* = p for a para-Hermitian p (p(jω) > 0 or < 0 on the axis).

    Returns ``(q, residual)`` where residual = ‖q q* − p‖∞ / ‖p‖∞ is the
    certificate (≈ machine precision × the conditioning of the roots).  The
    leading coefficient of q is positive; p = q q* fixes |q(0)|.  Raises
    ValueError if p is not para-Hermitian or has imaginary-axis roots (then no
    strictly Hurwitz factor exists).

    Examples
    --------
    >>> q, res = spectral_factor([1.0, 0.0, 0.0, 0.0, 1.0])   # 1 + s⁴
    >>> np.round(q, 12), res < 1e-14
    (array([1.        , 1.41421356, 1.        ]), True)
    """
    a = as_poly(p)
    if not is_para_hermitian(a, 1e-10):
        raise ValueError("spectral_factor: p is not para-Hermitian (p(−s) ≠ p(s))")
    deg = a.size - 1
    r = np.roots(a)
    if np.any(np.abs(r.real) <= tol * np.maximum(1.0, np.abs(r))):
        raise ValueError("spectral_factor: p has roots on the imaginary axis")
    left = r[r.real < 0]
    if left.size * 2 != deg:
        raise ValueError("spectral_factor: roots are not in ± pairs")
    q0 = _from_roots(left)
    # p = c q0 q0*, c = a0 / lead(q0 q0*) = a0 (−1)^{deg/2}
    c = a[0] * (-1.0) ** (deg // 2)
    if c <= 0:
        raise ValueError("spectral_factor: p is negative on the imaginary axis (use −p)")
    q = np.sqrt(c) * q0
    res = float(np.max(np.abs(polymul(q, adjoint(q)) - a)) / np.max(np.abs(a)))
    return q, res


def sylvester(Phi, Psi) -> np.ndarray:
    """The (2n−1)×(2n−1) matrix S(Φ, Ψ) of (3.33) of [Thesis]_.

    Φ = s^n + a₁s^{n−1} + … + a_n must be monic of degree n ≥ 1 and
    Ψ = b₁s^{n−1} + … + b_n of degree ≤ n − 1 (a strictly proper plant; pad
    with leading zeros).  Column j < n−1 holds (a_0=1, a_1, …, a_n) shifted
    down by j; column n−1+k holds (b₁, …, b_n) shifted down by k.  With
    σ = s^{n−1} + n₁s^{n−2} + …, ρ = m₁s^{n−1} + … and
    χ = s^{2n−1} + d₁s^{2n−2} + …, (3.29) reads S G = W (3.32) with
    G = (n₁…n_{n−1}, m₁…m_n) and W = (d₁−a₁, …, d_n−a_n, d_{n+1}, …, d_{2n−1}).
    """
    a = as_poly(Phi)
    n = a.size - 1
    if n < 1 or a[0] != 1.0:
        raise ValueError("sylvester: Φ must be monic of degree ≥ 1")
    b = as_poly(Psi)
    if b.size - 1 > n - 1:
        raise ValueError("sylvester: deg Ψ must be < deg Φ (strictly proper plant)")
    b = np.concatenate([np.zeros(n - b.size), b])  # b₁..b_n
    N = 2 * n - 1
    S = np.zeros((N, N))
    for j in range(n - 1):      # row i is the coefficient of s^{2n-2-i}
        S[j:j + n + 1, j] = a   # a_0 = 1 multiplies the coefficient n_j ... (shifted)
    for k in range(n):
        S[k:k + n, n - 1 + k] = b
    return S


def sylvester_exact(Phi, Psi):
    """S(Φ, Ψ) of (3.33) as a SymPy Matrix (entries exact: ints, Rationals, symbols)."""
    import sympy as sp

    a = [sp.sympify(c) for c in Phi]
    b = [sp.sympify(c) for c in Psi]
    n = len(a) - 1
    if n < 1 or a[0] != 1 or len(b) > n:
        raise ValueError("sylvester_exact: Φ monic of degree n ≥ 1, deg Ψ ≤ n − 1")
    b = [sp.Integer(0)] * (n - len(b)) + b
    N = 2 * n - 1
    S = sp.zeros(N, N)
    for j in range(n - 1):
        for i, c in enumerate(a):
            S[j + i, j] = c
    for k in range(n):
        for i, c in enumerate(b):
            S[k + i, n - 1 + k] = c
    return S


def solve_diophantine(Phi, Psi, chi) -> tuple[np.ndarray, np.ndarray]:
    """σ (monic, degree n−1) and ρ (degree ≤ n−1) with Φσ + Ψρ = χ, eqs. (3.29)–(3.34).

    χ must be monic of degree 2n − 1.  Raises ValueError when S(Φ, Ψ) is
    numerically singular (Lemma 3.2: Φ, Ψ not coprime).

    Examples
    --------
    >>> sig, rho = solve_diophantine([1, 0, 0], [1.0], [1, 3, 3, 1])   # 1/s², χ = (s+1)³
    >>> sig, rho
    (array([1., 3.]), array([3., 1.]))
    """
    a = as_poly(Phi)
    n = a.size - 1
    c = as_poly(chi)
    if c.size - 1 != 2 * n - 1 or c[0] != 1.0:
        raise ValueError("solve_diophantine: χ must be monic of degree 2n − 1")
    if n == 1:
        # σ = 1, ρ = (χ − Φ)/Ψ with Ψ a constant
        b = as_poly(Psi)
        return np.ones(1), np.array([(c[-1] - a[-1]) / b[-1]])
    S = sylvester(a, Psi)
    rep = sylvester_report(a, Psi)
    if rep.cond > 1e14:
        raise ValueError(f"solve_diophantine: S(Φ, Ψ) is singular to working precision "
                         f"(cond = {rep.cond:.2e}); Φ and Ψ are not coprime (Lemma 3.2)")
    W = np.concatenate([c[1:n + 1] - a[1:], c[n + 1:]])
    G = np.linalg.solve(S, W)
    return np.concatenate([[1.0], G[:n - 1]]), G[n - 1:]


@dataclass(frozen=True)
class SylvesterReport:
    """Lemma 3.2 quantified for one pair (Φ, Ψ)."""

    cond: float            # 2-norm condition number of S
    smallest_sv: float     # σ_min(S)
    root_distance: float   # min |φ_i − ψ_j| over roots of Φ and Ψ (inf if Ψ constant)
    singular: bool         # cond > 1/(n·ε): singular to working precision


def sylvester_report(Phi, Psi) -> SylvesterReport:
    """Condition number of S(Φ, Ψ) and the smallest distance between roots of Φ and Ψ.

    Lemma 3.2 of [Thesis]_: S is nonsingular ⟺ Φ, Ψ coprime.  Quantitatively,
    σ_min(S) → 0 as two roots approach each other (linearly in their
    distance for simple roots), so the condition number is the
    working-precision measure of "how coprime".
    """
    S = sylvester(Phi, Psi)
    sv = np.linalg.svd(S, compute_uv=False) if S.size else np.ones(1)
    cond = float(sv[0] / sv[-1]) if sv[-1] > 0 else float("inf")
    rp = np.roots(as_poly(Phi))
    b = as_poly(Psi)
    rq = np.roots(b) if b.size > 1 else np.zeros(0)
    dist = float(np.min(np.abs(rp[:, None] - rq[None, :]))) if rq.size and rp.size else float("inf")
    return SylvesterReport(cond, float(sv[-1]), dist, cond > 1.0 / (S.shape[0] * np.finfo(float).eps))


def cancel_common_roots(num, den, tol: float = 1e-6) -> tuple[np.ndarray, np.ndarray]:
    """Remove roots common to ``num`` and ``den`` (|r_n − r_d| ≤ tol·max(1, |r|)).

    Used to form V·S = α₁Φσ/(β₁χ) with the imaginary-axis factor Φ₀ of β₁
    cancelled exactly as in (3.28).  Leading coefficients are kept.
    """
    n, d = as_poly(num), as_poly(den)
    rn, rd = list(np.roots(n)) if n.size > 1 else [], list(np.roots(d)) if d.size > 1 else []
    keep_n = []
    for r in rn:
        j = next((k for k, q in enumerate(rd) if abs(q - r) <= tol * max(1.0, abs(r))), None)
        if j is None:
            keep_n.append(r)
        else:
            rd.pop(j)
    return n[0] * _from_roots(keep_n), d[0] * _from_roots(rd)
