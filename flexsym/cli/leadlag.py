"""``flexsym leadlag``: generalized lead-lag compensation of the beam (§3.3 of [Thesis]_).

By default the compensator is the one of Example 3.5 (K_h = 100 000); with
``--design`` the automatic procedure of §3.3.3 (:func:`flexsym.leadlag.design_leadlag`)
builds one for the given sensor position.
"""
from __future__ import annotations

import argparse
import json
import math
import sys

from ._common import output_file

__all__ = ["register"]

SCALE_RANGE = (1e-6, 1e6)
"""Admissible --scale: beyond it the scaled frequencies leave the float64 range of the
transfer-function coefficients."""
KH_MAX = 1e15
"""Largest --Kh (the closed-loop polynomial is formed in float64)."""


def register(subparsers) -> None:
    """Add the ``leadlag`` sub-command to an argparse subparsers object."""
    p = subparsers.add_parser("leadlag", help="generalized lead-lag compensation (§3.3)")
    p.add_argument("--modes", type=int, default=5, help="number n of flexible modes (default 5)")
    p.add_argument("--x", type=float, default=0.5, help="sensor position (default 0.5)")
    p.add_argument("--unit", choices=("ft", "m", "L"), default=None,
                   help="unit of --x: ft, m or L (fraction of the length); default the "
                        "structure's (ft for the 3 ft beam)")
    p.add_argument("--structure", metavar="PRESET|FILE.toml", default=None,
                   help="any structure (thesis-3ft, slewing-link, cantilever-tip-mass, free-free "
                        "or a TOML file): its plant of class (3.38) from the certified modes")
    p.add_argument("--sensor-kind", choices=("displacement", "slope", "velocity"),
                   default="displacement", help="with --structure: the sensor (default "
                                                "displacement)")
    p.add_argument("--actuator", default=None,
                   help="with --structure: torque, base-force, force (tip) or force@X")
    p.add_argument("--Kh", type=float, default=None,
                   help="compensator gain (default: 100000 for Example 3.5's H)")
    p.add_argument("--design", action="store_true",
                   help="design H automatically (§3.3.3) instead of Example 3.5's H")
    p.add_argument("--scale", type=float, default=1.0,
                   help="evaluation model with every ω_i multiplied by this factor (default 1)")
    p.add_argument("--format", choices=("json", "table"), default="table")
    p.add_argument("--plot", metavar="FILE", help="save the root locus with departure arrows")
    p.set_defaults(func=_cmd_leadlag)


def _cx(z: complex) -> list[float]:
    return [float(z.real), float(z.imag)]


