"""Fuzz suite: every subcommand and the main public functions under valid, boundary and bad input.

Hypothesis draws command lines option by option (valid, boundary and invalid values,
output paths that exist, are missing or are directories) and runs them in-process
through :func:`flexsym.cli.main`.  The contract:

* the exit status is 0 or 2 (argparse's own errors exit 2 as well), never a traceback;
* an error is one line on stderr naming the option or the limit;
* sizes beyond the documented limits are refused *before* any computation — checked
  structurally: the work functions are replaced by ones that fail if reached.

The accepted sizes stay small (a few modes, a few points) so the default run is quick;
the ``slow`` step runs the same strategies with a larger budget.  The API fuzz feeds the
main public functions wrong types, NaN, inf, empty arrays and complex numbers: they raise
``ValueError`` or ``TypeError`` (or return finite, certified results), nothing else.
"""
from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import HealthCheck, event, given, settings
from hypothesis import strategies as st

from flexsym.cli import main
from flexsym.errors import FlexsymError
from flexsym.thesis import beam_3ft

BEAM = beam_3ft()
CLI_FAST = settings(max_examples=10, deadline=None,
                    suppress_health_check=[HealthCheck.function_scoped_fixture,
                                           HealthCheck.too_slow])
FAST = settings(max_examples=25, deadline=None,
                suppress_health_check=[HealthCheck.function_scoped_fixture,
                                       HealthCheck.too_slow])
BIG = settings(max_examples=200, deadline=None,
               suppress_health_check=[HealthCheck.function_scoped_fixture,
                                      HealthCheck.too_slow])

junk = st.sampled_from(["x", "", "nan", "inf", "-inf", "1e400", "0x10", "1,2", "--", "é", "1j"])
floats = st.one_of(st.floats(allow_nan=True, allow_infinity=True).map(repr), junk)


def mostly(valid, bad):
    """Valid values three times in four: the runs get past validation into the work."""
    return st.one_of(valid, valid, valid, bad)


def small_int(lo, hi):
    """Mostly valid small integers, sometimes the boundaries and bad values."""
    return mostly(st.integers(lo, hi).map(str),
                  st.one_of(st.sampled_from([str(lo - 1), "0", "-1"]), junk))


def opt(name, values):
    """``[name, value]`` or nothing."""
    return st.one_of(st.just([]), values.map(lambda v: [name, v]))


def req(name, values):
    """A required option: present three times in four."""
    v = values.map(lambda v: [name, v])
    return st.one_of(v, v, v, st.just([]))


def flag(name):
    return st.one_of(st.just([]), st.just([name]))


def argv_for(command, *parts):
    return st.tuples(*parts).map(lambda ps: [command] + [a for p in ps for a in p])


position = mostly(st.floats(0, 3).map(repr), st.one_of(st.floats(-1, 4).map(repr), floats))
unit = mostly(st.sampled_from(["ft", "L"]), st.sampled_from(["m", "furlong"]))
fmt = mostly(st.sampled_from(["json", "table"]), st.just("xml"))
user_beam = st.one_of(st.just([]), st.tuples(
    opt("--length", st.one_of(st.floats(0.5, 5).map(repr), floats)),
    opt("--EI", st.one_of(st.floats(0.1, 10).map(repr), floats)),
    opt("--rho", st.one_of(st.floats(0.1, 10).map(repr), floats))).map(
        lambda ps: [a for p in ps for a in p]))

