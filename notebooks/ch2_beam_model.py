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
# # Chapter II, §2.1.1 — the translating flexible beam, checked
#
# This notebook walks through §2.1.1 of [Thesis] (the dissertation in
# `shared/seeds/000_42def49a44f32580.txt`) and **checks** every step with
# `flexsym`: each statement is an `assert` that fails if the mathematics or the
# numbers disagree with the printed text, and each check prints its evidence.
#
# | Part | Dissertation | What is checked |
# |---|---|---|
# | 1 | (2.4)–(2.14) | Hamilton's principle gives (2.13), (2.14) and the free-end conditions |
# | 2 | (2.16)–(2.18), (2.21), proof of Thm 3.1 | boundary determinant, characteristic equation, mode shape, orthogonality, normalisation, Φ_i |
# | 3 | text after (2.18) | k₁ = 1.87, k₂ = 4.69, k₃ = 7.85 and k_i ~ (2i−1)π/2, with certified balls |
# | 4 | (2.17) | the textbook formula in float64 vs a stable rearrangement vs high precision |
# | 5 | (2.19)–(2.21), (3.7), Example 3.3 | M, K, F; the calibrated 3 ft beam; P₄; the 12th-order model; det M = 1 − ΣΦ_i² |
#
# It is a jupytext "percent" file: `python notebooks/ch2_beam_model.py` runs it as a
# script, `jupytext --to ipynb` turns it into a notebook, and
# `tests/test_notebooks.py` executes it in a real Jupyter kernel.

# %%
from __future__ import annotations

import math
import sys
import time

import matplotlib

if "ipykernel" not in sys.modules:  # plain `python notebooks/...py`: headless, no window
    matplotlib.use("Agg")
import control  # noqa: E402
import flint  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402  (after the backend choice)
import mpmath  # noqa: E402
import numpy as np  # noqa: E402
import sympy as sp  # noqa: E402

import flexsym  # noqa: E402
from flexsym.claims.compare import number  # noqa: E402
from flexsym.model import BeamModel, derive_model_matrices  # noqa: E402
from flexsym.thesis import printed as text  # noqa: E402  (the printed equations and data)
from flexsym.modes import (  # noqa: E402
    Phi,
    derive_kL_asymptotic,
    derive_modes,
    kL,
    kL_arb,
    kL_asymptotic,
    kL_offset,
    mode_shape,
    mode_shape_arb,
    mode_shape_mp,
    mode_shape_textbook,
    stable_mode_shape_expression,
)
from flexsym.thesis import beam_3ft  # noqa: E402

try:
    from IPython.display import display
except ImportError:  # IPython absent: plain printing
    def display(*objs):
        print(*objs)

sp.init_printing(use_latex="mathjax")  # LaTeX in Jupyter (no PNG rendering)
mpmath.mp.dps = 15
T_START = time.perf_counter()


def show(title, obj):
    """Print a title, then display a SymPy object (LaTeX in Jupyter, text in a script)."""
    print(f"— {title}")
    display(obj)


print("flexsym", flexsym.__version__, "| sympy", sp.__version__, "| mpmath", mpmath.__version__,
      "| python-flint", flint.__version__, "| control", control.__version__)

# %% [markdown]
# ## 1. Hamilton's principle → (2.13), (2.14) and the natural boundary conditions
#
# The beam of Fig. 2.1 is clamped to an actuator at x = 0 that translates it by z(t);
# w(t, x) is the flexure and v = z + w the absolute displacement. With the kinetic
# energy T (2.5), the bending energy V (2.6) and the virtual work δW = f δz (2.8),
# Hamilton's principle (2.7) is δ∫(T − V + W) dt = 0.
#
# `flexsym.hamilton.derive_beam_equations` *computes* the first variation (perturb
# z → z + εδz, w → w + εδw, differentiate at ε = 0) and moves every derivative off the
# variations by integration by parts, keeping the boundary terms. The printed
# equations enter only as comparison targets (`flexsym.thesis.printed.hamilton_equations`),
# compared as zero differences by the claims' `check_against_printed`. We run it for the
# general beam ρ(x), EI(x) and for the uniform beam.

# %%
from flexsym.claims.ch2 import check_against_printed, hamilton_findings  # noqa: E402
from flexsym.hamilton import derive_beam_equations  # noqa: E402

derivations = {u: derive_beam_equations(uniform=u) for u in (False, True)}
d_gen = derivations[False]
print(f"{len(d_gen.steps)} steps in the general derivation:")
for k, (title, _expr) in enumerate(d_gen.steps, 1):
    print(f"  {k:2d}. {title}")

# %% [markdown]
# The key intermediate results for the general (non-uniform) beam: the first
# variations of the densities, the boundary terms of the x-integrations at x = 0 and
# x = L, and the coefficients of the independent variations.

