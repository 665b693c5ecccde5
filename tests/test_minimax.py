"""Tests of flexsym.minimax: equalizer certificate, assumptions, Example 3.2 values, CLI."""
from __future__ import annotations

import argparse
import json

import numpy as np
import pytest
from hypothesis import assume, example, given, reject, settings
from hypothesis import strategies as st

from flexsym.errors import AssumptionError
from flexsym.minimax import (
    Weights,
    check_assumptions,
    double_integrator_weights,
    flexible_weights,
    lambda0,
    minimax_design,
    minimax_direct,
    minimax_parametrized,
)


def test_double_integrator_optimum_is_certified_equalizer():
    w = double_integrator_weights(1.0, 1.0)
    r = minimax_parametrized([1.0], [1, 0, 0], w, [0.7, 0.4, 0.7, 3.0])
    assert r.converged and r.stable
    # independent check: Z(jω) on a grid not used by the solver
    s = 1j * np.geomspace(1e-3, 1e3, 777)
    chi = np.polyadd(np.polymul([1, 0, 0], r.sigma), r.rho)
    Z = np.abs(w.V(s) * s**2 * np.polyval(r.sigma, s) / np.polyval(chi, s)) ** 2 + \
        np.abs(w.W(s) * np.polyval(r.rho, s) / np.polyval(chi, s)) ** 2
    assert np.max(np.abs(Z / r.lam**2 - 1)) < 1e-10
    assert r.lam > lambda0(w) == pytest.approx(1.0)


def test_direct_method_has_unstable_solution_of_table_3_1():
    w = double_integrator_weights(1.0, 1.0)
    r = minimax_direct([1.0], [1, 0, 0], w, [0.7, 0.4, 0.7, 3.0], equations="coefficients")
    assert r.converged and not r.stable
    assert np.allclose([r.x[0], r.x[1], r.x[2], r.lam], [-0.684, -0.206, 0.670, 1.021], atol=1e-3)


def test_assumptions_reported():
    ok = Weights([1, 1], [1, 0, 0], [1, 0, 0], [1])   # V = (s+1)/s², W = s² for P = 1/s²
    assert set(check_assumptions([1.0], [1, 0, 0], ok)) == {"a", "b", "c", "d"}
    with pytest.raises(AssumptionError, match=r"assumption a\)"):
        check_assumptions([1.0], [1, 0, 0], Weights([1, 1, 1], [1, 0], [1, 0, 0], [1]))
    with pytest.raises(AssumptionError, match=r"assumption b\)"):
        check_assumptions([1.0], [1, 0, 0], Weights([1, -1], [1, 0, 0], [1, 0, 0], [1]))
    with pytest.raises(AssumptionError, match=r"assumption d\)"):
        check_assumptions([1.0], [1, 0, 0], Weights([1, 1], [1, 1, 1], [1, 0, 0], [1]))


@pytest.mark.slow
@settings(max_examples=8, deadline=None)
@given(st.floats(1.0, 6.0), st.floats(0.3, 0.9), st.floats(0.3, 1.0), st.floats(0.05, 0.3))
# λ₀ from the expanded η/γ came out 1.8e-8 above |V(jz)| = λ of the certified equalizer
@example(1.0, 0.375, 1.0, 0.125)
# γ's roots within 1e-7 of the axis near the plant zero j0.375 (γ itself does not vanish there)
# were taken for an axis root: 'assumption c)' refused a solvable problem
@example(1.0, 0.375, 0.375, 0.0625)
def test_random_flexible_plants_stabilise_and_equalise(wp, ratio, tau1, tau2):
    """Plants k(s²+z²)/(s²(s²+p²)) with z < p: the design is a certified stable equalizer."""
    z2 = (ratio * wp) ** 2
    num, den = [0.1, 0.0, 0.1 * z2], [1.0, 0.0, wp**2, 0.0, 0.0]
    w = flexible_weights(num, den, tau1, tau2)
    try:
        r = minimax_design(num, den, w, starts=40, seed=1)
    except RuntimeError:
        # the seeded search found no stable equalizer: discard this example (Hypothesis fails
        # the test as unsatisfiable if that happens for most plants, so it cannot pass vacuously)
        reject()
    assert r.stable and r.max_deviation < 1e-6 and r.identity_residual < 1e-9
    assert r.lam >= lambda0(w) * (1 - 1e-9)


