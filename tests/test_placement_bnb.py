"""Certified sensor placement (flexsym.placement.certified_placement) against dense grids.

What is checked: the branch-and-bound's lower bound is *proved* (J*(S) ≥ lower_bound on
all of Ω), so it must lie below J* at every point of a dense grid — checked against the
ball value of J* at each grid point (its upper end, rigorous) — and the reported upper
bound must be attained: J* at S_best lies in [lower_bound, upper_bound] and no grid point
beats the upper bound by more than the stopping tolerance.
"""
from __future__ import annotations

import itertools

import numpy as np
import pytest

from flexsym.model import Beam, BeamModel
from flexsym.placement import (
    _BoxBounds,
    certified_placement,
    closed_loop_stability,
    index_gradient,
    initial_eigenvectors,
    optimal_eigenvectors,
    orthonormal_targets,
    placement_problem,
)
from flexsym.structure import End, Segment, Structure, preset

LAMS = [-1.0, -2.0, -1.0 + 2.0j, -1.0 - 2.0j]


def _targets(p, S0, lams):
    return orthonormal_targets(initial_eigenvectors(p.A, p.C(S0), lams)[0], lams)


def _check_against_grid(p, lams, Q, r, points):
    """lower_bound ≤ J*(S) at every grid point (ball upper end: rigorous), and the upper
    bound is attained within the tolerance the search stopped at."""
    bb = _BoxBounds(p, np.asarray(lams, complex), Q, 64)
    uppers = []
    for S in points:
        J = bb.point(S)
        assert r.lower_bound <= float(J.upper()), (S, r.lower_bound, J)
        uppers.append(float(J.upper()))
    Jb = bb.point(r.S_best)
    assert r.lower_bound <= float(Jb.upper()) <= r.upper_bound
    # J_best is the float64 value at S_best: within its rounding (≲ 1e-13 here) of the ball
    assert abs(r.J_best - float(Jb.mid())) <= 1e-12
    # the optimum found is at least as good as the grid, up to the stopping gap
    assert r.upper_bound <= min(uppers) + (r.upper_bound - r.lower_bound)
    # every candidate box lies in Ω and the best point in the hull
    for (lo, hi), x, (a, b) in zip(r.box, r.S_best, p.bounds):
        assert a <= lo <= x <= hi <= b


def test_one_sensor_beam_model_against_a_dense_grid():
    p = placement_problem(BeamModel(Beam(1.0, 1.0, 1.0), 1), ["position"])
    Q = _targets(p, [0.5], LAMS)
    r = certified_placement(p, LAMS, Q, tol=1e-7)
    assert r.converged and r.gap <= 1e-7
    _check_against_grid(p, LAMS, Q, r, [(x,) for x in np.linspace(0.0, 1.0, 81)])
    # the float64 J* on the grid (least squares) agrees with the certified minimum
    grid = [optimal_eigenvectors(p.A, p.C([x]), LAMS, Q)[2] for x in np.linspace(0, 1, 401)]
    assert r.J_best <= min(grid) + 1e-7


def test_two_sensors_of_one_kind_on_a_structure():
    """Two displacement sensors on the slewing link: J* is symmetric in (x1, x2) and
    singular on the diagonal (rank drop); only x1 ≤ x2 is searched, divided differences
    bound the boxes on the diagonal.  Checked on the full square."""
    p = placement_problem(preset("slewing-link"), ["displacement", "displacement"], modes=1)
    Q = _targets(p, [0.3, 0.8], LAMS)
    r = certified_placement(p, LAMS, Q, tol=1e-5, max_boxes=4000)
    assert r.converged, (r.lower_bound, r.upper_bound, r.boxes)
    xs = np.linspace(0.0625, 1.0, 9)   # x = 0 reads nothing at a hub (v(0) = 0)
    _check_against_grid(p, LAMS, Q, r, [S for S in itertools.product(xs, xs) if S[0] != S[1]])
    assert r.S_best[0] <= r.S_best[1]


def test_vanishing_output_at_a_clamped_end():
    """A displacement sensor on a cantilever reads 0 at the clamped base for every mode;
    the box at x = 0 is bounded through c(x) = x²·c[0, 0, x] ∈ x²·c''(…)/2."""
    st = Structure([Segment(1.0, 1.0, 1.0)], End("clamped"), End("free"))
    lams = [-1.0, -1.5, -0.5 + 4.0j, -0.5 - 4.0j]
    p = placement_problem(st, ["displacement"], modes=2, actuator=("force", 1.0))
    assert p.zero_ends == (((0.0, 2),),)   # w(0) = w'(0) = 0: c(x) = x² c[0, 0, x]
    Q = _targets(p, [0.6], lams)
    r = certified_placement(p, lams, Q, tol=2e-5, max_boxes=3000)
    assert r.converged
    _check_against_grid(p, lams, Q, r, [(x,) for x in np.linspace(1e-3, 1.0, 41)])


