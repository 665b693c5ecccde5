"""Chapter II of [Thesis]_: the beam model (2.1)–(2.25).

Each function decides one statement; see :mod:`flexsym.claims` for the
registry.  The §2.3–2.4 spillover theorems are registered by their own module.
"""
from __future__ import annotations

import dataclasses

import mpmath
import numpy as np

from ..latex import tex
from ..model import BeamModel, derive_model_matrices
from ..modes import (
    Phi,
    derive_kL_asymptotic,
    derive_modes,
    kL,
    kL_arb,
    kL_asymptotic,
    kL_offset,
    mode_shape_mp,
)
from ..thesis import beam_3ft
from ..thesis import printed as text
from ..thesis.printed import K_VALUES, P4_EXAMPLE_3_3
from . import Finding, Outcome, Verdict, claim
from .compare import agrees, verdict

__all__ = ["check_against_printed", "hamilton_findings"]

CH = "CH2"


# --------------------------------------------------------------------------
# §2.1.1: the derived equations of motion against the printed (2.4), (2.9)–(2.14)
# --------------------------------------------------------------------------


def _bc_unknowns(s) -> list:
    """w_xx(t, L), w_xxx(t, L) in the symbols of the derivation."""
    import sympy as sp

    return [sp.Subs(s.w.diff(s.x, n), s.x, s.L) for n in (2, 3)]


def _with_24_at_L(expr, unknowns):
    """Impose w_xx(t, L) = w_xxx(t, L) = 0 of (2.4)."""
    return expr.xreplace({u: 0 for u in unknowns})


def _bc_determinants(derived: list, printed: list, unknowns: list) -> tuple:
    """Determinants of the homogeneous linear systems in (w_xx(L), w_xxx(L))."""
    import sympy as sp

    dums = [sp.Dummy() for _ in unknowns]
    rep = dict(zip(unknowns, dums))
    dets = []
    for exprs in (derived, printed):
        A, b = sp.linear_eq_to_matrix([sp.expand(e.xreplace(rep)) for e in exprs], dums)
        if any(bi != 0 for bi in b) or A.has(*dums):
            raise ValueError("boundary conditions are not linear homogeneous")
        dets.append(sp.factor(A.det()))
    return dets[0], dets[1]


# the last few (derivation, printed, comparisons): check_against_printed and hamilton_findings
# compare the same derivation with the same printed equations (each a few seconds of simplify)
_COMPARED: list[tuple[object, dict, dict]] = []


def _comparisons(d, printed: dict) -> dict:
    """Proportionality factors derived/printed (None: not proportional by ±1).

    Remembered for the last four derivation objects (by identity) and printed
    equations (by equality): the callers compare the same pair repeatedly.
    """
    for dd, pp, res in _COMPARED:
        if dd is d and pp == printed:
            return dict(res)
    res = _compare(d, printed)
    _COMPARED[:] = [(d, dict(printed), res)] + _COMPARED[:3]
    return dict(res)


def _compare(d, printed: dict) -> dict:
    import sympy as sp

    from ..hamilton import sign_factor

    s = d.symbols
    bc = _bc_unknowns(s)
    return {
        "2.10": sign_factor(d.kinetic_variation, printed["2.10"]),
        "2.11": sign_factor(d.potential_variation
                            + sp.Integral(_with_24_at_L(d.potential_boundary_terms, bc),
                                          (s.t, s.t0, s.t1)), printed["2.11"]),
        "2.12": sign_factor(_with_24_at_L(d.action_variation, bc), printed["2.12"]),
        "2.13": sign_factor(d.rigid_body_equation.lhs, printed["2.13"]),
        "2.14": sign_factor(d.field_equation.lhs, printed["2.14"]),
        "bc_L": _bc_determinants(d.boundary_conditions, printed["bc_L"], bc),
    }


