"""The numerical statements of the *prose* of [Thesis]_: a ledger and the claims it needed.

Every theorem, lemma, table and figure of the dissertation has a claim
(``tests/test_coverage.py``).  This module audits the running text: the
ledger :data:`PROSE` lists every numerical statement of the body text (not
the front matter, not the reference list, not equation numbers or
cross-references) with the line of the thesis file it stands on, a verbatim
quote, and either the claims that decide it or the reason why it needs no
verdict (a modelling choice, a design parameter, a caption repeating a table,
a statement about structures outside the thesis, …).

The statements that were checkable but had no claim are decided here
(``prose.*``).  A mechanical detector of numerical statements
(:func:`numerical_fragments`, :func:`scan`) flags every line of the prose
that contains a decimal number, a comparison with a number, a percentage, a
length with a unit, an order/degree or a count of modes, equations, …;
``tests/test_prose_coverage.py`` checks that each flagged line has a ledger
entry and that each quote stands verbatim on its line.

References
----------
.. [Thesis] ``shared/seeds/000_42def49a44f32580.txt``.
"""
from __future__ import annotations

import functools
import re
from dataclasses import dataclass

import numpy as np

from ..thesis import THESIS  # the dissertation's text, if beside the project
from . import Finding, Outcome, Verdict, claim

__all__ = [
    "ProseStatement",
    "PROSE",
    "THESIS",
    "ledger",
    "entries_for_line",
    "numerical_fragments",
    "scan",
    "prose_range",
]


# ---------------------------------------------------------------------------
# the detector of numerical statements
# ---------------------------------------------------------------------------
_KEY = (r"(?<![A-Za-z])(?i:tables?|figs?\.|figures?|fig|sections?|subsections?|§|chapters?|lemmas?|"
        r"theorems?|examples?|definitions?|remarks?|e\.g\.|eqs?\.|equations?|steps?|parts?)")
_NUMREF = r"\(?\d+(?:\.\d+)*\)?"
_REF = re.compile(
    _KEY + r"\s*" + _NUMREF + r"(?:\s*(?:-|–|and|,|to)\s*(?:" + _KEY + r"\s*)?" + _NUMREF + r")*"
    r"|\(\d+\.\d+\)"                                       # an equation number, (3.8)
    r"|\\tag\{[^}]*\}"                                     # \tag{2.42}
    r"|</?(?:sub|sup|b|i|em|strong|br)\s*/?>"              # HTML tags of the OCR, A<sub>2</sub>
    r"|\[\d+(?:\s*,\s*\d+)*\]")                            # a citation, [24, 25]
# an index range or index bound: i = 1, …, n; j = 0, 2, 4, …; i ≥ 2
_INDEX = re.compile(r"(?<![\w\\])[ijkl]\s*(?:=|\\geq|\\ge|≥)\s*\d+(?:\s*,\s*\d+)*"
                    r"(?:\s*,\s*(?:\\dots|…|\.\.\.))?")
_NUM = r"(?:\d+(?:\.\d+)?|\.\d+)"
_DETECTORS = (
    re.compile(r"(?<![\w.])\d*\.\d+(?![\w.])"),                                  # 1.87, .025
    re.compile(r"(?:=|<|>|≤|≥|≪|≫|\\leq?|\\geq?|\\ll|\\gg|\\sim|\\approx|\\neq)\s*[-+]?\s*\{?\s*"
               + _NUM + r"(?![\w.])"),                                           # n ≤ 50, = 3
    re.compile(r"(?<![\w.])" + _NUM + r"\s*(?:<|>|≤|≥|\\leq?|\\geq?)(?!\w)"),     # 0 ≤ x
    re.compile(_NUM + r"\s*\\?%"),                                               # 30%
    re.compile(r"(?<![\w.])" + _NUM + r"\s*(?:\\text\{\s*)?(?:ft|foot|feet|in|m|rad/s|Hz)\b"),
    re.compile(r"\b(?:order|degree)\s+\(?\d+\b|\b\d+(?:st|nd|rd|th)[- ]order\b"),  # order 4
    re.compile(r"\b(?:\d+|one|two|three|four|five|six|seven|eight|nine|ten|twelve|sixteen)\s+"
               r"(?:[A-Za-z-]+\s+){0,2}?(?:of them|modes?|equations|unknowns|steps|lemmas|"
               r"configurations|sets|zeros?|poles?)\b"),                          # five of them
)
_DECIMAL = _DETECTORS[0]


def _blank(m: re.Match) -> str:
    return " " * len(m.group())


def numerical_fragments(line: str, previous: str = "") -> list[str]:
    """The numerical fragments of one line of prose (empty if it states no number).

    References to numbered items — equation numbers ``(3.8)``, ``Table 3.1``,
    ``Fig. 3.10``, ``Figs. 3.12 - 3.14``, ``section 3.3``, ``lemmas 3.4 and
    3.5``, citations ``[24]`` — and index ranges (``i = 1, …, n``, ``i ≥ 2``)
    are masked first; ``previous`` (the preceding non-empty line) lets a
    reference broken across lines (``Figures 3.26-`` / ``3.27 gives``) be
    recognised.  Then decimal numbers, comparisons with a number (either side),
    percentages, lengths with a unit, orders/degrees and counts of modes,
    equations, unknowns, steps, … are reported.

    Examples
    --------
    >>> numerical_fragments("In particular, $k_1 = 1.87$, and")
    ['1.87', '= 1.87']
    >>> numerical_fragments("as shown in Table 3.1 and eq. (3.8)")
    []
    """
    ctx = previous[-60:] + " " if previous else ""
    masked = _INDEX.sub(_blank, _REF.sub(_blank, ctx + line))[len(ctx):]
    return [m.group() for rx in _DETECTORS for m in rx.finditer(masked)]


def prose_range(lines: list[str]) -> tuple[int, int]:
    """0-based [start, stop) of the body text: from ``## CHAPTER I`` to ``## REFERENCES``."""
    start = next(i for i, s in enumerate(lines) if s.startswith("## CHAPTER I"))
    stop = next(i for i, s in enumerate(lines) if s.startswith("## REFERENCES"))
    return start, stop


def scan(text: str) -> dict[int, list[str]]:
    """Lines (1-based) of the body text that state a number, with the fragments found.

    Headings are skipped; inside display math (``$$ … $$``), where ``= 0`` and
    the like are the mathematics rather than statements, only decimal numbers
    (printed data such as P_4 = 0.0121(s² + 6.67)/…) are reported.
    """
    lines = text.splitlines()
    start, stop = prose_range(lines)
    out: dict[int, list[str]] = {}
    in_display, previous = False, ""
    for i in range(start, stop):
        line = lines[i]
        if line.lstrip().startswith("#"):
            previous = line
            continue
        display = in_display or line.lstrip().startswith("$$")
        if line.count("$$") % 2:
            in_display = not in_display
        frags = ([m.group() for m in _DECIMAL.finditer(_REF.sub(_blank, line))] if display
                 else numerical_fragments(line, previous))
        if frags:
            out[i + 1] = frags
        if line.strip():
            previous = line
    return out


