"""The dissertation's printed data, typed once: plants, compensators and tables of [Thesis]_.

Everything here is *as printed* (OCR misprints included where the claims
decide them); the claims compare these values with what the methods compute.
Each entry names the line of the thesis file it was typed from.

Numbers are kept as the printed **strings** (``".60"`` has two digits,
``float(".60")`` one), so that :mod:`flexsym.claims.compare` can count the
digits; every container also gives the values as floats or complex numbers.
Poles are printed as one member of each conjugate pair: ``(re, im)`` string
pairs, ``im`` None for a real pole.  Polynomials are descending coefficient
lists in s.

The printed *equations* of the text (the SymPy comparison targets of the
derivations) are built here too: (2.4), (2.9)–(2.14) (:func:`hamilton_equations`),
(2.17), (2.18) and Φ_i (:func:`mode_shape`, :func:`characteristic`, :func:`Phi_closed_form`),
(2.20)–(2.21) (:func:`model_matrices`), (3.8)–(3.15) and Lemma 3.1
(:func:`an`, :func:`dn`, :func:`recursion`, :func:`reversed_form`, :func:`lemma31`),
the block matrix (2.32) (:func:`augmented_system`), the departure angles of
Lemmas 3.3–3.5 and Theorem 3.3 (:func:`departure_angles`), the closed form (3.27)
of λ₀ (:func:`lambda0_closed_form`) and (4.9)–(4.11) of Theorem 4.2 (:func:`theorem_4_2`).

References
----------
.. [Thesis] ``shared/seeds/000_42def49a44f32580.txt``.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

if TYPE_CHECKING:
    import sympy as sp
else:
    class _LazySympy:
        """``sympy``, imported on first use: the printed *data* load without SymPy (so the
        command line, which imports them, starts fast); only the equation builders use it."""

        def __getattr__(self, name: str):
            import sympy

            return getattr(sympy, name)

    sp = _LazySympy()

__all__ = [
    "ReducedModel", "Poles", "MinimaxCompensator", "LeadLag",
    "BEAM_LENGTH_FT", "P4_EXAMPLE_3_3", "P4_EXAMPLE_3_4",
    "K_VALUES", "K_VALUES_LINE", "K1_BOUND", "K1_BOUND_LINE",
    "TABLE_3_1", "TABLE_3_2", "TABLE_3_3_MINIMAX", "TABLE_3_3_STATESPACE", "TABLE_3_4",
    "TABLE_3_5_MINIMAX", "TABLE_3_5_STATESPACE", "EXAMPLE_3_5_H", "EXAMPLE_3_5_X",
    "TABLE_3_6_NOMINAL", "TABLE_3_6_PERTURBED", "EXAMPLE_4_2", "TABLE_4_1", "TABLE_4_2",
    "hamilton_equations", "mode_shape", "characteristic", "Phi_closed_form", "model_matrices",
    "an", "dn", "recursion", "reversed_form", "lemma31",
    "augmented_system", "departure_angles", "theorem_4_2", "lambda0_closed_form",
]


# --------------------------------------------------------------------------
# containers
# --------------------------------------------------------------------------


@dataclass(frozen=True)
class ReducedModel:
    """A printed rigid-body + one-mode model P = gain (s² + zero_sq) / (s² (s² + pole_sq)).

    The printed numbers are kept as strings (``text``); ``gain``, ``zero_sq``
    and ``pole_sq`` are their values.
    """

    text: tuple[str, str, str]
    """(gain, zero_sq, pole_sq) as printed."""
    line: int
    """Line of the thesis file where it is printed."""

    @property
    def gain(self) -> float:
        """The printed gain."""
        return float(self.text[0])

    @property
    def zero_sq(self) -> float:
        """The printed ω² of the zero pair."""
        return float(self.text[1])

    @property
    def pole_sq(self) -> float:
        """The printed ω² of the flexible pole pair."""
        return float(self.text[2])

    @property
    def num(self) -> list[float]:
        """Numerator, descending powers of s."""
        return [self.gain, 0.0, self.gain * self.zero_sq]

    @property
    def den(self) -> list[float]:
        """Denominator s²(s² + pole_sq), descending powers of s."""
        return [1.0, 0.0, self.pole_sq, 0.0, 0.0]

    def scaled(self, f: float) -> tuple[list[float], list[float]]:
        """(num, den) with every frequency multiplied by ``f`` (ω² → f²ω², gain kept)."""
        return ([self.gain, 0.0, self.gain * f * f * self.zero_sq],
                [1.0, 0.0, f * f * self.pole_sq, 0.0, 0.0])


@dataclass(frozen=True)
class Poles:
    """A printed list of poles: one member of each conjugate pair, parts as printed."""

    text: tuple[tuple[str, str | None], ...]
    """``(re, im)`` strings; ``im`` None for a real pole."""
    line: int

    @property
    def values(self) -> np.ndarray:
        """The printed poles (upper-half-plane members), complex."""
        return np.array([complex(float(re), float(im) if im is not None else 0.0)
                         for re, im in self.text], dtype=complex)

    def full(self) -> np.ndarray:
        """Every printed pole with its conjugate."""
        v = self.values
        return np.concatenate([v, np.conj(v[v.imag != 0])])

    def __len__(self) -> int:
        return len(self.text)

    def __getitem__(self, k) -> "Poles":
        return Poles(self.text[k] if isinstance(k, slice) else (self.text[k],), self.line)

    def __str__(self) -> str:
        return ", ".join(re if im is None else f"{re} ± j{im}" for re, im in self.text)


@dataclass(frozen=True)
class MinimaxCompensator:
    """A printed minimax compensator (m₁s³+m₂s²+m₃s+m₄)/(s³+n₁s²+n₂s+n₃) and its printed λ."""

    tau: tuple[float, float]
    lam: str
    n: tuple[str, ...]
    m: tuple[str, ...]
    poles: Poles
    """The printed nominal closed-loop poles of its table."""
    line: int

    @property
    def sigma(self) -> np.ndarray:
        """Denominator σ = s³ + n₁s² + n₂s + n₃, descending."""
        return np.r_[1.0, [float(v) for v in self.n]]

    @property
    def rho(self) -> np.ndarray:
        """Numerator ρ = m₁s³ + m₂s² + m₃s + m₄, descending."""
        return np.array([float(v) for v in self.m])

    @property
    def coefficients(self) -> tuple[str, ...]:
        """n₁ … n₃, m₁ … m₄ as printed."""
        return self.n + self.m


@dataclass(frozen=True)
class LeadLag:
    """A printed generalized lead-lag compensator in the parametrisation of (3.41).

    H = K_h (s + Z₁)(s + Z_2)(s + Z_2*)… / ((s + P₁)(s + P_2)(s + P_2*)…):
    ``lead = (Z₁, P₁)``, ``pairs = ((Z_2, P_2), …)``.
    """

    Kh: float
    lead: tuple[float, float]
    pairs: tuple[tuple[complex, complex], ...]
    line: int
    Kh_line: int


# --------------------------------------------------------------------------
# Chapter II
# --------------------------------------------------------------------------

K_VALUES = {1: "1.87", 2: "4.69", 3: "7.85"}
"""k_1, k_2, k_3 of §2.1.1, text after (2.18)."""
K_VALUES_LINE = 209

# --------------------------------------------------------------------------
# Chapter III
# --------------------------------------------------------------------------

K1_BOUND = "1.54"
"""The printed upper bound of 0 ≤ K_1 ≤ 1.54, proof of Theorem 3.1 part 2."""
K1_BOUND_LINE = 564

BEAM_LENGTH_FT = 3.0
"""L = 3 ft, Example 3.3 (line 865)."""

P4_EXAMPLE_3_3 = ReducedModel(("0.0121", "6.67", "17.24"), line=867)
"""Collocated design ROM of Example 3.3: P_4 = 0.0121 (s² + 6.67)/(s²(s² + 17.24))."""

P4_EXAMPLE_3_4 = ReducedModel(("0.16", "88.66", "69.38"), line=881)
"""Noncollocated design ROM of Example 3.4: P_4 = 0.16 (s² + 88.66)/(s²(s² + 69.38))."""

TABLE_3_1: dict[str, Any] = {
    "line": 904,
    "tau": (1.0, 1.0),
    "starts": ((0.7, 0.4, 0.7, 3.0), (-20.0, 20.0, 10.0, 20.0)),
    "direct": {"theta2": "-.68", "xi1": "-.21", "xi2": ".67", "lambda": "1.02"},
    "param": {"n1": "2.34", "m1": "2.18", "m2": ".98", "lambda": "2.34"},
}
"""Table 3.1 (Example 3.2, G = 1/s²): starting points and the printed numerical solutions."""

TABLE_3_2 = {
    (1.6, 0.04): MinimaxCompensator(
        (1.6, 0.04), ".025", ("16.16", "30.14", "147.54"), ("6319.1", "13431", "69445", "28834"),
        Poles(((("-.62", None)), ("-.63", "2.89"), ("-3.73", "2.1"), ("-2.54", "3.71"),
               ("-.66", "23.24"), ("-.14", "55.44"), ("-.043", "102.9"), ("-.027", "169.4")), 922),
        line=922),
    (0.5, 0.1): MinimaxCompensator(
        (0.5, 0.1), ".025", ("9.84", "8.88", "62.25"), ("2445.6", "-1594.9", "18323", "12616"),
        Poles((("-1.86", None), ("-2.33", "1.45"), ("-.29", "2.47"), ("-1.09", "3.12"),
               ("-.22", "22.6"), ("-.04", "55.1"), ("-.012", "102.7"), ("-.008", "169.2")), 922),
        line=922),
}
"""Table 3.2 (Example 3.3, x_j = 0): minimax compensators, nominal 12th-order closed-loop poles."""

TABLE_3_3_MINIMAX = Poles((("-.61", None), ("-.6", "1.75"), ("-.97", "3.15"), ("-4.64", "4.23"),
                           ("-1.1", "16.8"), ("-.27", "39.2"), ("-.09", "72.3"),
                           ("-.055", "118.8")), 928)
"""Table 3.3, minimax column (τ₁ = 1.6, τ₂ = .04), 30 % decrease of all modal frequencies."""

TABLE_3_3_STATESPACE = Poles((("-.508", None), ("-9.66", None), ("-.36", ".55"), ("+.36", "1.76"),
                              ("-3.84", "4.26"), ("+.08", "15.88"), ("+.06", "38.47"),
                              ("+.02", "71.8"), ("+.01", "118.4")), 928)
"""Table 3.3, "state-space design" column."""

TABLE_3_4 = {
    (1.5, 0.08): MinimaxCompensator(
        (1.5, 0.08), ".032", ("24.01", "513.5", "-353.4"), ("-1975.9", "3089.1", "1220.7", "347.2"),
        Poles((("-.5", None), ("-1.52", ".31"), ("-1.75", "6.24"), ("-7.46", "5.68"),
               ("-.83", "53.86"), ("-.14", "146.9"), ("-.034", "286.7"), ("-.008", "473.5")), 955),
        line=955),
    (0.5, 0.07): MinimaxCompensator(
        (0.5, 0.07), ".117", ("19.5", "290.2", "-666"), ("-960.6", "4732.6", "2465.3", "1604.9"),
        Poles((("-1.17", None), ("-1.45", "2.18"), ("-1.1", "6.6"), ("-6.1", "4.7"),
               ("-.4", "53.02"), ("-.07", "146"), ("-.016", "286.5"), ("-.004", "473.4")), 955),
        line=955),
}
"""Table 3.4 (Example 3.4, plant of Fig. 3.15): compensators and nominal closed-loop poles."""

TABLE_3_5_MINIMAX = Poles((("-.5", None), ("-1.3", ".5"), ("-.06", "4.13"), ("-8.5", "7.6"),
                           ("-1.5", "38.6"), ("-.29", "103.4"), ("-.07", "201"),
                           ("-.017", "331.6")), 962)
"""Table 3.5, minimax column (header: τ₁ = 1.5, τ₂ = .08), 30 % frequency decrease."""

TABLE_3_5_STATESPACE = Poles((("-.44", None), ("-5.79", None), ("-.39", ".46"), ("+.17", "2.55"),
                              ("-2.09", "6.64"), ("-.06", "39.1"), ("-.008", "109.6"),
                              ("-.001", "214.7"), ("-.0005", "354")), 962)
"""Table 3.5, state-space column."""

EXAMPLE_3_5_H = LeadLag(Kh=1e5, lead=(0.2, 100.0), pairs=((-250 + 100j, 250 + 100j),),
                        line=1242, Kh_line=1244)
"""Example 3.5: H = K_h (s + .2)(s − 250 + j100)(s − 250 − j100)/((s + 100)(s + 250 ± j100)),
K_h = 100000."""

EXAMPLE_3_5_X = 0.5
"""Sensor position of Example 3.5, x_j = 0.5 ft (Fig. 3.16, Table 3.6, line 1294)."""

TABLE_3_6_NOMINAL = Poles((("-.209", None), ("-.47", "2.69"), ("-4.1", "21.6"), ("-30.1", "5.9"),
                           ("-.33", "55.6"), ("-1.1", "101.3"), ("-3.4", "169.5"),
                           ("-260.5", "106.9")), 1299)
"""Table 3.6, nominal evaluation model (K_h = 100000)."""

TABLE_3_6_PERTURBED = Poles((("-.24", ".2"), ("-.32", "3.1"), ("-.28", "16.8"), ("-.03", "41.2"),
                             ("-.02", "76.8"), ("-95.8", None), ("-.34", "126.6"),
                             ("-250.8", "100.5")), 1299)
"""Table 3.6, 25 % decrease in the frequency modes."""

# --------------------------------------------------------------------------
# Chapter IV
# --------------------------------------------------------------------------

EXAMPLE_4_2: dict[str, Any] = {
    "line": 1481,
    "S_arbitrary": (0.2, 0.4),
    "S_optimal": (3.0, 0.0),
    "kappa_initial": "2541.4",
    "kappa_optimal": "18.54",
    "drop": 0.35,          # "lowered by 35%", line 1483
}
"""§4.2: arbitrary and optimal sensor positions (ft) and the printed condition numbers."""

TABLE_4_1 = Poles((("-1.03", None), ("-1.35", None), ("-2.36", None), ("-3.445", None),
                   ("-.976", "1.02"), ("-3.07", "3.186"), ("-.46", "23.06"), ("-.103", "55.32"),
                   ("-.029", "102.8"), ("-.02", "169.35")), 1491)
"""Table 4.1 (nominal closed loop); "- .3.07" of the OCR read as -3.07."""

TABLE_4_2 = {
    "SISO collocated": Poles((("-.488", None), ("-9.946", None), ("-.327", ".539"),
                              ("+.453", "1.68"), ("-3.81", "4.31"), ("+.055", "14.82"),
                              ("+.064", "35.73"), ("+.023", "66.68"), ("+.014", "109.9")), 1517),
    "SIMO x=(0.2, 0.4)": Poles((("-.49", None), ("-9.71", None), ("-.328", ".54"),
                                ("+.451", "1.68"), ("-3.89", "4.33"), ("+.045", "14.81"),
                                ("+.053", "35.73"), ("+.016", "66.68"), ("+.007", "109.9")), 1517),
    "SIMO optimal x=(3, 0)": Poles((("-.802", None), ("-3.27", None), ("-.812", ".442"),
                                    ("-.0163", "1.414"), ("-4.64", "4.005"), ("-.89", "15.49"),
                                    ("-.237", "36.3"), ("-.068", "67.06"), ("-.047", "110.3")),
                                   1517),
}
"""Table 4.2: the three designs under a 35 % drop of every modal frequency."""


# --------------------------------------------------------------------------
# printed equations (SymPy builders; comparison targets of the derivations)
# --------------------------------------------------------------------------


def hamilton_equations(uniform: bool = False) -> dict[str, Any]:
    """The equations of §2.1.1 as printed: (2.4) at line 143, (2.9)–(2.14) at lines 163–189.

    Keys ``"2.10"``, ``"2.11"``: right-hand sides of δ∫T dt and δ∫V dt;
    ``"2.12"``, ``"2.13"``, ``"2.14"``: left-hand sides of ``... = 0``;
    ``"bc_L"``: the x = L conditions ``w_xx(t, L), w_xxx(t, L)`` of (2.4);
    ``"2.9"``: the printed condition ``δv(t0) = δv(t1)`` as an ``Eq``.
    With ``uniform=True`` the same text with constant rho and EI.  The symbols
    are those of :func:`flexsym.hamilton.beam_symbols`.
    """
    from ..hamilton import beam_symbols

    s = beam_symbols(uniform)
    t, x, L, t0, t1 = s.t, s.x, s.L, s.t0, s.t1

    def at(expr, var, value):
        return expr.subs(var, value)

    dv = s.dz + s.dw                          # v = z + w, so δv = δz + δw
    acc = s.z.diff(t, 2) + s.w.diff(t, 2)     # d²z/dt² + ∂²w/∂t²
    bending = sp.Derivative(s.EI * s.w.diff(x, 2), (x, 2))
    tx = ((x, 0, L), (t, t0, t1))
    return {
        "2.9": sp.Eq(at(s.dv, t, t0), at(s.dv, t, t1)),
        "2.10": -sp.Integral(s.rho * (s.z + s.w).diff(t, 2) * dv, *tx),
        "2.11": sp.Integral(bending * s.dw, *tx),
        "2.12": sp.Integral((sp.Integral(s.rho * acc, (x, 0, L)) - s.f) * s.dz, (t, t0, t1))
        + sp.Integral((s.rho * acc + bending) * s.dw, *tx),
        "2.13": sp.Integral(s.rho * acc, (x, 0, L)) - s.f,
        "2.14": s.rho * acc + bending,
        "bc_L": [sp.Subs(s.w.diff(x, n), x, L) for n in (2, 3)],   # w_xx(t, L), w_xxx(t, L)
    }


def _xLk() -> tuple[sp.Symbol, sp.Symbol, sp.Symbol]:
    """The symbols x, L, k (positive) of flexsym.modes."""
    return sp.symbols("x L k", positive=True)


def mode_shape() -> sp.Expr:
    """Eq. (2.17) as printed (line 203), in the symbols x, L, k (positive) of flexsym.modes."""
    x, L, k = _xLk()
    return (sp.cosh(k * x) - sp.cos(k * x)) - (sp.cosh(k * L) + sp.cos(k * L)) / (
        sp.sinh(k * L) + sp.sin(k * L)) * (sp.sinh(k * x) - sp.sin(k * x))


def characteristic() -> sp.Expr:
    """Eq. (2.18) as printed (line 207): cos kL cosh kL + 1 (= 0)."""
    _x, L, k = _xLk()
    return sp.cos(k * L) * sp.cosh(k * L) + 1


def Phi_closed_form() -> sp.Expr:
    """Φ_i as printed in the proof of Theorem 3.1 (line 554).

    2(cosh kL + cos kL)/(kL(sinh kL + sin kL)).
    """
    _x, L, k = _xLk()
    return 2 * (sp.cosh(k * L) + sp.cos(k * L)) / (k * L * (sp.sinh(k * L) + sp.sin(k * L)))


def model_matrices(n: int) -> tuple[sp.Matrix, sp.Matrix, sp.Matrix]:
    """M, K, F of (2.20)–(2.21) as printed (lines 221–227), truncated to n modes.

    Symbols ``Phi1…`` and ``omega1…`` (positive), as in
    :func:`flexsym.model.derive_model_matrices`.
    """
    n = _mode_number(n)
    Ph = sp.symbols(f"Phi1:{n + 1}")
    w = sp.symbols(f"omega1:{n + 1}", positive=True)
    M = sp.eye(n + 1)
    for i in range(n):
        M[0, i + 1] = M[i + 1, 0] = Ph[i]
    K = sp.diag(0, *[wi**2 for wi in w])
    F = sp.Matrix([1] + [0] * n)
    return M, K, F


def _mode_number(n) -> int:
    from .. import _validate

    return _validate.mode_number(n, "n")


def _prod(factors) -> sp.Expr:
    return sp.Mul(*factors)


def an(n: int) -> sp.Expr:
    """a_n(λ) as printed in (3.8)/(3.14) (lines 544, 623), with K_i = Φ_iφ_i.

    Π(λ + ω_i²) − Σ_i K_i λ Π_{j≠i}(λ + ω_j²); for n = 1 this is (3.9).  Left
    unexpanded; symbols of :func:`flexsym.numerator.numerator_symbols`.
    """
    from ..numerator import numerator_symbols

    s = numerator_symbols(n)
    w2 = [w**2 for w in s.omega]
    return (_prod(s.lam + c for c in w2)
            - sum(k * s.lam * _prod(s.lam + c for j, c in enumerate(w2) if j != i)
                  for i, k in enumerate(s.K)))


def dn(n: int) -> sp.Expr:
    """d_n(λ) = Π(λ + ω_i²) − λ Σ Φ_i² Π_{j≠i}(λ + ω_j²): (3.8) with φ_i → Φ_i.

    Not printed as such (§3.1.1 states only that the poles are invariant); it is the
    printed a_n read for the collocated 'fictitious' output φ_i = Φ_i.
    """
    from ..numerator import numerator_symbols

    s = numerator_symbols(n)
    return an(n).subs(dict(zip(s.phi, s.Phi)), simultaneous=True)


def recursion(n: int, a_n: sp.Expr | None = None, *, gain_index: int | None = None) -> sp.Expr:
    """a_{n+1}(λ) by the recursion (3.13) (line 610; n = 1 is (3.10), line 580).

    (λ + ω_{n+1}²) a_n(λ) − K_{n+1} λ Π_{i≤n}(λ + ω_i²).

    Parameters
    ----------
    n : int
        Number of modes of ``a_n``.
    a_n : sympy.Expr, optional
        The a_n to recurse from (default :func:`an`).
    gain_index : int, optional
        1-based index of the gain K used in the last term; default n + 1 as in
        (3.13).  Only for negative checks (e.g. the K_n of Fig. 3.6's caption).
    """
    from ..numerator import numerator_symbols

    n = _mode_number(n)
    s = numerator_symbols(n + 1)
    if gain_index is None:
        g = n + 1
    else:
        from .. import _validate

        g = _validate.mode_number(gain_index, "gain_index")
    if g > n + 1:
        raise ValueError(f"gain_index must be <= n + 1 = {n + 1}, got {g}")
    a = an(n) if a_n is None else a_n
    w2 = [w**2 for w in s.omega]
    return (s.lam + w2[n]) * a - s.K[g - 1] * s.lam * _prod(s.lam + c for c in w2[:n])


def reversed_form(n: int, *, exponent: int | None = None, sign: int = -1
                  ) -> tuple[sp.Expr, sp.Expr]:
    """(3.15) as printed (line 627): a_n(α) = α^{-n} Ψ(α) with α = 1/λ.

    Ψ(α) = Π(1 + αω_i²) − Σ K_i Π_{j≠i}(1 + αω_j²).

    Parameters
    ----------
    n : int
    exponent : int, optional
        The power of α in front of Ψ (default −n, as printed).  Only for negative checks.
    sign : {-1, +1}
        Sign of the sum in Ψ (default −1, as printed).  Only for negative checks.

    Returns
    -------
    (a_n_of_alpha, Psi) : tuple of sympy.Expr
    """
    from ..numerator import numerator_symbols

    s = numerator_symbols(n)
    if sign not in (-1, 1):
        raise ValueError(f"sign must be -1 or +1, got {sign!r}")
    e = -n if exponent is None else int(exponent)
    w2 = [w**2 for w in s.omega]
    a = s.alpha
    Psi = (_prod(1 + a * c for c in w2)
           + sign * sum(k * _prod(1 + a * c for j, c in enumerate(w2) if j != i)
                        for i, k in enumerate(s.K)))
    return a**e * Psi, Psi


def lemma31(n: int, *, product: bool = False) -> tuple[sp.Expr, sp.Expr]:
    """Numerator and denominator (in s) of Lemma 3.1 as printed (line 511).

    As printed, P = k Σ(s² + ω_i²) / (s² Σ(s² + p_i²)); with ``product=True``
    the Σ are read as Π.  Symbols k and p1…pn are introduced here.
    """
    from ..numerator import numerator_symbols

    sy = numerator_symbols(n)
    k = sp.Symbol("k", real=True)
    p = sp.symbols(f"p1:{n + 1}", positive=True)
    red = _prod if product else (lambda it: sp.Add(*it))
    num = k * red(sy.s**2 + w**2 for w in sy.omega)
    den = sy.s**2 * red(sy.s**2 + q**2 for q in p)
    return num, den


def lambda0_closed_form(tau1: float | None = None, tau2: float | None = None):
    """(3.27) as printed (line 769): λ₀ = τ₁²τ₂⁴/(τ₁² + τ₁⁴τ₂⁴), in the symbols tau1, tau2.

    With ``tau1`` and ``tau2`` given, its value (float).  The claim
    ``ch3.minimax.lambda0`` compares it with λ₀ of (3.24) computed by
    :func:`flexsym.minimax.lambda0`.
    """
    t1, t2 = sp.symbols("tau1 tau2", positive=True)
    expr = t1**2 * t2**4 / (t1**2 + t1**4 * t2**4)
    if tau1 is None and tau2 is None:
        return expr
    return float(expr.subs({t1: tau1, t2: tau2}))


def augmented_system() -> dict[str, Any]:
    """(2.32) as printed (line 321): (x̄̇_n, ẋ_r, ė_n) = blocks · (x_n, x_r, e_n).

    ``"blocks"``: the 3×3 block matrix in the non-commutative symbols of
    :func:`flexsym.spillover.derive_augmented_system` (``A B K L_n C C_r A_r B_r``;
    the printed K_n is ``K``); ``"control_spillover"`` and
    ``"measurement_spillover"``: the blocks the text names after (2.32) (line 323),
    B_r K_n and L_n C_r.
    """
    A, B, K, L, C, Cr, Ar, Br = sp.symbols("A B K L_n C C_r A_r B_r", commutative=False)
    blocks = sp.Matrix([[A - B * K, 0, -B * K],
                        [-Br * K, Ar, -Br * K],
                        [0, L * Cr, A - L * C]])
    return {"blocks": blocks, "control_spillover": Br * K, "measurement_spillover": L * Cr}


def departure_angles() -> dict[str, sp.Expr]:
    """The departure angles x^k, x^i of Theorem 3.3 and Lemmas 3.3–3.5 as printed.

    Keys and the thesis lines:

    * ``"Theorem 3.3, j even"``: π/2 + Σθ − Σα (line 1174), ``"Theorem 3.3, j odd"``:
      −π/2 + Σθ − Σα (line 1184), in the real symbols ``Sigma_theta``, ``Sigma_alpha``
      (θ_i^k: phases of the compensator zeros Z_i^c, α_i^k of its poles P_i^c seen from
      the plant pole, line 1136);
    * ``"Lemma 3.3 (theta = pole phase, alpha = zero phase)"``: θ − α + π/2 (line 1030)
      with "θ and α the phases of the pole and the zero of the lead" (line 1032);
    * ``"Lemma 3.4"``: π/2 + (α − θ) + (α* − θ*) (line 1066) and ``"Lemma 3.5"``:
      −π/2 − (α − θ) − (α* − θ*) (line 1098), α, α*, θ, θ* the phases of Z, Z*, P, P*
      (lines 1068, 1100).

    The lemmas' symbols are the real ``theta alpha theta^* alpha^*``.
    """
    St, Sa = sp.symbols("Sigma_theta Sigma_alpha", real=True)
    th, al, ths, als = sp.symbols("theta alpha theta^* alpha^*", real=True)
    return {
        "Theorem 3.3, j even": sp.pi / 2 + St - Sa,
        "Theorem 3.3, j odd": -sp.pi / 2 + St - Sa,
        "Lemma 3.3 (theta = pole phase, alpha = zero phase)": th - al + sp.pi / 2,
        "Lemma 3.4": sp.pi / 2 + (al - th) + (als - ths),
        "Lemma 3.5": -sp.pi / 2 - (al - th) - (als - ths),
    }


def theorem_4_2(n: int, m: int) -> dict[str, Any]:
    """(4.9), (4.10), (4.11) as printed (lines 1433, 1441, 1449), for one eigenvalue λ_i.

    In the explicit entries of :func:`flexsym.placement.derive_theorem_4_2`: G = Ψ_i C^t
    an n × m matrix of real symbols ``g{i}{j}``, u_i = (``u0`` …), q_i = (``q0`` …), so that
    C Ψ_i^t Ψ_i C^t = G^t G.  The printed "+ n" of (4.9) and (4.11) is Σ_i q_i^t q_i of the
    orthonormal set Q (line 1411), read per eigenvalue as q_i^t q_i.

    Returns
    -------
    dict
        ``"4.9"``: u^t G^t G u − 2 q^t G u + q^t q; ``"4.10"``: [G^t G]⁻¹ G^t q (m × 1
        Matrix); ``"4.11"``: −q^t G [G^t G]⁻¹ G^t q + q^t q.
    """
    from .. import _validate

    n, m = _validate.mode_number(n, "n"), _validate.mode_number(m, "m")
    g = sp.Matrix(n, m, lambda i, j: sp.Symbol(f"g{i}{j}", real=True))
    u = sp.Matrix(m, 1, lambda i, j: sp.Symbol(f"u{i}", real=True))
    q = sp.Matrix(n, 1, lambda i, j: sp.Symbol(f"q{i}", real=True))
    GtG = g.T * g
    qq = (q.T * q)[0, 0]
    return {
        "4.9": (u.T * GtG * u - 2 * q.T * g * u)[0, 0] + qq,
        "4.10": GtG.inv() * g.T * q,
        "4.11": -(q.T * g * GtG.inv() * g.T * q)[0, 0] + qq,
    }