def check_against_printed(derivation, printed: dict | None = None) -> dict[str, bool]:
    """Compare the derived equations with the printed ones by zero differences.

    ``"2.10"`` and ``"2.11"`` are identities between variations and must agree
    with factor exactly 1.  ``"2.12"``-``"2.14"`` are ``expr = 0`` statements,
    determined only up to a nonzero factor; they pass if
    ``simplify(derived - c*printed) == 0`` for ``c`` = 1 or -1 (the derivation
    gives c = -1, reported by :func:`hamilton_findings`).  For (2.11)-(2.12) the
    x = L boundary terms are evaluated under (2.4), as the text does.
    ``"bc_L"`` passes if the derived natural conditions and the printed ones are
    both homogeneous linear systems in ``(w_xx(t,L), w_xxx(t,L))`` with nonzero
    determinant (the derived one is ``EI(L)**2``: nonzero since EI > 0).

    Parameters
    ----------
    derivation : flexsym.hamilton.BeamDerivation
    printed : dict, optional
        Comparison targets; default :func:`flexsym.thesis.printed.hamilton_equations`.
    """
    if printed is None:
        printed = text.hamilton_equations(derivation.symbols.uniform)
    comp = _comparisons(derivation, printed)
    ok = {k: comp[k] == 1 for k in ("2.10", "2.11")}           # identities: factor 1
    ok |= {k: comp[k] is not None for k in ("2.12", "2.13", "2.14")}  # "= 0": ±1
    ok["bc_L"] = all(bool(det.is_nonzero) for det in comp["bc_L"])
    return ok


def hamilton_findings(derivation, printed: dict | None = None) -> list[dict]:
    """Discrepancies between the printed §2.1.1 and what the derivation computes.

    Each entry has ``claim``, ``printed``, ``computed`` (SymPy objects) and ``why``.
    """
    import sympy as sp

    from ..hamilton import is_identically_zero

    d = derivation
    if printed is None:
        printed = text.hamilton_equations(d.symbols.uniform)
    s = d.symbols
    derived = {"2.10": d.kinetic_variation, "2.11": d.potential_variation,
               "2.12": d.action_variation, "2.13": d.rigid_body_equation.lhs,
               "2.14": d.field_equation.lhs}
    comp = _comparisons(d, printed)
    out: list[dict] = []
    # (2.9): the literal printed condition does not remove the t-boundary terms.
    g = sp.Function("g")(s.x)
    at_t0, at_t1 = printed["2.9"].lhs, printed["2.9"].rhs
    literal = sp.factor_terms(sp.expand(d.time_boundary_terms.subs({at_t0: g, at_t1: g})))
    if not is_identically_zero(literal):
        out.append(dict(
            claim="(2.9) makes the boundary terms of the t-integration by parts vanish",
            printed=printed["2.9"], computed=literal,
            why="Read literally, δv(t0) = δv(t1) = g(x) leaves this x-integrand; the "
                "terms vanish for δv(t0) = δv(t1) = 0, so (2.9) is an OCR/misprint with "
                "'= 0' dropped. δz(ti) = 0 then follows from δv(ti,0) = δz(ti) + δw(ti,0) "
                "and δw(ti,0) = 0."))
    for key, c in comp.items():
        if key != "bc_L" and (c is None or (c == -1 and key in ("2.10", "2.11"))):
            out.append(dict(claim=f"({key}) as printed", printed=printed[key],
                            computed=derived[key],
                            why=f"derived/printed factor is {c}, not 1 (or ±1 for an "
                                "'= 0' statement): the printed sign or form is wrong"))
    if d.potential_boundary_terms != 0:
        sign = "is right" if comp["2.11"] == 1 else "is NOT right"
        out.append(dict(
            claim="(2.11): δ∫V dt = ∫∫ (EI w_xx)_xx δw dx dt",
            printed=printed["2.11"], computed=d.potential_boundary_terms,
            why=f"The sign of the interior term {sign}, but two integrations by parts "
                "also leave these x = L terms (integrand over t), omitted in (2.11) and "
                "(2.12). They vanish only by w_xx(t,L) = w_xxx(t,L) = 0 of (2.4), which "
                "Hamilton's principle yields as natural boundary conditions (coefficients "
                "of δw_x(t,L), δw(t,L))."))
    flipped = [k for k in ("2.12", "2.13", "2.14") if comp[k] == -1]
    if flipped:
        out.append(dict(
            claim="overall sign of " + ", ".join(f"({k})" for k in flipped),
            printed=[printed[k] for k in flipped], computed=[derived[k] for k in flipped],
            why="The printed left-hand sides are minus the derived δ∫(T - V + W) dt and "
                "coefficients; harmless since each is set to 0 (not an error)."))
    det_d, _ = comp["bc_L"]
    equivalent = ("so it is equivalent to (2.4) only when EI(L) != 0 (assumed: EI > 0)"
                  if det_d.is_nonzero else "which may vanish: NOT equivalent to (2.4)")
    out.append(dict(
        claim="(2.4): w_xx(t,L) = w_xxx(t,L) = 0 at the free end",
        printed=printed["bc_L"], computed=d.boundary_conditions,
        why=f"Natural boundary conditions; as a linear system in (w_xx(L), w_xxx(L)) "
            f"the derived one has determinant {det_d}, {equivalent}. (2.4) lists them "
            f"with the configuration, although only w(t,0) = w_x(t,0) = 0 are geometric."))
    return out


