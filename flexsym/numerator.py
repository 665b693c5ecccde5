"""Transfer-function numerator a_n(λ) and denominator λ d_n(λ) of the n-mode beam.

Implements §3.1.1, eqs. (3.4)–(3.15), of [Thesis]_: the output vector C (3.5),
the transfer function P = C(s²M + K)⁻¹F (3.7), its numerator a_n (3.8)/(3.14),
the special case (3.9), the recursions (3.10)/(3.13) and the reversed form
(3.15), together with the numerator of Lemma 3.1.

Nothing printed is typed in as a result.  :func:`derive_transfer_function`
takes M, K, F of (2.20)–(2.21) (themselves derived from the energies by
:func:`flexsym.model.derive_model_matrices`) and C of (3.5), and solves
(λM + K)θ = F, λ = s², by Cramer's rule over the polynomial ring
ℤ[λ, ω_i, Φ_i, φ_i]: SymPy computes adj(λM + K)F and det(λM + K) division-free
from the characteristic polynomial (``DomainMatrix.solve_den_charpoly``), the
solution is substituted back, and the fraction is reduced by a polynomial gcd.
Hence

    P · det(λM + K) = C adj(λM + K) F

is a polynomial, computed; :func:`prove_numerator_identities` proves its
properties as zero differences (``sp.expand(lhs - rhs) == 0``), and the claims
(``flexsym.claims.ch3_zeros``) check the printed formulas against it the same
way.  The method uses no property
of the arrowhead structure of λM + K; :func:`cross_check_solve` repeats the
solve by plain LU elimination over the rational-function field and the
determinant by fraction-free (Bareiss) elimination.

Normalisation: M, K, F are those of (2.20), i.e. the equations of motion
divided by the beam mass ρL, so the P here is ρL times the physical transfer
function; this is the "ρL b_n(s) = a_n(s)" of (3.8).

References
----------
.. [Thesis] The dissertation "Robust Control of Flexible Structures",
   ``shared/seeds/000_42def49a44f32580.txt``.
"""
from __future__ import annotations

import functools
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Mapping, NamedTuple

import sympy as sp
from sympy.polys.matrices import DomainMatrix

from . import _validate
from .model import derive_model_matrices

__all__ = [
    "NumeratorSymbols",
    "TransferFunctionDerivation",
    "IDENTITIES",
    "numerator_symbols",
    "derive_transfer_function",
    "cross_check_solve",
    "zero_difference",
    "prove_numerator_identities",
    "derive_gain_asymptotic",
]


# --------------------------------------------------------------------------
# symbols
# --------------------------------------------------------------------------


class NumeratorSymbols(NamedTuple):
    """Symbols of the n-mode transfer function.

    ``omega`` and ``Phi`` are the very symbols of
    :func:`flexsym.model.derive_model_matrices` (ω_i positive); ``phi[i]``
    stands for φ_{i+1}(x_j); ``lam`` is λ = s², ``alpha`` is α = 1/λ of (3.15)
    and ``s`` the Laplace variable.
    """

    lam: sp.Symbol
    alpha: sp.Symbol
    s: sp.Symbol
    omega: tuple[sp.Symbol, ...]
    Phi: tuple[sp.Symbol, ...]
    phi: tuple[sp.Symbol, ...]

    @property
    def K(self) -> tuple[sp.Expr, ...]:
        """Sensor gains K_i = Φ_i φ_i(x_j) (proof of Theorem 3.1)."""
        return tuple(P * p for P, p in zip(self.Phi, self.phi))


_LAM = sp.Symbol("lambda")
_ALPHA = sp.Symbol("alpha")
_S = sp.Symbol("s")


def numerator_symbols(n: int) -> NumeratorSymbols:
    """The symbols λ, α, s, ω_1…ω_n, Φ_1…Φ_n, φ_1…φ_n for ``n`` modes."""
    n = _validate.mode_number(n, "n")
    return NumeratorSymbols(
        lam=_LAM, alpha=_ALPHA, s=_S,
        omega=tuple(sp.symbols(f"omega1:{n + 1}", positive=True)),
        Phi=tuple(sp.symbols(f"Phi1:{n + 1}")),
        phi=tuple(sp.symbols(f"phi1:{n + 1}")),
    )


