"""Chapter IV of [Thesis]_: eigenstructure assignment and robust optimal sensor placement.

(4.1)–(4.13), Theorems 4.1–4.2, the procedure of §4.1.3, Example §4.2 and
Tables 4.1–4.2.  Methods live in :mod:`flexsym.placement` and
:mod:`flexsym.spillover`; this module holds the dissertation's data.

Reconstruction of Example 4.2 (what is not printed)
---------------------------------------------------
* ROM: rigid body + first mode, ``BeamModel(beam, 1)``, modal state (2.26);
  evaluation model ``BeamModel(beam, 5)`` (12th order), undamped as in §2.1.
* Sensors: y = [v(x₁), v̇(x₂)], v the absolute displacement (3.5).  The other
  reading of (2.24)–(2.25) (flexure w only) cannot be what was used: w(0) = 0,
  so the printed optimum x₂ = 0 would measure nothing, and the rigid-body mode
  would be unobservable, making pole assignment impossible.
* Eigenvalues: Table 4.1 lists 16 closed-loop poles; the 8 slowest are the
  perturbed controller/observer eigenvalues.  Every split of them into a
  controller set and an observer set (closed under conjugation) was tried; the
  observer set {4 real poles} with the controller set {2 pairs} is the only
  one that reproduces Table 4.1 and the stability pattern of Table 4.2.  The
  assigned values are then *solved for*: 8 real unknowns such that the
  nominal closed loop's 8 slowest poles equal the printed 8 exactly (Gauss–
  Newton); the 8 residual-mode poles of Table 4.1 and all of Table 4.2 are
  then predictions.
* Step 2's F¹ needs parameters u_i¹ (not printed).  u_i¹ = e₁ (the position
  sensor only, ``u0="first"``) reproduces Table 4.2's "arbitrary" column to
  print precision; u_i¹ = (1, 1) does not.
"""
from __future__ import annotations

import functools
import math

import numpy as np

from ..model import BeamModel
from ..placement import (
    assign_observer,
    beam_placement_problem,
    derive_theorem_4_2,
    eigenvalue_condition_numbers,
    gain_from_eigenstructure,
    initial_eigenvectors,
    eigenvector_subspaces,
    kappa2,
    optimal_eigenvectors,
    optimal_index,
    optimal_sensor_placement,
    orthonormal_targets,
    place_poles_observer,
    robustness_index,
    state_feedback_gain,
)
from ..spillover import closed_loop_matrix
from ..thesis import beam_3ft
from ..thesis import printed as text
from ..thesis.printed import EXAMPLE_4_2, TABLE_4_1, TABLE_4_2
from . import Finding, Outcome, Verdict, claim
from .calibration import spread
from .compare import THESIS_READING, match, verdict

__all__ = ["compare_theorem_4_2", "table_4_2_controllers"]

CH = "CH4"
BEAM = beam_3ft()
S_ARB = EXAMPLE_4_2["S_arbitrary"]
S_OPT_PRINTED = EXAMPLE_4_2["S_optimal"]
KAPPA1_PRINTED = EXAMPLE_4_2["kappa_initial"]
KAPPA_OPT_PRINTED = EXAMPLE_4_2["kappa_optimal"]
DROP = EXAMPLE_4_2["drop"]
GRID = 61  # points per coordinate of the global search over [0, 3 ft]², h = 0.05 ft


def _poles_summary(m) -> str:
    """max |Δ|, max relative |Δ| of a :class:`flexsym.claims.compare.Match` (descriptive)."""
    d = np.array([abs(q.computed - complex(q.printed.value)) for q in m.pairs])
    rel = d / np.maximum(np.abs([complex(q.printed.value) for q in m.pairs]), 1e-12)
    return f"max |Δ| = {d.max():.3f}, max rel {rel.max():.1e}"


@functools.lru_cache(maxsize=None)
def _problem(beam=BEAM):
    rom = BeamModel(beam, 1)
    A, B, C_of_S, bounds = beam_placement_problem(rom, ("position", "rate"))
    return rom, A, B, C_of_S, bounds


def _plant(beam, S):
    G = BeamModel(beam, 5).state_space([S[0]], rates=[S[1]])
    return np.asarray(G.A), np.asarray(G.B), np.asarray(G.C)


def _design(p, u0, beam=BEAM):
    """Controller gain K, Q (from F¹ at S_ARB), optimal observer at the printed optimum."""
    _, A, B, C_of_S, _ = _problem(beam)
    obs = list(p[:4])
    ctrl = [p[4] + 1j * p[5], p[4] - 1j * p[5], p[6] + 1j * p[7], p[6] - 1j * p[7]]
    K = state_feedback_gain(A, B, ctrl)
    F1, U1 = initial_eigenvectors(A, C_of_S(S_ARB), obs, u0)
    Q = orthonormal_targets(F1, obs)
    d = assign_observer(A, C_of_S(S_OPT_PRINTED), obs, Q)
    return K, obs, ctrl, F1, U1, Q, d


def _closed_loop(beam, S, K, L, C, rom_beam=BEAM):
    """Poles of the evaluation model BeamModel(beam, 5) with the observer controller of the ROM."""
    _, A, B, _, _ = _problem(rom_beam)
    return np.linalg.eigvals(closed_loop_matrix(_plant(beam, S), (A, B, C), K, L))


