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
# # Chapter III, §3.2 — Kwakernaak's frequency-minimax design, checked
#
# This notebook walks through §3.2 of [Thesis] (`shared/seeds/000_42def49a44f32580.txt`,
# eqs. (3.16)–(3.34), Theorem 3.2, Examples 3.2–3.3, Tables 3.1–3.3) with
# `flexsym.minimax` and `flexsym.hinf`.  Every check is an `assert` that fails
# if the numbers disagree; the printed values enter only as comparison targets (they
# live in `flexsym.claims.ch3_minimax`, one copy for the whole package).
#
# | Part | Dissertation | What is checked |
# |---|---|---|
# | 1 | Example 3.3, (3.25) | the design model P₄ of the calibrated 3 ft beam |
# | 2 | (3.21), (3.26), a)–d) | the weights and the assumptions, with a violation |
# | 3 | (3.24), (3.27) | λ₀ computed from its definition vs the printed closed form |
# | 4 | Example 3.2, Table 3.1 | direct method (3.23) vs parametrization (3.28)–(3.34) |
# | 5 | Example 3.3, Table 3.2 | the stable equalizer for τ = (0.5, 0.1); \|VS\|² + \|WT\|² = λ² on a grid and as a polynomial identity |
# | 6 | Table 3.2 | closed-loop poles with the 12th-order evaluation model |
# | 7 | Table 3.3, Figs. 3.12–3.14 | the 30 % frequency drop; step response and Bode plots |
# | 8 | (3.19)–(3.20) | λ against slycot's state-space H∞ γ with the jω-axis singularities shifted by ε |
#
# Run it as `python notebooks/ch3_minimax.py`, or convert it with jupytext;
# `tests/test_notebooks.py` executes it in a Jupyter kernel.

# %%
from __future__ import annotations

import sys
import time

import matplotlib

if "ipykernel" not in sys.modules:  # plain `python notebooks/...py`: headless, no window
    matplotlib.use("Agg")
import control  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import sympy as sp  # noqa: E402

import flexsym  # noqa: E402
from flexsym.claims.calibration import spread  # noqa: E402
from flexsym.claims.compare import THESIS_READING, agrees, match  # noqa: E402  (printed vs computed)
from flexsym.hinf import HAVE_SLYCOT, cost_profile, mixsyn_sweep  # noqa: E402
from flexsym.minimax import (  # noqa: E402
    AssumptionError,
    Weights,
    check_assumptions,
    double_integrator_weights,
    flexible_weights,
    lambda0,
    minimax_design,
    minimax_direct,
    minimax_parametrized,
)
from flexsym.model import BeamModel  # noqa: E402
from flexsym.plots import equalizer_plot, mixsyn_trend_plot, pole_map_plot, step_bode_plot  # noqa: E402
from flexsym.thesis import beam_3ft  # noqa: E402
from flexsym.thesis.printed import (  # noqa: E402  (the printed data, typed once)
    P4_EXAMPLE_3_3, TABLE_3_1, TABLE_3_2, TABLE_3_3_MINIMAX, lambda0_closed_form,
)

T_START = time.perf_counter()
print("flexsym", flexsym.__version__, "| control", control.__version__, "| slycot available:", HAVE_SLYCOT)


def poly_str(p, var="s"):
    return str(sp.Poly(np.round(np.asarray(p, float), 6).tolist(), sp.Symbol(var)).as_expr())


# %% [markdown]
# ## 1. The design model P₄ (Example 3.3)
#
# The ROM of (3.25) with the rigid-body mode and the first flexible mode.  The design is
# made on P₄ as printed, 0.0121(s² + 6.67)/(s²(s² + 17.24)) (the plant the thesis designed
# on); the calibrated 3 ft beam (`beam_3ft()`, collocated sensor x = 0) gives the same ROM
# to the printed digits (`flexsym.claims.compare`: half a unit of the last printed digit).

