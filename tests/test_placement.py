"""Tests of flexsym.placement: (4.1)–(4.13), Theorem 4.2, the §4.1.3 search, the CLI."""
from __future__ import annotations

import argparse
import json

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from flexsym.model import BeamModel
from flexsym.placement import (
    assign_observer,
    beam_placement_problem,
    derive_theorem_4_2,
    eigenvalue_condition_numbers,
    eigenvector_subspaces,
    gain_from_eigenstructure,
    initial_eigenvectors,
    kappa2,
    optimal_eigenvectors,
    optimal_index,
    optimal_sensor_placement,
    orthonormal_targets,
    place_poles_observer,
)
from flexsym.thesis import beam_3ft

ROM = BeamModel(beam_3ft(), 1)
A, B, C_OF_S, BOUNDS = beam_placement_problem(ROM, ("position", "rate"))

positions = st.tuples(st.floats(0, 3), st.floats(0, 3))
eigsets = st.tuples(st.floats(0.2, 3), st.floats(0.3, 3), st.floats(0.1, 2), st.floats(2.5, 6)).map(
    lambda t: np.array([-t[0] + 1j * t[1], -t[0] - 1j * t[1], -t[2], -t[3]]))


def test_condition_numbers_bounded_by_kappa():
    rng = np.random.default_rng(1)
    for _ in range(100):
        n = int(rng.integers(2, 7))
        M = rng.standard_normal((n, n))
        lam, cond = eigenvalue_condition_numbers(M)
        _, V = np.linalg.eig(M)
        assert cond.min() >= 1 - 1e-12
        assert cond.max() <= kappa2(V) * (1 + 1e-9)
    Q, _ = np.linalg.qr(rng.standard_normal((5, 5)))
    assert kappa2(Q) == pytest.approx(1.0, abs=1e-12)
    _, cond = eigenvalue_condition_numbers(np.diag([1.0, 2.0, 3.0]))  # normal matrix
    assert np.allclose(cond, 1.0)


def test_symbolic_theorem_4_2():
    import sympy as sp

    from flexsym.claims.ch4 import compare_theorem_4_2
    from flexsym.thesis.printed import theorem_4_2

    d = derive_theorem_4_2(3, 2)
    assert all(d["checks"].values()), d["checks"]
    comparisons = compare_theorem_4_2(d)
    assert all(comparisons.values()), comparisons
    # the comparison can fail: (4.11) with the sign of its sum flipped differs
    wrong = theorem_4_2(3, 2)
    q = sp.Matrix(sp.symbols("q0:3", real=True))
    wrong["4.11"] = 2 * (q.T * q)[0, 0] - wrong["4.11"]
    assert not compare_theorem_4_2(d, wrong)["minimum value is (4.11) (per eigenvalue, q^t q = 1)"]
    # the derivation and its comparison are remembered, but by value: each caller gets its
    # own copy, and an altered derivation is compared afresh (and fails)
    d2 = derive_theorem_4_2(3, 2)
    assert d2["u_solved"] is not d["u_solved"] and d2["u_solved"] == d["u_solved"]
    d2["u_solved"][0] = 0
    d2["checks"]["spoilt"] = False
    assert "spoilt" not in derive_theorem_4_2(3, 2)["checks"]
    assert not compare_theorem_4_2(d2)["∂J/∂u = 0 solves to (4.10)"]
    assert compare_theorem_4_2(d) == comparisons