# %%
steps = dict(d_gen.steps)
for key in ("d/dε of the kinetic density at ε = 0",
            "d/dε of the potential density at ε = 0",
            "Boundary terms at x = 0",
            "Boundary terms at x = 0 under δw(t,0) = δw_x(t,0) = 0",
            "Boundary terms at x = L"):
    show(key, steps[key])

show("Coefficient of δz(t) = 0   [compare (2.13)]", d_gen.rigid_body_equation)
show("Coefficient of δw(t,x) = 0 [compare (2.14)]", d_gen.field_equation)
show("Coefficients of δw_x(t,L) and δw(t,L) = 0 (natural BCs)", d_gen.boundary_conditions)

# %% [markdown]
# **Checks.** `check_against_printed` requires (2.10), (2.11) to agree with factor
# exactly 1, and the "= 0" statements (2.12)–(2.14) to agree up to a factor ±1; the
# free-end conditions must be equivalent to w_xx(t, L) = w_xxx(t, L) = 0 of (2.4).
# Independently of that helper, we also form the zero difference of the derived field
# equation with the printed (2.14) ourselves.

# %%
for uniform, d in derivations.items():
    verdicts = check_against_printed(d)
    label = "uniform ρ, EI" if uniform else "general ρ(x), EI(x)"
    print(f"{label:22s}", verdicts)
    assert all(verdicts.values()), (label, verdicts)

printed = text.hamilton_equations(uniform=False)
diff_214 = sp.simplify((d_gen.field_equation.lhs + printed["2.14"]).doit())
diff_213 = sp.simplify((d_gen.rigid_body_equation.lhs + printed["2.13"]).doit())
print("derived (2.14) + printed (2.14) =", diff_214)
print("derived (2.13) + printed (2.13) =", diff_213)
assert diff_214 == 0 and diff_213 == 0

# the natural BCs, for a uniform beam, are exactly −EI·w_xx(t,L) = 0 and EI·w_xxx(t,L) = 0
s_u = derivations[True].symbols
w_L = [sp.Subs(s_u.w.diff(s_u.x, n), s_u.x, s_u.L) for n in (2, 3)]
bc_u = derivations[True].boundary_conditions
print("uniform natural BCs:", bc_u)
assert sp.expand(bc_u[0] + s_u.EI * w_L[0]) == 0 and sp.expand(bc_u[1] - s_u.EI * w_L[1]) == 0

# %% [markdown]
# **What the derivation found about the printed text** (recorded by the claims, not
# refutations of the result): the printed (2.9) reads δv(t₀) = δv(t₁), which only
# removes the time-boundary terms if it means "= 0"; (2.11) and (2.12) omit the x = L
# boundary terms, which vanish *because* of the natural conditions
# w_xx(t,L) = w_xxx(t,L) = 0 — so those two conditions in (2.4) are consequences of
# Hamilton's principle, not extra assumptions (only w(t,0) = w_x(t,0) = 0 are
# geometric); and (2.12)–(2.14) carry an overall sign −1, harmless for "= 0".

# %%
for f in hamilton_findings(d_gen):
    print("•", f["claim"])
    print("   ", f["why"])

# %% [markdown]
# ## 2. The eigenproblem (2.16)–(2.18), the mode shape (2.17) and Φ_i (2.21)
#
# Separating w = Σ φ_i(x) q_i(t) (2.15) gives φ'''' = k⁴φ (2.16) with the
# clamped-free conditions (2.4). `derive_modes()` solves it with SymPy and proves each
# statement; identities that hold only at the roots of (2.18) are proved by reducing
# the numerator modulo the ideal (cos² + sin² − 1, cosh² − sinh² − 1, cos·cosh + 1).

# %%
md = derive_modes()
for title, obj in md.steps:
    if title == "(1/L)∫φ² dx":  # ~40 terms as integrated; shown in reduced form below
        print(f"— {title}: {sp.count_ops(obj)} operations (before using (2.18))")
        continue
    show(title, obj)

# %%
print("Checks of derive_modes():")
for name, ok in md.checks.items():
    print(f"  {'✔' if ok else '✘'} {name}")
assert all(md.checks.values()), md.checks

# %% [markdown]
# The determinant of the 4×4 boundary matrix is 2k⁶(cos kL cosh kL + 1), so
# nontrivial solutions exist exactly at the roots of (2.18). Two of the proved
# identities are easy to *see*: the fourth boundary condition φ'''(L) and the
# difference between the integrated Φ and the closed form of the proof of Theorem 3.1,
#
# $$\Phi_i = \frac{2(\cosh k_iL + \cos k_iL)}{k_iL\,(\sinh k_iL + \sin k_iL)},$$
#
# are both multiples of the characteristic function cos kL cosh kL + 1:

