"""Command-line interface: ``flexsym modes``, ``flexsym reproduce``.

The CLI only parses arguments and formats output; the work is done by the
library.  Bad input exits with status 2 and a one-line message (no traceback).
"""
from __future__ import annotations

import argparse
import importlib
import json
import os
import sys
import time
from pathlib import Path
from typing import Sequence

__all__ = ["main"]

_PLUGINS = ("leadlag", "minimax", "placement")
"""Modules ``flexsym.cli_<name>`` whose ``register(subparsers)`` adds a subcommand."""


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


def _beam_from_args(args: argparse.Namespace):
    from .model import Beam

    user = [args.length, args.EI, args.rho]
    if any(v is not None for v in user):
        if any(v is None for v in user):
            raise _CliError("a user beam needs all of --length, --EI and --rho")
        return Beam(length=args.length, EI=args.EI, rho=args.rho, name="user beam",
                    unit=args.beam_unit)
    return Beam.dissertation_3ft()


def _ball_json(box, digits: int) -> dict:
    return {"re": box.real.mid().str(digits, radius=False),
            "im": box.imag.mid().str(digits, radius=False) if not box.imag.is_zero() else "0"}


def _zero_json(z, digits: int) -> dict:
    s = z.s[0]
    return {"lambda": _ball_json(z.lam, digits), "s": _ball_json(s, digits),
            "radius": f"{float(z.lam.rad().upper()):.3e}",
            "rel_radius": f"{z.rel_radius:.3e}", "kind": z.kind}


def _cmd_zeros(args: argparse.Namespace) -> int:
    from .modes import _check_digits, _check_mode_number
    from .zeros import poles, zeros

    n = _check_mode_number(args.modes, "--modes")
    digits = _check_digits(args.digits, "--digits")
    beam = _beam_from_args(args)
    x = beam.position(args.x, args.unit)
    rel = min(1e-12, 10.0 ** (-digits))
    zs = zeros(beam, n, x, rel_radius=rel, prec=max(128, int(3.4 * digits) + 32))
    ps = poles(beam, n, rel_radius=rel, prec=max(128, int(3.4 * digits) + 32))
    doc = {"beam": {"length": beam.length, "EI": beam.EI, "rho": beam.rho, "unit": beam.unit,
                    "name": beam.name},
           "modes": n, "x": x, "unit": beam.unit,
           "leading_coefficient": zs.leading.str(12), "n_nmp": zs.n_nmp,
           "certified_precision_bits": zs.prec,
           "zeros": [_zero_json(z, digits) for z in zs.zeros],
           "poles": [_zero_json(p, digits) for p in ps.zeros] + [
               {"lambda": {"re": "0", "im": "0"}, "s": {"re": "0", "im": "0"}, "radius": "0",
                "rel_radius": "0", "kind": "double pole at s = 0 (rigid body)"}]}
    if args.format == "json":
        json.dump(doc, sys.stdout, indent=1, ensure_ascii=False)
        sys.stdout.write("\n")
    else:
        print(f"{beam.name}, n = {n} modes, sensor at x = {x:g} {beam.unit}: "
              f"{zs.n_nmp} right-half-plane zeros; certified at {zs.prec} bits")
        print(f"{'kind':<22} {'lambda = s^2':<44} {'s (principal root)':<44} rel.radius")
        for z in doc["zeros"]:
            lam = f"{z['lambda']['re']} + {z['lambda']['im']}j"
            s = f"{z['s']['re']} + {z['s']['im']}j"
            print(f"{z['kind']:<22} {lam:<44} {s:<44} {z['rel_radius']}")
    if args.plot:
        from .plots import pole_zero_plot

        pole_zero_plot(zs, ps).savefig(args.plot, dpi=120)
    return 0