# ---------------------------------------------------------------------------
# the ledger
# ---------------------------------------------------------------------------
@dataclass(frozen=True)
class ProseStatement:
    """One numerical statement of the prose of [Thesis]_.

    ``line`` is the 1-based line of the thesis file, ``quote`` a verbatim
    substring of it, ``claims`` the registered claims deciding it and
    ``reason`` why it needs no verdict (or a note on what the claims cover).
    """

    line: int
    quote: str
    claims: tuple[str, ...] = ()
    reason: str = ""


_P = ProseStatement
_MODEL_CHOICE = "a modelling choice (number of modes kept), not a claim about the beam"
_PARAM = "a design parameter chosen by the author, not a result"
_PERTURB = "the size of the simulated perturbation (a parameter of the test), not a result"
_CAPTION = "a caption repeating the parameters of the figure/table"
_DEFN = "part of a definition or hypothesis, not a result"
_CASE = "selects a case of the induction in the proof of Theorem 3.1, not a result"

PROSE: tuple[ProseStatement, ...] = (
    # ---------------------------------------------------------------- Chapter II
    _P(94, r"damping factors ( $< 0.1\%$ )", (),
       "a general empirical statement about large space structures; every model of the thesis is "
       "undamped (§2.1.1), so there is no damping factor to compare — not checkable"),
    _P(112, "hundreds of ordinary differential equations", (),
       "the typical size of FEMs of real structures, outside the thesis — not checkable"),
    _P(141, r"At the end  $x = 0$", ("ch2.hamilton.bc",),
       "defines the configuration (the actuator at x = 0); the boundary conditions it gives are "
       "checked"),
    _P(209, r"$k_1 = 1.87$ ,  $k_2 = 4.69$ ,  $k_3 = 7.85$", ("ch2.k_values",)),
    _P(209, r"$k_i \sim (2i - 1)\pi/2$  when  $i$  is large", ("ch2.k_asymptotic",)),
    _P(277, r"$A_k$  is  $(2k \times 2k)$ ,  $B_k$  is  $(2k \times l)$", ("prose.model_orders",)),
    _P(281, r"$C_k$  is  $(m \times 2k)$", ("prose.model_orders",)),
    _P(283, r"a residual system of order  $r = 2k - n$", ("ch2.spillover.eq2.32",), _DEFN),
    _P(347, r"$V(X) = X^t P X > 0$", ("ch2.thm2.1",)),
    _P(391, r"$\dot{V} \leq 0$  if", ("ch2.thm2.2",)),
    _P(426, r"$\|P_n C_n(\omega)\|_2 \ll 1$  (at high frequencies)", ("ch2.thm2.3.eq2.46",)),
    _P(438, r"$\|P_n C_n(\omega)\|_2 \ll 1$  at high frequencies", ("ch2.thm2.3.eq2.46",)),
    # ---------------------------------------------------------------- §3.1
    _P(509, r"collocated with the actuator at  $x_j = 0$", ("ch3.lemma3.1",), _DEFN),
    _P(538, r"If  $\sum_{i=1}^n \Phi_i \phi_i = 1$ , the plant  $P$  has a zero at infinity",
       ("ch3.thm3.1.part3",)),
    _P(538, r"$\sum_{i=1}^n \Phi_i \phi_i > 1$ , at least one zero becomes nonminimum-phase",
       ("ch3.thm3.1.part3",)),
    _P(542, r"is a polynomial of degree  $n$", ("ch3.eq3.8",)),
    _P(550, r"is positive for  $x$  in some interval  $(0, x_d)$", ("ch3.thm3.1.part2",)),
    _P(556, r"is positive for all  $i$", ("ch2.eq2.21.Phi",)),
    _P(556, r"$0 \leq x_d \leq L$", ("ch3.thm3.1.part2",)),
    _P(558, r"near zero is  $k_i^2 x^2$  for all  $i$", ("ch3.sumK_near_zero",)),
    _P(560, r"consider  $n = 1$", ("ch3.eq3.13",), _CASE),
    _P(564, r"$0 \leq K_1 \leq 1.54$  for  $0 \leq x \leq L$", ("ch3.K1_bound",)),
    _P(566, r"the section  $[j\omega_1, \infty]$  of the imaginary axis is part of the zero loci",
       ("prose.n1_section",)),
    _P(576, r"for  $n = 1$", ("ch3.figs3.2-3.6", "prose.n1_section"), _CAPTION),
    _P(578, r"Consider the case  $n = 2$", ("ch3.eq3.13",), _CASE),
    _P(586, r"When  $x = 0$  ( $K_1 = K_2 = 0$ ), the roots of  $a_2(\lambda)$  are at  "
            r"$-\omega_1^2$  and  $-\omega_2^2$", ("ch3.thm3.1.part2", "ch3.eq3.13")),
    _P(600, r"for  $n = 2$", ("ch3.figs3.2-3.6",), _CAPTION),
    _P(612, r"at  $x = 0$  the roots of  $a_{n+1}(\lambda)$  are at  $-\omega_i^2$",
       ("ch3.thm3.1.part2",)),
    _P(625, r"Let  $\alpha = 1/\lambda$", ("ch3.eq3.15",), _DEFN),
    _P(629, r"if  $\sum_{i=1}^n K_i = 1$ , then  $\alpha = 0$  is a root of  $\Psi(\alpha)$",
       ("ch3.eq3.15", "ch3.thm3.1.part3")),
    _P(631, r"the leading coefficient of  $a_n(\lambda)$  is  $1 - \sum_{i=1}^n K_i$",
       ("ch3.an_coefficients",)),
    _P(631, r"if  $\sum_{i=1}^n K_i > 1$ , a sign change occurs", ("ch3.thm3.1.part3",)),
    _P(633, r"is attainable in the interval  $0 \leq x \leq L$ , say for  $n \leq 50$",
       ("ch3.sumK_attainable",)),
    _P(633, r"the smaller the value of  $x$  for which nonminimum-phase zeros appear",
       ("ch3.nmp_trend", "ch3.exact.nmp")),
    _P(635, r"in the neighborhood of  $x = 0$ ,  $\sum_{i=1}^n K_i \sim \sum_{i=1}^n k_i^2 \Phi_i x^2$"
            r"  increases with  $n$", ("ch3.sumK_near_zero",)),
    _P(639, "Consider a 3 ft. long aluminum beam", ("ch2.beam_3ft",),
       "the length is a datum; the beam's calibration from P_4 is checked"),
    _P(639, r"the first five flexibility modes ( $n = 5$ )", (), _MODEL_CHOICE),
    _P(639, r"For  $x_j = 0.3$ ft., the last zero is still on the imaginary axis",
       ("ch3.ex3.1.x0.3",)),
    _P(639, r"When  $x_j = 0.55$ ft. (Fig. 3.9), one nonminimum-phase zero appears on the real axis",
       ("ch3.ex3.1.x0.55",)),
    _P(639, "five of them are nonminimum-phase", ("ch3.ex3.1.x3",)),
    _P(644, r"$x_j = 0$  ft. (collocated)", ("ch3.ex3.1.x0",), _CAPTION),
    _P(649, r"$x_j = 0.3$  ft.", ("ch3.ex3.1.x0.3",), _CAPTION),
    _P(654, r"$x_j = 0.55$  ft.", ("ch3.ex3.1.x0.55",), _CAPTION),
    _P(659, r"$x_j = 3$  ft. (at tip)", ("ch3.ex3.1.x3",), _CAPTION),
    _P(667, "at the boundary, there are two consecutive poles", ("prose.boundary_poles",)),
    # ---------------------------------------------------------------- §3.2
    _P(735, r"$|\lambda| > \lambda_0 \geq 0$", ("ch3.minimax.lambda0",), _DEFN),
    _P(739, r"$|\lambda| > \lambda_0 \geq 0$  such that  $\deg(\chi_\lambda) = x - 1$",
       ("ch3.thm3.2", "prose.minimax_orders")),
    _P(746, r"the optimal reduced-order compensator is of order  $n - 1$", ("prose.minimax_orders",)),
    _P(747, "The nonlinear system (3.4) is well-determined", ("prose.minimax_orders",)),
    _P(751, "has one rigid-body mode", (),
       "the assumption defining the class (3.25); the beam of Fig. 2.1 has one (ch2.eq2.20)"),
    _P(771, r"the nonlinear system (3.23) of degree  $2n$", ("prose.minimax_orders",)),
    _P(775, "the ROM design plant is of order 4", ("prose.model_orders", "prose.minimax_orders")),
    _P(775, "To solve the nonlinear system of order 8", ("prose.minimax_orders",)),
    _P(775, "in seven unknowns", ("prose.minimax_orders",)),
    _P(775, "a system of 16 linear equations", (),
       "the linear least-squares estimate of [24] is not given in the thesis, so its number of "
       "equations cannot be derived; the identity (3.23) itself has deg χ + 1 = 8 even "
       "coefficients at the reduced order (prose.minimax_orders) — not checkable"),
    _P(779, "a unique stabilizing compensator of order (n-1)", ("prose.minimax_orders",)),
    _P(797, r"all stable polynomials of degree  $2n - 1$", ("prose.minimax_orders",)),
    _P(813, r"is a  $(2n-1)$  square matrix", ("prose.minimax_orders", "ch3.lemma3.2")),
    _P(851, r"the closed-loop polynomial  $\chi_{cl}$  is of order 7", ("prose.minimax_orders",)),
    _P(851, "parametrize the set of all stable polynomials of degree 7", ("prose.minimax_orders",)),
    _P(851, "one of the four possible closed-loop configurations", ("prose.chi_cl_configurations",)),
    _P(857, r"Let the plant  $P(s) = 1/s^2$", ("ch3.table3.1.direct", "ch3.table3.1.param"), _DEFN),
    _P(861, "the resulting nonlinear system is of order 4", ("prose.minimax_orders",)),
    _P(861, r"For  $\tau_1 = \tau_2 = 1$", ("ch3.table3.1.direct", "ch3.table3.1.param"), _PARAM),
    _P(865, r"with a length  $L = 3\text{ft}$", ("ch2.beam_3ft",),
       "the length is a datum; the beam's calibration from P_4 is checked"),
    _P(865, "the first 5 elastic modes", ("prose.model_orders",), _MODEL_CHOICE),
    _P(867, r"$$P_4 = \frac{0.0121(s^2 + 6.67)}{s^2(s^2 + 17.24)}.$$", ("ch2.beam_3ft",)),
    _P(869, "an optimal robust compensator of order 3", ("prose.minimax_orders",)),
    _P(869, "two sets of design parameters", ("ch3.table3.2.tau0.5", "ch3.table3.2.tau1.6")),
    _P(871, "the 12th-order plant of Fig. 3.11", ("prose.model_orders", "ch3.fig3.11")),
    _P(873, r"( $\tau_1 = 1.6$ ,  $\tau_2 = 0.04$ )", ("ch3.figs3.12-3.14", "ch3.table3.2.tau1.6"),
       _PARAM),
    _P(875, "with a 30% decrease in the five frequency modes of the evaluation model",
       ("ch3.table3.3.minimax", "ch3.table3.3.statespace"), _PERTURB),
    _P(875, "Note that only the minimax design remains stable",
       ("ch3.table3.3.minimax", "ch3.table3.3.statespace", "ch3.table3.3.statespace.fit")),
    _P(879, "the 12th-order transfer function of Fig. 3.15", ("prose.model_orders", "ch3.ex3.4.plant")),
    _P(879, "the presence of a nonminimum-phase zero", ("ch3.ex3.4.plant",),
       "the plant of Fig. 3.15 is not identifiable from the text (the claim is not checkable)"),
    _P(879, "A 3rd-order minimax controller", ("prose.minimax_orders", "ch3.table3.4")),
    _P(881, r"$$P_4 = \frac{0.16 (s^2 + 88.66)}{s^2 (s^2 + 69.38)} .$$",
       ("ch3.ex3.4.plant", "ch3.table3.4")),
    _P(883, "Table 3.4 shows solutions for two sets of", ("ch3.table3.4",)),
    _P(883, "the 12th-order plant of Fig. 3.15", ("prose.model_orders", "ch3.ex3.4.plant")),
    _P(885, "by lowering the frequency modes by 30%", ("ch3.table3.5",), _PERTURB),
    _P(885, r"minimax compensator ( $\tau_1 = 0.5$ ,  $\tau_2 = 0.07$ )", ("prose.table3.5_tau",)),
    _P(902, r"sensor located at  $x_j = 0.5$  ft.", ("ch3.leadlag.class338_beam",), _CAPTION),
    # tables 3.1–3.5 (bodies and captions)
    _P(904, r"$G(s) = 1/s^2$", ("ch3.table3.1.direct", "ch3.table3.1.param"), _CAPTION),
    _P(906, r"$\tau_1=1$ $\tau_2=1$", ("ch3.table3.1.direct", "ch3.table3.1.param"), _PARAM),
    _P(907, "Direct method	.7 .4 .7 3", ("ch3.table3.1.direct",), "starting point (a parameter)"),
    _P(908, "-.68	-.21	.67	1.02", ("ch3.table3.1.direct",)),
    _P(909, "parametrization approach	.7 .4 .7 3", ("ch3.table3.1.param",),
       "starting point (a parameter)"),
    _P(910, "2.34	2.18	.98	2.34", ("ch3.table3.1.param",)),
    _P(917, r"$x_j = 0$", ("ch3.table3.2.tau0.5", "ch3.table3.2.tau1.6"), _CAPTION),
    _P(920, r"$\tau_1 = 1.6 \quad \tau_2 = .04$", ("ch3.table3.2.tau1.6",), _PARAM),
    _P(920, r"$\tau_1 = 0.5 \quad \tau_2 = 0.1$", ("ch3.table3.2.tau0.5",), _PARAM),
    _P(922, r"$\lambda = .025$ $n_1 = 16.16$", ("ch3.table3.2.tau1.6",)),
    _P(922, r"$\lambda = .025$ $n_1 = 9.84$", ("ch3.table3.2.tau0.5",)),
    _P(926, "under 30% decrease in all frequency modes",
       ("ch3.table3.3.minimax", "ch3.table3.3.statespace"), _PERTURB),
    _P(927, r"( $\tau_1 = 1.6, \tau_2 = 0.04$ )", ("ch3.table3.3.minimax",), _PARAM),
    _P(928, r"$-.61$ $-.6 \pm j 1.75$", ("ch3.table3.3.minimax",)),
    _P(928, r"$-.508$ $-9.66$", ("ch3.table3.3.statespace", "ch3.table3.3.statespace.fit")),
    _P(933, r"$x_j = 0$", ("ch3.figs3.12-3.14",), _CAPTION),
    _P(953, r"$\tau_1 = 1.5 \quad \tau_2 = 0.08$		$\tau_1 = 0.5 \quad \tau_2 = 0.07$",
       ("ch3.table3.4",), _PARAM),
    _P(955, r"$\lambda = .032$ $n_1 = 24.01$", ("ch3.table3.4",)),
    _P(955, r"$\lambda = .117$ $n_1 = 19.5$", ("ch3.table3.4",)),
    _P(960, "under 30% decrease in all frequency modes", ("ch3.table3.5",), _PERTURB),
    _P(961, r"( $\tau_1 = 1.5, \tau_2 = .08$ )", ("ch3.table3.5", "prose.table3.5_tau"), _PARAM),
    _P(962, r"$-.5$ $-1.3 \pm j .5$", ("ch3.table3.5", "prose.table3.5_tau")),
    _P(962, r"$-.44$ $-5.79$", ("ch3.table3.5",)),
    # ---------------------------------------------------------------- §3.3
    _P(964, "for the first 5 elastic modes, of the 3 ft long aluminum flexible beam",
       ("ch3.leadlag.class338_beam",), _MODEL_CHOICE),
    _P(964, r"with a sensor located at  $x_j = 0.5$  ft", ("ch3.leadlag.class338_beam",)),
    _P(975, "for the first 5 elastic modes, of the 3 ft long aluminum flexible beam",
       ("ch3.leadlag.class338_beam",), "an OCR duplicate of line 964"),
    _P(975, r"with a sensor located at  $x_j = 0.5$  ft", ("ch3.leadlag.class338_beam",),
       "an OCR duplicate of line 964"),
    _P(1008, "there are either two consecutive poles or zeros", ("ch3.leadlag.class338_beam",),
       "a consequence of the definition (3.38)"),
    _P(1024, r"where  $K > 0$", ("ch3.def3.1.stable_not_kstable",), _DEFN),
    _P(1024, r"that is  $a(P) = 0$", ("ch3.def3.1.stable_not_kstable",), _DEFN),
    _P(1026, "we give three lemmas", ("ch3.lemma3.3", "ch3.lemma3.4", "ch3.lemma3.5"),
       "true by inspection: Lemmas 3.3 (statement lost in the OCR), 3.4 and 3.5 follow"),
    _P(1032, r"$0 < \theta - \alpha < \frac{\pi}{2}$", ("ch3.lemma3.3",)),
    _P(1068, r"$0 < \alpha - \theta < \frac{\pi}{2}$", ("ch3.lemma3.4",)),
    _P(1100, r"$0 < \alpha - \theta < \frac{\pi}{2}$", ("ch3.lemma3.5",)),
    _P(1196, r"$(\theta_1^e - \alpha_1^e) > 0$", ("ch3.thm3.3.rigid_proof",)),
    _P(1198, "any two symmetric zeros", ("ch3.thm3.3.rigid_proof",)),
    _P(1200, "any two symmetric poles", ("ch3.thm3.3.rigid_proof",)),
    _P(1227, r"the case  $r = 2$  is considered, i.e. two sets of poles and zeros with one reversal",
       ("ch3.figs3.20-3.28", "ch3.leadlag.class338_beam"),
       "the choice of illustration; the beam at x_j = 0.5 ft has r = 2 (one reversal)"),
    _P(1242, r"(s + 0.2)(s - 250 + j 100)",
       ("ch3.ex3.5.placement", "ch3.ex3.5.kstable", "ch3.table3.6.nominal")),
    _P(1244, r"$K_h = 100000$", ("ch3.table3.6.nominal", "ch3.table3.6.perturbed"), _PARAM),
    _P(1248, "a 25% drop in the 5 flexibility modes of the evaluation model",
       ("ch3.table3.6.perturbed", "ch3.ex3.5.robust"), _PERTURB),
    _P(1294, r"( $x_j = 0.5\text{ft}$ )", ("ch3.table3.6.nominal", "ch3.table3.6.perturbed"),
       _CAPTION),
    _P(1298, "25% decrease in frequency modes of evaluation model", ("ch3.table3.6.perturbed",),
       _PERTURB),
    _P(1299, r"-.209 $-.47 \pm j 2.69$", ("ch3.table3.6.nominal",)),
    _P(1299, r"$-.24 \pm j .2$", ("ch3.table3.6.perturbed",)),
    # ---------------------------------------------------------------- Chapter IV
    _P(1305, r"(say  $> 50$ )", (),
       "an order of magnitude motivating MIMO control of complex structures, not a property of a "
       "model in the thesis — not checkable"),
    _P(1345, r"( $K_2(F) = 1$ )", ("prose.orthogonal_kappa", "ch4.eq4.1-4.2")),
    _P(1351, r"a linear subspace of rank  $m$  ( $m < n$ )", ("ch4.thm4.2",),
       "the assumption m < n on the number of sensors; the subspaces range(Ψ_iC^t) are used"),
    _P(1369, r"Suppose  $\|F - Q\|_2 < 1$", ("ch4.thm4.1",)),
    _P(1379, r"which implies  $K_2(Q) = 1$", ("prose.orthogonal_kappa",)),
    _P(1389, r"$\|F\|_2 \leq 1 + \|R\|_2$", ("ch4.thm4.1",)),
    _P(1395, r"$\|Q^T R\|_2 = \|R\|_2 < 1$", ("ch4.thm4.1",)),
    _P(1399, r"is minimum for  $\|R\|_2 = 0$", ("ch4.thm4.1",)),
    _P(1401, r"if  $\|R\|_2 < 1$ , minimizing  $J$  reduces the 2 norm of  $F^{-1}$", ("ch4.thm4.1",)),
    _P(1403, r"$\|R\|_2 < 1$  is a sufficient condition", ("ch4.thm4.1",)),
    _P(1403, r"an example can be given where  $\|R\|_2 > 1$", ("ch4.thm4.1",)),
    _P(1457, "consists of five steps", (),
       "true by inspection: steps 1–5 of §4.1.3 follow on lines 1461–1469"),
    _P(1481, "three-foot long flexible aluminum beam", ("ch2.beam_3ft",),
       "the length is a datum; the beam's calibration from P_4 is checked"),
    _P(1481, "The ROM is of order 4", ("prose.model_orders",)),
    _P(1481, r"$x_1 = 0.2$  ft. for position sensing, and  $x_2 = 0.4$  ft. for velocity sensing",
       ("ch4.example4.2.kappa",), "the arbitrary starting placement of step 1 (a parameter)"),
    _P(1481, r"$K_2(F^1) = 2541.4$", ("ch4.example4.2.kappa",)),
    _P(1481, r"the optimal sensor locations are found to be  $x_1 = 3$  ft. and  $x_2 = 0$  ft",
       ("ch4.example4.2.optimum",)),
    _P(1481, r"$K_2(F^*) = 18.54$", ("ch4.example4.2.kappa",)),
    _P(1483, "The evaluation model is of order 12 (rigid body and 5 flexible modes)",
       ("prose.model_orders",)),
    _P(1483, "lowered by 35%", ("ch4.table4.2",), _PERTURB),
    _P(1483, r"a SIMO design with arbitrary locations  $x_1 = 0.2$  ft. and  $x_2 = 0.4$  ft.",
       ("ch4.table4.2",)),
    _P(1483, r"optimal sensor locations  $x_1 = 3$  ft. and  $x_2 = 0$  ft.", ("ch4.table4.2",)),
    _P(1485, "the only one that remains stable", ("ch4.table4.2",)),
    *(_P(ln, q, ("ch4.table4.1",), why) for ln, q, why in (
        (1494, "- 1.03", ""), (1495, "- 1.35", ""), (1496, "- 2.36", ""), (1497, "- 3.445", ""),
        (1498, "- .976 ± j 1.02", ""),
        (1499, "- .3.07 ± j 3.186", "the OCR prints '- .3.07'; read as −3.07 (the only reading "
                                    "that is a number)"),
        (1500, "- .46 ± j 23.06", ""), (1501, "- .103 ± j 55.32", ""),
        (1502, "- .029 ± j 102.8", ""), (1503, "- .02 ± j 169.35", ""))),
    _P(1519, "under 35% decrease in all frequency modes", ("ch4.table4.2",), _PERTURB),
    _P(1520, r"$x_1 = 0.2\text{ft}, x_2 = 0.4\text{ft}$", ("ch4.table4.2",), _CAPTION),
    _P(1520, r"$x_1^* = 3\text{ft}, x_2^* = 0\text{ft}$", ("ch4.table4.2",), _CAPTION),
    *(_P(ln, q, ("ch4.table4.2",)) for ln, q in (
        (1521, "- .488	- .49	- .802"), (1522, "- 9.946	- 9.71	- 3.27"),
        (1523, "- .327 ± j .539"), (1524, "+ .453 ± j 1.68"), (1525, "- 3.81 ± j 4.31"),
        (1526, "+ .055 ± j 14.82"), (1527, "+ .064 ± j 35.73"), (1528, "+ .023 ± j 66.68"),
        (1529, "+ .014 ± j 109.9"))),
)
"""Every numerical statement of the prose of [Thesis]_, in the order of the text."""