@settings(max_examples=30)
@given(positions, eigsets)
def test_theorem_4_2_closed_form_and_optimality(S, lam):
    C = C_OF_S(S)
    rng = np.random.default_rng(7)
    Q, _ = np.linalg.qr(rng.standard_normal((4, 4)) + 1j * rng.standard_normal((4, 4)))
    F, U, J = optimal_eigenvectors(A, C, lam, Q)
    G = eigenvector_subspaces(A, C, lam)
    # (4.6) with Hermitian transposes, from the normal equations (squares cond(G_i))
    J46 = optimal_index(A, C, lam, Q).real
    cond = max(np.linalg.cond(g) for g in G) ** 2
    assert abs(J - J46) <= 1e-13 * cond + 1e-12
    for i in range(4):  # f_i* is an eigenvector of the dual closed loop: f ∈ R(Ψ_i C^t)
        assert np.allclose(F[:, i], G[i] @ U[:, i])
        for _ in range(3):
            du = rng.standard_normal(2) + 1j * rng.standard_normal(2)
            assert np.linalg.norm(G[i] @ (U[:, i] + 1e-3 * du) - Q[:, i]) >= \
                np.linalg.norm(F[:, i] - Q[:, i]) - 1e-12


@settings(max_examples=30)
@given(positions, eigsets, st.sampled_from(["first", "ones"]))
def test_gain_assigns_eigenvalues(S, lam, u0):
    d = assign_observer(A, C_OF_S(S), lam, u0=u0)
    assert d.L.dtype == float and d.L.shape == (4, 2)
    ev = np.linalg.eigvals(A - d.L @ C_OF_S(S))
    # eigenvalue error bounded by κ₂ of the eigenvectors times roundoff in the gain
    tol = 1e-12 * d.kappa_closed_loop * max(1.0, np.abs(d.L).max() * np.abs(C_OF_S(S)).max())
    assert d.max_eig_error <= tol * 100 + 1e-10, (d.max_eig_error, ev)


def test_orthonormal_targets_unitary_with_conjugate_pairs():
    lam = np.array([-1 + 2j, -1 - 2j, -0.5, -3.0])
    F1, _ = initial_eigenvectors(A, C_OF_S((0.2, 0.4)), lam)
    Q = orthonormal_targets(F1, lam)
    assert np.allclose(Q.conj().T @ Q, np.eye(4), atol=1e-14)
    assert np.allclose(Q[:, 1], Q[:, 0].conj())
    assert np.allclose(Q[:, 2].imag, 0) and np.allclose(Q[:, 3].imag, 0)
    with pytest.raises(ValueError):  # conjugate parameters are required for a real gain
        F, U, _ = optimal_eigenvectors(A, C_OF_S((1, 2)), lam, np.eye(4))
        gain_from_eigenstructure(F, U)


def test_c_of_s_matches_state_space():
    for S in ((0.2, 0.4), (3.0, 0.0), (1.7, 2.9)):
        G = ROM.state_space([S[0]], rates=[S[1]])
        # same formulas, vectorised over positions: equal to roundoff (entries are O(1))
        assert np.allclose(np.asarray(G.C), C_OF_S(S), rtol=0, atol=1e-14)


def test_place_poles_comparison_assigns():
    lam = [-1.0, -1.4, -2.9, -3.3]
    for m in ("YT", "KNV0"):
        d = place_poles_observer(A, C_OF_S((3.0, 1.0)), lam, m)
        assert d.max_eig_error < 1e-6
    with pytest.raises(ValueError):
        place_poles_observer(A, C_OF_S((3.0, 1.0)), lam, "KNV1")


def test_search_finds_grid_minimum_and_refines():
    lam = [-1.0028, -1.4303, -2.8743, -3.3327]
    calls = []
    r = optimal_sensor_placement(A, C_OF_S, lam, (0.2, 0.4), BOUNDS, grid=21, refine=3,
                                 progress=lambda k, t: calls.append((k, t)))
    assert calls[-1] == (21 * 21, 21 * 21)
    assert r.J_opt <= np.nanmin(r.grid_J) + 1e-15
    assert r.lower_bound_estimate <= r.J_opt
    _, _, J = optimal_eigenvectors(A, C_OF_S(r.S_opt), lam, r.Q)
    assert J == pytest.approx(r.J_opt, rel=1e-12)
    assert r.S_opt[0] == pytest.approx(3.0, abs=1e-6)  # free end for the position sensor
    with pytest.raises(TypeError):
        optimal_sensor_placement(A, C_OF_S, lam, (0.2, 0.4), BOUNDS, gird=21)


