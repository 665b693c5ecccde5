"""Tests of flexsym.numerator: P = C(λM + K)⁻¹F (3.7), a_n (3.8)–(3.15), Lemma 3.1.

The comparisons with the printed formulas (flexsym.thesis.printed) and the findings are the
claims' (flexsym.claims.ch3_zeros: prove_printed_identities, prove_wrong_identities,
numerator_findings); they are tested here, beside the derivation they check.
"""
from __future__ import annotations

import functools
import math

import mpmath
import numpy as np
import pytest
import sympy as sp
from hypothesis import given
from hypothesis import strategies as st

import flexsym.numerator as numerator_module
from flexsym.claims.ch3_zeros import PRINTED_IDENTITIES, prove_printed_identities
from flexsym.claims.ch3_zeros import numerator_findings as findings
from flexsym.claims.ch3_zeros import prove_wrong_identities
from flexsym.model import BeamModel, secular_poly
from flexsym.modes import Phi, mode_shape, mode_shape_mp
from flexsym.numerator import (
    IDENTITIES,
    cross_check_solve,
    derive_gain_asymptotic,
    derive_transfer_function,
    numerator_symbols,
    prove_numerator_identities,
    zero_difference,
)
from flexsym.thesis import beam_3ft
from flexsym.thesis.printed import an as printed_an
from flexsym.thesis.printed import lemma31 as printed_lemma31
from flexsym.thesis.printed import recursion as printed_recursion
from flexsym.thesis.printed import reversed_form as printed_reversed

BEAM = beam_3ft()
FAST = range(1, 7)
SLOW = [pytest.param(n, marks=pytest.mark.slow) for n in (7, 8)]

def _secular_coeffs(w2, K, kind=float, prec=128):
    """Descending coefficients of (3.14) from flexsym.model.secular_poly (ball arithmetic on the
    exact binary values of the inputs), rounded to float64 or to mpmath numbers."""
    p = secular_poly([float(v) for v in w2], [float(k) for k in K], prec)
    if kind is float:
        return [float(c.mid()) for c in p.coeffs()[::-1]]
    return [mpmath.mpf(c.mid().str(40, radius=False)) for c in p.coeffs()[::-1]]



# -- the derivation and the identities ---------------------------------------------------

@pytest.mark.parametrize("n", [*FAST, *SLOW])
def test_all_identities_hold(n):
    result = prove_numerator_identities(n)
    assert set(result) == set(IDENTITIES)
    assert all(result.values()), [k for k, ok in result.items() if not ok]


@pytest.mark.parametrize("n", [*FAST, *SLOW])
def test_printed_identities_hold(n):
    """(3.8)/(3.14), (3.13), (3.15) as printed equal the derivation (claims.ch3_zeros)."""
    result = prove_printed_identities(n)
    assert set(result) == set(PRINTED_IDENTITIES)
    assert all(result.values()), [k for k, ok in result.items() if not ok]


@pytest.mark.parametrize("n", FAST)
def test_derivation_checks(n):
    d = derive_transfer_function(n)
    assert all(d.checks.values()), d.checks
    if n <= 3:  # θ = adj(A)F/det solves (λM + K)θ = F, re-checked on Expr (slow beyond n = 3)
        theta = d.adjugate_F / d.det
        assert (d.A * theta - d.F).applyfunc(sp.cancel) == sp.zeros(n + 1, 1)
    assert sp.Poly(d.numerator, d.symbols.lam).degree() == n
    assert sp.Poly(d.det, d.symbols.lam).degree() == n + 1


@pytest.mark.parametrize("n", range(1, 5))
def test_cross_check_with_lu_and_bareiss(n):
    assert cross_check_solve(n) == {"lu_solve_agrees": True, "bareiss_det_agrees": True}


def test_sympy_matrix_lusolve_n1():
    """The plain ``Matrix.LUsolve`` on Expr (slow beyond n = 2) agrees for n = 1."""
    d = derive_transfer_function(1)
    P = sp.cancel((d.C * d.A.LUsolve(d.F))[0])
    assert sp.simplify(P - d.numerator / d.det) == 0


