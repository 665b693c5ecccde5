"""A table of published and cross-checked SISO mixed-sensitivity problems (issue 14, item 4).

Each case names its source.  For each, :func:`flexsym.minimax.mixed_sensitivity` must find,
from its automatic starts alone, a certified stable equalizer whose λ agrees to 1e-6 (relative)
with an independent cross-check: slycot's SB10AD through :func:`flexsym.hinf.mixsyn_limit`
(the problem itself when SB10AD applies, else the ε-shifted problems extrapolated to ε → 0).
The 1e-6 is the issue's acceptance tolerance.  The comparison means something only if the
cross-check is itself better than that: SB10AD's γ-iteration stops within ~1e-8 (measured
agreement 1e-9 – 3e-9 where no shift is needed), and the cubic extrapolation in ε has an error
O(ε⁴) that its ``spread`` (the extrapolation with one shift fewer) estimates — asserted below
1e-6 (2.4e-7 on Example 3.2, where γ₀ agrees with λ to 3.7e-8).  Where mixsyn gives a wrong answer, the test pins
the failure as such: its γ lies below a proved lower bound.
"""
from __future__ import annotations

import numpy as np
import pytest

from flexsym.hinf import HAVE_SLYCOT, mixsyn_limit
from flexsym.minimax import (
    Weights,
    double_integrator_weights,
    flexible_weights,
    mixed_sensitivity,
    mixed_sensitivity_bounds,
)

needs_slycot = pytest.mark.skipif(not HAVE_SLYCOT, reason="slycot (SB10AD) is not installed")

SP_DEN = np.polymul([10.0, 1.0], np.polymul([0.05, 1.0], [0.05, 1.0]))
SP_WP = ([1 / 1.5, 10.0], [1.0, 1e-3])        # w_P = (s/M + ω_B)/(s + ω_B A), M = 1.5, A = 1e-4


def _p4():
    from flexsym.model import BeamModel
    from flexsym.thesis import beam_3ft

    tf = BeamModel(beam_3ft(), 1).transfer_function(0.0)
    return np.array(tf.num[0][0], float), np.array(tf.den[0][0], float)


def _case_ex33():
    num, den = _p4()
    return num, den, flexible_weights(num, den, 0.5, 0.1), "T"