# %%
k, L, x = sp.symbols("k L x", positive=True)
ch = sp.cos(k * L) * sp.cosh(k * L) + 1
den = sp.sinh(k * L) + sp.sin(k * L)
phi_sym = md.mode_shape
fourth_bc = phi_sym.diff(x, 3).subs(x, L)
Phi_printed = text.Phi_closed_form()                 # as printed in the proof of Theorem 3.1
r1 = sp.simplify(fourth_bc * den / k**3)
r2 = sp.simplify((md.Phi - Phi_printed) * k * L * den)
print("φ'''(L)·(sinh kL + sin kL)/k³      =", r1)
print("(Φ_SymPy − Φ_printed)·kL(sinh + sin) =", r2)
assert sp.simplify(r1 + 2 * ch) == 0 and sp.simplify(r2 + 2 * ch) == 0

# %% [markdown]
# A consequence worth knowing (it is the reference value of the table in part 4): at
# the free end |φ_i(L)| = 2 for every mode. Indeed
# φ(L) = 2(cosh kL sin kL − cos kL sinh kL)/(sinh kL + sin kL), and φ(L)² − 4 reduces
# to zero modulo the same ideal:

# %%
c, s_, C, S = sp.symbols("c s C S")
ideal = sp.groebner([c**2 + s_**2 - 1, C**2 - S**2 - 1, c * C + 1], c, s_, C, S, order="lex")
to_cs = {sp.cos(k * L): c, sp.sin(k * L): s_, sp.cosh(k * L): C, sp.sinh(k * L): S}
phiL = sp.simplify(phi_sym.subs(x, L))
num, _ = sp.fraction(sp.together((phiL**2 - 4).subs(to_cs)))
_, remainder = ideal.reduce(sp.expand(num))
show("φ(L)", phiL)
print("numerator of φ(L)² − 4 modulo the ideal:", remainder)
assert remainder == 0

# %% [markdown]
# **Independent numerical check** of normalisation, orthogonality and Φ_i: integrate
# the textbook (2.17) with `mpmath.quad` at 40 digits (plus guard digits for the
# cosh/sinh cancellation) at the actual roots k_iL, i = 1..5, and compare with
# `Phi(i, digits=30)`, i.e. 2σ_i/(k_iL). Tolerance: 1e-25, far above the quadrature
# error at this precision and far below any formula error. The 20 integrals share
# `quad`'s nodes, so each φ_i remembers its values there (the same numbers, computed once).

# %%
def phi_textbook_mp(i):
    u = kL(i, 60)
    sig = (mpmath.cosh(u) + mpmath.cos(u)) / (mpmath.sinh(u) + mpmath.sin(u))
    seen = {}

    def phi(t):
        if t not in seen:
            seen[t] = (mpmath.cosh(u * t) - mpmath.cos(u * t)
                       - sig * (mpmath.sinh(u * t) - mpmath.sin(u * t)))
        return seen[t]

    return phi


with mpmath.workdps(50):
    nodes = mpmath.linspace(0, 1, 9)  # L = 1: (1/L)∫_0^L = ∫_0^1 in t = x/L
    ph = {i: phi_textbook_mp(i) for i in range(1, 6)}
    worst = mpmath.mpf(0)
    print(" i    ∫φ_i² − 1    ∫φ_i − Φ_i(closed form)")
    for i in range(1, 6):
        n2 = mpmath.quad(lambda t: ph[i](t) ** 2, nodes)
        m1 = mpmath.quad(ph[i], nodes)
        worst = max(worst, abs(n2 - 1), abs(m1 - Phi(i, 30)))
        print(f"{i:2d}  {mpmath.nstr(n2 - 1, 3):>10s}   {mpmath.nstr(m1 - Phi(i, 30), 3):>10s}")
    ortho = {(i, j): mpmath.quad(lambda t: ph[i](t) * ph[j](t), nodes)
             for i in range(1, 6) for j in range(i + 1, 6)}
    worst_o = max(abs(v) for v in ortho.values())
    print("max |∫φ_iφ_j| (i≠j, i,j ≤ 5):", mpmath.nstr(worst_o, 3))
assert worst < 1e-25 and worst_o < 1e-25
print("Φ_1..Φ_5 =", [round(Phi(i), 6) for i in range(1, 6)], "— all positive, as Theorem 3.1 uses")
assert all(Phi(i) > 0 for i in range(1, 201))

# %% [markdown]
# ## 3. The roots k_iL of (2.18)
#
# The text states k₁ = 1.87, k₂ = 4.69, k₃ = 7.85 (implicitly L = 1) and
# k_i ~ (2i − 1)π/2. `kL_arb` returns a rigorous python-flint ball: a sign change of
# the well-conditioned form g(ε) = sin ε − (−1)^{i+1} sech((2i−1)π/2 + ε) at both ends
# of the ball, with g increasing, certifies the i-th root. Comparisons of arb balls
# are `True` only when they hold for every point of the ball.

