"""``flexsym minimax``: Kwakernaak's minimax / mixed-sensitivity design (§3.2 of [Thesis]_).

The plant is one of the thesis's examples (``--example``), any proper plant
(``--num``/``--den``) or the n-mode modal transfer function of a structure
(``--structure`` preset or TOML file, ``--modes n``) from its actuator to the
displacement at ``--x``; the weights are the thesis's (3.26) (``--tau1``/``--tau2``;
Example 3.2's for ``--example 3.2``) or any rational V and W (``--V-num`` …).
The work is done by :func:`flexsym.minimax.minimax_design` (the thesis's weights)
and :func:`flexsym.minimax.mixed_sensitivity` (user weights).
"""
from __future__ import annotations

import argparse
import json
import math
import sys
import warnings

import numpy as np

from ..thesis import beam_3ft
from ..thesis.printed import P4_EXAMPLE_3_4
from ._common import CliError
from .structure import THESIS_PRESET, structure_from_arg, structure_option

__all__ = ["register"]

_EXAMPLES = {"3.2": "double integrator 1/s² of Table 3.1 with the weights of Example 3.2",
             "3.3": "collocated 3 ft beam, P_4 of Example 3.3",
             "3.4": "noncollocated P_4 = {}(s²+{})/(s²(s²+{})) of Example 3.4".format(
                 *P4_EXAMPLE_3_4.text)}
TAU_RANGE = (1e-3, 1e3)
"""Accepted time constants τ₁, τ₂.  Beyond them the weights' corner frequencies 1/τ lie many
decades from the plant's and the float64 search no longer finds the equalizer (Example 3.3 with
τ₁ = τ₂ = 10⁶ exhausted its starts; the weights' coefficients τ⁴ over- or underflow near 1e±80)."""
MAX_DEGREE = 20
"""Largest degree of a plant or weight polynomial given on the command line."""
MAX_COEFF = 1e12
"""Largest magnitude of a coefficient given on the command line."""
MAX_STARTS = 1000
"""Largest number of random starts of the search."""
MAX_MODES = (MAX_DEGREE - 2) // 2
"""Largest ``--modes`` of a structure: its plant's denominator, of degree 2·modes + 2 with the
rigid-body modes (which share s²), stays within :data:`MAX_DEGREE`."""


def _floats(text: str, option: str) -> list[float]:
    try:
        vals = [float(t) for t in text.replace(",", " ").split()]
    except ValueError as exc:
        raise ValueError(f"{option}: cannot parse coefficient list {text!r}") from exc
    if not vals:
        raise ValueError(f"{option}: empty coefficient list")
    if not all(math.isfinite(v) for v in vals):
        raise ValueError(f"{option}: coefficients must be finite, got {text!r}")
    if max(abs(v) for v in vals) > MAX_COEFF:
        raise ValueError(f"{option}: coefficients must be at most {MAX_COEFF:g} in magnitude")
    while len(vals) > 1 and vals[0] == 0.0:
        vals.pop(0)
    if not any(vals):
        raise ValueError(f"{option}: the polynomial is zero")
    if len(vals) - 1 > MAX_DEGREE:
        raise ValueError(f"{option}: degree {len(vals) - 1} > {MAX_DEGREE}")
    return vals


def _tau(value, option: str) -> float:
    if value is None:
        raise ValueError(f"{option} is required with the weights (3.26) (or give --V-num/--W-num)")
    if not (math.isfinite(value) and TAU_RANGE[0] <= value <= TAU_RANGE[1]):
        raise ValueError(f"{option} must be in [{TAU_RANGE[0]:g}, {TAU_RANGE[1]:g}], got {value!r}")
    return float(value)