def _prod(factors) -> sp.Expr:
    return sp.Mul(*factors)


# --------------------------------------------------------------------------
# derivation of P = C (λM + K)^{-1} F
# --------------------------------------------------------------------------


@dataclass(frozen=True)
class TransferFunctionDerivation:
    """Result of :func:`derive_transfer_function` (all matrices immutable).

    Attributes
    ----------
    n : int
        Number of flexible modes.
    symbols : NumeratorSymbols
    M, K, F : sympy.ImmutableMatrix
        (2.20)–(2.21), derived by :func:`flexsym.model.derive_model_matrices`.
    C : sympy.ImmutableMatrix
        The output row [1, φ_1, …, φ_n] of (3.5).
    A : sympy.ImmutableMatrix
        λM + K.
    adjugate_F : sympy.ImmutableMatrix
        adj(λM + K) F, so that θ = adj(λM + K)F / det(λM + K).
    det : sympy.Expr
        det(λM + K), expanded.
    numerator : sympy.Expr
        C adj(λM + K) F = P · det(λM + K), expanded: the derived a_n(λ).
    reduced_numerator, reduced_denominator : sympy.Expr
        Numerator and denominator of P after cancelling their polynomial gcd
        (the ``sp.cancel``/``sp.fraction`` step), in ℤ[λ, ω, Φ, φ].
    checks : Mapping[str, bool]
        ``back_substitution`` (A·adj(A)F − det(A)·F = 0), ``det_nonzero``,
        ``lowest_terms`` (the gcd is 1) and ``reduced_is_numerator_over_det``
        (so the reduced fraction is (numerator, det) itself, up to a common sign).

    The derivation is done in the polynomial ring; ``adjugate_F``, ``det``, ``numerator``
    and the reduced pair are SymPy expressions made from it when first read (at n = 9
    making them is half the derivation's time, and the recursion check only compares
    in the ring: :meth:`numerator_equals`).
    """

    n: int
    symbols: NumeratorSymbols
    M: sp.ImmutableMatrix
    K: sp.ImmutableMatrix
    F: sp.ImmutableMatrix
    C: sp.ImmutableMatrix
    A: sp.ImmutableMatrix
    checks: Mapping[str, bool]
    _ring_num: object = field(default=None, repr=False, compare=False)
    _ring_det: object = field(default=None, repr=False, compare=False)
    _ring_adjugate_F: object = field(default=None, repr=False, compare=False)
    _ring_reduced: tuple = field(default=(None, None), repr=False, compare=False)

    @functools.cached_property
    def adjugate_F(self) -> sp.ImmutableMatrix:
        return sp.ImmutableMatrix(self._ring_adjugate_F.to_Matrix())

    @functools.cached_property
    def det(self) -> sp.Expr:
        return _as_expr(self._ring_det)

    @functools.cached_property
    def numerator(self) -> sp.Expr:
        return _as_expr(self._ring_num)

    @functools.cached_property
    def reduced_numerator(self) -> sp.Expr:
        # g = 1 (checked) makes the reduced pair (num, det) itself: the same expressions
        red = self._ring_reduced[0]
        return self.numerator if red == self._ring_num else _as_expr(red)

    @functools.cached_property
    def reduced_denominator(self) -> sp.Expr:
        red = self._ring_reduced[1]
        return self.det if red == self._ring_det else _as_expr(red)

    def numerator_equals(self, expr) -> bool:
        """``zero_difference(self.numerator, expr)``, decided in the ring without making the
        numerator's expression (it falls back to that where ``expr`` is no polynomial)."""
        expr = sp.sympify(expr)
        p = self._ring_num
        gens = tuple(sorted(set(p.ring.symbols) | expr.free_symbols, key=sp.default_sort_key))
        ring = _ring_over_q(gens)
        b = _in_ring(ring, expr)
        if b is None:
            return zero_difference(self.numerator, expr)
        return p.set_ring(ring) == b

    @property
    def P(self) -> sp.Expr:
        """The transfer function (3.7) as numerator/denominator (λ = s²)."""
        return self.numerator / self.det

    @property
    def dn(self) -> sp.Expr:
        """det(λM + K)/λ, the derived d_n(λ) (exact division in the ring)."""
        return _as_expr(self._ring_det.exquo(self._ring_det.ring.gens[0]))

    def numerator_coeff(self, k: int) -> sp.Expr:
        """Coefficient of λ^k in the derived numerator."""
        return _as_expr(self._ring_num.coeff_wrt(self._ring_num.ring.gens[0], k))

    @property
    def numerator_degree(self) -> int:
        """Degree of the derived numerator in λ."""
        return self._ring_num.degree(self._ring_num.ring.gens[0])

    def numerator_at(self, values: dict) -> sp.Expr:
        """The derived numerator with some symbols replaced by polynomials, e.g. φ_i → Φ_i."""
        return _compose(self._ring_num, values)

    def dn_at(self, values: dict) -> sp.Expr:
        """d_n with some symbols replaced by polynomials, e.g. λ → −ω_1²."""
        R = self._ring_det.ring
        return _compose(self._ring_det.exquo(R.gens[0]), values)