def ledger() -> tuple[ProseStatement, ...]:
    """The entries of :data:`PROSE`."""
    return PROSE


@functools.lru_cache(maxsize=1)
def _by_line() -> dict[int, tuple[ProseStatement, ...]]:
    out: dict[int, list[ProseStatement]] = {}
    for e in PROSE:
        out.setdefault(e.line, []).append(e)
    return {k: tuple(v) for k, v in out.items()}


def entries_for_line(line: int) -> tuple[ProseStatement, ...]:
    """The ledger entries on thesis line ``line`` (1-based); empty if none."""
    return _by_line().get(line, ())


# ---------------------------------------------------------------------------
# the claims the prose needed
# ---------------------------------------------------------------------------
@functools.lru_cache(maxsize=None)
def _beam():
    from ..model import Beam

    return Beam.dissertation_3ft()


def _verdict(ok: bool) -> Verdict:
    return Verdict.VERIFIED if ok else Verdict.REFUTED


def _no_cancellation(n: int, x: float) -> tuple[bool, float]:
    """True if no zero of P at x equals a pole (certified boxes; min relative gap)."""
    from ..zeros import poles, zeros

    zs, ps = zeros(_beam(), n, x), poles(_beam(), n)
    zl, pl = zs.lam, ps.lam
    gap = float(np.min(np.abs(zl[:, None] - pl[None, :]) / np.abs(pl[None, :])))
    radius = max(zs.max_rel_radius, ps.max_rel_radius)
    # λ = 0 (rigid body) is never a zero: the constant term of a_n is Π ω_i² > 0 (ch3.an_coefficients)
    return bool(gap > 1e3 * radius and np.min(np.abs(zl)) > 0), gap


