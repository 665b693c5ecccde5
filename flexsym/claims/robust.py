"""Beyond the text: certified frequency-scale stability intervals of the designs of [Thesis]_.

The dissertation tests robustness at one point per design: all modal frequencies of
the 12th-order evaluation model lowered by 30 % (Table 3.3, f = 0.7), 25 % (Table 3.6,
f = 0.75) or 35 % (Table 4.2, f = 0.65), ω_i → f ω_i.  The claims of this module
(chapter ``ROBUST``; every one is marked "beyond the text" in its source and
statement, and printed "(not printed …)") ask *how far* f can move, in both
directions, for every design the text evaluates, with a certificate
(:func:`flexsym.robust.stability_intervals` over f ∈ [0.05, 20]):

* SISO loops (the minimax compensators of Tables 3.2–3.3, the lead-lag compensator of
  Table 3.6) are :func:`flexsym.robust.loop_family` of ``BeamModel(beam_3ft(), 5)`` —
  the beam's data in ball arithmetic, P_f(s) = f⁻²P(s/f) — and the compensator, its
  printed decimals taken exactly (computed designs: their float64 coefficients, exactly);
* observer controllers (the state-space design of Table 3.3 as reconstructed by
  :mod:`flexsym.claims.ch3_minimax_statespace`, the three designs of Table 4.2 of
  :func:`flexsym.claims.ch4.table_4_2_controllers`) are
  :func:`flexsym.robust.observer_family` of the float64 modal realisation (2.26),
  exact in its binary data (the test suite shows the two routes agree to 1.6e-13 on a
  SISO loop).

Then the text's robustness rankings — "only the minimax design remains stable" /
"controllers obtained with the minimax approach have a better robustness than
state-variable optimal controllers" (lines 875, 1539) and "the optimal design … is the
only one that remains stable" (line 1485) — are checked over the whole interval: a
design is *at least as robust* as another when its certified stable interval around
f = 1 contains the other's.
"""
from __future__ import annotations

import functools
from dataclasses import dataclass
from fractions import Fraction

import numpy as np

from ..model import BeamModel
from ..robust import loop_family, observer_family, stability_intervals
from ..spillover import closed_loop_matrix
from ..thesis import beam_3ft
from ..thesis.printed import EXAMPLE_3_5_H, EXAMPLE_3_5_X, EXAMPLE_4_2, TABLE_3_2
from .ch3_minimax_statespace import STATESPACE_GROUP
from . import Outcome, Verdict, claim
from .compare import verdict

__all__ = ["RANGE", "Design", "designs", "design", "frequency_intervals", "loci",
           "interval_text", "stable_interval_around"]

CH = "ROBUST"
BEAM = beam_3ft()
RANGE = ("0.05", "20")
"""The analysed frequency scales f (ω_i → f ω_i): a factor 20 either way."""
_LOCI = 161
_NOT_PRINTED = "(not printed: beyond the text, which tests one value of f per design)"
_SOURCE = "beyond the text — extends "


