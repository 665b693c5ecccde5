#!/usr/bin/env python3
"""Benchmark: targets 2–5 of issue 16 — many modes, the report, start-up, the default test run.

One run measures, each with the machine's load (``os.getloadavg``) before and after:

target 2  ``flexsym modes --count 10000 --digits 40 --format json``: wall-clock and CPU time
          of the command, and whether its output is byte-identical to the output recorded
          before :func:`flexsym.modes.mode_constants` replaced the per-mode loop (the sha256
          that ``tests/test_modes.py`` pins too);
target 3  ``flexsym reproduce`` (every claim, the derivations and the notebooks, in the
          default 2 worker processes): wall-clock and CPU time (the workers and notebook
          kernels included), the verdicts counted and compared with
          ``tests/expected_verdicts.json`` (run it with ``--reproduce``: it takes minutes);
target 4  start-up of ``flexsym zeros --modes 5 --x 0.5`` and ``flexsym modes --count 5``:
          each command is run ``--repeat`` times (hyperfine-like: the minimum and the median
          are printed), and split into the bare interpreter (``python -c pass``), importing
          ``flexsym.cli`` and building its parser (measured inside a fresh interpreter), and the
          rest (the command's own imports and work); whether SymPy, matplotlib, SciPy, slycot
          or python-control were imported by the command is reported;
target 5  ``python3 -m pytest -m "not slow"``: wall-clock time, the summary line and the
          slowest tests (skip it with ``--skip-tests``).

The targets (≤ 1 s, ≤ 2 min, ≤ 0.3 s, ≤ 3 min) are printed beside the numbers as PASS/MISS;
nothing is asserted.  The targets are wall-clock times on a quiet machine; timings are
wall-clock (``time.perf_counter``) and CPU, the child processes' user + system time
(``resource.getrusage``, which counts the grandchildren they waited for).  On a machine shared
with other jobs the wall-clock numbers grow while the CPU numbers hardly move, so both are
judged: a single-threaded command whose CPU time meets the target meets it on a quiet machine
up to the interpreter's start (for ``reproduce``, which runs 2 processes, CPU/2 is the bound a
perfectly balanced quiet run approaches).  The load average before and after each part is
printed.

``--root DIR`` measures another checkout (its ``flexsym`` is put first on ``PYTHONPATH`` and
the commands run as ``python -m flexsym.cli`` there), e.g. the revision before a change.

Run ``python benchmarks/speed.py`` (about 3–4 min, most of it the test run),
``--skip-tests`` for the command lines only (~15 s), ``--reproduce`` to add target 3
(2–4 min more), ``--json FILE`` to keep the numbers.
"""
from __future__ import annotations

import argparse
import datetime
import hashlib
import json
import os
import platform
import re
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

MODES_ARGS = ["modes", "--count", "10000", "--digits", "40", "--format", "json"]
MODES_SHA256 = "ceb2434445760a6f3644f6a9f14dea3859d5f031fdb8fae52233f7f593748cae"
"""sha256 of that command's output before the batch path (tests/test_modes.py pins it too)."""
STARTUP_ARGS = {"zeros --modes 5 --x 0.5": ["zeros", "--modes", "5", "--x", "0.5"],
                "modes --count 5": ["modes", "--count", "5"]}
HEAVY = ("sympy", "matplotlib", "scipy", "slycot", "control")

TARGET_MODES_S = 1.0
TARGET_REPRODUCE_S = 120.0
TARGET_STARTUP_S = 0.3
TARGET_TESTS_S = 180.0
REPRODUCE_ARGS = ["reproduce", "--quiet"]


def _load() -> list[float]:
    return [round(v, 2) for v in os.getloadavg()]


_PYCACHE: list[str] = []
"""A private bytecode cache for the children when the environment forbids writing one."""


def _env(root: Path) -> dict[str, str]:
    env = dict(os.environ)
    old = env.get("PYTHONPATH")
    env["PYTHONPATH"] = str(root) + (os.pathsep + old if old else "")
    if _PYCACHE:  # PYTHONDONTWRITEBYTECODE is set here: cache in a temporary directory instead
        env.pop("PYTHONDONTWRITEBYTECODE", None)
        env["PYTHONPYCACHEPREFIX"] = _PYCACHE[0]
    return env


