# ---
# jupyter:
#   jupytext:
#     text_representation:
#       extension: .py
#       format_name: percent
#       format_version: '1.3'
#       jupytext_version: 1.19.7
#   kernelspec:
#     display_name: Python 3 (ipykernel)
#     language: python
#     name: python3
# ---

# %% [markdown]
# # Robustness, certified: the dissertation's designs on the frequency-scale axis
#
# [Thesis] (`shared/seeds/000_42def49a44f32580.txt`) tests each design's robustness at
# *one* point: all modal frequencies of the 12th-order evaluation model lowered by 30 %
# (Table 3.3, f = 0.7), 25 % (Table 3.6, f = 0.75) or 35 % (Table 4.2, f = 0.65),
# ω_i → f ω_i.  Here every design is analysed over f ∈ [0.05, 20] with
# `flexsym.robust.stability_intervals`: each f where the closed loop changes stability is
# enclosed in a certified bracket (relative width ≤ 1e-12) and the state between brackets
# is proved by Routh's array.  Each step is an `assert` that fails if the numbers
# disagree.
#
# | Part | What |
# |---|---|
# | 1 | the certified intervals of the designs (the loops are `flexsym.claims.robust`'s) |
# | 2 | an independent check: models rebuilt from `beam.frequency_scaled(f)` just inside and outside each endpoint |
# | 3 | the designs side by side on the f axis |
# | 4 | certified margins and ‖S‖∞ of the nominally stable SISO designs |
# | 5 | a Monte Carlo study (each mode's frequency uncertain by ±30 %) on a Dask `LocalCluster` (`flexsym.study`) |
# | 6 | what it says about the text's conclusions |
#
# Two designs are left to the claims (`flexsym reproduce --only ROBUST`), to keep this
# notebook under a minute: the computed equalizer for τ = (1.6, .04) (a 2-minute
# continuation) and the state-space design of Table 3.3 (a least-squares fit).  Their
# certified results are quoted in part 6.

# %%
from __future__ import annotations

import sys
import time

import matplotlib

if "ipykernel" not in sys.modules:
    matplotlib.use("Agg")

from flexsym.claims import robust as designs  # noqa: E402
from flexsym.model import BeamModel  # noqa: E402
from flexsym.plots import frequency_loci_plot, stability_intervals_plot  # noqa: E402
from flexsym.robust import margins  # noqa: E402

T0 = time.perf_counter()
KEYS = ("3.2-0.5-printed", "3.2-0.5-computed", "3.2-1.6-printed", "3.6-Kh1e5", "3.6-Kh1e4",
        "4.2-siso", "4.2-arbitrary", "4.2-optimal")

# %% [markdown]
# ## 1. Certified stability intervals over f ∈ [0.05, 20]

# %%
results = {}
for k in KEYS:
    d, res = designs.design(k), designs.frequency_intervals(k)
    results[k] = res
    assert res.complete, k
    print(f"{d.label:<48} {designs._summary(res)}; tested f = {d.tested:g}: "
          f"{'stable' if res.state(d.tested) else 'unstable'} (text: "
          f"{ {True: 'stable', False: 'unstable', None: 'not tested'}[d.text_stable]})")
    for b in res.boundaries:
        assert b.certified and float(b.where.rad()) <= 1e-12 * float(b.where.mid()), (k, b)

# %% [markdown]
# What the text says at its tested point holds for every design tested there — but the
# τ = (0.5, 0.1) compensator of Table 3.2, never tested by the text, would *not* survive
# the 30 % drop of Table 3.3:

# %%
for k in KEYS:
    d = designs.design(k)
    if d.text_stable is None:                    # τ = (0.5, 0.1): not tested in the text
        assert results[k].state(0.7) is False
    else:
        assert results[k].state(d.tested) is d.text_stable, k

# %% [markdown]
# ## 2. An independent check of the endpoints
#
# The certificate works on the characteristic polynomial of the loop (the beam in ball
# arithmetic, P_f(s) = f⁻²P(s/f)).  Here the SISO loops are rebuilt from scratch at
# f(1 ± 10⁻⁶) around every interior endpoint — `BeamModel(beam.frequency_scaled(f), 5)`,
# its modes and residues recomputed — and the float64 closed-loop eigenvalues must be
# stable inside and unstable outside.