# %%
printed_k = text.K_VALUES   # [Thesis] §2.1.1, after (2.18)
print(" i  printed  certified k_iL (arb ball)                    truncated  rounded")
for i, txt in printed_k.items():
    ball = kL_arb(i, 128)
    unit = flint.arb(f"1e-{number(txt).decimals}")         # one unit of the last printed digit
    lo = flint.arb(txt)
    truncates = bool(ball > lo and ball < lo + unit)       # floor(100 k)/100 = printed
    rounds = bool(ball > lo - unit / 2 and ball < lo + unit / 2)
    print(f"{i:2d}  {txt:7s}  {ball.str(20):42s}  {truncates!s:9s}  {rounds}")
    assert truncates, (i, ball)
    assert rounds == (i != 1), (i, rounds)  # k_1 = 1.8751... rounds to 1.88, not 1.87
print("k_1 L = 1.8751… : the printed 1.87 is the truncated value (correctly rounded: 1.88).")

# %% [markdown]
# **The asymptotics.** With q = e^{−(2i−1)π/2} and s = (−1)^{i+1}, SymPy inverts
# sin ε = s·sech((2i−1)π/2 + ε) as a series in q (`derive_kL_asymptotic`):

# %%
series5, q_, s_sym = derive_kL_asymptotic(5)
series4, _, _ = derive_kL_asymptotic(4)
show("ε_i = k_iL − (2i−1)π/2", series5)
c5 = series5.coeff(q_, 5).subs(s_sym, 1)
print("coefficient of s·q⁵:", c5, "=", float(c5))

# %% [markdown]
# So k_iL = (2i−1)π/2 + 2(−1)^{i+1}e^{−(2i−1)π/2} + O(e^{−(2i−1)π}): the printed
# "k_i ~ (2i−1)π/2" is right and the error is exponentially small with alternating
# sign. The table gives |ε_i| (computed directly, so with full relative precision),
# its ratio to 2q (→ 1, with deviation ≈ 2q from the −4q² term), and the error
# k_iL − series₄ of the 4-term series divided by its first omitted term c₅ s q⁵ (→ 1).

# %%
print(" i   |k_iL − (2i−1)π/2|   ratio to 2e^{-(2i-1)π/2}   (k_iL − series₄)/(c₅ s q⁵)")
with mpmath.workdps(110):
    for i in range(1, 11):
        x0 = (2 * i - 1) * mpmath.pi / 2
        q = mpmath.exp(-x0)
        sgn = 1 if i % 2 else -1
        eps = kL_offset(i, 40)
        ratio = abs(eps) / (2 * q)
        rel5 = (kL(i, 100) - kL_asymptotic(i, 4)) / (c5 * sgn * q**5)
        print(f"{i:2d}   {mpmath.nstr(abs(eps), 12):>18s}   {mpmath.nstr(ratio, 12):>16s}"
              f"        {mpmath.nstr(rel5, 8):>12s}")
        assert mpmath.sign(eps) == sgn
        if i >= 2:  # deviations argued from the next series terms: 2q and (505/134)q
            assert abs(ratio - 1) < 3 * q
            assert abs(rel5 - 1) < 5 * q

# %% [markdown]
# **Why not simply solve cos x cosh x + 1 = 0?** Measured for i = 30 at 15 digits.
# f(x) = cos x cosh x + 1 lives on the scale cosh x ≈ 10⁴⁰: evaluated at 15 digits,
# the "+1" is far below the rounding noise (ulp(x)·cosh x), so numerically (2.18)
# *is* cos x = 0, and no residual test can accept any x.

# %%
i = 30
true = kL(i, 60)
x0_30 = (2 * i - 1) * mpmath.pi / 2
with mpmath.workdps(15):
    f = lambda t: mpmath.cos(t) * mpmath.cosh(t) + 1  # noqa: E731
    true15 = mpmath.mpf(true)  # k_30 L correctly rounded to 53 bits
    noise = mpmath.cosh(true15) * mpmath.eps * true15
    print(f"cosh(k_30 L) = {mpmath.nstr(mpmath.cosh(true15), 5)};  rounding noise of f ≈ "
          f"ε·x·cosh x = {mpmath.nstr(noise, 3)}")
    print(f"f(k_30 L rounded to 15 digits) = {mpmath.nstr(f(true15), 5)};"
          f"  f((2i−1)π/2) = {mpmath.nstr(f(x0_30), 5)};  same point? {true15 == x0_30}")
    outcomes = {}
    try:
        r = mpmath.findroot(f, x0_30)
        outcomes["default"] = r
        print("findroot(f, (2i−1)π/2) returned", r)
    except ValueError as exc:
        outcomes["default"] = exc
        print("findroot(f, (2i−1)π/2) raised ValueError:", str(exc).splitlines()[0])
    r_nv = mpmath.findroot(f, x0_30, verify=False)
    print(f"findroot(..., verify=False) = {mpmath.nstr(r_nv, 20)},  |root − kL(30)| = "
          f"{mpmath.nstr(abs(r_nv - true), 3)},  residual f(root) = {mpmath.nstr(f(r_nv), 3)}")
    r_newton = mpmath.findroot(f, 92.0, solver="newton", verify=False)
    print(f"Newton from x = 92.0 (verify=False) → {mpmath.nstr(r_newton, 15)}"
          f" = k_31 L? {abs(r_newton - kL(31)) < 1e-10}")
