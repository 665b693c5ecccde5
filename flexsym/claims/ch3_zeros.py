"""§3.1 of [Thesis]_: the loci of the plant zeros, (3.1)–(3.15), Lemma 3.1, Theorem 3.1, Example 3.1.

All zero sets are certified (:mod:`flexsym.zeros`); event positions are
certified brackets of relative width 2e-12 (:mod:`flexsym.loci`).  The exact
transfer function of the beam PDE is :mod:`flexsym.exact`.

What the exact PDE means for the dissertation
---------------------------------------------
Numbers for the 3 ft beam (:func:`flexsym.thesis.beam_3ft`), lengths
in ft, λ = s² in s⁻².

* **NMP onset of the n-mode models.**  For n = 1 … 20 the first
  non-minimum-phase zero appears exactly where Σ_i Φ_iφ_i(x) = 1 (part 3 of
  Theorem 3.1), the zero arriving from infinity along the positive real λ axis.
  The condition is sharp, not only sufficient: while every K_i = Φ_iφ_i(x) ≥ 0
  and ΣK < 1 the zeros are the eigenvalues of −(diag ω_i² + v vᵀ),
  v_i² = K_iω_i²/(1 − ΣK), hence real negative; and every φ_i (i ≤ n) is
  positive below the onset for n ≤ 20 (checked on a grid; the onset is also
  confirmed by the roots on both sides).  Onsets x_n (bracket 1e-9 ft):
  n = 1: 2.20723, 2: 1.25878, 3: 0.84664, 4: 0.63754, 5: 0.51098,
  8: 0.32001, 10: 0.25612, 12: 0.21349, 16: 0.16016, 20: 0.12814; k_n x_n ≈ 2.6
  (2.41 at n = 5, 2.62 at n = 20), so x_n ≈ 0.85 L/n → 0.  The thesis'
  observation "the larger n, the smaller the x for which NMP zeros appear" is
  **confirmed** for n ≤ 20, and the n = 5 numbers agree with Example 3.1
  (minimum phase at 0.3 ft, one real NMP zero at 0.55 ft).
* **The thesis' explanation is only the small-x Taylor view.**  "Σ K_i ~
  Σ k_i² Φ_i x² increases with n" holds for k_n x ≪ 1, but the onset is at
  k_n x ≈ 2.6.  Σ_i Φ_iφ_i(x) is the clamped–free modal series of the constant
  function 1 (Φ_i = (1/L)∫φ_i), which converges to 1 for every x > 0 and
  overshoots near the clamp, where 1 violates φ(0) = 0: a Gibbs-type
  overshoot, max_x Σ K = 1.2086 (n = 10), 1.2074 (n = 20), 1.2071 (n = 40),
  at k_n x ≈ 3.7–3.9.  The onset
  is the first crossing of 1 by that overshoot, which moves to the clamp like
  1/k_n.  For fixed x the sign of 1 − Σ K oscillates with n.
* **The PDE.**  The exact transfer function is non-minimum-phase for *every*
  x_j > 0 — its NMP onset is x = 0⁺, the limit of x_n — so the trend is a
  property of the beam, not a truncation artefact.  But the PDE's first NMP
  zero lies at s ≈ 2 (EI/ρ)^{1/2} (3π/(4x))²: λ⁺ = 6.6516e5 (s = 815.6 s⁻¹) at
  x = 0.3 ft and λ⁺ = 5.8879e4 (s = 242.65 s⁻¹) at x = 0.55 ft, beyond the
  fifth mode (ω_5 = 146.8 s⁻¹).  At the n-mode onset x_n the PDE zero sits at
  λ⁺(x_n) ≈ 2.6–3.7 ω_n² (n = 5 … 20), just outside the model's band, while
  the n-mode zero is at infinity.
* **The n-mode NMP zeros converge to the PDE's, they do not run off.**  At
  x = 0.55 ft the real positive n-mode zero is 96 488 (n = 5), 62 357
  (n = 12), 58 661 (n = 20) against the PDE's 58 879.37 (relative error 0.64,
  0.059, 0.0037, not monotone in between); at x = 0.3 ft it exists from n = 9
  on (1.47e6, relative error 1.2) and is within 2 % of 6.6516e5 for n = 19,
  20.  Only at fixed n and x ↓ x_n does it run off to infinity.  The finite-n
  statement is therefore best read as "at x ≈ x_n the beam's own NMP zero
  enters the bandwidth of the n-mode model": the beam has NMP zeros for every
  non-collocated sensor, at frequencies growing like 1/x².
* **Other zeros.**  The imaginary-axis zeros converge with n (relative error
  ≤ 1.5e-5 for the first five at x = 0.3 ft with n = 20, not always
  monotonically in n — see :func:`flexsym.loci.convergence_table`); the tip zeros converge
  slowly (the third is 1 % off at n = 20), and the complex n-mode zeros at the
  tip (Fig. 3.10 of [Thesis]_) and the complex pair at 0.55 ft for n ≥ 16 have
  no PDE counterpart: no complex PDE zero exists with |βL| < 150 for x on a
  0.01 ft grid of [0, 3].
"""
from __future__ import annotations

import functools

import mpmath
import numpy as np

from ..loci import interlacing_range, nmp_onset, sum_one_positions, track_loci
from ..model import sensor_gains
from ..modes import Phi, derive_modes
from ..thesis import beam_3ft
from ..thesis import printed
from ..thesis.printed import K1_BOUND
from ..zeros import gain_sum, poles, zeros
from . import Finding, Outcome, Verdict, claim
from .ch2 import SYMBOLIC_MODES
from .compare import interval, number, verdict

__all__ = ["prove_printed_identities", "prove_wrong_identities", "numerator_findings"]

CH = "CH3"
BEAM = beam_3ft()
N_MAX = 50



@functools.lru_cache(maxsize=None)
def _loci5():
    return track_loci(BEAM, 5)


@functools.lru_cache(maxsize=None)
def _onsets():
    """First NMP position and interlacing range for n = 1..N_MAX (certified brackets)."""
    rows = []
    for n in range(1, N_MAX + 1):
        ev = nmp_onset(BEAM, n, grid=1201)
        rows.append((n, ev.xf if ev else float("nan"), ev.detail if ev else "none on [0, L]"))
    return rows


# --------------------------------------------------------------------------
# §3.1.1: the derived numerator a_n against the printed (3.8)–(3.15) and Lemma 3.1
# --------------------------------------------------------------------------

