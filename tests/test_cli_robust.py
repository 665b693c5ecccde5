"""Tests of ``flexsym robust``: JSON keys, certified endpoints checked against models built
from scratch, margins against python-control, bad input (exit 2, one line)."""
from __future__ import annotations

import json
import math
from fractions import Fraction

import control
import numpy as np
import pytest

from flexsym.cli import main
from flexsym.model import BeamModel
from flexsym.thesis import beam_3ft
from flexsym.thesis.printed import TABLE_3_2

BEAM = beam_3ft()
EX33 = ["robust", "--example", "3.3", "--tau1", "0.5", "--tau2", "0.1", "--parameter",
        "frequency-scale", "--range", "0.05", "20", "--format", "json"]


def _run(capsys, *argv):
    rc = main(list(argv))
    out, err = capsys.readouterr()
    return rc, out, err


def _max_real(f: float, plant_x: float, num, den) -> float:
    """max Re of the closed loop of BeamModel(beam.frequency_scaled(f), 5) built from scratch
    (float64, python-control) with the compensator num/den."""
    L = BeamModel(BEAM.frequency_scaled(f), 5).transfer_function(plant_x) * control.tf(num, den)
    return float(control.feedback(L, 1).poles().real.max())


@pytest.fixture(scope="module")
def printed_33(tmp_path_factory):
    import contextlib
    import io

    buf = io.StringIO()
    with contextlib.redirect_stdout(buf):
        rc = main([*EX33, "--printed"])
    assert rc == 0
    return json.loads(buf.getvalue())


def test_printed_minimax_json_keys_and_enclosures(printed_33):
    """The documented keys; each endpoint a decimal string with a radius (rounded up) that
    is small; the loop is stable nominally."""
    d = printed_33
    assert {"nominal_stable", "stable_intervals", "margins", "hinf_S", "hinf_T"} <= set(d)
    assert d["nominal_stable"] is True and len(d["stable_intervals"]) == 1
    iv = d["stable_intervals"][0]
    assert set(iv) == {"lo", "hi", "lo_radius", "hi_radius"}
    for end in ("lo", "hi"):
        assert 0 < float(iv[f"{end}_radius"]) <= 1e-12 * float(iv[end])
    assert set(d["margins"]) == {"gain_db", "phase_deg", "delay_s", "modulus"}
    for b in (*d["margins"].values(), d["hinf_S"], d["hinf_T"]):
        assert float(b["lower"]) <= float(b["upper"])


def test_printed_minimax_endpoints_against_direct_models(printed_33):
    """Just inside each certified endpoint (1e-7 relative, far beyond its radius) the loop
    built from beam.frequency_scaled(f) from scratch is stable, just outside unstable."""
    pr = TABLE_3_2[(0.5, 0.1)]
    iv = printed_33["stable_intervals"][0]
    lo, hi = float(iv["lo"]), float(iv["hi"])
    assert _max_real(lo * (1 + 1e-7), 0.0, pr.rho, pr.sigma) < 0
    assert _max_real(lo * (1 - 1e-7), 0.0, pr.rho, pr.sigma) > 0
    assert _max_real(hi * (1 - 1e-7), 0.0, pr.rho, pr.sigma) < 0
    assert _max_real(hi * (1 + 1e-7), 0.0, pr.rho, pr.sigma) > 0


def test_printed_minimax_margins_against_python_control(printed_33):
    """python-control's float64 margins of the same loop lie in the certified enclosures
    (widened by 1e-9 relative: its own float64 error on this 15th-order loop)."""
    pr = TABLE_3_2[(0.5, 0.1)]
    L = BeamModel(BEAM, 5).transfer_function(0.0) * control.tf(pr.rho, pr.sigma)
    gm, pm, sm, *_ = control.stability_margins(L)
    m = printed_33["margins"]

    def inside(b, v):
        return float(b["lower"]) * (1 - 1e-9) <= v <= float(b["upper"]) * (1 + 1e-9)
    assert inside(m["gain_db"], 20 * math.log10(gm))
    assert inside(m["phase_deg"], pm)
    assert inside(m["modulus"], sm)
    assert inside(printed_33["hinf_S"], 1 / sm)


def test_lower_bounds_round_down_and_upper_bounds_up():
    """The decimal of a float bound is rounded outward, so it still bounds."""
    from flexsym.cli.robust import _decimal_str

    x = 0.1  # binary 0.1000000000000000055…
    lo, up = _decimal_str(x, False), _decimal_str(x, True)
    assert Fraction(lo) <= Fraction(x) <= Fraction(up) and lo != up
    assert _decimal_str(0.5, False) == _decimal_str(0.5, True) == "0.5"  # exact: unchanged