@claim("ch2.hamilton.pde", chapter=CH, source="§2.1.1, eqs. (2.5)–(2.14)",
       statement="Hamilton's principle with T (2.5), V (2.6), δW = f δz (2.8) gives "
                 "(2.13) ∫ρ(z̈ + w_tt)dx = f and (2.14) ρ(z̈ + w_tt) + (EI w_xx)_xx = 0, "
                 "for general ρ(x), EI(x) and for the uniform beam")
def check_hamilton(ctx):
    import sympy as sp

    from ..hamilton import derive_beam_equations

    results, findings = {}, []
    for uniform in (False, True):
        d = derive_beam_equations(uniform=uniform)
        tag = "uniform" if uniform else "general"
        for key, ok in check_against_printed(d).items():
            results[f"{tag}:{key}"] = ok
        findings += [Finding(claim=str(f["claim"]), printed=sp.sstr(f["printed"]),
                             computed=sp.sstr(f["computed"]), why=str(f["why"]),
                             printed_tex=tex(f["printed"]), computed_tex=tex(f["computed"]))
                     for f in hamilton_findings(d)]
        if not uniform:
            general, printed = d, text.hamilton_equations(False)
    failed = [k for k, ok in results.items() if not ok]
    # a finding is recorded once (general case first); the overall sign of (2.12)–(2.14) is a
    # convention (each expression is set to zero), kept as a note, not an erratum
    unique: dict[str, Finding] = {}
    notes = []
    for f in findings:
        if f.claim.startswith("overall sign"):
            notes.append(f.why)
        else:
            unique.setdefault(f.claim, f)
    unique = tuple(unique.values())
    return Outcome(
        verdict(not failed),
        printed="(2.10)–(2.14) as printed",
        computed="; ".join(f"{k}: {'=' if v else '≠'}" for k, v in results.items()),
        reason=("derived by SymPy (variation + integrations by parts in code); zero difference "
                "with every printed equation (up to the overall sign of an expression set to 0)"
                if not failed else f"differs: {', '.join(failed)}"),
        findings=unique, details={"notes": sorted(set(notes))},
        printed_tex=tex([sp.Eq(printed["2.13"], 0), sp.Eq(printed["2.14"], 0)]),
        computed_tex=tex([general.rigid_body_equation, general.field_equation]))


@claim("ch2.hamilton.bc", chapter=CH, source="§2.1.1, eq. (2.4)",
       statement="The free end gives the natural boundary conditions w_xx(t, L) = w_xxx(t, L) = 0")
def check_natural_bc(ctx):
    import sympy as sp

    from ..hamilton import derive_beam_equations

    oks, shown, eqs = [], [], []
    for uniform in (False, True):
        d = derive_beam_equations(uniform=uniform)
        oks.append(check_against_printed(d)["bc_L"])
        shown.append(", ".join(f"{sp.sstr(b)} = 0" for b in d.boundary_conditions))
        eqs.append([sp.Eq(b, 0) for b in d.boundary_conditions])
    return Outcome(
        verdict(all(oks)),
        printed="w_xx(t,L) = w_xxx(t,L) = 0",
        computed=f"general: {shown[0]}; uniform: {shown[1]}",
        reason="coefficients of δw_x(t,L) and δw(t,L) in the boundary terms that the "
               "integrations by parts produce; equivalent to the printed pair since EI(L) > 0 "
               "(determinant −EI(L)²)",
        printed_tex=tex([sp.Eq(u, 0) for u in text.hamilton_equations(False)["bc_L"]]),
        computed_tex=tex(eqs[0]))


def _one_fraction(expr):
    """``expr`` over a common denominator, for display (the value is unchanged)."""
    import sympy as sp

    return sp.factor(sp.together(expr))