# %%
beam = beam_3ft()
tf4 = BeamModel(beam, 1).transfer_function(0.0)
num4, den4 = np.array(tf4.num[0][0], float), np.array(tf4.den[0][0], float)
print("beam ROM numerator  :", poly_str(num4))
print("beam ROM denominator:", poly_str(den4))
gain_t, zero_t, pole_t = P4_EXAMPLE_3_3.text
assert agrees(gain_t, num4[0]) and agrees(zero_t, num4[2] / num4[0]) and agrees(pole_t, den4[2])
assert den4[3] == 0 and den4[4] == 0 and num4[1] == 0       # s²(s² + ω₁²), zeros on the axis
num, den = np.array(P4_EXAMPLE_3_3.num), np.array(P4_EXAMPLE_3_3.den)
print("printed P4 (design model):", poly_str(num), "/", poly_str(den))

# %% [markdown]
# ## 2. Weights (3.21)/(3.26) and assumptions a)–d)
#
# (3.26) prints V = (1 + τ₁s)/(τ₁²Φ), W = τ₂s^{m+2}/Ψ.  The claims module shows that the
# reading W = (τ₂s)^{m+2}/Ψ (`reading="power"`) is the one that reproduces Table 3.2;
# both satisfy a)–d) (`check_assumptions` returns the evidence, or raises an
# `AssumptionError` naming the violated assumption).

# %%
tau = (0.5, 0.1)
w = flexible_weights(num, den, *tau)                       # W = (τ₂ s)^4 / Ψ
w_printed = flexible_weights(num, den, *tau, reading="printed")
for name, ww in (("power (τ₂s)^4/Ψ", w), ("printed τ₂s^4/Ψ", w_printed)):
    ev = check_assumptions(num, den, ww)
    print(f"{name}:")
    for k, v in ev.items():
        print(f"   {k}) {v}")
    assert set(ev) == {"a", "b", "c", "d"}

# a weight that forgets the rigid-body poles s² of Φ in β₁ violates d)
bad = Weights(w.alpha1, np.polydiv(w.beta1, [1.0, 0.0, 0.0])[0], w.alpha2, w.beta2)
try:
    check_assumptions(num, den, bad)
except AssumptionError as exc:
    print("violated as expected:", exc)
    assert "assumption d)" in str(exc)
else:
    raise AssertionError("the violated assumption d) was not detected")

# %% [markdown]
# ## 3. λ₀: definition (3.24) vs the printed closed form (3.27)
#
# λ₀ is the largest |λ| at which π_λπ_λ* = γ − η/λ² loses degree or acquires an
# imaginary-axis root.  On s = jω, γ = |α₁β₂|² + |α₂β₁|² > 0 and η = |α₁α₂|² ≥ 0, so
# λ₀² = sup_ω η/γ.  `lambda0` finds the supremum exactly at the critical points; we check it
# against a brute-force dense grid (a lower bound of the supremum), then against (3.27).

# %%
def lambda0_grid(ww, omega=np.geomspace(1e-4, 1e5, 400001)):
    s = 1j * omega
    ev = lambda p: np.polyval(p, s)  # noqa: E731
    eta = np.abs(ev(ww.alpha1) * ev(ww.alpha2)) ** 2
    gam = np.abs(ev(ww.alpha1) * ev(ww.beta2)) ** 2 + np.abs(ev(ww.alpha2) * ev(ww.beta1)) ** 2
    return float(np.sqrt(np.max(eta / gam)))


rows = []
for t1, t2 in ((1.6, 0.04), (0.5, 0.1)):
    ww = flexible_weights(num, den, t1, t2)
    l0, lg, lc = lambda0(ww), lambda0_grid(ww), lambda0_closed_form(t1, t2)
    rows.append((t1, t2, l0, lg, lc))
    print(f"τ = ({t1}, {t2}):  λ₀ (3.24) = {l0:.6g}   dense grid {lg:.6g}   printed (3.27) {lc:.6g}")
    assert lg <= l0 * (1 + 1e-12) and lg >= l0 * (1 - 1e-6)   # exact sup ≥ grid, and close to it
    assert abs(lc / l0 - 1) > 0.5                            # (3.27) is not the λ₀ of (3.24)
print("The printed closed form (3.27) disagrees with the definition (3.24) for the weights (3.26):")
print("with (3.26) deg η < deg γ, so π_λ never loses degree; λ₀ comes from an axis root and depends")
print("on the plant, which (3.27) does not (claim ch3.minimax.lambda0, refuted).")

