"""The numbered items of [Thesis]_ that no computation can decide, and Lemma 3.2.

Every theorem, lemma, definition, example, table and figure of the
dissertation has a registered claim (``tests/test_coverage.py`` checks it
against the text).  Those that are schematics, block diagrams, plots without
data in the OCR'd text, or results proved elsewhere are registered here as
*not checkable*, each with the reason and the claims that check what they
illustrate.
"""
from __future__ import annotations

from . import Outcome, Verdict, claim

__all__: list[str] = []

# (id, chapter, source, statement, reason)
_POINTERS = [
    ("ch2.fig2.1", "CH2", "§2.1.1, Fig. 2.1", "Flexible beam in translational motion",
     "a sketch of the configuration; the model it defines is derived in ch2.hamilton.pde"),
    ("ch2.fig2.2", "CH2", "§2.4.2, Fig. 2.2", "Unity-feedback compensated system (P_n + P_r, C_n)",
     "a block diagram; the bounds it supports are checked in ch2.thm2.3 and ch2.thm2.3.eq2.46"),
    ("ch3.fig3.1", "CH3", "§3.1, Fig. 3.1", "Poles and zeros of a beam with collocated sensor and "
     "actuator interlace on the jω-axis",
     "a schematic; the interlacing is certified for n ≤ 50 in ch3.lemma3.1"),
    ("ch3.figs3.2-3.6", "CH3", "§3.1.1, Figs. 3.2, 3.3, 3.4, 3.5, 3.6",
     "Root loci of a_1(λ), a_2(λ), a_{n+1}(λ) against K and the zero loci for n = 1, 2",
     "sketches for the induction of Theorem 3.1; the loci are computed and plotted in "
     "ch3.thm3.1.part1 and the statements checked in ch3.thm3.1.part2"),
    ("ch3.fig3.11", "CH3", "§3.2.4, Example 3.3, Fig. 3.11",
     "Plant of the flexible beam with a collocated sensor and actuator (12th order)",
     "a pole-zero plot without numbers in the text; the same plant is BeamModel(beam, 5) at "
     "x_j = 0, whose zeros and poles are certified in ch3.ex3.1.x0 and ch3.lemma3.1"),
    ("ch3.figs3.12-3.14", "CH3", "§3.2.4, Example 3.3, Figs. 3.12, 3.13, 3.14",
     "Step response and open-loop Bode plots of the minimax design (τ₁ = 1.6, τ₂ = 0.04)",
     "curves without data in the text; redrawn by notebooks/ch3_minimax.py; the design itself "
     "is checked in ch3.table3.2.tau1.6"),
    ("ch3.fig3.15", "CH3", "§3.2.4, Example 3.4, Fig. 3.15",
     "Transfer function for a noncollocated placement of actuator and sensor",
     "the plant is not identifiable from the text (see ch3.ex3.4.plant)"),
    ("ch3.thm3.2", "CH3", "§3.2.1, Theorem 3.2 and Remarks",
     "Under a)–d), if χ_{±λ0} has a RHP root, a stable χ_λ exists for some |λ| > λ0 and the "
     "controller uniquely minimizes (3.19) with minimum λ²",
     "a theorem of Kwakernaak [24], not proved in the dissertation; its conclusion is checked "
     "on Example 3.3 by an independent H∞ solver in ch3.minimax.mixsyn"),
    ("ch3.figs3.17-3.19", "CH3", "§3.3.1–3.3.2, Figs. 3.16, 3.17, 3.18, 3.19",
     "The class (3.38) pole-zero pattern and the minimum- and non-minimum-phase generalized "
     "lead-lag structures",
     "schematics; the class is recognised automatically in ch3.leadlag.class338_beam and the "
     "structure is Theorem 3.3 (ch3.thm3.3.departure, ch3.thm3.3.iff)"),
    ("ch3.figs3.20-3.28", "CH3", "§3.3.3, Example 3.5, Figs. 3.20, 3.21, 3.22, 3.23, 3.24, 3.25, "
     "3.26, 3.27, 3.28",
     "Root loci, Bode plots and step response of the generalized lead-lag design",
     "curves without data in the text; redrawn in ch3.ex3.5.kstable and ch3.table3.6.nominal "
     "and in notebooks/ch3_leadlag.py"),
    ("ch4.def4.1", "CH4", "§4.1.2, Definition 4.1", "J = ‖F − Q‖_f² over eigenvector matrices F",
     "a definition; it is used by ch4.thm4.1 and ch4.thm4.2"),
]


def _pointer(cid: str, chapter: str, source: str, statement: str, reason: str):
    @claim(cid, chapter=chapter, source=source, statement=statement)
    def check(ctx):
        return Outcome(Verdict.NOT_CHECKABLE, "(no data)", "(nothing to compute)", reason)

    check.__name__ = check.__qualname__ = "pointer_" + cid.replace(".", "_").replace("-", "_")
    return check


for _row in _POINTERS:  # module attributes, so each claim's "check" name resolves
    _fn = _pointer(*_row)
    globals()[_fn.__name__] = _fn


@claim("ch3.lemma3.2", chapter="CH3", source="§3.2.3, Lemma 3.2",
       statement="The Sylvester matrix S(Φ, Ψ) of (3.33) is nonsingular if and only if Φ and Ψ "
                 "are coprime")
def check_lemma_3_2(ctx):
    import random

    import sympy as sp

    from ..polynomials import sylvester_exact

    s = sp.Symbol("s")
    rng = random.Random(20261213)
    agree, total, common = 0, 0, 0
    for _ in range(150):
        rp = [rng.randint(-4, 4) for _ in range(rng.randint(2, 4))]
        rq = [rng.randint(-4, 4) for _ in range(rng.randint(1, len(rp) - 1))]
        Phi = sp.Poly(sp.prod([s - r for r in rp]), s).all_coeffs()
        Psi = sp.Poly(sp.prod([s - r for r in rq]), s).all_coeffs()
        coprime = sp.degree(sp.gcd(sp.Poly(Phi, s).as_expr(), sp.Poly(Psi, s).as_expr()), s) == 0
        common += not coprime
        agree += (sylvester_exact(Phi, Psi).det() != 0) == coprime
        total += 1
    return Outcome(
        Verdict.VERIFIED if agree == total and 0 < common < total else Verdict.REFUTED,
        "det S ≠ 0 ⟺ gcd(Φ, Ψ) = 1",
        f"{agree}/{total} seeded random integer-root pairs agree ({common} share a root), "
        "exact determinants", "the resultant of Φ, Ψ is det S; a Hypothesis property with "
        "near-common roots (condition numbers) is in tests/test_polynomials.py")