def test_input_validation():
    with pytest.raises(ValueError):
        assign_observer(A, C_OF_S((1, 2)), [-1, -1, -2, -3])  # repeated
    with pytest.raises(ValueError):
        assign_observer(A, C_OF_S((1, 2)), [-1 + 1j, -1, -2, -3])  # not conjugate-closed
    with pytest.raises(ValueError):
        assign_observer(A, C_OF_S((1, 2)), [-1, -2, -3])
    with pytest.raises(ValueError):
        beam_placement_problem(ROM, ("position", "strain"))


def _cli(argv, capsys):
    from flexsym.cli.placement import register

    p = argparse.ArgumentParser(prog="flexsym")
    register(p.add_subparsers(dest="command", required=True))
    args = p.parse_args(argv)
    rc = args.func(args)
    return rc, capsys.readouterr()


def test_cli_example_json(capsys):
    rc, out = _cli(["placement", "--example", "4.2", "--grid", "21", "--format", "json"], capsys)
    assert rc == 0
    d = json.loads(out.out)
    for key in ("optimal_positions", "kappa_initial", "kappa_optimal", "closed_loop_poles"):
        assert key in d
    assert len(d["closed_loop_poles"]) == 16
    assert d["kappa_optimal"] < d["kappa_initial"]
    assert "J* grid search" in out.err  # progress on stderr
    # J* ignores spillover: the global J* minimiser destabilises the 12th-order model (a finding)
    assert d["closed_loop_stable"] == (max(z["re"] for z in d["closed_loop_poles"]) < 0)
    assert d["optimal_positions"][0] == pytest.approx(3.0, abs=1e-6)


def test_cli_user_problem_and_errors(capsys):
    rc, out = _cli(["placement", "--eigenvalues=-1,-2,-3,-4", "--sensors", "rate,position",
                    "--grid", "11", "--quiet", "--controller-eigenvalues=-1+1j,-1-1j,-2,-3"], capsys)
    assert rc == 0 and "optimum" in out.out and out.err == ""
    for bad in (["--eigenvalues=-1,-2"], ["--eigenvalues=-1,x,-3,-4"], ["--example", "9.9"],
                ["--eigenvalues=-1,-2,-3,-4", "--length", "2"], []):
        with pytest.raises(ValueError):
            _cli(["placement", "--quiet", "--grid", "5"] + bad, capsys)


def test_cli_structure_certified_and_errors(capsys):
    """--structure, --sensors N --kinds, --certify: the certified bounds bracket the grid's
    J*, and the closed loop is checked (Routh) at the certified optimum."""
    rc, out = _cli(["placement", "--structure", "slewing-link", "--sensors", "1", "--kinds",
                    "slope", "--eigenvalues=-1,-2,-1+2j,-1-2j", "--grid", "11", "--quiet",
                    "--certify", "--controller-eigenvalues=-1+1j,-1-1j,-2,-3",
                    "--eval-modes", "2", "--format", "json"], capsys)
    d = json.loads(out.out)
    c = d["certified"]
    assert rc == 0 and c["converged"]
    # the certified optimum is no worse than the grid's local search (within the tolerance)
    assert c["lower_bound"] <= c["upper_bound"] <= d["J_optimal"] + 1e-6
    assert d["closed_loop_rhp_poles"] == sum(z["re"] > 0 for z in d["closed_loop_poles"])
    assert len(d["closed_loop_poles"]) == 2 * (2 + 1) + 4   # evaluation model + observer
    for bad in (["--structure", "nope"], ["--sensors", "2", "--kinds", "slope,slope,slope"],
                ["--sensors", "4"], ["--sensors", "position", "--kinds", "slope"],
                ["--kinds", "slope"]):
        with pytest.raises(ValueError):
            _cli(["placement", "--quiet", "--grid", "5", "--eigenvalues=-1,-2,-3,-4"] + bad,
                 capsys)
