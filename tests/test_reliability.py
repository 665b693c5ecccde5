"""Regression pins of issue 12: bad input is a fast one-line error, numbers keep their promises.

Each case was a traceback, a hang, a silent NaN or a wrong answer at commit 1da3c5e.
Command lines run in-process through :func:`flexsym.cli.main`; "refused before any
work" is checked structurally (the work function is replaced by one that fails if
reached), never by timing.
"""
from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time

import mpmath
import numpy as np
import pytest

from flexsym.cli import main
from flexsym.model import Beam, BeamModel
from flexsym.thesis import beam_3ft

BEAM = beam_3ft()


def _run(argv, capsys):
    rc = main(argv)
    out, err = capsys.readouterr()
    return rc, out, err


def _one_line_error(rc, err, word):
    assert rc == 2, err
    lines = [ln for ln in err.splitlines() if ln.strip() and "%|" not in ln]
    assert len(lines) == 1 and "Traceback" not in err, err
    assert word in lines[0], lines[0]


# -- certified outputs keep every printed digit ---------------------------------------------

def test_s_digits_are_backed_by_the_enclosure(capsys):
    """zeros --digits 40: s = √λ was wrong from the 16th digit (computed at 53 bits)."""
    rc, out, _ = _run(["zeros", "--modes", "8", "--x", "2.2", "--digits", "40", "--format", "json"],
                      capsys)
    assert rc == 0
    doc = json.loads(out)
    # an independent value: the zeros of the numerator from mpmath.polyroots at 60 digits;
    # a printed 40-digit midpoint is within its radius plus half a unit of its 40th digit
    # (≤ |v|·1e-39) of the truth
    num, _ = BeamModel(BEAM, 8).polynomials(2.2, digits=60)
    with mpmath.workdps(60):
        roots = mpmath.polyroots(num, maxsteps=400, extraprec=600)
        for z in doc["zeros"]:
            lam = mpmath.mpc(z["lambda"]["re"], z["lambda"]["im"])
            true = min(roots, key=lambda r: abs(r - lam))
            assert abs(lam - true) <= mpmath.mpf(z["radius"]) + abs(true) * mpmath.mpf("1e-39")
            s_true = mpmath.sqrt(true)
            s = mpmath.mpc(z["s"]["re"], z["s"]["im"])
            assert abs(s - s_true) <= mpmath.mpf(z["s_radius"]) + abs(s_true) * mpmath.mpf("1e-39")


def test_radius_is_rounded_up_never_zero(capsys):
    rc, out, _ = _run(["zeros", "--modes", "5", "--x", "0.5", "--unit", "m", "--length", "1",
                       "--EI", "1e-300", "--rho", "1", "--format", "json"], capsys)
    assert rc == 0
    for z in json.loads(out)["zeros"]:
        assert float(z["rel_radius"]) > 0 and mpmath.mpf(z["radius"]) > 0


def test_float_up_is_an_upper_bound():
    import flint

    from flexsym.zeros import float_up

    for v in ("1e-330", "0.1", "3", "1.7976931348623157e308"):
        b = flint.arb(v)
        assert float_up(b) >= b.upper()
    assert float_up(flint.arb("1e-330")) > 0


def test_digits_beyond_float_range(capsys):
    rc, out, _ = _run(["zeros", "--modes", "3", "--x", "0.5", "--digits", "330", "--format",
                       "json"], capsys)
    assert rc == 0 and len(json.loads(out)["zeros"]) == 3


# -- the float64 transfer function never returns NaN silently --------------------------------

def test_transfer_function_refuses_inaccurate_float64():
    m = BeamModel(Beam(length=1, EI=1, rho=1, unit="m"), 44)
    with pytest.raises(ValueError, match="cannot be evaluated accurately"):
        m.transfer_function(0.5)
    with pytest.raises(OverflowError):
        BeamModel(Beam(length=1, EI=1, rho=1, unit="m"), 50).transfer_function(0.5)
    P, scale = m.frequency_response(0.5, [3.0, 100.0, 300.0])
    assert np.isfinite(P).all() and (scale > 0).all()


def test_frequency_response_agrees_with_transfer_function():
    m = BeamModel(BEAM, 5)
    w = np.array([0.3, 3.0, 30.0, 300.0])
    P, scale = m.frequency_response(0.5, w)
    tf = np.asarray(m.transfer_function(0.5)(1j * w)).ravel()
    assert np.all(np.abs(P - tf) <= 1e-10 * scale)


# -- unit defaults ------------------------------------------------------------------------------

def test_user_beam_positions_default_to_its_unit(capsys):
    rc, out, _ = _run(["zeros", "--length", "1", "--EI", "1", "--rho", "1", "--x", "0.5",
                       "--modes", "2", "--format", "json"], capsys)
    assert rc == 0 and json.loads(out)["x"] == 0.5 and json.loads(out)["unit"] == "m"


# -- scan grids ---------------------------------------------------------------------------------

