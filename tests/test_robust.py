"""Tests of flexsym.robust: certified stability intervals and maps, certified margins.

Reference values come from closed forms (Routh's conditions, first- and second-order
loops), from python-control's ``stability_margins`` and from dense float64 scans, which
are compared only where they are trustworthy (away from stability boundaries, where the
float64 eigenvalues cannot misjudge the sign of a real part).
"""
from __future__ import annotations

import importlib
import inspect
import json
import math
import pickle
from fractions import Fraction

import control
import flint
import mpmath
import numpy as np
import pytest
from hypothesis import example, given
from hypothesis import strategies as st

from flexsym import robust
from flexsym.errors import AssumptionError, CertificationError
from flexsym.model import BeamModel
from flexsym.robust import (
    DROP,
    PAIR,
    ZERO,
    Bound,
    callable_family,
    loop_family,
    margins,
    polynomial_family,
    routh_count,
    stability_intervals,
    stability_map,
)
from flexsym.thesis import beam_3ft
from flexsym.thesis.printed import TABLE_3_2

BEAM = beam_3ft()
SCAN = 10_000  # points of the dense float64 scans

positive_rationals = st.fractions(min_value=Fraction(1, 10), max_value=10, max_denominator=12)


def _fq(x: Fraction):
    return flint.arb(flint.fmpq(x.numerator, x.denominator))


def _contains(ball, x: Fraction) -> bool:
    """The arb ball contains the exact rational x (checked exactly: x is a dyadic or the
    ball is compared at 256 bits)."""
    with flint.ctx.workprec(256):
        return bool(ball.contains(_fq(x)) or ball.overlaps(_fq(x)))


def _float_scan(coeffs: np.ndarray):
    """max Re s and a root scale per row of descending float64 coefficients (batched
    companion eigenvalues)."""
    c = coeffs / coeffs[:, :1]
    n = c.shape[1] - 1
    comp = np.zeros((c.shape[0], n, n))
    comp[:, 0, :] = -c[:, 1:]
    if n > 1:
        comp[:, np.arange(1, n), np.arange(n - 1)] = 1.0
    ev = np.linalg.eigvals(comp)
    return ev.real.max(axis=1), 1.0 + np.abs(ev).max(axis=1)


def _scan_states(res, ps, rel: float):
    """Certified state at each scan point, vectorised: 1 stable, 0 unstable, −1 for points
    within rel·(1 + |p|) of a boundary bracket (the scan is not trusted there) or undecided."""
    ps = np.asarray(ps, dtype=float)
    out = np.full(ps.shape, -1, dtype=int)
    for iv in res.intervals:
        if iv.stable is None:
            continue
        lo = float(iv.lo.mid()) + float(iv.lo.rad())
        hi = float(iv.hi.mid()) - float(iv.hi.rad())
        inside = (ps >= lo) & (ps <= hi)
        out[inside] = int(iv.stable)
    for b in res.boundaries:
        near = np.abs(ps - float(b.where.mid())) <= rel * (1 + np.abs(ps)) + float(b.where.rad())
        out[near] = -1
    return out


# --------------------------------------------------------------------------
# Routh and Hurwitz
# --------------------------------------------------------------------------
@given(st.lists(st.integers(-6, 6).filter(bool), min_size=1, max_size=6),
       st.lists(st.tuples(st.integers(-5, 5).filter(bool), st.integers(1, 5)), max_size=3))
def test_routh_count_equals_the_number_of_rhp_roots(real_roots, pairs):
    """A polynomial built from its roots (nonzero real parts, so no axis root): the Routh
    count equals the number of roots with Re s > 0 (Routh's theorem) unless the array is
    singular, which is then reported, never miscounted."""
    poly = np.array([1.0])
    for r in real_roots:
        poly = np.polymul(poly, [1, -r])
    for re, im in pairs:
        poly = np.polymul(poly, [1, -2 * re, re * re + im * im])
    expected = sum(r > 0 for r in real_roots) + 2 * sum(re > 0 for re, _ in pairs)
    try:
        assert routh_count([int(c) for c in poly]) == expected
    except CertificationError:
        pass  # a zero in the first column without an axis root (Routh's singular case)


@given(st.lists(st.fractions(min_value=-5, max_value=5, max_denominator=4), min_size=2,
                max_size=6))
