"""``flexsym loci``: zero branches and events as the sensor moves (Theorem 3.1)."""
from __future__ import annotations

import argparse
import json
import sys

from .. import _validate
from ._common import beam_options, output_file, progress_printer
from .structure import structure_option
from .zeros import _plant

MAX_MODES = 100
"""Largest --modes: every sample is a certified zero set and the events are certified too."""

__all__ = ["register"]


def _cmd_loci(args: argparse.Namespace) -> int:
    from ..loci import track_loci


    from ..loci import MAX_POINTS

    n = _validate.integer(args.modes, "--modes", 1, MAX_MODES)
    points = _validate.integer(args.points, "--points", 2, MAX_POINTS)
    plant, beam, note = _plant(args, n)
    plot = output_file(args.plot, "--plot", ".png")
    progress = None if args.quiet else progress_printer(unit="sample")
    loci = track_loci(plant, n if plant is beam else None, points=points,
                      progress=(lambda k, tot, x: progress(k, tot, f"x = {x:.4g}")) if progress else None)
    doc = loci.to_dict()
    doc["unit"] = beam.unit
    if note:
        doc["model"] = note
    if args.format == "json":
        json.dump(doc, sys.stdout, ensure_ascii=False)
        sys.stdout.write("\n")
    else:
        print(f"{beam.name}, n = {n}: {len(loci.x)} certified samples "
              f"(max relative radius {loci.max_rel_radius:.1e}); events:")
        if note:
            print(f"model: {note}")
        for e in loci.events:
            print(f"  x = {e.x:<18} {e.kind:<17} {e.detail}{'' if e.certified else ' (NOT certified)'}")
    if plot:
        from ..plots import loci_plot

        loci_plot(loci, args.plane).savefig(plot, dpi=120)
    return 0


def register(subparsers) -> None:
    sub = subparsers
    lo = sub.add_parser("loci", help="zero branches and events as the sensor moves from 0 to L")
    lo.add_argument("--modes", type=int, required=True,
                    help=f"number n of flexible modes (1 to {MAX_MODES}; n = 5 takes seconds, "
                         "n = 50 minutes)")
    lo.add_argument("--points", type=int, default=121,
                    help="initial samples (2 to 20000, refined adaptively; default 121)")
    lo.add_argument("--format", choices=("json", "table"), default="table")
    lo.add_argument("--plot", metavar="FILE", help="save the loci figure")
    lo.add_argument("--plane", choices=("s", "lambda"), default="s")
    lo.add_argument("--quiet", action="store_true", help="no progress bar")
    beam_options(lo)
    structure_option(lo)
    lo.set_defaults(func=_cmd_loci)