def test_cli_json():
    from flexsym.cli import minimax as cli_minimax

    ap = argparse.ArgumentParser()
    cli_minimax.register(ap.add_subparsers())
    a = ap.parse_args("minimax --example 3.3 --tau1 0.5 --tau2 0.1 --format json".split())
    import contextlib
    import io
    buf = io.StringIO()
    with contextlib.redirect_stdout(buf):
        assert a.func(a) == 0
    d = json.loads(buf.getvalue())
    assert set(d) >= {"lambda", "controller", "closed_loop_poles", "equalizer_max_deviation", "stable"}
    assert d["stable"] and d["equalizer_max_deviation"] < 1e-8
    with pytest.raises(ValueError):
        a = ap.parse_args("minimax --num 1 --tau1 1 --tau2 1".split())
        a.func(a)


@settings(max_examples=40, deadline=None)
@given(st.integers(0, 3), st.integers(0, 3), st.sampled_from(["remark2", "quadratic"]),
       st.randoms(use_true_random=False))
def test_stable_params_round_trip(n_real, n_pairs, form, rnd):
    """stable_params_from_poly inverts stable_poly: the same Hurwitz polynomial comes back."""
    from flexsym.minimax import stable_params_from_poly, stable_poly

    assume(n_real + n_pairs > 0)
    assume(form == "remark2" or n_real <= 1)  # the quadratic form keeps at most one lone real root
    # well separated roots, so np.roots resolves them to ~1e-10
    params = [0.5 + k + 0.3 * rnd.random() for k in range(n_real)]
    params += [0.7 + 0.8 * k + 0.2 * rnd.random() for k in range(n_pairs)]
    params += [1.0 + 1.5 * k + 0.3 * rnd.random() for k in range(n_pairs)]
    chi = stable_poly(params, n_real, form)
    x, nr = stable_params_from_poly(chi, form)
    back = stable_poly(x, nr, form)
    assert len(back) == len(chi)
    np.testing.assert_allclose(back, chi, rtol=1e-8, atol=1e-8 * np.abs(chi).max())
    with pytest.raises(ValueError, match="not Hurwitz"):
        stable_params_from_poly(np.polymul(chi, [1.0, -1.0]), form)


def test_parametrized_rejects_unknown_equation_mode():
    w = double_integrator_weights(0.5, 0.1)
    with pytest.raises(ValueError, match="equations must be"):
        minimax_parametrized([0.0121, 0.0121 * 6.67], [1, 0, 17.24, 0, 0], w, [1.0] * 8,
                             equations="pointz")


def _cli_json(argv):
    import contextlib
    import io

    from flexsym.cli import main

    buf = io.StringIO()
    with contextlib.redirect_stdout(buf):
        assert main(argv) == 0
    return json.loads(buf.getvalue())


def test_cli_example_3_2_reproduces_table_3_1():
    """`--example 3.2`: the double integrator with Example 3.2's weights; the printed stable
    solution n₁ = 2.34, m₁ = 2.18, m₂ = .98 (Table 3.1, rounded to 2 decimals)."""
    from flexsym.thesis.printed import TABLE_3_1

    d = _cli_json("minimax --example 3.2 --tau1 1 --tau2 1 --format json --quiet".split())
    assert {"lambda", "controller", "closed_loop_poles", "equalizer_max_deviation", "stable",
            "lower_bound"} <= set(d)
    assert d["stable"] and d["equalizer_max_deviation"] < 1e-9
    p = TABLE_3_1["param"]
    n1 = d["controller"]["den"][1]
    m1, m2 = d["controller"]["num"]
    for got, printed in ((n1, p["n1"]), (m1, p["m1"]), (m2, p["m2"])):
        assert abs(got - float(printed)) <= 0.005, (got, printed)   # half a unit of the last digit
    assert d["lower_bound"] <= d["lambda"]
    # λ is the H∞ norm of [VS; WT]: recomputed from the printed controller on a grid
    w = double_integrator_weights(1.0, 1.0)
    s = 1j * np.geomspace(1e-3, 1e3, 2001)
    C = np.polyval(d["controller"]["num"], s) / np.polyval(d["controller"]["den"], s)
    S = 1 / (1 + C / s**2)
    Z = np.abs(w.V(s) * S) ** 2 + np.abs(w.W(s) * (1 - S)) ** 2
    assert abs(np.sqrt(Z.max()) / d["lambda"] - 1) < 1e-8