# %% [markdown]
# ## 4. Example 3.2 (P = 1/s², τ₁ = τ₂ = 1): direct method vs parametrization, Table 3.1
#
# Both methods solve the same identity (3.23)/(3.28), here coefficient by coefficient,
# from the two printed starting points.  The direct method's unknowns are (θ₂, ξ₁, ξ₂, λ);
# the parametrization's are (r, g, h, λ) of χ = (s + r²)((s + g²)² + h²) (Remark 2).

# %%
w32 = double_integrator_weights(1.0, 1.0)
print("V =", poly_str(w32.alpha1), "/", poly_str(w32.beta1), "   W =", poly_str(w32.alpha2))
assert set(check_assumptions([1.0], [1.0, 0.0, 0.0], w32)) == {"a", "b", "c", "d"}
starts = [list(x0) for x0 in TABLE_3_1["starts"]]
res_direct = [minimax_direct([1.0], [1, 0, 0], w32, x0, equations="coefficients") for x0 in starts]
res_param = [minimax_parametrized([1.0], [1, 0, 0], w32, x0, form="remark2", equations="coefficients")
             for x0 in starts]
for x0, rd, rp in zip(starts, res_direct, res_param):
    print(f"start {x0}")
    print(f"   direct : θ₂={rd.x[0]:+.4f} ξ₁={rd.x[1]:+.4f} ξ₂={rd.x[2]:+.4f} λ={rd.lam:.4f} "
          f"converged={rd.converged} stable={rd.stable} poles {np.round(rd.closed_loop_poles, 3)}")
    print(f"   param. : n₁={rp.sigma[1]:.4f} m₁={rp.rho[0]:.4f} m₂={rp.rho[1]:.4f} λ={rp.lam:.5f} "
          f"converged={rp.converged} stable={rp.stable}")
print("printed: direct", TABLE_3_1["direct"], "| parametrization", TABLE_3_1["param"])
rd = res_direct[0]
assert rd.converged and not rd.stable                       # the direct method's zero is unstable
assert all(agrees(TABLE_3_1["direct"][k], v, reading=THESIS_READING)
           for k, v in zip(("theta2", "xi1", "xi2", "lambda"), (rd.x[0], rd.x[1], rd.x[2], rd.lam)))
good = [rp for rp in res_param if rp.converged and rp.stable]
assert good, "the parametrization found no stable equalizer from the printed starts"
rp = good[0]
assert all(agrees(TABLE_3_1["param"][k], v, reading=THESIS_READING)
           for k, v in zip(("n1", "m1", "m2"), (rp.sigma[1], rp.rho[0], rp.rho[1])))
assert not agrees(TABLE_3_1["param"]["lambda"], rp.lam)      # printed λ = 2.34 repeats n₁: a misprint
print(f"stable optimum λ = {rp.lam:.5f} (printed 2.34 is n₁ repeated); "
      f"the parametrization converged from {len(good)} of 2 printed starts with scipy's LM")

# %% [markdown]
# ## 5. Example 3.3, τ = (0.5, 0.1): the stable equalizer, Table 3.2
#
# `minimax_design` runs the parametrization search from seeded random starts and returns
# the first certified stable equalizer.  For comparison, the direct method from 30
# seeded random starts: how often does it find the stable optimum?
#
# The count of converged direct runs varies from run to run (5, 6 or 7 in repeated runs on
# the 2-core machine), with the same starts and bit-identical residuals: scipy's MINPACK
# (`least_squares(method="lm")`, scipy 1.17) returns steps that differ in the last bits
# depending on where in memory its work arrays lie (measured: the same call repeated in one
# process gave two different results; moving the residual array by 16 bytes changed the
# step), and from these ill-conditioned starts (Jacobian condition numbers ~10¹³) a last
# bit decides whether a run converges.  Nothing below depends on the count; the designs of
# the claims converge the same way in every run.

