"""Tests of flexsym.study and ``flexsym study``: reproducible certified studies on Dask.

The table must be a function of the spec alone: the serial run, an in-process
``LocalCluster`` with one and with two workers, and a cluster reached by its scheduler
address (as ``--scheduler`` does) must write byte-identical files.  The certified
per-sample verdicts are cross-checked against float64 closed-loop eigenvalues where
those are trustworthy (spectral abscissa away from 0), and the Wilson interval against
published values.
"""
from __future__ import annotations

import math

import numpy as np
import pyarrow.parquet as pq
import pytest

from flexsym import study
from flexsym.cli import main
from flexsym.study import StudySpec, load_spec, run_study, wilson_interval

MODAL_MC = """
study = "monte-carlo"
seed = 11
samples = 90
chunk = 16
[plant]
kind = "modal"
frequencies = [0.0, 3.0, 9.0]
residues = [1.0, 1.5, -1.0]
damping = [0.02, 0.01]
[controller]
num = [1.0, 1.0]
den = [1.0, 8.0]
gain = 4.0
[perturbation]
frequency_pct = 35
damping = [0.0, 0.03]
gain_pct = 20
"""

BEAM_GRID = """
study = "grid"
seed = 5
chunk = 7
[plant]
kind = "beam"
length = 1.0
EI = 1.0
rho = 1.0
modes = 2
damping = 0.01
[controller]
num = [1.0, 2.0]
den = [1.0, 20.0]
gain = 20.0
[grid]
x = {start = 0.0, stop = 1.0, num = 6}
frequency_scale = [0.5, 0.8, 1.0, 1.5]
"""


@pytest.fixture(scope="module")
def mc_spec():
    return StudySpec.from_toml(MODAL_MC)


@pytest.fixture(scope="module")
def serial_mc(mc_spec):
    return run_study(mc_spec, serial=True)


def _bytes(res, path):
    res.write(path)
    return path.read_bytes()


# ---------------------------------------------------------------------------
# reproducibility: serial = 1 worker = 2 workers = a scheduler address
# ---------------------------------------------------------------------------
@pytest.mark.parametrize("n_workers", [1, 2])
def test_cluster_tables_are_byte_identical_to_serial(tmp_path, mc_spec, serial_mc, n_workers):
    from distributed import Client, LocalCluster

    ref = _bytes(serial_mc, tmp_path / "serial.parquet")
    grid = StudySpec.from_toml(BEAM_GRID)
    ref_grid = _bytes(run_study(grid, serial=True), tmp_path / "grid_serial.parquet")
    with LocalCluster(n_workers=n_workers, processes=False, threads_per_worker=1,
                      dashboard_address=":0") as cluster, Client(cluster) as client:
        assert len(client.scheduler_info()["workers"]) == n_workers
        got = _bytes(run_study(mc_spec, scheduler=client), tmp_path / "cluster.parquet")
        got_grid = _bytes(run_study(grid, scheduler=client), tmp_path / "grid.parquet")
    assert got == ref
    assert got_grid == ref_grid


def test_cli_runs_against_a_scheduler_address(tmp_path, serial_mc, capsys):
    """``--scheduler ADDR``: the address of a LocalCluster started here, as a user would."""
    from distributed import LocalCluster

    spec = tmp_path / "mc.toml"
    spec.write_text(MODAL_MC)
    ref = _bytes(serial_mc, tmp_path / "serial.parquet")
    out = tmp_path / "out.parquet"
    with LocalCluster(n_workers=2, processes=False, threads_per_worker=1,
                      dashboard_address=":0") as cluster:
        rc = main(["study", str(spec), "--scheduler", cluster.scheduler_address,
                   "--out", str(out), "--quiet"])
    assert rc == 0
    assert out.read_bytes() == ref
    text = capsys.readouterr().out
    s = serial_mc.summary
    assert f"certified stable: {s['stable']}, unstable: {s['unstable']}" in text
    assert "Wilson score interval" in text