# (id, builder returning (num, den, weights, on)); comment: the source
CASES = [
    # Skogestad & Postlethwaite, Multivariable Feedback Control (2nd ed.), Example 2.11:
    # S/KS design of P = 200/((10s+1)(0.05s+1)²) with w_P above and KS weight 1 (γ ≈ 1.37)
    ("sp2.11-wu1", lambda: ([200.0], SP_DEN, Weights(*SP_WP, [1.0], [1.0]), "KS")),
    # the same with KS weight 0.1 (a cheaper control effort)
    ("sp2.11-wu0.1", lambda: ([200.0], SP_DEN, Weights(*SP_WP, [0.1], [1.0]), "KS")),
    # Franklin, Powell & Emami-Naeini's DC servo 11.2/(s(s + 0.12)) with an integrating
    # performance weight (pole at the plant's pole s = 0) and a constant KS weight
    ("dc-servo", lambda: ([11.2], [1.0, 0.12, 0.0], Weights([0.5, 1.0], [1.0, 0.0], [0.1], [1.0]),
                          "KS")),
    # Kwakernaak's mixed-sensitivity tutorial (Automatica 29, 1993) / the Polynomial Toolbox's
    # mixed-sensitivity demo: double integrator 30/s², V = (s² + √2 s + 1)/s², and the
    # improper input weight c(1 + r s), c = 0.1, r = 0.1 (the compensator rolls off)
    ("kwak-double-int", lambda: ([30.0], [1.0, 0.0, 0.0],
                                 Weights([1.0, np.sqrt(2), 1.0], [1.0, 0.0, 0.0], [0.01, 0.1], [1.0]),
                                 "KS")),
    # non-minimum-phase plant (zero at +1), S/KS (constructed for this table)
    ("nmp", lambda: ([-1.0, 1.0], np.polymul([1.0, 1.0], [0.1, 1.0]),
                     Weights([0.5, 1.0], [1.0, 1e-2], [0.2], [1.0]), "KS")),
    # unstable plant 1/(s − 1), S/T with W·P biproper (constructed; augw cannot take it)
    ("unstable", lambda: ([1.0], [1.0, -1.0], Weights([0.5, 1.0], [1.0, 0.05], [0.5, 0.5], [1.0]),
                          "T")),
    # lightly damped plant, ζ = 0.01 (constructed), S/KS
    ("lightly-damped", lambda: ([1.0], [1.0, 0.02, 1.0],
                                Weights([0.5, 1.0], [1.0, 0.01], [0.1], [1.0]), "KS")),
    # Example 3.2 of the dissertation (Table 3.1's stable solution, λ = 2.3965)
    ("thesis-ex3.2", lambda: ([1.0], [1.0, 0.0, 0.0], double_integrator_weights(1.0, 1.0), "T")),
    # Example 3.3 of the dissertation: the collocated beam P_4 with the weights (3.26)
    pytest.param("thesis-ex3.3", _case_ex33, marks=pytest.mark.slow, id="thesis-ex3.3"),
]
NO_CROSS_CHECK = {
    # SB10AD did not return within 10 min on the ε-shifted problems (the double pole at 0
    # shifted, the improper W_u lifted): reported as a mixsyn failure; the certified equalizer
    # and the lower bounds are still checked
    "kwak-double-int": "mixsyn_limit does not return (SB10AD's γ-iteration)",
}
# every case costs seconds (SB10AD designs with a 40-digit check of each): the slow step
CASES = [c if hasattr(c, "marks") else pytest.param(*c, id=c[0], marks=pytest.mark.slow)
         for c in CASES]


@needs_slycot
@pytest.mark.parametrize("name, build", CASES)
def test_table_case(name, build):
    num, den, w, on = build()
    r = mixed_sensitivity(num, den, w, on=on, seed=0)
    assert r.stable and r.converged, (name, r.max_deviation, r.identity_residual)
    assert np.all(r.closed_loop_poles.real < 0)
    assert r.lower_bound <= r.lam * (1 + 1e-9)
    if name in NO_CROSS_CHECK:
        return
    lim = mixsyn_limit(num, den, w, on=on)
    assert lim.consistent and lim.spread < 1e-6, (name, lim.spread)
    assert abs(lim.gamma / r.lam - 1) < 1e-6, (name, lim.gamma, r.lam)


@needs_slycot
def test_mixsyn_failure_is_reported_as_such():
    """Issue 14: P = 1/(s² + s + 1), V = W_u = (s + 1)²/(s² + s + 1) (S/KS).  control.mixsyn
    returns γ ≈ 1.0337 with rcond 0 — below the pointwise lower bound 1.5119, which no
    stabilising compensator can beat: an impossible value.  The polynomial method's certified
    stable equalizer λ ≈ 1.5337 lies above the bound."""
    import warnings

    import control

    den = [1.0, 1.0, 1.0]
    wt = ([1.0, 2.0, 1.0], den)
    w = Weights(*wt, *wt)
    r = mixed_sensitivity([1.0], den, w, on="KS")
    b = mixed_sensitivity_bounds([1.0], den, w, on="KS")
    assert r.stable and r.converged and b.lower_bound <= r.lam
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        V = control.tf(*wt)
        _, _, (gam, rcond) = control.mixsyn(control.tf([1.0], den), w1=V, w2=V)
    assert gam < b.lower_bound          # below a proved bound: mixsyn's answer is wrong
    assert min(rcond) < 1e-12           # and SB10AD said as much in its condition numbers