PRINTED_IDENTITIES: dict[str, str] = {
    "numerator_3_8": "P·det(λM+K) = C adj(λM+K) F equals the printed a_n(λ) (3.8)/(3.14), and "
                     "det(λM+K) = λ d_n with d_n the printed form read for φ_i = Φ_i",
    "recursion_3_13": "derived a_{n+1} = (λ+ω_{n+1}²)·(derived a_n) − K_{n+1} λ Π_{i≤n}(λ+ω_i²) "
                      "(3.13)",
    "reversed_3_15": "λ^n Ψ(1/λ) = a_n(λ), i.e. a_n(α) = α^{-n} Ψ(α) with α = 1/λ (3.15)",
}
"""Keys of :func:`prove_printed_identities` and what each one states."""


@functools.lru_cache(maxsize=None)
def _prove_printed(n: int) -> tuple[tuple[str, bool], ...]:
    from ..numerator import derive_transfer_function, zero_difference

    d = derive_transfer_function(n)
    s, lam, a = d.symbols, d.symbols.lam, d.numerator
    nxt = derive_transfer_function(n + 1)
    Psi = printed.reversed_form(n)[1]
    res = {
        "numerator_3_8": (zero_difference(a, printed.an(n))
                          and zero_difference(d.det, lam * printed.dn(n))),
        "recursion_3_13": nxt.numerator_equals(printed.recursion(n, a)),
        "reversed_3_15": zero_difference(lam**n * Psi.subs(s.alpha, 1 / lam), a),
    }
    return tuple(res.items())


def prove_printed_identities(n: int) -> dict[str, bool]:
    """The printed (3.8)/(3.14), (3.13) and (3.15) against the derived a_n, as zero differences.

    The derivation is :func:`flexsym.numerator.derive_transfer_function`; the
    printed forms are :func:`flexsym.thesis.printed.an`, ``dn``, ``recursion`` and
    ``reversed_form``.  See :data:`PRINTED_IDENTITIES`.  A new dict (cached results).
    """
    from .. import _validate

    return dict(_prove_printed(_validate.mode_number(n, "n")))


@functools.lru_cache(maxsize=None)
def _prove_wrong(n: int) -> tuple[tuple[str, bool], ...]:
    from ..numerator import derive_transfer_function, zero_difference

    d = derive_transfer_function(n)
    s, lam, a = d.symbols, d.symbols.lam, d.numerator
    K = s.K
    nxt = derive_transfer_function(n + 1)
    res = {}
    res["leading_coefficient_1_plus_sum_K"] = zero_difference(d.numerator_coeff(n), 1 + sum(K))
    res["numerator_plus_sign"] = zero_difference(
        a, printed.an(n).subs({k: -k for k in s.phi}, simultaneous=True))
    res["reversed_exponent_1_minus_n"] = zero_difference(
        printed.reversed_form(n, exponent=1 - n)[0].subs(s.alpha, 1 / lam), a)
    res["reversed_exponent_plus_n"] = zero_difference(
        printed.reversed_form(n, exponent=n)[0].subs(s.alpha, 1 / lam), a)
    res["reversed_plus_sign"] = zero_difference(
        printed.reversed_form(n, sign=+1)[0].subs(s.alpha, 1 / lam), a)
    res["recursion_gain_K_n"] = nxt.numerator_equals(printed.recursion(n, a, gain_index=n))
    res["collocated_sum_numerator"] = _monic_equal(
        d.numerator_at({p: 0 for p in s.phi}), sum(lam + w**2 for w in s.omega), lam)
    return tuple(res.items())


def _monic_equal(p, q, x) -> bool:
    """True iff p and q are proportional polynomials in x (compare monic forms)."""
    import sympy as sp

    from ..numerator import zero_difference

    P, Q = sp.Poly(p, x), sp.Poly(q, x)
    return P.degree() == Q.degree() and zero_difference(
        P.as_expr() * Q.LC(), Q.as_expr() * P.LC())


def prove_wrong_identities(n: int) -> dict[str, bool]:
    """The zero-difference test of the printed identities applied to wrong statements.

    Every value must be False (for n = 1 the collocated Σ and Π coincide, so
    ``collocated_sum_numerator`` is True there); a True elsewhere would mean the
    zero-difference test cannot tell right from wrong.  The variants:

    * ``leading_coefficient_1_plus_sum_K`` — leading coefficient 1 + ΣK_i;
    * ``numerator_plus_sign`` — (3.8) with + Σ;
    * ``reversed_exponent_1_minus_n``, ``reversed_exponent_plus_n``,
      ``reversed_plus_sign`` — (3.15) with α^{1−n}, α^{n} or + Σ in Ψ;
    * ``recursion_gain_K_n`` — (3.13) with the gain K_n = Φ_nφ_n of the caption
      of Fig. 3.6 instead of K_{n+1};
    * ``collocated_sum_numerator`` — Lemma 3.1 as printed: the collocated
      numerator proportional to Σ(λ + ω_i²).
    """
    from .. import _validate

    return dict(_prove_wrong(_validate.mode_number(n, "n")))