def _signed(t: str) -> str:
    return " " + t if t.lstrip().startswith("-") else " + " + t


SYMBOLIC_MODES = "derive_modes and the symbolic a_n"
"""The group of the claims that use :func:`derive_modes` or :func:`derive_model_matrices` (these
ones, the numerator identities of §3.1.1 and ``ch3.sumK_near_zero``): one worker derives them once."""


def _modes_check(key: str) -> bool:
    return bool(derive_modes().checks[key])


@claim("ch2.eq2.18", chapter=CH, source="§2.1.1, eqs. (2.16)–(2.18)",
       statement="The clamped-free eigenproblem φ'''' = k⁴φ with (2.4) has the characteristic "
                 "equation cos kL cosh kL + 1 = 0",
       group=SYMBOLIC_MODES)
def check_characteristic(ctx):
    import sympy as sp

    d = derive_modes()
    printed = text.characteristic()
    ok = (_modes_check("det = 2k^6 × characteristic factor")
          and sp.simplify(d.characteristic - printed) == 0)   # the printed (2.18)
    return Outcome(verdict(ok), "cos k_iL cosh k_iL + 1 = 0",
                   f"det(boundary matrix) = {d.determinant}",
                   "SymPy: 4×4 boundary determinant of the general solution of (2.16)",
                   printed_tex=tex(sp.Eq(printed, 0)),
                   computed_tex=r"\det B = " + tex(sp.factor(d.determinant)))


@claim("ch2.eq2.17", chapter=CH, source="§2.1.1, eq. (2.17)",
       statement="The mode shapes are φ_i = cosh k_ix − cos k_ix − σ_i(sinh k_ix − sin k_ix), "
                 "σ_i = (cosh k_iL + cos k_iL)/(sinh k_iL + sin k_iL)",
       group=SYMBOLIC_MODES)
def check_mode_shape(ctx):
    import sympy as sp

    printed = text.mode_shape()
    ok = (sp.simplify(derive_modes().mode_shape - printed) == 0   # the printed (2.17)
          and _modes_check("fourth BC holds on roots of (2.18)"))
    out = Outcome(verdict(ok), "(2.17)", "null vector of the boundary matrix",
                  "zero difference with (2.17); the 4th condition holds modulo (2.18) "
                  "(Gröbner reduction)",
                  printed_tex=r"\phi = " + tex(printed),
                  computed_tex=r"\phi = " + tex(_one_fraction(derive_modes().mode_shape)))
    if ctx.figure_dir is not None:
        out = _with_mode_figure(ctx, out)
    return out


def _with_mode_figure(ctx, out: Outcome) -> Outcome:
    from ..plots import mode_shapes_plot

    rel = ctx.save_figure(mode_shapes_plot(5), "ch2_mode_shapes")
    return dataclasses.replace(out, figures=out.figures + ((rel,) if rel else ()))


@claim("ch2.orthogonality", chapter=CH, source="§2.1.1, text before (2.16)",
       statement="{φ_i} is a set of orthogonal mode shapes",
       group=SYMBOLIC_MODES)
def check_orthogonality(ctx):
    ok = _modes_check("orthogonality ∫φ_iφ_j = 0 (i≠j)")
    # independent numeric confirmation at 30 digits for i, j <= 4
    worst = mpmath.mpf(0)
    with mpmath.workdps(30):
        for i in range(1, 5):
            for j in range(i + 1, 5):
                val = mpmath.quad(lambda x: mode_shape_mp(i, x, 1, 30) * mode_shape_mp(j, x, 1, 30),
                                  [0, 0.5, 1])
                worst = max(worst, abs(val))
    return Outcome(verdict(ok and worst < 1e-25), "∫φ_iφ_j dx = 0, i ≠ j",
                   f"boundary bracket = 0 symbolically; max |∫φ_iφ_j| (i<j≤4, mpmath.quad, 30 "
                   f"digits) = {mpmath.nstr(worst, 3)}",
                   "(k_i⁴ − k_j⁴)∫φ_iφ_j = [φ_i'''φ_j − φ_i''φ_j' + φ_i'φ_j'' − φ_iφ_j''']_0^L = 0 "
                   "under (2.4)")