def _compose(p, values: dict) -> sp.Expr:
    R = p.ring
    pairs = [(R.from_expr(k), R.from_expr(sp.sympify(v))) for k, v in values.items()]
    return _as_expr(p.compose(pairs))


_RING_IMAGES: dict = {}
"""Expressions made by :func:`_as_expr`, each mapped to the ring element it came from."""
_RING_IMAGES_MAX = 4096


def _as_expr(p) -> sp.Expr:
    """``p.as_expr()``, remembering ``p``: :func:`zero_difference` then maps the expression
    back into its ring by renaming generators (``set_ring``) instead of re-reading it."""
    e = p.as_expr()
    if len(_RING_IMAGES) >= _RING_IMAGES_MAX:
        _RING_IMAGES.clear()
    _RING_IMAGES[e] = p
    return e


def _ring(sym: NumeratorSymbols):
    """ℤ[λ, ω, Φ, φ] with λ first (fast sparse arithmetic and gcds)."""
    return sp.ZZ.poly_ring(sym.lam, *sym.omega, *sym.Phi, *sym.phi)


def _matrices(n: int):
    sym = numerator_symbols(n)
    mm = derive_model_matrices(n)    # from the energies (2.5), (2.6), (2.8)
    M, K, F = mm["M"], mm["K"], mm["F"]
    C = sp.Matrix([[1, *sym.phi]])   # (3.5), truncated to n modes
    A = sym.lam * M + K              # (3.7) with λ = s²
    return sym, M, K, F, C, A