# %%
t0 = time.perf_counter()
r = minimax_design(num, den, w, starts=40, seed=0)
t_design = time.perf_counter() - t0
pr = TABLE_3_2[tau]
print(f"λ = {r.lam:.6f}  (printed λ = {pr.lam})   design time {t_design:.2f} s")
print("n (σ):", np.round(r.sigma[1:], 3), "   printed", pr.n)
print("m (ρ):", np.round(r.rho, 2), "   printed", pr.m)
ok_coef = [agrees(t, c, reading=THESIS_READING) for t, c in zip(pr.coefficients, np.r_[r.sigma[1:], r.rho])]
print("coefficients agreeing with the printed digits (rounded or truncated):", ok_coef)
assert r.stable and r.converged
assert all(ok_coef)                                          # printed to 3–5 digits
assert not agrees(pr.lam, r.lam)                             # λ = .025 is misprinted (0.2446)

rng = np.random.default_rng(7)
direct_runs = [minimax_direct(num, den, w, rng.uniform(-5, 5, 8), max_nfev=300) for _ in range(30)]
n_conv = sum(d.converged for d in direct_runs)
n_opt = sum(d.converged and d.stable and abs(d.lam - r.lam) < 1e-6 for d in direct_runs)
print(f"direct method (3.23) from 30 random starts: {n_conv} converged, {n_opt} to the stable optimum")

# %% [markdown]
# ### The equalizing property |VS|² + |WT|² = λ²
#
# On a log-frequency grid the sum is a flat line at λ² (the two terms trade off), and the
# identity holds as a polynomial identity: with VS = (1 + τ₁s)σ/(τ₁²χ), WT = τ₂⁴s⁴ρ/χ,
# (1 + τ₁s)(1 − τ₁s)σσ*/τ₁⁴ + τ₂⁸s⁸ρρ* − λ²χχ* = 0 coefficient by coefficient.

# %%
omega = np.geomspace(1e-3, 1e4, 5003)                    # not the solver's grid
zs, zt = cost_profile(num, den, w, r.controller, omega)
dev = np.max(np.abs((zs + zt) / r.lam**2 - 1))
print(f"max |(|VS|²+|WT|²)/λ² − 1| on {omega.size} points: {dev:.1e}  (certificate: {r.max_deviation:.1e})")
assert dev < 1e-9

t1, t2 = tau
adj = lambda p: p * (-1.0) ** (len(p) - 1 - np.arange(len(p)))  # noqa: E731  p*(s) = p(−s)
a1 = np.array([t1, 1.0])
lhs = np.polyadd(np.polymul(np.polymul(a1, adj(a1)), np.polymul(r.sigma, adj(r.sigma))) / t1**4,
                 t2**8 * np.polymul(np.r_[1.0, np.zeros(8)], np.polymul(r.rho, adj(r.rho))))
rhs = r.lam**2 * np.polymul(r.chi, adj(r.chi))
resid = np.max(np.abs(np.polysub(lhs, rhs))) / np.max(np.abs(rhs))
print(f"polynomial identity: relative coefficient residual {resid:.1e} (float64; ‖coefficients‖ ~ "
      f"{np.max(np.abs(rhs)):.1e})")
assert resid < 1e-10
assert np.allclose(np.polyadd(np.polymul(den, r.sigma), np.polymul(num, r.rho)), r.chi, rtol=1e-12)

fig = equalizer_plot(r, num, den, w, omega=omega)
fig

# %% [markdown]
# ## 6. Closed-loop poles with the 12th-order evaluation model (Table 3.2, τ = (0.5, 0.1))
#
# The 12th-order model is `BeamModel(beam, 5)` (rigid body + 5 elastic modes).  We close
# the loop with the computed equalizer and with the printed compensator, and match the
# printed poles by the one rule of `flexsym.claims.compare` (optimal assignment, half a unit
# of the last printed digit in the thesis' rounded-or-truncated reading), allowing each pole
# its spread over the beams calibrated from the corners of P₄'s rounding box
# (`flexsym.claims.calibration`).

# %%
tf12 = BeamModel(beam, 5).transfer_function(0.0)
n12, d12 = np.array(tf12.num[0][0], float), np.array(tf12.den[0][0], float)


def cl_poles(sigma, rho, n_, d_):
    return np.roots(np.polyadd(np.polymul(d_, sigma), np.polymul(n_, rho)))