@claim("ch2.normalisation", chapter=CH, source="§2.1.1, (2.20)–(2.21) (unit diagonal of M)",
       statement="The mode shapes (2.17) are normalised so that (1/L)∫_0^L φ_i² dx = 1, "
                 "as the unit diagonal of M in (2.20) requires",
       group=SYMBOLIC_MODES)
def check_normalisation(ctx):
    ok = _modes_check("(1/L)∫φ² dx = 1 on roots of (2.18)")
    return Outcome(verdict(ok), "1 (implied by M_ii = 1)", "1 (exact, on the roots of (2.18))",
                   "SymPy integrates φ² and reduces the result modulo cos kL cosh kL = −1")


@claim("ch2.eq2.21.Phi", chapter=CH, source="(2.21) and proof of Theorem 3.1",
       statement="Φ_i = (1/L)∫φ_i dx = 2(cosh k_iL + cos k_iL)/(k_iL(sinh k_iL + sin k_iL)) "
                 "and is positive for all i",
       group=SYMBOLIC_MODES)
def check_Phi(ctx):
    from ..modes import zero_on_roots

    ok = zero_on_roots(derive_modes().Phi - text.Phi_closed_form())   # modulo (2.18)
    # positivity: Φ_i = 2σ_i/(k_iL) with σ_i > 0 since cosh u + cos u > 0, sinh u + sin u > 0 (u>0)
    vals = [Phi(i) for i in range(1, 1001)]
    pos = min(vals) > 0
    return Outcome(verdict(ok and pos), "2(cosh+cos)/(kL(sinh+sin)) > 0",
                   f"zero difference; Φ_1 = {vals[0]:.12f}, min over i ≤ 1000 = {min(vals):.3e}",
                   "closed form proved modulo (2.18); Φ_i = 2σ_i/(k_iL) > 0 because "
                   "cosh u + cos u > 0 and sinh u + sin u > 0 for u > 0",
                   printed_tex=r"\Phi_i = " + tex(text.Phi_closed_form()),
                   computed_tex=r"\Phi_i = \frac{1}{L}\int_0^L \phi\,dx = "
                   + tex(_one_fraction(derive_modes().Phi)))


# literature: Blevins, Formulas for Natural Frequency and Mode Shape (1979), Table 8-1
_PRINTED_K = K_VALUES


@claim("ch2.k_values", chapter=CH, source="§2.1.1, text after (2.18)",
       statement="k_1 = 1.87, k_2 = 4.69, k_3 = 7.85")
def check_k_values(ctx):
    findings, parts, worst = [], [], Verdict.VERIFIED
    for i, printed in _PRINTED_K.items():
        ball = kL_arb(i, 80)
        exact = kL(i, 20)
        rounded = mpmath.nstr(exact, 3)
        if not ball.overlaps(type(ball)(mpmath.nstr(exact, 20))):
            raise RuntimeError("kL and its certified enclosure disagree")
        parts.append(f"k_{i}L = {mpmath.nstr(exact, 12)}")
        if not agrees(printed, float(exact)):
            truncated = agrees(printed, float(exact), reading="rounded or truncated")
            worst = Verdict.DEVIATION if truncated and worst is not Verdict.REFUTED else Verdict.REFUTED
            findings.append(Finding(
                claim=f"k_{i} = {printed}", printed=printed,
                computed=f"{mpmath.nstr(exact, 10)} (rounds to {rounded})",
                why="the printed value is truncated, not rounded, to 3 digits" if truncated else
                    "the printed value is neither the rounded nor the truncated root"))
    findings.append(Finding(
        claim="k_1 = 1.87, k_2 = 4.69, k_3 = 7.85", printed="k_i",
        computed="k_i L", why="the numbers are the dimensionless roots k_iL of (2.18) "
                             "(k_i itself has units 1/length); they equal k_i only for L = 1"))
    return Outcome(worst, ", ".join(f"k_{i} = {v}" for i, v in _PRINTED_K.items()),
                   "; ".join(parts),
                   "certified roots of (2.18) (arb balls, 80 bits); k_2, k_3 agree to the printed "
                   "digits, k_1 = 1.8751… rounds to 1.88" if worst != Verdict.VERIFIED else
                   "certified roots of (2.18) agree to the printed digits"
                   " (½ unit of the last printed digit, flexsym.claims.compare)",
                   findings=tuple(findings))


