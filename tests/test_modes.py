"""Tests of flexsym.modes: eigenproblem (2.16)–(2.18), k_i L, mode shapes, Φ_i."""
from __future__ import annotations

import ast
import hashlib
import inspect
import json
import math
import os
from fractions import Fraction

import flint
import mpmath
import numpy as np
import pytest
from hypothesis import example, given
from hypothesis import strategies as st

from flexsym import modes
from flexsym.modes import (
    Phi, Phi_arb, derive_kL_asymptotic, derive_modes, kL, kL_arb, kL_asymptotic, kL_float,
    kL_offset, mode_constants, mode_shape, mode_shape_arb, mode_shape_mp, mode_shape_textbook,
    sigma, sigma_arb, stable_mode_shape_expression,
)

# Reference values from the literature.
# Source: R. D. Blevins, "Formulas for Natural Frequency and Mode Shape", Van Nostrand
# Reinhold, 1979, Table 8-1 (clamped-free beam): λ_i = k_i L and σ_i to 9 digits.
BLEVINS_CLAMPED_FREE = [
    (1, "1.87510407", "0.734095514"),
    (2, "4.69409113", "1.018467319"),
    (3, "7.85475744", "0.999224497"),
    (4, "10.99554073", "1.000033553"),
    (5, "14.13716839", "0.999998550"),
]


@pytest.mark.parametrize("i, lam, sig", BLEVINS_CLAMPED_FREE)
def test_literature_values(i, lam, sig):
    """Agreement to half a unit in the last printed place of the reference."""
    for ref, val in ((lam, kL(i, 20)), (sig, sigma(i, 20))):
        half_ulp = mpmath.mpf(10) ** -len(ref.split(".")[1]) / 2
        assert abs(val - mpmath.mpf(ref)) <= half_ulp


def test_symbolic_derivation_closes():
    d = derive_modes()
    assert d.checks, "no checks recorded"
    failed = [k for k, ok in d.checks.items() if not ok]
    assert not failed, failed


def test_on_roots_reduction_can_fail():
    """The Gröbner test is not vacuous: (1/L)∫φ² dx = 2 must be rejected."""
    from flexsym.modes import zero_on_roots

    d = derive_modes()
    assert zero_on_roots(d.normalisation - 1)
    assert not zero_on_roots(d.normalisation - 2)
    assert not zero_on_roots(d.Phi - 2 * d.Phi)


def test_stable_form_is_proved_equal():
    _phi, _sig, proved = stable_mode_shape_expression()
    assert proved


@pytest.mark.parametrize("i", [1, 2, 3, 7, 30, 100, 1000, 10000])
def test_kL_solves_characteristic_equation(i):
    """cos kL cosh kL + 1 = 0, checked as (cos kL + sech kL) = 0 at 60 digits."""
    r = kL(i, 50)
    with mpmath.workdps(60):
        resid = mpmath.cos(r) + mpmath.sech(r)
        # |d/du (cos u + sech u)| <= 1.4, so a 50-digit root leaves |resid| <~ 1.4 u 10^-50
        assert abs(resid) < 2 * r * mpmath.mpf(10) ** -50
        # and it is the i-th root: it lies within 0.31 of (2i-1)pi/2
        assert abs(r - (2 * i - 1) * mpmath.pi / 2) < 0.31


def test_kL_against_naive_root_finding():
    """For small i, plain findroot on cos·cosh + 1 at 50 digits agrees."""
    with mpmath.workdps(50):
        for i in range(1, 6):
            naive = mpmath.findroot(lambda u: mpmath.cos(u) * mpmath.cosh(u) + 1,
                                    (2 * i - 1) * mpmath.pi / 2)
            assert abs(naive - kL(i, 45)) < mpmath.mpf(10) ** -40


@given(st.integers(1, 10000), st.integers(1, 60))
@example(1, 1).via("smallest case")
@example(10000, 60)
def test_kL_digits_are_correctly_rounded(i, digits):
    """kL(i, D) rounded to D digits equals the certified ball's value rounded to D digits."""
    ball = kL_arb(i, int(3.33 * digits) + 64)
    s_d = mpmath.nstr(kL(i, digits), digits)
    with mpmath.workdps(digits + 30):
        mid = mpmath.mpf(ball.mid().str(digits + 25, radius=False))
        assert mpmath.nstr(mid, digits) == s_d