def _structure_plant(args):
    """(num, den, description) of ``--structure`` with ``--x`` and ``--modes``.

    ``thesis-3ft`` is the dissertation's beam model itself,
    ``BeamModel(beam_3ft(), n).transfer_function(x)`` (the evaluation model of
    ``--example 3.3`` at n modes); any other structure is the modal model of its first n
    certified natural modes and its rigid-body modes (:func:`flexsym.leadlag.structure_model`,
    the structure's own actuator), whose float64 coefficients are formed in ball arithmetic
    and validated against the modal sum (:meth:`flexsym.modal.ModalModel.transfer_function`).
    """
    from ..errors import AssumptionError

    if args.example is not None or args.num is not None or args.den is not None:
        raise CliError("give one plant: --structure, --example or --num/--den, not several")
    if args.x is None:
        raise CliError("--structure needs --x (the sensor position, in the structure's unit)")
    n = 2 if args.modes is None else args.modes
    if not 1 <= n <= MAX_MODES:
        raise CliError(f"--modes must lie in [1, {MAX_MODES}], got {n}")
    x = args.x
    if not math.isfinite(x):
        raise CliError(f"--x must be finite, got {x}")
    try:
        if args.structure == THESIS_PRESET:
            from ..model import BeamModel

            beam = beam_3ft()
            if not 0 <= x <= beam.length:
                raise CliError(f"--x must lie in [0, {beam.length:g}] {beam.unit} "
                               f"({beam.name}), got {x:g}")
            tf = BeamModel(beam, n).transfer_function(x)
            what = {"structure": THESIS_PRESET, "name": beam.name, "unit": beam.unit,
                    "length": beam.length, "x": x, "modes": n, "actuator": "base force",
                    "model": "the dissertation's assumed-modes model (flexsym.model.BeamModel)"}
        else:
            from ..leadlag import structure_model

            st = structure_from_arg(args.structure)
            if not 0 <= x <= st.length:
                raise CliError(f"--x must lie in [0, {st.length:g}] {st.unit} ({st.name}), "
                               f"got {x:g}")
            G = structure_model(st, n, [("displacement", x)])
            tf = G.transfer_function()
            what = {"structure": args.structure, "name": st.name, "unit": st.unit,
                    "length": st.length, "x": x, "modes": n, "actuator": G.actuator.kind,
                    "actuator_x": float(G.actuator.x), "rigid_body_modes": G.rigid_body_modes,
                    "model": "natural modes (flexsym.leadlag.structure_model), coefficients in "
                             "ball arithmetic, validated against the modal sum"}
    except (AssumptionError, OverflowError, ValueError) as exc:
        raise CliError(f"--structure {args.structure}: {' '.join(str(exc).split())}") from None
    num = [float(c) for c in np.atleast_1d(tf.num[0][0])]
    den = [float(c) for c in np.atleast_1d(tf.den[0][0])]
    if not any(num):
        raise CliError(f"--x {x:g}: the structure fixes the displacement there (the plant from "
                       f"its {what['actuator']} is zero)")
    while num[0] == 0.0:
        num.pop(0)
    if len(den) - 1 > MAX_DEGREE:  # pragma: no cover - MAX_MODES keeps the degree within
        raise CliError(f"--modes {n}: plant degree {len(den) - 1} > {MAX_DEGREE}")
    return num, den, what


def _plant(args):
    if args.x is not None or args.modes is not None:
        raise CliError("--x and --modes need --structure")
    if args.example is not None:
        if args.num is not None or args.den is not None:
            raise ValueError("give either --example or --num/--den, not both")
        if args.example == "3.2":
            return [1.0], [1.0, 0.0, 0.0]
        if args.example == "3.3":
            from ..model import BeamModel
            tf = BeamModel(beam_3ft(), 1).transfer_function(0.0)
            return list(tf.num[0][0]), list(tf.den[0][0])
        return list(P4_EXAMPLE_3_4.num), list(P4_EXAMPLE_3_4.den)
    if args.num is None or args.den is None:
        raise ValueError("need --example or both --num and --den")
    num, den = _floats(args.num, "--num"), _floats(args.den, "--den")
    if len(den) < 2:
        raise ValueError("--den: the plant needs a denominator of degree >= 1")
    if len(num) > len(den):
        raise ValueError(f"--num: the plant must be proper (deg num = {len(num) - 1} > "
                         f"deg den = {len(den) - 1})")
    return num, den


def _user_weights(args):
    from ..minimax import Weights

    given = [args.V_num, args.V_den, args.W_num, args.W_den]
    if not any(v is not None for v in given):
        return None
    if args.V_num is None or args.W_num is None:
        raise ValueError("user weights need --V-num and --W-num (--V-den, --W-den default to 1)")
    if args.tau1 is not None or args.tau2 is not None:
        raise ValueError("give either --tau1/--tau2 (the weights (3.26)) or --V-*/--W-*, not both")
    a1, b1 = _floats(args.V_num, "--V-num"), _floats(args.V_den or "1", "--V-den")
    a2, b2 = _floats(args.W_num, "--W-num"), _floats(args.W_den or "1", "--W-den")
    if len(a1) > len(b1):
        raise ValueError(f"--V-num: V must be proper (deg {len(a1) - 1} > deg --V-den {len(b1) - 1}), "
                         "else V·S is improper")
    return Weights(a1, b1, a2, b2, label="user weights")