COMMANDS = {
    "modes": argv_for("modes", opt("--count", small_int(1, 5)), opt("--start", small_int(1, 50)),
                      opt("--digits", small_int(1, 30)), opt("--format", fmt), flag("--quiet")),
    "zeros": argv_for("zeros", req("--modes", small_int(1, 4)), req("--x", position),
                      opt("--unit", unit), opt("--digits", small_int(1, 25)),
                      opt("--format", fmt), user_beam),
    "loci": argv_for("loci", req("--modes", small_int(1, 2)), opt("--points", small_int(2, 4)),
                     opt("--format", fmt), opt("--plane", st.sampled_from(["s", "lambda", "z"])),
                     st.just(["--quiet"]), user_beam),
    "leadlag": argv_for("leadlag", opt("--modes", small_int(1, 3)), opt("--x", position),
                        opt("--unit", unit), opt("--Kh", mostly(st.floats(1, 1e6).map(repr),
                                                                 floats)),
                        opt("--scale", mostly(st.floats(0.5, 2).map(repr), floats)),
                        opt("--format", fmt)),
    "minimax": argv_for("minimax", req("--example", st.sampled_from(["3.3", "3.4", "9.9"])),
                        opt("--num", st.sampled_from(["1", "0.0121 0 0.0807", "x", ""])),
                        opt("--den", st.sampled_from(["1 0 0", "1 0 17.24 0 0", "1 1 1", "0"])),
                        req("--tau1", mostly(st.floats(0.1, 2).map(repr), floats)),
                        req("--tau2", mostly(st.floats(0.05, 1).map(repr), floats)),
                        st.just(["--starts", "2"]), opt("--seed", small_int(0, 5)),
                        opt("--format", fmt)),
    "placement": argv_for("placement", opt("--example", st.sampled_from(["4.2", "4.1"])),
                          req("--eigenvalues", mostly(st.just("-1,-1.5,-2,-3"),
                                                      st.sampled_from(["-1,-2", "x"]))),
                          opt("--sensors", st.sampled_from(["position,rate", "rate", "pos", ""])),
                          opt("--grid", small_int(2, 4)), opt("--modes", small_int(1, 2)),
                          opt("--eval-modes", small_int(1, 3)), opt("--format", fmt),
                          st.just(["--quiet"])),
    "reproduce": argv_for("reproduce", st.just(["--list"]),
                          opt("--only", st.sampled_from(["CH2", "CH9", "ch2"])),
                          opt("--claim", st.sampled_from(["ch2.k_values", "nope"])),
                          opt("--jobs", st.sampled_from(["1", "0", "auto", "x"]))),
}


def _check_contract(argv, capsys):
    try:
        rc = main(argv)
    except SystemExit as exc:  # argparse: bad option syntax or --help
        rc = exc.code
    out, err = capsys.readouterr()
    assert "Traceback" not in err, (argv, err)
    assert rc in (0, 2), (argv, rc, err)
    if rc == 2:
        lines = [ln for ln in err.splitlines() if ln.strip()]
        assert len(lines) == 1 and "error" in lines[0], (argv, err)
    return rc


@pytest.mark.parametrize("command", sorted(COMMANDS))
@CLI_FAST
@given(data=st.data())
def test_cli_fuzz(command, data, capsys):
    argv = data.draw(COMMANDS[command])
    event(f"exit {_check_contract(argv, capsys)}")


@pytest.mark.slow
@pytest.mark.parametrize("command", sorted(COMMANDS))
@BIG
@given(data=st.data())
def test_cli_fuzz_large_budget(command, data, capsys):
    argv = data.draw(COMMANDS[command])
    _check_contract(argv, capsys)


# -- beyond the limits: refused before any computation ----------------------------------------

OVER = {
    "modes": ["modes", "--count", "200000"],
    "modes-digits": ["modes", "--digits", "5000"],
    "zeros": ["zeros", "--modes", "401", "--x", "0.5"],
    "zeros-digits": ["zeros", "--modes", "3", "--x", "0.5", "--digits", "1001"],
    "loci": ["loci", "--modes", "101"],
    "loci-points": ["loci", "--modes", "2", "--points", "20001"],
    "placement-eval": ["placement", "--eval-modes", "101", "--eigenvalues=-1,-2,-3,-4"],
    "placement-grid": ["placement", "--grid", "400", "--eigenvalues=-1,-2,-3,-4"],
    "placement-sensors": ["placement", "--sensors", "rate,rate,rate,rate",
                          "--eigenvalues=-1,-2,-3,-4"],
    "minimax-starts": ["minimax", "--example", "3.2", "--tau1", "1", "--tau2", "1",
                       "--starts", "1001"],
    "minimax-tau": ["minimax", "--example", "3.2", "--tau1", "1e4", "--tau2", "1"],
    "minimax-degree": ["minimax", "--num", "1", "--den", " ".join(["1"] * 22), "--tau1", "1",
                       "--tau2", "1"],
}