assert abs(r_nv - true) < 1e-13 * true  # the root itself is well conditioned in x
print("kL(30) (well-conditioned ε-equation) =", kL(30, 20), " certified:", kL_arb(30, 80))

# float64: the correctly rounded root tells nothing about ε_30 = k_30 L − 59π/2
x_f = float(true)
cos_true = -mpmath.sin(kL_offset(30, 20))  # cos(x0 + ε) = −s sin ε, s = −1 for i = 30
print(f"float64: fl(k_30 L) = {x_f!r} = fl(59π/2)? {x_f == float(x0_30)}")
print(f"cos(fl(k_30 L)) = {math.cos(x_f):.3e}, true cos(k_30 L) = {mpmath.nstr(cos_true, 5)}")
assert x_f == float(x0_30)
assert abs(math.cos(x_f) - float(cos_true)) > 1e20 * abs(float(cos_true))
# how many digits does (2.18) as printed need to resolve ε_30 ≈ 1e-40 to ~10 digits?
for dps in (30, 45, 60):
    with mpmath.workdps(dps):
        x0d = 59 * mpmath.pi / 2
        eps_d = mpmath.findroot(lambda t: mpmath.cos(t) * mpmath.cosh(t) + 1, x0d,
                                verify=False) - x0d
        rel_err = abs(eps_d / kL_offset(30, 30) - 1)
    print(f"ε_30 from (2.18) at {dps} digits: {mpmath.nstr(eps_d, 12):>22s}   relative error "
          f"{mpmath.nstr(rel_err, 3)}")
assert rel_err < 1e-10  # at 60 digits (≈ 42 + 18) it is resolved
print(f"ε_30 by kL_offset (15 digits): {mpmath.nstr(kL_offset(30), 12)}")

# %% [markdown]
# **What the measurement shows.** At 15 digits mpmath's `findroot` *fails* by default
# (its acceptance test is an absolute residual, and the residual cannot be small on a
# 10⁴⁰ scale: |f|² ≈ 6·10³⁸ against a tolerance 2·10⁻¹⁹). With `verify=False` it
# returns the right root, to 3·10⁻²¹ even (it iterates with 20 extra bits and returns
# them): the root as a number is well conditioned, |Δx| ≈ ulp(x), because f′ ≈ ±cosh x
# grows as fast as the noise. So the outcome is "fails", not "residual-small but wrong
# root"; a wrong root does appear when Newton starts at x = 92.0 (it lands on k₃₁L).
# In float64 the correctly rounded k₃₀L is *bit-identical* to fl(59π/2).
# What is lost is ε_i = k_iL − (2i−1)π/2 ≈ 10⁻⁴⁰, the only part of k_iL by which
# (2.18) differs from cos x = 0: from the equation as printed it costs
# log₁₀(cosh k_iL) ≈ 0.68·(2i−1) extra digits (≈ 40 for i = 30), and in float64
# cos(k_30L) comes out as 10⁻¹⁵ instead of 10⁻⁴⁰, with the wrong sign. `kL` solves
# the equivalent sin ε = (−1)^{i+1} sech((2i−1)π/2 + ε), whose derivative is ≈ 1, so ε
# has full relative precision at any i.

# %% [markdown]
# ## 4. Mode shapes: the textbook (2.17) in float64 is unusable beyond mode ~12
#
# In (2.17), cosh k_ix and σ_i sinh k_ix are both ≈ e^{k_ix}/2 while φ_i stays
# bounded by 2: float64 loses ≈ log₁₀(e^{k_iL}·ε_mach/2) of its 16 digits near the
# free end. `mode_shape` evaluates a rearrangement in which every term is bounded by
# 2; SymPy proves it equal to (2.17):

# %%
phi_aux, sigma_aux, proved = stable_mode_shape_expression()
show("φ in bounded auxiliaries Ea=e^{-kx}, Eu=e^{-kL}, Eau=e^{k(x-L)}, ca,sa,cu,su", phi_aux)
show("σ", sigma_aux)
print("zero difference with (2.17) proved:", proved)
assert proved

# %% [markdown]
# Errors against `mode_shape_mp` (the textbook formula at 30 digits with
# k_iL/ln 10 guard digits) at x = L, where |φ_i(L)| = 2, and the maximum over 201
# points of [0, L]; the last column is the rounding-error scale ε_mach e^{k_iL}/2 of
# the textbook formula. A certified `mode_shape_arb` ball cross-checks the reference.
# Tolerance for the stable routine: ~10 operations on terms bounded by 2, each
# rounded once, so ≤ 10·2·ε_mach ≈ 4.4e-15.