@claim("prose.model_orders", chapter="CH3",
       source="§3.2.2 (line 775), Example 3.3 (line 871), Example 3.4 (lines 879, 883), §4.2 "
              "(lines 1481, 1483), (2.26) (lines 277, 281)",
       statement="The design ROM (rigid body + first flexible mode) is of order 4 and the evaluation "
                 "model (rigid body + 5 flexible modes) is the 12th-order plant; A_k is 2k × 2k, B_k "
                 "is 2k × l, C_k is m × 2k")
def check_model_orders(ctx):
    from ..model import BeamModel

    rows, ok = [], True
    for n, printed in ((1, 4), (5, 12)):
        m = BeamModel(_beam(), n)
        for x in (0.0, 0.5, 1.5, 3.0):
            G = m.state_space([x])
            G2 = m.state_space([x], rates=[0.4])   # §4.2: one position and one rate sensor
            den = m.transfer_function(x).den[0][0]
            minimal, gap = _no_cancellation(n, x)
            k = n + 1  # modal coordinates θ = (z, q_1, …, q_n)
            good = (G.A.shape == (2 * k, 2 * k) and G.B.shape == (2 * k, 1)
                    and G.C.shape == (1, 2 * k) and G2.C.shape == (2, 2 * k)
                    and len(den) - 1 == printed and minimal)
            ok &= good
            rows.append(f"n={n}, x={x:g} ft: A {G.A.shape[0]}×{G.A.shape[1]}, B {G.B.shape[0]}×"
                        f"{G.B.shape[1]}, C {G.C.shape[0]}×{G.C.shape[1]} (two sensors: "
                        f"{G2.C.shape[0]}×{G2.C.shape[1]}), deg den = {len(den) - 1}, "
                        f"no pole-zero cancellation "
                        f"(min rel. zero–pole gap {gap:.2e}): {minimal}")
    return Outcome(
        _verdict(ok), "ROM of order 4; evaluation model of order 12 (Figs. 3.11, 3.15, §4.2)",
        "; ".join(rows),
        "order = 2 × (rigid body + flexible modes) = 2k; the certified zeros differ from the "
        "certified poles at every position tried, so the order is also the McMillan degree (the "
        "realisation is minimal). For Fig. 3.15 only the order is checked: the plant itself is "
        "not identifiable (ch3.ex3.4.plant), but every 5-mode beam of the family is of order 12")