@claim("ch2.k_asymptotic", chapter=CH, source="§2.1.1, text after (2.18)",
       statement="k_i ~ (2i − 1)π/2 when i is large")
def check_k_asymptotic(ctx):
    import sympy as sp

    series, q, s = derive_kL_asymptotic(4)
    leading = sp.Poly(series, q).coeff_monomial(q)  # = 2s
    with mpmath.workdps(40):
        rows, ok = _asymptotic_rows(leading, s)
    ratio_last = rows[-1][2]
    ok &= abs(ratio_last - 1) < 1e-30
    return Outcome(
        verdict(bool(ok)),
        "(2i−1)π/2",
        "relative gap |k_iL − (2i−1)π/2|/k_iL: " + ", ".join(
            f"i={i}: {mpmath.nstr(rel, 3)}" for i, rel, _ in rows) +
        f"; gap / (2(−1)^(i+1) e^(−(2i−1)π/2)) at i = 10000: {mpmath.nstr(ratio_last, 30)}",
        "SymPy derives k_iL = (2i−1)π/2 + " + sp.sstr(series) + ", q = e^(−(2i−1)π/2), "
        "s = (−1)^(i+1): the gap decays exponentially (1.6e−1 relative at i = 1, 3.9e−3 at i = 2)",
        printed_tex=r"k_i \sim (2i - 1)\pi/2",
        computed_tex=r"k_iL = \frac{(2i-1)\pi}{2}" + _signed(tex(series)) +
        r" + O(q^5),\quad q = e^{-(2i-1)\pi/2},\; s = (-1)^{i+1}")


def _asymptotic_rows(leading, s):
    """(i, relative gap, gap / leading term) and whether the series error is O(q^5)."""
    rows, ok = [], True
    for i in (1, 2, 3, 5, 10, 20, 50, 100, 1000, 10000):
        eps = kL_offset(i, 30)  # k_iL − (2i−1)π/2 at full relative precision
        x0 = (2 * i - 1) * mpmath.pi / 2
        sgn = 1 if i % 2 else -1
        lead = int(leading.subs(s, sgn)) * mpmath.exp(-x0)
        rows.append((i, abs(eps) / (x0 + eps), eps / lead))
        if i >= 3:  # the 4th-order series leaves O(q^5) = O(e^(−5 x0))
            ok &= abs(kL_asymptotic(i, 4) - (x0 + eps)) <= 10 * 2**5 * mpmath.exp(-5 * x0) + \
                mpmath.mpf(10) ** (-25) * x0
    ok &= all(a[1] > b[1] for a, b in zip(rows, rows[1:]))
    return rows, ok


@claim("ch2.eq2.20", chapter=CH, source="§2.1.1, eqs. (2.19)–(2.21)",
       statement="With uniform ρ, EI and ω_i = k_i²(EI/ρ)^{1/2}, the model is Mθ̈ + Kθ = Ff with "
                 "M = [[1, Φᵀ], [Φ, I]], K = diag(0, ω_i²), F = (1, 0, …)ᵀ",
       group=SYMBOLIC_MODES)
def check_model_matrices(ctx):
    import sympy as sp

    def same(n):
        d, p = derive_model_matrices(n), text.model_matrices(n)
        return all(sp.simplify(d[k] - q) == sp.zeros(*q.shape) for k, q in zip("MKF", p))

    ok = all(same(n) for n in (1, 2, 3, 4))
    d2, p2 = derive_model_matrices(2), text.model_matrices(2)
    return Outcome(
        verdict(ok), "(2.20)–(2.21)", "Hessians of T and V for n = 1…4 modes, divided by ρL",
        "derived from (2.5), (2.6), (2.8) with w = Σφ_iq_i; zero difference for n = 1…4",
        findings=(Finding(
            claim="(2.20) Mθ̈ + Kθ = F f(t)", printed="M θ̈ + K θ = F f",
            computed="ρL (M θ̈ + K θ) = F f",
            why="the printed matrices are the equations divided by the beam mass ρL; the "
                "factor is visible only later, in ρL b_n(s) = a_n(s) of (3.8)"),),
        printed_tex=_matrices_tex(p2), computed_tex=_matrices_tex((d2["M"], d2["K"], d2["F"])) +
        r"\quad (n = 2)")