def _run(args: argparse.Namespace) -> int:
    from .. import minimax

    if args.starts < 1 or args.starts > MAX_STARTS:
        raise ValueError(f"--starts must be in [1, {MAX_STARTS}], got {args.starts}")
    if args.seed < 0 or args.seed > 2**32 - 1:
        raise ValueError(f"--seed must be in [0, 2**32 - 1], got {args.seed}")
    what = None
    if args.structure is not None:
        num, den, what = _structure_plant(args)
    else:
        num, den = _plant(args)
    w = _user_weights(args)     # with --example: the example's plant and the user's weights
    on = args.W_on
    if w is None:
        if on != "T":
            raise ValueError("--W-on KS needs user weights (--V-num, --W-num)")
        t1, t2 = _tau(args.tau1, "--tau1"), _tau(args.tau2, "--tau2")
        if args.example == "3.2":
            w = minimax.double_integrator_weights(t1, t2)
        else:
            w = minimax.flexible_weights(num, den, t1, t2, reading=args.reading)
    progress = (not args.quiet) and sys.stderr.isatty()
    # a start that diverges overflows in float64 (numpy RuntimeWarnings on stderr); the result
    # is judged by its equalizer certificate, so the search runs with them silenced
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        try:
            if args.V_num is None:
                r = minimax.minimax_design(num, den, w, starts=args.starts, seed=args.seed,
                                           progress=progress)
            else:
                r = minimax.mixed_sensitivity(num, den, w, on=on, starts=args.starts,
                                              seed=args.seed, progress=progress)
        except RuntimeError as exc:
            raise ValueError(str(exc)) from exc
    out = {"lambda": r.lam, "lower_bound": r.lower_bound,
           "controller": {"num": r.rho.tolist(), "den": r.sigma.tolist()},
           "closed_loop_poles": [[float(p.real), float(p.imag)] for p in r.closed_loop_poles],
           "equalizer_max_deviation": r.max_deviation, "identity_residual": r.identity_residual,
           "stable": r.stable, "on": r.on, "method": r.method, "starts_tried": r.starts_tried,
           "starts_converged": r.starts_converged, "notes": list(r.notes)}
    if what is not None:
        out["plant"] = {**what, "num": list(num), "den": list(den)}
    if args.format == "json":
        print(json.dumps(out, indent=2))
    else:
        lhs = "[VS; WT]" if r.on == "T" else "[VS; W_u CS]"
        if what is not None:
            print(f"plant: {what['name']}, {what['modes']} modes, {what['actuator']} to the "
                  f"displacement at x = {what['x']:g} {what['unit']}")
        print(f"lambda = ||{lhs}||_inf = {r.lam:.6g}   lower bound {r.lower_bound:.6g}   "
              f"stable = {r.stable}   max |Z/λ²−1| = {r.max_deviation:.2e}")
        print("controller num:", " ".join(f"{c:.6g}" for c in r.rho))
        print("controller den:", " ".join(f"{c:.6g}" for c in r.sigma))
        for p in np.sort_complex(r.closed_loop_poles):
            print(f"  pole {p.real:+.5g} {p.imag:+.5g}j")
        for n in r.notes:
            print("note:", n)
    return 0


def register(subparsers) -> None:
    """Add the ``minimax`` subcommand."""
    p = subparsers.add_parser(
        "minimax", help="Kwakernaak minimax / mixed-sensitivity design (§3.2)",
        description="Minimise sup_w |V S|^2 + |W T|^2 (or |V S|^2 + |W C S|^2 with --W-on KS) over "
                    "all stabilising compensators C.  lambda is the H-infinity norm of [VS; WT] "
                    "(of [VS; W CS]); lower_bound is a bound no compensator can beat.  Weights: the "
                    "thesis's (3.26) from --tau1/--tau2 (Example 3.2's for --example 3.2), or any "
                    "rational V and W from --V-num/--V-den/--W-num/--W-den (W may be improper).  "
                    "Plant: --example, --num/--den, or --structure with --x and --modes (the "
                    "n-mode modal transfer function from the structure's actuator to the "
                    "displacement at x; thesis-3ft is the dissertation's beam model).  Example: "
                    "flexsym minimax --structure cantilever-tip-mass --x 1 --modes 2 "
                    "--tau1 1 --tau2 0.1")
    p.add_argument("--example", choices=sorted(_EXAMPLES),
                   help="; ".join(f"{k}: {v}" for k, v in _EXAMPLES.items()))
    p.add_argument("--num", help="plant numerator, descending powers, e.g. '0.0121 0 0.0807'")
    p.add_argument("--den", help="plant denominator, descending powers (proper plant)")
    structure_option(p)
    p.add_argument("--x", type=float,
                   help="--structure: sensor position (displacement), in the structure's unit")
    p.add_argument("--modes", type=int,
                   help=f"--structure: flexible modes n (default 2, at most {MAX_MODES})")
    p.add_argument("--tau1", type=float, help="weights (3.26) / Example 3.2: tau1 > 0")
    p.add_argument("--tau2", type=float, help="weights (3.26) / Example 3.2: tau2 > 0")
    p.add_argument("--reading", choices=("power", "printed"), default="power",
                   help="W = (τ₂s)^{m+2}/Ψ (power, reproduces Table 3.2) or τ₂s^{m+2}/Ψ (as printed)")
    p.add_argument("--V-num", dest="V_num", help="user weight V on S: numerator (V proper)")
    p.add_argument("--V-den", dest="V_den", help="user weight V: denominator (default 1)")
    p.add_argument("--W-num", dest="W_num", help="user second weight: numerator (may be improper)")
    p.add_argument("--W-den", dest="W_den", help="user second weight: denominator (default 1)")
    p.add_argument("--W-on", dest="W_on", choices=("T", "KS"), default="T",
                   help="the second weight multiplies T (default) or C·S (control effort)")
    p.add_argument("--starts", type=int, default=40,
                   help=f"random starts after the structured ones (1..{MAX_STARTS}, default 40)")
    p.add_argument("--seed", type=int, default=0, help="seed of the random starts (>= 0)")
    p.add_argument("--format", choices=("json", "table"), default="table")
    p.add_argument("--quiet", action="store_true", help="no progress bar on stderr")
    p.set_defaults(func=_run)