@functools.lru_cache(maxsize=None)
def inferred_eigenvalues(u0: str = "first", beam=BEAM):
    """Assigned eigenvalues solved from Table 4.1 (8 slowest poles), see module docstring.

    The fit's residuals pair poles by distance (least squares for the eigenvalues, not the
    printed-vs-computed rule of :mod:`flexsym.claims.compare`).
    """
    import scipy.optimize

    _, _, _, C_of_S, _ = _problem(beam)
    slow = TABLE_4_1.values[:6]
    target = TABLE_4_1[:6].full()

    def res(p):
        K, _, _, _, _, _, d = _design(p, u0, beam)
        ev = _closed_loop(beam, S_OPT_PRINTED, K, d.L, C_of_S(S_OPT_PRINTED), beam)
        ev = ev[np.argsort(np.abs(ev))][:8]
        D = np.abs(ev[:, None] - target[None, :])
        r, c = scipy.optimize.linear_sum_assignment(D)
        dz = ev[r] - target[c]
        return np.r_[dz.real, dz.imag]

    # start from the printed slow poles: 4 real (observer), 2 pairs (controller)
    p0 = np.r_[slow[:4].real, slow[4].real, slow[4].imag, slow[5].real, slow[5].imag]
    sol = scipy.optimize.least_squares(res, p0, xtol=1e-13, ftol=1e-13)
    return tuple(sol.x), float(np.abs(sol.fun).max())


def _residual_poles(u0: str, beam=BEAM):
    """The 8 residual-mode poles of the nominal closed loop, eigenvalues re-solved on ``beam``."""
    p, _ = inferred_eigenvalues(u0, beam)
    K, obs, ctrl, F1, U1, Q, d = _design(p, u0, beam)
    _, _, _, C_of_S, _ = _problem(beam)
    ev = _closed_loop(beam, S_OPT_PRINTED, K, d.L, C_of_S(S_OPT_PRINTED), beam)
    return ev[np.argsort(np.abs(ev))][8:]


@functools.lru_cache(maxsize=None)
def _search(u0: str = "first"):
    _, A, _, C_of_S, bounds = _problem()
    p, _ = inferred_eigenvalues(u0)
    return optimal_sensor_placement(A, C_of_S, list(p[:4]), S_ARB, bounds, grid=GRID, u0=u0)


def _fmt(z):
    z = complex(z)
    return f"{z.real:.4g}" if abs(z.imag) < 1e-12 else f"{z.real:.4g}±j{abs(z.imag):.4g}"


# ------------------------------------------------------------------ (4.1)–(4.2)
@claim("ch4.eq4.1-4.2", chapter=CH, source="§4.1.1, eqs. (4.1)–(4.2)",
       statement="Cond_i(λ_i) = ‖f_i‖‖z_i‖/|z_i^t f_i| ≥ 1 and max_i Cond_i ≤ K₂(F) = ‖F‖₂‖F⁻¹‖₂")
def check_condition_numbers(ctx):
    rng = np.random.default_rng(4)
    worst_low, worst_ratio = math.inf, 0.0
    for _ in range(300):
        n = int(rng.integers(2, 9))
        M = rng.standard_normal((n, n)) * 10 ** rng.uniform(-2, 2, (n, n))
        lam, cond = eigenvalue_condition_numbers(M)
        _, V = np.linalg.eig(M)
        # any scaling of the columns of F is an eigenvector matrix too
        Vs = V * 10 ** rng.uniform(-3, 3, n)
        k = min(kappa2(V), kappa2(Vs))
        worst_low = min(worst_low, cond.min())
        worst_ratio = max(worst_ratio, cond.max() / k)
    ok = worst_low >= 1 - 1e-12 and worst_ratio <= 1 + 1e-9
    return Outcome(verdict(ok), "Cond_i ≥ 1, max Cond_i ≤ K₂(F)",
                   f"300 random matrices (n = 2…8, entries over 4 decades), F with arbitrary column "
                   f"scalings: min Cond_i = {worst_low:.6f}, max (max_i Cond_i)/K₂(F) = {worst_ratio:.6f}",
                   "Cond_i = ‖f_i‖‖z_i‖/|z_i^H f_i| with z_i^H the i-th row of F⁻¹ (up to scale) "
                   "gives Cond_i = ‖f_i‖‖e_iᵗF⁻¹‖ ≤ ‖F‖‖F⁻¹‖ for every scaling (Wilkinson)",
                   findings=(Finding("(4.1) for complex λ_i", "|z_i^t f_i|", "|z_i^H f_i|",
                                     "with complex eigenvectors the plain transpose is not the "
                                     "inner product; z_i^t f_i can even vanish"),))


# ------------------------------------------------------------------ Theorem 4.1
@claim("ch4.thm4.1", chapter=CH, source="§4.1.2, Theorem 4.1, (4.3)–(4.5)",
       statement="If ‖F − Q‖₂ < 1, minimising J = ‖F − Q‖_F² over F ∈ 𝓕 reduces K₂(F); an "
                 "example exists with ‖R‖₂ > 1 where minimising J worsens K₂",
       group="Example 4.2 placement search")