def test_printed_special_cases_3_9_and_3_10():
    s = numerator_symbols(2)
    lam, (w1, w2), (K1, K2) = s.lam, s.omega, s.K
    a1 = derive_transfer_function(1).numerator
    assert zero_difference(a1, (lam + w1**2) - lam * K1)                       # (3.9)
    a2 = derive_transfer_function(2).numerator
    assert zero_difference(a2, (lam + w2**2) * a1 - K2 * lam * (lam + w1**2))  # (3.10)


def test_reversed_form_exponent_and_sign():
    """(3.15) as printed: a_n(α) = α^{-n} Ψ(α); substituting α = 1/λ gives a_n(λ)."""
    for n in (1, 3):
        s = numerator_symbols(n)
        e, Psi = printed_reversed(n)
        a = derive_transfer_function(n).numerator
        assert zero_difference(e.subs(s.alpha, 1 / s.lam), a)
        assert zero_difference(Psi.subs(s.alpha, 0), 1 - sum(s.K))   # Ψ(0) = 1 − ΣK_i


def test_gain_asymptotic():
    ser, ok = derive_gain_asymptotic()
    assert ok


# -- negative checks ----------------------------------------------------------------------

@pytest.mark.parametrize("n", [*range(2, 7), *[pytest.param(n, marks=pytest.mark.slow)
                                               for n in (7, 8)]])
def test_wrong_identities_are_rejected(n):
    wrong = prove_wrong_identities(n)
    assert wrong and not any(wrong.values()), [k for k, v in wrong.items() if v]


def test_wrong_identities_n1():
    wrong = prove_wrong_identities(1)
    # for one mode Σ(λ + ω_1²) and Π(λ + ω_1²) coincide: the printed Σ is then right
    assert wrong.pop("collocated_sum_numerator") is True
    assert not any(wrong.values())


def test_wrong_leading_coefficient_direct():
    d = derive_transfer_function(3)
    K = d.symbols.K
    assert zero_difference(d.numerator_coeff(3), 1 - sum(K))
    assert not zero_difference(d.numerator_coeff(3), 1 + sum(K))


def test_perturbed_printed_numerator_is_rejected():
    """Dropping one term of (3.8), or one factor of a product, is detected."""
    n = 3
    s = numerator_symbols(n)
    a = derive_transfer_function(n).numerator
    full = printed_an(n)
    terms = sp.Add.make_args(full)
    assert not zero_difference(a, full - terms[-1])
    assert not zero_difference(a, full.subs(s.omega[0], s.omega[1]))


# -- symbolic ≡ numeric ------------------------------------------------------------------

@functools.lru_cache(maxsize=None)
def _numerator_fn(n: int):
    d = derive_transfer_function(n)
    s = d.symbols
    return sp.lambdify((s.lam, *s.omega, *s.Phi, *s.phi), d.numerator, "numpy")


@st.composite
def _plants(draw):
    n = draw(st.integers(1, 6))
    fl = functools.partial(st.floats, allow_nan=False, allow_infinity=False)
    w = draw(st.lists(fl(0.1, 10.0), min_size=n, max_size=n))
    Ph = draw(st.lists(fl(-1.0, 1.0), min_size=n, max_size=n))
    ph = draw(st.lists(fl(-2.0, 2.0), min_size=n, max_size=n))
    lam = draw(fl(-100.0, 100.0))
    return n, np.array(w), np.array(Ph), np.array(ph), lam