def _run(cmd: list[str], root: Path, **kw) -> tuple[subprocess.CompletedProcess, float, float]:
    """Run ``cmd`` in ``root``; (result, wall seconds, child CPU seconds)."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    res = subprocess.run(cmd, cwd=root, env=_env(root), capture_output=True, check=False, **kw)
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return res, wall, cpu


def _flexsym(args: list[str]) -> list[str]:
    return [sys.executable, "-m", "flexsym.cli", *args]


def _revision(root: Path) -> str:
    try:
        rev = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=root, text=True,
                             capture_output=True, check=True).stdout.strip()
        dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], cwd=root,
                               text=True, capture_output=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown (not a git checkout)"
    return rev + (" + uncommitted changes" if dirty else "")


def _versions() -> str:
    from importlib import metadata

    parts = [f"python {platform.python_version()}"]
    for dist in ("numpy", "mpmath", "python-flint", "sympy", "pytest", "hypothesis"):
        try:
            parts.append(f"{dist} {metadata.version(dist)}")
        except metadata.PackageNotFoundError:
            parts.append(f"{dist} absent")
    return ", ".join(parts)


def _verdict(value: float, target: float) -> str:
    return "PASS" if value <= target else "MISS"


def _judged(wall: float, cpu: float, target: float, workers: int = 1) -> str:
    """``target <= T s: wall PASS/MISS, cpu PASS/MISS`` (CPU divided among ``workers``)."""
    per = f"cpu/{workers}" if workers > 1 else "cpu"
    return (f"[target <= {target:g} s: wall {_verdict(wall, target)}, "
            f"{per} {_verdict(cpu / workers, target)}]")


def bench_modes(root: Path) -> dict:
    load0 = _load()
    res, wall, cpu = _run(_flexsym(MODES_ARGS), root)
    digest = hashlib.sha256(res.stdout).hexdigest()
    return {"command": "flexsym " + " ".join(MODES_ARGS), "returncode": res.returncode,
            "wall_s": wall, "cpu_s": cpu, "identical": digest == MODES_SHA256,
            "sha256": digest, "load_before": load0, "load_after": _load()}


_PROBE = """
import sys, time
t0, c0 = time.perf_counter(), time.process_time()
import flexsym.cli
parser = flexsym.cli._parser()
parser.parse_args(sys.argv[1:])
print(time.perf_counter() - t0, time.process_time() - c0)
"""

_HEAVY_PROBE = """
import sys
import flexsym.cli
try:
    flexsym.cli.main(sys.argv[1:])
finally:
    print(*[m for m in {heavy!r} if m in sys.modules], file=sys.stderr)