def test_orlando_formula(roots):
    """Δ_{n−1} = (−1)^{n(n−1)/2} a_n^{n−1} Π_{i<j}(s_i + s_j) ([Gantmacher] XV §7), exactly,
    for a polynomial with rational roots: the basis of every Δ-boundary certificate."""
    poly = [Fraction(1)]
    for r in roots:
        poly = [a - r * b for a, b in zip(poly + [0], [0] + poly)]
    desc = [flint.fmpq(c.numerator, c.denominator) for c in poly]
    n = len(roots)
    prod = Fraction(1)
    for i in range(n):
        for j in range(i + 1, n):
            prod *= roots[i] + roots[j]
    expected = (-1) ** (n * (n - 1) // 2) * prod
    got = robust._hurwitz_det(desc, 64)
    assert got == flint.fmpq(expected.numerator, expected.denominator)


# --------------------------------------------------------------------------
# one parameter: closed forms
# --------------------------------------------------------------------------
@given(positive_rationals, positive_rationals, positive_rationals)
@example(Fraction(1), Fraction(1), Fraction(1))
def test_third_order_gain_range_is_routh(a, b, c):
    """χ = (s + a)(s + b)(s + c) + k: Routh gives exactly −abc < k < e₁e₂ − abc (e₁ = a + b + c,
    e₂ = ab + bc + ca); the crossing at the upper end is the pair ±j√e₂."""
    e1, e2, e3 = a + b + c, a * b + b * c + c * a, a * b * c
    k_lo, k_hi = -e3, e1 * e2 - e3
    fam = polynomial_family([1, str(e1), str(e2), [1, str(e3)]], "k")
    res = stability_intervals(fam, k_lo - 1, k_hi + 1)
    assert res.complete and res.method == "exact"
    (iv,) = res.stable
    assert _contains(iv.lo, k_lo) and _contains(iv.hi, k_hi)
    assert iv.lo.is_exact() or iv.lo.rad() <= 1e-12 * abs(float(k_lo))
    lower, upper = res.boundaries
    assert lower.kinds == (ZERO,) and upper.kinds == (PAIR,)
    assert lower.unique and upper.unique and lower.changes_stability and upper.changes_stability
    assert (upper.rhp_left, upper.rhp_right) == (0, 2)
    assert math.isclose(upper.omega_estimate, math.sqrt(e2), rel_tol=1e-6)


@given(st.integers(1, 12), st.integers(1, 12), st.integers(1, 12))
def test_third_order_loop_gain_family(a, b, c):
    """The same through loop_family on a python-control plant with integer coefficients
    (float64, taken exactly), and the same loop through callable and ball families:
    every method encloses the exact Routh boundary."""
    P = control.tf([1], np.polymul(np.polymul([1, a], [1, b]), [1, c]).tolist())
    e1, e2, e3 = a + b + c, a * b + b * c + c * a, a * b * c
    k_hi = Fraction(e1 * e2 - e3)
    exact = stability_intervals(loop_family(P, parameters=("k",)), 0, 2 * float(k_hi))
    generic = stability_intervals(
        callable_family(lambda k: [1, e1, e2, e3 + k], 3, "k"), 0, 2 * float(k_hi))
    balls = stability_intervals(
        polynomial_family([1, e1, e2, [flint.arb(1), e3]], "k"), 0, 2 * float(k_hi))
    assert (exact.method, generic.method, balls.method) == ("exact", "generic", "ball")
    for res in (exact, generic, balls):
        assert res.complete
        (iv,) = res.stable
        assert float(iv.lo) == 0 and _contains(iv.hi, k_hi)
        assert float(iv.hi.rad()) <= 1e-11 * float(k_hi)
    assert balls.boundaries[-1].unique and not generic.boundaries[-1].unique


def test_degree_drop_is_detected():
    """P = (s + 2)/(s + 1): χ = (1 + k)s + (1 + 2k) drops degree at k = −1 (an ill-posed
    loop, 1 + k D = 0); stable iff 1 + k and 1 + 2k have one sign: k < −1 or k > −1/2."""
    res = stability_intervals(loop_family(control.tf([1, 2], [1, 1]), parameters=("k",)), -3, 3)
    assert [(float(i.lo), float(i.hi)) for i in res.stable] == [(-3, -1), (-0.5, 3)]
    assert [(float(i.lo), float(i.hi)) for i in res.unstable] == [(-1, -0.5)]
    (drop,) = res.degree_drops
    assert float(drop.where) == -1 and drop.kinds == (DROP,) and drop.changes_stability
    assert "∞" in drop.crossing


def test_touching_root_splits_the_stable_interval():
    """χ = s² + p²s + 1 is stable for p ≠ 0; at p = 0 the roots ±j touch the axis (Δ₁ = p²,
    a double zero): the stable set is the range minus one point, which the exact analysis
    proves (no sign change: a ball method could only report it undecided)."""
    res = stability_intervals(polynomial_family([1, [1, 0, 0], 1], "p"), -1, 1)
    assert [(float(i.lo), float(i.hi)) for i in res.stable] == [(-1, 0), (0, 1)]
    (b,) = res.boundaries
    assert b.kinds == (PAIR,) and b.unique and b.changes_stability is False
    assert "multiplicity 2" in b.method


def test_identically_zero_hurwitz_determinant():
    """χ = (s² + 1)(s + p): the roots ±j never move, Δ₂ ≡ 0, never asymptotically stable."""
    res = stability_intervals(polynomial_family([1, [1, 0], 1, [1, 0]], "p"), 0.5, 2)
    (iv,) = res.intervals
    assert iv.stable is False and "≡ 0" in iv.certificate


@given(st.lists(st.tuples(st.integers(-4, 4), st.integers(-4, 4)), min_size=4, max_size=4),
       st.sampled_from([-1, 0, 1]))
def test_intervals_agree_with_a_dense_scan(lin, lead):
    """A random quartic family c_k(p) = α_k + β_k p (and c_4 = 1 + β p), p ∈ [−2, 2]: at every
    point of a 10⁴-point float64 scan that is trustworthy — leading coefficient not small,
    max Re s clearly nonzero, not within 10⁻⁶ of a boundary — the certified state is the
    scan's."""
    desc = [[lead, 1]] + [[b, a] for a, b in lin]
    fam = polynomial_family(desc, "p")
    res = stability_intervals(fam, -2, 2)
    assert res.complete
    ps = np.linspace(-2, 2, SCAN)
    coef = np.stack([np.polyval(c, ps) for c in desc], axis=1)
    ok = np.abs(coef[:, 0]) > 1e-3
    maxre = np.zeros(SCAN)
    scale = np.ones(SCAN)
    maxre[ok], scale[ok] = _float_scan(coef[ok])
    states = _scan_states(res, ps, 1e-6)
    trusted = ok & (np.abs(maxre) > 1e-7 * scale) & (states >= 0)
    assert np.array_equal(states[trusted], (maxre[trusted] < 0).astype(int))
    for p in ps[trusted][::997]:  # the vectorised reading agrees with StabilityIntervals.state
        assert res.state(p) == bool(states[ps == p][0])


def test_ball_and_exact_methods_agree_on_a_random_looking_family():
    fam_exact = polynomial_family([1, [2, -1], [1, 3], [-1, 4], [1, -2, 2]], "p")
    fam_ball = polynomial_family([1, [2, -1], [1, 3], [-1, 4], [1, -2, flint.arb(2)]], "p")
    a = stability_intervals(fam_exact, -3, 5)
    b = stability_intervals(fam_ball, -3, 5)
    assert [i.stable for i in a.intervals] == [i.stable for i in b.intervals]
    for x, y in zip(a.boundaries, b.boundaries):
        assert x.where.overlaps(y.where)


def test_state_space_is_converted_exactly():
    """det(sI − A) and the numerator by the matrix determinant lemma, in exact arithmetic:
    a StateSpace realisation of 1/((s + 1)(s + 2)) gives the transfer function's family."""
    ss = control.ss([[0, 1], [-2, -3]], [[0], [1]], [[1, 0]], [[0]])
    tf = control.tf([1], [1, 3, 2])
    a = loop_family(ss, parameters=("k",))
    b = loop_family(tf, parameters=("k",))
    assert a.exact and a._dicts(64) == b._dicts(64)


# --------------------------------------------------------------------------
# the 3 ft beam: frequency scale f of the 12th-order evaluation model
# --------------------------------------------------------------------------
MODEL = BeamModel(BEAM, 5)
COMP = TABLE_3_2[(0.5, 0.1)]  # the printed minimax compensator, τ = (0.5, 0.1)


@pytest.fixture(scope="module")
def beam_family():
    return loop_family(MODEL, (COMP.rho, COMP.sigma), parameters=("f",), x=0.0)


@pytest.fixture(scope="module")
def beam_intervals(beam_family):
    return stability_intervals(beam_family, 0.05, 20)


@pytest.mark.parametrize("f", [0.05, 0.3, 0.7, 1.9, 7.0, 20.0])
def test_frequency_scaling_matches_directly_built_beams(beam_family, f):
    """The derived dependence (P_f(s) = f⁻²P(s/f), coefficients polynomial in f²) against the
    float64 model of beam.frequency_scaled(f) built from scratch."""
    P = BeamModel(BEAM.frequency_scaled(f), 5).transfer_function(0.0)
    ref = np.polyadd(np.polymul(P.den[0][0], COMP.sigma), np.polymul(P.num[0][0], COMP.rho))
    got = beam_family.float_coefficients(f)
    np.testing.assert_allclose(got / got[0], ref / ref[0], rtol=1e-10, atol=0)


def test_frequency_scaling_check_has_teeth():
    """The built-in verification rejects a wrong scaling law (gain exponent −1 instead of −2)."""
    loop = robust._Loop(MODEL, None, 0.0, "position", None)
    loop.gain_exponent = -1
    with pytest.raises(CertificationError, match="frequency scaling check failed"):
        robust._verify_frequency_scaling(loop, 0)


def test_beam_frequency_scale_interval(beam_intervals):
    """The printed minimax design of Table 3.2 on BeamModel(beam_3ft(), 5), f ∈ [0.05, 20]: one
    stable interval around the nominal f = 1, enclosed to 1e-12, every boundary a unique pair
    crossing."""
    res = beam_intervals
    assert res.complete and res.method == "ball"
    (iv,) = res.stable
    assert res.state(1.0) is True
    lo, hi = float(iv.lo.mid()), float(iv.hi.mid())
    assert 0.9 < lo < 1 < hi < 1.35
    for end in (iv.lo, iv.hi):
        assert float(end.rad()) <= 1e-12 * float(end.mid())
    assert all(b.unique and b.kinds == (PAIR,) for b in res.boundaries)


def test_beam_interval_agrees_with_a_dense_scan(beam_intervals, beam_family):
    """10⁴ log-spaced f: float64 eigenvalues of the closed loop (coefficients from the f = 1
    float64 model scaled in numpy, independently of the ball arithmetic) agree with the
    certified state wherever max Re s is clearly nonzero; a float64 bisection of max Re s
    lands inside each certified endpoint's bracket to 1e-9."""
    P = MODEL.transfer_function(0.0)
    n1, d1 = np.asarray(P.num[0][0]), np.asarray(P.den[0][0])
    m = len(d1) - 1

    def coeffs(f):  # f^m d(s/f) and f^(m-2) n(s/f), descending
        d = d1 * f ** np.arange(len(d1))
        nn = n1 * f ** (np.arange(len(n1)) + (m - 2 - (len(n1) - 1)))
        return np.polyadd(np.polymul(d, COMP.sigma), np.polymul(nn, COMP.rho))

    fs = np.geomspace(0.05, 20, SCAN)
    maxre, scale = _float_scan(np.array([coeffs(f) for f in fs]))
    states = _scan_states(beam_intervals, fs, 1e-4)
    trusted = (np.abs(maxre) > 1e-9 * scale) & (states >= 0)
    assert trusted.sum() > 0.99 * SCAN
    assert np.array_equal(states[trusted], (maxre[trusted] < 0).astype(int))
    from scipy.optimize import brentq

    iv = beam_intervals.stable[0]
    for end in (iv.lo, iv.hi):
        c = float(end.mid())
        root = brentq(lambda f: _float_scan(coeffs(f)[None, :])[0][0], c * 0.999, c * 1.001,
                      xtol=1e-14)
        assert abs(root - c) <= 1e-9 * c


def test_beam_boundaries_from_direct_models(beam_intervals):
    """Just inside and outside each certified endpoint (±10⁻⁶ relative), the closed loop with
    BeamModel(beam.frequency_scaled(f), 5) built from scratch is stable / unstable."""
    iv = beam_intervals.stable[0]
    C = control.tf(COMP.rho, COMP.sigma)
    for end, inside in ((iv.lo, +1), (iv.hi, -1)):
        for side in (+1, -1):
            f = float(end.mid()) * (1 + side * inside * 1e-6)
            L = BeamModel(BEAM.frequency_scaled(f), 5).transfer_function(0.0) * C
            poles = control.feedback(L, 1).poles()
            assert (poles.real.max() < 0) == (side == 1), (f, poles.real.max())



# --------------------------------------------------------------------------
# closed loops given by their state matrix: det(sI − M0 − p M1)
# --------------------------------------------------------------------------
small_int_matrices = st.lists(st.integers(-4, 4), min_size=9, max_size=9).map(
    lambda v: np.array(v, float).reshape(3, 3))


@given(small_int_matrices, small_int_matrices, st.integers(-24, 24), st.booleans())
@example(np.zeros((3, 3)), np.eye(3), 3, False)  # rank M1 = 3: degree 3 in p
def test_matrix_family_is_the_characteristic_polynomial(M0, M1, eighths, squared):
    """At a dyadic p = k/8 the family's coefficients are exact balls equal to those of
    det(sI − M0 − p M1) (or p² M1), computed independently by SymPy's Berkowitz charpoly in
    exact arithmetic."""
    import sympy as sp

    fam = robust.matrix_family(M0, M1, "p", squared=squared)
    assert fam.exact and fam.squared == (squared,)
    q = sp.Rational(eighths, 8)
    M = sp.Matrix(M0.astype(int)) + (q ** 2 if squared else q) * sp.Matrix(M1.astype(int))
    ref = M.charpoly(sp.Symbol("s")).all_coeffs()
    got = fam.coefficients(Fraction(eighths, 8))
    assert all(c.is_exact() for c in got)
    assert got == [flint.arb(flint.fmpq(int(c.p), int(c.q))) for c in ref]


def test_matrix_family_float_coefficients_are_numpy_poly():
    """Float64 evaluation against numpy.poly of the matrix (the defining property, 8×8)."""
    rng = np.random.default_rng(7)
    A, B = rng.normal(size=(8, 8)), np.diag(rng.normal(size=8))
    fam = robust.matrix_family(A, B, "f", squared=True)
    for f in (0.1, 0.9, 3.0):
        np.testing.assert_allclose(fam.float_coefficients(f), np.poly(A + f * f * B),
                                   rtol=1e-9, atol=1e-9)


def test_matrix_family_known_intervals():
    """Companion matrices: (s + 1)³ + k is stable iff −1 < k < 8; s³ + 2s² + 2s + f² (the
    constant term f² enters through M1) iff 0 < f² < a₂a₁ = 4 (Routh), so f ∈ (0, 2)."""
    comp = [[0, 1, 0], [0, 0, 1], [-1, -3, -3]]
    res = stability_intervals(robust.matrix_family(comp, [[0, 0, 0]] * 2 + [[-1, 0, 0]], "k"),
                              -5, 20)
    assert [(float(i.lo.mid()), float(i.hi.mid())) for i in res.stable] == [(-1.0, 8.0)]
    assert res.method == "exact" and all(i.lo.rad() == 0 for i in res.stable)
    res = stability_intervals(robust.matrix_family(
        [[0, 1, 0], [0, 0, 1], [0, -2, -2]], [[0, 0, 0]] * 2 + [[-1, 0, 0]], "f", squared=True),
        0.5, 3)
    assert [(float(i.lo), float(i.hi)) for i in res.stable] == [(0.5, 2.0)]
    assert res.state(2.5) is False


def test_matrix_family_of_the_beam_loop_agrees_with_loop_family(beam_intervals):
    """The loop of the printed Table 3.2 compensator as a state matrix: the modal realisation
    (2.26) of the float64 model (only the −ω_i² entries scale, by f²) in feedback with a
    realisation of the compensator.  Its certified interval (exact arithmetic on the float64
    data) and the ball-arithmetic interval from the beam (loop_family) are two certificates of
    two slightly different loops: the float64 modal data carry relative errors ~1e-15, which
    move a simple boundary by that times its condition (measured difference 1.6e-13
    relative); 1e-9 would expose any mismatch of the scaling law (a 1e-6 change of f moves
    the crossing pair visibly)."""
    G = MODEL.state_space([0.0])
    A, B, C = (np.asarray(M, float) for M in (G.A, G.B, G.C))
    K = control.ss(control.tf(COMP.rho, COMP.sigma))
    Ac, Bc, Cc, Dc = (np.asarray(M, float) for M in (K.A, K.B, K.C, K.D))
    stiff = np.zeros_like(A)
    for j in range(A.shape[0] // 2):
        stiff[2 * j + 1, 2 * j] = A[2 * j + 1, 2 * j]
    M0 = np.block([[A - stiff - B @ Dc @ C, -B @ Cc], [Bc @ C, Ac]])
    M1 = np.zeros_like(M0)
    M1[:A.shape[0], :A.shape[0]] = stiff
    res = stability_intervals(robust.matrix_family(M0, M1, "f", squared=True), 0.05, 20)
    assert res.complete and res.method == "exact"
    (iv,), (ref,) = res.stable, beam_intervals.stable
    for a, b in ((iv.lo, ref.lo), (iv.hi, ref.hi)):
        assert abs(float(a.mid()) / float(b.mid()) - 1) < 1e-9


def test_observer_family_is_the_scaled_evaluation_model():
    """observer_family over f against the closed loop built from scratch with
    BeamModel(beam.frequency_scaled(f), 5) (its modes, B and C recomputed) and the same
    observer controller on BeamModel(beam, 1): the characteristic polynomials agree to
    float64 accuracy of numpy.poly on a 16×16 matrix (relative to the largest coefficient);
    and over k, the family at k = 1 is the same loop."""
    from flexsym.spillover import closed_loop_matrix

    G = BeamModel(BEAM, 1).state_space([0.0])
    rom = tuple(np.asarray(M, float) for M in (G.A, G.B, G.C))
    K = np.asarray(control.acker(rom[0], rom[1], [-1, -2, -1 + 1j, -1 - 1j]), float)
    K = K.reshape(1, 4)
    L = np.asarray(control.acker(rom[0].T, rom[2].T, [-3, -4, -2 + 2j, -2 - 2j]), float)
    L = L.reshape(4, 1)
    plant = tuple(np.asarray(M, float) for M in
                  (lambda E: (E.A, E.B, E.C))(MODEL.state_space([0.0])))
    fam = robust.observer_family(plant, rom, K, L, "f")
    for f in (0.65, 1.0, 2.5):
        E = BeamModel(BEAM.frequency_scaled(f), 5).state_space([0.0])
        ref = np.poly(closed_loop_matrix((E.A, E.B, E.C), rom, K, L))
        got = fam.float_coefficients(f)
        assert np.max(np.abs(got - ref)) <= 1e-9 * np.max(np.abs(ref)), f
    famk = robust.observer_family(plant, rom, K, L, "k")
    np.testing.assert_allclose(famk.float_coefficients(1.0), fam.float_coefficients(1.0),
                               rtol=1e-12, atol=0)
    damped = (plant[0] - 0.01 * np.eye(plant[0].shape[0]), plant[1], plant[2])
    with pytest.raises(ValueError, match="undamped modal"):
        robust.observer_family(damped, rom, K, L, "f")

# --------------------------------------------------------------------------
# two parameters
# --------------------------------------------------------------------------
def test_map_of_a_third_order_family():
    """s³ + a s² + b s + 1, stable iff a, b > 0 and ab > 1: every proved box is on the right
    side of the curve, every undecided box meets it or an axis, and the leaves tile the box."""
    fam = polynomial_family([1, {(1, 0): 1}, {(0, 1): 1}, 1], ("a", "b"))
    m = stability_map(fam, ((-1, 4), (-1, 4)), depth=6)
    assert abs(sum(m.fractions.values()) - 1) < 1e-15
    for box in m.boxes:
        a0, a1, b0, b1 = box.bounds
        if box.status == "stable":
            assert a0 >= 0 and b0 >= 0 and a0 * b0 >= 1
        elif box.status == "unstable":
            assert a1 <= 0 or b1 <= 0 or a1 * b1 <= 1
        else:
            assert box.level == 6 and (a0 * b0 <= 1 <= a1 * b1 or a0 <= 0 or b0 <= 0)
    assert m.fractions["undecided"] < 0.1
    assert {b.certificate for b in m.boxes} == {"zero-exclusion", "coefficient sign", ""}


def test_map_agrees_with_one_parameter_slices():
    """The (k, f) map of a loop, against stability_intervals along k at a fixed f."""
    P = control.tf([1], [1, 2, 2, 0])
    C = control.tf([1, 1], [1, 5])
    fam2 = loop_family(P, C, parameters=("k", "f"))
    m = stability_map(fam2, ((0, 40), (0.5, 2)), depth=5)
    res = stability_intervals(loop_family(P, control.tf([1, 1], [1, 5]), parameters=("k",)), 0, 40)
    # f = 1 is a box edge at depth 5: boxes with f-range containing 1
    for box in m.boxes:
        k0, k1, f0, f1 = box.float_bounds()
        if f0 <= 1 <= f1 and box.status != "undecided":
            for k in np.linspace(k0, k1, 5)[1:-1]:
                assert res.state(k) in (box.status == "stable", None)


# --------------------------------------------------------------------------
# margins
# --------------------------------------------------------------------------
@given(st.floats(0.1, 10), st.floats(1.05, 20))
def test_first_order_margins_closed_form(a, ratio):
    """L = K/(s + a), K = ratio·a > a: ω_c = √(K² − a²), PM = 180° − atan(ω_c/a), delay
    margin PM/ω_c, no gain margin, min|1 + L| = 1 (ω → ∞), ‖T‖∞ = K/(a + K)."""
    K = ratio * a
    L = control.tf([K], [1, a])
    m = margins(L)
    wc = math.sqrt(K * K - a * a)
    pm = 180 - math.degrees(math.atan2(wc, a))
    assert m.gain_crossovers[0].contains(wc, 1e-12) and m.phase_margin.contains(pm, 1e-12)
    assert m.delay_margin.contains(math.radians(pm) / wc, 1e-12)
    assert math.isinf(m.gain_margin.lower) and m.gain_margin_lower == Bound(0.0, 0.0)
    assert m.modulus_margin.contains(1.0, 1e-12) and m.hinf_S.contains(1.0, 1e-12)
    assert m.hinf_T.contains(K / (a + K), 1e-12)
    for b in (m.phase_margin, m.delay_margin, m.modulus_margin, m.hinf_T):
        assert b.rel_width <= 1e-6


@given(st.floats(0.1, 10), st.floats(0.1, 50))
@example(1.0, 1.0)
def test_second_order_margins_closed_form(a, K):
    """L = K/(s(s + a)): ω_c² = (√(a⁴ + 4K²) − a²)/2, PM = atan(a/ω_c); |1 + L|² = g(w),
    w = ω², has its minimum at w* = (K + √(K² + 2Ka²))/2; ‖T‖∞ = 1/(2ζ√(1 − ζ²)) for
    ζ = a/(2√K) < 1/√2, else 1; the gain margins: k > 0 is stable for every k."""
    L = control.tf([K], [1, a, 0])
    m = margins(L)
    with mpmath.workdps(40):
        a_, K_ = mpmath.mpf(a), mpmath.mpf(K)
        wc = mpmath.sqrt((mpmath.sqrt(a_**4 + 4 * K_**2) - a_**2) / 2)
        pm = mpmath.degrees(mpmath.atan(a_ / wc))
        ws = (K_ + mpmath.sqrt(K_**2 + 2 * K_ * a_**2)) / 2
        mm = mpmath.sqrt(((K_ - ws) ** 2 + a_**2 * ws) / (ws**2 + a_**2 * ws))
        z = a_ / (2 * mpmath.sqrt(K_))
        ht = 1 / (2 * z * mpmath.sqrt(1 - z * z)) if z < 1 / mpmath.sqrt(2) else mpmath.mpf(1)
    assert m.phase_margin.contains(float(pm), 1e-12)
    assert m.delay_margin.contains(float(mpmath.radians(pm) / wc), 1e-12)
    assert m.modulus_margin.contains(float(mm), 1e-12)
    assert m.hinf_S.contains(float(1 / mm), 1e-12) and m.hinf_T.contains(float(ht), 1e-12)
    assert m.gain_margin_lower == Bound(0.0, 0.0) and math.isinf(m.gain_margin_upper.lower)


@given(st.integers(1, 6), st.integers(1, 6), st.integers(1, 6), st.floats(0.05, 0.9))
@example(1, 2, 3, 0.1)   # K = 6 = abc: |L(0)| = 1, found by Hypothesis
def test_third_order_margins_against_python_control_and_a_scan(a, b, c, frac):
    """L = K/((s+a)(s+b)(s+c)) with K a fraction of the Routh limit: the gain margin is
    (e₁e₂ − e₃)/K exactly, python-control's gm, pm, sm and a 10⁴-point scan of |T| and of
    the delay margin agree with the certified enclosures.  Where K = abc, |L(0)| = 1 (a gain
    crossover at ω = 0, which ``margins`` refuses with a CertificationError, and only then)."""
    e1, e2, e3 = a + b + c, a * b + b * c + c * a, a * b * c
    K = frac * (e1 * e2 - e3)
    den = np.polymul(np.polymul([1, a], [1, b]), [1, c])
    L = control.tf([K], den)
    try:
        m = margins(L)
    except CertificationError as exc:
        assert "|L(0)| = 1" in str(exc) and abs(K / e3 - 1) < 1e-9, exc
        return
    assert m.gain_margin_upper.contains((e1 * e2 - e3) / K, 1e-12)
    gm, pm, sm, *_ = control.stability_margins(L)
    assert m.gain_margin.contains(gm, 1e-9)
    assert m.modulus_margin.contains(sm, 1e-9)
    if np.isfinite(pm):
        assert m.phase_margin.contains(pm, 1e-9)
        _gms, pms, _sms, _w180, wc, _ws = control.stability_margins(L, returnall=True)
        dm = min(np.radians(np.mod(p, 360)) / w for p, w in zip(pms, wc))
        assert m.delay_margin.contains(dm, 1e-9)
    else:
        assert math.isinf(m.phase_margin.lower) and math.isinf(m.delay_margin.lower)
    w = np.geomspace(1e-3, 1e3, SCAN)
    Ljw = L(1j * w)
    t_scan = np.abs(Ljw / (1 + Ljw)).max()
    s_scan = np.abs(1 + Ljw).min()
    assert t_scan <= m.hinf_T.upper * (1 + 1e-12) and s_scan >= m.modulus_margin.lower * (1 - 1e-12)
    assert t_scan >= m.hinf_T.lower * (1 - 1e-3) and s_scan <= m.modulus_margin.upper * (1 + 1e-3)


def test_beam_margins_against_python_control():
    """The printed Table 3.2 compensator on the 12th-order model at x = 0: certified margins
    contain python-control's (float64, polynomial method) to its accuracy, ~1e-7 relative on
    this badly scaled loop; a 10⁴-point scan never beats the certified modulus margin."""
    C = control.tf(COMP.rho, COMP.sigma)
    m = margins(MODEL, C, x=0.0)
    L = MODEL.transfer_function(0.0) * C
    gm, pm, sm, *_ = control.stability_margins(L)
    assert m.gain_margin.contains(gm, 1e-7)
    assert m.phase_margin.contains(pm, 1e-7)
    assert m.modulus_margin.contains(sm, 1e-6)
    assert m.hinf_S.contains(1 / sm, 1e-6)
    Ljw = L(1j * np.geomspace(0.1, 1e3, SCAN))
    assert np.abs(1 + Ljw).min() >= m.modulus_margin.lower
    assert len(m.gain_crossovers) == 11
    for b in (m.gain_margin, m.phase_margin, m.delay_margin, m.modulus_margin, m.hinf_S,
              m.hinf_T):
        assert b.rel_width <= 1e-6
    json.dumps(m.to_dict())


def test_margins_refuse_an_unstable_loop():
    with pytest.raises(AssumptionError, match="not stable"):
        margins(control.tf([10], [1, 3, 3, 1]))
    with pytest.raises(AssumptionError, match="imaginary axis"):
        margins(control.tf([8], [1, 3, 3, 1]))  # (s + 1)³ + 8 has the roots ±j√3


# --------------------------------------------------------------------------
# results, validation, documentation
# --------------------------------------------------------------------------
def test_results_pickle_and_serialise(beam_intervals):
    """Results cross process boundaries (Dask, multiprocessing): arb balls are encoded
    exactly; to_dict() is JSON."""
    back = pickle.loads(pickle.dumps(beam_intervals))
    for x, y in zip(back.stable, beam_intervals.stable):
        assert x.lo.mid() == y.lo.mid() and x.lo.rad() >= y.lo.rad()
        assert x.lo.contains(y.lo) and x.hi.contains(y.hi)
    d = json.loads(json.dumps(beam_intervals.to_dict()))
    assert float(d["stable_intervals"][0]["lo"]) == pytest.approx(float(back.stable[0].lo.mid()))
    m = stability_map(polynomial_family([1, {(1, 0): 1}, {(0, 1): 1}], ("p", "q")),
                      ((-1, 1), (-1, 1)), depth=2)
    assert pickle.loads(pickle.dumps(m)).counts == m.counts
    json.dumps(m.to_dict())


@pytest.mark.parametrize("call, match", [
    (lambda: stability_intervals(polynomial_family([1, [1, 0]], "p"), 1, 1), "lo < hi"),
    (lambda: stability_intervals(polynomial_family([1, [1, 0]], "p"), 0, math.nan), "finite"),
    (lambda: stability_intervals(polynomial_family([1, [1, 0]], "p"), 0, 1, rel_width=0.5),
     "rel_width"),
    (lambda: stability_intervals(polynomial_family([1, [1, 0]], "p", squared=True), -1, 1),
     "squared"),
    (lambda: stability_intervals(polynomial_family([1, {(1, 0): 1}], ("p", "q")), 0, 1),
     "one-parameter"),
    (lambda: loop_family(control.tf([1, 0, 0], [1, 1]), parameters=("k",)), "improper"),
    (lambda: loop_family(control.tf([1], [1, 1]), parameters=("z",)), "parameters"),
    (lambda: loop_family(MODEL, parameters=("f",)), "sensor position"),
    (lambda: loop_family(control.tf([1], [1, 1]), x=0.5), "only used with a BeamModel"),
    (lambda: loop_family(control.tf([[[1]], [[1]]], [[[1, 1]], [[1, 2]]])), "SISO"),
    (lambda: polynomial_family([1, [1, "x"]], "p"), "decimal"),
    (lambda: stability_map(polynomial_family([1, {(1, 0): 1}], ("p", "q")), ((0, 1),)), "box"),
    (lambda: margins(control.tf([1], [1, 1]), rtol=1.0), "rtol"),
])
def test_bad_input_is_refused(call, match):
    with pytest.raises(ValueError, match=match):
        call()


def test_public_functions_document_parameters_returns_examples():
    """numpydoc Parameters/Returns/Examples on every public function and method
    (the checker of tests/test_docstrings.py)."""
    from test_docstrings import documented_parameters, sections, signature_parameters

    funcs = [getattr(robust, n) for n in robust.__all__ if inspect.isfunction(getattr(robust, n))]
    funcs += [robust.CharacteristicFamily.coefficients,
              robust.CharacteristicFamily.float_coefficients,
              robust.StabilityIntervals.state, robust.StabilityIntervals.to_dict,
              robust.StabilityMap.grid, robust.StabilityMap.to_dict, robust.Margins.to_dict]
    for func in funcs:
        s = sections(inspect.getdoc(func))
        expected = [p for p in signature_parameters(func)]
        if expected:
            documented = [p.lstrip("*") for p in documented_parameters(s["Parameters"])]
            assert [p.lstrip("*") for p in expected] == documented, func.__qualname__
        assert "Returns" in s and "Examples" in s, func.__qualname__
        assert any(line.lstrip().startswith(">>> ") for line in s["Examples"])
    importlib.import_module("flexsym").robust  # noqa: B018 - the package exports the module


@pytest.mark.slow
def test_beam_map_over_gain_and_frequency_scale(beam_intervals):
    """(~6 s CPU, 20 s on the loaded 2-core machine.)  The (k, f) map of the Table 3.2
    design on the 12th-order model agrees with the certified f-interval at k = 1: a box
    proved stable whose k-range holds 1 has its f-range inside the stable interval, a box
    proved unstable has none of it."""
    C = control.tf(COMP.rho, COMP.sigma)
    fam = loop_family(MODEL, C, parameters=("k", "f"), x=0.0)
    m = stability_map(fam, ((0.5, 2.5), (0.8, 1.4)), depth=5)
    (iv,) = beam_intervals.stable
    f_lo, f_hi = float(iv.lo.mid()), float(iv.hi.mid())
    assert m.counts["stable"] > 0 and m.counts["unstable"] > 0
    for box in m.boxes:
        k0, k1, f0, f1 = box.float_bounds()
        if k0 <= 1 <= k1 and box.status == "stable":
            assert f_lo <= f0 and f1 <= f_hi
        elif k0 <= 1 <= k1 and box.status == "unstable":
            assert f1 <= f_lo or f0 >= f_hi