# %%
xs = np.linspace(0.0, 1.0, 201)
eps_mach = np.finfo(float).eps
tol_stable = 10 * 2 * eps_mach
print(" i    k_iL    textbook@L   stable@L   textbook max   stable max   ε·e^{kL}/2")
rows = {}
for i in (1, 2, 5, 8, 10, 11, 12, 13, 15, 20, 50):
    ref_L = mode_shape_mp(i, 1, 1, 30)
    ball = mode_shape_arb(i, 1, 1, 80)
    assert abs(flint.arb(mpmath.nstr(ref_L, 30)) - ball) < flint.arb("1e-28")
    assert abs(abs(ref_L) - 2) < 1e-28 and mpmath.sign(ref_L) == (-1) ** (i + 1)
    ref = np.array([float(mode_shape_mp(i, float(t), 1, 20)) for t in xs])
    tb, st = mode_shape_textbook(i, xs), mode_shape(i, xs)
    rows[i] = (abs(tb[-1] - float(ref_L)), abs(st[-1] - float(ref_L)),
               np.max(np.abs(tb - ref)), np.max(np.abs(st - ref)))
    scale = eps_mach * math.exp(float(kL(i))) / 2
    print(f"{i:2d}  {float(kL(i)):7.3f}   {rows[i][0]:9.2e}   {rows[i][1]:8.1e}"
          f"   {rows[i][2]:11.2e}   {rows[i][3]:9.1e}   {scale:9.1e}")
    assert rows[i][3] < tol_stable and rows[i][1] < tol_stable
# the textbook formula: some digits left up to mode 12, none from mode 13 on
assert rows[12][2] < 1 and all(rows[i][2] >= 1 for i in (13, 15, 20, 50))
assert rows[5][2] > 1e-11  # already 5 digits lost at mode 5

# %% [markdown]
# The textbook formula loses ~5 digits by mode 5, keeps about one digit at mode 12
# (max error 0.22; at x = L it happens to be exact, a cancellation of luck) and from
# mode 13 on has **no** correct digit: σ_i rounds to 1 and the e^{k_i(x−L)} part of
# φ_i near the free end is lost (error 2 = 100 % at x = L). The stable routine is
# within 4.4e-16 everywhere.
#
# The first five mode shapes (stable routine). The i-th clamped-free mode has i − 1
# nodes in (0, L) (checked for i ≤ 50) and starts like k_i²x² near the clamp (the
# asymptotic used in the proof of Theorem 3.1).

# %%
fine = np.linspace(0.0, 1.0, 4001)
for i in range(1, 51):
    y = mode_shape(i, fine[1:])
    nodes_i = int(np.sum(np.signbit(y[1:]) != np.signbit(y[:-1])))
    assert nodes_i == i - 1, (i, nodes_i)
    t_small = 1e-3 / float(kL(i))
    assert abs(mode_shape(i, t_small) / (float(kL(i)) * t_small) ** 2 - 1) < 1e-2
print("nodes of φ_i in (0, L): i − 1 for i = 1..50 ✔;  φ_i(x) ≈ (k_i x)² near 0 ✔")

fig, ax = plt.subplots(figsize=(8.5, 3.6))
for i in range(1, 6):
    ax.plot(fine, mode_shape(i, fine), label=f"φ$_{i}$, $k_{i}L$ = {float(kL(i)):.4f}")
ax.axhline(0, color="0.6", lw=0.6)
ax.set_xlabel("x / L")
ax.set_ylabel("φ$_i$(x)   [(1/L)∫φ$_i^2$ dx = 1]")
ax.set_title("Clamped-free mode shapes (2.17)")
ax.legend(fontsize=8, loc="center left", bbox_to_anchor=(1.01, 0.5))
fig.tight_layout()
plt.show()

# %% [markdown]
# ## 5. The model matrices (2.20)–(2.21), the 3 ft beam and the 12th-order model
#
# `derive_model_matrices(n)` inserts w = Σφ_i q_i into T (2.5), V (2.6) and δW (2.8),
# replaces each spatial integral by the identity proved in part 2
# (∫φ_i = LΦ_i, ∫φ_iφ_j = Lδ_ij, ∫φ_i″φ_j″ = Lk_i⁴δ_ij) and takes the Hessians. Note
# that the printed (2.20) is the model divided by the beam mass ρL.

# %%
mm = derive_model_matrices(3)
show("T (reduced)", mm["T"])
show("V (reduced)", mm["V"])
show("M / ρL", mm["M"])
show("K / ρL  (ω_i² = k_i⁴ EI/ρ, (2.19))", mm["K"])
show("F", mm["F"].T)
Mp, Kp, Fp = text.model_matrices(3)
zero = (sp.simplify(mm["M"] - Mp), sp.simplify(mm["K"] - Kp), sp.simplify(mm["F"] - Fp))
print("derived − printed (2.20)–(2.21):", [z.is_zero_matrix for z in zero])
assert all(z.is_zero_matrix for z in zero)
Phs = sp.symbols("Phi1:4")
det_M = sp.factor(mm["M"].det())
show("det M (n = 3)", det_M)
assert sp.expand(det_M - (1 - sum(p**2 for p in Phs))) == 0