def check_theorem_4_1(ctx):
    rng = np.random.default_rng(41)
    chain_ok = True
    for _ in range(400):
        n = int(rng.integers(2, 7))
        Q, _ = np.linalg.qr(rng.standard_normal((n, n)))
        R = rng.standard_normal((n, n)) * rng.uniform(0.01, 0.3)
        F = Q - R
        r2 = np.linalg.norm(R, 2)
        c1 = np.linalg.norm(F, 2) <= 1 + r2 + 1e-12
        c2 = r2 >= 1 or np.linalg.norm(np.linalg.inv(F), 2) <= 1 / (1 - r2) + 1e-9
        c3 = r2 <= np.linalg.norm(R, "fro") + 1e-12
        c4 = abs(robustness_index(F, Q) - (np.trace(F.T @ F - 2 * Q.T @ F) + n)) < 1e-9 * (1 + n)
        chain_ok &= bool(c1 and c2 and c3 and c4)
    # a counterexample inside 𝓕 from Example 4.2: F* minimises J; rescaling its columns
    # (still eigenvectors, still in 𝓕) raises J but lowers K₂
    res = _search("first")
    _, A, _, C_of_S, _ = _problem()
    p, _ = inferred_eigenvalues("first")
    F, U, J = optimal_eigenvectors(A, C_of_S(S_OPT_PRINTED), list(p[:4]), res.Q)
    # J is stationary at its minimiser F*, K₂ generically is not: rescale the columns of F*
    # (D diagonal, F*D ∈ 𝓕) a little along −∇ log K₂ — J rises (2nd order), K₂ falls (1st)
    g = np.zeros(F.shape[1])
    for i in range(F.shape[1]):
        d = np.ones(F.shape[1])
        d[i] = math.exp(1e-6)
        g[i] = (math.log(kappa2(F * d)) - math.log(kappa2(F / d))) / 2e-6
    Fn = F * np.exp(-0.05 * g / np.linalg.norm(g))
    rows = [("F* (J-minimiser)", J, kappa2(F), np.linalg.norm(res.Q - F, 2)),
            ("F*D (columns rescaled, in 𝓕)", robustness_index(Fn, res.Q), kappa2(Fn),
             np.linalg.norm(res.Q - Fn, 2))]
    cex_small_R = rows[0][1] < rows[1][1] and rows[0][2] > rows[1][2] and max(r[3] for r in rows) < 1
    # promised example, ‖R‖₂ > 1: F¹ and F* at the arbitrary positions, step 2 vs step 5
    F1 = res.F1
    Fs, _, Js = optimal_eigenvectors(A, C_of_S(S_ARB), list(p[:4]), res.Q)
    big = (robustness_index(F1, res.Q), kappa2(F1), np.linalg.norm(res.Q - F1, 2))
    # search for the promised example on random systems: J decreases, K₂ increases, ‖R‖₂ > 1
    found = None
    for _ in range(400):
        n, m = 4, 2
        Ar = rng.standard_normal((n, n))
        Cr = rng.standard_normal((m, n))
        lam = -rng.uniform(0.5, 4, n)
        Fa, _ = initial_eigenvectors(Ar, Cr, lam, rng.standard_normal(m))
        Qr, _ = np.linalg.qr(rng.standard_normal((n, n)))
        Fb, _, Jb = optimal_eigenvectors(Ar, Cr, lam, Qr)
        Ja = robustness_index(Fa, Qr)
        if Jb < Ja and kappa2(Fb) > kappa2(Fa) and np.linalg.norm(Qr - Fa, 2) > 1:
            found = (Ja, Jb, kappa2(Fa), kappa2(Fb), np.linalg.norm(Qr - Fa, 2),
                     np.linalg.norm(Qr - Fb, 2))
            break
    txt = "; ".join(f"{nm}: J = {j:.4f}, K₂ = {k:.3f}, ‖R‖₂ = {r:.3f}" for nm, j, k, r in rows)
    promised = ("random 4×4, m = 2 system: J {:.3f} → {:.3f} while K₂ {:.2f} → {:.2f}, ‖R‖₂ "
                "{:.2f} → {:.2f}".format(*found) if found else "no example in 400 random systems")
    verdict = Verdict.VERIFIED if (chain_ok and not cex_small_R) else Verdict.REFUTED
    return Outcome(
        verdict, "‖R‖₂ < 1 ⇒ minimising J reduces K₂(F)",
        f"inequality chain ‖F‖₂ ≤ 1 + ‖R‖₂, ‖F⁻¹‖₂ ≤ 1/(1 − ‖R‖₂), ‖R‖₂ ≤ ‖R‖_F, (4.3) = (4.4) "
        f"{'holds' if chain_ok else 'FAILS'} on 400 random cases; counterexample within 𝓕 "
        f"(Example 4.2, x = (3, 0)): {txt}; step 2 → 5 at x = (0.2, 0.4): J {big[0]:.3f} → "
        f"{Js:.3f}, K₂ {big[1]:.1f} → {kappa2(Fs):.2f}, ‖Q − F¹‖₂ = {big[2]:.2f}; promised "
        f"‖R‖₂ > 1 example: {promised}",
        "the proof bounds K₂(F) ≤ (1 + ‖R‖₂)/(1 − ‖R‖₂); minimising J lowers this bound, not "
        "K₂ itself: the J-minimiser can have the larger K₂ even with ‖R‖₂ < 1",
        findings=(
            Finding("Theorem 4.1", "minimising J reduces K₂(F) (‖R‖₂ < 1)",
                    f"J {rows[1][1]:.4f} → {rows[0][1]:.4f} raises K₂ {rows[1][2]:.3f} → "
                    f"{rows[0][2]:.3f} with ‖R‖₂ ≤ {max(r[3] for r in rows):.3f}",
                    "only the bound (1+‖R‖₂)/(1−‖R‖₂) on K₂ decreases with ‖R‖₂ ≤ ‖R‖_F = √J"),
            Finding("proof of Theorem 4.1", "the RHS of (2.3) … the cost (3.2)",
                    "the RHS of (4.5) … the cost (4.4)", "equation references point to chapter "
                    "II/III equations; the argument is about (4.5) and (4.4)"),
        ),
        details={"promised_example": found})


# ------------------------------------------------------------------ Theorem 4.2
def compare_theorem_4_2(derivation: dict, printed: dict | None = None) -> dict[str, bool]:
    """The derivation of Theorem 4.2 against the printed (4.9)–(4.11), as zero differences.

    Parameters
    ----------
    derivation : dict
        :func:`flexsym.placement.derive_theorem_4_2`.
    printed : dict, optional
        :func:`flexsym.thesis.printed.theorem_4_2` of the same shape (default).

    Returns
    -------
    dict
        name → bool: the cost ‖f_i − q_i‖² is (4.9), the stationary point is (4.10)
        and the minimum is (4.11) (per eigenvalue, q_i^t q_i = 1 for the printed n).
    """
    import sympy as sp

    d = derivation
    if printed is None:   # the comparison depends on these four only: remembered by their values
        return dict(_compare_with_printed(tuple(d["shape"]), d["cost"],
                                          sp.ImmutableMatrix(d["u_solved"]), d["J_min"]))
    return _compare_4_2(d["cost"], d["u_solved"], d["J_min"], printed)