@claim("prose.n1_section", chapter="CH3", source="§3.1.1, proof of Theorem 3.1 part 2 (line 566)",
       statement="For n = 1 the section [jω_1, ∞] of the imaginary axis is part of the zero loci as "
                 "x varies from 0 to L")
def check_n1_section(ctx):
    import flint

    from ..loci import sum_one_positions
    from ..model import BeamModel
    from ..zeros import sensor_gains, zeros

    beam = _beam()
    w1 = float(BeamModel(beam, 1).omega[0])
    k_tip = sensor_gains(beam, 1, beam.length)[0]
    tip_above_one = bool(k_tip > flint.arb(1))
    events = sum_one_positions(beam, 1)
    xs_star = [e.xf for e in events]
    single = len(events) == 1 and events[0].certified
    xstar = xs_star[0] if xs_star else beam.length
    grid = np.concatenate([np.linspace(0.0, xstar, 41)[:-1], xstar * (1 - np.logspace(-2, -6, 5))])
    mags, worst, on_axis = [], 0.0, True
    for x in grid:
        z = zeros(beam, 1, float(x)).zeros[0]
        on_axis &= z.kind == "imaginary-axis"
        mag = float(np.sqrt(-z.mid.real))
        k1 = float(sensor_gains(beam, 1, float(x))[0].mid())
        worst = max(worst, abs(mag / (w1 / np.sqrt(1 - k1)) - 1))   # a_1 = (λ + ω_1²) − λK_1 (3.9)
        mags.append(mag)
    mags = np.array(mags)
    increasing = bool(np.all(np.diff(mags) > 0))
    after = zeros(beam, 1, beam.length).zeros[0].kind
    ok = (tip_above_one and single and on_axis and increasing and worst < 1e-9
          and abs(mags[0] / w1 - 1) < 1e-12 and mags[-1] > 100 * w1 and after == "real (NMP pair)")
    return Outcome(
        _verdict(ok), "[jω_1, ∞] ⊂ zero loci, x ∈ [0, L]",
        f"ω_1 = {w1:.6f} rad/s; K_1(0) = 0, K_1(L) = {k_tip.str(8)} > 1 (certified): {tip_above_one}; "
        f"ΣK = 1 at x* = {xstar} ft (certified, unique: {single}); on [0, x*) the zero is on the "
        f"jω-axis ({on_axis}), |z| rises monotonically on the grid ({increasing}) from "
        f"{mags[0]:.6f} to {mags[-1]:.4g} rad/s at x*(1 − 10⁻⁶); max rel. deviation from "
        f"ω_1/√(1 − K_1) = {worst:.1e}; beyond x* the zero is {after}",
        "the zero of a_1 is λ = −ω_1²/(1 − K_1): as K_1 runs through [0, 1) — which it does, by "
        "continuity, since K_1(0) = 0 and K_1(L) > 1 — |z| runs through [ω_1, ∞), every point of "
        "the section; for K_1 > 1 the branch continues on the real axis (NMP)")