@pytest.mark.parametrize("name", ["nmp_onset", "interlacing_range", "sum_one_positions"])
def test_coarse_grids_are_refused(name):
    import flexsym.loci as loci

    with pytest.raises(ValueError, match="grid must be >= 101"):
        getattr(loci, name)(BEAM, 5, grid=1)


# -- library misuse -----------------------------------------------------------------------------

@pytest.mark.parametrize("call, word", [
    (lambda z: z("beam", 5, 0.5), "beam"),
    (lambda z: z(BEAM, 5, [0.5, 1.0]), "x"),
    (lambda z: z(BEAM, 5, 0.5 + 1j), "x"),
    (lambda z: z(BEAM, 5, float("nan")), "x"),
    (lambda z: z(BEAM, 5, 0.5, rel_radius=0), "rel_radius"),
    (lambda z: z(BEAM, 5, 0.5, prec=10**6), "prec"),
])
def test_zeros_misuse_names_the_argument(call, word):
    from flexsym.zeros import zeros

    with pytest.raises(ValueError, match=word):
        call(zeros)


def test_numpy_scalars_are_accepted():
    from flexsym.loci import track_loci

    assert BEAM.position(np.float32(0.5)) == 0.5
    assert track_loci(BEAM, 1, points=np.int64(3), events=False).n == 1
    with pytest.raises(ValueError, match="digits"):
        BeamModel(BEAM, 2).polynomials(0.5, digits=0)


@pytest.mark.parametrize("kw", [{"length": 1e-100}, {"length": 1e100}])
def test_beams_outside_float64_range(kw):
    b = Beam(**{"length": 1.0, "EI": 1.0, "rho": 1.0, **kw})
    with pytest.raises(ValueError, match="outside the float64 range"):
        BeamModel(b, 3)


# -- command lines: one line, exit 2, before any work ------------------------------------------

BAD = [
    (["zeros", "--modes", "5", "--x", "0.5", "--digits", "5000"], "--digits"),
    (["zeros", "--modes", "100000", "--x", "0.5"], "--modes"),
    (["zeros", "--modes", "3", "--x", "0", "--length", "1e-100", "--EI", "1", "--rho", "1"],
     "float64 range"),
    (["modes", "--count", "1000000000"], "--count"),
    (["modes", "--digits", "100000"], "--digits"),
    (["loci", "--modes", "100000"], "--modes"),
    (["loci", "--modes", "2", "--points", "1000000"], "--points"),
    (["loci", "--modes", "2", "--length", "1e100", "--EI", "1", "--rho", "1"], "float64 range"),
    (["leadlag", "--scale", "1e200"], "--scale"),
    (["leadlag", "--scale", "1e-200"], "--scale"),
    (["leadlag", "--Kh", "1e300"], "--Kh"),
    (["placement", "--eval-modes", "100000", "--eigenvalues", "-1,-2,-3,-4"], "--eval-modes"),
    (["placement", "--grid", "1414", "--eigenvalues", "-1,-2,-3,-4"], "--grid"),
    (["placement", "--sensors", "position,rate,position", "--eigenvalues", "-1,-2,-3,-4"],
     "--grid"),
    (["placement", "--example", "4.2", "--eigenvalues=-1", "--sensors", "rate"], "--example"),
    (["placement", "--eigenvalues", "-1,-1.5"], "--eigenvalues"),
    (["reproduce", "--only", "CH2", "--claim", "ch3.K1_bound"], "--only"),
    (["minimax", "--example", "3.3", "--tau1", "inf", "--tau2", "0.1"], "--tau1"),
    (["minimax", "--example", "3.3", "--tau1", "1e300", "--tau2", "0.1"], "--tau1"),
    (["minimax", "--example", "3.3", "--tau1", "0.5", "--tau2", "1e300"], "--tau2"),
    (["minimax", "--example", "3.3", "--tau1", "0.5", "--tau2", "0.1", "--seed", "-1"], "--seed"),
    (["minimax", "--example", "3.3", "--tau1", "0.5", "--tau2", "0.1", "--starts", "0"], "--starts"),
    (["minimax", "--example", "3.3", "--tau1", "0.5", "--tau2", "0.1", "--starts", "-1"],
     "--starts"),
]


@pytest.mark.parametrize("argv, word", BAD, ids=[" ".join(a) for a, _ in BAD])
def test_bad_command_lines(argv, word, capsys):
    rc, _, err = _run(argv, capsys)
    _one_line_error(rc, err, word)


@pytest.mark.parametrize("make", ["dir", "missing", "readonly"])
@pytest.mark.parametrize("cmd", [["zeros", "--modes", "2", "--x", "0.5"],
                                 ["loci", "--modes", "2", "--points", "3"],
                                 ["leadlag"]])