@functools.lru_cache(maxsize=8)
def _compare_with_printed(shape, cost, u_solved, J_min) -> dict[str, bool]:
    return _compare_4_2(cost, u_solved, J_min, text.theorem_4_2(*shape))


def _compare_4_2(cost, u_solved, J_min, pr) -> dict[str, bool]:
    import sympy as sp

    return {
        "(4.9) is ‖f_i − q_i‖² with f_i = Ψ_i C^t u_i (4.8)":
            sp.simplify(cost - pr["4.9"]) == 0,
        "∂J/∂u = 0 solves to (4.10)":
            all(sp.simplify(e) == 0 for e in (u_solved - pr["4.10"])),
        "minimum value is (4.11) (per eigenvalue, q^t q = 1)":
            sp.simplify(J_min - pr["4.11"]) == 0,
    }


@claim("ch4.thm4.2", chapter=CH, source="§4.1.2, Theorem 4.2, (4.6), (4.8)–(4.11)",
       statement="f_i* = Ψ_iC^t[CΨ_i^tΨ_iC^t]⁻¹CΨ_i^t q_i, u_i* (4.10) and "
                 "J* = n − Σ q_i^tΨ_iC^t[CΨ_i^tΨ_iC^t]⁻¹CΨ_i^t q_i minimise J")
def check_theorem_4_2(ctx):
    d = derive_theorem_4_2(3, 2)
    checks = compare_theorem_4_2(d) | d["checks"]
    sym_ok = all(checks.values())
    # numerics: the closed form vs brute-force minimisation over u; printed ^t vs ^H for complex λ
    _, A, _, C_of_S, _ = _problem()
    rng = np.random.default_rng(42)
    worst_gap, worst_formula, complex_err = 0.0, 0.0, 0.0
    for _ in range(50):
        S = tuple(rng.uniform(0, 3, 2))
        lam = np.array([-1 + 2j, -1 - 2j, -rng.uniform(0.5, 3), -rng.uniform(3.5, 6)])
        Q, _ = np.linalg.qr(rng.standard_normal((4, 4)) + 1j * rng.standard_normal((4, 4)))
        C = C_of_S(S)
        F, U, J = optimal_eigenvectors(A, C, lam, Q)
        Jh = optimal_index(A, C, lam, Q).real          # (4.6) with ^H: the minimum
        Jt = optimal_index(A, C, lam, Q, transpose="T")  # (4.6) with the printed plain ^t
        Gs = eigenvector_subspaces(A, C, lam)
        for i in range(4):
            G = Gs[i]
            # perturbing u_i* never lowers the cost
            for _ in range(5):
                du = (rng.standard_normal(2) + 1j * rng.standard_normal(2)) * 1e-3 * np.linalg.norm(U[:, i])
                worst_gap = min(worst_gap, np.linalg.norm(G @ (U[:, i] + du) - Q[:, i]) ** 2
                                - np.linalg.norm(F[:, i] - Q[:, i]) ** 2)
        worst_formula = max(worst_formula, abs(Jh - J))
        complex_err = max(complex_err, abs(Jt - J))
    ok = sym_ok and worst_gap > -1e-12 and worst_formula < 1e-8
    return Outcome(
        verdict(ok), "(4.6), (4.10), (4.11)",
        "SymPy: " + "; ".join(f"{k}: {v}" for k, v in checks.items())
        + f". Numerics (Example 4.2 ROM, 50 random S, complex pair in Λ, complex unitary Q): "
          f"|J*(4.6 with ^H) − J*(lstsq)| ≤ {worst_formula:.1e}; perturbing u_i* lowers J by "
          f"≤ {max(0.0, -worst_gap):.1e}; (4.6) with plain ^t is off by up to {complex_err:.3g}",
        "stationarity of (4.9) solved symbolically equals (4.10); the Hessian 2G^tG ≻ 0 makes it "
        "the minimum; substituted, (4.11)",
        findings=(Finding("(4.6), (4.9)–(4.11) for complex λ_i", "Ψ_i^t, C Ψ_i^t Ψ_i C^t, q_i^t",
                          "Ψ_i^H, C Ψ̄_i^t Ψ_i C^t, q_i^H",
                          f"complex eigenvalues (Table 4.1 has pairs) need Hermitian transposes; "
                          f"the printed transposes give a complex 'J*' off by up to {complex_err:.3g}"),),
        printed_tex=r"u_i^* = [C \Psi_i^t \Psi_i C^t]^{-1} C \Psi_i^t q_i,\quad J^* = n - \sum_{i=1}^n "
                    r"q_i^t \Psi_i C^t [C \Psi_i^t \Psi_i C^t]^{-1} C \Psi_i^t q_i",
        computed_tex=_gradient_tex(d))


def _gradient_tex(d) -> str:
    """SymPy's matrix-calculus gradient of (4.9) (G = Ψ_i C^t), the stationarity condition."""
    from ..latex import tex

    if d["matrix_gradient"] is None:
        return ""
    return (r"\frac{\partial J_i}{\partial u} = " + tex(d["matrix_gradient"]) +
            r" = 0,\quad G = \Psi_i C^t")


@claim("ch4.eq4.13", chapter=CH, source="§4.1.3 step 5, eq. (4.13)",
       statement="L^t = −[u_1* … u_n*] F*⁻¹ assigns the eigenvalues {λ_i} to A − LC")