def _cmd_leadlag(args: argparse.Namespace) -> int:
    from ..leadlag import (
        GeneralizedLeadLag,
        classify_beam,
        closed_loop_poles,
        design_leadlag,
        min_damping,
        theorem33_conditions,
    )
    from ..rootlocus import k_stability
    from ..model import BeamModel
    from ..plots import root_locus_plot
    from ..thesis import beam_3ft
    from ..thesis.printed import EXAMPLE_3_5_H

    if args.modes < 1 or args.modes > 40:
        raise ValueError(f"--modes must be in 1..40, got {args.modes}")
    if not (SCALE_RANGE[0] <= args.scale <= SCALE_RANGE[1]):
        raise ValueError(f"--scale must lie in [{SCALE_RANGE[0]:g}, {SCALE_RANGE[1]:g}], "
                         f"got {args.scale}")
    if args.Kh is not None and not (0 < args.Kh <= KH_MAX):
        raise ValueError(f"--Kh must lie in (0, {KH_MAX:g}], got {args.Kh}")
    plot = output_file(args.plot, "--plot", ".png")
    if args.structure is not None:
        from ..leadlag import class_plant, structure_model
        from .placement import _actuator_arg, load_structure_arg

        if args.scale != 1:
            raise ValueError("--scale applies to the 3 ft beam model only")
        beam = load_structure_arg(args.structure)
        x = beam.position(args.x, args.unit)
        model = structure_model(beam, args.modes, [(args.sensor_kind, x)],
                                _actuator_arg(args.actuator))
        pc = class_plant(model)
        G = pc.tf() if pc.in_class else model.transfer_function()
    else:
        if args.sensor_kind != "displacement" or args.actuator is not None:
            raise ValueError("--sensor-kind and --actuator need --structure")
        beam = beam_3ft()
        x = beam.position(args.x, args.unit or "ft")
        pc = classify_beam(beam, args.modes, x)
        G = BeamModel(beam if args.scale == 1 else beam.frequency_scaled(args.scale),
                      args.modes).transfer_function(x)
    if args.design:
        if not pc.in_class:
            raise ValueError(f"x = {x:g} {beam.unit}: plant outside class (3.38): {pc.reason}")
        G_design = pc.tf() if args.structure is not None else \
            BeamModel(beam, args.modes).transfer_function(x)
        H = design_leadlag(pc, G_design, restarts=3,
                           K_range=(1e-2, 1e7) if args.structure is not None else (1e2, 1e7)).H
        if args.Kh is not None:
            H = H.with_gain(args.Kh)
    else:
        H = GeneralizedLeadLag(EXAMPLE_3_5_H.Kh if args.Kh is None else args.Kh,
                               EXAMPLE_3_5_H.lead, EXAMPLE_3_5_H.pairs)
    doc = {"beam": beam.name, "modes": args.modes, "x": x, "unit": beam.unit,
           "plant_class": pc.to_dict(), "compensator": {
               "zeros": [_cx(z) for z in H.zeros], "poles": [_cx(p) for p in H.poles],
               "gain": H.Kh, "source": "automatic design (§3.3.3)" if args.design else "Example 3.5"}}
    if pc.in_class:
        ks = k_stability(pc.open_loop(H))
        cond = theorem33_conditions(pc, H)
        doc["departure_angles"] = [
            {"pole": _cx(k.pole), "multiplicity": k.multiplicity, "angles": list(k.angles),
             "k_stabilizable": k.k_stabilizable,
             "K0": None if k.K0 is None else ("inf" if math.isinf(k.K0) else k.K0)}
            for k in ks]
        doc["k_stable"] = bool(all(k.k_stabilizable for k in ks))
        doc["theorem33"] = {"conditions_hold": cond["conditions_hold"], "rigid_ok": cond["rigid_ok"],
                            "S": [r["S"] for r in cond["poles"]]}
    else:
        doc["departure_angles"] = None
        doc["k_stable"] = None
    cl = closed_loop_poles(G, H)
    doc["closed_loop_poles"] = [_cx(p) for p in cl]
    doc["stable"] = bool(all(p.real < 0 for p in cl))
    doc["min_damping"] = min_damping(cl)
    if args.format == "json":
        json.dump(doc, sys.stdout, ensure_ascii=False)
        sys.stdout.write("\n")
    else:
        print(f"{beam.name}, n = {args.modes}, x = {x:g} {beam.unit}: {pc.reason}")
        print("H: zeros " + ", ".join(f"{z:.4g}" for z in H.zeros) + "; poles "
              + ", ".join(f"{p:.4g}" for p in H.poles) + f"; K_h = {H.Kh:.6g}")
        if doc["departure_angles"] is not None:
            print(f"k-stable: {doc['k_stable']}")
            for d in doc["departure_angles"]:
                print(f"  pole {complex(*d['pole']):.5g} (×{d['multiplicity']}): angles "
                      + ", ".join(f"{a:+.4f}" for a in d["angles"]) + f" rad, K0 = {d['K0']}")
        print(f"closed loop (stable {doc['stable']}, min ζ = {doc['min_damping']:.4g}):")
        for p in cl:
            if p.imag >= 0:
                print(f"  {p.real:.5g}" + (f" ± j{p.imag:.5g}" if p.imag > 0 else ""))
    if plot:
        if not pc.in_class:
            raise ValueError("--plot needs a plant of class (3.38)")
        root_locus_plot(pc.open_loop(H), K_max=max(1e7, 100 * H.Kh),
                        title=f"root locus in K_h, x = {x:g} {beam.unit}").savefig(plot, dpi=120)
    return 0