@pytest.mark.parametrize("i, prec", [(1, 64), (2, 200), (50, 128), (10000, 300)])
def test_kL_arb_encloses(i, prec):
    ball = kL_arb(i, prec)
    flint.ctx.prec = prec + 64  # parse the decimal reference as a (much) thinner ball
    digits = int(prec * 0.302) + 15
    ref = flint.arb(mpmath.nstr(kL(i, digits + 5), digits + 5))
    assert ball.contains(ref)
    assert ball.rad() < flint.arb(2) ** (-prec + 16) * ball.mid().abs_upper()


def test_kL_offset_keeps_relative_precision():
    for i in (20, 100, 1000):
        eps = kL_offset(i, 30)
        with mpmath.workdps(40):
            x0 = (2 * i - 1) * mpmath.pi / 2
            lead = (1 if i % 2 else -1) * 2 * mpmath.exp(-x0)
            # eps = 2sq - 4q^2 + ...: relative deviation from the leading term ~ 2q
            assert abs(eps / lead - 1) < 3 * mpmath.exp(-x0)


def test_asymptotic_series_order():
    series, q, s = derive_kL_asymptotic(4)
    assert series.coeff(q, 1) == 2 * s and series.coeff(q, 2) == -4
    with mpmath.workdps(150):  # e^(-5 x0) at i = 11 is 1e-75: far above 150 digits' noise
        for i in range(3, 12):
            x0 = (2 * i - 1) * mpmath.pi / 2
            err = abs(kL_asymptotic(i, 4) - kL(i, 145))
            # truncation after q^4 leaves O(q^5); coefficients are O(2^5 * 10)
            assert err < 400 * mpmath.exp(-5 * x0)
            # and the q^5 term is really there: the error is not far below it
            assert err > mpmath.exp(-5 * x0) / 100


@pytest.mark.slow  # ~15 s of SymPy series; the default run checks the order-4 series above
def test_asymptotic_series_order_6():
    """Order 6 closes too (its residual needs s² = 1 applied after expanding)."""
    series, q, s = derive_kL_asymptotic(6)
    assert series.coeff(q, 5) * 15 == 2006 * s and series.coeff(q, 6) * 3 == -1516
    with mpmath.workdps(150):
        for i in (3, 6, 9):
            x0 = (2 * i - 1) * mpmath.pi / 2
            err = abs(kL_asymptotic(i, 6) - kL(i, 145))
            assert mpmath.exp(-7 * x0) / 100 < err < 4000 * mpmath.exp(-7 * x0)


def test_kL_float_matches():
    arr = kL_float(50)
    assert arr.shape == (50,)
    for i in (1, 17, 50):
        assert arr[i - 1] == float(kL(i, 30))


# --- mode shapes ---------------------------------------------------------

# Error bound for the float64 routine: the rearranged formula has ~12 operations
# on terms of magnitude <= 2, each with relative error <= 2^-53 (cos, sin, exp are
# faithful to 1 ulp), and the double-double argument keeps |δa| <= 2^-53 |a| 2^-53.
# Hence |error| <= 12 * 2 * 2 * 2^-53 ≈ 5.3e-15; we assert 1e-14.
FLOAT_BOUND = 1e-14


@given(st.integers(1, 1000), st.floats(0.0, 1.0))
@example(1, 0.0).via("clamped end")
@example(1000, 1.0).via("tip, highest mode")
@example(13, 0.9999999999)
@example(700, 1e-300)
def test_float64_mode_shape_matches_high_precision(i, x):
    ref = mode_shape_mp(i, x, 1, 30)  # textbook formula with guard digits
    assert abs(mode_shape(i, x) - float(ref)) <= FLOAT_BOUND


@given(st.integers(1, 1000), st.floats(0.0, 1.0))
def test_float64_within_arb_ball(i, x):
    ball = mode_shape_arb(i, x, 1, prec=60)
    assert abs(ball.mid() - mode_shape(i, x)) <= FLOAT_BOUND + ball.rad()


def test_mode_shape_vectorised_and_scaled():
    x = np.linspace(0, 3, 101)
    v = mode_shape(4, x, L=3.0)
    assert v.shape == (101,)
    assert np.allclose(v, mode_shape(4, x / 3, L=1.0), atol=0, rtol=0)
    assert isinstance(mode_shape(2, 0.5), float)


def test_tip_value():
    """φ_i(L) = 2(−1)^{i+1} for the normalisation of (2.17)."""
    for i in list(range(1, 30)) + [100, 999, 1000]:
        assert abs(mode_shape(i, 1.0) - 2 * (-1) ** (i + 1)) < FLOAT_BOUND