def check_gain(ctx):
    _, A, _, C_of_S, _ = _problem()
    rng = np.random.default_rng(13)
    worst = 0.0
    for _ in range(100):
        S = tuple(rng.uniform(0, 3, 2))
        lam = [-rng.uniform(0.3, 2) + 1j * rng.uniform(0.5, 3)]
        lam = [lam[0], np.conj(lam[0]), -rng.uniform(0.2, 2), -rng.uniform(2.1, 5)]
        d = assign_observer(A, C_of_S(S), lam)
        worst = max(worst, d.max_eig_error / max(abs(x) for x in lam))
    return Outcome(verdict(worst < 1e-8), "eig(A − LC) = {λ_i}",
                   f"100 random sensor positions and eigenvalue sets (a conjugate pair + 2 real) "
                   f"on the Example 4.2 ROM: L real, max relative eigenvalue error {worst:.1e}",
                   "from (A^t − C^tL^t) f_i = λ_i f_i and (λ_iI − A^t) f_i = C^t u_i (4.8): "
                   "C^t(u_i + L^t f_i) = 0, so L^t F = −U (C full row rank); conjugate targets "
                   "make L real")


# ------------------------------------------------------------------ Example 4.2
@claim("ch4.example4.2.kappa", chapter=CH, source="§4.2, text",
       statement="K₂(F¹) = 2541.4 at x₁ = 0.2 ft, x₂ = 0.4 ft; K₂(F*) = 18.54 at the optimum")
def check_example_kappa(ctx):
    out = []
    for u0 in ("first", "ones"):
        p, fit = inferred_eigenvalues(u0)
        K, obs, ctrl, F1, U1, Q, d = _design(p, u0)
        out.append((u0, kappa2(F1), d.kappa, kappa2(F1 / np.linalg.norm(F1, axis=0)), fit))
    # the other reading of (2.24)–(2.25): sensors measure the flexure w only (no rigid body)
    import control

    rom, A, _, C_of_S, _ = _problem()
    _, V = rom.modal_basis()
    ranks = []
    for S in (S_ARB, S_OPT_PRINTED):
        w_rows = rom.output_matrix(list(S)).copy()
        w_rows[:, 0] = 0.0  # w = Σφ_i q_i: no z component
        modal = w_rows @ V
        Cw = np.zeros((2, 4))
        Cw[0, 0::2], Cw[1, 1::2] = modal[0], modal[1]
        O = control.obsv(A, Cw)
        ranks.append(int(np.linalg.matrix_rank(O, tol=1e-10 * np.abs(O).max())))
    txt = "; ".join(f"u_i¹ = {'e₁' if u0 == 'first' else '(1,1)'}: K₂(F¹) = {k1:.1f} "
                    f"(unit columns {k1n:.1f}), K₂(F*) at (3, 0) = {ks:.2f}"
                    for u0, k1, ks, k1n, _ in out)
    # sensitivity to the unprinted u¹ = (cos t, sin t), eigenvalues fixed (u¹ = e₁ fit)
    p, _ = inferred_eigenvalues("first")
    obs = list(p[:4])
    scan = []
    for t in np.linspace(-1.4, 1.4, 29):
        F1, _ = initial_eigenvectors(A, C_of_S(S_ARB), obs, np.array([math.cos(t), math.sin(t)]))
        Fs, _, _ = optimal_eigenvectors(A, C_of_S(S_OPT_PRINTED), obs, orthonormal_targets(F1, obs))
        scan.append((kappa2(F1), kappa2(Fs)))
    scan = np.array(scan)
    txt += (f". Over u¹ = (cos t, sin t), |t| ≤ 1.4: K₂(F¹) ∈ [{scan[:, 0].min():.0f}, "
            f"{scan[:, 0].max():.0f}], K₂(F*) ∈ [{scan[:, 1].min():.1f}, {scan[:, 1].max():.0f}]")
    txt += (f". Reading y = [v(x₁), v̇(x₂)] with v = z + w the absolute displacement (3.5); the "
            f"flexure-only reading (w of (2.24)) gives observability rank {ranks[0]} at (0.2, 0.4) "
            f"and {ranks[1]} at (3, 0) (of 4): the rigid-body mode is unobservable, no "
            f"eigenvalue assignment, no K₂")
    return Outcome(
        Verdict.DEVIATION, f"K₂(F¹) = {KAPPA1_PRINTED}, K₂(F*) = {KAPPA_OPT_PRINTED}", txt,
        "same pattern (F¹ ill-conditioned by 2–3 decades, F* well conditioned) and magnitudes; "
        "the exact values depend on the unprinted u_i¹, the state coordinates and the assigned "
        "eigenvalues (here solved from Table 4.1)",
        details={"eigenvalues": {u0: inferred_eigenvalues(u0)[0] for u0 in ("first", "ones")}})


@claim("ch4.example4.2.optimum", chapter=CH, source="§4.2 text; §4.1.3 step 4, (4.7)",
       statement="The optimal sensor locations are x₁ = 3 ft (position) and x₂ = 0 ft (rate)",
       group="Example 4.2 placement search")