@functools.lru_cache(maxsize=None)
def _numerator_findings() -> tuple[tuple[tuple[str, str], ...], ...]:
    import sympy as sp

    from ..modes import mode_shape_mp
    from ..numerator import derive_transfer_function, prove_numerator_identities, zero_difference

    ns = (2, 3, 4)
    out = []

    # Lemma 3.1: Σ for Π
    sum_refuted = all(not prove_wrong_identities(n)["collocated_sum_numerator"] for n in ns)
    prod_ok = all(prove_numerator_identities(n)["collocated_lemma_3_1"]
                  and prove_numerator_identities(n)["dn_at_minus_omega_sq"] for n in ns)
    degs = []
    lead_ok = True
    for n in ns:
        d = derive_transfer_function(n)
        dn = sp.Poly(d.dn, d.symbols.lam)
        degs.append(dn.degree())
        lead_ok &= zero_difference(dn.LC(), 1 - sum(P**2 for P in d.symbols.Phi))
    if sum_refuted and prod_ok and lead_ok and degs == list(ns):
        out.append({
            "claim": "Lemma 3.1 (form of the collocated transfer function)",
            "printed": "P = k Σ(s² + ω_i²) / (s² Σ(s² + p_i²))",
            "computed": "P = k Π(s² + ω_i²) / (s² Π(s² + p_i²)) with k = 1/(1 − ΣΦ_i²) "
                        "(times 1/(ρL) for the physical plant) and −p_i² the n roots of "
                        "d_n(λ) = (1 − ΣΦ_i²) Π(λ + p_i²)",
            "why": "at x_j = 0 every φ_i(0) = 0 and the derived numerator C adj(λM+K)F is the "
                   "product Π(λ + ω_i²), of degree n in λ (checked n = 2, 3, 4); it is not "
                   "proportional to Σ(λ + ω_i²) = nλ + Σω_i², which has degree 1 and hence a "
                   "single pair of zeros. Likewise d_n has degree n. The Σ are OCR/typesetting "
                   "errors for Π; with Π the stated interlacing holds, since "
                   "d_n(−ω_i²) = ω_i²Φ_i²Π_{j≠i}(ω_j² − ω_i²) alternates in sign",
        })

    # Fig. 3.6 caption: K_n for K_{n+1}
    if all(prove_printed_identities(n)["recursion_3_13"]
           and not prove_wrong_identities(n)["recursion_gain_K_n"] for n in (1,) + ns):
        out.append({
            "claim": "caption of Fig. 3.6 (gain of the root locus of a_{n+1})",
            "printed": "Root loci of a_{n+1}(λ), function of K_n = Φ_{n+1}φ_{n+1}",
            "computed": "the gain in (3.13) is K_{n+1} = Φ_{n+1}φ_{n+1}",
            "why": "the derived a_{n+1} equals (λ + ω_{n+1}²)a_n − K_{n+1}λΠ_{i≤n}(λ + ω_i²) "
                   "exactly, and differs from the same expression with K_n = Φ_nφ_n "
                   "(checked n = 1…4); the caption's subscript should be n + 1",
        })

    # degree of b_n(s)
    ok = True
    for n in ns:
        d = derive_transfer_function(n)
        a_s = d.numerator.subs(d.symbols.lam, d.symbols.s**2)
        ok &= sp.Poly(a_s, d.symbols.s).degree() == 2 * n
        ok &= sp.Poly(d.numerator, d.symbols.lam).degree() == n
    if ok:
        out.append({
            "claim": "proof of Theorem 3.1, part 1: degree of the numerator b_n(s)",
            "printed": "the numerator b_n(s) of (3.7) is a polynomial of degree n",
            "computed": "a_n = ρL b_n has degree 2n in s (degree n in λ = s²) whenever its "
                        "leading coefficient 1 − ΣK_i is nonzero",
            "why": "the derived numerator is Π(s² + ω_i²) − s²Σ K_iΠ_{j≠i}(s² + ω_j²) "
                   "(checked n = 2, 3, 4); the statement holds for λ = s², which is "
                   "introduced only later in the proof",
        })

    # 0 <= K_1 <= 1.54
    with mpmath.workdps(30):
        bound = mpmath.mpf(K1_BOUND)
        Ph1 = Phi(1, 25)
        tip = mode_shape_mp(1, 1, 1, 25)
        K1_tip = Ph1 * tip
        if K1_tip > bound:
            x154 = mpmath.findroot(lambda t: Ph1 * mode_shape_mp(1, t, 1, 25) - bound,
                                   (mpmath.mpf("0.9"), mpmath.mpf(1)), solver="anderson")
            out.append({
                "claim": "proof of Theorem 3.1, part 2: range of K_1 = Φ_1φ_1(x)",
                "printed": f"0 ≤ K_1 ≤ {K1_BOUND} for 0 ≤ x ≤ L",
                "computed": f"K_1(L) = Φ_1φ_1(L) = {mpmath.nstr(Ph1, 8)} × "
                            f"{mpmath.nstr(tip, 8)} = {mpmath.nstr(K1_tip, 6)}; "
                            f"K_1 > {K1_BOUND} for x/L > {mpmath.nstr(x154, 5)}",
                "why": "with the normalisation (1/L)∫φ_1² dx = 1 the tip value is φ_1(L) = 2, "
                       f"so K_1(L) = 2Φ_1 = 1.566 > {K1_BOUND}: the printed upper bound is "
                       "exceeded near the tip. The bound is not used by the argument, which only "
                       "needs K_1 > 0 near x = 0",
            })

    # "zero at infinity"
    ok = True
    for n in ns:
        d = derive_transfer_function(n)
        s_, lam = d.symbols, d.symbols.lam
        a_poly = sp.Poly(d.numerator, lam)
        sub = {s_.phi[-1]: (1 - sum(s_.K[:-1])) / s_.Phi[-1]}   # enforce ΣK_i = 1
        a1 = sp.Poly(sp.cancel(d.numerator.subs(sub)), lam)
        den_deg = sp.Poly(d.det, lam).degree()
        ok &= den_deg - a_poly.degree() == 1 and den_deg - a1.degree() == 2
    if ok:
        out.append({
            "claim": "Theorem 3.1, part 3 and (3.15): meaning of 'a zero at infinity'",
            "printed": "if Σ Φ_iφ_i = 1, the plant P has a zero at infinity",
            "computed": "P = a_n(s²)/(s² d_n(s²)) always has relative degree 2 in s; when ΣK_i = 1 "
                        "the degree of a_n in λ drops from n to n − 1 and the relative degree "
                        "becomes 4",
            "why": "a precision, not an error: 'zero at infinity' here means that one root of "
                   "a_n(λ) (a pair ±sqrt(λ) of finite zeros of P) has escaped to infinity, i.e. "
                   "Ψ(0) = 1 − ΣK_i = 0 in (3.15); P has zeros at infinity for every x_j "
                   "(checked n = 2, 3, 4)",
        })
    return tuple(tuple(f.items()) for f in out)


def numerator_findings() -> list[dict]:
    """Misprints and imprecisions of §3.1.1 of [Thesis]_ found by the derivation.

    Each entry has keys ``claim``, ``printed``, ``computed`` and ``why``; every
    entry is recomputed (an entry appears only if the computation supports it).
    Checked and found correct as printed (:func:`prove_printed_identities`):
    (3.8)/(3.14), (3.9), (3.10), (3.13) and (3.15) — exponent −n and minus sign —
    and the leading coefficient 1 − ΣK_i and the constant term Πω_i² of a_n.
    """
    return [dict(f) for f in _numerator_findings()]