def cl12(beam_, sigma, rho, f=1.0):
    tf = BeamModel(beam_ if f == 1.0 else beam_.frequency_scaled(f), 5).transfer_function(0.0)
    return cl_poles(sigma, rho, np.array(tf.num[0][0], float), np.array(tf.den[0][0], float))


def agreement(printed_poles, sigma, rho, f=1.0):
    """compare.match of the printed poles with the loop on the calibrated beam, + calibration spread."""
    evaluate = lambda b: cl12(b, sigma, rho, f)  # noqa: E731
    allowance = spread(printed_poles.text, evaluate, reading=THESIS_READING)
    return match(printed_poles.text, evaluate(beam), allowance, reading=THESIS_READING)


cl_ours = cl_poles(r.sigma, r.rho, n12, d12)
cl_print = cl_poles(pr.sigma, pr.rho, n12, d12)
up = lambda p: np.sort_complex(p[p.imag >= -1e-9])  # noqa: E731
print("computed equalizer:", np.round(up(cl_ours), 3))
print("printed compensator:", np.round(up(cl_print), 3))
print("printed poles     :", pr.poles)
m_ours, m_print = agreement(pr.poles, r.sigma, r.rho), agreement(pr.poles, pr.sigma, pr.rho)
print(f"computed equalizer: {m_ours.summary()}; printed compensator: {m_print.summary()}")
assert np.all(cl_ours.real < 0) and np.all(cl_print.real < 0)   # the spillover keeps stability
assert m_ours.ok

# %% [markdown]
# ## 7. Table 3.3: 30 % decrease of the modal frequencies; Figs. 3.12–3.14
#
# "30 % decrease in frequency modes" is ω_i → 0.7ω_i (`Beam.frequency_scaled(0.7)`) in
# the 12th-order model.  Table 3.3's minimax column is for τ = (1.6, 0.04); we use the
# printed compensator of Table 3.2 (the certified equalizer for these τ is found by a
# 40-step continuation in `flexsym.claims.ch3_minimax`, ~35 s, too slow here; its λ is
# 0.0236 and Table 3.2's printed compensator is not an equalizer, see claim
# ch3.table3.2.tau1.6).  The τ = (0.5, 0.1) equalizer is tested under the same drop.

# %%
tf12p = BeamModel(beam.frequency_scaled(0.7), 5).transfer_function(0.0)
n12p, d12p = np.array(tf12p.num[0][0], float), np.array(tf12p.den[0][0], float)
pa = TABLE_3_2[(1.6, 0.04)]
sig16, rho16 = pa.sigma, pa.rho
cl16p = cl_poles(sig16, rho16, n12p, d12p)
m33 = agreement(TABLE_3_3_MINIMAX, sig16, rho16, f=0.7)
print("printed (1.6, .04) compensator, 30 % drop:", np.round(up(cl16p), 3))
print("Table 3.3 minimax column               :", TABLE_3_3_MINIMAX)
print(f"{m33.summary()}; stable: {np.all(cl16p.real < 0)}")
assert np.all(cl16p.real < 0) and m33.ok
cl_ours_p = cl_poles(r.sigma, r.rho, n12p, d12p)
worst_p = cl_ours_p[np.argmax(cl_ours_p.real)]
print(f"τ = (0.5, 0.1) equalizer under the drop: rightmost pole {worst_p:.4f} "
      f"({'stable' if worst_p.real < 0 else 'UNSTABLE'}; the thesis claims robustness only for τ = (1.6, .04))")
# the same closed loop a second way: state-space model (2.26) and python-control's feedback
ss12p = BeamModel(beam.frequency_scaled(0.7), 5).state_space([0.0])
cl_ss = control.feedback(r.controller * ss12p, 1).poles()
far = max(np.min(np.abs(cl_ss - q)) / max(1.0, abs(q)) for q in cl_ours_p)
print(f"polynomial vs state-space closed loop: worst relative pole distance {far:.1e}")
assert far < 1e-6