def check_example_optimum(ctx):
    res = _search("first")
    _, A, _, C_of_S, _ = _problem()
    p, _ = inferred_eigenvalues("first")
    obs = list(p[:4])
    _, _, J_printed = optimal_eigenvectors(A, C_of_S(S_OPT_PRINTED), obs, res.Q)
    cmp = {m: place_poles_observer(A, C_of_S(res.S_opt), obs, m) for m in ("YT", "KNV0")}
    alt = _search("ones")
    figs = ()
    if ctx.figure_dir is not None:
        from ..plots import landscape_plot

        rel = ctx.save_figure(landscape_plot(res, printed=S_OPT_PRINTED), "ch4_J_landscape")
        figs = (rel,) if rel else ()
    x1_ok = abs(res.S_opt[0] - 3.0) < 1e-6
    x2_ok = abs(res.S_opt[1] - 0.0) < 0.05
    # J* only sees the ROM: evaluate the spillover of both placements on the 12th-order model
    K = _design(p, "first")[0]
    ab = {}
    for S in (res.S_opt, S_OPT_PRINTED):
        dS = assign_observer(A, C_of_S(S), obs, res.Q)
        ab[S] = float(_closed_loop(BEAM, S, K, dS.L, C_of_S(S)).real.max())
    import scipy.optimize

    loc = scipy.optimize.minimize(lambda S: optimal_eigenvectors(A, C_of_S(tuple(S)), obs, res.Q)[2],
                                  S_ARB, method="L-BFGS-B", bounds=[(0, 3), (0, 3)])
    # the global minimum of (4.7) certified, and the stability at it proved (Routh)
    from ..placement import certified_placement, closed_loop_stability, placement_problem

    cert = certified_placement(placement_problem(BeamModel(BEAM, 1), ("position", "rate")), obs,
                               res.Q, tol=1e-6)
    stab = {}
    for S in (cert.S_best, S_OPT_PRINTED):
        dS = assign_observer(A, C_of_S(S), obs, res.Q)
        stab[S] = closed_loop_stability(_plant(BEAM, S), (A, _problem()[2], C_of_S(S)), K, dS.L)
    cs, cp = stab[cert.S_best], stab[S_OPT_PRINTED]
    (b1, b2) = cert.box
    certified = Finding(
        "§4.1.3 steps 1–5 / §4.2: minimising J* (4.7) gives the stable optimum (3, 0)",
        "optimum x₁ = 3 ft, x₂ = 0 ft; the optimal SIMO design is stable (Tables 4.1–4.2)",
        f"interval branch-and-bound ({cert.boxes} boxes): min J* ∈ [{cert.lower_bound:.7f}, "
        f"{cert.upper_bound:.7f}] (proved), every minimiser in x₁ ∈ [{b1[0]:.4f}, {b1[1]:.4f}], "
        f"x₂ ∈ [{b2[0]:.4f}, {b2[1]:.4f}] ft; J*(3, 0) = {J_printed:.5f} > the upper bound, so "
        f"(3, 0) is not the minimiser of (4.7). Nominal 12th-order loop at S* = "
        f"({cert.S_best[0]:.4f}, {cert.S_best[1]:.4f}): {cs.rhp_count} poles in Re s > 0 "
        f"(Routh on the exact characteristic polynomial; max Re = {cs.max_real:+.3f}); at (3, 0): "
        f"{cp.rhp_count} (max Re = {cp.max_real:+.3f})",
        "the procedure as stated (min J* on the 4th-order ROM) yields a design the evaluation "
        "model destabilises: J* sees neither the unmodelled modes nor the measurement spillover "
        "(2.32) of the rate sensor.  The stable printed (3, 0) cannot be the outcome of step 4 "
        "as described — a coarse or local search, or an unstated stability screen on the "
        "evaluation model, chose it.  The procedure needs the closed-loop check (Thm 2.3) as a "
        "constraint of (4.7)")
    return Outcome(
        Verdict.VERIFIED if (x1_ok and x2_ok) else Verdict.DEVIATION,
        "x₁* = 3 ft, x₂* = 0 ft",
        f"grid {GRID}×{GRID} over [0, 3]² ft (h = {res.grid_step:.3f} ft) + L-BFGS-B from the "
        f"{len(res.refinements)} best cells: S* = ({res.S_opt[0]:.4f}, {res.S_opt[1]:.4f}) ft, "
        f"J* = {res.J_opt:.5f} (at the printed (3, 0): {J_printed:.5f}); heuristic lower bound "
        f"min_grid J* − Lip·h·√2/2 = {res.lower_bound_estimate:.4f} (Lip ≈ {res.lipschitz_estimate:.2f}/ft); "
        f"K₂(F*) = {res.kappa_optimal:.2f} (unit columns {res.design.kappa_closed_loop:.2f}); "
        f"scipy place_poles on the same (A, C(S*)): YT K₂ = {cmp['YT'].kappa:.2f}, KNV0 K₂ = "
        f"{cmp['KNV0'].kappa:.2f}; with u_i¹ = (1,1): S* = ({alt.S_opt[0]:.3f}, {alt.S_opt[1]:.3f}); "
        f"a local search from S⁰ = (0.2, 0.4) ends at ({loc.x[0]:.3f}, {loc.x[1]:.3f}), J* = "
        f"{loc.fun:.4f}; nominal 12th-order closed loop: max Re = {ab[res.S_opt]:+.3f} at S*, "
        f"{ab[S_OPT_PRINTED]:+.3f} at the printed (3, 0)",
        "x₁ = 3 ft (free end) reproduced for both readings of step 2; x₂ = 0 not: J* is lower "
        "for x₂ ≈ 1 ft, and flat along x₂ (J*(3, 0) is within a few % of the minimum)",
        findings=(Finding("§4.2 / (4.7): the J*-optimal placement is robust",
                          "optimum (3, 0): stable nominal and perturbed loops",
                          f"global J* minimiser ({res.S_opt[0]:.2f}, {res.S_opt[1]:.2f}) gives an "
                          f"UNSTABLE nominal 12th-order loop (max Re {ab[res.S_opt]:+.3f}); (3, 0) "
                          f"is stable ({ab[S_OPT_PRINTED]:+.3f})",
                          "J* measures the ROM's eigenvector conditioning only and ignores the "
                          "measurement spillover (2.32) of the rate sensor; placement needs a "
                          "spillover check (Thm 2.3) as well"), certified),
        figures=figs,
        details={"S_opt": res.S_opt, "J_opt": res.J_opt, "kappa_opt": res.kappa_optimal,
                 "place_poles": {m: v.kappa for m, v in cmp.items()},
                 "max_real_nominal": {str(k): v for k, v in ab.items()},
                 "certified": {"lower_bound": cert.lower_bound, "upper_bound": cert.upper_bound,
                               "box": cert.box, "S_best": cert.S_best, "boxes": cert.boxes,
                               "rhp_poles": {str(k): v.rhp_count for k, v in stab.items()}}})