_NUM_IDS = {
    "ch3.eq3.8": ("§3.1.1, eq. (3.8)", "The numerator of (3.7) is ρL b_n = a_n(λ) = Π(λ + ω_i²) − λ Σ "
                  "Φ_iφ_i(x_j) Π_{j≠i}(λ + ω_j²), λ = s²", ("numerator_3_8", "denominator_lambda_dn")),
    "ch3.eq3.13": ("§3.1.1, eq. (3.13) (and (3.9), (3.10))", "a_{n+1}(λ) = (λ + ω_{n+1}²) a_n(λ) − "
                   "K_{n+1} λ Π_{i≤n}(λ + ω_i²)", ("recursion_3_13",)),
    "ch3.eq3.15": ("§3.1.1, eq. (3.15)", "With α = 1/λ, a_n = α^{-n} Ψ(α), Ψ(α) = Π(1 + αω_i²) − "
                   "Σ K_i Π_{j≠i}(1 + αω_j²)", ("reversed_3_15",)),
    "ch3.an_coefficients": ("§3.1.1, proof of Theorem 3.1 part 3", "The leading coefficient of "
                            "a_n(λ) is 1 − Σ K_i and the constant term is Π ω_i²",
                            ("leading_coefficient", "constant_term")),
}


def _numerator_claim(cid: str):
    source, statement, keys = _NUM_IDS[cid]

    @claim(cid, chapter=CH, source=source, statement=statement, group=SYMBOLIC_MODES)
    def check(ctx):
        from ..numerator import derive_transfer_function

        results, wrong_ok = _numerator_results()
        bad = [f"{k} (n={n})" for n, res in results.items() for k in keys if not res[k]]
        d = derive_transfer_function(3)
        mine = [f for f in numerator_findings()
                if any(tag in f["claim"] for tag in _FINDING_TAGS[cid])]
        return Outcome(
            verdict(not bad and wrong_ok), statement,
            f"derived from C(λM + K)⁻¹F by exact Cramer solves for symbolic ω_i, Φ_i, φ_i; zero "
            f"difference for n = 1…8 ({', '.join(keys)}); e.g. n = 3 numerator has "
            f"{len(sp_terms(d))} terms" + (f"; FAILED: {bad}" if bad else ""),
            "SymPy: P·det(λM + K) = C adj(λM + K) F expanded and compared with the printed form; "
            "wrong variants (1 + ΣK_i, K_n for K_{n+1}, α^{1−n}, …) are rejected",
            findings=tuple(Finding(claim=str(f["claim"]), printed=str(f["printed"]),
                                   computed=str(f["computed"]), why=str(f["why"])) for f in mine),
            printed_tex=_PRINTED_TEX[cid], computed_tex=_derived_tex(cid))

    check.__name__ = check.__qualname__ = "check_" + cid.replace(".", "_")
    return check


# the printed forms, typed from the text (they are what is printed); phi_i stands for φ_i(x_j)
_PRINTED_TEX = {
    "ch3.eq3.8": r"a_n(\lambda) = \prod_{i=1}^{n}(\lambda + \omega_i^2) - \lambda \sum_{i=1}^{n}"
                 r"\Phi_i \phi_i(x_j) \prod_{j \neq i}(\lambda + \omega_j^2)",
    "ch3.eq3.13": r"a_{n+1}(\lambda) = (\lambda + \omega_{n+1}^2)\, a_n(\lambda) - K_{n+1}\lambda"
                  r"\prod_{i=1}^{n}(\lambda + \omega_i^2)",
    "ch3.eq3.15": r"a_n = \alpha^{-n}\Psi(\alpha),\quad \Psi(\alpha) = \prod_{i}(1 + \alpha\omega_i^2)"
                  r" - \sum_i K_i \prod_{j \neq i}(1 + \alpha\omega_j^2)",
    "ch3.an_coefficients": r"[\lambda^n]\, a_n = 1 - \sum_i K_i,\quad [\lambda^0]\, a_n = "
                           r"\prod_i \omega_i^2",
}


def _derived_tex(cid: str) -> str:
    """The derived numerator (from C adj(λM + K) F, n = 2 or 3) in the form the claim concerns."""
    import sympy as sp

    from ..latex import tex
    from ..numerator import derive_transfer_function, numerator_symbols

    s2, s3 = numerator_symbols(2), numerator_symbols(3)
    a2, a3 = derive_transfer_function(2).numerator, derive_transfer_function(3).numerator
    note = r"\quad (\phi_i = \phi_i(x_j),\; K_i = \Phi_i\phi_i)"
    if cid == "ch3.eq3.8":
        return r"a_2(\lambda) = " + tex(sp.collect(sp.expand(a2), s2.lam, sp.factor)) + note
    if cid == "ch3.eq3.13":
        a2_in_3 = a2.subs(dict(zip(s2.omega + s2.Phi + s2.phi, s3.omega[:2] + s3.Phi[:2] +
                                   s3.phi[:2])), simultaneous=True)
        rest = sp.factor(sp.expand(a3 - (s3.lam + s3.omega[2] ** 2) * a2_in_3))
        return r"a_3(\lambda) - (\lambda + \omega_3^2)\, a_2(\lambda) = " + tex(rest) + note
    if cid == "ch3.eq3.15":
        al = s2.alpha
        psi = sp.expand(al ** 2 * a2.subs(s2.lam, 1 / al))
        return r"\alpha^2 a_2(1/\alpha) = " + tex(sp.collect(psi, al, sp.factor)) + note
    lead = sp.factor(sp.Poly(a3, s3.lam).LC())
    const = sp.Poly(a3, s3.lam).TC()
    return (r"[\lambda^3]\, a_3 = " + tex(lead) + r",\quad [\lambda^0]\, a_3 = " + tex(const)
            + note)


@functools.lru_cache(maxsize=None)
def _numerator_results():
    """The identities of flexsym.numerator and the printed ones for n = 1…8; every wrong variant fails?"""
    from ..numerator import prove_numerator_identities

    results = {n: prove_numerator_identities(n) | prove_printed_identities(n) for n in range(1, 9)}
    wrong_ok = all(not any(prove_wrong_identities(n).values()) for n in range(2, 9))
    return results, wrong_ok


def sp_terms(d) -> list:
    import sympy as sp

    return list(sp.Add.make_args(sp.expand(d.numerator)))


_FINDING_TAGS = {"ch3.eq3.8": ("degree",), "ch3.eq3.13": ("Fig. 3.6",), "ch3.eq3.15": ("infinity",),
                 "ch3.an_coefficients": ()}
for _cid in _NUM_IDS:  # module attributes, so each claim's "check" name resolves
    _fn = _numerator_claim(_cid)
    globals()[_fn.__name__] = _fn


@claim("ch3.lemma3.1", chapter=CH, source="§3.1.1, Lemma 3.1",
       statement="With the sensor collocated (x_j = 0), P = k Π(s²+ω_i²)/(s² Π(s²+p_i²)) with "
                 "0 < ω_i < p_i < ω_{i+1} (interlacing), for all i")