fig = pole_map_plot({"τ=(0.5,0.1) nominal": up(cl_ours), "τ=(0.5,0.1) −30 %": up(cl_ours_p),
                     "printed τ=(1.6,.04) nominal": up(cl_poles(sig16, rho16, n12, d12)),
                     "printed τ=(1.6,.04) −30 %": up(cl16p)},
                    title="closed-loop poles, 12th-order model: nominal vs 30 % frequency drop")
fig

# %%
G16 = control.tf(rho16, sig16)
fig = step_bode_plot(G16, tf12, t_final=15.0,
                     title="Figs. 3.12–3.14 redrawn: printed τ = (1.6, .04) compensator, 12th-order model")
y_final = control.dcgain(control.feedback(G16 * tf12, 1))
print(f"closed-loop DC gain {float(np.real(y_final)):.6f} (rigid-body pole s² in the loop: exactly 1)")
assert abs(float(np.real(y_final)) - 1.0) < 1e-9
fig

# %% [markdown]
# ## 8. Cross-check with state-space H∞ (python-control `mixsyn`, slycot SB10AD)
#
# min_K sup_ω(|VS|² + |WT|²)^{1/2} is the H∞ norm of the stacked [VS; WT], so slycot's
# optimal γ must equal λ if both are right.  W = (τ₂s)⁴/Ψ is improper, so W·T is passed
# as (W·P)·KS (mixsyn's W₂ = WP = τ₂⁴s⁴/Φ, W₃ unused) — the same quantity.  The state-space
# solution cannot take the jω-axis poles of plant and weights; every axis singularity is
# moved to s + ε, and λ(ε) of the shifted problem is tracked by Kwakernaak's method.

# %%
if HAVE_SLYCOT:
    t0 = time.perf_counter()
    sweep = mixsyn_sweep(num, den, w, r, (1e-1, 1e-2, 1e-3, 1e-4))
    t_sweep = time.perf_counter() - t0
    print(f"{'ε':>7} {'λ(ε) Kwakernaak':>16} {'γ SB10AD':>13} {'γ/λ−1':>9} {'attained':>9}  stable")
    for row in sweep:
        h = row.hinf
        if h is None:
            print(f"{row.eps:7.0e} {row.lam:16.9f}   SB10AD: {row.error[:70]}")
        else:
            print(f"{row.eps:7.0e} {row.lam:16.9f} {h.gamma:13.9f} {row.rel_gap:+9.1e} {h.achieved:9.6f}  {h.stable}")
    print(f"sweep time {t_sweep:.1f} s (SB10AD per call ≈ {np.mean([q.hinf.seconds for q in sweep if q.hinf]):.2f} s; "
          f"Kwakernaak design {t_design:.2f} s for 40 seeded starts)")
    assert sweep[-1].hinf is None and "rank" in sweep[-1].error      # ε = 0: SB10AD cannot
    ok = [q for q in sweep if q.hinf is not None and q.hinf.consistent]
    assert ok and all(abs(q.rel_gap) < 1e-6 for q in ok)             # where self-consistent, γ = λ(ε)
    gaps = [abs(q.lam / r.lam - 1) for q in sweep[:-1]]
    assert all(a > b for a, b in zip(gaps, gaps[1:]))                # λ(ε) → λ(0)
    fig = mixsyn_trend_plot(sweep, r.lam)
else:
    print("slycot not installed: the state-space cross-check is skipped")
    fig = None
fig

# %% [markdown]
# Reading the table: for ε = 1e-2 SB10AD's γ equals λ(ε) to ~1e-7 and its controller
# attains it — independent confirmation that λ² is the minimum of (3.19).  For
# ε ≤ 1e-3 its γ still agrees with λ(ε), but the controller it returns is numerically
# degraded (it attains a few tenths of a per cent to a few per cent more than γ), and at
# ε = 0.1 the γ-iteration (which accepts a γ when its own closed loop is stable) reports a
# γ below the certified optimum that its controller does not attain.  At ε = 0 the
# rank condition on (A − jωI, B₁; C₂, D₂₁) fails: the state-space method cannot treat the
# jω-axis singularities that Kwakernaak's polynomial method handles directly.

# %%
elapsed = time.perf_counter() - T_START
print(f"notebook run time {elapsed:.1f} s")
plt.close("all")