def test_textbook_formula_loses_all_digits():
    """(2.17) evaluated naively in float64: fine for low modes, worthless beyond ~12."""
    good = max(abs(mode_shape_textbook(i, 1.0) - mode_shape(i, 1.0)) for i in range(1, 6))
    assert good < 1e-9
    for i in (15, 20, 30):
        err = abs(mode_shape_textbook(i, 1.0) - mode_shape(i, 1.0))
        assert err > 1e-2, (i, err)  # no correct digit left (true value is ±2)


def test_orthonormality_by_quadrature():
    """∫φ_iφ_j dx = L δ_ij with the float64 routine (Gauss–Legendre, 400 nodes)."""
    nodes, weights = np.polynomial.legendre.leggauss(400)
    x = (nodes + 1) / 2
    w = weights / 2
    shapes = np.array([mode_shape(i, x) for i in range(1, 31)])
    G = (shapes * w) @ shapes.T
    assert np.abs(G - np.eye(30)).max() < 1e-11


def test_Phi_by_quadrature():
    nodes, weights = np.polynomial.legendre.leggauss(400)
    x, w = (nodes + 1) / 2, weights / 2
    for i in (1, 2, 5, 40):
        assert abs(w @ mode_shape(i, x) - Phi(i)) < 1e-13
    with mpmath.workdps(30):
        q = mpmath.quad(lambda x: mode_shape_mp(1, x, 1, 30), [0, 1])
        assert abs(q - Phi(1, 28)) < mpmath.mpf(10) ** -26


def test_Phi_sum_of_squares_parseval():
    """Σ Φ_i² → 1 (Parseval for the constant function), monotonically from below."""
    s = np.cumsum([Phi(i) ** 2 for i in range(1, 2001)])
    assert (np.diff(s) > 0).all() and s[-1] < 1
    assert 1 - s[-1] < 1e-3


def test_mode_shape_mp_and_arb_agree_at_high_precision():
    for i, x in [(1, "0.3"), (37, "0.77"), (500, "1")]:
        ball = mode_shape_arb(i, x, 1, prec=150)
        v = mode_shape_mp(i, x, 1, 45)
        assert ball.rad() <= flint.arb(2) ** -150
        with mpmath.workdps(50):
            assert abs(mpmath.mpf(ball.mid().str(50, radius=False)) - v) < mpmath.mpf(10) ** -43


# --- generated code: the SymPy derivations printed once, checked here ----------


def _return_expr(func) -> str:
    """ast.dump of the expression a one-line function returns (formatting-independent)."""
    body = ast.parse(inspect.getsource(func)).body[0].body
    ret = [node for node in body if isinstance(node, ast.Return)]
    assert len(ret) == 1
    return ast.dump(ret[0].value)


def test_bounded_form_code_is_the_lambdified_derivation():
    """The float64/ball routines evaluate exactly what lambdify generates from the proved
    rearrangement of (2.17), without SymPy (regenerate with modes._bounded_form_source())."""
    for name, source in modes._bounded_form_source().items():
        assert _return_expr(getattr(modes, name)) == ast.dump(
            ast.parse(source).body[0].body[-1].value), name


def test_kL_series_code_is_the_derived_series():
    import sympy as sp

    series, q, _s = derive_kL_asymptotic(4)
    printed = str(sp.horner(series, q))
    assert _return_expr(modes._kL_series) == ast.dump(ast.parse(printed, mode="eval").body)


def test_sigma_closed_form_on_the_roots():
    """σ = sinh u/(cosh u + s), the form mode_constants evaluates (as (1 − s e^{-u})/(1 + s e^{-u})).

    On a root u = k_iL of (2.18), cos u = −sech u and sin u = s cos ε = s tanh u
    (s = (−1)^{i+1}, cos ε > 0); substituted into (2.17)'s σ the difference is zero.
    """
    import sympy as sp

    u = sp.Symbol("u", positive=True)
    for s in (1, -1):
        sig = (sp.cosh(u) - 1 / sp.cosh(u)) / (sp.sinh(u) + s * sp.tanh(u))
        assert sp.simplify((sig - sp.sinh(u) / (sp.cosh(u) + s)).rewrite(sp.exp)) == 0
        assert sp.simplify((sig - (1 - s * sp.exp(-u)) / (1 + s * sp.exp(-u))).rewrite(sp.exp)) == 0
    for i in (1, 2, 3, 8):  # and the premises hold at the numerics' roots
        r, s = kL(i, 50), (-1) ** (i + 1)
        with mpmath.workdps(50):
            assert abs(mpmath.sin(r) - s * mpmath.tanh(r)) < mpmath.mpf(10) ** -45


