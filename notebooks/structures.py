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
# # Your own structure: a slewing link, a satellite boom, a cantilever with a payload
#
# The zero engine of Chapter III of [Thesis] (the dissertation in
# `shared/seeds/000_42def49a44f32580.txt`) was written for one beam: a translating
# clamped–free beam in the assumed-modes basis. `flexsym.family` runs the same pipeline —
# certified zeros, zero loci, the events of Theorem 3.1 — on the *natural* modes of any
# structure (`flexsym.structure`, `flexsym.eigenmodes`). Each structure below is checked
# against the literature or against an independent finite-element model (scikit-fem,
# `flexsym.fem`); every check is an `assert`.
#
# | Part | Structure | What is checked |
# |---|---|---|
# | 1 | slewing link (hub J_h = ρL³, free tip) | tip zeros NMP, certified; vs FEM; where they come from (Σ K_k = 0: a zero through ∞); hub-angle zeros → clamped–free frequencies [Blevins] |
# | 2 | free–free beam (satellite boom) | frequencies [Blevins]; tip-collocated zeros interlace (Lemma 3.1) and converge to the pinned–free frequencies [Blevins]; a zero through s = 0 at the centre of percussion x = L/3 |
# | 3 | cantilever with a payload (m = 0.5ρL, J = 0.1ρL³) | frequencies and tip zeros vs FEM; collocated interlacing |
#
# Units: EI = ρ = L = 1 (the presets), λ = s².
#
# [Blevins] R. D. Blevins, *Formulas for Natural Frequency and Mode Shape*, 1979, Table 8-1.

# %%
import matplotlib.pyplot as plt
import numpy as np

from flexsym.family import fem_family, structure_family
from flexsym.loci import nmp_onset, sum_one_positions, track_loci
from flexsym.structure import preset

# %% [markdown]
# ## 1. The slewing link with a tip sensor
#
# A hub of inertia J_h drives the beam with a torque; the sensor measures the tip's
# displacement. Cannon and Schmitz (1984) found this non-collocated pair non-minimum
# phase. The certified zeros of the 4-mode model at the tip:

# %%
link = preset("slewing-link")
f = structure_family(link, 4)          # hub torque, displacement at x
tip = f.zeros(1.0)
print(f.actuator.kind, "->", f.sensor, "at the tip:", tip.kinds(),
      f"max relative radius {tip.max_rel_radius:.1e}")
assert tip.n_nmp > 0

# %% [markdown]
# **Against scikit-fem.** The same link discretised with 128 Hermite elements (an
# independent model: h⁴ convergence of the frequencies, ~1e-9 here) has the same zeros:

# %%
fem = fem_family(link, 4, elements=128).zeros(1.0)
a, b = np.sort_complex(tip.lam), np.sort_complex(fem.lam)
print("max relative difference, certified vs FEM:", float(np.max(np.abs(a - b) / np.abs(a))))
assert fem.kinds() == tip.kinds() and np.allclose(a, b, rtol=1e-7)

# %% [markdown]
# **Where the NMP zeros come from.** The numerator of the modal sum
# P(s; x) = Σ K_k(x)/(s² + ω_k²) is N(λ) = (Σ K_k) λ^D + …: its degree drops where
# Σ K_k(x) = 0, and a zero passes through ∞ there (Theorem 3.1 part 3, where the beam's
# own form has Σ K_i = 1). Near the hub the sensor sees the hub angle times x (collocated
# with the torque: all zeros on the jω-axis); the first sign change of Σ K_k sends a
# zero through ∞ onto the real axis — the first non-minimum-phase position:

# %%
events = sum_one_positions(f)
onset = nmp_onset(f)
for e in events:
    print(f"x = {e.x}: {e.detail}  (certified: {e.certified})")
print("first NMP:", onset.x, "-", onset.detail)
assert all(e.certified for e in events) and onset.certified
assert abs(onset.xf - events[0].xf) < 1e-10 and "through ∞" in onset.detail

# %%
xs = np.linspace(0, 1, 401)
loci = track_loci(f, points=41, events=False)
fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11, 4))
ax1.plot(xs, f.gain_sum(xs))
ax1.axhline(0, color="k", lw=0.5)
for e in events:
    ax1.axvline(e.xf, color="r", ls=":")
ax1.set(xlabel="sensor position x/L", ylabel="Σ K_k(x)", title="leading coefficient")
nmp = loci.n_nmp()
ax2.step(loci.x, nmp, where="post")
ax2.set(xlabel="sensor position x/L", ylabel="zeros off the jω-axis",
        title="slewing link, 4 modes")
plt.show()

# %% [markdown]
# **The hub angle is collocated.** A hub torque and the hub angle (slope at x = 0) form a
# collocated pair: by Lemma 3.1 the zeros interlace the poles, and they are the natural
# frequencies of the link with the hub held still — the *clamped–free* beam,
# β L = 1.87510407, 4.69409113 [Blevins]:

# %%
for n in (4, 8):
    g = structure_family(link, n, actuator="torque", sensor="slope")
    zs = g.zeros(0.0)
    kl = np.sort(np.sqrt(np.sqrt(-zs.lam.real)))[:2]
    print(n, "modes: hub-angle zeros at βL =", kl)
    assert zs.kinds()["imaginary-axis"] == len(zs.zeros)
def printed_ok(value, printed: str) -> bool:
    """Agrees with a printed value to half a unit of its last printed digit."""
    decimals = len(printed.split(".")[1])
    return abs(float(value) - float(printed)) <= 0.5 * 10.0**-decimals


assert all(printed_ok(k, p) for k, p in zip(kl, ["1.87510407", "4.69409113"]))

# %% [markdown]
# ## 2. A satellite boom: the free–free beam
#
# Two rigid-body modes (translation and rotation), then β L = 4.73004074, 7.85320462,
# 10.9956078 [Blevins]. A force at the tip and the tip displacement are collocated: the
# zeros interlace the poles (Lemma 3.1) and tend, as modes are added, to the frequencies
# of the boom with its tip pinned — the pinned–free beam, β L = 3.92660231, 7.06858275
# [Blevins]. The convergence is slow (the residues of the missing modes add up):

# %%
boom = preset("free-free")
rows = []
for n in (3, 6, 12):
    g = structure_family(boom, n)
    zs = g.zeros(1.0)
    kl = np.sort(np.sqrt(np.sqrt(-zs.lam.real)))
    rows.append((n, kl[0], kl[1]))
    print(f"n = {n:2d}: zeros βL = {kl[0]:.8f}, {kl[1]:.8f}; kinds {zs.kinds()}")
    assert zs.kinds()["imaginary-axis"] == len(zs.zeros)
print("natural βL:", [float(k) for k in g.modes.kL[:3]])
assert all(printed_ok(k, p) for k, p in zip(g.modes.kL[:3],
                                            ["4.73004074", "7.85320462", "10.9956078"]))
err = [abs(r[1] - 3.92660231) for r in rows]
print("error of the first zero:", err, "; ratios", err[0] / err[1], err[1] / err[2])
# measured about n^-2.5: each doubling of n divides the error by more than 4
assert err[0] > err[1] > err[2] and err[0] / err[1] > 4 and err[1] / err[2] > 4

# %% [markdown]
# **A zero through s = 0.** With the force at the tip, the rigid-body residue is
# 1·1 + √12(½)·√12(x − ½) = 6x − 2: at x = L/3 — the centre of percussion — the sensor
# does not see the rigid motion, the double pole at s = 0 cancels, and a zero passes
# from the jω-axis onto the real axis through s = 0:

# %%
g3 = structure_family(boom, 3)
bl = track_loci(g3, points=31)
zero_events = [e for e in bl.events if "s = 0" in e.detail]
print(zero_events)
assert len(zero_events) == 1 and abs(zero_events[0].xf - 1 / 3) < 1e-12

# %% [markdown]
# ## 3. A cantilever carrying a payload
#
# Tip mass m = 0.5ρL with rotary inertia J = 0.1ρL³. Its natural frequencies (certified
# roots of the derived characteristic equation) against scikit-fem, and the zeros of the
# collocated tip force / tip displacement pair, interlaced:

# %%
cant = preset("cantilever-tip-mass")
c = structure_family(cant, 4)
cf = fem_family(cant, 4, elements=256)   # h⁴: ~1e-10 on these frequencies
w_cert = np.sqrt(c.poles2)
w_fem = np.sqrt(cf.poles2)
print("ω certified:", w_cert)
print("ω FEM      :", w_fem)
print("relative differences:", np.abs(w_fem / w_cert - 1))
assert np.allclose(w_cert, w_fem, rtol=1e-8, atol=0)   # the issue's ≥ 8 digits
zc, zf = c.zeros(1.0), cf.zeros(1.0)
print("tip zeros:", np.sqrt(-zc.lam.real))
assert np.allclose(np.sort(zc.lam.real), np.sort(zf.lam.real), rtol=1e-7, atol=0)
p = np.sort(-zc.lam.real)
assert all(c.poles2[k] < p[k] < c.poles2[k + 1] for k in range(len(p)))

# %%
fig, ax = plt.subplots(figsize=(6, 3))
ax.plot(np.sqrt(c.poles2), np.zeros(len(c.poles2)), "x", ms=10, label="poles ω_k")
ax.plot(np.sqrt(p), np.zeros(len(p)), "o", mfc="none", ms=10, label="tip zeros")
ax.set(xscale="log", xlabel="ω (rad/s)", yticks=[],
       title="cantilever with payload: collocated interlacing")
ax.legend()
plt.show()