def _matrices_tex(mats) -> str:
    return r",\; ".join(f"{name} = {tex(m)}" for name, m in zip("MKF", mats))


@claim("ch2.eq2.3.modal", chapter=CH, source="§2.1, eqs. (2.2)–(2.3)",
       statement="A modal matrix Φ with ΦᵀMΦ = I and ΦᵀKΦ = Λ² = diag(ω_i²) exists; the poles "
                 "of the undamped model all lie on the jω-axis")
def check_modal_form(ctx):
    beam = beam_3ft()
    worst_ortho, worst_pd = 0.0, np.inf
    for n in (1, 5, 12, 50):
        m = BeamModel(beam, n)
        Om, V = m.modal_basis()
        worst_ortho = max(worst_ortho, np.abs(V.T @ m.M @ V - np.eye(n + 1)).max(),
                          np.abs(V.T @ m.K @ V - np.diag(Om**2)).max() / Om[-1] ** 2)
        worst_pd = min(worst_pd, np.linalg.eigvalsh(m.M).min())
    detM = 1 - sum(Phi(i) ** 2 for i in range(1, 51))
    return Outcome(
        verdict(worst_ortho < 1e-10 and worst_pd > 0),
        "ΦᵀMΦ = I, ΦᵀKΦ = Λ²",
        f"max deviation {worst_ortho:.1e} (n = 1, 5, 12, 50); min eig M = {worst_pd:.3e}; "
        f"det M = 1 − ΣΦ_i² = {detM:.4e} at n = 50",
        "M is positive definite for every finite n (det M = 1 − ΣΦ_i² > 0, and ΣΦ_i² → 1 by "
        "Parseval), so K v = ω²Mv has real ω² ≥ 0: all poles on the jω-axis; det M → 0 as n → ∞")


@claim("ch2.eq2.25", chapter=CH, source="§2.2, eqs. (2.22)–(2.25)",
       statement="For m point sensors y_i = a_i w(x_i) + b_i ẇ(x_i) the output matrix C̃_k has "
                 "the printed form (2.25)")
def check_output_matrix(ctx):
    m = BeamModel(beam_3ft(), 4)
    C = m.sensor_matrix([0.2, 0.4], [1.0, 2.0], [0.5, 3.0])
    y_rows = C[0::2] + C[1::2]
    ok_shape = C.shape == (4, 8)
    return Outcome(
        Verdict.DEVIATION if ok_shape else Verdict.REFUTED,
        "C̃_k with 2m rows for m sensors",
        f"built (2.25): shape {C.shape} for m = 2, k = 4; the m measurements (2.24) are the sums "
        f"of row pairs (shape {y_rows.shape})",
        "the printed matrix has two rows per sensor (a position row and a rate row), while "
        "(2.22)/(2.24) define one scalar y_i per sensor; both readings are implemented",
        findings=(Finding(
            claim="(2.25)", printed="C̃_k of size 2m × 2k",
            computed="m × 2k for y of (2.24)",
            why="(2.24) gives one output per sensor, y_i = a_i w + b_i ẇ; the printed (2.25) "
                "splits each sensor into separate position and rate rows"),))


@claim("ch2.beam_3ft", chapter=CH, source="Example 3.3 (P_4), used for the beam of Fig. 2.1",
       statement="The 3 ft aluminium beam, collocated, rigid + 1 mode, has "
                 "P_4 = 0.0121 (s² + 6.67)/(s²(s² + 17.24))")
def check_beam_calibration(ctx):
    beam = beam_3ft()
    P = BeamModel(beam, 1).transfer_function(0.0)
    num, den = P.num[0][0], P.den[0][0]
    gain = num[0] / den[0]
    zero_sq = num[-1] / num[0]
    pole_sq = den[2] / den[0]
    ok = agrees(P4_EXAMPLE_3_3.text[2], pole_sq)
    return Outcome(
        verdict(ok), "gain 0.0121, zero 6.67, pole 17.24",
        f"gain {gain:.4f}, zero {zero_sq:.4f} (both calibrated), pole {pole_sq:.4f} (predicted)",
        "the beam data are not printed: ω_1² = 6.67 and ρL = 1/(0.0121(1 − Φ_1²)) are fitted; "
        "the pole ω_1²/(1 − Φ_1²) is then a prediction and agrees to the 4 printed digits")
