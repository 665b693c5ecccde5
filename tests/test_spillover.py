"""Tests of flexsym.spillover: (2.32) derived, Theorems 2.1–2.3 as sound sufficient tests."""
from __future__ import annotations

import numpy as np
import pytest
from hypothesis import event, example, given, settings
from hypothesis import strategies as st

from flexsym.claims.ch2_spillover import design
from flexsym.model import BeamModel
from flexsym.spillover import (
    Partition,
    augmented_matrix,
    beam_modal_plant,
    closed_loop_matrix,
    derive_augmented_system,
    lyapunov_test,
    observer_controller,
    partition,
    small_gain_test,
    spectral_abscissa,
    spillover_thresholds,
    theorem_2_2_bound,
)
from flexsym.thesis import beam_3ft

MODEL = BeamModel(beam_3ft(), 3)

# pinned designs (parameters of the random family of flexsym.claims.ch2_spillover)
# a stable design that fails the Lyapunov test of Theorem 2.1 (necessity counterexample)
THM21_CEX = dict(zeta=0.03584363757132134, x1=0.642969603714773, x2=0.9283560926450751,
                 c=4.856956751616549, o=9.761245759359587, eps=0.00037061864260879216)
# an UNSTABLE design that (2.46) certifies (soundness counterexample)
EQ246_CEX = dict(zeta=0.0312643547681189, x1=1.1806301813212527, x2=1.6242514044069116,
                 c=2.8296596023462937, o=0.7643161543792967, eps=0.03746610598499001)

designs = st.fixed_dictionaries(dict(
    zeta=st.floats(1e-3, 0.2), x1=st.floats(0, 3), x2=st.floats(0, 3), c=st.floats(0.3, 6),
    o=st.floats(0.03, 10), eps=st.floats(1e-4, 1)))


def test_derivation_matches_printed_blocks():
    import sympy as sp

    from flexsym.claims.ch2_spillover import compare_augmented_system
    from flexsym.thesis.printed import augmented_system

    d = derive_augmented_system()
    assert all(d["checks"].values()), d["checks"]
    comparisons = compare_augmented_system(d)
    assert all(comparisons.values()), comparisons
    A, B, K = sp.symbols("A B K", commutative=False)
    # the check can fail: a wrong block is not equal
    assert sp.expand(d["blocks"][0, 0] - (A + B * K)) != 0
    assert sp.expand(d["blocks"][0, 0] - (A - B * K)) == 0
    wrong = augmented_system()
    wrong["blocks"] = wrong["blocks"].copy()
    wrong["blocks"][2, 1] = 0                       # no measurement spillover
    assert not compare_augmented_system(d, wrong)["derived blocks = printed (2.32)"]


@settings(max_examples=20)
@given(designs)
def test_augmented_is_similar_to_plant_plus_compensator(par):
    p, K, L = design(MODEL, **par)
    Ak, Bk, Ck = p.full
    M1 = augmented_matrix(p, K, L)
    M2 = closed_loop_matrix((Ak, Bk, Ck), (p.A, p.B, p.C), K, L)
    n, r = len(p.A), len(p.Ar)
    T = np.eye(2 * n + r)
    T[n + r:, :n] = -np.eye(n)  # (x_n, x_r, x̂) -> (x_n, x_r, e = x̂ − x_n)
    assert np.allclose(T @ M2 @ np.linalg.inv(T), M1, rtol=0, atol=1e-12 * np.abs(M1).max())


# the sufficient tests of Theorems 2.1–2.3 that are sound, by the key of
# spillover_thresholds; (2.46) is not (EQ246_CEX), so it is only checked to be sharp
SOUND_TESTS = ("lyapunov", "thm2.2_F", "thm2.2_2", "eq2.45", "small_gain")