def test_unwritable_plot_paths_refused_before_work(cmd, make, tmp_path, capsys, monkeypatch):
    import flexsym.loci
    import flexsym.zeros

    def boom(*a, **k):
        raise AssertionError("the work started")

    monkeypatch.setattr(flexsym.zeros, "zeros", boom)
    monkeypatch.setattr(flexsym.loci, "track_loci", boom)
    if make == "dir":
        target = tmp_path
    elif make == "missing":
        target = tmp_path / "no" / "p.png"
    else:
        ro = tmp_path / "ro"
        ro.mkdir()
        ro.chmod(0o500)
        if os.access(ro, os.W_OK):  # running as root: permissions are not enforced
            pytest.skip("permissions are not enforced for this user (root)")
        target = ro / "p.png"
    rc, _, err = _run(cmd + ["--plot", str(target)], capsys)
    _one_line_error(rc, err, "--plot")


@pytest.mark.parametrize("case", ["file", "file/sub", "figures-is-a-file"])
def test_reproduce_out_checked_before_work(case, tmp_path, capsys, monkeypatch):
    import flexsym.claims as reg

    monkeypatch.setattr(reg, "run_claims", lambda *a, **k: (_ for _ in ()).throw(
        AssertionError("the work started")))
    if case == "file":
        out = tmp_path / "f"
        out.write_text("x")
    elif case == "file/sub":
        (tmp_path / "f").write_text("x")
        out = tmp_path / "f" / "sub"
    else:
        out = tmp_path / "r"
        out.mkdir()
        (out / "figures").write_text("x")
    rc, _, err = _run(["reproduce", "--claim", "ch2.k_values", "--out", str(out)], capsys)
    _one_line_error(rc, err, "--out")


def test_reproduce_failure_leaves_previous_report(tmp_path, capsys, monkeypatch):
    """A run that fails (here: a crash while writing the report) leaves OUT as it was."""
    out = tmp_path / "R"
    assert main(["reproduce", "--claim", "ch2.k_values", "--out", str(out), "--quiet"]) == 0
    before = {p.name: p.read_bytes() for p in out.iterdir() if p.is_file()}
    import flexsym.report as report

    monkeypatch.setattr(report, "write_report", lambda *a, **k: (_ for _ in ()).throw(
        KeyboardInterrupt()))
    rc = main(["reproduce", "--claim", "ch2.k_values", "--claim", "ch2.eq2.18", "--out",
               str(out), "--quiet"])
    capsys.readouterr()
    assert rc == 130
    after = {p.name: p.read_bytes() for p in out.iterdir() if p.is_file()}
    assert after == before
    assert not [p for p in out.iterdir() if p.name.startswith(".partial")]


def _sigint_default():
    """In the child: SIGINT back to its default, as at an interactive terminal.  A test run
    started in the background of a non-interactive shell inherits SIGINT ignored, and Python
    keeps an ignored SIGINT ignored, so the signal this test sends would never arrive."""
    signal.signal(signal.SIGINT, signal.SIG_DFL)


def test_reproduce_ctrl_c_in_a_real_process(tmp_path):
    """SIGINT during a real run: exit 130, the previous report intact, no staging left."""
    out = tmp_path / "R"
    env = {**os.environ, "PYTHONUNBUFFERED": "1"}
    ok = subprocess.run([sys.executable, "-m", "flexsym.cli", "reproduce", "--claim",
                         "ch2.k_values", "--out", str(out), "--quiet"], env=env,
                        capture_output=True, text=True)
    assert ok.returncode == 0, ok.stderr
    before = (out / "claims.json").read_bytes()
    proc = subprocess.Popen([sys.executable, "-m", "flexsym.cli", "reproduce", "--only", "CH2",
                             "--out", str(out), "--quiet", "--jobs", "1"], env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            preexec_fn=_sigint_default)
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and not list(out.glob(".partial-*")):
        time.sleep(0.05)  # wait until the staging directory exists: the run is under way
    proc.send_signal(signal.SIGINT)
    _out, err = proc.communicate(timeout=120)
    # 130, or death by SIGINT (−2, which a shell reports as 130 too): CPython re-raises
    # SIGINT at exit when a KeyboardInterrupt passed through a nested exec'd code object on
    # its way to our handler, which depends on where the signal lands
    assert proc.returncode in (130, -signal.SIGINT), err
    assert "interrupted" in err and "Traceback" not in err, err
    assert (out / "claims.json").read_bytes() == before
    assert not list(out.glob(".partial-*"))


def test_broken_pipe_is_quiet():
    cmd = [sys.executable, "-m", "flexsym.cli", "modes", "--count", "3000", "--format", "json",
           "--quiet"]
    p1 = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    p1.stdout.read(10)
    p1.stdout.close()  # the reader goes away
    err = p1.stderr.read().decode()
    assert p1.wait(timeout=120) == 0 and "Traceback" not in err, err


def test_negative_number_lists_after_options(capsys):
    from flexsym.cli import _join_negative_values, _parser

    p = _parser()
    assert _join_negative_values(p, ["placement", "--eigenvalues", "-1,-1.5"]) == \
        ["placement", "--eigenvalues=-1,-1.5"]
    assert _join_negative_values(p, ["reproduce", "--quiet", "-x"]) == ["reproduce", "--quiet", "-x"]
