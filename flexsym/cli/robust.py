"""``flexsym robust``: certified stability intervals over a parameter, margins, ‖S‖∞, ‖T‖∞.

The loop is one of the dissertation's designs (``--example 3.3`` minimax, ``3.5``
lead-lag, ``4.2`` observer designs; evaluated on the 12th-order model) or a user's:
a structure (``--structure`` preset, TOML file or ``thesis-3ft``), a sensor at ``--x``
and a compensator ``--controller-num``/``--controller-den``.  The work is done by
:func:`flexsym.robust.stability_intervals` and :func:`flexsym.robust.margins`.
"""
from __future__ import annotations

import argparse
import decimal
import json
import math
from pathlib import Path

from ._common import CliError, upper_str

__all__ = ["register"]

PARAMETERS = {"frequency-scale": "f", "gain": "k"}
"""``--parameter`` names → the family's parameter (ω_i → f ω_i; controller gain k)."""
MAX_MODES = 40
"""Largest ``--modes`` of a user structure (a loop of order ~2·modes + controller)."""
MAX_DEGREE = 20
"""Largest degree of a controller polynomial given on the command line."""
RANGE_LIMIT = 1e6
"""Largest magnitude of a ``--range`` end."""
_DESIGNS_42 = {"siso": "4.2-siso", "arbitrary": "4.2-arbitrary", "optimal": "4.2-optimal"}


def _floats(text: str, option: str) -> list[float]:
    try:
        vals = [float(t) for t in text.replace(",", " ").split()]
    except ValueError as exc:
        raise CliError(f"{option}: cannot parse coefficient list {text!r}") from exc
    if not vals or not all(math.isfinite(v) for v in vals):
        raise CliError(f"{option}: need finite numbers, got {text!r}")
    if len(vals) > MAX_DEGREE + 1:
        raise CliError(f"{option}: degree at most {MAX_DEGREE}")
    if all(v == 0 for v in vals):
        raise CliError(f"{option}: the polynomial is identically zero")
    return vals


def _decimal_str(v: float, up: bool, digits: int = 17) -> str:
    """The float v as a decimal rounded outward (up or down) to ``digits`` significant digits,
    so a printed lower bound is never above, an upper bound never below the float."""
    if math.isinf(v):
        return "inf" if v > 0 else "-inf"
    with decimal.localcontext() as ctx:
        ctx.prec = digits
        ctx.rounding = decimal.ROUND_CEILING if up else decimal.ROUND_FLOOR
        return str(+decimal.Decimal(v))


def _bound(b) -> dict:
    return {"lower": _decimal_str(b.lower, False), "upper": _decimal_str(b.upper, True)}


def _user_structure(name: str):
    from ..structure import PRESETS, load_structure, preset

    if name in PRESETS:
        return preset(name)
    p = Path(name)
    if p.suffix == ".toml" or p.exists():
        if not p.is_file():
            raise CliError(f"--structure {name}: no such file")
        return load_structure(p)
    raise CliError(f"--structure {name!r}: not a preset ({', '.join(['thesis-3ft', *PRESETS])}) "
                   "or a TOML file")