@pytest.mark.parametrize("extra, word", [
    (["--range", "2", "1"], "empty range"),
    (["--range", "1", "1"], "empty range"),
    (["--range", "-1", "3"], "frequency scale"),
    (["--range", "2", "3"], "nominal value 1"),
    (["--tau1", "0.7", "--printed"], "--printed"),
    (["--Kh", "3"], "--Kh"),
    (["--structure", "free-free"], "not both"),
    (["--x", "0.5"], "not both"),
    (["--rtol", "1"], "--rtol"),
])
def test_bad_input_one_line_exit_2(capsys, extra, word):
    argv = [a for a in EX33 if a not in ("--range", "0.05", "20", "--tau1", "0.5")]
    rc, out, err = _run(capsys, *argv, *extra)
    assert rc == 2 and not out
    assert word in err and len(err.strip().splitlines()) == 1 and "Traceback" not in err


def test_unknown_parameter_exits_2_in_one_line(capsys):
    with pytest.raises(SystemExit) as exc:
        main(["robust", "--example", "3.3", "--parameter", "stiffness"])
    err = capsys.readouterr().err
    assert exc.value.code == 2 and "--parameter" in err and len(err.strip().splitlines()) == 1


def test_improper_loop_exits_2(capsys):
    """P = 1/s² × (s³ + 1): numerator degree 3 > denominator degree 2 (an improper loop)."""
    rc, out, err = _run(capsys, "robust", "--structure", "thesis-3ft", "--modes", "1", "--x",
                        "0", "--controller-num", "1 0 0 0 1", "--controller-den", "1",
                        "--format", "json")
    assert rc == 2 and "improper" in err and len(err.strip().splitlines()) == 1


def test_user_loop_needs_its_options(capsys):
    rc, _, err = _run(capsys, "robust", "--structure", "free-free", "--x", "0.5")
    assert rc == 2 and "--controller-num" in err


@pytest.mark.slow
def test_user_structure_loop_against_scaled_structures(capsys):
    """A user's loop on a preset: the free–free unit beam with a velocity sensor collocated
    with the tip force and C = 2 (rate feedback) plus a lag; the certified interval is
    checked against loops of the structure rebuilt with EI × f² (modes recomputed)."""
    from dataclasses import replace

    from flexsym.leadlag import structure_model
    from flexsym.structure import preset

    rc, out, err = _run(capsys, "robust", "--structure", "cantilever-tip-mass", "--modes", "3",
                        "--x", "1", "--sensor", "velocity", "--controller-num", "2 4",
                        "--controller-den", "1 0.5", "--range", "0.1", "10", "--format", "json")
    assert rc == 0, err
    d = json.loads(out)
    s = preset("cantilever-tip-mass")

    def max_real(f):
        sc = replace(s, segments=tuple(replace(g, EI=g.EI * f * f) for g in s.segments))
        G = structure_model(sc, 3, sensors=[("velocity", 1.0)]).state_space()
        return float(control.feedback(G * control.tf([2, 4], [1, 0.5]), 1).poles().real.max())

    states = [(float(i["lo"]), float(i["hi"])) for i in d["stable_intervals"]]
    for f in (0.1 * 1.3 ** k for k in range(18)):
        inside = [lo * (1 + 1e-6) < f < hi * (1 - 1e-6) for lo, hi in states]
        near = any(abs(f / e - 1) < 1e-6 for iv in states for e in iv)
        if not near:
            assert (max_real(f) < 0) == any(inside), f


@pytest.mark.slow
@pytest.mark.parametrize("argv", [
    ["--example", "3.5", "--Kh", "1e4"],
    ["--example", "4.2", "--design", "optimal"],
    ["--example", "4.2", "--design", "siso"],
])
def test_other_examples(capsys, argv):
    """Lead-lag and Table 4.2 designs: certified intervals; just inside/outside each finite
    endpoint the float64 closed-loop matrix (flexsym.claims.robust.Design) agrees."""
    from flexsym.claims import robust as designs

    rc, out, err = _run(capsys, "robust", *argv, "--format", "json")
    assert rc == 0, err
    d = json.loads(out)
    key = {"3.5": "3.6-Kh1e4"}.get(argv[1], f"4.2-{argv[-1]}")
    des = designs.design(key)
    assert d["nominal_stable"] == bool(
        np.linalg.eigvals(des.closed_loop_matrix(1.0)).real.max() < 0)
    for iv in d["stable_intervals"]:
        for end, inward in ((float(iv["lo"]), 1), (float(iv["hi"]), -1)):
            if end in (0.05, 20.0):
                continue
            for side in (1, -1):
                f = end * (1 + side * inward * 1e-6)
                ev = np.linalg.eigvals(des.closed_loop_matrix(f))
                assert (ev.real.max() < 0) == (side == 1), (key, f)
    if d["nominal_stable"]:
        assert d["margins"] is not None and float(d["hinf_S"]["lower"]) >= 1.0
    else:
        assert d["margins"] is None
