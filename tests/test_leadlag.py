"""Tests of flexsym.leadlag (§3.3 of [Thesis]) and its claims and CLI."""
from __future__ import annotations

import argparse
import json
import math
from pathlib import Path

import numpy as np
import pytest
from hypothesis import event, given, settings
from hypothesis import strategies as st
from strategies import plants, sized_plants

from flexsym.leadlag import (
    GeneralizedLeadLag,
    classify_plant,
    design_leadlag,
    derive_departure_angles,
    theorem33_conditions,
)
from flexsym.rootlocus import (
    OpenLoop,
    crossing_gains,
    departure_angles,
    k_stability,
    numerical_departure_angle,
    rigid_body_slope,
)


def test_derivation_steps_all_proved():
    from flexsym.claims.ch3_leadlag import compare_departure_angles

    d = derive_departure_angles()
    assert all(d.checks.values()), d.checks
    # printed forms: Theorem 3.3 and Lemma 3.4 equal, Lemma 3.3 labels and Lemma 3.5 sign differ
    c = compare_departure_angles(d)
    assert c["Theorem 3.3, j even"] and c["Theorem 3.3, j odd"]
    assert c["Lemma 3.4"]
    assert not c["Lemma 3.3 (theta = pole phase, alpha = zero phase)"]
    assert c["Lemma 3.3 with the labels swapped (theta = zero phase)"]
    assert not c["Lemma 3.5"]
    assert c["Lemma 3.5 with the sign of (alpha - theta) reversed"]


@pytest.mark.parametrize("feedback", [-1, 1])
def test_departure_angle_matches_high_precision_root(feedback):
    rng = np.random.default_rng(2 if feedback < 0 else 3)
    for _ in range(5):
        z = tuple(complex(*rng.normal(size=2)) for _ in range(2))
        p = tuple(complex(*rng.normal(size=2)) for _ in range(4))
        L = OpenLoop(z, p, 1.0, feedback)
        for d in departure_angles(L):
            num = numerical_departure_angle(L, d["pole"], K=1e-20, dps=40)
            assert abs(math.remainder(d["angles"][0] - num, 2 * math.pi)) < 1e-9
            num2 = numerical_departure_angle(L, d["pole"], K=1e-20, dps=40, method="polyroots")
            assert abs(math.remainder(num - num2, 2 * math.pi)) < 1e-9


def test_crossing_gain_of_a_textbook_loop():
    # 1/(s(s+1)(s+2)): Routh gives K = 6 at ω = √2
    cg = crossing_gains(OpenLoop((), (0, -1, -2), 1.0))
    assert len(cg) == 1 and abs(cg[0][0] - 6) < 1e-9 and abs(cg[0][1] - math.sqrt(2)) < 1e-9
    ks = {round(k.pole.real): k for k in k_stability(OpenLoop((), (0, -1, -2), 1.0))}
    assert abs(ks[0].K0 - 6) < 1e-9 and math.isinf(ks[-2].K0)


def test_double_pole_puiseux_against_roots():
    # G = (s + 1)/(s² (s + 5)) : g(s) = (s+1)/(s+5), g0 = 1/5, g1 = 4/25 > 0
    L = OpenLoop((-1.0,), (0.0, 0.0, -5.0), 1.0)
    g0, g1 = rigid_body_slope(L)
    assert abs(g0 - 0.2) < 1e-15 and abs(g1 - 0.16) < 1e-15
    K = 1e-6
    r = max(L.roots(K), key=lambda v: v.imag)
    assert abs(r.real - (-g1.real * K / 2)) < 1e-3 * g1.real * K / 2
    assert k_stability(L)[0].k_stabilizable is True
    # a lag in place of the lead: g1 < 0, not k-stabilizable
    L2 = OpenLoop((-5.0,), (0.0, 0.0, -1.0), 1.0)
    assert k_stability(L2)[0].k_stabilizable is False


def test_classify():
    pc = classify_plant([1, 3, 7, 11], [2, 4, 6, 10], 1.0)
    assert pc.in_class and pc.r == 2 and pc.n == (2, 4) and "".join(pc.types) == "AABB"
    assert not classify_plant([3], [2], 1.0).in_class           # first set must start with a zero
    assert not classify_plant([1, 1.5], [2, 3], 1.0).in_class   # two zeros below P_1
    assert not classify_plant([1], [2], -1.0).in_class          # K_g < 0


@given(sized_plants())
def test_interlacing_frequencies_classify_back(sized):
    """A plant built set by set (strategies.interlacing_frequencies) is classified back.

    classify_plant must find r = number of sets, n_j = cumulative set sizes and the types
    A (Z_k below P_k) for even sets, B for odd ones; the class is unchanged by scaling every
    frequency (s → cs) and by the order the frequencies are given in; exchanging zeros and
    poles puts the lowest frequency at a pole, which (3.38) excludes.
    """
    sizes, pc = sized
    assert pc.in_class, pc.reason
    assert pc.r == len(sizes) and pc.n == tuple(np.cumsum(sizes))
    assert "".join(pc.types) == "".join("AB"[j % 2] * m for j, m in enumerate(sizes))
    scaled = classify_plant([7.5 * z for z in reversed(pc.Z)], [7.5 * q for q in pc.P], pc.Kg)
    assert (scaled.in_class, scaled.n, scaled.types) == (True, pc.n, pc.types)
    assert not classify_plant(pc.P, pc.Z, pc.Kg).in_class
    assert not classify_plant(pc.Z, pc.P, -pc.Kg).in_class