def _loop(args):
    """(family builder, margins callable, description, nominal parameter value)."""
    from .. import robust

    par = PARAMETERS[args.parameter]
    user = [args.structure, args.controller_num, args.controller_den, args.x]
    if args.example is not None and any(v is not None for v in user):
        raise CliError("give either --example or a user loop (--structure, --x, "
                       "--controller-num/-den), not both")
    if args.example is None:
        return _user_loop(args, par)
    for opt, ok in (("--tau1/--tau2/--printed", args.example == "3.3" or (
            args.tau1 is None and args.tau2 is None and not args.printed)),
            ("--Kh", args.example == "3.5" or args.Kh is None),
            ("--design", args.example == "4.2" or args.design is None)):
        if not ok:
            raise CliError(f"{opt} does not apply to --example {args.example}")
    from ..claims import robust as designs
    from ..model import BeamModel

    if args.example == "3.3":
        from ..thesis.printed import TABLE_3_2

        tau = (0.5 if args.tau1 is None else args.tau1, 0.1 if args.tau2 is None else args.tau2)
        for v, o in zip(tau, ("--tau1", "--tau2")):
            if not (math.isfinite(v) and 1e-6 <= v <= 1e6):
                raise CliError(f"{o} must lie in [1e-6, 1e6], got {v}")
        if args.printed:
            if tau not in TABLE_3_2:
                raise CliError(f"--printed: Table 3.2 prints compensators for τ = "
                               f"{', '.join(str(t) for t in TABLE_3_2)} only, got {tau}")
            ctrl = designs._printed_minimax(tau)
        else:
            ctrl = designs._computed_minimax(tau)
        what = f"Example 3.3 minimax τ = {tau} ({'printed' if args.printed else 'computed'})"
        return _siso(BeamModel(designs.BEAM, 5), ctrl, 0.0, par, what)
    if args.example == "3.5":
        Kh = 1e5 if args.Kh is None else args.Kh
        if not (math.isfinite(Kh) and 0 < Kh <= 1e12):
            raise CliError(f"--Kh must lie in (0, 1e12], got {Kh}")
        from ..thesis.printed import EXAMPLE_3_5_X

        return _siso(BeamModel(designs.BEAM, 5), designs._leadlag(Kh), float(EXAMPLE_3_5_X), par,
                     f"Example 3.5 lead-lag K_h = {Kh:g}")
    d = designs.design(_DESIGNS_42[args.design or "optimal"])
    pos, rat, rom, K, L = d.data
    plant = d.plant()

    def family():
        return robust.observer_family(plant, rom, K, L, par)

    def margins(rtol):
        import control
        import numpy as np

        Ae, Be, Ce = plant
        n, r = Ae.shape[0], rom[0].shape[0]
        A_L = np.block([[Ae, np.zeros((n, r))],
                        [L @ Ce, rom[0] - rom[1] @ K - L @ rom[2]]])
        loop = control.ss(A_L, np.vstack([Be, np.zeros((r, 1))]),
                          np.hstack([np.zeros((1, n)), K]), [[0.0]])
        return robust.margins(loop, rtol=rtol)
    return family, margins, f"Example 4.2 {d.label}, loop broken at the plant input"


def _siso(plant, ctrl, x, par, what):
    from .. import robust

    def family():
        return robust.loop_family(plant, ctrl, parameters=(par,), x=x)

    def margins(rtol):
        return robust.margins(plant, ctrl, x=x, rtol=rtol)
    return family, margins, what


def _user_loop(args, par):
    from ..errors import AssumptionError

    if args.structure is None or args.controller_num is None or args.x is None:
        raise CliError("a user loop needs --structure, --x and --controller-num "
                       "(and --controller-den, default 1)")
    num = _floats(args.controller_num, "--controller-num")
    den = _floats(args.controller_den or "1", "--controller-den")
    if den[0] == 0:
        raise CliError("--controller-den: the leading coefficient must not be 0")
    if not 1 <= args.modes <= MAX_MODES:
        raise CliError(f"--modes must lie in [1, {MAX_MODES}], got {args.modes}")
    if not math.isfinite(args.x):
        raise CliError(f"--x must be finite, got {args.x}")
    kind = {"displacement": "position", "velocity": "rate"}[args.sensor]
    try:
        if args.structure == "thesis-3ft":
            from ..model import BeamModel
            from ..thesis import beam_3ft

            beam = beam_3ft()
            if not 0 <= args.x <= beam.length:
                raise CliError(f"--x must lie in [0, {beam.length}] ft, got {args.x}")
            return _siso_sensor(BeamModel(beam, args.modes), (num, den), args.x, kind, par,
                                f"thesis 3 ft beam, {args.modes} modes")
        from ..leadlag import structure_model

        s = _user_structure(args.structure)
        if not 0 <= args.x <= s.length:
            raise CliError(f"--x must lie in [0, {s.length}] {s.unit}, got {args.x}")
        G = structure_model(s, args.modes, sensors=[(args.sensor, args.x)]).state_space()
    except AssumptionError as exc:
        raise CliError(str(exc)) from exc
    from .. import robust

    e = -2 if args.sensor == "displacement" else -1

    def family():
        return robust.loop_family(G, (num, den), parameters=(par,), gain_exponent=e)

    def margins(rtol):
        return robust.margins(G, (num, den), rtol=rtol)
    return family, margins, f"{s.name or args.structure}, {args.modes} modes, {args.sensor} " \
                            f"sensor at x = {args.x:g}"


