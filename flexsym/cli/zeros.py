"""``flexsym zeros``: certified zeros and poles for one sensor position (§3.1)."""
from __future__ import annotations

import argparse
import json
import sys

from .. import _validate
from ._common import beam_from_args, beam_options, output_file, upper_str
from .structure import structure_option

__all__ = ["register"]


MAX_MODES = 400
"""Largest --modes: the certificate costs O(n²) ball operations per Newton sweep and its
precision grows with n (measured: n = 100 in 3 s, 200 in 4 s, 400 in 10 s on 2 cores)."""
MAX_DIGITS = 1000
"""Largest --digits (the certificates escalate to 4096 bits ≈ 1230 digits)."""


def _ball_json(box, digits: int) -> dict:
    return {"re": box.real.mid().str(digits, radius=False),
            "im": box.imag.mid().str(digits, radius=False) if not box.imag.is_zero() else "0"}


def _zero_json(z, digits: int) -> dict:
    """λ and s = √λ: midpoints to ``digits`` digits, each with the radius of its box."""
    s = z.s[0]
    return {"lambda": _ball_json(z.lam, digits), "s": _ball_json(s, digits),
            "radius": upper_str(z.lam.rad()), "s_radius": upper_str(s.rad()),
            "rel_radius": upper_str(_rel(z.lam)), "kind": z.kind}


def _rel(box):
    import flint

    with flint.ctx.workprec(64):
        return flint.arb(box.rad()) / abs(box).lower()


def _plant(args: argparse.Namespace, n: int):
    """(plant, thing with .position/.name/.unit, note): the beam, or a structure's family.

    ``--structure thesis-3ft`` is the dissertation's beam itself (its n-mode assumed-modes
    model, as without --structure); any other structure gives the modal family of its
    natural modes, driven by its base (hub torque, base force) or else by a force at the
    tip, the displacement sensed at x.
    """
    if getattr(args, "structure", None) is None:
        beam = beam_from_args(args)
        return beam, beam, None
    from ..family import structure_family
    from .structure import ASSUMED_MODES, THESIS_PRESET, _no_beam_options, structure_from_arg

    _no_beam_options(args)
    if args.structure == THESIS_PRESET:
        from ..thesis import beam_3ft

        beam = beam_3ft()
        return beam, beam, ASSUMED_MODES
    st = structure_from_arg(args.structure)
    fam = structure_family(st, n)
    note = (f"natural modes of the structure ({fam.rigid_body_modes} rigid-body), "
            f"{fam.actuator.kind} at x = {fam.actuator.x:g}, {fam.sensor} sensed at x")
    return fam, st, note


def _cmd_zeros(args: argparse.Namespace) -> int:

    from ..zeros import poles, zeros

    import flint

    n = _validate.integer(args.modes, "--modes", 1, MAX_MODES)
    digits = _validate.integer(args.digits, "--digits", 1, MAX_DIGITS)
    plant, beam, note = _plant(args, n)
    x = beam.position(args.x, args.unit)
    plot = output_file(args.plot, "--plot", ".png")
    # one digit more than printed: the midpoints' printed digits are then within ~0.6 unit
    # of the last digit of the truth (the radius is printed beside them)
    rel = flint.arb(10) ** (-max(12, digits + 1))
    prec = max(128, int(3.33 * digits) + 40)
    zs = zeros(plant, None if plant is not beam else n, x, rel_radius=rel, prec=prec)
    ps = poles(plant, None if plant is not beam else n, rel_radius=rel, prec=prec)
    rigid = 1 if plant is beam else int(plant.rigid_body_modes > 0)
    if plant is beam:
        what = {"beam": {"length": beam.length, "EI": beam.EI, "rho": beam.rho,
                         "unit": beam.unit, "name": beam.name}}
    else:
        st = plant.structure
        what = {"structure": {"name": st.name, "unit": st.unit, "length": st.length,
                              "base": st.base.kind, "tip": st.tip.kind,
                              "actuator": plant.actuator.kind, "sensor": plant.sensor,
                              "rigid_body_modes": plant.rigid_body_modes}}
    doc = {**what,
           "modes": n, "x": x, "unit": beam.unit,
           "leading_coefficient": zs.leading.str(12), "n_nmp": zs.n_nmp,
           "certified_precision_bits": zs.prec,
           "zeros": [_zero_json(z, digits) for z in zs.zeros],
           "poles": [_zero_json(p, digits) for p in ps.zeros] + [
               {"lambda": {"re": "0", "im": "0"}, "s": {"re": "0", "im": "0"}, "radius": "0",
                "s_radius": "0", "rel_radius": "0",
                "kind": "double pole at s = 0 (rigid body, exact)"}] * rigid}
    if note:
        doc["model"] = note
    if args.format == "json":
        json.dump(doc, sys.stdout, indent=1, ensure_ascii=False)
        sys.stdout.write("\n")
    else:
        print(f"{beam.name}, n = {n} modes, sensor at x = {x:g} {beam.unit}: "
              f"{zs.n_nmp} right-half-plane zeros; certified at {zs.prec} bits")
        if note:
            print(f"model: {note}")
        print(f"{'kind':<22} {'lambda = s^2':<44} {'s (principal root)':<44} rel.radius")
        for z in doc["zeros"]:
            lam = f"{z['lambda']['re']} + {z['lambda']['im']}j"
            s = f"{z['s']['re']} + {z['s']['im']}j"
            print(f"{z['kind']:<22} {lam:<44} {s:<44} {z['rel_radius']}")
    if plot:
        from ..plots import pole_zero_plot

        pole_zero_plot(zs, ps).savefig(plot, dpi=120)
    return 0


def register(subparsers) -> None:
    sub = subparsers
    z = sub.add_parser("zeros", help="certified zeros and poles for one sensor position",
                       description="Every zero and pole of the n-mode transfer function (3.7), "
                       "each in a certified box; printed digits are the box midpoints, the radius "
                       "is printed beside them (rounded up).")
    z.add_argument("--modes", type=int, required=True,
                   help=f"number n of flexible modes (1 to {MAX_MODES}; on a laptop n = 50 "
                        "takes about a second, n = 400 about ten)")
    z.add_argument("--x", type=float, required=True, help="sensor position")
    z.add_argument("--unit", choices=("ft", "m", "L"), default=None,
                   help="unit of --x: ft, m, or L (fraction of the length); default: the beam's "
                        "own unit (ft for the 3 ft beam, --beam-unit for a user beam)")
    z.add_argument("--digits", type=int, default=15,
                   help=f"significant digits (1 to {MAX_DIGITS}, default 15)")
    z.add_argument("--format", choices=("json", "table"), default="table")
    z.add_argument("--plot", metavar="FILE", help="save the pole-zero pattern")
    beam_options(z)
    structure_option(z)
    z.set_defaults(func=_cmd_zeros)
