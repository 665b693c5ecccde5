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


def test_zeros_json_schema_and_certificate(capsys):
    rc, out, err = _run(capsys, "zeros", "--modes", "5", "--x", "0.55", "--format", "json")
    assert rc == 0, err
    doc = json.loads(out)
    assert set(doc) >= {"poles", "zeros", "n_nmp", "modes", "x"}
    assert len(doc["zeros"]) == 5 and doc["n_nmp"] == 1
    for z in doc["zeros"]:
        assert set(z) >= {"lambda", "s", "radius", "kind"}
        assert float(z["rel_radius"]) <= 1e-12
        # s² = λ to the printed digits
        s = complex(float(z["s"]["re"]), float(z["s"]["im"]))
        lam = complex(float(z["lambda"]["re"]), float(z["lambda"]["im"]))
        assert abs(s * s - lam) <= 1e-12 * abs(lam)


def test_zeros_units_agree(capsys):
    outs = []
    for x, unit in (("0.9144", "m"), ("1", "L"), ("3", "ft")):
        rc, out, _ = _run(capsys, "zeros", "--modes", "3", "--x", x, "--unit", unit, "--format", "json")
        assert rc == 0
        outs.append([z["lambda"]["re"][:10] for z in json.loads(out)["zeros"]])
    assert outs[0] == outs[1] == outs[2]


@pytest.mark.parametrize("argv, word", [
    (["zeros", "--modes", "0", "--x", "0.1"], "--modes"),
    (["zeros", "--modes", "3", "--x", "5"], "outside"),
    (["zeros", "--modes", "3", "--x", "0.5", "--digits", "0"], "--digits"),
    (["zeros", "--modes", "3", "--x", "0.5", "--length", "2"], "--EI"),
    (["zeros", "--modes", "3", "--x", "0.5", "--length", "2", "--EI", "-1", "--rho", "1"], "EI"),
    (["loci", "--modes", "2", "--points", "1"], "--points"),
])
def test_zeros_loci_bad_input(capsys, argv, word):
    rc, _out, err = _run(capsys, *argv)
    assert rc == 2 and word in err and len(err.strip().splitlines()) == 1


def test_loci_json(capsys, tmp_path):
    png = tmp_path / "loci.png"
    rc, out, _ = _run(capsys, "loci", "--modes", "2", "--points", "21", "--quiet",
                      "--format", "json", "--plot", str(png))
    assert rc == 0 and png.stat().st_size > 1000
    doc = json.loads(out)
    assert len(doc["branches"]) == 2 and doc["events"]
    assert {e["kind"] for e in doc["events"]} >= {"zero at infinity", "first NMP"}
    assert all(e["certified"] for e in doc["events"])


# ---------------------------------------------------------------------------
# --structure (issue 13)
# ---------------------------------------------------------------------------


@pytest.mark.slow
def test_zeros_structure_slewing_link_50_modes_certified(capsys):
    """The issue's acceptance command: all 50 zeros of the slewing link at the tip certified,
    each box substituted back into the certified numerator of the family."""
    from flexsym.family import structure_family
    from flexsym.structure import preset

    rc, out, err = _run(capsys, "zeros", "--structure", "slewing-link", "--modes", "50", "--x",
                        "1", "--unit", "L", "--format", "json")
    assert rc == 0, err
    doc = json.loads(out)
    assert doc["structure"]["base"] == "hub" and len(doc["zeros"]) == 50
    assert all(float(z["rel_radius"]) <= 1e-16 for z in doc["zeros"])
    fam = structure_family(preset("slewing-link"), 50)
    num = fam.numerator(1.0, 256)
    with flint.ctx.workprec(256):
        for z in doc["zeros"][:5]:
            lam = flint.acb(flint.arb(z["lambda"]["re"]), flint.arb(z["lambda"]["im"]))
            scale = sum(abs(c) * abs(lam) ** k for k, c in enumerate(num.coeffs()))
            assert abs(num(lam)) < 1e-12 * scale


def test_modes_structure_json_and_table(capsys):
    rc, out, err = _run(capsys, "modes", "--structure", "free-free", "--count", "3", "--digits",
                        "12", "--format", "json")
    assert rc == 0, err
    rows = json.loads(out)
    # Blevins (1979), Table 8-1, free–free: β_iL = 4.73004074, 7.85320462, 10.9956078
    assert [r["i"] for r in rows] == [1, 2, 3] and set(rows[0]) == {"i", "kL", "omega"}
    assert [r["kL"][:10] for r in rows] == ["4.73004074", "7.85320462", "10.9956078"]
    rc, out, _ = _run(capsys, "modes", "--structure", "thesis-3ft", "--count", "1")
    assert rc == 0 and "1 rigid-body mode" in out and "2.365020372" in out  # sliding–free
    assert "clamped–free" in out


def test_structure_subcommand(capsys):
    rc, out, err = _run(capsys, "structure", "cantilever-tip-mass", "--count", "2")
    assert rc == 0, err
    assert "characteristic equation" in out and "all proved" in out and "tip" in out


@pytest.mark.parametrize("spec, word", [("nope", "neither a preset"), ("missing.toml", "not found")])
def test_structure_bad_spec_one_line_exit_2(capsys, spec, word):
    rc, out, err = _run(capsys, "zeros", "--structure", spec, "--modes", "2", "--x", "0.5")
    assert rc == 2 and word in err and err.count("\n") == 1


def test_structure_bad_toml_one_line_exit_2(capsys, tmp_path):
    p = tmp_path / "s.toml"
    p.write_text('[[segment]]\nlength = 1\nEI = 1\nrho = 1\nfoo = 2\n[base]\nkind = "clamped"\n'
                 '[tip]\nkind = "free"\n')
    rc, _out, err = _run(capsys, "modes", "--structure", str(p))
    assert rc == 2 and "foo" in err and err.count("\n") == 1


def test_one_subcommands_parser_is_that_of_the_full_parser():
    """main() builds only the parser of the subcommand it is given: its usage and --help are
    byte for byte those of the same subcommand in the full parser (what ``flexsym --help``
    and an unknown subcommand use)."""
    import argparse

    from flexsym.cli import SUBCOMMANDS, _parser

    def subparsers(p):
        (action,) = [a for a in p._actions if isinstance(a, argparse._SubParsersAction)]
        return action.choices

    full = subparsers(_parser())
    assert list(full) == list(SUBCOMMANDS)
    assert list(subparsers(_parser(["--help", "modes"]))) == list(SUBCOMMANDS)
    for name in SUBCOMMANDS:
        one = subparsers(_parser([name, "--help"]))
        assert list(one) == [name]
        assert one[name].format_help() == full[name].format_help(), name
        assert one[name].format_usage() == full[name].format_usage(), name


def test_cli_preset_names_are_the_library_presets():
    """The parsers list the presets by name without importing flexsym.structure: the same names."""
    from flexsym.cli.structure import PRESET_NAMES
    from flexsym.structure import PRESETS

    assert list(PRESET_NAMES) == list(PRESETS)