@given(plants(sizes=st.tuples(st.integers(1, 4))), st.floats(-3, 3), st.floats(-3, 4))
@settings(max_examples=25)
def test_lemma_3_3_collocated_real_lead_is_k_stable(pc, log_zero, log_ratio):
    """Lemma 3.3: a real lead (0 < zero < pole) k-stabilizes a plant of one interlacing set."""
    z = pc.Z[0] * math.exp(log_zero)
    H = GeneralizedLeadLag(1.0, (z, z * (1 + math.exp(log_ratio))))
    assert all(k.k_stabilizable for k in k_stability(pc.open_loop(H), compute_K0=False))


@given(plants(sizes=st.tuples(st.integers(1, 3))), st.floats(0.01, 0.99), st.floats(-3, 3),
       st.floats(-3, 3))
@settings(max_examples=25)
def test_lemma_3_4_with_equal_imaginary_parts(pc, b_frac, log_a1, log_ratio):
    """Lemma 3.4 with a complex lead of equal imaginary parts b < Z_1, Re P > Re Z > 0: k-stable."""
    b = b_frac * pc.Z[0]
    a1 = b * math.exp(log_a1)
    a2 = a1 * (1 + math.exp(log_ratio))
    H = GeneralizedLeadLag(1.0, (1.0, 1.0), ((a1 + 1j * b, a2 + 1j * b),))
    checked = 0
    for k in k_stability(pc.open_loop(H), compute_K0=False):
        if abs(k.pole) > 0 and abs(k.pole.real) < 1e-12:
            assert k.k_stabilizable
            checked += 1
    assert checked == 2 * len(pc.P)  # every jω-axis plant pole ±jP_k was decided


def test_lemma_3_4_printed_hypotheses_counterexample():
    pc = classify_plant([1.0, 3.0], [1.01, 3.2], 1.0)
    H = GeneralizedLeadLag(1.0, (1.0, 1.0), ((1.0 + 0.99j, 1.01 + 0.01j),))
    st_ = [k for k in k_stability(pc.open_loop(H), compute_K0=False) if abs(k.pole - 1.01j) < 1e-12]
    assert st_[0].k_stabilizable is False


@given(plants(sizes=st.tuples(st.integers(1, 2), st.integers(1, 2))), st.floats(0.05, 0.95),
       st.floats(-3, 1), st.floats(-2, 3), st.floats(-4, 1), st.floats(-2, 5))
@settings(max_examples=30)
def test_theorem_3_3_conditions_decide_plant_poles(pc, b_frac, log_a1, log_a2, log_z1, log_z2):
    """Conditions 1–2 ⇔ every jω-axis plant pole departs into the LHP (and vice versa).

    A plant of two sets (r = 2) and a compensator with a real lead z_1 < z_2 and a complex
    pair of imaginary part b between P_{n_1} and P_{n_1+1}, the gap between the sets.
    """
    k = pc.n[0]
    b = pc.P[k - 1] + b_frac * (pc.P[k] - pc.P[k - 1])
    a1 = b * math.exp(log_a1)
    a2 = a1 * (1 + math.exp(log_a2))
    z1 = pc.Z[0] * math.exp(log_z1)
    H = GeneralizedLeadLag(1.0, (z1, z1 * (1 + math.exp(log_z2))), ((a2 + 1j * b, a1 + 1j * b),))
    cond = theorem33_conditions(pc, H)
    ks = {round(s.pole.imag, 9): s for s in k_stability(pc.open_loop(H), compute_K0=False)}
    assert len(cond["poles"]) == len(pc.P)
    event(f"{sum(row['ok'] for row in cond['poles'])} of {len(pc.P)} poles depart into the LHP")
    for row in cond["poles"]:
        s_ = ks[round(row["P"], 9)]
        assert s_.k_stabilizable == row["ok"]
        assert abs(math.remainder(s_.angles[0] - row["departure"], 2 * math.pi)) < 1e-9


def test_example_3_5_nominal_and_perturbed_columns():
    from flexsym.claims import ch3_leadlag as C

    rows, ok = C._match_printed(C._cl(0.75, 1e4), C.TABLE_PERTURBED)
    assert ok
    rows, ok = C._match_printed(C._cl(0.75, 1e5), C.TABLE_PERTURBED)
    assert not ok


QUICK_CLAIMS = ("ch3.lemma3.3", "ch3.lemma3.4", "ch3.lemma3.5", "ch3.thm3.3.departure",
                "ch3.ex3.5.kstable", "ch3.table3.6.perturbed", "ch3.leadlag.lag_rigid_body")


