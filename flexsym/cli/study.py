"""``flexsym study SPEC.toml``: Monte Carlo and grid stability studies on Dask.

By default the chunks of the study run on a ``distributed.LocalCluster`` on this
machine (one worker per usable core); ``--scheduler tcp://HOST:PORT`` sends them to an
existing Dask cluster instead, ``--serial`` runs them in this process.  The table is
the same in every case (each chunk is seeded from the spec).  The work is done by
:func:`flexsym.study.run_study`; this module parses, prints and plots.
"""
from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from ._common import CliError, output_file, progress_printer

__all__ = ["register"]

MAX_WORKERS = 256


def _fmt(v: float) -> str:
    return f"{v:.4f}"


def _summary_lines(res) -> list[str]:
    s = res.summary
    lines = [f"study: {s['study']}, seed {s['seed']}, {s['samples']} "
             f"{'cells' if s['study'] == 'grid' else 'samples'} in {res.spec.n_chunks} tasks"]
    lines.append(f"certified stable: {s['stable']}, unstable: {s['unstable']}, "
                 f"undecided: {s['undecided']}  (certified Routh–Hurwitz per sample)")
    if s["study"] == "minimax":
        lines.append(f"starts solved: {s['solved']}, converged (equalizer certificate): "
                     f"{s['converged']}, converged and certified stable: {s['success']}")
        lines.append(f"fraction converged to a stable equalizer: {_fmt(s['fraction_success'])}, "
                     f"{100 * s['confidence']:g} % Wilson score interval "
                     f"[{_fmt(s['ci_low'])}, {_fmt(s['ci_high'])}]")
    if s["study"] == "monte-carlo":
        lines.append(f"nominal loop: {'stable' if s['nominal_stable'] else 'not stable'}")
        lines.append(f"fraction stable: {_fmt(s['fraction_stable'])}, "
                     f"{100 * s['confidence']:g} % Wilson score interval "
                     f"[{_fmt(s['ci_low'])}, {_fmt(s['ci_high'])}]")
    return lines


def _plot(res, path: Path) -> None:
    import numpy as np

    from ..plots import study_histogram_plot, study_map_plot

    t = res.table
    if res.summary["study"] == "grid":
        xs, fs = res.spec.grid["x"], res.spec.grid["frequency_scale"]
        state = np.asarray(t["state"]).reshape(len(xs), len(fs))
        log = min(fs) > 0 and max(fs) / min(fs) > 4
        fig = study_map_plot(xs, fs, state, xlabel="sensor position x",
                             ylabel="frequency scale f", logy=log,
                             title="certified stability (Routh–Hurwitz per cell)")
    elif res.summary["study"] == "minimax":
        solved = np.asarray(t["solved"])
        lam = np.asarray(t["lam"].to_numpy(zero_copy_only=False))[solved]
        fig = study_histogram_plot(lam, np.asarray(t["success"])[solved],
                                   xlabel="λ reached by minimax_direct (solved starts)",
                                   title="minimax convergence study: green = converged to a "
                                         "certified stable equalizer")
    else:
        fig = study_histogram_plot(np.asarray(t["mean_frequency_factor"]),
                                   np.asarray(t["stable"]),
                                   xlabel="mean frequency factor of the flexible modes",
                                   title="Monte Carlo study: certified stable / not stable")
    fig.savefig(path, dpi=120)
    import matplotlib.pyplot as plt

    plt.close(fig)


def _cmd_study(args: argparse.Namespace) -> int:
    from ..study import load_spec, run_study

    if args.serial and (args.scheduler or args.workers is not None):
        raise CliError("--serial cannot be combined with --scheduler or --workers")
    if args.scheduler and args.workers is not None:
        raise CliError("--workers sets up a LocalCluster; an existing --scheduler has its own")
    if args.workers is not None and not 1 <= args.workers <= MAX_WORKERS:
        raise CliError(f"--workers must lie in 1..{MAX_WORKERS}, got {args.workers}")
    spec_path = Path(args.spec)
    out = args.out if args.out is not None else spec_path.with_suffix(".parquet").name
    if Path(out).suffix.lower() not in (".parquet", ".pq", ".csv"):
        raise CliError(f"--out {out}: the table is .parquet (or .pq) or .csv")
    out = output_file(out, "--out")
    plot = output_file(args.plot, "--plot", ".png")
    spec = load_spec(spec_path)
    progress = None if args.quiet else progress_printer(unit="task")
    res = run_study(spec, scheduler=args.scheduler, workers=args.workers, serial=args.serial,
                    progress=progress)
    res.write(out)
    if plot is not None:
        _plot(res, plot)
    if args.format == "json":
        doc = dict(res.summary, table=str(out), plot=None if plot is None else str(plot))
        print(json.dumps(doc, indent=2))
    else:
        for line in _summary_lines(res):
            print(line)
        print(f"table: {out} ({res.table.num_rows} rows)")
        if plot is not None:
            print(f"figure: {plot}")
    sys.stdout.flush()
    return 0


def register(sub) -> None:
    """Add the ``study`` subcommand."""
    q = sub.add_parser(
        "study", help="Monte Carlo / grid stability studies on Dask (flexsym.study)",
        description=(
            "Run the parameter study described by SPEC.toml (see flexsym.study): a Monte Carlo "
            "over uncertain modal frequencies, damping and gain, a grid of sensor position "
            "x frequency scale, or the convergence of the minimax direct method from random "
            "starts. Every sample's stability is certified (Routh-Hurwitz, balls then exact). "
            "Limits: samples (grid cells) <= 10^7, modes <= 60. "
            "Tasks run on a LocalCluster on this machine (one worker per core) unless "
            "--scheduler or --serial is given; the table is identical in every case."))
    q.add_argument("spec", metavar="SPEC.toml", help="the study spec (TOML)")
    q.add_argument("--out", metavar="FILE",
                   help="table file, .parquet or .csv (default: SPEC's name with .parquet, "
                        "in the current directory)")
    q.add_argument("--workers", type=int, metavar="N",
                   help=f"workers of the LocalCluster (default: one per core; 1..{MAX_WORKERS})")
    q.add_argument("--scheduler", metavar="ADDR",
                   help="an existing Dask scheduler, e.g. tcp://HOST:8786")
    q.add_argument("--serial", action="store_true", help="run in this process, without Dask")
    q.add_argument("--plot", metavar="FILE.png",
                   help="figure: histogram (Monte Carlo) or stability map (grid)")
    q.add_argument("--format", choices=("table", "json"), default="table")
    q.add_argument("--quiet", action="store_true", help="no progress bar")
    q.set_defaults(func=_cmd_study)