@pytest.mark.slow
def test_cli_user_weights_and_issue_14_plants():
    """Issue 14: the (3.26) weights on plants outside assumptions a)–d) used to fail
    ('common root', 'assumption a)'); user weights V, W give S&P's Example 2.11."""
    for num, den in (("1", "1 1 0"), ("-1 1", "1 1 1"), ("-1 1", "1 2 2 1")):
        d = _cli_json(["minimax", "--num", num, "--den", den, "--tau1", "1", "--tau2", "0.5",
                       "--format", "json", "--quiet"])
        assert d["stable"] and d["equalizer_max_deviation"] < 1e-6 and d["lower_bound"] <= d["lambda"]
    den = " ".join(repr(float(c)) for c in np.polymul([10, 1], np.polymul([0.05, 1], [0.05, 1])))
    d = _cli_json(["minimax", "--num", "200", "--den", den, "--V-num", repr(1 / 1.5) + " 10",
                   "--V-den", "1 1e-3", "--W-num", "1", "--W-on", "KS", "--format", "json",
                   "--quiet"])
    assert d["stable"] and d["on"] == "KS"
    assert abs(d["lambda"] - 1.3659) < 1e-4      # S&P's γ ≈ 1.37; the table test checks 1e-6


# -- `minimax --structure` (issue 13 item 8) ----------------------------------------------------

def _structure_plant(name, x, n):
    """The plant built here from the library (not from the CLI): structure_model's validated
    transfer function from the structure's actuator to the displacement at x."""
    from flexsym.leadlag import structure_model
    from flexsym.structure import preset

    tf = structure_model(preset(name), n, [("displacement", x)]).transfer_function()
    return [float(c) for c in tf.num[0][0]], [float(c) for c in tf.den[0][0]]


def _check_design(d, num, den, w):
    """The printed design against the plant and weights, recomputed independently: closed-loop
    poles, the equalizer certificate (3.28) and λ = sup |[VS; WT]| on a grid."""
    from flexsym.minimax import equalizer_certificate

    rho, sigma = np.array(d["controller"]["num"]), np.array(d["controller"]["den"])
    chi = np.polyadd(np.polymul(den, sigma), np.polymul(num, rho))
    assert np.roots(chi).real.max() < 0                          # stabilising
    dev, res = equalizer_certificate(num, den, w, sigma, rho, d["lambda"])
    assert dev <= 1e-6 and res <= 1e-9                           # the certificate's thresholds
    s = 1j * np.geomspace(1e-3, 1e3, 4001)
    L = np.polyval(num, s) * np.polyval(rho, s) / (np.polyval(den, s) * np.polyval(sigma, s))
    S = 1 / (1 + L)
    Z = np.abs(w.V(s) * S) ** 2 + np.abs(w.W(s) * (1 - S)) ** 2
    assert np.sqrt(Z.max()) <= d["lambda"] * (1 + 1e-6)
    assert d["lower_bound"] <= d["lambda"]


def test_cli_structure_cantilever_tip_mass():
    """--structure cantilever-tip-mass (tip force, displacement at the tip), 2 modes, the
    weights (3.26): a stable equalizer, certified against the library's own plant."""
    d = _cli_json("minimax --structure cantilever-tip-mass --x 1 --modes 2 --tau1 1 --tau2 0.1 "
                  "--starts 5 --format json --quiet".split())
    num, den = _structure_plant("cantilever-tip-mass", 1.0, 2)
    assert d["plant"]["num"] == num and d["plant"]["den"] == den
    assert d["plant"]["rigid_body_modes"] == 0 and d["plant"]["actuator"] == "force"
    assert len(den) == 5                                         # 2 flexible modes, no rigid body
    assert d["stable"] and d["equalizer_max_deviation"] <= 1e-6
    _check_design(d, num, den, flexible_weights(num, den, 1.0, 0.1))


def test_cli_structure_thesis_3ft_is_the_num_den_path():
    """thesis-3ft is BeamModel(beam_3ft(), n).transfer_function(x): the same JSON as --num/--den
    with those coefficients."""
    from flexsym.model import BeamModel
    from flexsym.thesis import beam_3ft

    tf = BeamModel(beam_3ft(), 2).transfer_function(1.5)
    num = " ".join(repr(float(c)) for c in tf.num[0][0])
    den = " ".join(repr(float(c)) for c in tf.den[0][0])
    common = ["--tau1", "0.5", "--tau2", "0.1", "--format", "json", "--quiet"]
    a = _cli_json(["minimax", "--structure", "thesis-3ft", "--x", "1.5", "--modes", "2", *common])
    b = _cli_json(["minimax", "--num", num, "--den", den, *common])
    plant = a.pop("plant")
    assert a == b
    assert plant["unit"] == "ft" and " ".join(repr(c) for c in plant["num"]) == num