@claim("prose.boundary_poles", chapter="CH3", source="§3.1.2, text after Fig. 3.10 (line 667)",
       statement="At x_j = 0.3 ft (Fig. 3.8) the regularly alternating poles and zeros are followed by "
                 "a reversed interlacing; at the boundary there are two consecutive poles")
def check_boundary_poles(ctx):
    from ..zeros import poles, zeros

    zs, ps = zeros(_beam(), 5, 0.3), poles(_beam(), 5)
    on_axis = all(z.kind == "imaginary-axis" for z in zs.zeros)
    items = sorted([(float(np.sqrt(-z.mid.real)), "Z") for z in zs.zeros]
                   + [(float(np.sqrt(-p.mid.real)), "P") for p in ps.zeros])
    mags = np.array([v for v, _ in items])
    sep = float(np.min(np.diff(mags) / mags[1:]))
    radius = max(zs.max_rel_radius, ps.max_rel_radius)
    pattern = "".join(t for _, t in items)
    pairs = [i for i in range(len(pattern) - 1) if pattern[i] == pattern[i + 1]]
    ok = (on_axis and sep > 1e3 * radius and pattern == "ZPZPZPZPPZ"
          and len(pairs) == 1 and pattern[pairs[0]] == "P")
    return Outcome(
        _verdict(ok), "…alternating, then two consecutive poles, then reversed",
        f"n = 5, x_j = 0.3 ft, along the jω-axis above the double pole at 0 (Z zero, P pole): "
        f"{pattern}; magnitudes " + ", ".join(f"{v:.3f}{t}" for v, t in items)
        + f" rad/s; min relative gap {sep:.2e} ≫ enclosure radius {radius:.1e}",
        "certified zeros and poles: z1 < p1 < … < z4 < p4 < p5 < z5, so the only adjacent equal "
        "pair is (p4, p5) — the two consecutive poles at the boundary, followed by the reversed "
        "pair (p5, z5)")


def _theorem32_degrees(num, den, w) -> dict:
    """Degrees of §3.2.1 and Theorem 3.2 for a plant and weights (from their definitions)."""
    from ..polynomials import as_poly, split_by_axis

    Psi, Phi = as_poly(num), as_poly(den)
    n, m = Phi.size - 1, Psi.size - 1
    e = n - m
    n_plus = split_by_axis(Phi).degrees[2]
    m_plus = split_by_axis(Psi).degrees[2]
    b1, b2 = w.beta1.size - 1, w.beta2.size - 1
    x = n_plus + m_plus + b1 + b2 + e
    t = m_plus + b2 + e
    z = n_plus + b1
    return dict(n=n, m=m, e=e, x=x, t=t, z=z,
                direct_unknowns=(t - 1) + z + 1,        # θ monic of degree t − 1, ξ degree z − 1, λ
                coefficient_unknowns=(t - 1) + z,
                param_unknowns=(2 * n - 1) + 1)         # d_1 … d_{2n−1} and λ


def _direct_equation_count(num, den, w, d) -> int:
    """Number of coefficient equations of (3.23) at the reduced order, from the polynomials.

    Random θ (monic, degree t − 1) and ξ (degree z − 1) are substituted in
    α₁α₁*Φ₊Φ₊*θθ* + α₂α₂*Ψ₊Ψ₊*ξξ* − λ²χχ*, χ = Φ₊β₁θ + Ψ₊β₂ξ; the result is an even
    polynomial whose even-power coefficients are the equations.
    """
    from ..polynomials import adjoint, as_poly, polyadd, polymul, split_by_axis

    rng = np.random.default_rng(747)
    Phi_p, Psi_p = split_by_axis(as_poly(den)).plus, split_by_axis(as_poly(num)).plus
    theta = np.r_[1.0, rng.uniform(0.5, 2.0, d["t"] - 1)]
    xi = rng.uniform(0.5, 2.0, d["z"])
    A, B = polymul(w.alpha1, Phi_p), polymul(w.alpha2, Psi_p)
    chi = polyadd(polymul(Phi_p, w.beta1, theta), polymul(Psi_p, w.beta2, xi))
    lhs = polyadd(polymul(A, adjoint(A), theta, adjoint(theta)), polymul(B, adjoint(B), xi, adjoint(xi)))
    diff = np.trim_zeros(polyadd(lhs, -0.7 * polymul(chi, adjoint(chi))), "f")
    odd = diff[1::2] if (diff.size - 1) % 2 == 0 else diff[0::2]
    if np.max(np.abs(odd), initial=0.0) > 1e-9 * np.max(np.abs(diff)):
        raise RuntimeError("(3.23) is not an even polynomial identity")
    return (diff.size - 1) // 2 + 1