@pytest.fixture
def no_work(monkeypatch):
    """Replace the work functions of every subcommand by ones that fail if reached."""
    import flexsym.loci
    import flexsym.minimax
    import flexsym.modes
    import flexsym.placement
    import flexsym.zeros

    def boom(*a, **k):
        raise AssertionError("computation started before the limits were checked")

    for mod, name in ((flexsym.zeros, "zeros"), (flexsym.zeros, "poles"),
                      (flexsym.loci, "track_loci"), (flexsym.modes, "kL"),
                      (flexsym.placement, "optimal_sensor_placement"),
                      (flexsym.placement, "beam_placement_problem"),
                      (flexsym.minimax, "minimax_design")):
        monkeypatch.setattr(mod, name, boom)


@pytest.mark.parametrize("name", sorted(OVER))
def test_sizes_beyond_limits_are_refused_before_work(name, no_work, capsys):
    rc = _check_contract(OVER[name], capsys)
    assert rc == 2


@FAST
@given(n=st.integers(401, 10**12))
def test_any_oversized_zeros_request_is_refused(n, no_work, capsys):
    assert _check_contract(["zeros", "--modes", str(n), "--x", "0.5"], capsys) == 2


# -- API fuzz -----------------------------------------------------------------------------------

bad_values = st.one_of(
    st.none(), st.booleans(), st.text(max_size=3), st.complex_numbers(),
    st.sampled_from([math.nan, math.inf, -math.inf, -1.0, 0.0, 1e308, -0.0]),
    st.lists(st.floats(), max_size=3), st.just(np.array([])), st.just(np.array([np.nan])),
    st.integers(-10, 10), st.floats(-10, 10))

ALLOWED = (ValueError, TypeError, FlexsymError, OverflowError)


def _api_contract(fn, *args, **kw):
    try:
        out = fn(*args, **kw)
    except ALLOWED:
        return None
    return out


@FAST
@given(n=bad_values, x=bad_values)
def test_api_zeros(n, x):
    from flexsym.zeros import zeros

    zs = _api_contract(zeros, BEAM, n, x)
    if zs is not None:  # accepted: a certified, finite result
        assert np.isfinite(zs.lam).all() and zs.max_rel_radius <= 1e-12


@FAST
@given(i=bad_values, digits=bad_values)
def test_api_modes(i, digits):
    from flexsym.modes import Phi, kL, mode_shape

    for fn, args in ((kL, (i, digits)), (Phi, (i, digits)), (mode_shape, (i, digits))):
        out = _api_contract(fn, *args)
        if out is not None:
            assert np.all(np.isfinite(np.asarray(out, dtype=float)))


@FAST
@given(length=bad_values, EI=bad_values, rho=bad_values)
def test_api_beam(length, EI, rho):
    from flexsym.model import Beam

    b = _api_contract(Beam, length=length, EI=EI, rho=rho)
    if b is not None:
        assert b.length > 0 and b.EI > 0 and b.rho > 0


@FAST
@given(omega2=st.lists(st.one_of(st.floats(), st.floats(0.1, 100)), max_size=4),
       K=st.lists(st.one_of(st.floats(), st.floats(-1, 1)), max_size=4))
def test_api_secular_zeros(omega2, K):
    from flexsym.zeros import secular_zeros

    zs = _api_contract(secular_zeros, omega2, K)
    if zs is not None:
        assert np.isfinite(zs.lam).all()


@FAST
@given(n=bad_values, x=bad_values, digits=st.one_of(st.none(), bad_values))
def test_api_polynomials(n, x, digits):
    from flexsym.model import BeamModel

    m = _api_contract(BeamModel, BEAM, n)
    if m is not None and m.n_modes <= 6:
        out = _api_contract(m.polynomials, x, digits=digits)
        if out is not None:
            assert all(np.isfinite(float(c)) for c in out[0] + out[1])


@FAST
@given(points=bad_values)
def test_api_track_loci_points(points):
    from flexsym.loci import track_loci

    out = _api_contract(track_loci, BEAM, 1, points=points, events=False)
    if out is not None:
        assert np.isfinite(out.lam).all()