@pytest.mark.slow
def test_cli_structure_thesis_3ft_one_mode_is_example_3_3():
    """--example 3.3 designs on BeamModel(beam_3ft(), 1) at x = 0: the same as thesis-3ft there."""
    common = ["--tau1", "0.5", "--tau2", "0.1", "--format", "json", "--quiet"]
    a = _cli_json(["minimax", "--structure", "thesis-3ft", "--x", "0", "--modes", "1", *common])
    b = _cli_json(["minimax", "--example", "3.3", *common])
    assert a.pop("plant")["modes"] == 1
    assert a == b


@pytest.mark.parametrize("argv, word", [
    ("--structure cantilever-tip-mass --example 3.3 --x 1", "not several"),
    ("--structure cantilever-tip-mass --num 1 --den '1 0 0' --x 1", "not several"),
    ("--structure cantilever-tip-mass --x 1.5", "--x must lie in [0, 1] m"),
    ("--structure thesis-3ft --x -0.1", "--x must lie in [0, 3] ft"),
    ("--structure cantilever-tip-mass --x nan", "--x must be finite"),
    ("--structure cantilever-tip-mass", "needs --x"),
    ("--structure cantilever-tip-mass --x 1 --modes 0", "--modes must lie in"),
    ("--structure no-such-thing --x 0", "neither a preset"),
    ("--structure /nonexistent/b.toml --x 0", "not found"),
    ("--example 3.3 --x 0", "need --structure"),
    ("--num 1 --den '1 0 0' --modes 2", "need --structure"),
])
def test_cli_structure_errors(capsys, argv, word):
    import shlex

    from flexsym.cli import main

    rc = main(["minimax", *shlex.split(argv), "--tau1", "1", "--tau2", "0.1", "--quiet"])
    err = capsys.readouterr().err
    assert rc == 2 and word in err and len(err.strip().splitlines()) == 1, err


@pytest.mark.slow
@pytest.mark.parametrize("name, x, rigid", [("slewing-link", 1.0, 1), ("free-free", 0.0, 2)])
def test_cli_structure_rigid_body_modes(name, x, rigid):
    """Rigid-body modes put a double pole at s = 0 (all share s²): the general method solves
    the weights (3.26) — beta2 has right-half-plane roots (non-collocated zeros) — and the
    equalizer is certified against the library's plant."""
    d = _cli_json(["minimax", "--structure", name, "--x", repr(x), "--modes", "2", "--tau1",
                   "0.5", "--tau2", "0.1", "--format", "json", "--quiet"])
    num, den = _structure_plant(name, x, 2)
    assert d["plant"]["rigid_body_modes"] == rigid and den[-2:] == [0.0, 0.0]
    assert d["plant"]["num"] == num and d["plant"]["den"] == den
    assert d["stable"]
    _check_design(d, num, den, flexible_weights(num, den, 0.5, 0.1))


@pytest.mark.slow
def test_cli_structure_zero_plant(capsys):
    """A hub fixes w(0): the displacement at x = 0 of the slewing link sees no mode."""
    from flexsym.cli import main

    rc = main("minimax --structure slewing-link --x 0 --tau1 1 --tau2 0.1 --quiet".split())
    err = capsys.readouterr().err
    assert rc == 2 and "fixes the displacement" in err and len(err.strip().splitlines()) == 1


@pytest.mark.slow
def test_cli_structure_refusal_is_one_line(capsys):
    """The thesis beam sensed at its free tip, 3 modes (non-collocated): when the search finds
    no certified equalizer the CLI says so in one line — the float64 overflows of diverging
    starts (two numpy RuntimeWarnings with 5 random starts, seed 0) are not printed."""
    import warnings

    from flexsym.cli import main

    with warnings.catch_warnings(record=True) as shown:
        warnings.simplefilter("always")
        rc = main("minimax --structure thesis-3ft --x 3 --modes 3 --tau1 0.5 --tau2 0.1 "
                  "--starts 5 --format json --quiet".split())
    assert not [w for w in shown if issubclass(w.category, RuntimeWarning)]
    out, err = capsys.readouterr()
    if rc == 0:     # a certified design: then it must be stable and certified
        d = json.loads(out)
        assert d["stable"] and d["equalizer_max_deviation"] <= 1e-6
    else:
        assert rc == 2 and len(err.strip().splitlines()) == 1 and "equalizer" in err, err


_coeffs = st.lists(st.floats(-1e3, 1e3, allow_nan=False, allow_infinity=False), min_size=1,
                   max_size=9)