# %% [markdown]
# **The 3 ft beam of Example 3.3.** Its physical data are not printed; the preset is
# calibrated from the printed reduced model
# P₄ = 0.0121(s² + 6.67)/(s²(s² + 17.24)). For n = 1 and a collocated sensor, (3.7) is
# P = (s² + ω₁²)/(ρL(1 − Φ₁²) s²(s² + ω₁²/(1 − Φ₁²))), so the zero fixes ω₁² = 6.67
# and the gain fixes ρL = 1/(0.0121(1 − Φ₁²)). The **pole** ω₁²/(1 − Φ₁²) is then a
# prediction, to be compared with the printed 17.24.

# %%
beam = beam_3ft()
print(beam)
print(f"ρL = {beam.mass:.6g},  ω_1..ω_5 = {np.round(beam.omegas(5), 4)} rad/s")
assert np.allclose(beam.omegas(8) / beam.omegas(1)[0],
                   [(float(kL(i)) / float(kL(1))) ** 2 for i in range(1, 9)], rtol=1e-14)  # (2.19)
P = BeamModel(beam, 1).transfer_function(0.0)
print(P)
num = P.num[0][0]
den = P.den[0][0]
print("numerator / 0.0121 =", num / 0.0121, "  denominator =", den)
assert np.allclose(num, [0.0121, 0.0, 0.0121 * 6.67], rtol=1e-12, atol=0)  # calibration inputs
pole_sq = max(abs(p) ** 2 for p in P.poles())
with mpmath.workdps(30):
    pole_sq_mp = mpmath.mpf("6.67") / (1 - Phi(1, 30) ** 2)
print(f"predicted pole ω_1²/(1 − Φ_1²) = {pole_sq:.6f} (30 digits: {mpmath.nstr(pole_sq_mp, 12)})"
      f" → rounds to {round(pole_sq, 2)}; printed 17.24")
assert abs(pole_sq - float(pole_sq_mp)) < 1e-10 and round(pole_sq, 2) == 17.24

# %% [markdown]
# **The 12th-order evaluation model** (rigid body + 5 flexible modes, collocated
# position sensor at x = 0) as a python-control `StateSpace`, cross-checked against
# the transfer function (3.7) on the jω-axis, with its poles. Zero damping (as
# assumed in §2.1.1) puts every pole on the jω-axis.

# %%
m5 = BeamModel(beam, 5)
G = m5.state_space([0.0])
P5 = m5.transfer_function(0.0)
print(type(G).__name__, "with", G.nstates, "states,", G.ninputs, "input,", G.noutputs, "output")
poles = np.array(sorted(G.poles(), key=lambda p: (abs(p), p.imag)))
print("poles:", np.round(poles, 5))
assert G.nstates == 12
assert np.max(np.abs(poles.real)) <= 1e-12 * np.max(np.abs(poles))
w_test = np.array([0.7, 3.0, 10.0, 40.0, 120.0, 300.0])
H_ss = np.array([complex(G(1j * w)) for w in w_test])
H_tf = np.array([complex(P5(1j * w)) for w in w_test])
rel = np.max(np.abs(H_ss - H_tf) / np.abs(H_tf))
print(f"max relative |G_ss(jω) − P_tf(jω)| over ω = {w_test}: {rel:.1e}")
assert rel < 1e-9

# %% [markdown]
# **What are these poles?** With f = 0, (2.13) and (2.14) give w_xxx(t, 0) = 0: the
# beam's poles are those of a beam *guided* at x = 0 (slope and shear zero) and free at
# x = L, whose frequency equation (from the same kind of boundary determinant) is
# sin βL cosh βL + cos βL sinh βL = 0. The truncated model is a Rayleigh–Ritz
# approximation with the admissible basis {1, φ_1, …, φ_n}, so its poles must lie
# *above* the exact guided-free frequencies and converge to them as n grows. (An
# independent check of M, K and the calibration; the zeros at x = 0 are the
# clamped-free ω_i.)