@given(_plants())
def test_symbolic_numerator_matches_float_path(plant):
    """lambdify(derived a_n) vs numpy.polyval of flexsym.model._secular_poly (descending in λ).

    Tolerance.  Both sides evaluate the same polynomial in float64.  Let
    S = Π(|λ| + ω_i²) + |λ| Σ|K_i| Π_{j≠i}(|λ| + ω_j²), the sum of the absolute
    values of all monomials (the same polynomial with every sign made +).  The
    lambdified sum of N ≤ 3·2^{n-1} = 96 monomials, each a product of ≤ 2n + 2 = 14
    factors, errs by at most γ_{N+14}·S ≈ 1.2e-14·S (γ_k = k u/(1 − k u),
    u = 2^-53); rounding the exact coefficients and Horner's rule add ≲ γ_{2n}·S.
    So |a_sym − a_num| ≤ 1e-12·S holds with a margin of ~50 over the worst case.
    Relative to |a_n| itself this is 1e-9 whenever the evaluation has condition
    number S/|a_n| ≤ 10³; a plain relative test would be wrong near the roots of a_n,
    where cancellation is inherent and no method gets relative accuracy.
    """
    n, w, Ph, ph, lam = plant
    K = Ph * ph
    a_sym = _numerator_fn(n)(lam, *w, *Ph, *ph)
    a_num = np.polyval(_secular_coeffs(w**2, K), lam)
    S = np.polyval(_secular_coeffs(w**2, -np.abs(K)), abs(lam))
    assert abs(a_sym - a_num) <= 1e-12 * S


# -- the calibrated 3 ft beam -------------------------------------------------------------

@functools.lru_cache(maxsize=None)
def _coeff_fns(n: int, backend: str):
    d = derive_transfer_function(n)
    s = d.symbols
    args = (*s.omega, *s.Phi, *s.phi)
    num = [d.numerator_coeff(k) for k in range(n, -1, -1)]       # descending in λ
    den_poly = sp.Poly(d.det, s.lam)
    den = [den_poly.coeff_monomial(s.lam**k) for k in range(n + 1, -1, -1)]
    return sp.lambdify(args, num, backend), sp.lambdify(args, den, backend)


@pytest.mark.parametrize("n", [1, 2, 3, 5, 6])
@pytest.mark.parametrize("x", [0.0, 0.3, 0.55, 1.5, 3.0])   # Example 3.1's positions, in ft
def test_beam_polynomials_float(n, x):
    """ρL × BeamModel.polynomials numerator equals the derived a_n with the beam's data.

    Coefficient k is compared relative to the sum of the absolute values of its terms
    (c_k with every sign +), by the same γ-bound argument as above: ≤ 1e-12 relative.
    """
    m = BeamModel(BEAM, n)
    num, den = m.polynomials(x, digits=None)
    w = BEAM.omegas(n)
    Ph = np.array([Phi(i) for i in range(1, n + 1)])
    ph = np.array([mode_shape(i, x, L=BEAM.length) for i in range(1, n + 1)])
    f_num, f_den = _coeff_fns(n, "numpy")
    derived = np.array(f_num(*w, *Ph, *ph), dtype=float)
    scale = np.abs(_secular_coeffs(w**2, -np.abs(Ph * ph)))
    assert np.all(np.abs(np.array(num) * BEAM.mass - derived) <= 1e-12 * scale)
    derived_den = np.array(f_den(*w, *Ph, *ph), dtype=float)
    scale_den = np.abs(_secular_coeffs(w**2, -Ph**2) + [0.0])
    assert np.all(np.abs(np.array(den) - derived_den) <= 1e-12 * scale_den)


@pytest.mark.parametrize("n", [2, 5])
@pytest.mark.parametrize("x", [0.55, 3.0])
def test_beam_polynomials_mp(n, x):
    """The 30-digit path of BeamModel.polynomials against the derived coefficients in mpmath.

    Both sides take the float x as exact; their inputs are accurate to >= 30 digits, so the
    coefficients agree to ~(2n + 1)·1e-30 relative to their absolute-value scale; 1e-25
    leaves room.
    """
    m = BeamModel(BEAM, n)
    num, _ = m.polynomials(x, digits=30)
    f_num, _ = _coeff_fns(n, "mpmath")
    with mpmath.workdps(40):
        w = [BEAM.omega_mp(i, 35) for i in range(1, n + 1)]
        Ph = [Phi(i, 35) for i in range(1, n + 1)]
        ph = [mode_shape_mp(i, x, BEAM.length, 35) for i in range(1, n + 1)]
        derived = f_num(*w, *Ph, *ph)
        mass = mpmath.mpf(BEAM.length) * mpmath.mpf(BEAM.rho)
        scale = _secular_coeffs([v**2 for v in w], [-abs(p * q) for p, q in zip(Ph, ph)], "mp")
        for c, dv, sc in zip(num, derived, scale):
            assert abs(c * mass - dv) <= mpmath.mpf("1e-25") * abs(sc)