def check_lemma_3_1(ctx):
    import flint

    worst_gap = np.inf
    for n in range(1, N_MAX + 1):
        zs, ps = zeros(BEAM, n, 0.0), poles(BEAM, n)
        if any(z.kind != "imaginary-axis" for z in zs.zeros + ps.zeros):
            return Outcome(Verdict.REFUTED, "interlacing", f"non-imaginary zero/pole at n = {n}",
                           "certified kinds")
        z = sorted((-b.lam.real for b in zs.zeros), key=lambda a: float(a.mid()))
        p = sorted((-b.lam.real for b in ps.zeros), key=lambda a: float(a.mid()))
        for i in range(n):
            if not (z[i] < p[i]) or (i + 1 < n and not (p[i] < z[i + 1])):
                return Outcome(Verdict.REFUTED, "ω_i < p_i < ω_{i+1}",
                               f"violated at n = {n}, i = {i + 1}", "certified enclosures")
            worst_gap = min(worst_gap, float(((p[i] - z[i]) / z[i]).lower()))
        # zeros at x = 0 are exactly the clamped-free ω_i² (a_n = Π(λ + ω_i²))
        w2 = BEAM.omegas(n) ** 2
        if not all(b.overlaps(flint.arb(float(w))) or abs(float(b.mid()) / w - 1) < 1e-13
                   for b, w in zip(z, w2)):
            return Outcome(Verdict.REFUTED, "zeros at ±jω_i", f"n = {n}: zeros differ from ω_i",
                           "certified enclosures")
    fig = _pole_zero_figure(ctx, 5, 0.0, "ch3_fig3_7_collocated", "Fig. 3.7: x_j = 0 (collocated)")
    return Outcome(
        Verdict.VERIFIED, "ω_{i+1} > p_i > ω_i",
        f"certified for every n = 1…{N_MAX}: zeros = ±jω_i (clamped-free), poles interlace; "
        f"smallest relative gap (p_i² − ω_i²)/ω_i² = {worst_gap:.3g}",
        "a_n(λ) = Π(λ + ω_i²) at x_j = 0 since φ_i(0) = 0; poles from d_n(λ), all enclosures disjoint",
        findings=(Finding(
            claim="Lemma 3.1", printed="P = k Σ(s² + ω_i²) / (s² Σ(s² + p_i²))",
            computed="P = k Π(s² + ω_i²) / (s² Π(s² + p_i²))",
            why="the numerator at x_j = 0 is the product Π(λ + ω_i²) (derived); a sum of "
                "quadratics would have a single pair of zeros — the Σ are OCR errors for Π"),),
        figures=fig)


def _pole_zero_figure(ctx, n, x, name, title):
    if ctx.figure_dir is None:
        return ()
    from ..plots import pole_zero_plot

    rel = ctx.save_figure(pole_zero_plot(zeros(BEAM, n, x), poles(BEAM, n), title=title), name)
    return (rel,) if rel else ()


@claim("ch3.thm3.1.part1", chapter=CH, source="§3.1.1, Theorem 3.1 part 1 and its proof",
       statement="The zero loci is a continuous function of x_j", group="loci n = 5")
def check_continuity(ctx):
    L = _loci5()
    a = 1.0 / L.lam  # branches in α = 1/λ (3.15)
    step = np.abs(np.diff(a, axis=0)) / (np.maximum(np.abs(a[1:]), np.abs(a[:-1]))
                                        + 0.1 / BEAM.omega(5) ** 2)
    crossings = sum_one_positions(BEAM, 5)
    figs = ()
    if ctx.figure_dir is not None:
        from ..plots import loci_plot

        figs = tuple(p for p in (ctx.save_figure(loci_plot(L, "s"), "ch3_loci_s_n5"),
                                 ctx.save_figure(loci_plot(L, "lambda"), "ch3_loci_lambda_n5")) if p)
    return Outcome(
        Verdict.VERIFIED, "continuous in x_j",
        f"n = 5 tracked over {len(L.x)} adaptively refined certified samples; largest relative "
        f"step of a branch in α = 1/λ: {step.max():.3f}; {len(crossings)} passages through ∞ "
        f"(Σ K_i = 1) at x = " + ", ".join(e.x for e in crossings),
        "continuous on the extended plane: at Σ K_i = 1 the degree of a_n drops and a zero passes "
        "through ∞, so 'roots are continuous in the coefficients' needs the reversed form (3.15), "
        "whose roots α = 1/λ are continuous everywhere",
        findings=(Finding(
            claim="proof of Theorem 3.1 part 1",
            printed="the roots of a polynomial are continuous functions of the coefficients",
            computed="true only while the leading coefficient 1 − ΣK_i ≠ 0",
            why=f"for n = 5, Σ K_i = 1 at x = {', '.join(e.x for e in crossings)} ft, where a zero "
                "leaves through ∞ (part 3 itself); continuity holds for Ψ(α), α = 1/λ"),),
        figures=figs)


@claim("ch3.thm3.1.part2", chapter=CH, source="§3.1.1, Theorem 3.1 part 2, (3.11)–(3.12)",
       statement="The initial portion of each branch lies on the imaginary axis, starting at jω_i "
                 "and extending upward (proved for x in some (0, δ))")
def check_part2_range(ctx):
    from scipy.optimize import brentq

    from ..modes import mode_shape

    rows, ok = [], True
    for n in (1, 2, 3, 5, 10, 20, 30, 50):
        xd = interlacing_range(BEAM, n, grid=1201)
        x1 = sum_one_positions(BEAM, n, grid=2001)
        x1 = x1[0].xf if x1 else float("nan")
        # the proof's x_d: all φ_i > 0 on (0, x_d), i.e. the first node of φ_n
        g = np.linspace(1e-4 * BEAM.length, BEAM.length, 6001)  # φ_n ≈ (k_n x)² > 0 below
        v = mode_shape(n, g, BEAM.length)
        k = np.nonzero(np.sign(v[:-1]) != np.sign(v[1:]))[0]
        node = brentq(lambda t: mode_shape(n, t, BEAM.length), g[k[0]], g[k[0] + 1]) if len(k) \
            else BEAM.length
        rows.append((n, xd, x1, node))
        ok &= xd > 0 and abs(xd - x1) <= 1e-9 * x1 and xd < node
    table = "; ".join(f"n={n}: holds on (0, {xd:.10g}) ft, Σ K_i = 1 at {x1:.10g}, first node of "
                      f"φ_n at {node:.6g}" for n, xd, x1, node in rows)
    return Outcome(
        Verdict.VERIFIED if ok else Verdict.DEVIATION, "holds for x in (0, δ), δ unspecified",
        table,
        "certified: (3.12) holds exactly up to the first x where Σ K_i = 1 (the top zero leaves "
        "through ∞), which comes before the first node of φ_n (the proof's x_d, where all K_i > 0): "
        "on (x₁, x_d) all K_i are positive but (3.12) fails, so the δ of the proof is x₁(n)",
        details={"rows": rows})