def _siso_sensor(model, ctrl, x, kind, par, what):
    from .. import robust

    def family():
        return robust.loop_family(model, ctrl, parameters=(par,), x=x, sensor=kind)

    def margins(rtol):
        return robust.margins(model, ctrl, x=x, sensor=kind, rtol=rtol)
    return family, margins, what


def _range(args, par) -> tuple[str, str]:
    lo, hi = args.range
    for v in (lo, hi):
        if not math.isfinite(v) or abs(v) > RANGE_LIMIT:
            raise CliError(f"--range: ends must be finite, |value| <= {RANGE_LIMIT:g}, got {v}")
    if not lo < hi:
        raise CliError(f"--range: empty range [{lo}, {hi}] (need LO < HI)")
    if par == "f" and lo < 0:
        raise CliError(f"--range: a frequency scale is >= 0, got LO = {lo}")
    if not lo <= 1 <= hi:
        raise CliError(f"--range must contain the nominal value 1, got [{lo}, {hi}]")
    return repr(lo), repr(hi)


def _run(args: argparse.Namespace) -> int:
    from .. import robust
    from ..errors import AssumptionError

    par = PARAMETERS.get(args.parameter)
    if par is None:  # pragma: no cover - argparse's choices
        raise CliError(f"--parameter: unknown {args.parameter!r}")
    if not 1e-12 <= args.rtol <= 0.1:
        raise CliError(f"--rtol must lie in [1e-12, 0.1], got {args.rtol}")
    lo, hi = _range(args, par)
    family, margins_fn, what = _loop(args)
    try:
        fam = family()
    except AssumptionError as exc:
        raise CliError(str(exc)) from exc
    res = robust.stability_intervals(fam, lo, hi)
    nominal = res.state(1.0)
    out = {"loop": what, "parameter": args.parameter, "range": [lo, hi],
           "nominal_stable": nominal is True,
           "stable_intervals": [{"lo": d["lo"], "hi": d["hi"],
                                 "lo_radius": upper_str(iv.lo.rad()),
                                 "hi_radius": upper_str(iv.hi.rad())}
                                for iv, d in ((iv, iv.to_dict(17)) for iv in res.stable)],
           "complete": res.complete, "method": res.method}
    if nominal is True:
        try:
            m = margins_fn(args.rtol)
        except AssumptionError as exc:  # pragma: no cover - stability was just proved
            raise CliError(str(exc)) from exc
        out["margins"] = {"gain_db": _bound(m.gain_margin_db),
                          "phase_deg": _bound(m.phase_margin),
                          "delay_s": _bound(m.delay_margin), "modulus": _bound(m.modulus_margin)}
        out["hinf_S"], out["hinf_T"] = _bound(m.hinf_S), _bound(m.hinf_T)
        out["notes"] = list(m.notes)
    else:
        out["margins"] = out["hinf_S"] = out["hinf_T"] = None
        out["notes"] = ["the nominal closed loop is not stable: no margins"]
    if args.format == "json":
        print(json.dumps(out, indent=2, ensure_ascii=False))
        return 0
    print(f"{what}; parameter {args.parameter} over [{lo}, {hi}] ({res.method})")
    print(f"nominal closed loop stable: {nominal is True}")
    for iv in out["stable_intervals"] or [{"lo": None}]:
        if iv["lo"] is None:
            print("stable nowhere in the range")
        else:
            print(f"  stable on ({iv['lo']} ± {iv['lo_radius']}, {iv['hi']} ± {iv['hi_radius']})")
    if out["margins"]:
        for k, v in {**out["margins"], "hinf_S": out["hinf_S"], "hinf_T": out["hinf_T"]}.items():
            print(f"  {k:10s} [{v['lower']}, {v['upper']}]")
    for n in out["notes"]:
        print("note:", n)
    return 0


