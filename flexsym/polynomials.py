"""Univariate polynomial toolkit for the minimax design of §3.2 of [Thesis]_.

Conventions: a polynomial is a 1-D array of real coefficients in **descending**
powers of s (the python-control / ``numpy.polyval`` convention).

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
when ``|Re r| ≤ AXIS_TOL·max(1, |r|)``.  Roots of a float64 polynomial with a root of
multiplicity k carry an error ~ ``ε^{1/k}·|r|`` (ε = 2.2e-16); 1e-7 accepts double roots
(error ~1.5e-8) and rejects the closest genuine off-axis roots of the plants here
(``|Re r|/|r| ≥ 1e-3``)."""


def as_poly(p) -> np.ndarray:
    """Float64 coefficient array (descending powers), leading zeros stripped.

    Parameters
    ----------
    p : array_like
        Real coefficients in descending powers of s (a scalar is a constant).

    Returns
    -------
    numpy.ndarray
        A new 1-D float array whose first entry is nonzero (``[0.]`` for the zero
        polynomial).  Raises ``ValueError`` for an empty, non-1-D or non-finite input.

    Examples
    --------
    Leading zeros are dropped, the polynomial is unchanged: s² − 3s + 2 vanishes at
    its roots 1 and 2 either way.

    >>> p = as_poly([0, 0, 1, -3, 2])
    >>> p
    array([ 1., -3.,  2.])
    >>> np.polyval(p, [1.0, 2.0]), bool(np.polyval([0, 0, 1, -3, 2], 0.5) == np.polyval(p, 0.5))
    (array([0., 0.]), True)
    """
    a = np.asarray(p, dtype=float)
    if a.ndim == 0:
        a = a.reshape(1)
    if a.ndim != 1 or a.size == 0:
        raise ValueError("a polynomial is a non-empty 1-D coefficient sequence")
    if not np.isfinite(a).all():
        raise ValueError("polynomial coefficients must be finite")
    return _stripped(a).copy()


def _stripped(a: np.ndarray) -> np.ndarray:
    """``a`` (1-D, non-empty) without its leading zeros, ``[0.]`` if all vanish; no checks, no copy.

    The one place :func:`as_poly`, :func:`polymul` and the minimax residuals' ``_conv`` strip.
    """
    if a[0] != 0.0:  # the common case, without searching for the first nonzero
        return a
    nz = np.flatnonzero(a)
    return a[nz[0]:] if nz.size else np.zeros(1)


def adjoint(p) -> np.ndarray:
    """Para-Hermitian adjoint p*(s) = p(−s) (§3.2.1 of [Thesis]_).

    Parameters
    ----------
    p : array_like
        Real coefficients, descending powers.

    Returns
    -------
    numpy.ndarray
        The coefficients of p(−s): the coefficient of s^k times (−1)^k.

    Examples
    --------
    >>> adjoint([1.0, 2.0, 3.0])          # s² + 2s + 3  ->  s² − 2s + 3
    array([ 1., -2.,  3.])

    The defining property, at a complex point:

    >>> s = 0.7j; p = [2.0, -1.0, 0.5, 4.0]
    >>> bool(np.isclose(np.polyval(adjoint(p), s), np.polyval(p, -s)))
    True
    """
    return _adjoint_of(as_poly(p))


def _adjoint_of(a: np.ndarray) -> np.ndarray:
    """:func:`adjoint` of a coefficient array already stripped and checked (the solvers' hot path)."""
    return a * (-1.0) ** (a.size - 1 - np.arange(a.size))


def polymul(*ps) -> np.ndarray:
    """Product of polynomials.

    Parameters
    ----------
    *ps : array_like
        Coefficient sequences (descending powers); none gives the constant 1.

    Returns
    -------
    numpy.ndarray
        Coefficients of the product.

    Examples
    --------
    >>> polymul([1, 1], [1, -1])           # (s + 1)(s − 1) = s² − 1
    array([ 1.,  0., -1.])

    The product's value is the product of the values:

    >>> p, q, r = [1, 2], [3, 0, -1], [0.5, 1, 1]
    >>> s = 0.3 + 1.1j
    >>> bool(np.isclose(np.polyval(polymul(p, q, r), s),
    ...                 np.polyval(p, s) * np.polyval(q, s) * np.polyval(r, s)))
    True
    """
    # np.convolve of the stripped factors: what np.polymul computes, without its poly1d
    # round trip (which dominated the minimax solvers' residuals); a product whose leading
    # coefficients vanished (a zero factor, underflow) is stripped as poly1d strips it
    out = np.ones(1)
    for p in ps:
        out = np.convolve(_stripped(out), as_poly(p))
    return out