# %%
b_, A_, B_, C_, D_ = sp.symbols("beta A B C D")
vv = A_ * sp.cosh(b_ * x) + B_ * sp.sinh(b_ * x) + C_ * sp.cos(b_ * x) + D_ * sp.sin(b_ * x)
gf = [vv.diff(x).subs(x, 0), vv.diff(x, 3).subs(x, 0), vv.diff(x, 2).subs(x, L), vv.diff(x, 3).subs(x, L)]
det_gf = sp.factor(sp.simplify(sp.Matrix([[sp.diff(e, cc) for cc in (A_, B_, C_, D_)] for e in gf]).det()))
show("guided-free boundary determinant", det_gf)
g = lambda t: mpmath.sin(t) + mpmath.cos(t) * mpmath.tanh(t)  # noqa: E731  (det / cosh, bounded)
beta = [mpmath.findroot(g, (j - mpmath.mpf(1) / 4) * mpmath.pi) for j in range(1, 6)]
exact = np.array([beam.omega(1) * float(bj / kL(1)) ** 2 for bj in beta])
print("β_jL =", [mpmath.nstr(bj, 8) for bj in beta])
print("exact guided-free ω_j:", np.round(exact, 5))
print(" n   relative excess of the model poles over the exact guided-free frequencies")
excesses = {}
for n in (1, 2, 5, 10, 20, 50):
    Om, _V = BeamModel(beam, n).modal_basis()
    kk = min(n, 5)
    excess = (Om[1:kk + 1] - exact[:kk]) / exact[:kk]
    print(f"{n:3d}  " + "  ".join(f"{e:9.2e}" for e in excess))
    assert np.all(excess > -1e-12), (n, excess)  # Ritz values are upper bounds
    excesses[n] = excess
assert np.allclose(np.abs(poles[2::2]), BeamModel(beam, 5).modal_basis()[0][1:], rtol=1e-12)
rate = math.log(excesses[20][0] / excesses[50][0]) / math.log(50 / 20)
print(f"convergence of the first pole: excess ∝ n^-{rate:.2f};  12th-order model: first pole "
      f"+{excesses[5][0]:.1e}, fifth pole +{100 * excesses[5][4]:.1f} %")
assert abs(rate - 5) < 0.1
assert excesses[5][0] < 1e-5 and 0.03 < excesses[5][4] < 0.04

# %% [markdown]
# The excess falls like n⁻⁵. In the 12th-order model of Example 3.3 the first pole is
# within 6·10⁻⁶ of the beam's, but the fifth is 3.4 % high — the "evaluation model" is
# itself a truncation, worth remembering when it is used to judge spillover.
#
# **det M = 1 − ΣΦ_i² and Parseval.** By the Schur complement,
# det M = 1 − Σ_{i≤n} Φ_i² (proved above for n = 3), so M is positive definite iff
# Σ_{i≤n} Φ_i² < 1. Since Φ_i = (1/L)∫1·φ_i dx are the coefficients of the constant
# function 1 in the orthonormal, complete family {φ_i}, Bessel's inequality gives
# 1 − Σ_{i≤n}Φ_i² > 0 for every n, and Parseval gives Σ_{i≥1}Φ_i² = 1: det M → 0 as
# n → ∞. Numerically: the float64 det of M for n = 1..50, and the tail at 40 digits.
# Because k_iL = (2i−1)π/2 + O(e^{−(2i−1)π/2}) and σ_i = 1 + O(e^{−k_iL}),
# Φ_i² = 16/((2i−1)²π²) up to exponentially small terms, whose sum over i > n is
# (4/π²)ψ′(n + 1/2) (trigamma), so 1 − Σ_{i≤n}Φ_i² − (4/π²)ψ′(n + 1/2) must vanish to
# ~e^{−(2n+1)π/2}.

# %%
dets = []
for n in range(1, 51):
    Mn = BeamModel(beam, n).M
    dn = np.linalg.det(Mn)
    sn = 1.0 - sum(Phi(i) ** 2 for i in range(1, n + 1))
    assert abs(dn - sn) < 1e-13 and dn > 0, (n, dn, sn)
    dets.append(dn)
assert all(a > b for a, b in zip(dets, dets[1:]))  # strictly decreasing
print("det M for n = 1, 2, 3, 5, 10, 20, 50:",
      [f"{dets[n - 1]:.6f}" for n in (1, 2, 3, 5, 10, 20, 50)])
print(" n   1 − Σ_{i≤n} Φ_i²      minus (4/π²)ψ′(n+1/2)     e^{−(2n+1)π/2}")
with mpmath.workdps(45):
    for n in (5, 10, 20, 30):
        rest = 1 - mpmath.fsum(Phi(i, 45) ** 2 for i in range(1, n + 1))
        tail = 4 / mpmath.pi**2 * mpmath.psi(1, n + mpmath.mpf(1) / 2)
        bound = mpmath.exp(-(2 * n + 1) * mpmath.pi / 2)
        print(f"{n:3d}  {mpmath.nstr(rest, 15):>20s}  {mpmath.nstr(rest - tail, 3):>16s}"
              f"   {mpmath.nstr(bound, 3):>12s}")
        assert rest > 0 and abs(rest - tail) < 10 * bound + mpmath.mpf(10) ** -40
print("ΣΦ_i² = 1 (Parseval) confirmed to ~40 digits; det M = 1 − ΣΦ_i² > 0 and → 0 like 4/(π² n).")

# %%
elapsed = time.perf_counter() - T_START
print(f"All checks passed in {elapsed:.1f} s.")