@given(_coeffs, _coeffs, _coeffs, _coeffs, _coeffs, st.floats(0.01, 10.0), st.booleans())
@example([1.0, 2.0], [0.0, 3.0, -1.0], [1.0, 0.5, 0.25], [2.0], [1.0, 1.0], 1.5, True)
@example([7.0, 0.0], [292.88551764886347, 0.0, 0.0], [2.2250738585072014e-308, 1.0, 0.0], [0.0],
         [2.2250738585072014e-308, 1.0, 0.0], 1.0, False)   # a product's leading term underflows
def test_fast_coefficient_residual_is_polyadd_of_polymul(f1, f2, fr, a, b, lam, lead_zero):
    """The solvers' coefficient residual (3.28)/(3.23), formed by raw convolutions and one
    in-place sum, equals polyadd/polymul's (which validate and strip every factor), value for
    value (array_equal: +0 and −0 alike), leading zeros of a factor included."""
    from flexsym.minimax import _adj, _conv, _even_coeffs, _even_residual
    from flexsym.polynomials import adjoint, as_poly, polyadd, polymul

    f1, f2, fr = (as_poly(p) for p in (f1, f2, fr))
    a = np.array([1.0, *a])
    b = np.array([0.0, *b]) if lead_zero else np.array(b)
    chi = polyadd(polymul(f1, a), polymul(f2, b))
    deg = 2 * max(p.size for p in (polymul(f1, a, a), polymul(f2, b, b), polymul(fr, chi, chi)))
    L = polyadd(polymul(f1, a, adjoint(a)), polymul(f2, b, adjoint(b)))
    ref = _even_coeffs(polyadd(L, -lam**2 * polymul(fr, chi, adjoint(chi))), deg)
    bs = as_poly(b)
    got = _even_residual(deg, (_conv(f1, a, _adj(a)), _conv(f2, bs, _adj(bs))),
                         lam**2 * _conv(fr, chi, _adj(chi)))
    assert np.array_equal(got, ref)


_poly = st.lists(st.floats(-1e6, 1e6, allow_nan=False, allow_infinity=False), min_size=1,
                 max_size=10)
_point = st.complex_numbers(max_magnitude=1e3, allow_nan=False, allow_infinity=False)


@given(st.lists(st.tuples(st.integers(0, 3), _poly), min_size=1, max_size=6),
       st.lists(_point, min_size=1, max_size=12), st.booleans())
@example([(2, [0.0]), (0, [-0.0, 1.0])], [0j, -1j, -2.0 + 0j], False)   # zeros, signed zeros
def test_polyvals_is_polyval_bit_for_bit(polys, points, real):
    """One Horner sweep over left-padded coefficient rows gives each polynomial's
    ``np.polyval`` values bit for bit (signs of zero included), leading zeros of its own too."""
    from flexsym.minimax import _polyvals

    x = np.array([p.real for p in points]) if real else np.array(points)
    ps = [np.concatenate([np.zeros(lead), p]) for lead, p in polys]
    got = _polyvals(ps, x)
    for row, p in zip(got, ps):
        assert row.tobytes() == np.polyval(p, x).tobytes()


def _captured_residuals(solver, *args, **kw):
    """(fun, batch) that ``solver`` hands to ``minimax._solve`` (one solver step taken)."""
    import flexsym.minimax as mm

    seen = {}
    real = mm._solve

    def spy(fun, x0, max_nfev, batch=None):
        seen.update(fun=fun, batch=batch)
        return real(fun, x0, 1, batch)

    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(mm, "_solve", spy)
        solver(*args, **kw)
    return seen["fun"], seen["batch"]


def _example_3_3():
    from flexsym.minimax import flexible_weights
    from flexsym.thesis.printed import P4_EXAMPLE_3_3

    num, den = np.array(P4_EXAMPLE_3_3.num), np.array(P4_EXAMPLE_3_3.den)
    return num, den, flexible_weights(num, den, 0.5, 0.1)


def _rows_match(fun, batch, X):
    """batch(X)'s rows are fun's values bit for bit; a row where fun raises makes batch raise
    (floating-point warnings ignored, as the solvers ignore them)."""
    with np.errstate(all="ignore"):
        try:
            ref = [fun(x) for x in X]
        except ValueError:
            with pytest.raises(ValueError):
                batch(X)
            return
        got = batch(X)
    assert got.shape == (len(X), ref[0].size)
    for g, r in zip(got, ref):
        assert g.tobytes() == r.tobytes()