# --- many modes at once: mode_constants -------------------------------------


def _nstr(value, digits: int) -> str:
    return mpmath.nstr(value, digits, strip_zeros=False)


def _ball_rounds_to(ball, text: str, digits: int) -> bool:
    """The ball's midpoint, read at 25 more digits, rounds to ``text`` (the ball is ~2^-64
    relative thinner than the last printed digit, so this is the true value's rounding)."""
    with mpmath.workdps(digits + 30):
        mid = mpmath.mpf(ball.mid().str(digits + 25, radius=False))
        return _nstr(mid, digits) == text


@given(st.integers(1, 3000), st.integers(1, 3), st.integers(1, 60))
@example(1, 3, 1).via("kL = 2., 5., 8.: the smallest modes at one digit")
@example(4, 1, 2).via("k_4 L = 10.99…: the carry to 11.")
@example(4, 1, 1).via("the carry 1.e+1 at one digit, and Φ = 0.2")
@example(9, 4, 15).via("the ball path and the fixed-point path meet (first = 11 at 15 digits)")
@example(38, 5, 40).via("the two paths at 40 digits (first = 39)")
@example(2, 1, 60)
def test_mode_constants_are_the_single_mode_values(start, count, digits):
    """Each string is the single-mode mpmath value (10 guard digits) rounded, and the rounding
    of the certified balls kL_arb, Phi_arb, sigma_arb: every printed digit is correct."""
    rows = mode_constants(start, count, digits)
    assert [r.i for r in rows] == list(range(start, start + count))
    prec = int(3.33 * digits) + 64
    for r in rows:
        assert r.kL == _nstr(kL(r.i, digits + 10), digits)
        assert r.Phi == _nstr(Phi(r.i, digits + 10), digits)
        assert r.sigma == _nstr(sigma(r.i, digits + 10), digits)
        for ball, text in ((kL_arb(r.i, prec), r.kL), (Phi_arb(r.i, prec), r.Phi),
                           (sigma_arb(r.i, prec), r.sigma)):
            assert _ball_rounds_to(ball, text, digits), (r, text)


@given(st.integers(10**6, 10**9), st.integers(1, 40))
@example(10**9, 30).via("the largest --start of the command line")
def test_mode_constants_for_high_modes(i, digits):
    """Far out (k_iL ~ 10^9, e^{-k_iL} far below any precision) against the arb balls."""
    (r,) = mode_constants(i, 1, digits)
    prec = int(3.33 * digits) + 64
    assert r.kL == _nstr(kL(i, digits + 10), digits)
    for ball, text in ((kL_arb(i, prec), r.kL), (Phi_arb(i, prec), r.Phi),
                       (sigma_arb(i, prec), r.sigma)):
        assert _ball_rounds_to(ball, text, digits), (r, text)


def _exact_rounding(value: Fraction, digits: int) -> tuple[int, int]:
    """(N, e) with value rounded half-up to N·10^(e−digits+1), 10^(digits−1) ≤ N < 10^digits."""
    e = math.floor(math.log10(value))
    while value >= Fraction(10) ** (e + 1):
        e += 1
    while value < Fraction(10) ** e:
        e -= 1
    n = math.floor(value * Fraction(10) ** (digits - 1 - e) + Fraction(1, 2))
    if n == 10**digits:
        n, e = 10 ** (digits - 1), e + 1
    return n, e


@given(st.integers(1, 2**200), st.integers(-700, 60), st.integers(1, 60))
@example(2**60 - 1, -60, 5).via("just below 1: the carry to 1.0000")
@example(5, -1, 1).via("2.5 at one digit: the tie rounds up, as mpmath's to_str")
@example(99995, 0, 4).via("99995 at four digits: the carry to 1.000e+5")
def test_decimal_strings_are_mpmath_nstr(man, exp, digits):
    """The formatter writes the rounded value exactly as mpmath.nstr(..., strip_zeros=False)."""
    with mpmath.workprec(256):  # exact: the mantissa has at most 200 bits
        value = mpmath.ldexp(mpmath.mpf(man), exp)
    n, e = _exact_rounding(Fraction(man) * Fraction(2) ** exp, digits)
    assert modes._decimal_string(n, e, digits) == _nstr(value, digits)


