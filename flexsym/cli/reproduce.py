"""``flexsym reproduce``: check every registered claim and write the report."""
from __future__ import annotations

import argparse
import os
import shutil
import tempfile
from pathlib import Path

from ._common import CliError, progress_printer

__all__ = ["register"]


def _usable_cpus() -> int:
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # not on Linux
        return max(1, os.cpu_count() or 1)


def _jobs(text: str) -> int | str:
    """``--jobs`` value: a positive integer or ``auto``."""
    if text == "auto":
        return text
    try:
        n = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a positive integer or 'auto', got {text!r}")
    if n < 1:
        raise argparse.ArgumentTypeError(f"expected a positive integer or 'auto', got {n}")
    return n


def _cmd_reproduce(args: argparse.Namespace) -> int:
    from .. import claims as reg

    if args.only is not None and args.claim:
        raise CliError("give either --only CHAPTER or --claim ID, not both")
    try:
        selected = reg.select(only=args.only, claim_id=args.claim)
    except ValueError as exc:
        raise CliError(str(exc)) from None
    if args.list:
        for c in selected:
            print(f"{c.id:<28} {c.chapter:<5} {c.source:<40} {c.statement}")
        return 0
    out = _check_out(Path(args.out))
    stage = Path(tempfile.mkdtemp(prefix=".partial-", dir=out))
    try:
        results, extras = _run(args, reg, selected, stage)
        _publish(stage, out)
    except BaseException:  # Ctrl-C or a crash: the previous report in OUT stays as it was
        shutil.rmtree(stage, ignore_errors=True)
        raise
    counts = {}
    for r in results:
        counts[r.outcome.verdict.value] = counts.get(r.outcome.verdict.value, 0) + 1
    print(f"{len(results)} claims: " + ", ".join(f"{v} {k}" for k, v in sorted(counts.items())))
    print(f"wrote {out / 'claims.json'}, {out / 'report.md'} and {out / 'report.html'}")
    return 1 if counts.get("error") else 0


_ENTRIES = ("figures", "derivations", "notebooks", "claims.json", "report.md", "report.html")
"""What a run writes into OUT (anything else there is left alone)."""


def _check_out(out: Path) -> Path:
    """OUT exists or can be made, is a writable directory, and its entries can be replaced.

    Checked before any work starts, so a bad path costs no computing time.
    """
    if out.exists() and not out.is_dir():
        raise CliError(f"--out {out} exists and is not a directory")
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise CliError(f"--out {out}: cannot create the directory ({exc.strerror})") from None
    if not os.access(out, os.W_OK | os.X_OK):
        raise CliError(f"--out {out}: the directory is not writable")
    for name in _ENTRIES[:3]:
        if (out / name).exists() and not (out / name).is_dir():
            raise CliError(f"--out {out}: {out / name} exists and is not a directory")
    return out


def _previous_seconds(out: Path) -> dict[str, float]:
    """Per-claim seconds of the report already in ``out`` (empty if none or unreadable).

    Used only to order the work of this run: the longest claims start first.
    """
    import json

    try:
        doc = json.loads((out / "claims.json").read_text(encoding="utf-8"))
        return {str(c["id"]): float(c["seconds"]) for c in doc["claims"] if "seconds" in c}
    except (OSError, ValueError, KeyError, TypeError):
        return {}


def _artifact_jobs(reg, stage: Path, derivations: bool, notebooks: bool):
    """The derivations and notebooks as jobs of the claims' pool, and fixed status lines.

    Returns ``(slots, jobs)``: ``slots`` is the list of status lines in report order, a
    job's place holding its index into ``jobs``.
    """
    from ..report import artifacts as art

    slots: list = []
    jobs = []

    def add(job_id, func, *args):
        slots.append(len(jobs))
        jobs.append(reg.Job(job_id, func, args, art.EXPECTED_SECONDS.get(job_id, 10.0),
                            after=art.AFTER_CLAIMS.get(job_id, ())))

    if derivations:
        scripts = art.derivation_scripts()
        if scripts is None:
            slots.append("derivations: not found (flexsym is not run from a source checkout)")
        else:
            (stage / "derivations").mkdir(parents=True, exist_ok=True)
            for script in scripts:
                add(f"derivations/{script.stem}", art.build_derivation, script,
                    stage / "derivations")
    if notebooks:
        paths = art.notebook_paths()
        if paths is None:
            slots.append("notebooks: not found (flexsym is not run from a source checkout)")
        else:
            error, mathjax_url = art.prepare_notebooks(stage / "notebooks")
            if error is not None:
                slots.append(error)
            else:
                for path in paths:
                    add(f"notebooks/{path.stem}", art.execute_notebook_shared, path,
                        stage / "notebooks", mathjax_url)
                if mathjax_url is None:
                    slots.append(art.NO_MATHJAX)
    return slots, jobs


