"""Tests of the command-line interface (JSON output, bad input, the console script)."""
from __future__ import annotations

import json
import subprocess
import sys

import flint
import pytest

from flexsym.cli import main
from flexsym.modes import kL_arb


def _run(capsys, *argv):
    rc = main(list(argv))
    out, err = capsys.readouterr()
    return rc, out, err


def _arb_sigma_phi(i: int, prec: int):
    """σ_i and Φ_i = 2σ_i/(k_iL) as balls, from the certified k_iL (no cancellation)."""
    flint.ctx.prec = prec
    u = kL_arb(i, prec)
    sig = (u.cosh() + u.cos()) / (u.sinh() + u.sin())
    return u, sig, 2 * sig / u


def _correct_to_printed_digits(text: str, ball, digits: int) -> bool:
    """|printed − true| <= half a unit in the D-th significant digit (+ the ball radius)."""
    printed = flint.arb(text)
    mag = ball.mid().abs_lower().log() / flint.arb(10).log()
    half_ulp = flint.arb(10) ** (mag.floor() - digits + 1) / 2
    return bool(((printed - ball).abs_upper()) <= (half_ulp + ball.rad()).abs_upper() * (1 + 1e-9))


def test_modes_json_1000_modes_40_digits_all_correct(capsys):
    rc, out, err = _run(capsys, "modes", "--count", "1000", "--digits", "40", "--format", "json")
    assert rc == 0, err
    rows = json.loads(out)
    assert [r["i"] for r in rows] == list(range(1, 1001))
    assert set(rows[0]) == {"i", "kL", "Phi", "sigma"}
    for r in rows:
        u, sig, phi = _arb_sigma_phi(r["i"], 256)
        for key, ball in (("kL", u), ("sigma", sig), ("Phi", phi)):
            assert isinstance(r[key], str)
            assert len(r[key].replace(".", "").replace("-", "").split("e")[0].lstrip("0")) >= 39
            assert _correct_to_printed_digits(r[key], ball, 40), (r["i"], key, r[key])


def test_digit_checker_can_fail():
    u, _s, _p = _arb_sigma_phi(1, 200)
    assert _correct_to_printed_digits("1.875104068711961166445308241078214162570", u, 40)
    assert not _correct_to_printed_digits("1.875104068711961166445308241078214162580", u, 40)


def test_modes_table(capsys):
    rc, out, _ = _run(capsys, "modes", "--count", "3", "--digits", "6")
    assert rc == 0
    assert "1.87510" in out and "k_i L" in out


def test_modes_start(capsys):
    rc, out, _ = _run(capsys, "modes", "--start", "10000", "--count", "1", "--format", "json")
    assert rc == 0
    assert json.loads(out)[0]["kL"].startswith("31414.35573957")


@pytest.mark.parametrize("argv, word", [
    (["modes", "--count", "0"], "--count"),
    (["modes", "--digits", "0"], "--digits"),
    (["modes", "--start", "-2"], "--start"),
    (["reproduce", "--only", "CH99", "--list"], "CH99"),
    (["reproduce", "--claim", "no.such.claim", "--list"], "no.such.claim"),
])
def test_bad_input_one_line_exit_2(capsys, argv, word):
    rc, out, err = _run(capsys, *argv)
    assert rc == 2
    assert word in err and len(err.strip().splitlines()) == 1
    assert "Traceback" not in err


def test_console_script_subprocess():
    """The installed entry point works and reports errors without a traceback."""
    ok = subprocess.run([sys.executable, "-m", "flexsym.cli", "modes", "--count", "2",
                         "--format", "json"], capture_output=True, text=True, check=False)
    assert ok.returncode == 0 and json.loads(ok.stdout)[1]["i"] == 2
    bad = subprocess.run([sys.executable, "-m", "flexsym.cli", "modes", "--count", "x"],
                         capture_output=True, text=True, check=False)
    assert bad.returncode == 2 and "Traceback" not in bad.stderr


def test_reproduce_list(capsys):
    rc, out, _ = _run(capsys, "reproduce", "--list", "--only", "CH2")
    assert rc == 0
    assert "ch2.k_values" in out and "ch2.eq2.17" in out