@functools.lru_cache(maxsize=None)
def derive_transfer_function(n: int) -> TransferFunctionDerivation:
    """Derive P = C(λM + K)⁻¹F of (3.7) for ``n`` modes, λ = s².

    Implements eqs. (3.4)–(3.7) of [Thesis]_ by Cramer's rule over the
    polynomial ring: SymPy's ``solve_den_charpoly`` returns adj(λM + K)F and
    det(λM + K) without division (Berkowitz's characteristic polynomial); the
    solution is substituted back into (λM + K)θ = F, and numerator and
    denominator of P are reduced by their gcd.  No printed formula is used.

    Parameters
    ----------
    n : int
        Number of flexible modes, ``>= 1``.

    Returns
    -------
    TransferFunctionDerivation

    Examples
    --------
    >>> d = derive_transfer_function(1)
    >>> lam, (w,), (Ph,), (ph,) = d.symbols.lam, d.symbols.omega, d.symbols.Phi, d.symbols.phi
    >>> sp.expand(d.numerator - ((lam + w**2) - lam*Ph*ph)) == 0      # (3.9)
    True
    >>> sp.expand(d.det - lam*(lam + w**2 - lam*Ph**2)) == 0
    True
    """
    n = _validate.mode_number(n, "n")
    sym, M, K, F, C, A = _matrices(n)
    R = _ring(sym)
    dA, dF, dC = (DomainMatrix.from_Matrix(X).convert_to(R) for X in (A, F, C))
    xnum, det = dA.solve_den_charpoly(dF)           # θ = xnum / det
    residual = dA * xnum - dF * det                  # substitute back
    num = (dC * xnum).to_list()[0][0]                # C adj(A) F
    g = num.gcd(det)
    red_num, red_den = num.exquo(g), det.exquo(g)    # the sp.cancel step, in the ring
    checks = MappingProxyType({
        "back_substitution": residual.is_zero_matrix,
        "det_nonzero": det != 0,
        "lowest_terms": g.is_ground and abs(g.LC) == 1,
        "reduced_is_numerator_over_det": (red_num, red_den) in ((num, det), (-num, -det)),
    })
    return TransferFunctionDerivation(
        n=n, symbols=sym,
        M=sp.ImmutableMatrix(M), K=sp.ImmutableMatrix(K), F=sp.ImmutableMatrix(F),
        C=sp.ImmutableMatrix(C), A=sp.ImmutableMatrix(A),
        checks=checks, _ring_num=num, _ring_det=det, _ring_adjugate_F=xnum,
        _ring_reduced=(red_num, red_den),
    )


def cross_check_solve(n: int) -> dict[str, bool]:
    """Repeat the solve of (3.7) by independent algorithms and compare.

    * plain LU elimination of (λM + K)θ = F in the given order over the field
      ℚ(λ, ω, Φ, φ) (``DomainMatrix.lu_solve``, the exact analogue of
      ``Matrix.LUsolve``), then P·det − numerator = 0;
    * det(λM + K) by fraction-free Bareiss elimination vs the characteristic
      polynomial route.

    Cost grows quickly (about 1 s at n = 4, 25 s at n = 5); meant for n ≤ 4.
    """
    n = _validate.mode_number(n, "n")
    d = derive_transfer_function(n)
    sym, _, _, F, C, A = _matrices(n)
    R = _ring(sym)
    Q = R.get_field()
    dA, dF, dC = (DomainMatrix.from_Matrix(X).convert_to(Q) for X in (A, F, C))
    P_lu = (dC * dA.lu_solve(dF)).to_list()[0][0]
    det_ring = R.from_sympy(d.det)
    lu_ok = P_lu * Q.convert_from(det_ring, R) == Q.convert_from(R.from_sympy(d.numerator), R)
    bareiss = DomainMatrix.from_Matrix(A).convert_to(R).det()
    return {"lu_solve_agrees": bool(lu_ok), "bareiss_det_agrees": bareiss == det_ring}


# --------------------------------------------------------------------------
# identities
# --------------------------------------------------------------------------


def zero_difference(lhs: sp.Expr, rhs: sp.Expr) -> bool:
    """True iff ``sp.expand(lhs - rhs) == 0`` (the project's test of an identity).

    For polynomials, and for rational expressions whose difference expands to
    0, this is a decision procedure: ``expand`` returns the canonical sum of
    distinct monomials.  Polynomials with rational coefficients are compared in
    the sparse ring ℚ[their symbols] instead (the same canonical sum of monomials,
    4–5× faster than ``sp.expand`` on the numerators of (3.8)); any other pair is
    first evaluated at one rational point (different values prove the difference
    nonzero) and otherwise expanded.

    Examples
    --------
    >>> l, w = sp.symbols("lambda omega")
    >>> zero_difference((l + w**2)**2, l**2 + 2*l*w**2 + w**4), zero_difference(l**2, l)
    (True, False)
    >>> zero_difference(l * (1 + w**2 / l), l + w**2)       # not a polynomial: sp.expand
    True
    """
    lhs, rhs = sp.sympify(lhs), sp.sympify(rhs)
    gens = sorted(lhs.free_symbols | rhs.free_symbols, key=sp.default_sort_key)
    if gens:
        ring = _ring_over_q(tuple(gens))
        a = _in_ring(ring, lhs)
        b = _in_ring(ring, rhs) if a is not None else None
        if b is not None:
            return a == b
        # not a polynomial (1/λ), or a float or algebraic number among the coefficients
        if _differ_at_a_point(lhs, rhs, gens):
            return False
    return bool(sp.expand(lhs - rhs) == 0)