_rows = st.integers(1, 9).flatmap(lambda k: st.lists(
    st.lists(st.floats(-6.0, 6.0, allow_nan=False), min_size=8, max_size=8), min_size=k, max_size=k))


@settings(max_examples=40, deadline=None)
@given(_rows, st.floats(-3.0, 3.0))
def test_batched_residuals_are_the_solvers_residuals(rows, scale):
    """The residuals the finite-difference Jacobians evaluate in one batch (``workers`` map)
    are the solvers' residual functions row for row, bit for bit — for the direct method and
    the parametrization (Example 3.3, "points") and the general method's LM (mixed
    sensitivity) — so the iterates are those of column-by-column differences.  Rows span
    overflowing χ and ill-conditioned unknowns (``scale`` up to 10³)."""
    from flexsym.minimax import _General, _lm_residuals, minimax_direct, minimax_parametrized

    num, den, w = _example_3_3()
    X = np.array(rows) * 10.0 ** scale
    fun, batch = _captured_residuals(minimax_direct, num, den, w, np.ones(8), max_nfev=2)
    _rows_match(fun, batch, X)
    fun, batch = _captured_residuals(minimax_parametrized, num, den, w, np.r_[np.ones(7), 0.3],
                                     max_nfev=2)
    _rows_match(fun, batch, X)
    G = _General(num, den, w, "T")
    lo, hi = G.band()
    pts = 1j * np.logspace(np.log10(lo), np.log10(hi), 2 * (G.N + 1)) * 1.0137
    fun, batch = _lm_residuals(G, pts)
    Xg = np.resize(X, (len(X), G.N + 1))
    _rows_match(fun, batch, Xg)


def test_coefficient_equations_are_not_batched():
    """The "coefficients" residuals are not batched (their convolutions are per row anyway)."""
    from flexsym.minimax import minimax_parametrized

    num, den, w = _example_3_3()
    _fun, batch = _captured_residuals(minimax_parametrized, num, den, w, np.r_[np.ones(7), 0.3],
                                      max_nfev=2, equations="coefficients")
    assert batch is None


_signed = st.lists(st.sampled_from([0.0, -0.0, 1.0, -2.5, 1e-300, 3e300, -7.0]) | st.floats(-1e3, 1e3),
                   min_size=1, max_size=8)


@given(_signed, _signed, _signed)
@example([0.0, -0.0, 2.0], [-0.0, 1.0], [3e300, 3e300])   # stripped zeros, overflow to inf
def test_fast_products_and_sums_are_polymul_and_polyadd(F, p, q):
    """The direct method's χ = C₁θ + C₂ξ by ``_polymul_by``/``_polyadd2`` is
    ``polyadd(polymul(C1, θ), polymul(C2, ξ))`` bit for bit (signs of zero included), and
    raises where that raises (a product or sum that overflows)."""
    from flexsym.minimax import _polyadd2, _polymul_by
    from flexsym.polynomials import polyadd, polymul

    F, p, q = (np.array(v, dtype=float) for v in (F, p, q))
    with np.errstate(all="ignore"):
        try:
            ref = polyadd(polymul(F, p), polymul(q, p))
        except ValueError:
            with pytest.raises(ValueError):
                _polyadd2(_polymul_by(F)(p), _polymul_by(q)(p))
            return
        got = _polyadd2(_polymul_by(F)(p), _polymul_by(q)(p))
    assert got.tobytes() == ref.tobytes()


def test_batch_map_checks_itself_against_the_residual():
    """The workers map checks its first batch against the function scipy hands it: a batch
    that disagrees is dropped with a warning and the rows are evaluated one by one."""
    from flexsym.minimax import _BatchMap

    def fun(x):
        return np.array([x[0] ** 2, x.sum()])

    good = _BatchMap(lambda X: np.stack([X[:, 0] ** 2, X.sum(axis=1)], axis=1))
    X = [np.array([1.5, 2.0]), np.array([-3.0, 0.25])]
    assert [r.tolist() for r in good(fun, iter(X))] == [fun(x).tolist() for x in X]
    assert good.batch is not None and good.checked
    bad = _BatchMap(lambda X: np.zeros((len(X), 2)))
    with pytest.warns(RuntimeWarning, match="one by one"):
        rows = bad(fun, iter(X))
    assert [r.tolist() for r in rows] == [fun(x).tolist() for x in X] and bad.batch is None
    assert [r.tolist() for r in bad(fun, iter(X))] == [fun(x).tolist() for x in X]
