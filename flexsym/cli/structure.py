"""``flexsym structure``: a structure's derived boundary conditions, characteristic
equation and first natural modes; and the ``--structure FILE.toml|PRESET`` option of the
subcommands that take a beam (issue 13)."""
from __future__ import annotations

import argparse
import json
import sys

from .. import _validate
from ._common import CliError

__all__ = ["register", "structure_option", "structure_from_arg", "ASSUMED_MODES"]

THESIS_PRESET = "thesis-3ft"
"""The dissertation's calibrated beam (:func:`flexsym.thesis.structure_3ft`)."""

ASSUMED_MODES = ("the dissertation's n-mode model: assumed modes in the clamped–free basis "
                 "(2.16)–(2.18), not the natural modes")
"""What the table says when ``thesis-3ft`` is given to zeros or loci."""

MAX_COUNT = 200
"""Largest --count of ``flexsym structure`` (each mode is certified; 200 take seconds)."""
MAX_DIGITS = 100
"""Largest --digits of ``flexsym structure``."""


PRESET_NAMES = ("slewing-link", "cantilever-tip-mass", "free-free")
"""The names of :data:`flexsym.structure.PRESETS`, in its order (tests/test_cli.py keeps the
two equal): the parsers name them without importing flexsym.structure (start-up time)."""


def _presets() -> list[str]:
    return [THESIS_PRESET, *PRESET_NAMES]


def structure_option(q: argparse.ArgumentParser) -> None:
    """Add ``--structure FILE.toml|PRESET`` to a subcommand's parser."""
    q.add_argument("--structure", metavar="FILE.toml|PRESET",
                   help="your own structure: a TOML file (schema: flexsym.structure) or a "
                        f"preset ({', '.join(_presets())})")


def structure_from_arg(spec: str):
    """The :class:`flexsym.structure.Structure` named by ``--structure`` (one-line errors)."""
    from ..structure import PRESETS, load_structure, preset

    if spec == THESIS_PRESET:
        from ..thesis import structure_3ft

        return structure_3ft()
    if spec in PRESETS:
        return preset(spec)
    if not spec.lower().endswith(".toml"):
        raise CliError(f"--structure {spec}: neither a preset ({', '.join(_presets())}) "
                       "nor a .toml file")
    try:
        return load_structure(spec)
    except (ValueError, TypeError, OSError) as exc:
        msg = " ".join(str(exc).split())
        raise CliError(f"--structure {spec}: {msg}") from None


def _no_beam_options(args: argparse.Namespace) -> None:
    if any(getattr(args, k, None) is not None for k in ("length", "EI", "rho")):
        raise CliError("--structure and --length/--EI/--rho exclude each other")


def _cmd_structure(args: argparse.Namespace) -> int:
    import mpmath
    import sympy as sp

    from ..eigenmodes import characteristic_equation, derive_configuration, natural_modes

    count = _validate.integer(args.count, "--count", 1, MAX_COUNT)
    digits = _validate.integer(args.digits, "--digits", 1, MAX_DIGITS)
    s = structure_from_arg(args.structure)
    d = derive_configuration(s)
    bcs = {where: [str(e) for e in eqs] for where, eqs in d.boundary_conditions.items()}
    char = None
    if s.uniform:
        ce = characteristic_equation(s)
        char = str(ce.equation)
    modes = natural_modes(s, count, digits=max(digits, 15))
    with mpmath.workdps(digits):
        rows = [{"i": i, "kL": mpmath.nstr(k, digits), "omega": mpmath.nstr(w, digits)}
                for i, (k, w) in enumerate(zip(modes.kL, modes.omega), start=1)]
    doc = {"name": s.name, "unit": s.unit, "length": s.length,
           "base": {"kind": s.base.kind, "mass": s.base.mass, "inertia": s.base.inertia},
           "tip": {"kind": s.tip.kind, "mass": s.tip.mass, "inertia": s.tip.inertia},
           "segments": [{"length": g.length, "EI": g.EI, "rho": g.rho} for g in s.segments],
           "boundary_conditions": bcs,
           "base_equation": None if d.base_equation is None else str(d.base_equation),
           "characteristic_equation": char,
           "derivation_checks": all(d.checks.values()),
           "rigid_body_modes": modes.rigid_body_modes, "modes": rows}
    if args.format == "json":
        json.dump(doc, sys.stdout, indent=1, ensure_ascii=False)
        sys.stdout.write("\n")
        return 0
    print(f"{s.name} ({s.unit}): L = {s.length:g}, {len(s.segments)} segment(s), "
          f"base {s.base.kind}, tip {s.tip.kind}")
    print("boundary conditions (derived from Hamilton's principle, each = 0; v the absolute "
          "deflection):")
    for where, eqs in d.boundary_conditions.items():
        for e in eqs:
            print(f"  {where:<8} {sp.sstr(e)}")
    if d.base_equation is not None:
        print(f"  base equation: {sp.sstr(d.base_equation)}")
    print(f"derivation checks: {'all proved' if doc['derivation_checks'] else 'NOT all proved'}")
    if char is not None:
        print(f"characteristic equation (u = βL): {char}")
    else:
        print("characteristic equation: the determinant of the segment transfer matrix "
              "(non-uniform structure)")
    print(f"natural modes: {modes.rigid_body_modes} rigid-body mode(s) (ω = 0, not listed); "
          "each β_iL certified (a ball, Wittrick–Williams count)")
    w = digits + 8
    print(f"{'i':>4}  {'beta_i L':<{w}} {'omega_i':<{w}}")
    for r in rows:
        print(f"{r['i']:>4}  {r['kL']:<{w}} {r['omega']:<{w}}")
    return 0


def register(subparsers) -> None:
    sub = subparsers
    q = sub.add_parser("structure", help="a structure's derived boundary conditions, "
                       "characteristic equation and first natural modes",
                       description="Hamilton's principle applied to the structure (a TOML file "
                       "or a preset): the natural boundary conditions, the characteristic "
                       "equation (uniform structures) and the first certified natural modes.")
    q.add_argument("structure", metavar="FILE.toml|PRESET",
                   help=f"a TOML file or a preset ({', '.join(_presets())})")
    q.add_argument("--count", type=int, default=5,
                   help=f"number of flexible modes listed (1 to {MAX_COUNT}; default 5)")
    q.add_argument("--digits", type=int, default=15,
                   help=f"significant digits (1 to {MAX_DIGITS}; default 15)")
    q.add_argument("--format", choices=("json", "table"), default="table")
    q.set_defaults(func=_cmd_structure)