@claim("ch4.table4.1", chapter=CH, source="§4.2, Table 4.1",
       statement="Closed-loop poles of the compensated 12th-order nominal evaluation model")
def check_table_4_1(ctx):
    printed = TABLE_4_1[6:]   # the 8 residual-mode poles: predictions
    rows = []
    for u0 in ("first", "ones"):
        p, fit = inferred_eigenvalues(u0)
        high = _residual_poles(u0)
        allowance = spread(printed.text, lambda b, u0=u0: _residual_poles(u0, b), reading=THESIS_READING)
        m = match(printed.text, high, allowance, reading=THESIS_READING)
        m0 = match(printed.text, high, reading=THESIS_READING)
        rows.append((u0, fit, m, m0, p, high))
    best = min(rows, key=lambda r: r[2].worst)
    figs = ()
    if ctx.figure_dir is not None:
        from ..plots import pole_map_plot

        K, obs, ctrl, F1, U1, Q, d = _design(rows[0][4], "first")
        _, _, _, C_of_S, _ = _problem()
        C = C_of_S(S_OPT_PRINTED)
        fig = pole_map_plot({"nominal (computed)": _closed_loop(BEAM, S_OPT_PRINTED, K, d.L, C),
                             "35 % drop (computed)": _closed_loop(BEAM.frequency_scaled(1 - DROP),
                                                                  S_OPT_PRINTED, K, d.L, C),
                             "Table 4.1 (printed)": TABLE_4_1.full(),
                             "Table 4.2 optimal (printed)": TABLE_4_2["SIMO optimal x=(3, 0)"].full()},
                            title="Example 4.2, optimal design x = (3, 0)")
        rel = ctx.save_figure(fig, "ch4_pole_map")
        figs = (rel,) if rel else ()
    p = rows[0][4]
    return Outcome(
        Verdict.VERIFIED if best[2].ok else Verdict.DEVIATION,
        ", ".join(_fmt(z) for z in TABLE_4_1.values),
        "assigned eigenvalues solved from the 8 slowest printed poles (residual "
        f"{rows[0][1]:.0e}): observer {', '.join(f'{x:.4f}' for x in p[:4])}, controller "
        f"{p[4]:.4f}±j{p[5]:.4f}, {p[6]:.4f}±j{p[7]:.4f}; predicted residual-mode poles "
        + "; ".join(f"u¹ = {'e₁' if r[0] == 'first' else '(1,1)'}: "
                    + ", ".join(_fmt(z) for z in r[5][r[5].imag > 0])
                    + f" ({_poles_summary(r[2])}; {r[2].n_ok} of {len(r[2].pairs)} agree with the "
                      f"calibration allowance, {r[3].n_ok} without; worst {r[2].worst:.1f} units of the "
                      f"last printed digit)"
                    for r in rows),
        "the 8 residual-mode poles (frequencies and spillover damping) are predicted, not fitted; "
        "verified only if, for one reading of u_i¹, every predicted part agrees: ½ unit of the last "
        "printed digit (the thesis' rounded-or-truncated reading) plus its spread over the beams "
        "calibrated from the corners of P_4's rounding box, the eigenvalues re-solved on each "
        "(flexsym.claims.compare, flexsym.claims.calibration); frequencies agree to ≤ 0.15 %",
        figures=figs)


def table_4_2_controllers(u0: str = "first") -> dict:
    """The three observer controllers of Table 4.2, as :func:`check_table_4_2` builds them.

    Keys are those of ``TABLE_4_2`` (SISO collocated, SIMO at the arbitrary and at the
    optimal sensors); each value is a dict with ``positions`` and ``rates`` (the sensors of
    the evaluation model ``BeamModel(beam, 5).state_space(positions, rates)``), ``rom`` =
    (A, B, C) of the ROM the controller is built on, and the gains ``K``, ``L``: u = −K x̂,
    dx̂/dt = A x̂ + B u + L (y − C x̂).  The eigenvalues are those solved from Table 4.1
    (:func:`inferred_eigenvalues` with ``u0``).
    """
    rom, A, B, C_of_S, _ = _problem()
    p, _ = inferred_eigenvalues(u0)
    K, obs, ctrl, F1, U1, Q, d = _design(p, u0)
    G0 = rom.state_space([0.0])
    C0 = np.asarray(G0.C)
    Ls = place_poles_observer(G0.A, G0.C, obs).L
    rows = ((([0.0], []), (A, B, C0), Ls),
            (([S_ARB[0]], [S_ARB[1]]), (A, B, C_of_S(S_ARB)), gain_from_eigenstructure(F1, U1)),
            (([S_OPT_PRINTED[0]], [S_OPT_PRINTED[1]]), (A, B, C_of_S(S_OPT_PRINTED)), d.L))
    return {name: {"positions": list(pos), "rates": list(rat), "rom": rom_abc,
                   "K": np.asarray(K, float), "L": np.asarray(L, float)}
            for name, ((pos, rat), rom_abc, L) in zip(TABLE_4_2, rows)}