def test_chunks_are_seeded_from_the_spec(mc_spec, serial_mc):
    """Chunk i draws from default_rng(SeedSequence(seed).spawn(n)[i]), in the documented
    order (per-mode frequency factors, damping, gain): rebuilt here independently."""
    t = serial_mc.table
    children = np.random.SeedSequence(mc_spec.seed).spawn(mc_spec.n_chunks)
    for i, child in enumerate(children):
        lo = i * mc_spec.chunk
        count = min(mc_spec.chunk, mc_spec.samples - lo)
        rng = np.random.default_rng(child)
        ff = 1 + rng.uniform(-0.35, 0.35, size=(count, 2))
        zz = rng.uniform(0.0, 0.03, size=(count, 2))
        gg = 1 + rng.uniform(-0.2, 0.2, size=count)
        sl = slice(lo, lo + count)
        for j in range(2):
            assert np.array_equal(np.asarray(t[f"frequency_factor_{j + 1}"])[sl], ff[:, j])
            assert np.array_equal(np.asarray(t[f"zeta_{j + 1}"])[sl], zz[:, j])
        assert np.array_equal(np.asarray(t["gain_factor"])[sl], gg)
    assert np.array_equal(np.asarray(t["sample"]), np.arange(mc_spec.samples))


def test_metadata_and_formats(tmp_path, mc_spec, serial_mc):
    p = serial_mc.write(tmp_path / "t.parquet")
    meta = pq.read_schema(p).metadata
    assert meta[b"flexsym.seed"] == b"11"
    assert meta[b"flexsym.spec"].decode() == MODAL_MC
    from flexsym import __version__

    assert meta[b"flexsym.version"].decode() == __version__
    back = pq.read_table(p)
    assert back.equals(serial_mc.table)
    c = serial_mc.write(tmp_path / "t.csv").read_text()
    lines = c.splitlines()
    assert lines[0] == f"# flexsym.version: {__version__}" and lines[1] == "# flexsym.seed: 11"
    assert [ln[len("# spec: "):] for ln in lines if ln.startswith("# spec: ")] == \
        MODAL_MC.splitlines()
    header = next(ln for ln in lines if not ln.startswith("#"))
    assert header.split(",")[0] == '"sample"'
    with pytest.raises(ValueError, match="unknown table format"):
        serial_mc.write(tmp_path / "t.xlsx")


# ---------------------------------------------------------------------------
# the certified verdicts
# ---------------------------------------------------------------------------
def _canonical(num, den):
    """Controllable canonical form of num/den (deg num ≤ deg den)."""
    den = np.asarray(den, float)
    num = np.concatenate([np.zeros(len(den) - len(num)), num]) / den[0]
    a = den / den[0]
    m = len(a) - 1
    Ac = np.zeros((m, m))
    Ac[0, :] = -a[1:]
    Ac[1:, :-1] = np.eye(m - 1)
    Bc = np.zeros((m, 1))
    Bc[0, 0] = 1.0
    Dc = np.array([[num[0]]])
    Cc = (num[1:] - num[0] * a[1:])[None, :]
    return Ac, Bc, Cc, Dc


def _closed_loop_abscissa(omega, zeta, K, num, den, gain):
    """max Re of the closed loop's eigenvalues: float64 state space, an independent route.

    Plant: states (q_i, q̇_i), q̈_i = −ω_i² q_i − 2ζ_iω_i q̇_i + K_i u, y = Σ q_i; the
    controller C = gain·num/den in controllable canonical form (python-control), u = −C y.
    """
    n = len(omega)
    A = np.zeros((2 * n, 2 * n))
    B = np.zeros((2 * n, 1))
    C = np.zeros((1, 2 * n))
    for i, (w, z, k) in enumerate(zip(omega, zeta, K)):
        A[2 * i, 2 * i + 1] = 1.0
        A[2 * i + 1, 2 * i], A[2 * i + 1, 2 * i + 1] = -w * w, -2 * z * w
        B[2 * i + 1, 0] = k
        C[0, 2 * i] = 1.0
    Ac, Bc, Cc, Dc = _canonical(np.multiply(gain, num), den)
    top = np.hstack([A - B @ Dc @ C, -B @ Cc])
    bottom = np.hstack([Bc @ C, Ac])
    return float(np.max(np.linalg.eigvals(np.vstack([top, bottom])).real))


def test_verdicts_agree_with_float64_eigenvalues(serial_mc):
    rows = serial_mc.table.to_pylist()
    checked = 0
    for r in rows:
        omega = [0.0, 3.0 * r["frequency_factor_1"], 9.0 * r["frequency_factor_2"]]
        zeta = [0.0, r["zeta_1"], r["zeta_2"]]
        a = _closed_loop_abscissa(omega, zeta, [1.0, 1.5, -1.0], [1.0, 1.0], [1.0, 8.0],
                                  4.0 * r["gain_factor"])
        if abs(a) > 1e-6:  # float64 eigenvalues decide the sign only away from the axis
            assert r["stable"] == (a < 0), r
            assert r["state"] in (0, 1) and (r["rhp"] == 0) == r["stable"]
            checked += 1
    assert checked >= 80
    s = serial_mc.summary
    assert 0 < s["stable"] < s["samples"]  # the spec is chosen to mix both verdicts