# %%
import control  # noqa: E402

checked = 0
for k in ("3.2-0.5-printed", "3.6-Kh1e5", "3.6-Kh1e4"):
    d, res = designs.design(k), results[k]
    (num, den), x = d.data
    C = control.tf([float(c) for c in num], [float(c) for c in den])
    for iv in res.stable:
        for end, inward in ((iv.lo, 1), (iv.hi, -1)):
            if end is res.intervals[0].lo or end is res.intervals[-1].hi:
                continue
            for side in (1, -1):
                f = float(end.mid()) * (1 + side * inward * 1e-6)
                P = BeamModel(designs.BEAM.frequency_scaled(f), 5).transfer_function(x)
                worst = control.feedback(P * C, 1).poles().real.max()
                assert (worst < 0) == (side == 1), (k, f, worst)
                checked += 1
print(f"{checked} points just inside/outside the certified endpoints agree")

# %% [markdown]
# ## 3. The designs side by side on the f axis
#
# Green: certified stable, red: certified unstable; ▼ the point the text tests.

# %%
fig = stability_intervals_plot({designs.design(k).label: results[k] for k in KEYS},
                               marks={designs.design(k).label: designs.design(k).tested
                                      for k in KEYS},
                               title="certified stability over the frequency scale f")

# %%
fs, roots = designs.loci("3.6-Kh1e5", count=81)
fig = frequency_loci_plot(fs, roots, results["3.6-Kh1e5"], marks=[0.75],
                          title="lead-lag K_h = 1e5 (Table 3.6): closed-loop roots over f")
agree = sum((r.real.max() < 0) == results["3.6-Kh1e5"].state(float(f))
            for f, r in zip(fs, roots) if results["3.6-Kh1e5"].state(float(f)) is not None)
print(f"float64 eigenvalues agree with the certificate at {agree} of {len(fs)} points")

# %% [markdown]
# ## 4. Certified margins of the nominally stable SISO designs
#
# Gain, phase and modulus margins and ‖S‖∞ (`flexsym.robust.margins`, enclosures of
# relative width 1e-6), against python-control's float64 `stability_margins`: its phase
# margin must lie in the enclosure; its modulus margin is the minimum of ``|1 + L|`` over the
# frequencies it evaluates, so it can only be *above* the true minimum (up to float64
# rounding) — the certified lower bound must not exceed it.

# %%
for k in ("3.2-0.5-printed", "3.2-1.6-printed", "3.6-Kh1e5"):
    d = designs.design(k)
    (num, den), x = d.data
    m = margins(BeamModel(designs.BEAM, 5), (num, den), x=x)
    L = BeamModel(designs.BEAM, 5).transfer_function(x) * control.tf(
        [float(c) for c in num], [float(c) for c in den])
    gm, pm, sm, *_ = control.stability_margins(L)
    gl, gu = m.gain_margin_lower, m.gain_margin_upper
    print(f"{d.label:<48} stable gains k ∈ ({gl.upper:.3g}, {gu.lower:.4g}), "
          f"PM {m.phase_margin.lower:8.3f}°, min|1+L| {m.modulus_margin.lower:.4f}, "
          f"‖S‖∞ ≤ {m.hinf_S.upper:.4g}")
    assert m.phase_margin.contains(pm, 1e-9) and m.modulus_margin.lower <= sm * (1 + 1e-12)
    print(f"    python-control: PM {pm:.6f}°, min|1+L| {sm:.10f} "
          f"({sm / m.modulus_margin.upper - 1:+.1e} relative to the certified upper bound)")

# %% [markdown]
# ## 5. A Monte Carlo study on a Dask LocalCluster
#
# The text's perturbation moves every frequency by the same factor.  A study perturbs each
# flexible mode's frequency *independently* by up to ±30 % (uniform), 400 samples per
# design, every sample certified by exact Routh (`flexsym.study`), run as Dask tasks on a
# two-worker `LocalCluster`; the table is the same as a serial run's (each chunk seeded from
# the spec, not from the worker).