@pytest.mark.slow
def test_three_sensors_bounds_hold_before_convergence():
    """Three sensors (position, slope, rate): with a small budget the search need not
    converge, but what it reports must hold — the lower bound below J* on a grid, the upper
    bound attained at S_best — and it says whether it converged."""
    p = placement_problem(BeamModel(Beam(1.0, 1.0, 1.0), 1), ["position", "slope", "rate"])
    Q = _targets(p, [0.2, 0.5, 0.9], LAMS)
    r = certified_placement(p, LAMS, Q, tol=1e-6, max_boxes=200)
    assert r.boxes <= 200 and r.converged == (r.gap <= 1e-6)
    xs = np.linspace(0.125, 1.0, 5)   # (the slope output vanishes at the clamped x = 0)
    _check_against_grid(p, LAMS, Q, r, list(itertools.product(xs, xs, xs)))


def test_gradient_of_a_structure_problem_by_differences():
    p = placement_problem(preset("free-free"), ["slope", "velocity"], modes=1)
    lams = [-1.0, -2.0, -3.0, -0.5 + 1.0j, -0.5 - 1.0j, -4.0]
    S = np.array([0.3, 0.7])
    Q = _targets(p, S, lams)
    J, g = index_gradient(p.A, p.C(S), p.dC(S), lams, Q)
    h = 1e-6
    for k in range(2):
        e = np.eye(2)[k]
        fd = (optimal_eigenvectors(p.A, p.C(S + h * e), lams, Q)[2]
              - optimal_eigenvectors(p.A, p.C(S - h * e), lams, Q)[2]) / (2 * h)
        # central difference error O(h² J''') + O(eps J / h) ≈ 1e-10 for O(1) derivatives
        assert abs(g[k] - fd) <= 1e-7 * max(1.0, abs(fd))


def test_refusals():
    p = placement_problem(BeamModel(Beam(1.0, 1.0, 1.0), 1), ["position"] * 4)
    with pytest.raises(ValueError, match="1 to 3 sensors"):
        certified_placement(p, LAMS, np.eye(4))
    with pytest.raises(ValueError, match="sensor kinds"):
        placement_problem(preset("free-free"), ["strain"])
    with pytest.raises(ValueError, match="BeamModel or a Structure"):
        placement_problem("beam", ["slope"])
    seg = [Segment(0.5, 1.0, 1.0), Segment(0.5, 2.0, 1.0)]
    q = placement_problem(Structure(seg, End("translating"), End("free")), ["slope"])
    with pytest.raises(ValueError, match="uniform structure"):
        certified_placement(q, LAMS, np.eye(4))


@pytest.mark.parametrize("seed", range(6))
def test_closed_loop_routh_count_matches_eigenvalues(seed):
    """The certified count of right-half-plane poles equals that of the float64 eigenvalues
    for well separated spectra (every |Re λ| > 1e-6 here, far above their ~1e-13 error)."""
    rng = np.random.default_rng(seed)
    A = rng.standard_normal((4, 4))
    B = rng.standard_normal((4, 1))
    C = rng.standard_normal((2, 4))
    K = rng.standard_normal((1, 4))
    L = rng.standard_normal((4, 2))
    s = closed_loop_stability((A, B, C), (A, B, C), K, L)
    assert np.abs(s.poles.real).min() > 1e-6
    assert s.certified and s.rhp_count == int((s.poles.real > 0).sum())
    assert s.stable == (s.rhp_count == 0)


@pytest.mark.slow
def test_example_4_2_certified_optimum_and_its_instability():
    """Example 4.2: the proved minimum of (4.7) lies at x1 ≈ 3, x2 ≈ 1.09 ft, below J*(3, 0);
    the nominal 12th-order loop there has right-half-plane poles, at (3, 0) none."""
    from flexsym.claims import ch4

    res = ch4._search("first")
    p_, _ = ch4.inferred_eigenvalues("first")
    obs = list(p_[:4])
    prob = placement_problem(BeamModel(ch4.BEAM, 1), ("position", "rate"))
    r = certified_placement(prob, obs, res.Q, tol=1e-6)
    assert r.converged
    (a1, b1), (a2, b2) = r.box
    assert a1 <= res.S_opt[0] <= b1 and a2 <= res.S_opt[1] <= b2
    J30 = optimal_eigenvectors(prob.A, prob.C((3.0, 0.0)), obs, res.Q)[2]
    assert J30 > r.upper_bound
    K = ch4._design(p_, "first")[0]
    _, A, B, C_of_S, _ = ch4._problem()
    for S, unstable in ((r.S_best, True), ((3.0, 0.0), False)):
        from flexsym.placement import assign_observer

        d = assign_observer(A, C_of_S(S), obs, res.Q)
        s = closed_loop_stability(ch4._plant(ch4.BEAM, S), (A, B, C_of_S(S)), K, d.L)
        assert s.certified and (s.rhp_count > 0) == unstable