def _run(args, reg, selected, stage: Path):
    """Run the claims, derivations and notebooks (one pool) into the staging directory.

    The costliest tasks start first (expected seconds: the previous report in OUT, else
    :data:`flexsym.claims.EXPECTED_SECONDS` and
    :data:`flexsym.report.artifacts.EXPECTED_SECONDS`); nothing written depends on it.
    """
    from ..report import prerender, write_report
    from ..report.mathrender import seed_svg

    ctx = reg.ClaimContext(figure_dir=stage / "figures")
    progress = None if args.quiet else progress_printer(unit="task")
    full = args.only is None and args.claim is None
    slots, jobs_ = _artifact_jobs(reg, stage,
                                  args.derivations if args.derivations is not None else full,
                                  args.notebooks if args.notebooks is not None else full)
    tasks = len(selected) + len(jobs_)
    jobs = min(_usable_cpus(), tasks) if args.jobs == "auto" else args.jobs
    results, values = reg.run_all(selected, jobs_, ctx, progress=progress, jobs=max(1, jobs),
                                  costs=_previous_seconds(Path(args.out)),
                                  finish=(prerender, seed_svg))
    extras = [values[s] if isinstance(s, int) else s for s in slots]
    for line in extras:
        print(line)
    write_report(results, stage, timings=not args.no_timings, artifacts=extras)
    return results, extras


def _publish(stage: Path, out: Path) -> None:
    """Move the finished report from ``stage`` into ``out``, one rename per entry.

    The previous entries of a report are first moved aside (into the stage) and
    deleted only after every new entry is in place; a run that never gets
    here leaves OUT exactly as it was.  Entries this run did not produce (e.g.
    no notebooks for ``--only``) are removed from OUT, so OUT never mixes two
    runs.
    """
    old = stage / ".old"
    old.mkdir()
    for name in _ENTRIES:
        if (out / name).exists():
            os.replace(out / name, old / name)
    for name in _ENTRIES:
        if (stage / name).exists():
            os.replace(stage / name, out / name)
    shutil.rmtree(stage, ignore_errors=True)


def register(subparsers) -> None:
    sub = subparsers
    r = sub.add_parser("reproduce", help="check every registered claim and write the report")
    r.add_argument("--out", default="reproduce-out",
                   help="output directory (default reproduce-out)")
    r.add_argument("--list", action="store_true", help="print the ledger of claims and exit")
    r.add_argument("--only", metavar="CHAPTER", help="run one chapter, e.g. CH2")
    r.add_argument("--claim", metavar="ID", action="append",
                   help="run this claim (repeat for several)")
    r.add_argument("--quiet", action="store_true", help="no progress bar")
    r.add_argument("--jobs", type=_jobs, default="auto",
                   help="run claims, derivations and notebooks in N worker processes, the longest "
                        "first (default auto: one per usable CPU, "
                        f"here {_usable_cpus()}); the report does not depend on N")
    r.add_argument("--derivations", action=argparse.BooleanOptionalAction, default=None,
                   help="build derivations/*.tex (+ PDF) into OUT/derivations (default: full runs)")
    r.add_argument("--notebooks", action=argparse.BooleanOptionalAction, default=None,
                   help="execute notebooks/*.py to OUT/notebooks/*.html (default: full runs)")
    r.add_argument("--no-timings", action="store_true",
                   help="omit per-claim timings from claims.json (byte-identical reruns)")
    r.set_defaults(func=_cmd_reproduce)