def register(subparsers) -> None:
    """Add the ``robust`` subcommand."""
    p = subparsers.add_parser(
        "robust", help="certified stability intervals and margins of a closed loop",
        description="Certified stability intervals of a closed loop over one parameter "
                    "(frequency-scale: every modal frequency ω_i → f ω_i; gain: the "
                    "compensator's gain k), each endpoint an enclosure (decimal ± radius, "
                    "radii rounded up); the loop is stable on every listed open interval and "
                    "unstable elsewhere in the range.  Then the nominal loop's certified gain, "
                    "phase, delay and modulus margins and ‖S‖∞, ‖T‖∞ ([lower, upper]).  "
                    "Example: flexsym robust --example 3.3 --tau1 0.5 --tau2 0.1 "
                    "--parameter frequency-scale --range 0.05 20 --format json")
    p.add_argument("--example", choices=("3.3", "3.5", "4.2"),
                   help="3.3: minimax (--tau1, --tau2, --printed); 3.5: lead-lag (--Kh); "
                        "4.2: observer design (--design); all on the 12th-order model")
    p.add_argument("--tau1", type=float, help="--example 3.3: τ₁ (default 0.5)")
    p.add_argument("--tau2", type=float, help="--example 3.3: τ₂ (default 0.1)")
    p.add_argument("--printed", action="store_true",
                   help="--example 3.3: the compensator printed in Table 3.2 (τ = (0.5, 0.1) "
                        "or (1.6, 0.04)) instead of the computed one")
    p.add_argument("--Kh", type=float, help="--example 3.5: compensator gain (default 1e5)")
    p.add_argument("--design", choices=tuple(_DESIGNS_42),
                   help="--example 4.2: which design of Table 4.2 (default optimal)")
    p.add_argument("--structure", help="user loop: a preset (thesis-3ft, slewing-link, "
                   "cantilever-tip-mass, free-free) or a TOML file (see flexsym.structure)")
    p.add_argument("--modes", type=int, default=5,
                   help=f"user loop: flexible modes (default 5, at most {MAX_MODES})")
    p.add_argument("--x", type=float, help="user loop: sensor position (structure's unit)")
    p.add_argument("--sensor", choices=("displacement", "velocity"), default="displacement",
                   help="user loop: what the sensor measures")
    p.add_argument("--controller-num", dest="controller_num",
                   help="user loop: compensator numerator, descending powers")
    p.add_argument("--controller-den", dest="controller_den",
                   help="user loop: compensator denominator (default 1); the loop must be proper")
    p.add_argument("--parameter", choices=tuple(PARAMETERS), default="frequency-scale")
    p.add_argument("--range", nargs=2, type=float, default=[0.05, 20.0], metavar=("LO", "HI"),
                   help=f"parameter range, containing 1 (default 0.05 20; |ends| <= "
                        f"{RANGE_LIMIT:g})")
    p.add_argument("--rtol", type=float, default=1e-6,
                   help="relative tolerance of the margins' enclosures (default 1e-6)")
    p.add_argument("--format", choices=("json", "table"), default="table")
    p.set_defaults(func=_run)