@claim("ch3.thm3.1.part3", chapter=CH, source="§3.1.1, Theorem 3.1 part 3, (3.14)–(3.15)",
       statement="If Σ Φ_iφ_i = 1 the plant has a zero at infinity; if Σ Φ_iφ_i > 1 at least one "
                 "zero is non-minimum-phase")
def check_part3(ctx):
    checked, violations = 0, []
    for n in (1, 2, 3, 5, 8, 13, 20, 35, 50):
        for x in np.linspace(0, BEAM.length, 31):
            s = gain_sum(BEAM, n, float(x), exact=True)
            if s > 1:
                zs = zeros(BEAM, n, float(x))
                checked += 1
                if not any(z.kind == "real (NMP pair)" for z in zs.zeros):
                    violations.append((n, float(x)))
        for ev in sum_one_positions(BEAM, n, grid=1001)[:2]:
            zs_lo = zeros(BEAM, n, ev.xf * (1 - 1e-6))
            zs_hi = zeros(BEAM, n, ev.xf * (1 + 1e-6))
            big = max(abs(zs_lo.lam).max(), abs(zs_hi.lam).max())
            if not ev.certified or big < 1e3 * BEAM.omegas(n)[-1] ** 2:
                violations.append((n, ev.xf))
    return Outcome(
        verdict(not violations), "ΣK = 1 ⇒ zero at ∞; ΣK > 1 ⇒ NMP zero",
        f"{checked} certified zero sets with Σ K_i > 1 (n ≤ 50): each has a real positive λ-zero "
        f"(s = ±√λ); at every located Σ K_i = 1 the largest zero exceeds 10³ ω_n² at x(1 ± 1e-6)",
        "leading coefficient 1 − ΣK_i < 0 and constant term Πω_i² > 0 ⇒ a real positive root "
        "(intermediate value theorem) — stronger than 'at least one NMP zero'. The converse is "
        f"false: n = 5, x = 1.3 ft has Σ K_i = {gain_sum(BEAM, 5, 1.3):.3f} < 1 and "
        f"{zeros(BEAM, 5, 1.3).n_nmp} right-half-plane zeros"
        + (f"; violations: {violations}" if violations else ""))


@claim("ch3.K1_bound", chapter=CH, source="§3.1.1, proof of Theorem 3.1 part 2, after (3.9)",
       statement="0 ≤ K_1 ≤ 1.54 for 0 ≤ x ≤ L")
def check_K1_bound(ctx):
    xs = np.linspace(0, BEAM.length, 3001)
    K1 = Phi(1) * _phi1(xs)
    kmax_ball = sensor_gains(BEAM, 1, BEAM.length, 128)[0]  # φ_1 is increasing: max at the tip
    kmax = float(kmax_ball.mid())
    mono = bool((np.diff(K1) >= 0).all())
    lower_ok = K1.min() >= 0
    from scipy.optimize import brentq

    bound = number(K1_BOUND)
    x_viol = brentq(lambda x: Phi(1) * float(_phi1(x)) - bound.value, 0.5 * BEAM.length,
                    BEAM.length, xtol=1e-14)
    # refuted only if K_1 exceeds every value the printed 1.54 can stand for (rounding)
    return Outcome(
        Verdict.REFUTED if kmax > interval(bound)[1] else Verdict.VERIFIED,
        "0 ≤ K_1 ≤ 1.54",
        f"K_1(x) = Φ_1φ_1(x) increases monotonically ({mono}) from 0 to K_1(L) = 2Φ_1 = "
        f"{mpmath.nstr(2 * Phi(1, 20), 12)} (certified ball {kmax_ball.str(12)}); min ≥ 0: {lower_ok}",
        f"φ_1(L) = 2 and Φ_1 = 0.78299…, so the maximum is 1.566 > 1.54: the printed upper bound "
        f"is violated for x > {x_viol:.6f} ft = {x_viol / BEAM.length:.4f} L (the lower bound holds)",
        findings=(Finding(claim="0 ≤ K_1 ≤ 1.54", printed="1.54",
                          computed=mpmath.nstr(2 * Phi(1, 20), 6) + " = 2Φ_1",
                          why="K_1(L) = Φ_1 φ_1(L) with φ_1(L) = 2; probably a misprint of 1.57"),))


def _phi1(xs):
    from ..modes import mode_shape

    return mode_shape(1, xs, BEAM.length)


@claim("ch3.sumK_attainable", chapter=CH, source="§3.1.1, text after Theorem 3.1",
       statement="We have verified numerically that Σ K_i > 1 is attainable in 0 ≤ x ≤ L, say for "
                 "n ≤ 50")
def check_sumK_attainable(ctx):
    xs = np.linspace(0, BEAM.length, 3001)
    rows, ok = [], True
    for n in range(1, N_MAX + 1):
        s = gain_sum(BEAM, n, xs)
        k = int(np.argmax(s))
        ball = gain_sum(BEAM, n, float(xs[k]), exact=True)
        rows.append((n, float(xs[k]), float(ball.mid())))
        ok &= bool(ball > 1)
    figs = ()
    if ctx.figure_dir is not None:
        from ..plots import gain_sum_plot

        rel = ctx.save_figure(gain_sum_plot(BEAM), "ch3_sumK")
        figs = (rel,) if rel else ()
    return Outcome(
        verdict(ok), "Σ K_i > 1 for some x, n ≤ 50",
        "max_x Σ K_i (certified > 1 at the argmax): " + ", ".join(
            f"n={n}: {v:.4f} at x={x:.3f}" for n, x, v in rows[:5] + rows[9::10]),
        f"certified for every n = 1…{N_MAX}", figures=figs)


@claim("ch3.nmp_trend", chapter=CH, source="§3.1.1, text after Theorem 3.1",
       statement="The larger the number n of elastic modes, the smaller the value of x for which "
                 "non-minimum-phase zeros appear", group="NMP onsets n = 1…50")