def test_grid_map(tmp_path):
    res = run_study(StudySpec.from_toml(BEAM_GRID), serial=True)
    t = res.table
    assert t.column_names == ["cell", "x", "frequency_scale", "rhp", "state", "stable"]
    x, f = np.asarray(t["x"]), np.asarray(t["frequency_scale"])
    assert np.array_equal(x, np.repeat(np.linspace(0, 1, 6), 4))
    assert np.array_equal(f, np.tile([0.5, 0.8, 1.0, 1.5], 6))
    # the cell at (x, f) is the loop of the beam built with EI scaled by f² (ω ∝ √EI)
    from flexsym.modal import ModalModel
    from flexsym.model import Beam, BeamModel

    for cell in (0, 9, 22):
        xc, fc = float(x[cell]), float(f[cell])
        G = ModalModel.from_beam_model(BeamModel(Beam(1.0, fc ** 2, 1.0), 2),
                                       [("displacement", xc)])
        a = _closed_loop_abscissa(G.frequencies, [0.0, 0.01, 0.01], G.residues(), [1.0, 2.0],
                                  [1.0, 20.0], 20.0)
        assert abs(a) > 1e-6 and bool(t["stable"][cell].as_py()) == (a < 0)


def test_a_root_at_zero_is_unstable_and_an_axis_pair_undecided():
    # velocity feedback cannot hold a rigid body: χ(0) = 0 exactly → unstable (rhp -1)
    spec = StudySpec.from_toml(MODAL_MC.replace('damping = [0.02, 0.01]',
                                                'damping = [0.02, 0.01]\nsensor = "velocity"'))
    res = run_study(spec, serial=True)
    assert res.summary["stable"] == 0 and res.summary["unstable"] == spec.samples
    assert set(np.asarray(res.table["rhp"]).tolist()) == {-1}
    # an undamped mode with zero residue is a hidden closed-loop pair ±jω: undecided
    text = MODAL_MC.replace("residues = [1.0, 1.5, -1.0]", "residues = [1.0, 0.0, 2.0]")
    text = text.replace("damping = [0.0, 0.03]\n", "").replace("damping = [0.02, 0.01]",
                                                               "damping = [0.0, 0.01]")
    res = run_study(StudySpec.from_toml(text), serial=True)
    assert res.summary["undecided"] == spec.samples
    assert res.summary["ci_low"] == 0.0


# ---------------------------------------------------------------------------
# the Wilson interval
# ---------------------------------------------------------------------------
# Newcombe, Statistics in Medicine 17 (1998) 857-872, Table II, method 3 (Wilson score
# without continuity correction), 95 %: examples (a)-(d)
NEWCOMBE = [
    (81, 263, 0.2553, 0.3662),
    (15, 148, 0.0624, 0.1605),
    (0, 20, 0.0000, 0.1611),
    (1, 29, 0.0061, 0.1718),
]


@pytest.mark.parametrize("k,n,lo,hi", NEWCOMBE)
def test_wilson_interval_newcombe(k, n, lo, hi):
    got = wilson_interval(k, n, 0.95)
    assert (round(got[0], 4), round(got[1], 4)) == (lo, hi)


def test_wilson_interval_properties():
    # symmetric under k -> n - k, and the score statistic equals z at both ends
    z = 2.5758293035489004  # 99 %
    for k, n in [(3, 10), (50, 100), (999, 1000)]:
        lo, hi = wilson_interval(k, n, 0.99)
        lo2, hi2 = wilson_interval(n - k, n, 0.99)
        assert math.isclose(lo, 1 - hi2, abs_tol=1e-15) and math.isclose(hi, 1 - lo2,
                                                                        abs_tol=1e-15)
        for p in (lo, hi):
            assert math.isclose(abs(k / n - p) / math.sqrt(p * (1 - p) / n), z, rel_tol=1e-12)
    assert wilson_interval(10, 10) [1] == 1.0 and wilson_interval(0, 10)[0] == 0.0
    for bad in [(5, 4, 0.95), (1, 0, 0.95), (1, 2, 1.0), (1, 2, 0.0), (-1, 2, 0.5)]:
        with pytest.raises(ValueError):
            wilson_interval(*bad)


