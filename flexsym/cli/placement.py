"""``flexsym placement``: robust optimal sensor placement (§4.1.3 of [Thesis]_).

``flexsym placement --example 4.2 --format json`` reruns Example 4.2 (the
assigned eigenvalues are the ones solved from Table 4.1, see
:mod:`flexsym.claims.ch4`); otherwise a user beam, eigenvalue set and sensor
types are given on the command line.  The CLI only parses and formats.
"""
from __future__ import annotations

import argparse
import json
import sys

from .. import _validate
from ._common import progress_printer

MAX_SENSORS = 3
MAX_ROM_MODES = 10
MAX_EVAL_MODES = 100
MAX_BOXES = 200_000
"""Largest --max-boxes of the certified search."""
MAX_EVALUATIONS = 100_000
"""Largest number of J evaluations of the grid search (grid ** sensors)."""

from ..thesis import beam_3ft

__all__ = ["register", "load_structure_arg"]


def _complex_list(text: str, what: str) -> list[complex]:
    try:
        vals = [complex(t.strip().replace(" ", "").replace("i", "j")) for t in text.split(",") if t.strip()]
    except ValueError:
        raise ValueError(f"{what}: cannot parse {text!r} (use e.g. '-1,-2,-1+2j,-1-2j')") from None
    if not vals:
        raise ValueError(f"{what}: empty list")
    return vals


def _float_list(text: str, what: str) -> list[float]:
    try:
        return [float(t) for t in text.split(",") if t.strip()]
    except ValueError:
        raise ValueError(f"{what}: cannot parse {text!r} (comma-separated numbers)") from None


def _progress(quiet: bool):
    if quiet:
        return None
    show = progress_printer(unit="point")
    return lambda k, total: show(k, total, "J* grid search")


def load_structure_arg(text: str, option: str = "--structure"):
    """A structure from a preset name (``thesis-3ft`` is the dissertation's beam as a
    translating-base, free-tip structure) or a TOML file."""
    from pathlib import Path

    from ..structure import PRESETS, load_structure, preset
    from ..thesis import structure_3ft

    if text == "thesis-3ft":
        return structure_3ft()
    if text in PRESETS:
        return preset(text)
    if text.endswith(".toml") or Path(text).exists():
        return load_structure(text)
    raise ValueError(f"{option} {text!r}: not a preset (thesis-3ft, {', '.join(PRESETS)}) "
                     "and not a .toml file")


def _kinds_arg(args) -> tuple:
    """Sensor kinds from --sensors (a count N, or the kinds themselves) and --kinds."""
    raw = args.sensors
    count = None
    if raw is not None and raw.strip().isdigit():
        count = int(raw)
        if not 1 <= count <= MAX_SENSORS:
            raise ValueError(f"--sensors: 1 to {MAX_SENSORS} sensors, got {count}")
        raw = None
    if raw is not None and args.kinds is not None:
        raise ValueError("--sensors lists the kinds already; give --sensors N with --kinds")
    text = raw if raw is not None else (args.kinds or ("displacement" if count else
                                                       "position,rate"))
    kinds = tuple(k.strip() for k in text.split(",") if k.strip())
    if count is not None:
        if len(kinds) == 1:
            kinds = kinds * count
        elif len(kinds) != count:
            raise ValueError(f"--kinds: {count} sensors need 1 or {count} kinds, got {len(kinds)}")
    if not 1 <= len(kinds) <= MAX_SENSORS:
        raise ValueError(f"--sensors: 1 to {MAX_SENSORS} sensors, got {len(kinds)}")
    return kinds


def _actuator_arg(text):
    if text is None:
        return None
    if text.startswith("force@"):
        try:
            return ("force", float(text[6:]))
        except ValueError:
            raise ValueError(f"--actuator {text!r}: force@X needs a number X") from None
    return text


def _cz(z) -> dict:
    z = complex(z)
    return {"re": float(z.real), "im": float(z.imag)}