"""


def _stats(values: list[float]) -> dict:
    return {"min": min(values), "median": statistics.median(values)}


def bench_startup(root: Path, repeat: int) -> dict:
    out: dict = {"load_before": _load()}
    bare = [_run([sys.executable, "-c", "pass"], root)[1:] for _ in range(repeat)]
    out["interpreter_s"] = _stats([w for w, _c in bare])
    out["interpreter_cpu_s"] = _stats([c for _w, c in bare])
    for name, args in STARTUP_ARGS.items():
        walls, cpus, parse, parse_cpu = [], [], [], []
        for _ in range(repeat):
            res, wall, cpu = _run(_flexsym(args), root)
            walls.append(wall)
            cpus.append(cpu)
            probe, _w, _c = _run([sys.executable, "-c", _PROBE, *args], root, text=True)
            w, c = (probe.stdout.split() + ["nan", "nan"])[:2]
            parse.append(float(w))
            parse_cpu.append(float(c))
        heavy, _w, _c = _run([sys.executable, "-c", _HEAVY_PROBE.format(heavy=HEAVY), *args],
                             root, text=True)
        out[name] = {
            "returncode": res.returncode,
            "wall_s": _stats(walls),
            "cpu_s": _stats(cpus),
            "import_and_parser_s": _stats(parse),
            "import_and_parser_cpu_s": _stats(parse_cpu),
            # the probe prints the heavy modules it saw as the last line of stderr
            "heavy_imports": (heavy.stderr.strip().splitlines() or [""])[-1].split(),
        }
    out["load_after"] = _load()
    return out


def bench_reproduce(root: Path) -> dict:
    """Target 3: a full ``flexsym reproduce`` into a fresh directory; verdicts vs the pins."""
    expected = json.loads((root / "tests" / "expected_verdicts.json").read_text(encoding="utf-8"))
    load0 = _load()
    with tempfile.TemporaryDirectory(prefix="flexsym-speed-") as tmp:
        out = Path(tmp) / "report"
        res, wall, cpu = _run(_flexsym([*REPRODUCE_ARGS, "--out", str(out)]), root, text=True)
        try:
            doc = json.loads((out / "claims.json").read_text(encoding="utf-8"))
        except (OSError, ValueError):
            doc = {"claims": []}
    got = {c["id"]: c["verdict"] for c in doc["claims"]}
    moved = sorted(cid for cid in set(got) | set(expected) if got.get(cid) != expected.get(cid))
    slowest = sorted(((c.get("seconds", 0.0), c["id"]) for c in doc["claims"]), reverse=True)[:8]
    lines = res.stdout.strip().splitlines()
    return {"command": "flexsym " + " ".join(REPRODUCE_ARGS) + " --out TMP",
            "returncode": res.returncode, "wall_s": wall, "cpu_s": cpu,
            "summary": next((ln for ln in lines if " claims: " in ln), ""),
            "artifacts": [ln for ln in lines if ln.startswith(("ch", "notebooks", "derivations"))],
            "claims": len(got), "verdicts_moved": moved,
            "slowest_claims": [[cid, secs] for secs, cid in slowest],
            "load_before": load0, "load_after": _load()}


def bench_tests(root: Path) -> dict:
    load0 = _load()
    cmd = [sys.executable, "-m", "pytest", "-m", "not slow", "-q", "-p", "no:cacheprovider",
           "--durations=15"]
    res, wall, cpu = _run(cmd, root, text=True)
    lines = res.stdout.strip().splitlines()
    summary = lines[-1] if lines else ""
    slowest = [ln.strip() for ln in lines if re.match(r"^\s*\d+\.\d+s (call|setup|teardown)", ln)]
    return {"command": "python3 -m pytest -m 'not slow'", "returncode": res.returncode,
            "wall_s": wall, "cpu_s": cpu, "summary": summary, "slowest": slowest,
            "load_before": load0, "load_after": _load()}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--root", type=Path, default=ROOT,
                    help="checkout to measure (default: this one)")
    ap.add_argument("--repeat", type=int, default=5, help="runs of each start-up command (5)")
    ap.add_argument("--skip-tests", action="store_true", help="do not run the test suite")
    ap.add_argument("--reproduce", action="store_true",
                    help="also time a full `flexsym reproduce` (target 3; minutes)")
    ap.add_argument("--json", type=Path, help="also write the numbers to this file")
    args = ap.parse_args(argv)
    root = args.root.resolve()

    result: dict = {"date": datetime.date.today().isoformat(), "root": str(root),
                    "revision": _revision(root), "versions": _versions(),
                    "bytecode": "cached in a temporary PYTHONPYCACHEPREFIX (the environment sets "
                    "PYTHONDONTWRITEBYTECODE)" if os.environ.get("PYTHONDONTWRITEBYTECODE")
                    else "cached as usual",
                    "cpu_count": os.cpu_count(), "load_at_start": _load()}
    if os.environ.get("PYTHONDONTWRITEBYTECODE"):
        # an installed package runs from bytecode compiled once (by pip, or by its first run);
        # without a cache every run below would compile flexsym's modules again (~40 ms each
        # start-up, measured 2026-12-15)
        _PYCACHE.append(tempfile.mkdtemp(prefix="flexsym-speed-pyc-"))
    try:
        # warm the bytecode caches so that no run below pays for compiling
        _run(_flexsym(["modes", "--count", "1"]), root)
        for startup_args in STARTUP_ARGS.values():
            _run(_flexsym(startup_args), root)
        result["modes"] = bench_modes(root)
        result["reproduce"] = bench_reproduce(root) if args.reproduce else None
        result["startup"] = bench_startup(root, args.repeat)
        result["tests"] = None if args.skip_tests else bench_tests(root)
    finally:
        for d in _PYCACHE:
            shutil.rmtree(d, ignore_errors=True)
    result["load_at_end"] = _load()

    r = result
    print(f"flexsym speed benchmark (issue 16, targets 2-5) — {r['date']}")
    print(f"checkout {r['root']} at {r['revision']}")
    print(f"{r['versions']}; os.cpu_count() = {r['cpu_count']}; bytecode {r['bytecode']}")
    print(f"load average (1, 5, 15 min) at start {r['load_at_start']}, at end {r['load_at_end']}"
          " (wall-clock times grow with other load; CPU times hardly do)")
    print()
    m = r["modes"]
    print("target 2: " + m["command"])
    print(f"  wall {m['wall_s']:.2f} s, cpu {m['cpu_s']:.2f} s, exit {m['returncode']}; output "
          f"{'byte-identical to the recorded one' if m['identical'] else 'DIFFERS: ' + m['sha256']}"
          f"; load {m['load_before']} -> {m['load_after']}   "
          + _judged(m['wall_s'], m['cpu_s'], TARGET_MODES_S))
    print()
    p = r["reproduce"]
    if p is None:
        print("target 3: skipped (no --reproduce)")
    else:
        ok = "every verdict as pinned" if not p["verdicts_moved"] else \
            f"VERDICTS MOVED: {', '.join(p['verdicts_moved'])}"
        print(f"target 3: {p['command']}")
        print(f"  wall {p['wall_s']:.1f} s ({p['wall_s'] / 60:.2f} min), cpu {p['cpu_s']:.1f} s "
              f"(cpu/2 {p['cpu_s'] / 2:.1f} s), exit {p['returncode']}: {p['summary']}; {ok}; "
              f"load {p['load_before']} -> {p['load_after']}   "
              + _judged(p['wall_s'], p['cpu_s'], TARGET_REPRODUCE_S, workers=2))
        print("  slowest claims [s, wall inside a worker]: " + ", ".join(
            f"{cid} {secs:.1f}" for cid, secs in p["slowest_claims"]))
        bad = [a for a in p["artifacts"] if "FAIL" in a or "ERROR" in a]
        print(f"  derivations and notebooks: {len(p['artifacts'])} status lines"
              + (f", NOT ALL PASSED: {bad}" if bad else ", all pass / executed"))
    print()
    s = r["startup"]
    print(f"target 4: start-up, {args.repeat} runs each (min / median); bare interpreter "
          f"wall {s['interpreter_s']['min']:.3f} / {s['interpreter_s']['median']:.3f} s, cpu "
          f"{s['interpreter_cpu_s']['min']:.3f} / {s['interpreter_cpu_s']['median']:.3f} s; "
          f"load {s['load_before']} -> {s['load_after']}")
    print(f"  {'command':<28} {'wall [s]':>15} {'cpu [s]':>15} {'import+parser wall/cpu':>23}"
          "  heavy imports")
    for name in STARTUP_ARGS:
        c = s[name]
        heavy = ", ".join(c["heavy_imports"]) or "none"
        print(f"  flexsym {name:<20} {c['wall_s']['min']:7.3f} /{c['wall_s']['median']:6.3f} "
              f"{c['cpu_s']['min']:7.3f} /{c['cpu_s']['median']:6.3f} "
              f"{c['import_and_parser_s']['min']:11.3f} /{c['import_and_parser_cpu_s']['min']:6.3f}"
              f"      {heavy}   (min) "
              + _judged(c['wall_s']['min'], c['cpu_s']['min'], TARGET_STARTUP_S))
    print("  import+parser: importing flexsym.cli and building its parser, inside the "
          "interpreter (min over the runs)")
    print()
    t = r["tests"]
    if t is None:
        print("target 5: skipped (--skip-tests)")
    else:
        print(f"target 5: {t['command']}")
        print(f"  wall {t['wall_s']:.1f} s ({t['wall_s'] / 60:.2f} min), cpu {t['cpu_s']:.1f} s, "
              f"exit {t['returncode']}: {t['summary']}; load {t['load_before']} -> "
              f"{t['load_after']}   " + _judged(t['wall_s'], t['cpu_s'], TARGET_TESTS_S))
        print("  slowest:")
        for ln in t["slowest"]:
            print("    " + ln)
    if args.json:
        args.json.write_text(json.dumps(result, indent=1) + "\n", encoding="utf-8")
    return 0


if __name__ == "__main__":
    sys.exit(main())