def test_beam_collocated_interlacing():
    """Lemma 3.1 for the 3 ft beam, n = 5: zeros ω_i², poles p_i² with ω_i < p_i < ω_{i+1}."""
    n = 5
    num, den = BeamModel(BEAM, n).polynomials(0.0, digits=30)
    with mpmath.workdps(30):
        zeros = sorted(-r.real for r in mpmath.polyroots(num, maxsteps=200, extraprec=200))
        poles = sorted(-r.real for r in mpmath.polyroots(den[:-1], maxsteps=200, extraprec=200))
    w2 = BEAM.omegas(n) ** 2
    assert np.allclose([float(z) for z in zeros], w2, rtol=1e-12, atol=0)
    for i in range(n):
        assert w2[i] < float(poles[i]) and (i == n - 1 or float(poles[i]) < w2[i + 1])


@st.composite
def _positive_gains(draw):
    n = draw(st.integers(1, 5))
    ratios = draw(st.lists(st.floats(1.5, 10.0), min_size=n, max_size=n))
    w2 = np.cumprod(ratios)
    K = np.array(draw(st.lists(st.floats(0.01, 1.0), min_size=n, max_size=n)))
    total = draw(st.floats(0.05, 0.95))
    return w2, K / K.sum() * total


@given(_positive_gains())
def test_root_locations_3_12_for_positive_gains(data):
    """(3.12) whenever all K_i > 0 and ΣK_i < 1 (consequence of a_n(−ω_i²) = ω_i²K_iΠ(ω_j² − ω_i²)).

    Roots by mpmath.polyroots at 30 digits from exact-in-binary inputs; the sign
    argument guarantees each root is separated from −ω_i² by a margin far above 1e-25.
    """
    w2, K = data
    n = len(w2)
    with mpmath.workdps(30):
        coeffs = _secular_coeffs(w2, K, "mp", prec=200)  # exact inputs: exact to 200 bits
        found = mpmath.polyroots(coeffs, maxsteps=400, extraprec=400)
        assert all(abs(mpmath.im(r)) < mpmath.mpf("1e-20") * abs(r) for r in found)
        roots = sorted((mpmath.re(r) for r in found), reverse=True)
    for i in range(n - 1):
        assert -w2[i + 1] < roots[i] < -w2[i]
    assert roots[n - 1] < -w2[n - 1]


# -- findings -----------------------------------------------------------------------------

def test_findings_structure_and_content():
    fs = findings()
    assert fs and all(set(f) == {"claim", "printed", "computed", "why"} for f in fs)
    claims = " | ".join(f["claim"] for f in fs)
    assert "Lemma 3.1" in claims and "Fig. 3.6" in claims
    lemma = next(f for f in fs if f["claim"].startswith("Lemma 3.1"))
    assert "Σ" in lemma["printed"] and "Π" in lemma["computed"]
    fig = next(f for f in fs if "Fig. 3.6" in f["claim"])
    assert "K_{n+1}" in fig["computed"]
    fs[0]["claim"] = "mutated"
    assert findings()[0]["claim"] != "mutated"   # a fresh copy each call


def test_K1_bound_finding_numbers():
    """K_1(L) = Φ_1 φ_1(L) = 2Φ_1 ≈ 1.566 exceeds the printed bound 1.54."""
    with mpmath.workdps(30):
        K1 = Phi(1, 25) * mode_shape_mp(1, 1, 1, 25)
        assert abs(mode_shape_mp(1, 1, 1, 25) - 2) < mpmath.mpf("1e-20")
    assert K1 > 1.54 and math.isclose(float(K1), 1.5659835, rel_tol=1e-7)
    assert any("1.54" in f["printed"] and "1.56598" in f["computed"] for f in findings())