def _cmd_placement(args: argparse.Namespace) -> int:
    import numpy as np

    from ..model import Beam, BeamModel
    from ..placement import optimal_sensor_placement, state_feedback_gain

    if args.example is not None:
        if args.example != "4.2":
            raise ValueError(f"unknown --example {args.example!r} (available: 4.2)")
        given = [opt for opt, v in (("--eigenvalues", args.eigenvalues),
                                    ("--controller-eigenvalues", args.controller_eigenvalues),
                                    ("--sensors", args.sensors), ("--start", args.start),
                                    ("--structure", args.structure), ("--kinds", args.kinds),
                                    ("--modes", args.modes), ("--eval-modes", args.eval_modes),
                                    ("--length", args.length), ("--EI", args.EI),
                                    ("--rho", args.rho)) if v is not None]
        if given:
            raise ValueError(f"--example 4.2 fixes the problem; {', '.join(given)} cannot be "
                             "combined with it")
        from ..claims import ch4

        beam = ch4.BEAM
        p, _ = ch4.inferred_eigenvalues(args.u0)
        obs = list(p[:4])
        ctrl = [p[4] + 1j * p[5], p[4] - 1j * p[5], p[6] + 1j * p[7], p[6] - 1j * p[7]]
        sensors = ("position", "rate")
        S0 = ch4.S_ARB
        rom_modes, eval_modes = 1, 5
        source = "Example 4.2 of the dissertation (eigenvalues solved from Table 4.1)"
    else:
        user = [args.length, args.EI, args.rho]
        if any(v is None for v in user):
            if any(v is not None for v in user):
                raise ValueError("a user beam needs all of --length, --EI and --rho")
            beam = beam_3ft()
        else:
            beam = Beam(length=args.length, EI=args.EI, rho=args.rho, name="user beam",
                        unit=args.beam_unit)
        if args.eigenvalues is None:
            raise ValueError("give --eigenvalues (observer eigenvalues) or --example 4.2")
        obs = _complex_list(args.eigenvalues, "--eigenvalues")
        ctrl = _complex_list(args.controller_eigenvalues, "--controller-eigenvalues") \
            if args.controller_eigenvalues else None
        sensors = _kinds_arg(args)
        if args.structure is not None:
            structure = load_structure_arg(args.structure)
            beam = structure
        rom_modes = _validate.integer(1 if args.modes is None else args.modes, "--modes", 1,
                                      MAX_ROM_MODES)
        eval_modes = _validate.integer(5 if args.eval_modes is None else args.eval_modes,
                                       "--eval-modes", 1, MAX_EVAL_MODES)
        if args.start is None:
            S0 = tuple(float(v) for v in np.linspace(0.2, 0.8, len(sensors)) * beam.length)
        else:
            S0 = tuple(_float_list(args.start, "--start"))
        source = "user problem"
    if rom_modes < 1 or eval_modes < rom_modes:
        raise ValueError("need 1 <= --modes <= --eval-modes")
    grid = _validate.integer(args.grid, "--grid", 2)
    max_boxes = _validate.integer(args.max_boxes, "--max-boxes", 1, MAX_BOXES)
    if not (args.tol > 0 and np.isfinite(args.tol)):
        raise ValueError(f"--tol must be a positive number, got {args.tol}")
    if grid ** len(sensors) > MAX_EVALUATIONS:
        top = int(MAX_EVALUATIONS ** (1 / len(sensors)))
        raise ValueError(f"--grid {grid} with {len(sensors)} sensors is {grid ** len(sensors):,} "
                         f"evaluations of J (limit {MAX_EVALUATIONS:,}, about a minute): use "
                         f"--grid <= {top}")
    from ..placement import (
        certified_placement,
        closed_loop_stability,
        placement_problem,
        _kinds,
    )

    if args.structure is not None and args.example is None:
        problem = placement_problem(structure, sensors, modes=rom_modes,
                                    actuator=_actuator_arg(args.actuator))
    else:
        if any(k not in ("position", "rate", "displacement", "velocity") for k in sensors):
            raise ValueError(f"--sensors/--kinds: the beam model has position (displacement) "
                             f"and rate (velocity) sensors, got {', '.join(sensors)}; use "
                             "--structure thesis-3ft for slope sensors")
        sensors = tuple({"displacement": "position", "velocity": "rate"}.get(k, k)
                        for k in sensors)
        problem = placement_problem(BeamModel(beam, rom_modes), sensors)
    _kinds(sensors)
    A, B, C_of_S, bounds = problem.A, problem.B, problem.C, list(problem.bounds)
    n = A.shape[0]
    if len(obs) != n:
        raise ValueError(f"--eigenvalues: the ROM has order {n}, {len(obs)} eigenvalues given")
    if len(S0) != len(sensors):
        raise ValueError(f"--start: {len(sensors)} positions needed, got {len(S0)}")
    if any(not (0 <= s <= beam.length) for s in S0):
        raise ValueError(f"--start: positions must lie in [0, {beam.length}]")
    res = optimal_sensor_placement(A, C_of_S, obs, S0, bounds, grid=grid, u0=args.u0,
                                   progress=_progress(args.quiet))
    cert = None
    if args.certify:
        show = None if args.quiet else progress_printer(unit="box")
        cert = certified_placement(problem, obs, res.Q, tol=args.tol, max_boxes=max_boxes,
                                   progress=None if show is None else
                                   (lambda k, t: show(k, t, "interval branch-and-bound")))
        S_star = cert.S_best
    else:
        S_star = res.S_opt
    doc = {
        "source": source,
        "beam": ({"length": beam.length, "EI": beam.EI, "rho": beam.rho, "unit": beam.unit}
                 if hasattr(beam, "EI") else
                 {"structure": beam.name, "length": beam.length, "unit": beam.unit}),
        "rom_modes": rom_modes, "evaluation_modes": eval_modes, "sensors": list(sensors),
        "observer_eigenvalues": [_cz(z) for z in obs],
        "initial_positions": list(S0),
        "optimal_positions": list(res.S_opt),
        "J_initial": res.J_initial, "J_optimal": res.J_opt,
        "kappa_initial": res.kappa_initial, "kappa_optimal": res.kappa_optimal,
        "search": {"grid_points_per_axis": grid, "grid_step": res.grid_step,
                   "lipschitz_estimate": res.lipschitz_estimate,
                   "lower_bound_estimate": res.lower_bound_estimate,
                   "local_refinements": len(res.refinements)},
        "observer_gain": res.design.L.tolist(),
        "closed_loop_poles": None,
        "closed_loop_stable": None,
        "certified": None if cert is None else {
            "lower_bound": cert.lower_bound, "upper_bound": cert.upper_bound,
            "positions": list(cert.S_best), "box": [list(b) for b in cert.box],
            "boxes": cert.boxes, "converged": cert.converged,
            "note": "J*(S) >= lower_bound proved on all of Omega (interval branch-and-bound); "
                    "every global minimiser lies in box"},
    }
    if ctrl is not None:
        if len(ctrl) != n:
            raise ValueError(f"--controller-eigenvalues: {n} needed, got {len(ctrl)}")
        K = state_feedback_gain(A, B, ctrl)
        from ..placement import assign_observer

        Lg = res.design.L if cert is None else assign_observer(A, C_of_S(S_star), obs, res.Q).L
        ev_problem = problem.rebuild(eval_modes)
        plant = (ev_problem.A, ev_problem.B, ev_problem.C(S_star))
        stab = closed_loop_stability(plant, (A, B, C_of_S(S_star)), K, Lg)
        ev = stab.poles
        doc["controller_eigenvalues"] = [_cz(z) for z in ctrl]
        doc["closed_loop_poles"] = [_cz(z) for z in ev]
        doc["closed_loop_positions"] = list(S_star)
        doc["closed_loop_max_real"] = stab.max_real
        doc["closed_loop_rhp_poles"] = stab.rhp_count
        doc["closed_loop_certified"] = stab.note
        doc["closed_loop_stable"] = bool(stab.stable)
    if args.format == "json":
        json.dump(doc, sys.stdout, indent=1, ensure_ascii=False)
        sys.stdout.write("\n")
    else:
        print(f"{source}: {beam.name}, ROM {rom_modes} mode(s) (order {n}), sensors {', '.join(sensors)}")
        print(f"  start    S0 = {', '.join(f'{s:.4g}' for s in S0)} {beam.unit}: "
              f"J = {res.J_initial:.5g}, kappa2(F1) = {res.kappa_initial:.5g}")
        print(f"  optimum  S* = {', '.join(f'{s:.4g}' for s in res.S_opt)} {beam.unit}: "
              f"J* = {res.J_opt:.5g}, kappa2(F*) = {res.kappa_optimal:.5g}")
        print(f"  search: {grid} points per axis (h = {res.grid_step:.4g} {beam.unit}) + "
              f"{len(res.refinements)} local refinements; heuristic lower bound on J*: "
              f"{res.lower_bound_estimate:.5g}")
        if cert is not None:
            print(f"  certified: min J* in [{cert.lower_bound:.8g}, {cert.upper_bound:.8g}] "
                  f"({cert.boxes} boxes), every minimiser in "
                  + " x ".join(f"[{a:.5g}, {b:.5g}]" for a, b in cert.box) + f" {beam.unit}")
        if doc["closed_loop_poles"] is not None:
            print(f"  closed loop at S = {', '.join(f'{v:.4g}' for v in S_star)}: "
                  f"{doc['closed_loop_rhp_poles']} poles in Re s > 0 "
                  f"({doc['closed_loop_certified']}), max Re = {doc['closed_loop_max_real']:+.4g}")
            print(f"  closed-loop poles ({2 * (eval_modes + 1)}th-order evaluation model + observer), "
                  f"{'stable' if doc['closed_loop_stable'] else 'UNSTABLE (spillover)'}:")
            for z in doc["closed_loop_poles"]:
                if z["im"] >= 0:
                    print(f"    {z['re']:+.5g}" + (f" ± j{z['im']:.5g}" if z["im"] > 0 else ""))
    return 0