@functools.lru_cache(maxsize=256)
def _ring_over_q(gens: tuple):
    """The sparse polynomial ring ℚ[gens] (cached: the proofs compare many pairs in one ring)."""
    return sp.ring(gens, sp.QQ)[0]


@functools.lru_cache(maxsize=1024)
def _in_ring(ring, expr: sp.Expr):
    """``expr`` as an element of ``ring``, or None if it is not one of its polynomials.

    Cached by the (immutable) expression: a derived numerator is compared with several
    targets, and converting it is most of the cost of a comparison.
    """
    known = _RING_IMAGES.get(expr)
    if known is not None:
        try:
            return known.set_ring(ring)   # the same polynomial, generators renamed
        except (sp.polys.polyerrors.GeneratorsError, sp.polys.polyerrors.CoercionFailed):
            pass
    try:
        return ring.from_expr(expr)
    except (ValueError, sp.PolynomialError, sp.polys.polyerrors.CoercionFailed):
        return None


def _differ_at_a_point(lhs: sp.Expr, rhs: sp.Expr, gens) -> bool:
    """True if lhs ≠ rhs at one fixed rational point (exact arithmetic): then lhs − rhs ≢ 0.

    A proof of *non*-identity, cheap next to expanding (the wrong variants of
    :func:`flexsym.claims.ch3_zeros.prove_wrong_identities` are refuted here).  False
    means nothing (the point may be a root of a nonzero difference, or a pole): the
    caller then decides by expansion.  The point has positive rational coordinates
    (distinct, so assumptions such as ``positive=True`` hold there).
    """
    point = {g: sp.Rational(2 * k + 3, k + 2) for k, g in enumerate(gens)}
    try:
        a, b = lhs.xreplace(point), rhs.xreplace(point)
    except (ZeroDivisionError, ValueError, TypeError):
        return False
    if not (a.is_Rational and b.is_Rational):  # a pole (zoo, nan) or a non-rational value
        return False
    return a != b


IDENTITIES: dict[str, str] = {
    "leading_coefficient": "a_n has degree n in λ with leading coefficient 1 − Σ K_i",
    "constant_term": "the constant term of a_n is Π ω_i²",
    "denominator_lambda_dn": "λ divides det(λM+K) = λ d_n(λ) exactly, and the reduced "
                             "denominator of P is det(λM+K)",
    "poles_are_fictitious_zeros": "a_n with φ_i → Φ_i (K_i → Φ_i²) equals d_n = det(λM+K)/λ",
    "collocated_lemma_3_1": "at x_j = 0 (φ_i = 0): a_n = Π(λ + ω_i²), zeros ±jω_i (Lemma 3.1)",
    "an_at_minus_omega_sq": "a_n(−ω_i²) = ω_i² K_i Π_{j≠i}(ω_j² − ω_i²) for every i",
    "dn_at_minus_omega_sq": "d_n(−ω_i²) = ω_i² Φ_i² Π_{j≠i}(ω_j² − ω_i²) for every i "
                            "(sign (−1)^{i−1}: the poles interlace, Lemma 3.1)",
}
"""Keys of :func:`prove_numerator_identities` and what each one states."""


def _values_at_minus_omega_sq(at, sym: NumeratorSymbols, gains) -> bool:
    """Compare ``at({λ: −ω_i²})`` with ω_i² g_i Π_{j≠i}(ω_j² − ω_i²) for every i."""
    w2 = [w**2 for w in sym.omega]
    return all(
        zero_difference(at({sym.lam: -c}),
                        c * gains[i] * _prod(w2[j] - c for j in range(len(w2)) if j != i))
        for i, c in enumerate(w2))