def polyadd(*ps) -> np.ndarray:
    """Sum of polynomials.

    Parameters
    ----------
    *ps : array_like
        Coefficient sequences (descending powers, any lengths); none gives 0.

    Returns
    -------
    numpy.ndarray
        Coefficients of the sum, leading zeros stripped (cancellation lowers the degree).

    Examples
    --------
    >>> polyadd([1, 2, 3], [-1, 0, 0])     # (s² + 2s + 3) − s² = 2s + 3
    array([2., 3.])
    >>> p, q = [1, 2, 3], [4, 5]
    >>> bool(np.isclose(np.polyval(polyadd(p, q), 1.5 - 0.5j),
    ...                 np.polyval(p, 1.5 - 0.5j) + np.polyval(q, 1.5 - 0.5j)))
    True
    """
    out = np.zeros(1)
    for p in ps:
        out = np.polyadd(out, as_poly(p))
    return as_poly(out)


def is_para_hermitian(p, rtol: float = 1e-12) -> bool:
    """True if p* = p within ``rtol`` relative to the largest coefficient magnitude.

    A real polynomial is para-Hermitian (p(−s) = p(s)) exactly when it has only even
    powers of s.

    Parameters
    ----------
    p : array_like
        Real coefficients, descending powers.
    rtol : float
        Relative tolerance on ``max |p − p*| / max |p|``.

    Returns
    -------
    bool

    Examples
    --------
    q q* is para-Hermitian for every q (here q = s² + 3s + 2):

    >>> q = [1, 3, 2]
    >>> qq = polymul(q, adjoint(q))
    >>> qq, is_para_hermitian(qq)
    (array([ 1.,  0., -5.,  0.,  4.]), True)
    >>> is_para_hermitian([1, 1])           # s + 1 has an odd power
    False
    """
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
    ``|Re r| ≤ tol·max(1, |r|)`` (see :data:`AXIS_TOL`); its real part is then
    set to zero (conjugate pairs kept).  Each factor is monic with real
    coefficients (§3.2.1 of [Thesis]_).

    Parameters
    ----------
    p : array_like
        Real coefficients, descending powers.
    tol : float
        Relative tolerance of the imaginary-axis test.

    Returns
    -------
    AxisSplit
        ``gain`` (leading coefficient) and the monic factors ``minus``, ``zero``,
        ``plus``; ``degrees`` gives (n₋, n₀, n₊).

    Examples
    --------
    >>> sp = split_by_axis([1.0, 1.0, 17.24, 17.24, 0.0])   # s (s+1)(s²+17.24)
    >>> sp.degrees
    (1, 3, 0)

    The factors multiply back to p, and their roots lie where their names say:

    >>> bool(np.allclose(polymul(sp.gain, sp.minus, sp.zero, sp.plus), [1, 1, 17.24, 17.24, 0]))
    True
    >>> np.roots(sp.minus), bool(np.all(np.roots(sp.zero).real == 0))
    (array([-1.]), True)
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
    """Hurwitz q with q q* = p for a para-Hermitian p (p(jω) > 0 on the axis).

    The leading coefficient of q is positive; p = q q* fixes ``|q(0)|``.  Raises
    ``ValueError`` if p is not para-Hermitian, is negative on the axis, or has
    imaginary-axis roots (then no strictly Hurwitz factor exists).

    Parameters
    ----------
    p : array_like
        Para-Hermitian coefficients (only even powers), descending.
    tol : float
        Relative tolerance of the imaginary-axis test (:data:`AXIS_TOL`).

    Returns
    -------
    q : numpy.ndarray
        The Hurwitz factor, descending powers.
    residual : float
        The certificate ‖q q* − p‖∞ / ‖p‖∞ (≈ machine precision times the
        conditioning of the roots).

    Examples
    --------
    >>> q, res = spectral_factor([1.0, 0.0, 0.0, 0.0, 1.0])   # 1 + s⁴
    >>> np.round(q, 12), res < 1e-14
    (array([1.        , 1.41421356, 1.        ]), True)

    Substituted back, and checked to be Hurwitz:

    >>> bool(np.allclose(polymul(q, adjoint(q)), [1, 0, 0, 0, 1]))
    True
    >>> bool(np.all(np.roots(q).real < 0))
    True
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

    Parameters
    ----------
    Phi : array_like
        Monic plant denominator Φ, degree n ≥ 1.
    Psi : array_like
        Plant numerator Ψ, degree ≤ n − 1.

    Returns
    -------
    numpy.ndarray
        S(Φ, Ψ), shape (2n − 1, 2n − 1).

    Examples
    --------
    Φ = (s + 1)(s + 2), Ψ = s + 4, χ = (s + 1)³: solve S G = W, then check that
    σ, ρ satisfy the polynomial equation Φσ + Ψρ = χ (3.29) itself.

    >>> Phi, Psi, chi = [1, 3, 2], [1, 4], [1, 3, 3, 1]
    >>> S = sylvester(Phi, Psi)
    >>> S
    array([[1., 1., 0.],
           [3., 4., 1.],
           [2., 0., 4.]])
    >>> W = [chi[1] - Phi[1], chi[2] - Phi[2], chi[3]]
    >>> G = np.linalg.solve(S, W)
    >>> sigma, rho = [1.0, G[0]], G[1:]
    >>> bool(np.allclose(polyadd(polymul(Phi, sigma), polymul(Psi, rho)), chi))
    True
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
    """S(Φ, Ψ) of (3.33) as a SymPy Matrix (entries exact: ints, Rationals, symbols).

    Parameters
    ----------
    Phi : sequence
        Coefficients of the monic Φ (degree n ≥ 1), anything ``sympy.sympify`` takes.
    Psi : sequence
        Coefficients of Ψ, degree ≤ n − 1.

    Returns
    -------
    sympy.Matrix
        The (2n − 1)×(2n − 1) matrix, laid out as by :func:`sylvester`.

    Examples
    --------
    Lemma 3.2 of [Thesis]_ exactly: with Φ = (s + 1)(s + 2) and Ψ = s + a, det S
    vanishes exactly when Ψ's root −a is a root of Φ.

    >>> import sympy
    >>> a = sympy.Symbol("a")
    >>> sympy.factor(sylvester_exact([1, 3, 2], [1, a]).det())
    (a - 2)*(a - 1)

    The float64 matrix is the same:

    >>> S4 = sylvester_exact([1, 3, 2], [1, a]).subs(a, 4)
    >>> bool(np.array_equal(np.array(S4, dtype=float), sylvester([1, 3, 2], [1, 4])))
    True
    """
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

    Raises ``ValueError`` when S(Φ, Ψ) is numerically singular (Lemma 3.2 of
    [Thesis]_: Φ, Ψ not coprime), or χ is not monic of degree 2n − 1.

    Parameters
    ----------
    Phi : array_like
        Monic plant denominator Φ, degree n.
    Psi : array_like
        Plant numerator Ψ, degree ≤ n − 1.
    chi : array_like
        Monic closed-loop polynomial χ of degree 2n − 1.

    Returns
    -------
    sigma : numpy.ndarray
        Controller denominator σ (monic), descending powers.
    rho : numpy.ndarray
        Controller numerator ρ.

    Examples
    --------
    The double integrator 1/s² with all closed-loop poles at −1:

    >>> sig, rho = solve_diophantine([1, 0, 0], [1.0], [1, 3, 3, 1])   # 1/s², χ = (s+1)³
    >>> sig, rho
    (array([1., 3.]), array([3., 1.]))

    Substituted back into (3.29):

    >>> polyadd(polymul([1, 0, 0], sig), polymul([1.0], rho))
    array([1., 3., 3., 1.])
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

    Parameters
    ----------
    Phi : array_like
        Monic plant denominator Φ, degree n ≥ 1.
    Psi : array_like
        Plant numerator Ψ, degree ≤ n − 1.

    Returns
    -------
    SylvesterReport
        ``cond``, ``smallest_sv``, ``root_distance`` and ``singular``
        (cond > 1/(N·ε) for the N×N matrix S).

    Examples
    --------
    Φ = (s + 1)(s + 2) and Ψ = s + 1 + δ: σ_min(S) shrinks in proportion to δ.

    >>> r3 = sylvester_report([1, 3, 2], [1, 1 + 1e-3])
    >>> r6 = sylvester_report([1, 3, 2], [1, 1 + 1e-6])
    >>> float(np.round(r3.root_distance, 12)), bool(r3.singular)
    (0.001, False)
    >>> bool(abs(r3.smallest_sv / r6.smallest_sv / 1e3 - 1) < 0.01)
    True

    A common root makes S singular to working precision:

    >>> bool(sylvester_report([1, 3, 2], [1, 1]).singular)
    True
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
    """Remove roots common to ``num`` and ``den`` (``|r_n − r_d| ≤ tol·max(1, |r|)``).

    Used to form V·S = α₁Φσ/(β₁χ) with the imaginary-axis factor Φ₀ of β₁
    cancelled exactly as in (3.28) of [Thesis]_.  Leading coefficients are kept.

    Parameters
    ----------
    num : array_like
        Numerator coefficients, descending powers.
    den : array_like
        Denominator coefficients.
    tol : float
        Relative distance under which a numerator root and a denominator root are
        taken as the same root (each denominator root cancels at most once).

    Returns
    -------
    num : numpy.ndarray
        The numerator without the common roots.
    den : numpy.ndarray
        The denominator without them.

    Examples
    --------
    (s + 1)(s + 3) / ((s + 1)(s + 2)) = (s + 3)/(s + 2), and the rational function is
    unchanged away from the cancelled root:

    >>> n, d = cancel_common_roots(polymul([1, 1], [1, 3]), polymul([1, 1], [1, 2]))
    >>> n, d
    (array([1., 3.]), array([1., 2.]))
    >>> s = 0.4 + 2j
    >>> bool(np.isclose(np.polyval(n, s) / np.polyval(d, s), (s + 3) / (s + 2)))
    True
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
