"""Command-line interface: ``flexsym modes``, ``flexsym reproduce``.

The CLI only parses arguments and formats output; the work is done by the
library.  Bad input exits with status 2 and a one-line message (no traceback).
"""
from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path
from typing import Sequence

__all__ = ["main"]


class _CliError(Exception):
    """A user error: printed as one line, exit status 2."""


def _progress_printer(stream=None):
    stream = stream or sys.stderr
    tty = hasattr(stream, "isatty") and stream.isatty()
    t0 = time.perf_counter()

    def show(k: int, total: int, item) -> None:
        width = 30
        done = int(width * k / max(total, 1))
        label = getattr(item, "id", str(item))
        line = (f"[{'#' * done}{'-' * (width - done)}] {k}/{total} "
                f"{time.perf_counter() - t0:6.1f}s {label if k < total else 'done'}")
        if tty:
            stream.write("\r" + line[:100].ljust(100))
            if k == total:
                stream.write("\n")
        else:
            stream.write(line + "\n")
        stream.flush()

    return show


def _cmd_modes(args: argparse.Namespace) -> int:
    import mpmath

    from .modes import Phi, _check_digits, _check_mode_number, kL, sigma

    count = _check_mode_number(args.count, "--count")
    start = _check_mode_number(args.start, "--start")
    digits = _check_digits(args.digits, "--digits")
    rows = []
    for i in range(start, start + count):
        rows.append({
            "i": i,
            "kL": mpmath.nstr(kL(i, digits + 5), digits, strip_zeros=False),
            "Phi": mpmath.nstr(Phi(i, digits + 5), digits, strip_zeros=False),
            "sigma": mpmath.nstr(sigma(i, digits + 5), digits, strip_zeros=False),
        })
    if args.format == "json":
        json.dump(rows, sys.stdout, indent=1)
        sys.stdout.write("\n")
    else:
        w = digits + 8
        print(f"{'i':>6}  {'k_i L':<{w}} {'Phi_i':<{w}} {'sigma_i':<{w}}")
        for r in rows:
            print(f"{r['i']:>6}  {r['kL']:<{w}} {r['Phi']:<{w}} {r['sigma']:<{w}}")
    return 0


def _cmd_reproduce(args: argparse.Namespace) -> int:
    from . import claims as reg

    try:
        selected = reg.select(only=args.only, claim_id=args.claim)
    except ValueError as exc:
        raise _CliError(str(exc)) from None
    if args.list:
        for c in selected:
            print(f"{c.id:<28} {c.chapter:<5} {c.source:<40} {c.statement}")
        return 0
    from .report import write_report

    out = Path(args.out)
    ctx = reg.ClaimContext(figure_dir=out / "figures")
    progress = None if args.quiet else _progress_printer()
    results = reg.run_claims(selected, ctx, progress=progress)
    paths = write_report(results, out, timings=not args.no_timings)
    counts = {}
    for r in results:
        counts[r.outcome.verdict.value] = counts.get(r.outcome.verdict.value, 0) + 1
    print(f"{len(results)} claims: " + ", ".join(f"{v} {k}" for k, v in sorted(counts.items())))
    print(f"wrote {paths['json']} and {paths['markdown']}")
    return 1 if counts.get("error") else 0


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="flexsym", description=(
        "Rebuild and check the dissertation 'Robust Control of Flexible Structures'."))
    sub = p.add_subparsers(dest="command", required=True)

    m = sub.add_parser("modes", help="k_i L, Φ_i and σ_i of the clamped-free beam")
    m.add_argument("--count", type=int, default=10, help="number of modes (default 10)")
    m.add_argument("--start", type=int, default=1, help="first mode number (default 1)")
    m.add_argument("--digits", type=int, default=15, help="significant digits (default 15)")
    m.add_argument("--format", choices=("json", "table"), default="table")
    m.set_defaults(func=_cmd_modes)

    r = sub.add_parser("reproduce", help="check every registered claim and write the report")
    r.add_argument("--out", default="reproduce-out", help="output directory (default reproduce-out)")
    r.add_argument("--list", action="store_true", help="print the ledger of claims and exit")
    r.add_argument("--only", metavar="CHAPTER", help="run one chapter, e.g. CH2")
    r.add_argument("--claim", metavar="ID", help="run a single claim")
    r.add_argument("--quiet", action="store_true", help="no progress bar")
    r.add_argument("--no-timings", action="store_true",
                   help="omit per-claim timings from claims.json (byte-identical reruns)")
    r.set_defaults(func=_cmd_reproduce)
    return p


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``flexsym`` console script."""
    parser = _parser()
    args = parser.parse_args(argv)
    try:
        return args.func(args)
    except (_CliError, ValueError) as exc:
        print(f"flexsym {args.command}: error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
