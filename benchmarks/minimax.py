"""Benchmark: the polynomial mixed-sensitivity solver against python-control's mixsyn, on the table.

For every case of the test table of issue 14 (``tests/test_minimax_table.py``: S&P Example 2.11,
the DC servo, Kwakernaak's double integrator, non-minimum-phase, unstable, lightly damped plants
and the dissertation's Examples 3.2 and 3.3), in the same run:

* ``flexsym.minimax.mixed_sensitivity`` — the certified stable equalizer from the automatic
  starts (time, λ, the starts tried);
* one slycot H∞ design ``flexsym.hinf.mixsyn_design`` of the problem itself, or, where SB10AD
  cannot take it (imaginary-axis poles or zeros), of the ε-shifted problem at the smallest ε that
  ``mixsyn_limit`` used; and ``mixsyn_limit`` (all its shifts and the extrapolation to ε → 0).

It prints the time ratios (mixsyn / minimax) and each method's attained cost
sup_ω (|VS|² + |WT|²)^{1/2} (for mixsyn: evaluated on a dense grid from its own controller)
relative to the certified λ (for a shifted case that is the cost on the shifted problem, whose
optimum differs from λ by O(ε)), and γ₀/λ − 1 for the extrapolated γ.  No timing is asserted
anywhere.

Run:  python benchmarks/minimax.py [--repeat 1] [--only NAME]
"""
from __future__ import annotations

import argparse
import importlib.util
import pathlib
import statistics
import time

from flexsym.errors import HinfError
from flexsym.hinf import HAVE_SLYCOT, mixsyn_design, mixsyn_limit
from flexsym.minimax import mixed_sensitivity

ROOT = pathlib.Path(__file__).resolve().parents[1]


def _table():
    spec = importlib.util.spec_from_file_location("_table", ROOT / "tests" / "test_minimax_table.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return [(c.values[0], c.values[1], mod.NO_CROSS_CHECK.get(c.values[0])) for c in mod.CASES]


def _timed(fn, repeat):
    times, out = [], None
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times), out


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--repeat", type=int, default=1)
    p.add_argument("--only", help="run one case of the table")
    args = p.parse_args(argv)
    if not HAVE_SLYCOT:
        print("slycot is not installed: nothing to compare with")
        return 1
    print(f"{'case':<16} {'λ (certified)':>14} {'t_mm [s]':>9} {'starts':>6} "
          f"{'t_mixsyn':>9} {'ratio':>6} {'att/λ−1':>9} {'t_limit':>8} {'ratio':>6} "
          f"{'γ₀/λ−1':>9}  note")
    for name, build, skip in _table():
        if args.only and name != args.only:
            continue
        num, den, w, on = build()
        t_mm, r = _timed(lambda: mixed_sensitivity(num, den, w, on=on, seed=0), args.repeat)
        note = "" if r.stable and r.converged else "minimax NOT certified"
        try:
            if skip:
                raise HinfError(skip)
            t_lim, lim = _timed(lambda: mixsyn_limit(num, den, w, on=on), args.repeat)
            eps = min(h.eps for h in lim.designs)
            t_h, h = _timed(lambda: mixsyn_design(num, den, w, eps, on=on,
                                                  realization=lim.designs[-1].realization),
                            args.repeat)
            att = h.achieved / r.lam - 1
            g0 = lim.gamma / r.lam - 1
            if lim.extrapolated:
                note += f" mixsyn at ε = {eps:.3g} (axis roots), γ₀ extrapolated"
        except HinfError as exc:
            t_h = t_lim = att = g0 = float("nan")
            note += f" mixsyn failed: {str(exc)[:50]}"
        print(f"{name:<16} {r.lam:14.10g} {t_mm:9.3f} {r.starts_tried:6d} {t_h:9.3f} "
              f"{t_h / t_mm:6.2f} {att:9.2e} {t_lim:8.3f} {t_lim / t_mm:6.2f} {g0:9.2e} {note}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