def _certificates(p, K, L) -> dict[str, bool]:
    lt, t, sg = lyapunov_test(p, K, L), theorem_2_2_bound(p, K, L), small_gain_test(p, K, L)
    return {"lyapunov": lt.certifies, "thm2.2_F": t.certifies, "thm2.2_2": t.certifies_2norm,
            "eq2.45": sg.certifies_245, "eq2.46": sg.certifies_246, "small_gain": sg.certifies_exact}


def _assert_sound(p, K, L) -> dict[str, bool]:
    """Every sound test that certifies the design is right: (2.32) is stable."""
    cert = _certificates(p, K, L)
    stable = spectral_abscissa(augmented_matrix(p, K, L)) < 0
    for key in SOUND_TESTS:
        if cert[key]:
            assert stable, (key, cert)
    if cert["thm2.2_F"]:  # (2.44) implies the strict 2-norm form (2.43)
        assert cert["thm2.2_2"], cert
    if cert["eq2.45"]:  # (2.45) bounds the small-gain margin from above
        assert cert["small_gain"], cert
    return cert


def _scaled(p, e):
    """The design with its measurement spillover C_r scaled by e (K, L do not depend on C_r)."""
    return Partition(p.A, p.B, p.C, p.Ar, p.Br, e * p.Cr)


# the controller/observer family of flexsym.claims.ch2_spillover without its spillover scale
# ε: the property test chooses ε relative to each test's certifying threshold, so that the
# certificate holds (and the soundness assertion runs) and fails in every example.  The
# family's own ε ∈ 10^U(−4, 0) almost never certifies (thresholds of 1e-8 … 0.3 are typical):
# drawn that way, the asserted branch ran about once in 200 examples.
base_designs = st.fixed_dictionaries(dict(
    zeta=st.floats(1e-3, 0.2), x1=st.floats(0, 3), x2=st.floats(0, 3), c=st.floats(0.3, 6),
    o=st.floats(0.03, 10)))


def _base(par):
    return {k: v for k, v in par.items() if k != "eps"}


@settings(max_examples=15)
@given(base_designs, st.floats(0.01, 0.9), st.floats(1.1, 10))
@example(_base(THM21_CEX), 0.5, 2.0)
@example(_base(EQ246_CEX), 0.5, 2.0)
@example({"zeta": 0.001, "x1": 0.01, "x2": 1.8237444887814727, "c": 1.0001,
          "o": 9.548179293244903}, 0.5, 2.0)  # abscissa −9.8e-15 at ε_crit itself (rounding)
def test_sufficient_conditions_are_sound(base, below, above):
    """Below its threshold each test certifies, and then (2.32) is stable; above, it does not.

    A_2, L C_r and P_r are linear in the spillover scale ε while P, A_1, P_n, C_n do not
    depend on it (spillover_thresholds), so a test certifies exactly for ε < ε_test.  For
    each test, ε = below·ε_test must certify and ε = above·ε_test must not (the threshold
    is sharp, so the soundness branch is not vacuous); at both, every test that certifies
    must be right; at the critical scale, where (2.32) is unstable, none may certify.
    """
    p, K, L = design(MODEL, **base, eps=1.0)
    th = spillover_thresholds(p, K, L)
    for key in (*SOUND_TESTS, "eq2.46"):
        if not np.isfinite(th[key]):  # certifies at every scale: check one, nothing above
            event(f"{key}: certifies at every ε")
            assert _assert_sound(_scaled(p, below), K, L)[key], (key, th)
            continue
        cert = _assert_sound(_scaled(p, below * th[key]), K, L)
        assert cert[key], (key, below, th)
        cert = _assert_sound(_scaled(p, above * th[key]), K, L)
        assert not cert[key], (key, above, th)
    if np.isfinite(th["crit"]):  # at the critical scale (2.32) is unstable: nothing may certify
        event("unstable at ε_crit")
        # crit is the right end of a bisection to 1e-10 relative, unstable in
        # spillover_thresholds' own construction A1 + ε·A2; the matrix formed from the scaled
        # C_r rounds differently (−9.8e-15 at ε_crit was seen), so instability is asserted
        # just beyond the bracket, where the abscissa is far above rounding
        pc = _scaled(p, th["crit"])
        beyond = _scaled(p, th["crit"] * (1 + 1e-6))
        assert spectral_abscissa(augmented_matrix(beyond, K, L)) > 0, th
        cert = _assert_sound(pc, K, L)
        assert not any(cert[key] for key in SOUND_TESTS), (cert, th)