# ---------------------------------------------------------------------------
# spec errors
# ---------------------------------------------------------------------------
@pytest.mark.parametrize("edit,message", [
    (("seed = 11", "seed = 11\nsamplez = 3"), "unknown key 'samplez'"),
    (("kind = \"modal\"", "kind = \"modal\"\nfoo = 1"), "unknown key 'plant.foo'"),
    (("gain = 4.0", "gain = 4.0\nzeros = [1]"), "unknown key 'controller.zeros'"),
    (("frequency_pct = 35", "frequency_pc = 35"), "unknown key 'perturbation.frequency_pc'"),
    (("study = \"monte-carlo\"", "study = \"sweep\""), "study must be one of"),
    (("kind = \"modal\"", "kind = \"fem\""), "plant.kind must be one of"),
    (("frequency_pct = 35", "frequency_pct = 150"), "perturbation.frequency_pct must lie"),
    (("damping = [0.0, 0.03]", "damping = [0.03, 0.0]"), "perturbation.damping must be"),
    (("residues = [1.0, 1.5, -1.0]", "residues = [1.0]"), "plant.residues 1"),
    (("damping = [0.02, 0.01]", "damping = [0.02]"), "plant.damping has 1 values"),
    (("samples = 90", "samples = 0"), "samples must be >= 1"),
    (("den = [1.0, 8.0]", "den = [0.0, 8.0]"), "leading coefficient"),
    (("num = [1.0, 1.0]", "num = [1.0, 1.0, 1.0, 1.0, 1.0]"), "improper"),
    (("seed = 11", "seed = 11\n[grid]\nx = [0.0]"), r"\[grid\] is only used"),
    (("seed = 11", "seed = \"eleven\""), "seed must be an integer"),
    (("[plant]", "[plant\n"), "not valid TOML"),
])
def test_spec_errors_name_the_key(edit, message):
    text = MODAL_MC.replace(*edit)
    assert text != MODAL_MC
    with pytest.raises(ValueError, match=message):
        run_study(StudySpec.from_toml(text), serial=True)


def test_grid_spec_errors():
    with pytest.raises(ValueError, match="grid over the sensor position needs"):
        StudySpec.from_toml(BEAM_GRID.replace('kind = "beam"', 'kind = "modal"')
                            .replace("length = 1.0\nEI = 1.0\nrho = 1.0\nmodes = 2\n",
                                     "frequencies = [0.0, 2.0]\nresidues = [1.0, 1.0]\n"))
    with pytest.raises(ValueError, match="grid.frequency_scale is missing"):
        StudySpec.from_toml(BEAM_GRID.replace("frequency_scale = [0.5, 0.8, 1.0, 1.5]", ""))
    with pytest.raises(ValueError, match="unknown key 'grid.x.step'"):
        StudySpec.from_toml(BEAM_GRID.replace("num = 6}", "num = 6, step = 2}"))
    with pytest.raises(ValueError, match="x must lie"):
        run_study(StudySpec.from_toml(BEAM_GRID.replace("stop = 1.0", "stop = 2.0")),
                  serial=True)