def register(subparsers) -> None:
    """Add the ``placement`` subcommand to an argparse ``subparsers`` object."""
    q = subparsers.add_parser("placement", help="robust optimal sensor placement (Chapter IV)")
    q.add_argument("--example", metavar="N", help="rerun a dissertation example (4.2)")
    q.add_argument("--eigenvalues", help="observer eigenvalues, e.g. '-1,-1.5,-2,-3'")
    q.add_argument("--controller-eigenvalues", help="controller eigenvalues (for closed-loop poles)")
    q.add_argument("--sensors", default=None,
                   help="number N of sensors (with --kinds), or their kinds in order, e.g. "
                        f"'position,rate' (the default; at most {MAX_SENSORS})")
    q.add_argument("--kinds", default=None,
                   help="sensor kinds: one for all or one per sensor, among displacement "
                        "(position), slope, velocity (rate); slope needs --structure")
    q.add_argument("--structure", metavar="PRESET|FILE.toml", default=None,
                   help="a structure: thesis-3ft, slewing-link, cantilever-tip-mass, free-free "
                        "or a TOML file (flexsym.structure); default the 3 ft beam model")
    q.add_argument("--actuator", default=None,
                   help="with --structure: torque, base-force, force (tip) or force@X")
    q.add_argument("--certify", action="store_true",
                   help="certify the optimum by interval branch-and-bound (a proved lower bound "
                        "on J*, the box holding every minimiser); the closed loop is then "
                        "checked at the certified optimum")
    q.add_argument("--max-boxes", type=int, default=20000,
                   help=f"--certify: boxes bounded at most (default 20000, about a minute for "
                        f"two sensors; at most {MAX_BOXES:,}); the bounds reached are reported "
                        "with converged = false")
    q.add_argument("--tol", type=float, default=1e-6,
                   help="--certify: stop when upper - lower bound <= TOL (default 1e-6)")
    q.add_argument("--start", help="initial positions S0 (step 1), comma-separated")
    q.add_argument("--modes", type=int, default=None,
                   help=f"flexible modes in the ROM (1 to {MAX_ROM_MODES}, default 1)")
    q.add_argument("--eval-modes", type=int, default=None,
                   help=f"flexible modes of the evaluation model (up to {MAX_EVAL_MODES}, default 5)")
    q.add_argument("--grid", type=int, default=61,
                   help=f"grid points per axis (default 61; grid^sensors <= {MAX_EVALUATIONS:,})")
    q.add_argument("--u0", choices=("first", "ones"), default="first",
                   help="step-2 parameter u_i^1: e_1 ('first', default) or (1,...,1)")
    q.add_argument("--length", type=float, help="user beam: length L (default: the 3 ft beam)")
    q.add_argument("--EI", type=float, help="user beam: bending rigidity")
    q.add_argument("--rho", type=float, help="user beam: mass per unit length")
    q.add_argument("--beam-unit", default="m", help="user beam: length unit (default m)")
    q.add_argument("--format", choices=("json", "table"), default="table")
    q.add_argument("--quiet", action="store_true", help="no progress bar")
    q.set_defaults(func=_cmd_placement)