@claim("prose.minimax_orders", chapter="CH3",
       source="§3.2.1 Remarks 2–3 (lines 746–747), §3.2.2 (lines 771, 775), §3.2.3 (lines 779, "
              "797, 813, "
              "851), Examples 3.2–3.4 (lines 861, 869, 879)",
       statement="Optimal χ_λ0 of degree 2n; (3.23) is well-determined; reduced compensator of "
                 "order n − 1 and χ_cl of degree "
                 "2n − 1 (order 7 in Examples 3.3, 3.4); S is (2n−1) square; Example 3.2: nonlinear "
                 "systems of order 4; Example 3.3: ROM of order 4, direct system of order 8 in seven "
                 "coefficient unknowns, compensator of order 3; Example 3.4: 3rd-order controller")
def check_minimax_orders(ctx):
    from ..minimax import double_integrator_weights, flexible_weights, minimax_design
    from ..model import BeamModel
    from ..polynomials import sylvester

    tf = BeamModel(_beam(), 1).transfer_function(0.0)
    p33 = (np.array(tf.num[0][0], float), np.array(tf.den[0][0], float))
    p34 = (np.array([0.16, 0.0, 0.16 * 88.66]), np.array([1.0, 0.0, 69.38, 0.0, 0.0]))  # line 881
    p32 = (np.array([1.0]), np.array([1.0, 0.0, 0.0]))
    cases = {
        "Ex 3.2": (p32, double_integrator_weights(1.0, 1.0)),
        "Ex 3.3": (p33, flexible_weights(*p33, 0.5, 0.1)),
        "Ex 3.4": (p34, flexible_weights(*p34, 1.5, 0.08)),
    }
    deg = {k: _theorem32_degrees(*p, w) for k, (p, w) in cases.items()}
    designs = {k: minimax_design(*cases[k][0], cases[k][1], starts=20, seed=0)
               for k in ("Ex 3.2", "Ex 3.3")}
    checks = []

    def chk(label, printed, computed):
        checks.append((label, printed, computed, printed == computed))

    for k, d in deg.items():
        n = d["n"]
        chk(f"{k}: deg χ_λ0 = x = 2n (line 771)", 2 * n, d["x"])
        chk(f"{k}: deg χ_λ = x − 1 = 2n − 1 (lines 739, 797)", 2 * n - 1, d["x"] - 1)
        chk(f"{k}: S is (2n−1) square (line 813)", (2 * n - 1, 2 * n - 1),
            sylvester(cases[k][0][1], cases[k][0][0]).shape)
        chk(f"{k}: direct method well-determined, equations = unknowns (line 747)",
            d["direct_unknowns"], _direct_equation_count(*cases[k][0], cases[k][1], d))
    chk("Ex 3.2: direct system of order 4 (line 861)", 4, deg["Ex 3.2"]["direct_unknowns"])
    chk("Ex 3.2: parametrized system of order 4 (line 861)", 4, deg["Ex 3.2"]["param_unknowns"])
    chk("Ex 3.3: ROM of order 4 (line 775)", 4, deg["Ex 3.3"]["n"])
    chk("Ex 3.3: direct system of order 8 (line 775)", 8, deg["Ex 3.3"]["direct_unknowns"])
    chk("Ex 3.3: seven unknowns (line 775)", 7, deg["Ex 3.3"]["coefficient_unknowns"])
    chk("Ex 3.3/3.4: χ_cl of order 7 (line 851)", (7, 7),
        (deg["Ex 3.3"]["x"] - 1, deg["Ex 3.4"]["x"] - 1))
    chk("Ex 3.4: 3rd-order controller (line 879)", 3, deg["Ex 3.4"]["n"] - 1)
    for k, r in designs.items():
        n = deg[k]["n"]
        chk(f"{k}: computed stable design, compensator order n − 1 (lines 746, 779, 869)",
            (n - 1, True), (len(r.sigma) - 1, bool(r.stable and r.converged)))
        chk(f"{k}: computed design, deg χ_cl = 2n − 1", 2 * n - 1, len(r.chi) - 1)
    ok = all(c[3] for c in checks)
    findings = (Finding(
        claim="§3.2.1 Remark 3: 'The nonlinear system (3.4) is well-determined'",
        printed="(3.4)", computed="(3.23)",
        why="(3.4) is the output equation y = Cθ; the nonlinear system in λ and (θ, ξ) is (3.23), "
            "and it is well-determined (as many coefficient equations as unknowns, computed above)"),)
    return Outcome(
        _verdict(ok), "; ".join(f"{c[0]}: {c[1]}" for c in checks),
        "; ".join(f"{c[0]}: {c[2]}" for c in checks),
        "degrees from the definitions of §3.2.1 (x = n₊ + m₊ + b₁ + b₂ + e, t = m₊ + b₂ + e, "
        "z = n₊ + b₁) applied to each example's plant and weights, unknowns counted as in (3.22)–"
        "(3.23) (θ monic) and (3.30)–(3.34); the compensator and χ_cl degrees are also read off "
        "designs computed by flexsym.minimax (Examples 3.2 and 3.3). Not checked: the '16 linear "
        "equations' of the starting-point estimate of [24], which the thesis does not give",
        findings=findings, details={k: d for k, d in deg.items()})


@claim("prose.chi_cl_configurations", chapter="CH3", source="§3.2.3, Remark 2 (line 851)",
       statement="χ_cl = (s + r²) Π_{i=1}^3[(s + g_i²)² + h_i²] is one of the four possible "
                 "closed-loop configurations of a stable polynomial of degree 7")
def check_chi_cl_configurations(ctx):
    from ..minimax import stable_poly

    N = 7
    rng = np.random.default_rng(851)
    realised = {}
    for k in range(0, N + 1):
        found = set()
        if (N - k) % 2 == 0:
            for _ in range(20):
                p = stable_poly(rng.uniform(0.3, 2.0, k + (N - k)), k, "remark2")
                r = np.roots(p)
                found.add((len(p) - 1, int(np.sum(np.abs(r.imag) < 1e-9)), bool(np.all(r.real < 0))))
        realised[k] = found
    configs = [k for k, f in realised.items() if f == {(N, k, True)}]
    remark2 = realised[1] == {(N, 1, True)}
    ok = configs == [1, 3, 5, 7] and remark2
    return Outcome(
        _verdict(ok), "four configurations; Remark 2's form is one of them",
        f"numbers of real roots realised by Hurwitz polynomials of degree 7: {configs} "
        f"({len(configs)} configurations); the printed form (one real root, three complex pairs): "
        f"{remark2}",
        "a real polynomial of odd degree 7 has an odd number k of real roots (the others come in "
        "conjugate pairs), k ∈ {1, 3, 5, 7}; each k is realised by Π(s + r_i²)Π[(s + g_j²)² + h_j²] "
        "(random parameters, every root in the open LHP); even k is impossible")