@pytest.mark.parametrize("par", [THM21_CEX, EQ246_CEX], ids=["thm2.1-cex", "eq2.46-cex"])
def test_sufficient_conditions_are_sound_on_pinned_designs(par):
    _assert_sound(*design(MODEL, **par))


@settings(max_examples=10)
@given(designs)
def test_thresholds_below_critical_spillover(par):
    p, K, L = design(MODEL, **par)
    th = spillover_thresholds(Partition(p.A, p.B, p.C, p.Ar, p.Br, p.Cr / par["eps"]), K, L)
    for key in ("lyapunov", "thm2.2_F", "thm2.2_2", "eq2.45", "small_gain"):
        assert th[key] <= th["crit"], (key, th)
    assert th["thm2.2_F"] <= th["thm2.2_2"]  # Frobenius form is the more conservative one


def test_theorem_2_1_necessity_counterexample():
    p, K, L = design(MODEL, **THM21_CEX)
    t = lyapunov_test(p, K, L)
    assert t.stable and t.abscissa < -0.1
    assert t.min_eig_condition < -1.0  # far from PSD: not a rounding effect


def test_eq_2_46_soundness_counterexample():
    p, K, L = design(MODEL, **EQ246_CEX)
    sg = small_gain_test(p, K, L)
    assert sg.certifies_246
    assert not sg.stable and spectral_abscissa(augmented_matrix(p, K, L)) > 1e-3
    assert not sg.certifies_exact


def test_frequency_response_matches_python_control():
    import control

    p, K, L = design(MODEL, **EQ246_CEX)
    w = np.array([0.1, 1.0, 4.0, 22.0, 60.0])
    Cn = observer_controller(p.A, p.B, p.C, K, L)
    ref = np.array([np.linalg.norm(Cn(1j * wk), "fro") for wk in w])
    Pr = control.ss(p.Ar, p.Br, p.Cr, 0)
    refp = np.array([np.linalg.norm(Pr(1j * wk), "fro") for wk in w])
    sg = small_gain_test(p, K, L, omega=w)
    assert np.allclose(sg.margin_246, ref * refp, rtol=1e-10)


def test_frobenius_step_direction():
    rng = np.random.default_rng(0)
    for _ in range(200):
        n = int(rng.integers(2, 8))
        W = rng.standard_normal((n, n))
        P = W @ W.T + 1e-6 * np.eye(n)
        A2 = rng.standard_normal((n, n))
        assert np.linalg.norm(P, "fro") > np.linalg.norm(P, 2)
        assert np.linalg.norm(A2, 2) <= np.linalg.norm(A2, "fro") * (1 + 1e-14)


def test_partition_and_input_checks():
    Ak, Bk, Ck = beam_modal_plant(MODEL, [1.0], [2.0], zeta=0.01)
    p = partition(Ak, Bk, Ck, 4)
    assert np.array_equal(p.full[0], Ak)
    with pytest.raises(ValueError):
        partition(Ak + 1e-3, Bk, Ck, 4)  # not block-diagonal
    with pytest.raises(ValueError):
        partition(Ak, Bk, Ck, 0)
    with pytest.raises(ValueError):
        beam_modal_plant(MODEL, [1.0], zeta=-0.1)
    with pytest.raises(ValueError):
        augmented_matrix(p, np.zeros((2, 4)), np.zeros((4, 2)))
    with pytest.raises(TypeError):
        lyapunov_test(p, np.zeros((1, 4)), np.zeros((4, 2)), bogus=1)