def test_quick_claims_have_their_pinned_verdicts():
    """The fast §3.3 claims run in the default suite, against tests/expected_verdicts.json."""
    import flexsym.claims.ch3_leadlag  # noqa: F401
    from flexsym.claims import registry, run_claims

    pinned = json.loads((Path(__file__).with_name("expected_verdicts.json")).read_text("utf-8"))
    quick = [c for cid, c in registry().items() if cid in QUICK_CLAIMS]
    assert sorted(c.id for c in quick) == sorted(QUICK_CLAIMS)
    res = {r.claim.id: r.outcome.verdict.value for r in run_claims(quick)}
    assert res == {cid: pinned[cid] for cid in QUICK_CLAIMS}


def _run_cli(argv, capsys):
    from flexsym.cli.leadlag import register

    p = argparse.ArgumentParser()
    sub = p.add_subparsers(dest="command")
    register(sub)
    a = p.parse_args(argv)
    rc = a.func(a)
    return rc, capsys.readouterr().out


def test_cli_json(capsys, tmp_path):
    rc, out = _run_cli(["leadlag", "--modes", "5", "--x", "0.5", "--unit", "ft", "--format", "json",
                        "--plot", str(tmp_path / "rl.png")], capsys)
    doc = json.loads(out)
    assert rc == 0 and doc["k_stable"] is True and doc["stable"] is True
    assert set(doc["compensator"]) >= {"zeros", "poles", "gain"}
    assert len(doc["closed_loop_poles"]) == 15
    assert (tmp_path / "rl.png").stat().st_size > 0


def test_cli_bad_input(capsys):
    with pytest.raises(ValueError):
        _run_cli(["leadlag", "--x", "5"], capsys)
    with pytest.raises(ValueError):
        _run_cli(["leadlag", "--x", "0.6", "--design"], capsys)   # NMP zero: outside (3.38)


def test_class_plant_of_any_structure_and_the_named_conditions():
    """The (3.38) plant of a modal model: the thesis beam as a structure agrees with
    classify_beam; each way out of the class names its condition."""
    from flexsym.leadlag import class_plant, classify_beam, structure_model
    from flexsym.structure import End, Segment, Structure, preset
    from flexsym.thesis import beam_3ft

    b = beam_3ft()
    st = Structure([Segment(b.length, b.EI, b.rho)], End("translating"), End("free"))
    pc = class_plant(structure_model(st, 3, [("displacement", 0.8)]))
    ref = classify_beam(b, 3, 0.8)
    assert pc.in_class and pc.n == ref.n and pc.types == ref.types
    # (the frequencies differ: classify_beam uses the 3-mode assumed-modes model (2.20),
    # structure_model the exact natural modes; the first pole agrees to ~1e-4)
    assert abs(pc.P[0] / ref.P[0] - 1) < 1e-3
    link = preset("slewing-link")
    cases = {
        "zeros ±jZ_k on the jω-axis": structure_model(link, 2, [("displacement", 1.0)]),
        "no zero at s = 0": structure_model(link, 2, [("velocity", 0.0)]),
        "double pole s² at the origin (rigid-body mode)":
            structure_model(preset("cantilever-tip-mass"), 2, [("displacement", 1.0)]),
        "poles ±jP_k on the jω-axis":
            structure_model(Structure(link.segments, link.base, link.tip, 0.01), 2,
                            [("slope", 0.0)]),
    }
    for condition, model in cases.items():
        c = class_plant(model)
        assert not c.in_class and c.condition == condition, (condition, c.reason)
        with pytest.raises(ValueError, match="outside class"):
            design_leadlag(model)
    damped = cases["poles ±jP_k on the jω-axis"]
    assert class_plant(damped, ignore_damping=True).in_class


def test_design_for_a_structure_is_stable():
    from flexsym.leadlag import plant_from_structure
    from flexsym.rootlocus import k_stability
    from flexsym.structure import preset

    pc = plant_from_structure(preset("free-free"), 3, 0.0, actuator=("force", 0.0))
    res = design_leadlag(pc, K_range=(1e-2, 1e4), restarts=2)
    assert res.k_stable and res.stable
    G, Ht = pc.tf(), res.H.tf()
    char = np.polyadd(np.polymul(G.den[0][0], Ht.den[0][0]), np.polymul(G.num[0][0], Ht.num[0][0]))
    assert np.roots(char).real.max() < 0
    assert all(s.k_stabilizable for s in k_stability(pc.open_loop(res.H), compute_K0=False))


def test_cli_structure(capsys):
    rc, out = _run_cli(["leadlag", "--structure", "slewing-link", "--modes", "2", "--x", "0",
                        "--sensor-kind", "slope", "--design", "--format", "json"], capsys)
    doc = json.loads(out)
    assert rc == 0 and doc["plant_class"]["in_class"] and doc["stable"] is True
    for bad in (["--structure", "slewing-link", "--x", "1", "--design"],
                ["--sensor-kind", "slope"], ["--structure", "nope"]):
        with pytest.raises(ValueError):
            _run_cli(["leadlag", "--modes", "2"] + bad, capsys)