def test_cli_bad_input_exits_2_with_one_line(tmp_path, capsys):
    bad = tmp_path / "bad.toml"
    bad.write_text(MODAL_MC.replace("seed = 11", "seed = 11\ncolour = 1"))
    assert main(["study", str(bad), "--out", str(tmp_path / "t.parquet")]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "unknown key 'colour'" in err
    assert main(["study", str(tmp_path / "missing.toml")]) == 2
    assert "file not found" in capsys.readouterr().err
    good = tmp_path / "good.toml"
    good.write_text(MODAL_MC)
    assert main(["study", str(good), "--out", str(tmp_path / "t.txt")]) == 2
    assert main(["study", str(good), "--serial", "--workers", "2"]) == 2
    assert main(["study", str(good), "--out", str(tmp_path / "no" / "t.parquet")]) == 2
    assert not list(tmp_path.glob("*.parquet"))


def test_example_specs_parse():
    from pathlib import Path

    specs = sorted((Path(__file__).resolve().parents[1] / "examples" / "studies").glob("*.toml"))
    assert len(specs) >= 3
    kinds = {load_spec(p).study for p in specs}
    assert kinds == set(study.STUDY_KINDS)


def test_cli_writes_the_figure_and_json(tmp_path, capsys):
    import json

    spec = tmp_path / "grid.toml"
    spec.write_text(BEAM_GRID)
    out, fig = tmp_path / "g.csv", tmp_path / "g.png"
    rc = main(["study", str(spec), "--serial", "--out", str(out), "--plot", str(fig),
               "--format", "json", "--quiet"])
    assert rc == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["samples"] == 24 and doc["stable"] + doc["unstable"] + doc["undecided"] == 24
    assert fig.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert out.read_text().startswith("# flexsym.version: ")


MINIMAX = """
study = "minimax"
seed = 3
samples = 4
chunk = 2
[plant]
kind = "tf"
num = [1.0]
den = [1.0, 0.0, 0.0]
[weights]
kind = "double-integrator"
tau1 = 1.0
tau2 = 0.5
[starts]
low = -10.0
high = 10.0
max_nfev = 200
"""


def test_minimax_convergence_study(tmp_path):
    """Random starts of minimax_direct: the table is the same on a 2-worker cluster; every
    success reaches the optimum λ that the parametrized method finds from a good start."""
    from distributed import Client, LocalCluster

    from flexsym.minimax import double_integrator_weights, minimax_parametrized

    spec = StudySpec.from_toml(MINIMAX)
    res = run_study(spec, serial=True)
    with LocalCluster(n_workers=2, processes=False, threads_per_worker=1,
                      dashboard_address=":0") as cluster, Client(cluster) as client:
        other = run_study(spec, scheduler=client)
    assert _bytes(res, tmp_path / "a.parquet") == _bytes(other, tmp_path / "b.parquet")
    s = res.summary
    assert s["samples"] == 4 and s["success"] >= 1
    assert s["success"] == sum(r["converged"] and r["stable"] for r in res.table.to_pylist())
    ref = minimax_parametrized([1], [1, 0, 0], double_integrator_weights(1.0, 0.5),
                               [1.5, 1.0, 1.0, 1.5], form="quadratic")
    assert ref.converged and ref.stable
    for r in res.table.to_pylist():
        if r["success"]:
            assert math.isclose(r["lam"], ref.lam, rel_tol=1e-6)
        if not r["solved"]:
            assert r["lam"] is None


def test_minimax_spec_errors():
    with pytest.raises(ValueError, match="weights.kind must be one of"):
        StudySpec.from_toml(MINIMAX.replace('"double-integrator"', '"hinf"'))
    with pytest.raises(ValueError, match="unknown key 'weights.tau3'"):
        StudySpec.from_toml(MINIMAX.replace("tau2 = 0.5", "tau2 = 0.5\ntau3 = 1"))
    with pytest.raises(ValueError, match="needs a plant of kind 'tf'"):
        StudySpec.from_toml(MINIMAX.replace('kind = "tf"\nnum = [1.0]\nden = [1.0, 0.0, 0.0]',
                                            'kind = "modal"\nfrequencies = [0.0]\n'
                                            'residues = [1.0]'))
    with pytest.raises(ValueError, match=r"\[controller\] is not used"):
        StudySpec.from_toml(MINIMAX + "[controller]\nnum = [1.0]\nden = [1.0]\n")
    with pytest.raises(ValueError, match=r"\[weights\] is only used"):
        StudySpec.from_toml(MODAL_MC + "[weights]\nkind = \"flexible\"\n")


def test_ball_routh_agrees_with_exact_routh(monkeypatch, mc_spec, serial_mc, tmp_path):
    """The ball Routh array tried first decides exactly as the exact rational one: with the
    ball path made to give up on every sample, the table is the same, byte for byte."""
    import flint

    from flexsym.errors import CertificationError

    exact_calls = []
    real = study.routh_count

    def exact_only(coefficients, prec=128):
        if any(isinstance(c, flint.arb) for c in coefficients):
            raise CertificationError("forced: the ball array gives up")
        exact_calls.append(1)
        return real(coefficients)

    monkeypatch.setattr(study, "routh_count", exact_only)
    forced = run_study(mc_spec, serial=True)
    assert len(exact_calls) >= mc_spec.samples
    assert _bytes(forced, tmp_path / "exact.parquet") == _bytes(serial_mc, tmp_path / "b.parquet")