# %%
from flexsym.study import StudySpec, run_study  # noqa: E402
from flexsym.thesis.printed import TABLE_3_2  # noqa: E402

beam = designs.BEAM


def spec_for(tau):
    pr = TABLE_3_2[tau]
    return StudySpec.from_toml(f"""
study = "monte-carlo"
seed = 2026
samples = 400
chunk = 100
[plant]
kind = "beam"
length = {beam.length!r}
EI = {beam.EI!r}
rho = {beam.rho!r}
unit = "ft"
modes = 5
x = 0.0
sensor = "displacement"
damping = 0.0
[controller]
num = {[float(c) for c in pr.rho]}
den = {[float(c) for c in pr.sigma]}
[perturbation]
frequency_pct = 30.0
""")


from distributed import Client, LocalCluster  # noqa: E402

# worker processes in a Jupyter kernel; run as a plain script (no `if __name__ == "__main__"`
# guard, which spawned worker processes would need) the two workers are threads
studies = {}
with LocalCluster(n_workers=2, threads_per_worker=1, processes="ipykernel" in sys.modules,
                  dashboard_address=":0") as cluster, Client(cluster) as client:
    for tau in ((0.5, 0.1), (1.6, 0.04)):
        studies[tau] = run_study(spec_for(tau), scheduler=client)
serial = run_study(spec_for((0.5, 0.1)), serial=True)
assert serial.table.equals(studies[(0.5, 0.1)].table)
for tau, r in studies.items():
    s = r.summary
    print(f"minimax τ = {tau}: {s['stable']} of {s['samples']} certified stable, fraction "
          f"{s['fraction_stable']:.3f} (95 % Wilson interval [{s['ci_low']:.3f}, "
          f"{s['ci_high']:.3f}]), undecided {s['undecided']}")
    assert s["nominal_stable"]
assert studies[(1.6, 0.04)].summary["fraction_stable"] >= \
    studies[(0.5, 0.1)].summary["fraction_stable"]

# %% [markdown]
# ## 6. What it says about the text's conclusions
#
# * **Minimax vs state-space (§3.2.4, §5: "controllers obtained with the minimax approach
#   have a better robustness").**  The printed τ = (1.6, .04) compensator of Table 3.3 is
#   certified stable on the *whole* range f ∈ [0.05, 20] — far beyond the tested 30 %.  But
#   the other printed minimax compensator, τ = (0.5, 0.1) of Table 3.2, is stable only for
#   f ∈ (0.9021, 1.3130): a 10 % frequency drop destabilises it.  The robustness belongs
#   to the choice of τ, not to the minimax method as such; the computed equalizer for
#   τ = (1.6, .04) (claim `robust.table3.3.minimax`) survives f = 0.7 only narrowly, its
#   interval around 1 being (0.6917, 1.1612).  The state-space design of Table 3.3, as
#   reconstructed by fitting its printed perturbed poles, is certified unstable at every
#   f ∈ [0.05, 20], f = 1 included (claim `robust.table3.3.statespace`, refuted): the
#   ranking holds, but vacuously in the reconstruction.
# * **Lead-lag (Table 3.6, "adequate robustness").**  Stable for f ∈ (0.7051, 1.2646)
#   with K_h = 1e5 and (0.6848, 1.2755) with 1e4: the 25 % drop is survived with a 4.5 %
#   (resp. 6.5 %) reserve, and a 27 % *rise* of the frequencies destabilises the loop —
#   robustness in one direction only, close to its limit.
# * **Sensor placement (Table 4.2, "the only one that remains stable").**  The optimal
#   SIMO design is certified stable for every f > 0.6232 in the range (up to 20): robust
#   upwards without limit and 2.7 % beyond the tested 35 % drop.  The SISO and
#   SIMO (0.2, 0.4) designs, as reconstructed, are unstable on the whole range, f = 1
#   included (spillover into the undamped residual modes), so they never "remain" stable.
# * **Independent frequency errors (part 5).**  With each mode's frequency off by up to
#   ±30 % independently, the τ = (1.6, .04) design keeps every sample stable, the
#   τ = (0.5, 0.1) design only a fraction — the one-point test of the text cannot show
#   this difference.

# %%
print(f"done in {time.perf_counter() - T0:.1f} s")