def _same_up_to_sign(pq, rs) -> bool:
    """(p, q) = ±(r, s) with one common sign, as zero differences."""
    (p, q), (r, t) = pq, rs
    return any(zero_difference(p, e * r) and zero_difference(q, e * t) for e in (1, -1))


@functools.lru_cache(maxsize=None)
def _prove(n: int) -> tuple[tuple[str, bool], ...]:
    d = derive_transfer_function(n)
    s, lam = d.symbols, d.symbols.lam
    a = d.numerator
    dn = d.dn
    K = s.K
    res = {
        "leading_coefficient": (d.numerator_degree == n
                                and zero_difference(d.numerator_coeff(n), 1 - sum(K))),
        "constant_term": zero_difference(d.numerator_coeff(0), _prod(w**2 for w in s.omega)),
        "denominator_lambda_dn": (all(d.checks.values())
                                  and zero_difference(lam * dn, d.det)
                                  and _same_up_to_sign((d.reduced_numerator, d.reduced_denominator),
                                                       (a, d.det))),
        "poles_are_fictitious_zeros": zero_difference(d.numerator_at(dict(zip(s.phi, s.Phi))), dn),
        "collocated_lemma_3_1": zero_difference(
            d.numerator_at({p: 0 for p in s.phi}), _prod(lam + w**2 for w in s.omega)),
        "an_at_minus_omega_sq": _values_at_minus_omega_sq(d.numerator_at, s, K),
        "dn_at_minus_omega_sq": _values_at_minus_omega_sq(d.dn_at, s, [P**2 for P in s.Phi]),
    }
    return tuple(res.items())


def prove_numerator_identities(n: int) -> dict[str, bool]:
    """Prove properties of the derived numerator and denominator of (3.7) for ``n`` modes.

    Each entry is a zero difference (``sp.expand``) between an expression
    derived by :func:`derive_transfer_function` and a target built from the
    symbols alone (no printed formula: the claims compare with (3.8)–(3.15));
    see :data:`IDENTITIES` for the statements:

    - ``leading_coefficient``: 1 − ΣK_i (proof of Theorem 3.1, part 3);
    - ``constant_term``: Π ω_i²;
    - ``denominator_lambda_dn``: λ divides det(λM + K) = λ d_n(λ) and P is in
      lowest terms with that denominator (with the derivation's own checks);
    - ``poles_are_fictitious_zeros``: a_n with φ = Φ is d_n;
    - ``collocated_lemma_3_1``: a_n with φ = 0 is Π(λ + ω_i²);
    - the values of a_n and d_n at λ = −ω_i², which decide the interlacing of
      Lemma 3.1 and the root locations (3.12).

    Returns a new dict of booleans (results are cached).

    Examples
    --------
    >>> all(prove_numerator_identities(2).values())
    True
    """
    n = _validate.mode_number(n, "n")
    return dict(_prove(n))


# --------------------------------------------------------------------------
# asymptotics of K_i near the actuator (proof of Theorem 3.1, part 2)
# --------------------------------------------------------------------------


def derive_gain_asymptotic() -> tuple[sp.Expr, bool]:
    """φ_i(x) = k_i² x² + O(x³) at x = 0, hence K_i ~ Φ_i k_i² x².

    Series of the derived mode shape (2.17) (:func:`flexsym.modes.derive_modes`)
    at x = 0, as used in the proof of Theorem 3.1 of [Thesis]_.  Returns the
    series to O(x³) and whether it equals k²x² (zero difference).
    """
    from .modes import derive_modes

    phi = derive_modes().mode_shape
    x = next(v for v in phi.free_symbols if v.name == "x")
    k = next(v for v in phi.free_symbols if v.name == "k")
    ser = sp.simplify(sp.series(phi, x, 0, 3).removeO())   # the σ terms cancel: (sinh + sin)/(…)
    return ser, zero_difference(ser, k**2 * x**2)
