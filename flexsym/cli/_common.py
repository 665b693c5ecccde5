"""Helpers shared by the subcommands: user errors, progress, the beam options."""
from __future__ import annotations

import argparse
import sys

__all__ = [
    "CliError", "progress_printer", "beam_options", "beam_from_args", "output_file", "upper_str",
]


class CliError(Exception):
    """A user error: printed as one line, exit status 2."""


def progress_printer(stream=None, unit: str = "claim"):
    """A ``progress(k, total, item)`` callback drawing a tqdm bar on stderr.

    ``item`` is labelled by its ``id`` attribute (a claim) or its ``str``.
    """
    from tqdm import tqdm

    bar = None

    def show(k: int, total: int, item) -> None:
        nonlocal bar
        if bar is None:
            bar = tqdm(total=total, file=stream or sys.stderr, unit=unit, mininterval=0.5,
                       dynamic_ncols=True, leave=True)
        bar.n = k
        bar.set_postfix_str(str(getattr(item, "id", item))[:40], refresh=False)
        bar.refresh()
        if k >= total:
            bar.close()

    return show


def beam_options(q: argparse.ArgumentParser) -> None:
    """The options of a user beam (default: the dissertation's 3 ft beam)."""
    q.add_argument("--length", type=float, help="user beam: length L (default: the 3 ft beam)")
    q.add_argument("--EI", type=float, help="user beam: bending rigidity")
    q.add_argument("--rho", type=float, help="user beam: mass per unit length")
    q.add_argument("--beam-unit", default="m", help="user beam: length unit (default m)")


def beam_from_args(args: argparse.Namespace):
    from ..model import Beam
    from ..thesis import beam_3ft

    user = [args.length, args.EI, args.rho]
    if any(v is not None for v in user):
        if any(v is None for v in user):
            raise CliError("a user beam needs all of --length, --EI and --rho")
        return Beam(length=args.length, EI=args.EI, rho=args.rho, name="user beam",
                    unit=args.beam_unit)
    return beam_3ft()


def output_file(path: str | None, option: str, suffix: str | None = None):
    """Check an output file path before any work starts; None passes through.

    The parent directory must exist and be writable, the path must not be a
    directory; a path without a suffix gets ``suffix``.
    """
    import os
    from pathlib import Path

    if path is None:
        return None
    p = Path(path)
    if p.is_dir() or str(path).endswith(os.sep):
        raise CliError(f"{option} {path}: is a directory (give a file name, e.g. {p / 'plot.png'})")
    if suffix and not p.suffix:
        p = p.with_suffix(suffix)
    parent = p.parent if str(p.parent) else Path(".")
    if not parent.is_dir():
        raise CliError(f"{option} {path}: the directory {parent} does not exist")
    if not os.access(parent, os.W_OK | os.X_OK) or (p.exists() and not os.access(p, os.W_OK)):
        raise CliError(f"{option} {path}: not writable")
    return p


def upper_str(x, digits: int = 3) -> str:
    """A decimal upper bound of the non-negative ball or number ``x`` (e.g. a radius).

    Exact: the ball's upper end, a binary number m·2^e, is written as a
    decimal and rounded *up* to ``digits`` significant digits, so a printed
    radius is never smaller than the true one (and never 0 unless it is 0).
    """
    import decimal

    import flint

    u = flint.arb(x).upper()
    man, exp = (int(v) for v in u.mid().man_exp())
    if man == 0:
        return "0"
    exact = decimal.Decimal(man << exp) if exp >= 0 else \
        decimal.Decimal(man * 5 ** (-exp)).scaleb(exp)
    with decimal.localcontext() as ctx:
        ctx.prec, ctx.rounding = digits, decimal.ROUND_CEILING
        return f"{+exact:.{digits - 1}e}"