def check_nmp_trend(ctx):
    rows = _onsets()
    xs = np.array([r[1] for r in rows])
    decreasing = bool((np.diff(xs) < 0).all())
    mech = {r[2].split(" by ")[1].split(";")[0] for r in rows}
    nx = xs * np.arange(1, N_MAX + 1) / BEAM.length
    return Outcome(
        verdict(decreasing), "x_NMP(n) decreasing in n",
        "first NMP position x_NMP(n) [ft] (certified brackets, rel. width 1e-12): " + ", ".join(
            f"n={n}: {x:.10g}" for n, x, _ in rows) + f"; mechanism(s): {sorted(mech)}; "
        f"n·x_NMP/L → {nx[-1]:.5f}",
        f"strictly decreasing for n = 1…{N_MAX}; asymptotically x_NMP ≈ {nx[-1]:.4f} L/n "
        "(the zero through ∞ at Σ K_i = 1 comes first); see ch3.exact.* for what this means for "
        "the beam itself", details={"table": rows})


@claim("ch3.sumK_near_zero", chapter=CH, source="§3.1.1, text after Theorem 3.1",
       statement="Near x = 0, Σ K_i ~ Σ k_i²Φ_i x², which increases with n", group=SYMBOLIC_MODES)
def check_sumK_expansion(ctx):
    import sympy as sp

    d = derive_modes()
    x, k = sp.symbols("x k", positive=True)
    ser = sp.series(d.mode_shape, x, 0, 4).removeO()
    c2 = sp.simplify(ser.coeff(x, 2))
    c3 = sp.simplify(ser.coeff(x, 3))
    ok = sp.simplify(c2 - k**2) == 0
    # the coefficients k_i²Φ_i = 2σ_i k_iL/L² are positive, so the partial sums increase
    coef = [float(_kL(i)) ** 2 * Phi(i) for i in range(1, 51)]  # k_i²Φ_i L²
    ok &= min(coef) > 0
    xs = 1e-4 * BEAM.length
    rel = abs(gain_sum(BEAM, 10, xs) / (sum(coef[:10]) * (xs / BEAM.length) ** 2) - 1)
    return Outcome(
        verdict(bool(ok) and rel < 1e-2), "Σ K_i ~ Σ k_i²Φ_i x²",
        f"SymPy: φ_i(x) = k_i²x² + ({sp.sstr(c3)})x³ + O(x⁴); k_i²Φ_i L² = 2σ_i k_iL > 0 "
        f"(first: {coef[0]:.4f}, 50th: {coef[-1]:.1f}); at x = 1e-4 L, n = 10, relative "
        f"deviation of Σ K_i from the quadratic term: {rel:.2e}",
        "the quadratic coefficient grows like i, so Σ_{i≤n} k_i²Φ_i ~ n²: the onset x scales as 1/n")


def _kL(i):
    from ..modes import kL

    return kL(i, 20)


def _kinds_text(zs) -> str:
    k = zs.kinds()
    return (f"{k['imaginary-axis']} on the jω-axis, {k['real (NMP pair)']} real NMP pairs, "
            f"{k['complex (quadruple)']} complex (in conjugate pairs); {zs.n_nmp} RHP zeros")


@claim("ch3.ex3.1.x0.3", chapter=CH, source="Example 3.1, Fig. 3.8",
       statement="n = 5, x_j = 0.3 ft: the last zero is still on the imaginary axis but has moved "
                 "across the highest pole", group="loci n = 5")
def check_ex31_03(ctx):
    zs, ps = zeros(BEAM, 5, 0.3), poles(BEAM, 5)
    top = max(zs.zeros, key=lambda z: abs(z.mid))
    p5 = max(ps.zeros, key=lambda z: abs(z.mid))
    crossed = bool(top.kind == "imaginary-axis" and (top.lam.real < p5.lam.real))
    others = all(z.kind == "imaginary-axis" for z in zs.zeros)
    cross = [e for e in _loci5().events if e.kind == "pole crossing" and "z5 crosses pole p5" in e.detail]
    figs = _pole_zero_figure(ctx, 5, 0.3, "ch3_fig3_8_x0.3", "Fig. 3.8: x_j = 0.3 ft")
    return Outcome(
        verdict(crossed and others), "z5 on jω-axis, above p5",
        f"|z5| = {np.sqrt(-top.mid.real):.4f} > |p5| = {np.sqrt(-p5.mid.real):.4f}; "
        f"{_kinds_text(zs)}; z5 crossed p5 at x = {cross[0].x if cross else '?'} ft",
        "certified zero and pole enclosures", figures=figs)


@claim("ch3.ex3.1.x0.55", chapter=CH, source="Example 3.1, Fig. 3.9",
       statement="n = 5, x_j = 0.55 ft: one non-minimum-phase zero appears on the real axis")
def check_ex31_055(ctx):
    zs = zeros(BEAM, 5, 0.55)
    k = zs.kinds()
    ok = k["real (NMP pair)"] == 1 and k["complex (quadruple)"] == 0 and zs.n_nmp == 1
    figs = _pole_zero_figure(ctx, 5, 0.55, "ch3_fig3_9_x0.55", "Fig. 3.9: x_j = 0.55 ft")
    first = nmp_onset(BEAM, 5)
    return Outcome(verdict(ok), "one real NMP zero",
                   f"{_kinds_text(zs)}; the NMP zero appeared at x = {first.x} ft ({first.detail})",
                   "certified", figures=figs)


@claim("ch3.ex3.1.x3", chapter=CH, source="Example 3.1, Fig. 3.10",
       statement="n = 5, sensor at the tip (x_j = 3 ft): all zeros have left the imaginary axis, and "
                 "five of them are non-minimum-phase")
def check_ex31_tip(ctx):
    zs = zeros(BEAM, 5, 3.0)
    ok = zs.kinds()["imaginary-axis"] == 0 and zs.n_nmp == 5
    figs = _pole_zero_figure(ctx, 5, 3.0, "ch3_fig3_10_tip", "Fig. 3.10: x_j = 3 ft (tip)")
    return Outcome(verdict(ok), "0 on jω-axis, 5 NMP", _kinds_text(zs),
                   "certified; the 10 s-plane zeros: 3 real pairs ±√λ and one complex quadruple — "
                   "five in the right half plane", figures=figs)


@claim("ch3.ex3.1.x0", chapter=CH, source="Example 3.1, Fig. 3.7",
       statement="n = 5, collocated sensor: the zeros interlace with the poles on the jω-axis")