# Today's output of ``flexsym modes --count C --start S --digits D --format json`` (recorded
# from the per-mode kL/Phi/sigma loop before mode_constants replaced it): the JSON must stay
# byte-identical.  sha256 of json.dumps(rows, indent=1) + "\n".
JSON_SHA256 = {
    (10000, 1, 40): "ceb2434445760a6f3644f6a9f14dea3859d5f031fdb8fae52233f7f593748cae",
    (1000, 1, 100): "4c8c2515a6b930ef48b92e8a40015d49e0e912e543fd37ddc270276042cd6c4e",
    (100, 999990, 25): "99b3957efa3a0e0251533f0410a546af7f3f9eb3874f1f7bf41b66244c2020da",
    (200, 7, 60): "9b30c7a21482a3c5dca7b2d92ae6266ab04eab5125f8e466e3a8a241dcc9056b",
    (20, 1, 200): "db5dfb11ce02941b5d1f990aa66e446876f2e96612e797c6c22959f4f106cd5e",
    (50, 1, 1): "08e2e4d5c4639cca52c8ff8b96f21143f4d6653b7d4990794dbded92ae74f9bc",
    (30, 1, 2): "869a85d99c758e094cbd651ab2b2291b46bd542cc86ee22053415b8463f6839d",
    (5, 10**9, 30): "f2db84b8ad50f4f5830c9e1123c6f60ef7d9c5e171b72dc659333d4b2cafcc13",
}


@pytest.mark.parametrize("count, start, digits", sorted(JSON_SHA256))
def test_modes_json_is_byte_identical_to_the_recorded_output(count, start, digits):
    rows = [{"i": r.i, "kL": r.kL, "Phi": r.Phi, "sigma": r.sigma}
            for r in mode_constants(start, count, digits)]
    text = json.dumps(rows, indent=1) + "\n"
    assert hashlib.sha256(text.encode()).hexdigest() == JSON_SHA256[count, start, digits]


def test_mode_constants_reports_progress_and_checks_arguments():
    seen = []
    mode_constants(1, 600, 5, progress=lambda k, total: seen.append((k, total)))
    assert seen == [(256, 600), (512, 600), (600, 600)]
    for args, name in (((0, 1, 5), "start"), ((1, 0, 5), "count"), ((1, 1, 0), "digits")):
        with pytest.raises(ValueError, match=name):
            mode_constants(*args)


# --- bad input -------------------------------------------------------------

@pytest.mark.parametrize("func, args, name", [
    (kL, (0,), "i"), (kL, (1.5,), "i"), (kL, (2.0,), "i"), (kL, (True,), "i"),
    (kL, (1, 0), "digits"), (kL, (1, 2.5), "digits"),
    (mode_shape, (1, -0.1), "x"), (mode_shape, (1, 1.5), "x"), (mode_shape, (1, math.nan), "x"),
    (mode_shape, (1, 0.5, 0.0), "L"), (mode_shape, (1, 0.5, -1.0), "L"),
    (mode_shape, (1, 0.5, math.nan), "L"), (mode_shape, (0, 0.5), "i"),
    (sigma, (-3,), "i"), (Phi, (1, 0), "digits"), (kL_arb, (1, 4), "prec"),
    (mode_shape_mp, (1, "2", 1), "x"), (kL_float, (0,), "n"),
])
def test_bad_input_raises_named_value_error(func, args, name):
    with pytest.raises(ValueError, match=name):
        func(*args)


@given(st.integers(1, 60), st.floats(0.05, 50.0),
       st.lists(st.floats(0.0, 1.0), min_size=1, max_size=8))
def test_mode_shapes_is_mode_shape_of_every_mode(n, L, ts):
    """mode_shapes(n, x) is mode_shape(i, x) for i = 1…n, bit for bit (the sweeps rely on it)."""
    from flexsym.modes import mode_shapes

    x = np.minimum(np.asarray(ts) * L, L)
    ref = np.stack([mode_shape(i, x, L) for i in range(1, n + 1)], axis=-1)
    assert np.array_equal(mode_shapes(n, x, L), ref)
    assert np.array_equal(mode_shapes(n, float(x[0]), L), ref[0])


@pytest.mark.slow
def test_derivation_steps_do_not_depend_on_the_hash_seed():
    """Every step of :func:`derive_modes` is the same expression under two hash seeds (SymPy's
    integrator chose sinh² or cosh² − 1 by the seed before ``_one_square_form``)."""
    import subprocess
    import sys

    code = ("import hashlib, sympy as sp\n"
            "from flexsym.modes import derive_modes\n"
            "print(hashlib.sha256(''.join(sp.srepr(o) for _, o in derive_modes().steps)"
            ".encode()).hexdigest())\n")
    outs = {subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True,
                           env={**os.environ, "PYTHONHASHSEED": seed}).stdout for seed in ("0", "1")}
    assert len(outs) == 1, outs