@claim("ch4.table4.2", chapter=CH, source="§4.2, Table 4.2 and text",
       statement="Under a 35 % drop of all frequencies: SISO collocated and SIMO (0.2, 0.4) designs "
                 "unstable; the optimal SIMO design (3, 0) is the only one that remains stable")
def check_table_4_2(ctx):
    rom, A, B, C_of_S, _ = _problem()
    low = BEAM.frequency_scaled(1 - DROP)
    report, stab = [], {}
    for u0 in ("first", "ones"):
        p, _ = inferred_eigenvalues(u0)
        K, obs, ctrl, F1, U1, Q, d = _design(p, u0)
        G0 = rom.state_space([0.0])
        Ls = place_poles_observer(G0.A, G0.C, obs).L   # SISO: the observer gain is unique
        Ge = BeamModel(low, 5).state_space([0.0])
        siso = np.linalg.eigvals(closed_loop_matrix((Ge.A, Ge.B, Ge.C), (A, B, np.asarray(G0.C)), K, Ls))
        arb = _closed_loop(low, S_ARB, K, gain_from_eigenstructure(F1, U1), C_of_S(S_ARB))
        opt = _closed_loop(low, S_OPT_PRINTED, K, d.L, C_of_S(S_OPT_PRINTED))
        for name, ev in zip(TABLE_4_2, (siso, arb, opt)):
            m = match(TABLE_4_2[name].text, ev, reading=THESIS_READING)
            dabs = max(abs(q.computed - complex(q.printed.value)) for q in m.pairs)
            stab[(u0, name)] = float(ev.real.max())
            report.append(f"u¹ = {'e₁' if u0 == 'first' else '(1,1)'}, {name}: max Re = "
                          f"{ev.real.max():+.4f}, max |Δ| to printed = {dabs:.3f} ({m.n_ok} of "
                          f"{len(m.pairs)} to the printed digits)")
    printed_pattern = [TABLE_4_2[nm].values.real.max() > 0 for nm in TABLE_4_2]
    pattern = {u0: [stab[(u0, nm)] > 0 for nm in TABLE_4_2] for u0 in ("first", "ones")}
    ok = pattern["first"] == printed_pattern
    return Outcome(
        Verdict.VERIFIED if ok and pattern["ones"] == printed_pattern else
        (Verdict.DEVIATION if ok else Verdict.REFUTED),
        "unstable, unstable, stable (max Re +.453, +.451, −.0163)",
        "; ".join(report),
        "SISO: position sensor at x = 0, unique observer gain; SIMO (0.2, 0.4): the step-2 gain "
        "from F¹; optimal: step 5 at (3, 0). With u¹ = e₁ the stability pattern is reproduced and the "
        "SISO and (0.2, 0.4) columns agree to ≤ 0.07 (most poles to the printed digits; the optimal "
        "column to ≤ 0.3, its slow pair −0.047 vs −0.0163); with u¹ = (1,1) the optimal design "
        "keeps a pair at Re ≈ +0.014 (printed −0.0163): the margin is small either way. The verdict "
        "rests on the stability pattern; pole agreement (flexsym.claims.compare, the thesis' "
        "rounded-or-truncated reading, no calibration allowance) is reported only",
        findings=(Finding("§4.2, 'the SIMO design with arbitrary locations'",
                          "a SIMO (position + rate) design",
                          "the step-2 gain with u¹ = e₁ ignores the rate sensor (second column of "
                          "L is 0), hence its poles are nearly the SISO ones",
                          "Table 4.2's first two columns agree with each other to ~0.25; with "
                          "u¹ = e₁ both are reproduced to ≤ 0.07"),),
        details={"max_real": {f"{k[0]}|{k[1]}": v for k, v in stab.items()}})


@claim("ch4.figs4.1-4.2", chapter=CH, source="§4.2, Figs. 4.1–4.2",
       statement="Step responses of y₁ (position) and y₂ (velocity) with the optimal sensor placement")
def check_step_responses(ctx):
    import control

    p, _ = inferred_eigenvalues("first")
    K, obs, ctrl, F1, U1, Q, d = _design(p, "first")
    _, A, B, C_of_S, _ = _problem()
    Ae, Be, Ce = _plant(BEAM, S_OPT_PRINTED)
    M = closed_loop_matrix((Ae, Be, Ce), (A, B, C_of_S(S_OPT_PRINTED)), K, d.L)
    Bcl = np.vstack([Be, B])  # reference enters both plant and observer input: u = −K x̂ + r
    Ccl = np.hstack([Ce, np.zeros((2, len(A)))])
    sys = control.ss(M, Bcl, Ccl, 0)
    t = np.linspace(0, 15, 1501)
    r = control.step_response(sys, t)
    y = np.asarray(r.outputs)[:, 0, :]
    figs = ()
    if ctx.figure_dir is not None:
        from ..plots import step_plot

        paths = []
        for k, name in ((0, "position y₁ = v(3 ft)"), (1, "velocity y₂ = v̇(0)")):
            fig = step_plot(control.ss(M, Bcl, Ccl[k:k + 1], 0), T=15.0, points=len(t),
                            title=f"Fig. 4.{k + 1} (recomputed): step response of {name}, "
                                  "optimal placement")
            paths.append(ctx.save_figure(fig, f"ch4_fig4_{k + 1}_step"))
        figs = tuple(p for p in paths if p)
    return Outcome(Verdict.NOT_CHECKABLE, "plots (no numbers printed)",
                   f"recomputed: y₁(15 s) = {y[0, -1]:.4g}, peak |y₂| = {np.abs(y[1]).max():.4g}; "
                   + ("closed loop stable" if np.linalg.eigvals(M).real.max() < 0 else "UNSTABLE"),
                   "the figures carry no numbers and the reference scaling is not stated",
                   figures=figs)