def test_lemma31_printed_sum_vs_product():
    n = 3
    s = numerator_symbols(n)
    num_sum, _ = printed_lemma31(n)
    num_prod, _ = printed_lemma31(n, product=True)
    k = sp.Symbol("k", real=True)
    collocated = derive_transfer_function(n).numerator_at({p: 0 for p in s.phi})
    assert zero_difference(num_prod, k * collocated.subs(s.lam, s.s**2))
    assert sp.Poly(num_sum / k, s.s).degree() == 2


# -- API ----------------------------------------------------------------------------------

@pytest.mark.parametrize("bad", [0, -1, 1.0, True, "2"])
def test_invalid_n(bad):
    with pytest.raises(ValueError):
        derive_transfer_function(bad)
    with pytest.raises(ValueError):
        prove_numerator_identities(bad)


def test_unknown_keywords_raise():
    with pytest.raises(TypeError):
        prove_numerator_identities(2, method="expand")
    with pytest.raises(TypeError):
        derive_transfer_function(2, cache=False)
    with pytest.raises(ValueError):
        printed_reversed(2, sign=0)
    with pytest.raises(ValueError):
        printed_recursion(2, gain_index=4)


def test_cached_and_immutable():
    assert derive_transfer_function(3) is derive_transfer_function(3)
    d = derive_transfer_function(3)
    with pytest.raises(TypeError):
        d.M[0, 1] = 0
    r = prove_numerator_identities(3)
    r["leading_coefficient"] = False
    assert prove_numerator_identities(3)["leading_coefficient"] is True
    r = prove_printed_identities(3)
    r["numerator_3_8"] = False
    assert prove_printed_identities(3)["numerator_3_8"] is True


def test_all_names_exist():
    # the module's doctests run in tests/test_doctests.py
    for name in numerator_module.__all__:
        assert hasattr(numerator_module, name)


def test_zero_difference_paths_agree_with_expand():
    """zero_difference's three routes (ring, point refutation, expand) give sp.expand's answer,
    including a rational difference that vanishes at the refutation point but not identically."""
    from flexsym.numerator import _differ_at_a_point, zero_difference

    lam, w = sp.symbols("lambda omega", positive=True)
    t = sp.Rational(3, 2)  # the refutation point's first coordinate (λ sorts first)
    cases = [
        ((lam + w**2) ** 3, sp.expand((lam + w**2) ** 3)),          # polynomial identity: ring
        ((lam + w**2) ** 3, sp.expand((lam - w**2) ** 3)),          # polynomial, not equal
        (lam**2 * (1 + w**2 / lam) ** 2, (lam + w**2) ** 2),        # rational identity: expand
        (1 / lam + w, 1 / lam - w),                                  # refuted at the point
        ((lam - t) / lam, sp.Integer(0)),                            # zero at the point only
    ]
    for lhs, rhs in cases:
        assert zero_difference(lhs, rhs) == (sp.expand(lhs - rhs) == 0), (lhs, rhs)
    assert not _differ_at_a_point((lam - t) / lam, sp.Integer(0), [lam, w])


def test_ring_images_are_the_expressions_read_back():
    """zero_difference maps a derived expression back into ℚ[its symbols] by renaming the
    generators of the ring it came from; that is the polynomial ``from_expr`` reads from it."""
    import sympy as sp

    from flexsym import numerator as num_mod

    d = num_mod.derive_transfer_function(3)
    s = d.symbols
    for expr in (d.numerator, d.det, d.dn, d.numerator_coeff(2),
                 d.numerator_at(dict(zip(s.phi, s.Phi)))):
        assert expr in num_mod._RING_IMAGES
        gens = tuple(sorted(expr.free_symbols, key=sp.default_sort_key))
        ring = sp.ring(gens, sp.QQ)[0]
        assert num_mod._in_ring(ring, expr) == ring.from_expr(expr)