def _cmd_loci(args: argparse.Namespace) -> int:
    from .loci import track_loci
    from .modes import _check_mode_number

    n = _check_mode_number(args.modes, "--modes")
    if args.points < 2:
        raise _CliError(f"--points must be >= 2, got {args.points}")
    beam = _beam_from_args(args)
    progress = None if args.quiet else _progress_printer()
    loci = track_loci(beam, n, points=args.points,
                      progress=(lambda k, tot, x: progress(k, tot, f"x = {x:.4g}")) if progress else None)
    doc = loci.to_dict()
    doc["unit"] = beam.unit
    if args.format == "json":
        json.dump(doc, sys.stdout, ensure_ascii=False)
        sys.stdout.write("\n")
    else:
        print(f"{beam.name}, n = {n}: {len(loci.x)} certified samples "
              f"(max relative radius {loci.max_rel_radius:.1e}); events:")
        for e in loci.events:
            print(f"  x = {e.x:<18} {e.kind:<17} {e.detail}{'' if e.certified else ' (NOT certified)'}")
    if args.plot:
        from .plots import loci_plot

        loci_plot(loci, args.plane).savefig(args.plot, dpi=120)
    return 0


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
    jobs = min(_usable_cpus(), len(selected)) if args.jobs == "auto" else args.jobs
    results = reg.run_claims(selected, ctx, progress=progress, jobs=max(1, jobs))
    full = args.only is None and args.claim is None
    extras = []
    if args.derivations if args.derivations is not None else full:
        from .artifacts import build_derivations

        extras += build_derivations(out / "derivations")
    if args.notebooks if args.notebooks is not None else full:
        from .artifacts import execute_notebooks

        extras += execute_notebooks(out / "notebooks")
    for line in extras:
        print(line)
    paths = write_report(results, out, timings=not args.no_timings, artifacts=extras)
    counts = {}
    for r in results:
        counts[r.outcome.verdict.value] = counts.get(r.outcome.verdict.value, 0) + 1
    print(f"{len(results)} claims: " + ", ".join(f"{v} {k}" for k, v in sorted(counts.items())))
    print(f"wrote {paths['json']}, {paths['markdown']} and {paths['html']}")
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

    def beam_options(q):
        q.add_argument("--length", type=float, help="user beam: length L (default: the 3 ft beam)")
        q.add_argument("--EI", type=float, help="user beam: bending rigidity")
        q.add_argument("--rho", type=float, help="user beam: mass per unit length")
        q.add_argument("--beam-unit", default="m", help="user beam: length unit (default m)")

    z = sub.add_parser("zeros", help="certified zeros and poles for one sensor position")
    z.add_argument("--modes", type=int, required=True, help="number n of flexible modes")
    z.add_argument("--x", type=float, required=True, help="sensor position")
    z.add_argument("--unit", choices=("ft", "m", "L"), default="ft",
                   help="unit of --x: ft, m, or L (fraction of the length); default ft")
    z.add_argument("--digits", type=int, default=15, help="significant digits (default 15)")
    z.add_argument("--format", choices=("json", "table"), default="table")
    z.add_argument("--plot", metavar="FILE", help="save the pole-zero pattern")
    beam_options(z)
    z.set_defaults(func=_cmd_zeros)

    lo = sub.add_parser("loci", help="zero branches and events as the sensor moves from 0 to L")
    lo.add_argument("--modes", type=int, required=True)
    lo.add_argument("--points", type=int, default=121, help="initial samples (refined adaptively)")
    lo.add_argument("--format", choices=("json", "table"), default="table")
    lo.add_argument("--plot", metavar="FILE", help="save the loci figure")
    lo.add_argument("--plane", choices=("s", "lambda"), default="s")
    lo.add_argument("--quiet", action="store_true", help="no progress bar")
    beam_options(lo)
    lo.set_defaults(func=_cmd_loci)

    for name in _PLUGINS:  # chapter subcommands, each in its own module
        importlib.import_module(f"flexsym.cli_{name}").register(sub)

    r = sub.add_parser("reproduce", help="check every registered claim and write the report")
    r.add_argument("--out", default="reproduce-out", help="output directory (default reproduce-out)")
    r.add_argument("--list", action="store_true", help="print the ledger of claims and exit")
    r.add_argument("--only", metavar="CHAPTER", help="run one chapter, e.g. CH2")
    r.add_argument("--claim", metavar="ID", action="append",
                   help="run this claim (repeat for several)")
    r.add_argument("--quiet", action="store_true", help="no progress bar")
    r.add_argument("--jobs", type=_jobs, default="auto",
                   help="run claims in N worker processes (default auto: one per usable CPU, "
                        f"here {_usable_cpus()}); the report does not depend on N")
    r.add_argument("--derivations", action=argparse.BooleanOptionalAction, default=None,
                   help="build derivations/*.tex (+ PDF) into OUT/derivations (default: full runs)")
    r.add_argument("--notebooks", action=argparse.BooleanOptionalAction, default=None,
                   help="execute notebooks/*.py to OUT/notebooks/*.html (default: full runs)")
    r.add_argument("--no-timings", action="store_true",
                   help="omit per-claim timings from claims.json (byte-identical reruns)")
    r.set_defaults(func=_cmd_reproduce)
    return p


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``flexsym`` console script."""
    from .zeros import CertificationError

    parser = _parser()
    args = parser.parse_args(argv)
    try:
        return args.func(args)
    except (_CliError, ValueError, CertificationError) as exc:
        print(f"flexsym {args.command}: error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
