"""``flexsym modes``: k_i L, Φ_i and σ_i of the clamped-free beam (2.16)–(2.18)."""
from __future__ import annotations

import argparse
import json
import sys

from .. import _validate
from ._common import CliError, progress_printer
from .structure import structure_option

__all__ = ["register"]

MAX_COUNT = 100_000
"""Largest --count (a progress bar is shown for long runs)."""
MAX_DIGITS = 2000
"""Largest --digits (at 2000 digits the first ~450 modes take ~20 ms each, the rest ~1 ms)."""
PROGRESS_WORK = 2 * 10**8
"""A progress bar is shown when count × digits² exceeds this (runs of more than a few seconds)."""
MAX_START = 10**9
"""Largest --start (k_i L for any i is well conditioned; this bounds the output width)."""


MAX_STRUCTURE_MODES = 2000
"""Largest --start + --count − 1 with --structure (every natural mode is certified in ball
arithmetic and counted by Wittrick–Williams; ~10 ms each)."""


def _cmd_structure_modes(args: argparse.Namespace, start: int, count: int, digits: int) -> int:
    """The natural modes of ``--structure``: i (flexible, from 1), β_iL and ω_i."""
    import mpmath

    from ..eigenmodes import natural_modes
    from .structure import THESIS_PRESET, structure_from_arg

    if start + count - 1 > MAX_STRUCTURE_MODES:
        raise CliError(f"--start + --count - 1 = {start + count - 1} exceeds "
                       f"{MAX_STRUCTURE_MODES} with --structure")
    s = structure_from_arg(args.structure)
    modes = natural_modes(s, start + count - 1, digits=max(digits, 15))
    with mpmath.workdps(digits):
        rows = [{"i": i, "kL": mpmath.nstr(modes.kL[i - 1], digits),
                 "omega": mpmath.nstr(modes.omega[i - 1], digits)}
                for i in range(start, start + count)]
    if args.format == "json":
        json.dump(rows, sys.stdout, indent=1)
        sys.stdout.write("\n")
        return 0
    print(f"{s.name}: natural modes (base {s.base.kind}, tip {s.tip.kind}); "
          f"{modes.rigid_body_modes} rigid-body mode(s) (ω = 0) not listed")
    if args.structure == THESIS_PRESET:
        print("(the dissertation's n-mode model expands in the assumed clamped–free basis "
              "instead: flexsym modes without --structure)")
    w = digits + 8
    print(f"{'i':>6}  {'beta_i L':<{w}} {'omega_i':<{w}}")
    for r in rows:
        print(f"{r['i']:>6}  {r['kL']:<{w}} {r['omega']:<{w}}")
    return 0


def _cmd_modes(args: argparse.Namespace) -> int:
    from ..modes import mode_constants

    count = _validate.integer(args.count, "--count", 1, MAX_COUNT)
    start = _validate.integer(args.start, "--start", 1, MAX_START)
    digits = _validate.integer(args.digits, "--digits", 1, MAX_DIGITS)
    if args.structure is not None:
        return _cmd_structure_modes(args, start, count, digits)
    progress = None
    if count * digits * digits > PROGRESS_WORK and not args.quiet:
        show = progress_printer(unit="mode")
        show(0, count, f"mode {start}")

        def progress(k: int, total: int) -> None:
            show(k, total, f"mode {start + k}" if k < total else "done")

    rows = [{"i": r.i, "kL": r.kL, "Phi": r.Phi, "sigma": r.sigma}
            for r in mode_constants(start, count, digits, progress=progress)]
    if args.format == "json":
        json.dump(rows, sys.stdout, indent=1)
        sys.stdout.write("\n")
    else:
        w = digits + 8
        print(f"{'i':>6}  {'k_i L':<{w}} {'Phi_i':<{w}} {'sigma_i':<{w}}")
        for r in rows:
            print(f"{r['i']:>6}  {r['kL']:<{w}} {r['Phi']:<{w}} {r['sigma']:<{w}}")
    return 0


def register(subparsers) -> None:
    sub = subparsers
    m = sub.add_parser("modes", help="k_i L, Φ_i and σ_i of the clamped-free beam")
    m.add_argument("--count", type=int, default=10,
                   help=f"number of modes (1 to {MAX_COUNT:,}; default 10)")
    m.add_argument("--start", type=int, default=1,
                   help=f"first mode number (1 to {MAX_START:,}; default 1)")
    m.add_argument("--digits", type=int, default=15,
                   help=f"significant digits (1 to {MAX_DIGITS}; default 15)")
    m.add_argument("--format", choices=("json", "table"), default="table")
    m.add_argument("--quiet", action="store_true", help="no progress bar")
    structure_option(m)
    m.set_defaults(func=_cmd_modes)