# Table 3.4 (line 955) and Table 3.5 (line 962): printed strings, so their resolution is known
_T34 = {
    (1.5, 0.08): dict(n=(24.01, 513.5, -353.4), m=(-1975.9, 3089.1, 1220.7, 347.2),
                      hi=(("-.83", "53.86"), ("-.14", "146.9"), ("-.034", "286.7"), ("-.008", "473.5"))),
    (0.5, 0.07): dict(n=(19.5, 290.2, -666.0), m=(-960.6, 4732.6, 2465.3, 1604.9),
                      hi=(("-.4", "53.02"), ("-.07", "146"), ("-.016", "286.5"), ("-.004", "473.4"))),
}
_T35_MINIMAX_HI = (("-1.5", "38.6"), ("-.29", "103.4"), ("-.07", "201"), ("-.017", "331.6"))


def _half_ulp(s: str) -> float:
    digits = len(s.split(".")[1]) if "." in s else 0
    return 0.5 * 10.0 ** -digits


@claim("prose.table3.5_tau", chapter="CH3", source="§3.2.4, Example 3.4, text (line 885) vs Table 3.5",
       statement="Table 3.5 gives the results for the minimax compensator (τ₁ = 0.5, τ₂ = 0.07)")
def check_table35_tau(ctx):
    rows, fits = [], {}
    for tau, d in _T34.items():
        sigma = np.r_[1.0, d["n"]]
        rho = np.array(d["m"], float)

        def C(s):
            return np.polyval(rho, s) / np.polyval(sigma, s)

        def P4(s, f):  # Example 3.4's ROM (line 881), frequencies scaled by f
            return 0.16 * (s**2 + f * f * 88.66) / (s**2 * (s**2 + f * f * 69.38))

        worst = 0.0
        for (re0, im0), (re1, _im1) in list(zip(d["hi"], _T35_MINIMAX_HI))[1:]:
            a, w, b = float(re0), float(im0), float(re1)
            # lightly damped mode s ≈ jω: 2jω δ = −r C(jω) ⇒ Re δ = −r Im C(jω)/(2ω); with
            # ω → 0.7ω and r unchanged the residue cancels from the ratio
            ratio = (C(0.7j * w).imag / (0.7 * w)) / (C(1j * w).imag / w)
            pred = a * ratio
            # print resolution of both tables + first-order error + the neglected loop through
            # the rest of the plant, 1/(1 + P_rest C), estimated with the known part P_4
            tol = (_half_ulp(re0) / abs(a) + _half_ulp(re1) / abs(b) + 2 * abs(a) / w
                   + abs(P4(1j * w, 1.0) * C(1j * w)) + abs(P4(0.7j * w, 0.7) * C(0.7j * w)))
            dev = abs(pred / b - 1)
            worst = max(worst, dev / tol)
            rows.append(f"τ=({tau[0]}, {tau[1]}) mode {im0}: predicted Re {pred:.4f}, printed {re1} "
                        f"(rel. dev {dev:.1%}, tolerance {tol:.1%})")
        fits[tau] = worst
    text_fits = fits[(0.5, 0.07)] <= 1
    header_fits = fits[(1.5, 0.08)] <= 1
    findings = ()
    if header_fits and not text_fits:
        findings = (Finding(
            claim="Example 3.4: 'Table 3.5 gives the results for the minimax compensator (τ₁ = 0.5, "
                  "τ₂ = 0.07)'", printed="τ₁ = 0.5, τ₂ = 0.07 (text, line 885)",
            computed="τ₁ = 1.5, τ₂ = .08 (as the header of Table 3.5, line 961)",
            why="the damping of the three highest modes in Table 3.5 is what first-order "
                "perturbation of Table 3.4's (1.5, .08) loop predicts for a 30 % frequency drop "
                "(within print resolution), and half of it for the (0.5, .07) compensator"),)
    verdict = (Verdict.REFUTED if header_fits and not text_fits else
               Verdict.VERIFIED if text_fits and not header_fits else Verdict.NOT_CHECKABLE)
    return Outcome(
        verdict, "Table 3.5 column: τ₁ = 0.5, τ₂ = 0.07 (text); τ₁ = 1.5, τ₂ = .08 (table header)",
        "; ".join(rows) + f"; worst deviation / tolerance: (1.5, .08) {fits[(1.5, 0.08)]:.2f}, "
        f"(0.5, .07) {fits[(0.5, 0.07)]:.2f}",
        "the plant of Fig. 3.15 is not identified (ch3.ex3.4.plant), but a lightly damped mode "
        "at jω with residue r moves by δ = −r C(jω)/(2jω); lowering all frequencies by 30 % keeps r, "
        "so Re δ(0.7ω)/Re δ(ω) depends only on the printed compensator. Applied to Table 3.4's "
        "three highest modes it reproduces Table 3.5's damping for (1.5, .08) and misses it by a "
        "factor ≈ 2 for (0.5, .07): the table is right, the text's τ values are a misprint. "
        "Tolerance: half a unit of the last printed digit of both tables, 2|Re|/ω for the "
        "first-order error and |P_4 C| at ω and 0.7ω for the neglected coupling through the rest of "
        "the plant (estimated with Example 3.4's P_4, the only part of the plant that is printed)",
        findings=findings, details={"fits": {str(k): v for k, v in fits.items()}})


@claim("prose.orthogonal_kappa", chapter="CH4", source="§4.1.1 (line 1345) and proof of Theorem 4.1 "
       "(line 1379)",
       statement="A perfect conditioning K₂(F) = 1 is achieved when F is orthogonal; an orthonormal Q "
                 "has K₂(Q) = 1")
def check_orthogonal_kappa(ctx):
    from ..placement import eigenvalue_condition_numbers, kappa2

    rng = np.random.default_rng(1345)
    eps = np.finfo(float).eps
    worst, worst_cond, worst_gen = 0.0, 0.0, np.inf
    for _ in range(200):
        n = int(rng.integers(2, 13))
        Q, _ = np.linalg.qr(rng.standard_normal((n, n)) + 1j * rng.standard_normal((n, n))
                            if rng.random() < 0.5 else rng.standard_normal((n, n)))
        worst = max(worst, (kappa2(Q) - 1) / (n * eps))
        # a normal matrix Q diag(λ) Q^H: its eigenvector matrix is Q, every Cond_i is 1 (4.1)
        lam = rng.standard_normal(n) + 1j * rng.standard_normal(n)
        _, cond = eigenvalue_condition_numbers(Q @ np.diag(lam) @ Q.conj().T)
        worst_cond = max(worst_cond, float(np.max(cond) - 1))
        worst_gen = min(worst_gen, kappa2(rng.standard_normal((n, n))))
    ok = worst <= 10 and worst_cond < 1e-8 and worst_gen >= 1
    return Outcome(
        _verdict(ok), "K₂(F) = 1 for orthogonal F, K₂(Q) = 1",
        f"200 random orthogonal/unitary matrices, n = 2…12: max (K₂ − 1)/(n·eps) = {worst:.2f}; "
        f"normal matrices with these eigenvectors: max Cond_i − 1 = {worst_cond:.1e}; random "
        f"(non-orthogonal) matrices: min K₂ = {worst_gen:.2f} ≥ 1",
        "all singular values of an orthogonal matrix are 1, so K₂ = σ_max/σ_min = 1, the least "
        "value (4.2) allows; tolerance: the SVD's backward error, a few n·eps")