@dataclass(frozen=True)
class Design:
    """One closed loop of [Thesis]_ on the 12th-order evaluation model, over f.

    Attributes
    ----------
    key, label : str
        Identifier and a readable name.
    tested : float
        The frequency scale the text tests (0.7, 0.75 or 0.65).
    text_stable : bool or None
        What the text says of the loop at ``tested`` (None: the text does not test it).
    kind : str
        ``"siso"`` (plant × compensator) or ``"observer"`` (observer-based controller).
    data : tuple
        SISO: (controller (num, den) descending, sensor x in ft); observer:
        (positions, rates, rom (A, B, C), K, L).
    """

    key: str
    label: str
    tested: float
    text_stable: bool | None
    kind: str
    data: tuple

    def family(self):
        """The characteristic polynomial over f (:class:`flexsym.robust.CharacteristicFamily`)."""
        if self.kind == "siso":
            ctrl, x = self.data
            return loop_family(BeamModel(BEAM, 5), ctrl, parameters=("f",), x=x)
        return observer_family(self.plant(), self.data[2], self.data[3], self.data[4], "f")

    def plant(self):
        """(A, B, C) of the float64 evaluation model BeamModel(beam_3ft(), 5) at the sensors."""
        if self.kind == "siso":
            G = BeamModel(BEAM, 5).state_space([self.data[1]])
        else:
            G = BeamModel(BEAM, 5).state_space(self.data[0], rates=self.data[1])
        return tuple(np.asarray(M, dtype=float) for M in (G.A, G.B, G.C))

    def closed_loop_matrix(self, f: float) -> np.ndarray:
        """The float64 closed-loop state matrix at frequency scale f (for plots and scans)."""
        import control

        A, B, C = self.plant()
        stiff = np.zeros_like(A)
        for j in range(A.shape[0] // 2):
            stiff[2 * j + 1, 2 * j] = A[2 * j + 1, 2 * j]
        A = A + (f * f - 1.0) * stiff
        if self.kind == "observer":
            return closed_loop_matrix((A, B, C), self.data[2], self.data[3], self.data[4])
        (num, den), _x = self.data
        K = control.ss(control.tf([float(c) for c in num], [float(c) for c in den]))
        Ac, Bc, Cc, Dc = (np.asarray(M, dtype=float) for M in (K.A, K.B, K.C, K.D))
        return np.block([[A - B @ Dc @ C, -B @ Cc], [Bc @ C, Ac]])


def _printed_minimax(tau) -> tuple:
    pr = TABLE_3_2[tau]
    return list(pr.m), ["1", *pr.n]


def _computed_minimax(tau) -> tuple:
    from .ch3_minimax import design_ex33

    r = design_ex33(*tau)
    return [float(c) for c in r.rho], [float(c) for c in r.sigma]


def _exact_poly(roots_and_factors) -> list[Fraction]:
    """Descending coefficients of a product of factors given as descending Fraction lists."""
    out = [Fraction(1)]
    for fac in roots_and_factors:
        new = [Fraction(0)] * (len(out) + len(fac) - 1)
        for i, a in enumerate(out):
            for j, b in enumerate(fac):
                new[i + j] += a * b
        out = new
    return out


def _leadlag(Kh: float) -> tuple:
    """Example 3.5's H of (3.41), exactly from its printed data: K_h (s + Z₁)(s + Z)(s + Z̄) /
    ((s + P₁)(s + P)(s + P̄)), (Z, P) = (−250 + j100, 250 + j100), (Z₁, P₁) = (.2, 100)."""
    H = EXAMPLE_3_5_H

    def q(v) -> Fraction:
        return Fraction(repr(float(v)))

    def quad(c):  # (s + c)(s + c̄)
        re, im = q(c.real), q(c.imag)
        return [Fraction(1), 2 * re, re * re + im * im]
    (Z, P), = H.pairs
    num = _exact_poly([[Fraction(1), q(H.lead[0])], quad(complex(Z))])
    den = _exact_poly([[Fraction(1), q(H.lead[1])], quad(complex(P))])
    return [q(Kh) * c for c in num], den


def _build(key: str) -> Design:
    if key.startswith("3.2-"):
        tau = (0.5, 0.1) if "0.5" in key else (1.6, 0.04)
        printed = key.endswith("printed")
        ctrl = _printed_minimax(tau) if printed else _computed_minimax(tau)
        table = "Table 3.2" if tau == (0.5, 0.1) else "Tables 3.2–3.3"
        return Design(key, f"minimax τ = {tau} ({'printed' if printed else 'computed'}, "
                      f"{table})", 0.7, True if tau == (1.6, 0.04) else None, "siso",
                      (ctrl, 0.0))
    if key == "3.3-statespace":
        from .ch3_minimax_statespace import fit_statespace_design, observer_controller_gains

        K, L = observer_controller_gains(fit_statespace_design()[0][1])
        G = BeamModel(BEAM, 1).state_space([0.0])
        rom = tuple(np.asarray(M, dtype=float) for M in (G.A, G.B, G.C))
        return Design(key, "state-space observer design (Table 3.3, fitted)", 0.7, False,
                      "observer", ([0.0], [], rom, K, L))
    if key.startswith("3.6-"):
        Kh = float(key.split("Kh")[1])
        return Design(key, f"lead-lag K_h = {Kh:.0e} (Table 3.6)", 0.75, True, "siso",
                      (_leadlag(Kh), float(EXAMPLE_3_5_X)))
    if key.startswith("4.2-"):
        from .ch4 import table_4_2_controllers

        name = _T42[key]
        c = table_4_2_controllers()[name]
        return Design(key, f"{name} (Table 4.2)", round(1 - EXAMPLE_4_2["drop"], 12),
                      key == "4.2-optimal", "observer",
                      (c["positions"], c["rates"], c["rom"], c["K"], c["L"]))
    raise ValueError(f"unknown design {key!r}; designs: {', '.join(DESIGNS)}")


_T42 = {"4.2-siso": "SISO collocated", "4.2-arbitrary": "SIMO x=(0.2, 0.4)",
        "4.2-optimal": "SIMO optimal x=(3, 0)"}
DESIGNS = ("3.2-0.5-printed", "3.2-0.5-computed", "3.2-1.6-printed", "3.2-1.6-computed",
           "3.3-statespace", "3.6-Kh1e5", "3.6-Kh1e4", *_T42)


@functools.lru_cache(maxsize=None)
def design(key: str) -> Design:
    """The design ``key`` (one of ``DESIGNS``), built once per process.

    Parameters
    ----------
    key : str
        E.g. ``"3.2-1.6-printed"``, ``"3.3-statespace"``, ``"3.6-Kh1e4"``, ``"4.2-optimal"``.

    Returns
    -------
    Design
    """
    return _build(key)


def designs(keys=DESIGNS) -> dict:
    """``{key: Design}`` for ``keys`` (default: every design the text evaluates)."""
    return {k: design(k) for k in keys}


@functools.lru_cache(maxsize=None)
def frequency_intervals(key: str):
    """Certified stability intervals of design ``key`` over f ∈ :data:`RANGE` (cached).

    Parameters
    ----------
    key : str
        A design key.

    Returns
    -------
    flexsym.robust.StabilityIntervals
    """
    return stability_intervals(design(key).family(), *RANGE)


def loci(key: str, count: int = _LOCI):
    """f values (log-spaced over :data:`RANGE`, and the tested f) and float64 closed-loop
    eigenvalues there.

    Parameters
    ----------
    key : str
        A design key.
    count : int
        Number of f values.

    Returns
    -------
    (numpy.ndarray, numpy.ndarray)
        Shapes (count + 1,) and (count + 1, n) (count if the tested f is a grid point).
    """
    d = design(key)
    fs = np.union1d(np.geomspace(float(RANGE[0]), float(RANGE[1]), count), [d.tested])
    roots = np.array([np.linalg.eigvals(d.closed_loop_matrix(f)) for f in fs])
    if not np.isfinite(roots).all():
        raise ArithmeticError(f"non-finite closed-loop eigenvalues for {key}")
    return fs, roots


def stable_interval_around(res, f: float = 1.0):
    """The certified stable interval holding f (None if f is not certainly in one).

    Parameters
    ----------
    res : flexsym.robust.StabilityIntervals
    f : float

    Returns
    -------
    flexsym.robust.StabilityInterval or None
    """
    for iv in res.stable:
        if iv.lo < f < iv.hi:
            return iv
    return None


def interval_text(iv, res=None) -> str:
    """``(lo, hi)`` with the digits the enclosures back (at most 12 significant); an end of
    the analysed range of ``res`` is written as ``[0.05`` or ``20]`` (the interval is
    stable up to that end, and the analysis stops there).

    Parameters
    ----------
    iv : flexsym.robust.StabilityInterval
    res : flexsym.robust.StabilityIntervals or None

    Returns
    -------
    str
    """
    first = res is not None and iv is res.intervals[0]
    last = res is not None and iv is res.intervals[-1]
    lo = f"[{RANGE[0]}" if first else f"({iv.lo.str(12, radius=False)}"
    hi = f"{RANGE[1]}]" if last else f"{iv.hi.str(12, radius=False)})"
    return f"{lo}, {hi}"


def _summary(res) -> str:
    st = res.stable
    if len(res.intervals) == 1 and st:
        return f"stable on the whole range f ∈ [{RANGE[0]}, {RANGE[1]}]"
    return ("stable for f ∈ " + " ∪ ".join(interval_text(i, res) for i in st)) if st else \
        f"unstable for every f ∈ [{RANGE[0]}, {RANGE[1]}]"


def _scan_agreement(key: str, res, fs, roots) -> tuple[int, int]:
    """Points of the float64 loci whose verdict (max Re < 0) matches the certificate,
    among those certainly inside an interval (the scan is not trusted elsewhere)."""
    n = agree = 0
    for f, r in zip(fs, roots):
        state = res.state(float(f))
        if state is None:
            continue
        n += 1
        agree += bool(r.real.max() < 0) == state
    return agree, n


def _analyse(ctx, keys, stem: str, title: str):
    """Intervals, their text, figures (one per design + an overview) and float64 checks."""
    from ..plots import frequency_loci_plot, stability_intervals_plot

    rows, figs, results, scan_bad = [], [], {}, []
    for k in keys:
        d, res = design(k), frequency_intervals(k)
        results[k] = res
        at_test = res.state(d.tested)
        rows.append(f"{d.label}: {_summary(res)}; at the tested f = {d.tested:g}: "
                    + {True: "stable", False: "unstable", None: "undecided"}[at_test])
        if ctx.figure_dir is not None:
            fs, roots = loci(k)
            agree, n = _scan_agreement(k, res, fs, roots)
            if agree != n:
                scan_bad.append(f"{k}: {n - agree} of {n}")
            fig = frequency_loci_plot(fs, roots, res, marks=[d.tested],
                                      title=f"{d.label}: closed-loop roots over f")
            figs.append(ctx.save_figure(fig, f"robust_{stem}_{k}"))
    if ctx.figure_dir is not None:
        fig = stability_intervals_plot({design(k).label: results[k] for k in keys},
                                       marks={design(k).label: design(k).tested for k in keys},
                                       title=title)
        figs.insert(0, ctx.save_figure(fig, f"robust_{stem}"))
    note = ("" if ctx.figure_dir is None else
            " Float64 eigenvalues of the closed-loop matrix at 161 log-spaced f and the tested f "
            "(the figures) "
            + ("agree with the certified state at every point inside an interval."
               if not scan_bad else "DISAGREE with the certificate: " + "; ".join(scan_bad)))
    return results, "; ".join(rows) + "." + note, tuple(p for p in figs if p)


_METHOD = ("certified: every boundary of f ∈ [0.05, 20] is enclosed to 1e-12 relative "
           "(a₀, Δ_{n−1} and a_n in exact or ball arithmetic), the state between boundaries "
           "proved by Routh's array (flexsym.robust.stability_intervals)")


@claim("robust.table3.2.tau0.5", chapter=CH,
       source=_SOURCE + "§3.2.4, Example 3.3, Table 3.2 (τ₁ = 0.5, τ₂ = 0.1)",
       statement="(beyond the text) The minimax compensator of Table 3.2 with τ = (0.5, 0.1), "
                 "printed and as computed, gives a closed loop on the 12th-order model that is "
                 "stable on a certified interval of frequency scales f around the nominal f = 1; "
                 "how far f may move")
def check_table32_tau05(ctx):
    keys = ("3.2-0.5-printed", "3.2-0.5-computed")
    res, text, figs = _analyse(ctx, keys, "table3_2_tau05",
                               "minimax τ = (0.5, 0.1): certified stable f (▼ the 30 % drop)")
    ok = all(stable_interval_around(res[k]) is not None for k in keys)
    return Outcome(verdict(ok), _NOT_PRINTED, text,
                   _METHOD + "; the text evaluates the 30 % drop (f = 0.7) only for "
                   "τ = (1.6, .04): with τ = (0.5, 0.1) the same drop destabilises the loop "
                   "unless 0.7 lies in the interval", figures=figs,
                   details={k: res[k].to_dict(13) for k in keys})


@claim("robust.table3.3.minimax", chapter=CH,
       source=_SOURCE + "§3.2.4, Example 3.3, Tables 3.2–3.3 (τ₁ = 1.6, τ₂ = 0.04)",
       statement="(beyond the text) The minimax design τ = (1.6, .04) that Table 3.3 tests at "
                 "f = 0.7: its certified stable interval of f contains the tested point",
       group="Example 3.3 design τ = (1.6, 0.04)")
def check_table33_minimax(ctx):
    keys = ("3.2-1.6-printed", "3.2-1.6-computed")
    res, text, figs = _analyse(ctx, keys, "table3_3_minimax",
                               "minimax τ = (1.6, .04): certified stable f (▼ the 30 % drop)")
    ok = res[keys[0]].state(0.7) is True
    return Outcome(verdict(ok), _NOT_PRINTED, text,
                   _METHOD + "; the verdict is on the printed compensator (the one Table 3.3 "
                   "evaluates); the computed equalizer (a different compensator, see "
                   "ch3.table3.2.tau1.6) is reported", figures=figs,
                   details={k: res[k].to_dict(13) for k in keys})


@claim("robust.table3.3.statespace", chapter=CH,
       source=_SOURCE + "§3.2.4, Example 3.3, Table 3.3 (state-space column)",
       statement="(beyond the text) The state-feedback observer design of Table 3.3 (as "
                 "reconstructed by ch3.table3.3.statespace.fit) is stable at f = 1 and unstable "
                 "at the tested f = 0.7; its certified stable interval of f",
       group=STATESPACE_GROUP)
def check_table33_statespace(ctx):
    keys = ("3.3-statespace",)
    res, text, figs = _analyse(ctx, keys, "table3_3_statespace",
                               "state-space observer design: certified stable f")
    r = res[keys[0]]
    ok = r.state(1.0) is True and r.state(0.7) is False
    why = "" if r.state(1.0) else (
        " The reconstruction is unstable already at f = 1 — the text prints no nominal poles "
        "of this design, but 'only the minimax design remains stable' implies it was stable "
        "nominally: the fit reproduces the perturbed column, not a nominally stable design")
    return Outcome(verdict(ok), _NOT_PRINTED, text + why,
                   _METHOD + "; the observer design's gains are not printed: they are the "
                   "eigenvalue polynomials fitted to Table 3.3's 16 poles "
                   "(flexsym.claims.ch3_minimax_statespace), so this interval is that of the "
                   "reconstruction; the loop is flexsym.robust.observer_family of the float64 "
                   "modal realisation (2.26), exact in its binary data", figures=figs,
                   details={k: r.to_dict(13) for k in keys})


def _contains(outer, inner) -> bool | None:
    """outer ⊇ inner, certified (True/False) or undecided (None: enclosures overlap)."""
    if outer is None or inner is None:
        return outer is not None
    lo = True if outer.lo < inner.lo else (False if outer.lo > inner.lo else None)
    hi = True if outer.hi > inner.hi else (False if outer.hi < inner.hi else None)
    if lo is False or hi is False:
        return False
    return None if lo is None or hi is None else True


def _ranking_verdict(ok: bool | None, vacuous: bool) -> Verdict:
    """A ranking that holds only because the designs it is compared with are stable nowhere
    is reproduced with deviation, not verified: the text compares designs that are stable at
    the nominal f = 1 and lose stability under the tested drop, which the reconstruction does
    not reproduce (the reason says so)."""
    if ok is None:
        return Verdict.NOT_CHECKABLE
    if ok and vacuous:
        return Verdict.DEVIATION
    return verdict(ok)


def _ranking(better, others) -> tuple[bool | None, list[str]]:
    rows, verdicts = [], []
    for b in better:
        ib = stable_interval_around(frequency_intervals(b))
        for o in others:
            io = stable_interval_around(frequency_intervals(o))
            c = _contains(ib, io)
            verdicts.append(c)
            side = []
            if ib is not None and io is not None:
                if ib.lo > io.lo:
                    side.append(f"below (f ≥ {ib.lo.str(6, radius=False)} vs "
                                f"{io.lo.str(6, radius=False)})")
                if ib.hi < io.hi:
                    side.append(f"above (f ≤ {ib.hi.str(6, radius=False)} vs "
                                f"{io.hi.str(6, radius=False)})")
            what = {True: "yes" + (" (the latter is stable nowhere on the range)"
                                   if io is None else ""),
                    False: "no — less robust " + " and ".join(side), None: "undecided"}[c]
            rows.append(f"{design(b).label} ⊇ {design(o).label}: {what}")
    if any(v is False for v in verdicts):
        return False, rows
    return (None if any(v is None for v in verdicts) else True), rows


@claim("robust.table3.3.ranking", chapter=CH,
       source=_SOURCE + "§3.2.4 (line 875: 'only the minimax design remains stable') and "
                        "§5 (line 1539)",
       statement="(beyond the text) 'Controllers obtained with the minimax approach have a "
                 "better robustness than state-variable optimal controllers' over the whole "
                 "f axis: the certified stable interval around f = 1 of each printed minimax "
                 "compensator of Example 3.3 contains that of the state-space design",
       group=STATESPACE_GROUP)
def check_table33_ranking(ctx):
    better = ("3.2-1.6-printed", "3.2-0.5-printed")
    ok, rows = _ranking(better, ("3.3-statespace",))
    ss = stable_interval_around(frequency_intervals("3.3-statespace"))
    text = "; ".join(rows) + "; state-space design stable around f = 1 on " + (
        interval_text(ss) if ss else "no interval")
    figs = ()
    if ctx.figure_dir is not None:
        from ..plots import stability_intervals_plot

        keys = (*better, "3.3-statespace")
        fig = stability_intervals_plot({design(k).label: frequency_intervals(k) for k in keys},
                                       marks={design(k).label: 0.7 for k in keys},
                                       title="Example 3.3: minimax vs state-space (▼ f = 0.7)")
        figs = tuple(p for p in (ctx.save_figure(fig, "robust_table3_3_ranking"),) if p)
    r05 = frequency_intervals("3.2-0.5-printed")
    text += ("; but the τ = (0.5, 0.1) minimax compensator is " + _summary(r05)
             + ": it would not survive Table 3.3's 30 % drop — the robustness comes from the "
             "choice of τ, not from the minimax approach alone")
    vacuous = ss is None
    return Outcome(_ranking_verdict(ok, vacuous), _NOT_PRINTED, text,
                   "interval containment decided on the certified enclosures of the endpoints; "
                   "the state-space design is the reconstruction of ch3.table3.3.statespace.fit"
                   + ("; the containment holds vacuously: the reconstructed state-space design "
                      "is stable nowhere in [0.05, 20] (robust.table3.3.statespace)"
                      if vacuous else ""), figures=figs)


@claim("robust.table3.6", chapter=CH,
       source=_SOURCE + "§3.3.3, Example 3.5, Table 3.6 (25 % drop)",
       statement="(beyond the text) The generalized lead-lag design of Example 3.5 (sensor at "
                 "0.5 ft) has 'adequate robustness': its certified stable interval of f contains "
                 "the tested f = 0.75, with the stated K_h = 1e5 and with the K_h = 1e4 the "
                 "perturbed column was computed with (ch3.table3.6.perturbed)")
def check_table36(ctx):
    keys = ("3.6-Kh1e5", "3.6-Kh1e4")
    res, text, figs = _analyse(ctx, keys, "table3_6",
                               "lead-lag of Example 3.5: certified stable f (▼ the 25 % drop)")
    ok = all(res[k].state(0.75) is True for k in keys)
    return Outcome(verdict(ok), _NOT_PRINTED, text, _METHOD, figures=figs,
                   details={k: res[k].to_dict(13) for k in keys})


@claim("robust.table4.2", chapter=CH,
       source=_SOURCE + "§4.2, Table 4.2 (35 % drop)",
       statement="(beyond the text) The three observer designs of Table 4.2 on the 12th-order "
                 "model: certified stable intervals of f; at the tested f = 0.65 the SISO and "
                 "SIMO (0.2, 0.4) designs are unstable and the optimal SIMO design stable",
       group="robust Table 4.2 designs")
def check_table42(ctx):
    keys = tuple(_T42)
    res, text, figs = _analyse(ctx, keys, "table4_2",
                               "Table 4.2 designs: certified stable f (▼ the 35 % drop)")
    ok = [res[k].state(0.65) for k in keys] == [False, False, True]
    nominal = [design(k).label for k in keys if res[k].state(1.0) is False]
    if nominal:
        text += (" Already unstable at the nominal f = 1: " + ", ".join(nominal) + " — the "
                 "text's 'the only one that remains stable' implies they were stable nominally "
                 "(it prints nominal poles, Table 4.1, for the optimal design only)")
    return Outcome(verdict(ok), _NOT_PRINTED, text,
                   _METHOD + "; the designs are those of ch4.table4.2 (eigenvalues solved from "
                   "Table 4.1, u¹ = e₁), flexsym.robust.observer_family of the float64 modal "
                   "realisation (2.26), exact in its binary data", figures=figs,
                   details={k: res[k].to_dict(13) for k in keys})


@claim("robust.table4.2.ranking", chapter=CH,
       source=_SOURCE + "§4.2 (line 1485: 'the better robustness of the optimal design, which "
                        "is the only one that remains stable')",
       statement="(beyond the text) The optimal SIMO design is the most robust of Table 4.2 "
                 "over the whole f axis: its certified stable interval around f = 1 contains "
                 "those of the SISO and the SIMO (0.2, 0.4) designs",
       group="robust Table 4.2 designs")
def check_table42_ranking(ctx):
    ok, rows = _ranking(("4.2-optimal",), ("4.2-siso", "4.2-arbitrary"))
    vacuous = all(stable_interval_around(frequency_intervals(k)) is None
                  for k in ("4.2-siso", "4.2-arbitrary"))
    return Outcome(_ranking_verdict(ok, vacuous), _NOT_PRINTED,
                   "; ".join(rows) + "; " + "; ".join(
                       f"{design(k).label}: {_summary(frequency_intervals(k))}" for k in _T42),
                   "interval containment decided on the certified enclosures of the endpoints"
                   + ("; it holds vacuously: the SISO and SIMO (0.2, 0.4) designs (as "
                      "reconstructed in ch4.table4.2) are unstable on the whole range, the "
                      "nominal f = 1 included (spillover into the undamped residual modes), so "
                      "in the reconstruction they do not 'become' unstable under the 35 % drop"
                      if vacuous else ""))