def check_ex31_0(ctx):
    zs, ps = zeros(BEAM, 5, 0.0), poles(BEAM, 5)
    z = np.sort(np.sqrt(-zs.lam.real))
    p = np.sort(np.sqrt(-ps.lam.real))
    ok = all(zz.kind == "imaginary-axis" for zz in zs.zeros) and (z < p).all() and (p[:-1] < z[1:]).all()
    return Outcome(verdict(bool(ok)), "interlacing (Fig. 3.1)",
                   "zeros " + ", ".join(f"{v:.4g}" for v in z) + "; poles " +
                   ", ".join(f"{v:.4g}" for v in p) + " (rad/s)", "certified")


# ---------------------------------------------------------------------------
# beyond the dissertation: the exact (PDE) transfer function
# ---------------------------------------------------------------------------


@claim("ch3.exact.poles", chapter=CH, source="§3.1.1, text before Theorem 3.1; PDE (2.13)–(2.14)",
       statement="The poles of the system remain invariant with respect to x_j (and, for the PDE "
                 "itself, are those of a sliding-free beam: tan βL + tanh βL = 0)")
def check_exact_poles(ctx):
    from ..exact import derive_exact_transfer_function, exact_poles

    d = derive_exact_transfer_function()
    sym_ok = all(d.checks.values())
    ex = [float(p) for p in exact_poles(BEAM, 5, 20)]
    rows, ok = [], sym_ok
    prev = None
    for n in (5, 10, 20, 50):
        pn = np.sort(poles(BEAM, n).lam.real)[::-1][:5]  # least negative first
        rel = np.abs(pn - ex) / np.abs(ex)
        ok &= bool((pn <= np.array(ex) * (1 - 1e-15)).all())  # upper bounds in |λ|
        if prev is not None:
            ok &= bool((rel <= prev).all())
        prev = rel
        rows.append(f"n={n}: max rel. error {rel.max():.2e}")
    return Outcome(
        verdict(bool(ok)), "invariant poles",
        "PDE: denominator D(βL) = sin βL cosh βL + cos βL sinh βL, independent of x_j (SymPy); "
        "first five exact poles λ = " + ", ".join(f"{v:.8g}" for v in ex) + "; n-mode poles "
        "(certified) are upper bounds in |λ| and converge monotonically: " + "; ".join(rows),
        "the base is fixed in slope but free to translate with no mass: a sliding–free beam "
        "(not free–free); SymPy also proves cos 2u cosh 2u − 1 = −2 D(u) D̃(u)",
        computed_tex=_exact_tex(d))


def _exact_tex(d) -> str:
    from ..latex import tex

    return (r"P(s) = -\frac{N(\beta, x_j)}{2\,EI\,\beta^3 D(\beta L)},\quad \beta^4 = -\rho s^2/EI,"
            r"\quad D = " + tex(d.denominator))


@claim("ch3.exact.convergence", chapter=CH, source="extension of §3.1 (Figs. 3.7–3.10)",
       statement="The n-mode zeros converge to the zeros of the PDE transfer function as n grows")
def check_exact_convergence(ctx):
    from ..loci import convergence_table
    from ..plots import convergence_plot

    ns = [5, 10, 20, 40]
    parts, ok, figs = [], True, []
    for x, count in ((0.3, 5), (0.55, 6), (3.0, 4)):
        T = convergence_table(BEAM, x, ns, count)
        errs = np.array([T.rel_error[n] for n in ns])  # (len(ns), count)
        ok &= bool((errs[-1] <= errs[0]).all() and errs[-1, 0] < 1e-6)
        parts.append(f"x = {x} ft: exact λ = " + ", ".join(mpmath.nstr(z, 8) for z in T.exact)
                     + "; rel. error at n = 5/40: " + ", ".join(
                         f"{a:.1e}/{b:.1e}" for a, b in zip(errs[0], errs[-1])))
        rel = ctx.save_figure(convergence_plot(T), f"ch3_exact_convergence_x{x}")
        if rel:
            figs.append(rel)
    return Outcome(
        verdict(ok), "(not printed: the dissertation studies truncations only)", "; ".join(parts),
        "the exact zeros are roots of N(β, x_j) = cos a + cosh a + cos u cosh b + cosh u cos b + "
        "sin u sinh b − sinh u sin b (a = βx_j, b = β(L − x_j), u = βL), found to 15 digits; "
        "low zeros converge fast, the highest ones of a given n slowly; the n-mode complex zeros at "
        "the tip have no PDE counterpart (all exact tip zeros are real)", figures=tuple(figs))


@claim("ch3.exact.nmp", chapter=CH, source="§3.1.1, text after Theorem 3.1 (what it means for the PDE)",
       statement="'The larger n, the smaller the x at which NMP zeros appear': for the beam itself "
                 "(the PDE) NMP zeros exist for every sensor position x_j > 0",
       group="NMP onsets n = 1…50")
def check_exact_nmp(ctx):
    from ..exact import exact_first_nmp_zero

    rows, ok = [], True
    for x in (0.05, 0.3, 0.55):
        lam_pde = float(exact_first_nmp_zero(BEAM, x))
        ok &= lam_pde > 0
        trail = []
        for n in (10, 20, 40):
            zs = zeros(BEAM, n, x)
            pos = [z.mid.real for z in zs.zeros if z.kind == "real (NMP pair)"]
            near = min(pos, key=lambda v: abs(v - lam_pde)) if pos else None
            trail.append(f"n={n}: {near:.6g}" if near else f"n={n}: none")
        rows.append(f"x = {x} ft: PDE λ⁺ = {lam_pde:.8g} (s = {np.sqrt(lam_pde):.5g}); n-mode " +
                    ", ".join(trail))
    onset = {r[0]: r[1] for r in _onsets()}
    return Outcome(
        verdict(ok), "NMP zeros appear at x_NMP(n) ~ 0.85 L/n",
        "; ".join(rows) + f"; n-mode onset x_NMP(20) = {onset[20]:.6g} ft, x_NMP(50) = "
        f"{onset[50]:.6g} ft",
        "the PDE numerator changes sign on the positive λ-axis for every x_j > 0, so the beam is "
        "non-minimum-phase for any non-collocated sensor; its first NMP zero λ⁺ ≈ 4(EI/ρ)(3π/(4x))⁴ "
        "lies above the bandwidth of a short model, and x_NMP(n) is where it enters the n-mode model: "
        "the trend is real (onset → 0⁺), not a truncation artefact, and the NMP zeros converge")
