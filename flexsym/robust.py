"""Certified robust stability: stability intervals and maps over uncertain parameters, margins.

The dissertation ([Thesis]_) tests robustness at single points: one 30 % drop of
all modal frequencies (Table 3.3), one 25 % drop (Table 3.6), one 35 % drop
(Table 4.2).  This module answers *how far* a closed loop can be perturbed, with a
certificate, and computes its stability margins with certified enclosures.

The object of study is the characteristic polynomial of a SISO loop under unity
negative feedback, ``χ(s; p) = d_P d_C + n_P n_C``, whose coefficients depend on one or
two real parameters p.  A :class:`CharacteristicFamily` holds that dependence:

* :func:`polynomial_family` — coefficients given explicitly as polynomials in p;
* :func:`loop_family` — a plant (python-control ``TransferFunction``/``StateSpace``, a
  ``(num, den)`` pair or a :class:`flexsym.model.BeamModel` with a sensor position) and a
  controller, with the loop gain ``"k"`` (``χ = d_P d_C + k n_P n_C``) and/or the scale
  ``"f"`` of all modal frequencies (ω_i → f ω_i) as parameters;
* :func:`callable_family` — any function p ↦ coefficient enclosures (ball arithmetic).

The methods:

* :func:`stability_intervals` — over p ∈ [a, b], every p where the loop changes
  stability as a certified enclosure, and the stable and unstable intervals;
* :func:`stability_map` — over a box of two parameters, boxes proved stable, proved
  unstable, or undecided at the requested resolution;
* :func:`margins` — gain, phase, delay and modulus margins and ‖S‖∞, ‖T‖∞, each as a
  :class:`Bound` (lower, upper) refined to a requested relative tolerance;
* :func:`routh_count` — the certified number of right-half-plane roots of one polynomial.

What the certificates rest on
-----------------------------
*Continuity of the roots.*  On an interval of p where the leading coefficient
a_n(p) does not vanish, the roots of χ(·; p) move continuously, so the number of
right-half-plane roots can change only where a root lies on the imaginary axis:
at s = 0, i.e. a₀(p) = 0, or at a pair ±jω, ω > 0, which makes the Hurwitz
determinant Δ_{n−1}(p) vanish by Orlando's formula
``Δ_{n−1} = (−1)^{n(n−1)/2} a_n^{n−1} Π_{i<j}(s_i + s_j)`` [Gantmacher]_ (XV, §7).
The zeros of a_n, a₀ and Δ_{n−1} in [a, b] are isolated in ball arithmetic
(python-flint): exactly (``fmpq_poly.complex_roots``, real roots certified real)
when the data are exact rationals (every float64 coefficient of a python-control
object is one), otherwise by subdivision with Taylor-form range enclosures — a
bracket holds a root when the function changes sign on it (certified ball signs),
exactly one simple root when moreover the derivative's enclosure excludes 0.
Between brackets the stability is proved at one interior point by the Routh
array in exact or ball arithmetic: when no entry of its first column contains 0
the number of sign changes *is* the number of right-half-plane roots and no root
lies on the axis.

*Where stability changes.*  A bracket separating a stable from an unstable
interval contains a stability boundary (whatever the certificate of the bracket).
A certified zero of a₀ or Δ_{n−1} between two stable intervals is a point with a
root on the imaginary axis (if s_i + s_j = 0 with both roots in the closed left
half-plane, both lie on the axis), so the stable intervals are open and separated
there.  A zero of a_n (degree drop: roots escape through infinity, an ill-posed
loop 1 + k D_P D_C = 0) is never counted as stable and is reported.

References
----------
.. [Thesis] ``shared/seeds/000_42def49a44f32580.txt``.
.. [Gantmacher] F. R. Gantmacher, *The Theory of Matrices*, vol. 2, Chelsea 1959,
   ch. XV (Routh–Hurwitz, Orlando's formula, Liénard–Chipart).
"""
from __future__ import annotations

import math
import sys
from collections.abc import Callable, Sequence
from dataclasses import dataclass, fields
from fractions import Fraction
from itertools import pairwise
from numbers import Integral, Rational, Real
from sys import modules as sys_modules
from typing import Any, NamedTuple

import numpy as np

from . import _validate
from .errors import AssumptionError, CertificationError

__all__ = [
    "DROP",
    "ZERO",
    "PAIR",
    "CharacteristicFamily",
    "polynomial_family",
    "loop_family",
    "callable_family",
    "matrix_family",
    "observer_family",
    "routh_count",
    "StabilityInterval",
    "StabilityBoundary",
    "StabilityIntervals",
    "stability_intervals",
    "MapBox",
    "StabilityMap",
    "stability_map",
    "Bound",
    "Margins",
    "margins",
]

DROP = "degree drop (a_n = 0)"
"""Kind of a boundary where the leading coefficient vanishes (roots escape through ∞)."""
ZERO = "real root at s = 0 (a_0 = 0)"
"""Kind of a boundary where a real root passes through the origin."""
PAIR = "pair s_i + s_j = 0 (Δ_{n-1} = 0)"
"""Kind of a boundary where the Hurwitz determinant Δ_{n−1} vanishes (a pair ±jω crosses)."""

_MAX_PREC = 1 << 14


# --------------------------------------------------------------------------
# exact and ball numbers
# --------------------------------------------------------------------------
def _flint():
    import flint

    return flint


def _q(value: Any, name: str):
    """``value`` as an exact ``fmpq`` (int, float, Fraction, str, numpy, mpmath, SymPy
    rational), or the arb ball itself; anything else (NaN, ∞, complex) is a ValueError."""
    flint = _flint()
    if isinstance(value, (flint.fmpq, flint.arb)):
        if isinstance(value, flint.arb) and not value.is_finite():
            raise ValueError(f"{name} must be finite, got {value}")
        return value
    if isinstance(value, flint.fmpz):
        return flint.fmpq(value)
    if isinstance(value, (bool, np.bool_)):
        raise ValueError(f"{name} must be a real number, got {value!r}")
    if isinstance(value, str):
        try:
            fr = Fraction(value.strip())
        except (ValueError, ZeroDivisionError) as exc:
            raise ValueError(f"{name} must be a decimal or rational string, got {value!r}") from exc
        return flint.fmpq(fr.numerator, fr.denominator)
    if isinstance(value, (Integral, np.integer)):
        return flint.fmpq(int(value))
    if isinstance(value, Rational):
        return flint.fmpq(int(value.numerator), int(value.denominator))
    if isinstance(value, (float, np.floating)):
        v = float(value)
        if not math.isfinite(v):
            raise ValueError(f"{name} must be finite, got {value!r}")
        fr = Fraction(v)
        return flint.fmpq(fr.numerator, fr.denominator)
    sympy = sys.modules.get("sympy")
    if sympy is not None and isinstance(value, sympy.Basic):
        if value.is_Rational:
            return flint.fmpq(int(value.p), int(value.q))
        raise ValueError(f"{name} must be a rational SymPy number, got {value!r}")
    mpmath = sys.modules.get("mpmath")
    if mpmath is not None and isinstance(value, mpmath.mpf):
        if not mpmath.isfinite(value):
            raise ValueError(f"{name} must be finite, got {value!r}")
        sgn, man, exp, _bc = value._mpf_
        mag = flint.fmpq(int(man)) * (flint.fmpq(2) ** int(exp) if exp >= 0
                                      else flint.fmpq(1, 2 ** int(-exp)))
        return -mag if sgn else mag
    if isinstance(value, Real):
        v = float(value)
        if not math.isfinite(v):
            raise ValueError(f"{name} must be finite, got {value!r}")
        fr = Fraction(v)
        return flint.fmpq(fr.numerator, fr.denominator)
    raise ValueError(f"{name} must be a real number, got {value!r}")


def _is_exact_value(c) -> bool:
    return isinstance(c, _flint().fmpq)


def _is_zero(c) -> bool:
    """Exactly zero (an fmpq 0 or an exact arb 0)."""
    flint = _flint()
    if isinstance(c, flint.fmpq):
        return c == 0
    return c.is_zero()


def _ball(x, prec: int):
    """An arb ball containing the exact rational (or ball) ``x``."""
    flint = _flint()
    with flint.ctx.workprec(prec):
        if isinstance(x, flint.arb):
            return +x
        return flint.arb(x)


def _hull(lo, hi, prec: int):
    """The arb ball containing [lo, hi] (exact rationals or balls)."""
    with _flint().ctx.workprec(prec):
        return _ball(lo, prec).union(_ball(hi, prec))


def _exact_from_arf(a):
    """An arf (or exact arb) as an exact fmpq."""
    flint = _flint()
    man, exp = a.man_exp()
    man, exp = int(man), int(exp)
    return flint.fmpq(man * 2**exp) if exp >= 0 else flint.fmpq(man, 2 ** (-exp))


def _lower(b):
    """Exact fmpq lower bound of an arb ball."""
    return _exact_from_arf(b.lower().mid())


def _upper(b):
    return _exact_from_arf(b.upper().mid())


def _sgn(v) -> int | None:
    """Certified sign of an arb or fmpq: 1, −1, 0 (exactly zero) or None (undecided)."""
    flint = _flint()
    if isinstance(v, flint.fmpq):
        return (v > 0) - (v < 0)
    if v > 0:
        return 1
    if v < 0:
        return -1
    if v.is_zero():
        return 0
    return None


def _float_down(x) -> float:
    """A float64 lower bound of the arb ball ``x`` (rounded outward)."""
    lo = x.lower()
    v = float(lo)
    if v > lo:
        v = math.nextafter(v, -math.inf)
    return v


def _float_up(x) -> float:
    """A float64 upper bound of the arb ball ``x`` (rounded outward)."""
    hi = x.upper()
    v = float(hi)
    if v < hi:
        v = math.nextafter(v, math.inf)
    return v


def _decimal(x, digits: int = 17) -> str:
    """The midpoint of a ball as a decimal string."""
    return x.mid().str(digits, radius=False)


def _simple_point(x, y):
    """A rational with a short binary expansion in the middle half of (x, y), x < y (fmpq)."""
    flint = _flint()
    w = y - x
    lo, hi = x + w / 4, y - w / 4
    m = (x + y) / 2
    for k in range(-64, 4000):
        scale = flint.fmpq(2) ** k if k >= 0 else flint.fmpq(1, 2 ** (-k))
        c = flint.fmpq(int((m * scale).floor())) / scale
        for cand in (c, c + 1 / scale):
            if lo <= cand <= hi:
                return cand
    return m  # pragma: no cover - the loop always finds one


# --------------------------------------------------------------------------
# pickling of results holding arb balls (flint's arb has no pickle support)
# --------------------------------------------------------------------------
def _encode(v):
    flint = _flint()
    if isinstance(v, flint.arb):
        m, e = v.mid().man_exp()
        r, f = v.rad().man_exp()
        return ("__arb__", int(m), int(e), int(r), int(f))
    if isinstance(v, tuple) and not hasattr(v, "_fields"):
        return tuple(_encode(w) for w in v)
    if isinstance(v, list):
        return [_encode(w) for w in v]
    return v


def _decode(v):
    flint = _flint()
    if isinstance(v, tuple) and len(v) == 5 and v[0] == "__arb__":
        _, m, e, r, f = v
        with flint.ctx.workprec(max(64, abs(m).bit_length() + 8)):
            mid = flint.arb(m) * _pow2(e) if m else flint.arb(0)
            if not r:
                return mid
            return mid + flint.arb(0, flint.arb(r) * _pow2(f))
    if isinstance(v, tuple) and not hasattr(v, "_fields"):
        return tuple(_decode(w) for w in v)
    if isinstance(v, list):
        return [_decode(w) for w in v]
    return v


def _pow2(e: int):
    flint = _flint()
    return flint.arb(2) ** e if e >= 0 else 1 / flint.arb(2) ** (-e)


def _reduce(self):
    """``__reduce__`` of the result dataclasses holding arb balls: they survive pickle
    (Dask, multiprocessing) although flint's arb has no pickle support."""
    state = tuple(_encode(getattr(self, f.name)) for f in fields(self))
    return (_rebuild, (type(self), state))


def _rebuild(cls, state):
    return cls(*[_decode(v) for v in state])


# --------------------------------------------------------------------------
# sparse polynomials in the parameters: dict {exponent tuple: coefficient}
# --------------------------------------------------------------------------
def _dmul(a: dict, b: dict) -> dict:
    out: dict = {}
    for ea, ca in a.items():
        for eb, cb in b.items():
            e = tuple(x + y for x, y in zip(ea, eb))
            out[e] = out[e] + ca * cb if e in out else ca * cb
    return {e: c for e, c in out.items() if not _is_zero(c)}


def _dadd(a: dict, b: dict) -> dict:
    out = dict(a)
    for e, c in b.items():
        out[e] = out[e] + c if e in out else c
    return {e: c for e, c in out.items() if not _is_zero(c)}


def _smul(a: list, b: list) -> list:
    """Product of two polynomials in s (ascending lists of parameter dicts)."""
    if not a or not b:
        return []
    out = [{} for _ in range(len(a) + len(b) - 1)]
    for i, ca in enumerate(a):
        if not ca:
            continue
        for j, cb in enumerate(b):
            if cb:
                out[i + j] = _dadd(out[i + j], _dmul(ca, cb))
    return out


def _sadd(a: list, b: list) -> list:
    n = max(len(a), len(b))
    out = []
    for i in range(n):
        x = a[i] if i < len(a) else {}
        y = b[i] if i < len(b) else {}
        out.append(_dadd(x, y))
    return out


def _strip(c: list) -> list:
    while c and not c[-1]:
        c = c[:-1]
    return c


def _eval_dict(d: dict, us: tuple):
    """Σ c·Π u_i^{e_i} by Horner in each variable (exact for fmpq inputs, a ball otherwise)."""
    if not d:
        return _flint().fmpq(0)
    if not us:
        return d[()]
    # Horner in the last variable over polynomials in the others
    by_last: dict = {}
    for e, c in d.items():
        by_last.setdefault(e[-1], {})[e[:-1]] = c
    top = max(by_last)
    acc = None
    for k in range(top, -1, -1):
        inner = _eval_dict(by_last[k], us[:-1]) if k in by_last else None
        if acc is None:
            acc = inner
        else:
            acc = acc * us[-1]
            if inner is not None:
                acc = acc + inner
    return acc


# --------------------------------------------------------------------------
# Routh array and Hurwitz determinant (exact or ball arithmetic)
# --------------------------------------------------------------------------
def _routh(desc: Sequence, prec: int = 128) -> int | None:
    """Number of right-half-plane roots of Σ desc[i] s^{n−i}, or None if undecidable.

    The Routh array (Gantmacher, XV §6): if no entry of the first column is 0
    (certified, for balls: the ball excludes 0), the number of sign changes in the
    first column equals the number of roots in the open right half-plane and no root
    lies on the imaginary axis.  ``desc[0]`` must be nonzero.
    """
    with _flint().ctx.workprec(prec):
        return _routh_at(desc)


def _routh_at(desc: Sequence) -> int | None:
    n = len(desc) - 1
    if _sgn(desc[0]) in (None, 0):
        return None
    if n == 0:
        return 0
    zero = desc[0] * 0
    prev = list(desc[0::2])
    cur = list(desc[1::2])
    width = len(prev)
    prev += [zero] * (width - len(prev))
    cur += [zero] * (width - len(cur))
    first = [_sgn(prev[0])]
    for _ in range(n):
        s = _sgn(cur[0])
        if s in (None, 0):
            return None
        first.append(s)
        nxt = [(cur[0] * prev[j + 1] - prev[0] * cur[j + 1]) / cur[0] for j in range(width - 1)]
        nxt.append(zero)
        prev, cur = cur, nxt
    return sum(1 for a, b in pairwise(first) if a != b)


def _hurwitz_entries(desc: Sequence, order: int):
    """The order × order leading block of the Hurwitz matrix H[i][j] = a_{2j−i+1}
    (a_0 = desc[0] the leading coefficient, a_k = 0 outside 0..n)."""
    n = len(desc) - 1
    zero = desc[0] * 0
    return [[desc[2 * j - i + 1] if 0 <= 2 * j - i + 1 <= n else zero for j in range(order)]
            for i in range(order)]


def _hurwitz_det(desc: Sequence, prec: int):
    """Δ_{n−1} of Σ desc[i] s^{n−i} (exact for fmpq input, a ball otherwise)."""
    flint = _flint()
    n = len(desc) - 1
    if n < 2:
        return flint.fmpq(1)
    if all(_is_exact_value(c) for c in desc):
        return flint.fmpq_mat(_hurwitz_entries(desc, n - 1)).det()
    with flint.ctx.workprec(prec):
        balls = [c if isinstance(c, flint.arb) else flint.arb(c) for c in desc]
        return flint.arb_mat(_hurwitz_entries(balls, n - 1)).det()


def routh_count(coefficients: Sequence, prec: int = 128) -> int:
    """The certified number of roots of a real polynomial in the open right half-plane.

    Routh's array (Gantmacher, *The Theory of Matrices*, vol. 2, XV §6) in exact rational
    arithmetic (numbers) or in ball arithmetic (python-flint ``arb``): when no entry of
    its first column can be 0, the number of sign changes of the first column is the
    number of roots with Re s > 0, and no root lies on the imaginary axis.

    Parameters
    ----------
    coefficients : sequence
        Descending coefficients (numpy/python-control order): ints, floats (taken
        exactly), fractions, decimal strings, or ``flint.arb`` balls.  The leading
        one must be nonzero.
    prec : int
        Working precision in bits for ball coefficients.

    Returns
    -------
    int
        The number of roots in Re s > 0 (0: the polynomial is Hurwitz).

    Raises
    ------
    CertificationError
        A first-column entry contains 0: a root may lie on the imaginary axis (or,
        for balls, the precision is insufficient).

    Examples
    --------
    (s − 1)(s + 2)(s² + s + 1) has one root in the right half-plane; compare with the
    roots themselves:

    >>> import numpy as np
    >>> c = np.polymul(np.polymul([1, -1], [1, 2]), [1, 1, 1])
    >>> routh_count(c), int((np.roots(c).real > 0).sum())
    (1, 1)

    s² + 1 has its roots on the axis, which the array detects instead of counting:

    >>> routh_count([1, 0, 1])
    Traceback (most recent call last):
    ...
    flexsym.errors.CertificationError: ...
    """
    prec = _validate.prec(prec, minimum=16)
    cs = [_q(c, f"coefficients[{i}]") for i, c in enumerate(coefficients)]
    if not cs:
        raise ValueError("coefficients must not be empty")
    if _sgn(cs[0]) in (None, 0):
        raise ValueError("the leading coefficient must be nonzero")
    flint = _flint()
    with flint.ctx.workprec(prec):
        exact = all(_is_exact_value(c) for c in cs)
        work = cs if exact else [_ball(c, prec) for c in cs]
        r = _routh(work, prec)
    if r is None:
        raise CertificationError(
            "the Routh array has a first-column entry that cannot be shown nonzero: a root may lie "
            "on the imaginary axis" + ("" if exact else f" (or {prec} bits are not enough)"))
    return r


# --------------------------------------------------------------------------
# the family of characteristic polynomials
# --------------------------------------------------------------------------
class CharacteristicFamily:
    """χ(s; p) = Σ_k c_k(p) s^k, the closed-loop characteristic polynomial over parameters.

    Build one with :func:`polynomial_family`, :func:`loop_family` or
    :func:`callable_family`; :func:`stability_intervals`, :func:`stability_map` and
    :func:`routh_count` analyse it.  A *polynomial* family knows every coefficient
    c_k as a polynomial in its internal variables (exact rationals, or arb balls
    rebuilt at any precision); a *callable* family can only be evaluated, on balls.

    Attributes
    ----------
    parameters : tuple of str
        Names of the parameters (0, 1 or 2).
    squared : tuple of bool
        Per parameter: the coefficients are polynomials in p² (the internal variable
        is u = p², e.g. the frequency scale f of a beam), which halves every degree.
    exact : bool
        All coefficients are exact rationals (certificates in exact arithmetic).
    degree : int
        The nominal degree n in s (the leading coefficient may vanish at some p).
    description : str
        What the family is (plant, controller, parameters), for reports.
    """

    def __init__(self, *, parameters: Sequence[str], squared: Sequence[bool], description: str,
                 builder: Callable[[int], list] | None = None,
                 function: Callable | None = None, degree: int | None = None) -> None:
        self.parameters = tuple(parameters)
        self.squared = tuple(bool(s) for s in squared)
        self.description = description
        self._builder = builder
        self._function = function
        self._cache: dict[int, list] = {}
        self._exact_dicts: list | None = None
        if builder is not None:
            coeffs = self._dicts(64)
            if not coeffs:
                raise AssumptionError("the characteristic polynomial is identically zero")
            self.degree = len(coeffs) - 1
            self.exact = all(_is_exact_value(c) for d in coeffs for c in d.values())
            if self.exact:
                self._exact_dicts = coeffs
        else:
            self.degree = _validate.integer(degree, "degree", minimum=0)
            self.exact = False

    def __repr__(self) -> str:
        return (f"CharacteristicFamily({self.description!r}, parameters={self.parameters}, "
                f"degree={self.degree}, exact={self.exact})")

    @property
    def is_polynomial(self) -> bool:
        """The coefficients are known as polynomials in the parameters (not a callable)."""
        return self._builder is not None

    # -- internal representation -------------------------------------------------
    def _dicts(self, prec: int) -> list:
        """Ascending list (powers of s) of {exponent tuple: coefficient} at ``prec`` bits."""
        if self._exact_dicts is not None:
            return self._exact_dicts
        if prec not in self._cache:
            with _flint().ctx.workprec(prec):
                self._cache[prec] = _strip(self._builder(prec))
        return self._cache[prec]

    def _internal(self, values: Sequence, prec: int) -> tuple:
        """Parameter values (numbers or balls) → internal variables (u = p² where squared)."""
        if len(values) != len(self.parameters):
            raise ValueError(f"the family has parameters {self.parameters}, got {len(values)} "
                             "values")
        out = []
        for name, sq, v in zip(self.parameters, self.squared, values):
            x = _q(v, name)
            if sq:
                if _is_exact_value(x):
                    x = x * x
                else:
                    with _flint().ctx.workprec(prec):
                        x = x.nonnegative_part() ** 2 if x.lower() < 0 else x ** 2
            out.append(x)
        return tuple(out)

    def _coeffs_internal(self, us: tuple, prec: int) -> list:
        """Ascending coefficients at internal values ``us`` (fmpq exact or arb balls)."""
        flint = _flint()
        with flint.ctx.workprec(prec):
            if self._builder is None:
                balls = [_ball(u, prec) for u in us]
                got = list(self._function(*balls))
                if len(got) != self.degree + 1:
                    raise ValueError(f"the function returned {len(got)} coefficients, expected "
                                     f"degree + 1 = {self.degree + 1}")
                out = []
                for i, c in enumerate(got):
                    if isinstance(c, flint.acb):
                        if not (c.imag == 0 or 0 in c.imag):
                            raise ValueError(f"coefficient {i} is not real: {c}")
                        c = c.real
                    out.append(_ball(_q(c, f"coefficient {i}"), prec))
                return out[::-1]
            exact_args = all(_is_exact_value(u) for u in us)
            if self.exact and exact_args:
                return [_eval_dict(d, us) for d in self._dicts(prec)]
            balls = [_ball(u, prec) for u in us]
            return [_eval_compiled(c, balls) for c in self._compiled(prec)]

    def _compiled(self, prec: int) -> list:
        """Per power of s: the coefficient as a constant ball (no parameter), an arb_poly in
        u1 (one), or a list over powers of u2 of arb_poly in u1 (two) — C-level Horner."""
        key = ("compiled", prec)
        if key not in self._cache:
            flint = _flint()
            out = []
            with flint.ctx.workprec(prec):
                for d in self._dicts(prec):
                    if len(self.parameters) == 0:
                        out.append(_ball(d.get((), flint.fmpq(0)), prec))
                        continue
                    top2 = max((e[1] for e in d), default=0) if len(self.parameters) == 2 else 0
                    rows = []
                    for j in range(top2 + 1):
                        sub = {e[0]: c for e, c in d.items() if (len(e) == 1 or e[1] == j)}
                        top1 = max(sub, default=0)
                        rows.append(flint.arb_poly([_ball(sub.get(i, flint.fmpq(0)), prec)
                                                    for i in range(top1 + 1)]))
                    out.append(rows)
            self._cache[key] = out
        return self._cache[key]

    def coefficients(self, *values, prec: int = 128) -> list:
        """Enclosures of the coefficients of χ(s; p), descending powers of s.

        Parameters
        ----------
        *values : number or flint.arb
            One value per parameter; a ball gives enclosures valid for every p in it.
        prec : int
            Working precision in bits.

        Returns
        -------
        list of flint.arb
            a_n, …, a_0 (balls; exact balls for exact data at exact points).

        Examples
        --------
        The loop gain family of P = 1/(s(s + 1)), C = 1: χ = s² + s + k.

        >>> import control
        >>> fam = loop_family(control.tf([1], [1, 1, 0]), parameters=("k",))
        >>> [float(c) for c in fam.coefficients(3)]
        [1.0, 1.0, 3.0]
        """
        prec = _validate.prec(prec, minimum=16)
        us = self._internal(values, prec)
        with _flint().ctx.workprec(prec):
            return [_ball(c, prec) for c in self._coeffs_internal(us, prec)][::-1]

    def float_coefficients(self, *values) -> np.ndarray:
        """The coefficients at a point as float64 (descending), for baselines and plots.

        Rounded from 64-bit-precision balls: correct to about 1e-16 relative when the
        balls are tight; **not** a certificate (:meth:`coefficients` is).

        Parameters
        ----------
        *values : float
            One value per parameter.

        Returns
        -------
        numpy.ndarray
            a_n, …, a_0.

        Examples
        --------
        >>> fam = polynomial_family([1, [1, 0], 2])      # s² + p s + 2
        >>> fam.float_coefficients(0.5).tolist()
        [1.0, 0.5, 2.0]
        """
        return np.array([float(c.mid()) for c in self.coefficients(*values, prec=64)])

    # -- one-parameter polynomial views ------------------------------------------
    def _polys1(self, prec: int) -> list:
        """Ascending list of arb_poly in the internal variable (1-parameter families)."""
        flint = _flint()
        with flint.ctx.workprec(prec):
            out = []
            for d in self._dicts(prec):
                top = max((e[0] for e in d), default=0)
                cs = [flint.arb(0)] * (top + 1)
                for e, c in d.items():
                    cs[e[0]] = _ball(c, prec)
                out.append(flint.arb_poly(cs))
            return out

    def _polys1_exact(self) -> list:
        flint = _flint()
        out = []
        for d in self._dicts(64):
            top = max((e[0] for e in d), default=0)
            cs = [flint.fmpq(0)] * (top + 1)
            for e, c in d.items():
                cs[e[0]] = c
            out.append(flint.fmpq_poly(cs))
        return out


def _eval_compiled(c, balls):
    """Evaluate one compiled coefficient (see CharacteristicFamily._compiled) at balls."""
    if not isinstance(c, list):
        return c
    acc = None
    for P in reversed(c):
        v = P(balls[0])
        acc = v if acc is None else acc * balls[1] + v
    return acc


def _coefficient_dict(entry, nparams: int, where: str) -> dict:
    """One s-coefficient given by the user → {exponent tuple: value}."""
    if nparams == 0:
        return {(): _q(entry, where)} if not _is_zero(_q(entry, where)) else {}
    if isinstance(entry, dict):
        out = {}
        for e, c in entry.items():
            e = (e,) if isinstance(e, (Integral, np.integer)) else tuple(e)
            if len(e) != nparams or any(not isinstance(k, (Integral, np.integer)) or k < 0
                                         for k in e):
                raise ValueError(f"{where}: exponent {e!r} must be {nparams} integer(s) >= 0")
            v = _q(c, f"{where}[{e}]")
            if not _is_zero(v):
                out[tuple(int(k) for k in e)] = v
        return out
    if isinstance(entry, (list, tuple, np.ndarray)):
        if nparams != 1:
            raise ValueError(f"{where}: with {nparams} parameters give a dict "
                             "{(i, j): coefficient of p^i q^j}")
        vals = [_q(c, f"{where}[{i}]") for i, c in enumerate(entry)]
        deg = len(vals) - 1
        return {(deg - i,): v for i, v in enumerate(vals) if not _is_zero(v)}
    v = _q(entry, where)
    return {(0,) * nparams: v} if not _is_zero(v) else {}


def polynomial_family(coefficients: Sequence, parameters: str | Sequence[str] = "p",
                      squared: bool | Sequence[bool] = False) -> CharacteristicFamily:
    """A family χ(s; p) = Σ c_k(p) s^k whose coefficients are given polynomials in p.

    Parameters
    ----------
    coefficients : sequence
        One entry per power of s, **descending** (numpy/python-control order).  Each
        entry is a number (a constant), a sequence (a polynomial in p, descending
        powers, as ``numpy.polyval``), or a dict ``{i: c}`` / ``{(i, j): c}`` (c times
        p^i, or p^i q^j for two parameters).  Numbers are ints, floats (taken exactly),
        fractions, decimal strings, or ``flint.arb`` balls (then the family is not exact).
    parameters : str or sequence of str
        The parameter name(s), one or two.
    squared : bool or sequence of bool
        Per parameter: the polynomials are in p² (for instance a frequency scale); the
        analysis then works in u = p² and reports values of p.

    Returns
    -------
    CharacteristicFamily

    Examples
    --------
    s³ + 3s² + 3s + 1 + k has, by Routh's condition 3·3 > 1 + k, the stable gain range
    −1 < k < 8:

    >>> fam = polynomial_family([1, 3, 3, [1, 1]], "k")
    >>> res = stability_intervals(fam, -5, 20)
    >>> [(float(i.lo), float(i.hi)) for i in res.stable]
    [(-1.0, 8.0)]
    """
    names = (parameters,) if isinstance(parameters, str) else tuple(parameters)
    if len(names) > 2 or any(not isinstance(n, str) or not n for n in names):
        raise ValueError(f"parameters must be one or two names, got {parameters!r}")
    sq = (squared,) * len(names) if isinstance(squared, (bool, np.bool_)) else tuple(squared)
    if len(sq) != len(names):
        raise ValueError("squared must have one entry per parameter")
    if isinstance(coefficients, (str, bytes)) or not hasattr(coefficients, "__len__"):
        raise ValueError("coefficients must be a sequence, one entry per power of s (descending)")
    dicts = [_coefficient_dict(e, len(names), f"coefficients[{i}]")
             for i, e in enumerate(coefficients)][::-1]

    def build(prec):
        return [{**d} for d in dicts]

    return CharacteristicFamily(parameters=names, squared=sq, builder=build,
                                description=f"explicit polynomial in {', '.join(names)}")


def callable_family(function: Callable, degree: int, parameters: str | Sequence[str] = "p"
                    ) -> CharacteristicFamily:
    """A family given by a function of the parameters returning coefficient enclosures.

    Only certified *evaluation* is used (no polynomial structure): the function must be
    an interval extension, i.e. for parameter balls it returns balls containing the
    coefficients at every point of them (python-flint arithmetic does this
    automatically).  Boundaries are then certified by a change of stability or a sign
    change across a bracket, without a uniqueness proof.

    Parameters
    ----------
    function : callable
        ``function(*p) -> sequence`` of ``flint.arb`` (or ``acb`` with zero imaginary
        part, or exact numbers), **descending** powers of s, length ``degree + 1``.  It
        is called inside ``flint.ctx.workprec(prec)`` with arb balls.
    degree : int
        The nominal degree n in s.
    parameters : str or sequence of str
        The parameter name(s), one or two.

    Returns
    -------
    CharacteristicFamily

    Examples
    --------
    χ(s; p) = s² + (e^p − 2)s + 1 is stable exactly for p > log 2:

    >>> fam = callable_family(lambda p: [1, p.exp() - 2, 1], 2)
    >>> res = stability_intervals(fam, 0, 2, rel_width=1e-10)
    >>> import math
    >>> abs(float(res.stable[0].lo) - math.log(2)) < 1e-9
    True
    """
    names = (parameters,) if isinstance(parameters, str) else tuple(parameters)
    if len(names) not in (1, 2):
        raise ValueError(f"parameters must be one or two names, got {parameters!r}")
    if not callable(function):
        raise ValueError("function must be callable")
    return CharacteristicFamily(parameters=names, squared=(False,) * len(names),
                                function=function, degree=degree,
                                description=f"callable in {', '.join(names)}")


def matrix_family(M0, M1, parameter: str = "p", *, squared: bool = False,
                  description: str | None = None) -> CharacteristicFamily:
    """χ(s; p) = det(sI − M₀ − p M₁) (or p² M₁): a closed loop given by its state matrix.

    For loops that are not one plant times one controller — an observer-based
    controller with several sensors (a SIMO design), any state-space closed loop —
    whose state matrix is affine in p (or in u = p², ``squared``).  The frequency
    scale f of a modal model is such a parameter: ω_i → f ω_i changes only the −ω_i²
    entries of the modal state matrix (2.26) of [Thesis]_ (the mode shapes, hence B
    and C, do not depend on EI), so the closed-loop matrix is M₀ + f² M₁.

    The entries are taken as exact binary rationals (as every float64 of a
    python-control object in :func:`loop_family`), and χ is computed exactly: the
    degree in p (in u) is at most r = rank M₁, so χ is interpolated from exact
    characteristic polynomials (``fmpq_mat.charpoly``) at the integer nodes 0, …, r
    and checked at r + 1.  The family is exact: :func:`stability_intervals` then
    works in rational arithmetic.

    Parameters
    ----------
    M0, M1 : array_like
        Square real matrices of one size (float64 entries, finite).
    parameter : str
        The parameter's name.
    squared : bool
        M(p) = M₀ + p² M₁ (the family is polynomial in u = p², reported in p).
    description : str or None
        What the matrix is, for reports.

    Returns
    -------
    CharacteristicFamily

    Examples
    --------
    The companion matrix of s² + p s + 1 (M₁ changes one entry) is stable for p > 0:

    >>> fam = matrix_family([[0, 1], [-1, 0]], [[0, 0], [0, -1]], "p")
    >>> fam.float_coefficients(2.0).tolist()
    [1.0, 2.0, 1.0]
    >>> [(float(i.lo), float(i.hi)) for i in stability_intervals(fam, -1, 1).stable]
    [(0.0, 1.0)]

    Verifying the definition: at a point the coefficients are those of
    ``numpy.poly`` of the matrix M₀ + p M₁:

    >>> rng = np.random.default_rng(1)
    >>> A, B = rng.normal(size=(4, 4)), rng.normal(size=(4, 4))
    >>> fam = matrix_family(A, B, "p")
    >>> bool(np.allclose(fam.float_coefficients(0.3), np.poly(A + 0.3 * B)))
    True
    """
    flint = _flint()
    if not isinstance(parameter, str) or not parameter:
        raise ValueError(f"parameter must be a name, got {parameter!r}")
    mats = []
    for M, name in ((M0, "M0"), (M1, "M1")):
        a = np.asarray(M, dtype=float)
        if a.ndim != 2 or a.shape[0] != a.shape[1] or a.shape[0] == 0:
            raise ValueError(f"{name} must be a non-empty square matrix, got shape {a.shape}")
        if not np.isfinite(a).all():
            raise ValueError(f"{name} has a non-finite entry")
        mats.append(a)
    if mats[0].shape != mats[1].shape:
        raise ValueError(f"M0 and M1 must have one shape, got {mats[0].shape} and {mats[1].shape}")
    n = mats[0].shape[0]
    Q0, Q1 = (flint.fmpq_mat(n, n, [_q(float(v), "M") for v in a.ravel()]) for a in mats)
    r = Q1.rank()
    xs = [flint.fmpq(i) for i in range(r + 2)]
    ys = [list((Q0 + Q1 * x).charpoly().coeffs()) for x in xs]  # ascending in s
    coeffs = []  # ascending in s: fmpq_poly in p (or u)
    for k in range(n + 1):
        vals = [y[k] for y in ys]
        c = list(vals[: r + 1])
        for j in range(1, r + 1):
            for i in range(r, j - 1, -1):
                c[i] = (c[i] - c[i - 1]) / (xs[i] - xs[i - j])
        poly = flint.fmpq_poly([c[r]])
        for i in range(r - 1, -1, -1):
            poly = poly * flint.fmpq_poly([-xs[i], 1]) + c[i]
        if poly(xs[r + 1]) != vals[r + 1]:  # pragma: no cover - deg ≤ rank M1 is a theorem
            raise CertificationError("matrix_family: interpolation disagrees with deg ≤ rank M1")
        coeffs.append(poly)
    dicts = [{(e,): c for e, c in enumerate(p.coeffs()) if c != 0} for p in coeffs]

    def build(prec):
        return [{**d} for d in dicts]

    what = description or f"det(sI − M0 − {parameter}{'²' if squared else ''} M1), order {n}"
    return CharacteristicFamily(parameters=(parameter,), squared=(bool(squared),), builder=build,
                                description=what)


def _modal_stiffness(A: np.ndarray) -> np.ndarray:
    """The −ω_i² entries of an undamped modal state matrix (2.26) (zero elsewhere)."""
    n = A.shape[0]
    pattern = np.zeros_like(A)
    stiff = np.zeros_like(A)
    for j in range(n // 2):
        pattern[2 * j, 2 * j + 1] = A[2 * j, 2 * j + 1]
        stiff[2 * j + 1, 2 * j] = A[2 * j + 1, 2 * j]
    if n % 2 or not np.array_equal(A, pattern + stiff) or \
            not (np.diag(A, 1)[::2] == 1).all() or (stiff > 0).any():
        raise ValueError("the plant must be an undamped modal realisation (2.26): 2×2 blocks "
                         "[[0, 1], [−ω², 0]] (e.g. BeamModel.state_space)")
    return stiff


def observer_family(plant, rom, K, L, parameter: str = "f") -> CharacteristicFamily:
    """An observer-based controller on a modal plant, over the frequency scale f or the gain k.

    The closed loop of :func:`flexsym.spillover.closed_loop_matrix` — plant
    ẋ = A_e x + B_e u, y = C_e x (any number of sensors); controller u = −k K x̂,
    dx̂/dt = A x̂ + B u + L (y − C x̂) built on a reduced model (A, B, C) — as a
    :func:`matrix_family`:

    * ``"f"``: ω_i → f ω_i in the plant only (the controller is fixed).  In the undamped
      modal form (2.26) of [Thesis]_ only the −ω_i² entries of A_e depend on f (as f²);
      B_e and C_e hold mode-shape values, which do not depend on EI.
    * ``"k"``: the controller's gain, u = −k K x̂ (k = 1 nominal).

    The family is exact in the float64 data (binary rationals).

    Parameters
    ----------
    plant : tuple of array_like
        (A_e, B_e, C_e), A_e undamped modal (2×2 blocks [[0, 1], [−ω_i², 0]]).
    rom : tuple of array_like
        (A, B, C) of the model the controller is designed on.
    K, L : array_like
        State-feedback gain (1 × r) and observer gain (r × m).
    parameter : {"f", "k"}
        The uncertain parameter.

    Returns
    -------
    CharacteristicFamily

    Raises
    ------
    ValueError
        The plant is not an undamped modal realisation (for ``"f"``), or shapes disagree.

    Examples
    --------
    A rigid body 1/s² with the full-order observer controller of itself: the closed-loop
    poles are eig(A − BK) ∪ eig(A − LC) at k = 1 (separation principle), so {−1, −1, −2, −2}:

    >>> A, B, C = [[0, 1], [0, 0]], [[0], [1]], [[1, 0]]
    >>> K, L = [[1, 2]], [[4], [4]]
    >>> fam = observer_family((A, B, C), (A, B, C), K, L, "k")
    >>> np.poly([-1, -1, -2, -2]).tolist() == fam.float_coefficients(1.0).tolist()
    True

    Over k, χ = s⁴ + (2k + 4)s³ + (9k + 4)s² + 12k s + 4k (SymPy); Routh's condition
    a₃a₂a₁ − a₁² − a₃²a₀ = 4k(50k² + 80k + 32) > 0 holds for every k > 0, and a₀ = 4k:

    >>> fam.float_coefficients(2.0).tolist()
    [1.0, 8.0, 22.0, 24.0, 8.0]
    >>> res = stability_intervals(fam, -1, 4)
    >>> [(float(i.lo), float(i.hi), i.stable) for i in res.intervals]
    [(-1.0, 0.0, False), (0.0, 4.0, True)]
    """
    from .spillover import closed_loop_matrix

    if parameter not in ("f", "k"):
        raise ValueError(f"parameter must be 'f' or 'k', got {parameter!r}")
    Ae, Be, Ce = (np.atleast_2d(np.asarray(M, dtype=float)) for M in plant)
    Ar, Br, Cr = (np.atleast_2d(np.asarray(M, dtype=float)) for M in rom)
    K = np.atleast_2d(np.asarray(K, dtype=float))
    L = np.atleast_2d(np.asarray(L, dtype=float))
    r = Ar.shape[0]
    if not (Ae.shape[0] == Ae.shape[1] == Be.shape[0] == Ce.shape[1] and Be.shape[1] == 1
            and r == Ar.shape[1] == Br.shape[0] == Cr.shape[1] == K.shape[1] == L.shape[0]
            and K.shape[0] == 1 and Cr.shape[0] == Ce.shape[0] == L.shape[1]):
        raise ValueError("shapes disagree: need A_e (n×n), B_e (n×1), C_e (m×n), A (r×r), "
                         "B (r×1), C (m×r), K (1×r), L (r×m)")
    n = Ae.shape[0]
    if parameter == "f":
        stiff = _modal_stiffness(Ae)
        M0 = closed_loop_matrix((Ae - stiff, Be, Ce), (Ar, Br, Cr), K, L)
        M1 = np.zeros_like(M0)
        M1[:n, :n] = stiff
        return matrix_family(M0, M1, "f", squared=True, description=(
            f"observer controller (order {r}, {Ce.shape[0]} sensor(s)) on a modal plant of "
            f"order {n}, frequency scale f"))
    M0 = np.block([[Ae, np.zeros((n, r))], [L @ Ce, Ar - L @ Cr]])
    M1 = np.block([[np.zeros((n, n)), -Be @ K], [np.zeros((r, n)), -Br @ K]])
    return matrix_family(M0, M1, "k", description=(
        f"observer controller (order {r}, {Ce.shape[0]} sensor(s)) on a plant of order {n}, "
        "controller gain k"))


# --------------------------------------------------------------------------
# plants and controllers → exact or ball polynomials in s
# --------------------------------------------------------------------------
def _seq(values, name: str) -> list:
    """Descending coefficient sequence → ascending list of exact fmpq / arb values."""
    if isinstance(values, (str, bytes)) or not hasattr(values, "__len__"):
        values = [values]
    arr = list(np.asarray(values, dtype=object).ravel()) if not isinstance(values, list) \
        else list(values)
    out = [_q(v, f"{name}[{i}]") for i, v in enumerate(arr)]
    while len(out) > 1 and _is_zero(out[0]):
        out = out[1:]
    if not out or all(_is_zero(c) for c in out):
        raise ValueError(f"{name} must not be identically zero")
    return out[::-1]


def _charpoly_exact(A) -> list:
    """det(sI − A) of a float matrix, exactly, ascending fmpq coefficients."""
    flint = _flint()
    n = A.shape[0]
    M = flint.fmpq_mat(n, n, [_q(float(v), "A") for v in A.ravel()])
    return list(M.charpoly().coeffs())


def _lti_polys(sys, name: str) -> tuple[list, list]:
    """(num, den) ascending exact coefficient lists of a SISO python-control system,
    a (num, den) pair of descending sequences, or a number (a static gain)."""
    flint = _flint()
    control = sys_modules.get("control")  # a python-control object implies it is imported
    if control is not None and isinstance(sys, control.TransferFunction):
        if sys.ninputs != 1 or sys.noutputs != 1:
            raise ValueError(f"{name} must be SISO, got {sys.noutputs}×{sys.ninputs}")
        if not sys.isctime():
            raise ValueError(f"{name} must be a continuous-time system")
        return _seq(list(sys.num[0][0]), f"{name} numerator"), \
            _seq(list(sys.den[0][0]), f"{name} denominator")
    if control is not None and isinstance(sys, control.StateSpace):
        if sys.ninputs != 1 or sys.noutputs != 1:
            raise ValueError(f"{name} must be SISO, got {sys.noutputs}×{sys.ninputs}")
        if not sys.isctime():
            raise ValueError(f"{name} must be a continuous-time system")
        A, B, C, D = (np.asarray(m, dtype=float) for m in (sys.A, sys.B, sys.C, sys.D))
        for m, nm in ((A, "A"), (B, "B"), (C, "C"), (D, "D")):
            if not np.isfinite(m).all():
                raise ValueError(f"{name}: the matrix {nm} has a non-finite entry")
        d = _q(float(D[0, 0]), f"{name} D")
        if A.shape[0] == 0:
            return [d], [flint.fmpq(1)]
        # matrix determinant lemma: det(sI − A + BC) = det(sI − A)(1 + C(sI − A)⁻¹B)
        den = _charpoly_exact(A)
        shifted = _charpoly_exact(A - B @ C)
        num = [shifted[i] - den[i] + d * den[i] for i in range(len(den))]
        while len(num) > 1 and _is_zero(num[-1]):
            num.pop()
        if all(_is_zero(c) for c in num):
            num = [flint.fmpq(0)]
        return num, den
    if isinstance(sys, tuple) and len(sys) == 2:
        return _seq(sys[0], f"{name} numerator"), _seq(sys[1], f"{name} denominator")
    if isinstance(sys, (Real, np.number, str, Rational)) and not isinstance(sys, bool):
        return [_q(sys, name)], [flint.fmpq(1)]
    raise ValueError(f"{name} must be a python-control TransferFunction or StateSpace, a "
                     f"(num, den) pair or a number, got {type(sys).__name__}")


class _Loop:
    """Plant × controller, the plant rebuilt at any precision (a BeamModel's balls)."""

    def __init__(self, plant, controller, x, sensor: str, gain_exponent) -> None:
        from .model import BeamModel

        if sensor not in ("position", "rate"):
            raise ValueError(f"sensor must be 'position' or 'rate', got {sensor!r}")
        self.controller = _lti_polys(1 if controller is None else controller, "controller")
        if not any(not _is_zero(c) for c in self.controller[0]):
            raise AssumptionError("the controller is identically zero: the loop is open")
        if isinstance(plant, BeamModel):
            if x is None:
                raise ValueError("a BeamModel plant needs the sensor position x")
            xj = _validate.position(x, plant.beam.length, "x")
            self.model, self.x, self.sensor = plant, xj, sensor
            # force → displacement of a modal plant: P_f(s) = f⁻² P(s/f); a rate sensor: f⁻¹
            self.gain_exponent = -2 if sensor == "position" else -1
            self.exact_plant = None
            self.description = (f"{plant!r} at x = {xj:g} {plant.beam.unit} ({sensor} sensor)")
        else:
            if x is not None:
                raise ValueError("x is only used with a BeamModel plant")
            if sensor != "position":
                raise ValueError("sensor is only used with a BeamModel plant")
            self.model = None
            self.exact_plant = _lti_polys(plant, "plant")
            self.gain_exponent = -2 if gain_exponent is None else _validate.integer(
                gain_exponent, "gain_exponent")
            self.description = f"plant {_describe(self.exact_plant)}"
        self.description += f", controller {_describe(self.controller)}"
        nP, dP = self.plant(64)
        nC, dC = self.controller
        if (len(nP) - 1) + (len(nC) - 1) > (len(dP) - 1) + (len(dC) - 1):
            raise AssumptionError(
                f"the loop P·C is improper (numerator degree {len(nP) + len(nC) - 2} > "
                f"denominator degree {len(dP) + len(dC) - 2}); a closed loop needs a proper loop")

    def plant(self, prec: int) -> tuple[list, list]:
        """(num, den) of the plant in s, ascending (fmpq exact, or arb balls at ``prec``)."""
        if self.exact_plant is not None:
            return self.exact_plant
        return _beam_polys(self.model, self.x, self.sensor, prec)

    def loop(self, prec: int) -> tuple[list, list]:
        """(n_L, d_L) = (n_P n_C, d_P d_C), ascending."""
        nP, dP = self.plant(prec)
        nC, dC = self.controller
        with _flint().ctx.workprec(prec):
            return _pmul(nP, nC), _pmul(dP, dC)


def _describe(pair) -> str:
    n, d = pair
    return f"of degree {len(n) - 1}/{len(d) - 1}"


def _pmul(a: list, b: list) -> list:
    flint = _flint()
    out = [flint.fmpq(0)] * (len(a) + len(b) - 1)
    for i, x in enumerate(a):
        if _is_zero(x):
            continue
        for j, y in enumerate(b):
            if not _is_zero(y):
                out[i + j] = out[i + j] + x * y
    return out


def _beam_polys(model, x: float, sensor: str, prec: int) -> tuple[list, list]:
    """(num, den) in s of P = a_n(s²)/(ρL) / (s² d_n(s²)) (3.7)–(3.8), ascending balls.

    From :func:`flexsym.model.numerator_poly` and :func:`~flexsym.model.denominator_poly`
    (beam data taken as exact binary numbers); odd powers are exact zeros.  A rate
    sensor multiplies the numerator by s.
    """
    from .model import denominator_poly, numerator_poly

    flint = _flint()
    beam, n = model.beam, model.n_modes
    with flint.ctx.workprec(prec):
        a = numerator_poly(beam, n, x, prec).coeffs()
        d = denominator_poly(beam, n, prec).coeffs()
        mass = flint.arb(beam.length) * flint.arb(beam.rho)
        num = [flint.fmpq(0)] * (2 * len(a) - 1)
        for k, c in enumerate(a):
            num[2 * k] = c / mass
        den = [flint.fmpq(0)] * (2 * len(d) + 1)
        for k, c in enumerate(d):
            den[2 * k + 2] = c
        if sensor == "rate":
            num = [flint.fmpq(0)] + num
    return num, den


def _scaled(coeffs: list, m: int, extra: int) -> list:
    """Coefficient j of a polynomial in s → {(exponent of f,): c}: exponent m + extra − j."""
    return [({(m + extra - j,): c} if not _is_zero(c) else {}) for j, c in enumerate(coeffs)]


def loop_family(plant, controller=None, *, parameters: Sequence[str] = ("k",),
                x: float | None = None, sensor: str = "position", sign: int = -1,
                gain_exponent: int | None = None, verify: bool = True) -> CharacteristicFamily:
    """The characteristic polynomial of the loop P·C under unity feedback, over k and/or f.

    χ(s) = d_P d_C − sign · n_P n_C (``sign = −1``: negative feedback), and with the
    parameters

    * ``"k"`` — the loop gain: χ(s; k) = d_P d_C + k n_P n_C;
    * ``"f"`` — the scale of all modal frequencies, ω_i → f ω_i.  For a
      :class:`~flexsym.model.BeamModel` this is ``beam.frequency_scaled(f)`` (EI → f²EI):
      the mode shapes, Φ_i, the residues K_i = Φ_iφ_i(x) of (3.14) and ρL do not depend
      on EI, and every ω_i² is proportional to EI, so (3.7)–(3.8) give
      P_f(s) = f⁻² P_1(s/f) (numerator and denominator homogeneous in (λ, ω²)); the
      coefficient of s^j in f^m d_P(s/f) is f^{m−j} d_j.  For a python-control plant the
      same time scaling is applied, P_f(s) = f^e P(s/f) with e = ``gain_exponent``
      (default −2, force → displacement with f-independent residues).  Multiplying χ by a
      power of f > 0 does not move its roots; when every exponent is even the family is
      a polynomial in u = f² (``squared``), as for the beam.

    Parameters
    ----------
    plant : control.TransferFunction, control.StateSpace, (num, den) or BeamModel
        SISO plant.  Float64 coefficients are taken as exact binary rationals (a
        StateSpace is converted exactly: det(sI − A) and, by the matrix determinant
        lemma, its numerator).  A BeamModel is used in certified ball arithmetic
        (:func:`flexsym.model.numerator_poly`), rebuilt at every precision.
    controller : same types, or None
        SISO controller (None: C = 1).
    parameters : sequence of str
        Zero, one or two of ``"k"``, ``"f"``, in the order of the family's parameters.
    x : float
        Sensor position on a BeamModel, in the beam's unit (required for a BeamModel).
    sensor : {"position", "rate"}
        What a BeamModel's sensor measures (absolute displacement or velocity).
    sign : {−1, +1}
        Feedback sign, as ``control.feedback``.
    gain_exponent : int or None
        e in P_f(s) = f^e P(s/f) for a python-control plant (default −2).
    verify : bool
        For a BeamModel with ``"f"``: check the scaling against beams built with
        ``frequency_scaled(2)`` and ``frequency_scaled(1/2)`` (EI exactly ×4, ×1/4): every
        coefficient ball of the scaled family must overlap the directly built one, else
        :class:`~flexsym.errors.CertificationError`.

    Returns
    -------
    CharacteristicFamily

    Raises
    ------
    AssumptionError
        The loop P·C is improper, or the controller is zero.

    Examples
    --------
    P = 1/(s + 1)³ with a gain: χ = (s + 1)³ + k, stable for −1 < k < 8 (Routh):

    >>> import control
    >>> P = control.tf([1], [1, 3, 3, 1])
    >>> res = stability_intervals(loop_family(P, parameters=("k",)), 0, 20)
    >>> [(float(i.lo), float(i.hi)) for i in res.stable]
    [(0.0, 8.0)]

    The frequency scale of the 3 ft beam: the family at f = 0.7 is the loop of
    ``frequency_scaled(0.7)`` (compare with the float64 model built directly):

    >>> import numpy as np
    >>> from flexsym.model import BeamModel
    >>> from flexsym.thesis import beam_3ft
    >>> m = BeamModel(beam_3ft(), 2)
    >>> fam = loop_family(m, (["1", "2"], ["1", "10"]), parameters=("f",), x=0.0)
    >>> fam.squared
    (True,)
    >>> P = BeamModel(beam_3ft().frequency_scaled(0.7), 2).transfer_function(0.0)
    >>> n, d = P.num[0][0], P.den[0][0]
    >>> ref = np.polyadd(np.polymul(d, [1, 10]), np.polymul(n, [1, 2]))
    >>> got = fam.float_coefficients(0.7)
    >>> bool(np.allclose(got / got[0], ref / ref[0], rtol=1e-12))
    True
    """
    names = (parameters,) if isinstance(parameters, str) else tuple(parameters)
    if len(set(names)) != len(names) or not set(names) <= {"k", "f"} or len(names) > 2:
        raise ValueError(f"parameters must be distinct names among 'k', 'f', got {parameters!r}")
    if sign not in (-1, 1):
        raise ValueError(f"sign must be -1 or +1, got {sign!r}")
    loop = _Loop(plant, controller, x, sensor, gain_exponent)
    flint = _flint()
    nparams = len(names)
    zero_e = (0,) * nparams

    def lift(coeffs):  # constant polynomial in the parameters
        return [({zero_e: c} if not _is_zero(c) else {}) for c in coeffs]

    # exponents of f and whether they are all even (then the variable is u = f²)
    squared = [False] * nparams
    shift = 0
    if "f" in names:
        nP, dP = loop.plant(64)
        m, e = len(dP) - 1, loop.gain_exponent
        exps = [m - j for j, c in enumerate(dP) if not _is_zero(c)]
        exps += [m + e - j for j, c in enumerate(nP) if not _is_zero(c)]
        shift = max(0, -min(exps))
        squared[names.index("f")] = all((v + shift) % 2 == 0 for v in exps)

    def build(prec):
        nP, dP = loop.plant(prec)
        nC, dC = loop.controller
        if "f" in names:
            fi = names.index("f")
            m, e = len(dP) - 1, loop.gain_exponent
            div = 2 if squared[fi] else 1

            def f_poly(coeffs, extra):
                out = []
                for d in _scaled(coeffs, m, extra + shift):
                    out.append({tuple((k[0] // div) if i == fi else 0 for i in range(nparams)): c
                                for k, c in d.items()})
                return out
            sP_n, sP_d = f_poly(nP, e), f_poly(dP, 0)
        else:
            sP_n, sP_d = lift(nP), lift(dP)
        open_loop = _smul(sP_n, lift(nC))
        if "k" in names:
            ki = names.index("k")
            kk = {tuple(1 if i == ki else 0 for i in range(nparams)): flint.fmpq(-sign)}
            open_loop = [_dmul(d, kk) if d else {} for d in open_loop]
        elif sign == 1:
            open_loop = [{e2: -c for e2, c in d.items()} for d in open_loop]
        return _sadd(_smul(sP_d, lift(dC)), open_loop)

    fam = CharacteristicFamily(parameters=names, squared=squared, builder=build,
                               description=loop.description + (
                                   f", parameters {', '.join(names)}" if names else ""))
    fam._loop = loop
    if verify and loop.model is not None and "f" in names:
        _verify_frequency_scaling(loop, shift)
    return fam


def _verify_frequency_scaling(loop: _Loop, shift: int, prec: int = 128) -> None:
    """The f-scaled plant coefficients against beams built with EI × 4 and EI × 1/4."""
    from .model import BeamModel

    flint = _flint()
    nP, dP = loop.plant(prec)
    m, e = len(dP) - 1, loop.gain_exponent
    for f in (2, flint.fmpq(1, 2)):
        fb = flint.fmpq(f)
        scaled = BeamModel(loop.model.beam.frequency_scaled(float(f)), loop.model.n_modes)
        n2, d2 = _beam_polys(scaled, loop.x, loop.sensor, prec)
        with flint.ctx.workprec(prec):
            # f^{m+shift} d(s/f) and f^{m+e+shift} n(s/f) vs the direct build times f^shift
            for mine, direct, extra in ((dP, d2, 0), (nP, n2, e)):
                for j, (c, c2) in enumerate(zip(mine, direct)):
                    a = _ball(c, prec) * _ball(fb ** (m + extra - j + shift), prec) \
                        if m + extra - j + shift >= 0 else None
                    b = _ball(c2, prec) * _ball(fb ** shift, prec)
                    if a is None or not a.overlaps(b):
                        raise CertificationError(
                            f"frequency scaling check failed at f = {f}: coefficient s^{j} is "
                            f"{a} by scaling and {b} from beam.frequency_scaled({float(f)})")


# --------------------------------------------------------------------------
# certified real-root isolation of one polynomial on an interval (ball arithmetic)
# --------------------------------------------------------------------------
class _Root(NamedTuple):
    """A bracket [lo, hi] (exact rationals) of one candidate function.

    status: ``exact`` (an exact root, from exact arithmetic), ``unique`` (sign change and
    derivative ≠ 0: exactly one simple root), ``sign`` (certified sign change: an odd
    number of roots), ``possible`` (zero not excluded at the finest width).
    """

    lo: Any
    hi: Any
    status: str
    kind: str
    mult: int = 1


def _range(g, lo, hi, prec: int, parts: bool = False):
    """Enclosure of the arb_poly g over [lo, hi]: the Taylor form at the midpoint,
    g(m) + Σ_{k≥1} ``|g^{(k)}(m)/k!|`` r^k · [−1, 1] (tight for narrow intervals).

    With ``parts``: (enclosure, g(m), the bound of the remainder sum)."""
    flint = _flint()
    with flint.ctx.workprec(prec):
        m = _ball((lo + hi) / 2, prec)
        r = _ball((hi - lo) / 2, prec)
        h = g(flint.arb_poly([m, 1]))
        cs = h.coeffs()
        if not cs:
            z = flint.arb(0)
            return (z, z, z) if parts else z
        # Σ_{k≥1} |c_k| r^k = r·q(r), q with coefficients |c_1|, |c_2|, … (one Horner call)
        rest = r.upper() * flint.arb_poly([abs(c) for c in cs[1:]])(r.upper()) \
            if len(cs) > 1 else flint.arb(0)
        out = cs[0] + rest * flint.arb(0, 1)
        return (out, cs[0], rest) if parts else out


def _split(a, b):
    """A split point of (a, b): geometric for intervals far from 0, else the midpoint."""
    flint = _flint()
    if a > 0 and b > 4 * a:
        m = _q(math.sqrt(float(a)) * math.sqrt(float(b)), "split")
        if a < m < b:
            return m
    if b < 0 and a < 4 * b:
        m = -_q(math.sqrt(float(-a)) * math.sqrt(float(-b)), "split")
        if a < m < b:
            return m
    return (a + b) / flint.fmpq(2)


def _isolate(g, lo, hi, width: Callable, prec: int, kind: str,
             max_steps: int = 200000) -> list[_Root]:
    """Brackets of the real roots of the arb_poly ``g`` in [lo, hi] (see :func:`_isolate_at`)."""
    with _flint().ctx.workprec(prec):
        return _isolate_at(g, lo, hi, width, prec, kind, max_steps)


def _isolate_at(g, lo, hi, width: Callable, prec: int, kind: str,
                max_steps: int) -> list[_Root]:
    """Brackets of the real roots of the arb_poly ``g`` in [lo, hi] (exact rationals).

    Subdivision: an interval whose range enclosure excludes 0 holds no root; one on
    which the derivative's enclosure excludes 0 holds exactly one simple root if the
    endpoint signs differ (then it is refined by bisection to ``width``) and none if
    they agree; otherwise it is split until ``width(a, b)``.
    """
    if g.degree() <= 0:
        c = g.coeffs()[0] if g.coeffs() else None
        if c is not None and 0 not in c:
            return []
    if _exactly_zero(g):
        return [_Root(lo, hi, "possible", kind)]
    dg = g.derivative()
    out: list[_Root] = []
    stack = [(lo, hi)]
    steps = 0

    def sign_at(t):
        return _sgn(g(_ball(t, prec)))

    while stack:
        steps += 1
        if steps > max_steps:
            raise CertificationError(
                f"root isolation of {kind} did not finish in {max_steps} steps")
        a, b = stack.pop()
        rng, centre, rest = _range(g, a, b, prec, parts=True)
        if 0 not in rng:
            continue
        if 0 in centre and not centre.is_exact() and rest < centre.rad():
            # the ball radius of g itself dominates: subdividing cannot help at this precision
            out.append(_Root(a, b, "possible", kind))
            continue
        sa, sb = sign_at(a), sign_at(b)
        if 0 not in _range(dg, a, b, prec) and sa is not None and sb is not None:
            if sa == 0:
                out.append(_Root(a, a, "exact", kind))
                continue
            if sb == 0:
                out.append(_Root(b, b, "exact", kind))
                continue
            if sa != sb:
                out.append(_refine(g, a, b, sa, width, prec, kind))
            continue  # monotone: one root (refined) or none
        if b - a <= width(a, b):
            if sa is not None and sb is not None and sa * sb < 0:
                status = "sign"
            elif sa == 0 or sb == 0:
                t = a if sa == 0 else b
                out.append(_Root(t, t, "exact", kind, 0))
                continue
            else:
                status = "possible"
            out.append(_Root(a, b, status, kind))
            continue
        m = _split(a, b)
        stack.append((m, b))
        stack.append((a, m))
    # adjacent brackets of the same function share endpoints: keep the first exact copy
    merged: list[_Root] = []
    for r in sorted(out, key=lambda r: (r.lo, r.hi)):
        if merged and r.status == merged[-1].status == "exact" and r.lo == merged[-1].lo:
            continue
        if merged and merged[-1].status == "possible" and r.status == "possible" \
                and r.lo <= merged[-1].hi:
            merged[-1] = merged[-1]._replace(hi=max(r.hi, merged[-1].hi))
            continue
        merged.append(r)
    return merged


def _refine(g, a, b, sa: int, width: Callable, prec: int, kind: str) -> _Root:
    """Bisect a bracket with a certified sign change (g monotone on it) down to ``width``."""
    flint = _flint()
    while b - a > width(a, b):
        m = (a + b) / flint.fmpq(2)
        sm = _sgn(g(_ball(m, prec)))
        if sm == 0:
            return _Root(m, m, "exact", kind)
        if sm is None:
            break  # the precision limits the bracket (the caller sees the width)
        if sm == sa:
            a = m
        else:
            b = m
    return _Root(a, b, "unique", kind)


# --------------------------------------------------------------------------
# the one-parameter scan: candidates (a_n, a_0, Δ_{n−1}) and witness points
# --------------------------------------------------------------------------
def _degree_bound(degs_desc: list[int]) -> int:
    """A bound on deg Δ_{n−1}(u) from the degrees of the coefficients (desc; −1 for 0):
    the smaller of the sums of row maxima and of column maxima of the Hurwitz block."""
    n = len(degs_desc) - 1
    order = n - 1
    if order <= 0:
        return 0
    H = [[degs_desc[2 * j - i + 1] if 0 <= 2 * j - i + 1 <= n else -1 for j in range(order)]
         for i in range(order)]
    rows = [max(r) for r in H]
    cols = [max(H[i][j] for i in range(order)) for j in range(order)]
    if min(rows) < 0 or min(cols) < 0:
        return -1
    return min(sum(rows), sum(cols))


def _cheb_nodes(count: int) -> list:
    """Chebyshev points of the first kind on [−1, 1], rounded to floats, as exact fmpq."""
    return [_q(math.cos(math.pi * (2 * j + 1) / (2 * count)), "node") for j in range(count)]


def _pieces(lo, hi) -> list[tuple]:
    """[lo, hi] cut so that no piece away from 0 spans more than a factor 2."""
    flint = _flint()
    if lo < 0 < hi:
        return _pieces(lo, flint.fmpq(0)) + _pieces(flint.fmpq(0), hi)
    if lo >= 0:
        if lo == 0:
            return [(lo, hi)]
        cuts = [lo]
        while cuts[-1] * 2 < hi:
            cuts.append(cuts[-1] * 2)
        cuts.append(hi)
        return list(pairwise(cuts))
    return [(-b, -a) for a, b in reversed(_pieces(-hi, -lo))]


class _Scan(NamedTuple):
    items: list  # ordered ("gap", lo, hi, rhp, witness) and ("cluster", lo, hi, roots)
    complete: bool
    prec: int
    method: str
    all_unstable: str | None = None
    width: Callable | None = None


def _width_fn(rel_width, scale):
    flint = _flint()
    rw = _q(rel_width, "rel_width")
    floor = rw * scale * flint.fmpq(1, 2**20)

    def width(a, b):
        return max(rw * max(abs(a), abs(b)), floor)

    return width


def _roots_exact(fam, ua, ub, width, prec) -> tuple[list[_Root], bool, str | None]:
    """Roots of a_n, a_0, Δ_{n−1} ∈ Q[u] in [ua, ub]: exact real-root isolation."""
    flint = _flint()
    polys = fam._polys1_exact()
    n = len(polys) - 1
    delta = _delta_exact(polys) if n >= 2 else flint.fmpq_poly([1])
    ok = True
    out: list[_Root] = []
    for g, kind in ((polys[n], DROP), (polys[0], ZERO), (delta, PAIR)):
        if g.is_zero():
            return [], True, kind
        if g.degree() <= 0:
            continue
        with flint.ctx.workprec(prec):
            roots = g.complex_roots()
        for r, mult in roots:
            if not (r.imag.is_zero()):
                continue
            lo, hi = _lower(r.real), _upper(r.real)
            if hi < ua or lo > ub:
                continue
            for end in (ua, ub):
                if lo <= end <= hi and lo < hi:
                    if g(end) == 0:
                        lo = hi = end
                    else:
                        ok = False  # the root ball straddles a range end: more precision
            if hi - lo > width(lo, hi):
                ok = False
            out.append(_Root(lo, hi, "exact", kind, int(mult)))
    return out, ok, None


def _delta_exact(polys: list):
    """Δ_{n−1}(u) ∈ Q[u] exactly: values at integer nodes (fmpq_mat.det), Newton interpolation."""
    flint = _flint()
    degs = [p.degree() for p in polys][::-1]
    D = _degree_bound(degs)
    if D < 0:
        return flint.fmpq_poly([])
    xs = [flint.fmpq(i) for i in range(D + 2)]
    ys = [_hurwitz_det([p(x) for p in polys][::-1], 64) for x in xs]
    # divided differences on the first D + 1 nodes; the last node checks the degree bound
    coef = list(ys[: D + 1])
    for j in range(1, D + 1):
        for i in range(D, j - 1, -1):
            coef[i] = (coef[i] - coef[i - 1]) / (xs[i] - xs[i - j])
    poly = flint.fmpq_poly([coef[D]])
    for i in range(D - 1, -1, -1):
        poly = poly * flint.fmpq_poly([-xs[i], 1]) + coef[i]
    if poly(xs[D + 1]) != ys[D + 1]:  # pragma: no cover - the degree bound is a theorem
        raise CertificationError("Δ_{n-1}: interpolation disagrees with the degree bound")
    return poly


class _Imprecise(Exception):
    """Internal: this precision is hopeless, skip to the next one."""


def _exactly_zero(g) -> bool:
    return all(c.is_zero() for c in g.coeffs())


def _roots_ball(fam, ua, ub, width, prec, final: bool = True):
    """Roots of a_n, a_0, Δ_{n−1} in [ua, ub] for ball coefficients: per piece, the local
    polynomials in t (u = c + r t), Δ interpolated at Chebyshev nodes, then :func:`_isolate`.

    Returns (roots, ok, kind): kind names a candidate that is identically (exactly) zero."""
    flint = _flint()
    polys = fam._polys1(prec)
    n = len(polys) - 1
    out: list[_Root] = []
    ok = True
    if _exactly_zero(polys[0]):
        return [], True, ZERO
    with flint.ctx.workprec(prec):
        for x, y in _pieces(ua, ub):
            c, r = (x + y) / 2, (y - x) / 2
            sub = flint.arb_poly([_ball(c, prec), _ball(r, prec)])
            loc = [p(sub) for p in polys]
            funcs = [(loc[n], DROP), (loc[0], ZERO)]
            if n >= 2:
                delta = _delta_interpolated(loc, prec, final)
                if _exactly_zero(delta):
                    return [], True, PAIR
                funcs.append((delta, PAIR))
            wt = (lambda a, b, c=c, r=r: width(c + r * a, c + r * b) / r)
            for g, kind in funcs:
                for root in _isolate(g, flint.fmpq(-1), flint.fmpq(1), wt, prec, kind):
                    lo, hi = c + r * root.lo, c + r * root.hi
                    if root.status != "possible" and hi - lo > width(lo, hi):
                        ok = False  # the precision limited the refinement
                    out.append(root._replace(lo=lo, hi=hi))
    return out, ok, None


def _delta_interpolated(loc: list, prec: int, final: bool = True):
    """Δ_{n−1}(t) as an arb_poly: Hurwitz determinants (ball) at Chebyshev nodes, interpolated.

    The interpolant through exact nodes and ball values contains the true polynomial
    (its degree is at most the bound of :func:`_degree_bound`); one extra node checks it.
    """
    flint = _flint()
    degs = [p.degree() for p in loc][::-1]
    D = _degree_bound(degs)
    if D < 0:
        return flint.arb_poly([0])
    nodes = _cheb_nodes(D + 1)

    def delta_at(t):
        tb = _ball(t, prec)
        return _hurwitz_det([p(tb) for p in loc][::-1], prec)

    ys = [delta_at(t) for t in nodes]
    if not final and sum(1 for y in ys if 0 in y) > 1:
        raise _Imprecise  # Δ cannot vanish at two Chebyshev nodes but for a lack of bits
    poly = flint.arb_poly.interpolate([_ball(t, prec) for t in nodes], ys, algorithm="newton")
    t = flint.fmpq(1, 3)
    check = poly(_ball(t, prec))
    if not check.overlaps(delta_at(t)):  # pragma: no cover - a theorem
        raise CertificationError("Δ_{n-1}: interpolation disagrees with the degree bound")
    if not final and (0 in check or check.rad() > abs(check.mid()) * flint.arb(2) ** -20):
        raise _Imprecise  # the interpolation lost (almost) every bit: more precision
    return poly


def _scan_generic(fam, ua, ub, width, prec, max_leaves: int = 100000) -> tuple[list, bool]:
    """Subdivision with interval evaluation of a_n, a_0 and Δ_{n−1} (any family).

    Returns clusters of minimal-width intervals where some candidate's enclosure
    contains 0, each with its certificate: ``sign`` if a candidate changes sign across
    it (certified point signs), else ``possible``.
    """
    leaves = []
    stack = [(ua, ub)]
    while stack:
        if len(leaves) > max_leaves:
            raise CertificationError(f"subdivision exceeded {max_leaves} intervals")
        a, b = stack.pop()
        desc = fam._coeffs_internal((_hull(a, b, prec),), prec)[::-1]
        tests = ((DROP, desc[0]), (ZERO, desc[-1]), (PAIR, _hurwitz_det(desc, prec)))
        hit = tuple(k for k, v in tests if _sgn(v) in (None, 0))
        if not hit:
            continue
        if b - a <= width(a, b):
            leaves.append((a, b, hit))
            continue
        m = _split(a, b)
        stack.append((m, b))
        stack.append((a, m))
    # contiguous leaves form one bracket per kind
    out: list[_Root] = []
    ok = True
    clusters: list[list] = []
    for leaf in sorted(leaves, key=lambda t: t[0]):
        if clusters and leaf[0] <= clusters[-1][1]:
            clusters[-1][1] = max(clusters[-1][1], leaf[1])
            clusters[-1][2] |= set(leaf[2])
        else:
            clusters.append([leaf[0], leaf[1], set(leaf[2])])
    for a, b, kinds in clusters:
        da = fam._coeffs_internal((a,), prec)[::-1]
        db = fam._coeffs_internal((b,), prec)[::-1]
        for kind in sorted(kinds):
            pick = {DROP: lambda d: d[0], ZERO: lambda d: d[-1],
                    PAIR: lambda d: _hurwitz_det(d, prec)}[kind]
            sa, sb = _sgn(pick(da)), _sgn(pick(db))
            status = "sign" if (sa and sb and sa != sb) else "possible"
            out.append(_Root(a, b, status, kind))
    return out, ok


def _witness(fam, x, y, prec: int):
    """(rhp count, point) at a simple rational inside (x, y), or (None, point).

    Routh's array first; if it is singular at every try, exact data get certified root
    enclosures (:func:`_rhp_exact`), ball data the coefficient-sign test: in a gap there is
    no root on the axis, so a polynomial that is not Hurwitz has a root in Re s > 0 —
    returned as −1 (unstable, count unknown).
    """
    pts = [_simple_point(x, y), x + (y - x) / 3, x + 2 * (y - x) / 3]
    for t in pts:
        desc = fam._coeffs_internal((t,), prec)[::-1]
        r = _routh(desc, prec)
        if r is not None:
            return r, t
    t = pts[0]
    desc = fam._coeffs_internal((t,), prec)[::-1]
    if all(_is_exact_value(c) for c in desc):
        try:
            return _rhp_exact(desc[::-1]), t
        except AssumptionError:  # pragma: no cover - a gap has no root on the axis
            return None, t
    sn = _sgn(desc[0])
    with _flint().ctx.workprec(prec):
        if sn in (1, -1) and any(c * sn <= 0 for c in desc[1:]):
            return -1, t
    return None, t


def _scan(fam, ua, ub, rel_width, prec: int, method: str, final: bool = True) -> _Scan:
    """Candidates, clusters and witnessed gaps on [ua, ub] (internal variable)."""
    flint = _flint()
    scale = max(abs(ua), abs(ub))
    width = _width_fn(rel_width, scale if scale > 0 else flint.fmpq(1))
    all_unstable = None
    if method == "exact":
        roots, ok, all_unstable = _roots_exact(fam, ua, ub, width, prec)
        lo_ext, hi_ext = ua, ub
    else:
        lo_ext = ua - width(ua, ua)
        if fam.squared[0] and lo_ext < 0 <= ua:
            lo_ext = flint.fmpq(0) if ua > 0 else ua
        hi_ext = ub + width(ub, ub)
        if method == "ball":
            try:
                roots, ok, all_unstable = _roots_ball(fam, lo_ext, hi_ext, width, prec, final)
            except _Imprecise:
                return _Scan([], False, prec, method, None, width)
        else:
            roots, ok = _scan_generic(fam, lo_ext, hi_ext, width, prec)
    if all_unstable is not None:
        return _Scan([], True, prec, method, all_unstable, width)
    # clusters: overlapping brackets (of any kind), clipped to the range
    roots = [r for r in roots if r.hi >= ua and r.lo <= ub]
    clusters: list[list] = []
    for r in sorted(roots, key=lambda r: (r.lo, r.hi)):
        if clusters and r.lo <= clusters[-1][1]:
            clusters[-1][1] = max(clusters[-1][1], r.hi)
            clusters[-1][2].append(r)
        else:
            clusters.append([r.lo, r.hi, [r]])
    items = []
    pos = ua
    for lo, hi, rs in clusters:
        lo_c, hi_c = max(lo, ua), min(hi, ub)
        if lo_c > pos:
            rhp, t = _witness(fam, pos, lo_c, prec)
            ok = ok and rhp is not None
            items.append(("gap", pos, lo_c, rhp, t))
        items.append(("cluster", lo_c, hi_c, rs))
        pos = max(pos, hi_c)
    if pos < ub:
        rhp, t = _witness(fam, pos, ub, prec)
        ok = ok and rhp is not None
        items.append(("gap", pos, ub, rhp, t))
    for i, it in enumerate(items):
        if it[0] == "cluster" and _cluster_undecided(items, i, width):
            ok = False
    return _Scan(items, ok, prec, method, None, width)


def _sides(items, i):
    """Stable states (True/False/None) of the gaps left and right of item i."""
    def st(j):
        if 0 <= j < len(items) and items[j][0] == "gap" and items[j][3] is not None:
            return items[j][3] == 0
        return None
    return st(i - 1), st(i + 1)


def _cluster_undecided(items, i, width) -> bool:
    """A bracket without a root certificate and without a change of state around it leaves
    the stability inside it open: when it is wider than the target (the precision limited
    the subdivision), or when both sides are stable (is there an unstable point?)."""
    _, lo, hi, rs = items[i]
    if any(r.status != "possible" for r in rs):
        return False
    s_left, s_right = _sides(items, i)
    if s_left is not None and s_right is not None and s_left != s_right:
        return False
    if hi - lo > 4 * width(lo, hi):
        return True
    return bool(s_left and s_right)


# --------------------------------------------------------------------------
# results of the one-parameter analysis
# --------------------------------------------------------------------------
def _radius_str(x) -> str:
    return "0" if x.rad() == 0 else repr(_float_up(x.rad()))


@dataclass(frozen=True)
class StabilityInterval:
    """A maximal interval of the parameter on which the closed loop's stability is constant.

    Attributes
    ----------
    lo, hi : flint.arb
        Enclosures of the endpoints: exact balls at the ends of the analysed range,
        otherwise the bracket of the boundary (which holds the true endpoint).
    stable : bool or None
        True: every root in Re s < 0 for every p strictly between the endpoints;
        False: some root in Re s > 0 (or on the axis at isolated points); None: undecided.
    rhp : tuple of int
        Number of right-half-plane roots at each witness point (one per merged piece).
    witness : tuple of flint.arb
        The points where the Routh array was evaluated.
    certificate : str
        What proves the state.
    """

    lo: Any
    hi: Any
    stable: bool | None
    rhp: tuple
    witness: tuple
    certificate: str

    __reduce__ = _reduce

    def to_dict(self, digits: int = 17) -> dict:
        """Decimal strings of the endpoints and their radii, the state and the RHP counts."""
        return {"lo": _decimal(self.lo, digits), "hi": _decimal(self.hi, digits),
                "lo_radius": _radius_str(self.lo), "hi_radius": _radius_str(self.hi),
                "stable": self.stable, "rhp": list(self.rhp)}


@dataclass(frozen=True)
class StabilityBoundary:
    """A bracket of the parameter holding a zero of a_n, a_0 or Δ_{n−1}.

    Attributes
    ----------
    where : flint.arb
        Enclosure of the bracket (of the boundary point, when ``unique``).
    kinds : tuple of str
        Which candidate functions vanish in it (:data:`DROP`, :data:`ZERO`, :data:`PAIR`).
    changes_stability : bool or None
        The states on the two sides differ (None: a side is undecided or absent).
    unique : bool
        Exactly one candidate zero, and it is a single point (exact root, or a sign
        change with a derivative that does not vanish on the bracket).
    certified : bool
        A zero certainly lies in the bracket (a root certificate, or the change of the
        right-half-plane count across it).
    rhp_left, rhp_right : int or None
        Right-half-plane root counts on the two sides.
    method : str
        How the bracket was found and certified.
    crossing : str
        What crosses (from the counts): a pair ±jω, a real root through 0, or ∞.
    omega_estimate : float or None
        ``|Im s|`` of the float64 root nearest the imaginary axis at the bracket's midpoint —
        an estimate (numpy.roots), not certified.
    """

    where: Any
    kinds: tuple
    changes_stability: bool | None
    unique: bool
    certified: bool
    rhp_left: int | None
    rhp_right: int | None
    method: str
    crossing: str
    omega_estimate: float | None

    __reduce__ = _reduce

    def to_dict(self, digits: int = 17) -> dict:
        """The boundary as JSON-ready values (decimal strings for the enclosure)."""
        return {"value": _decimal(self.where, digits), "radius": _radius_str(self.where),
                "kinds": list(self.kinds), "changes_stability": self.changes_stability,
                "unique": self.unique, "certified": self.certified, "rhp_left": self.rhp_left,
                "rhp_right": self.rhp_right, "method": self.method, "crossing": self.crossing,
                "omega_estimate": self.omega_estimate}


@dataclass(frozen=True)
class StabilityIntervals:
    """The result of :func:`stability_intervals`.

    The loop is stable on every open interval of ``stable``, unstable on every
    interval of ``unstable``, and ``undecided`` lists what could not be decided
    at the precision limit (empty when ``complete``).  Inside a boundary bracket
    that is not ``unique`` the stability is not resolved finer than the bracket.

    Attributes
    ----------
    parameter : str
    lo, hi : flint.arb
        The analysed range.
    intervals : tuple of StabilityInterval
        All intervals in order.
    boundaries : tuple of StabilityBoundary
        Every bracket holding a candidate zero, in order.
    undecided : tuple of (flint.arb, flint.arb)
        Ranges whose stability is not decided.
    prec : int
        Working precision of the final pass (bits).
    method : str
        ``exact`` (rational arithmetic), ``ball`` (polynomial family in ball arithmetic)
        or ``generic`` (subdivision with interval evaluation).
    description : str
        The family analysed.
    """

    parameter: str
    lo: Any
    hi: Any
    intervals: tuple
    boundaries: tuple
    undecided: tuple
    prec: int
    method: str
    description: str

    __reduce__ = _reduce

    @property
    def stable(self) -> tuple:
        """The stable intervals."""
        return tuple(i for i in self.intervals if i.stable is True)

    @property
    def unstable(self) -> tuple:
        """The unstable intervals."""
        return tuple(i for i in self.intervals if i.stable is False)

    @property
    def complete(self) -> bool:
        """Every part of the range is decided."""
        return not self.undecided

    @property
    def degree_drops(self) -> tuple:
        """Boundaries where the leading coefficient a_n may vanish."""
        return tuple(b for b in self.boundaries if DROP in b.kinds)

    def state(self, p) -> bool | None:
        """True/False if p lies certainly inside a stable/unstable interval, else None.

        Parameters
        ----------
        p : float
            A parameter value.

        Returns
        -------
        bool or None

        Examples
        --------
        >>> res = stability_intervals(polynomial_family([1, 3, 3, [1, 1]], "k"), -5, 20)
        >>> res.state(0.0), res.state(10.0), res.state(8.0)
        (True, False, None)
        """
        x = _ball(_q(p, "p"), 128)
        for i in self.intervals:
            above = x > i.lo or (i.lo is self.intervals[0].lo and i.lo.is_exact() and x >= i.lo)
            below = x < i.hi or (i.hi is self.intervals[-1].hi and i.hi.is_exact() and x <= i.hi)
            if above and below:
                return i.stable
        return None

    def to_dict(self, digits: int = 17) -> dict:
        """JSON-ready summary: stable/unstable intervals and boundaries as decimal strings.

        Parameters
        ----------
        digits : int
            Significant digits of the decimal strings.

        Returns
        -------
        dict
            Keys ``parameter``, ``range``, ``complete``, ``stable_intervals``,
            ``unstable_intervals``, ``boundaries``, ``undecided``, ``prec``, ``method``.

        Examples
        --------
        >>> res = stability_intervals(polynomial_family([1, 3, 3, [1, 1]], "k"), 0, 20)
        >>> res.to_dict()["stable_intervals"][0]["hi"]
        '8.0000000000000000'
        """
        return {"parameter": self.parameter,
                "range": [_decimal(self.lo, digits), _decimal(self.hi, digits)],
                "complete": self.complete,
                "stable_intervals": [i.to_dict(digits) for i in self.stable],
                "unstable_intervals": [i.to_dict(digits) for i in self.unstable],
                "boundaries": [b.to_dict(digits) for b in self.boundaries],
                "undecided": [[_decimal(a, digits), _decimal(b, digits)]
                              for a, b in self.undecided],
                "prec": self.prec, "method": self.method}


_ROOT_METHOD = {
    "exact": "exact real-root isolation in Q[{v}] (fmpq_poly.complex_roots), multiplicity {m}",
    "unique": "certified sign change with derivative enclosure excluding 0 (ball arithmetic, "
              "{prec} bits): exactly one simple root",
    "sign": "certified sign change across the bracket: an odd number of roots",
    "possible": "enclosure contains 0 at the finest width (no root proved)",
}


def _count(rhp):
    """A witness result as a right-half-plane count (−1, "at least one", becomes None)."""
    return None if rhp is None or rhp < 0 else rhp


def _crossing(kinds, left, right) -> str:
    if left is None or right is None:
        return "unknown (a side is undecided or outside the range)"
    if left == right:
        return f"no change of the right-half-plane count ({left} on both sides)"
    d = abs(left - right)
    what = []
    if PAIR in kinds and d % 2 == 0:
        what.append("a pair ±jω crosses the imaginary axis")
    if ZERO in kinds and d % 2 == 1:
        what.append("a real root crosses s = 0")
    if DROP in kinds:
        what.append("a root passes through ∞ (degree drop)")
    return (" or ".join(what) or "roots cross the imaginary axis") + \
        f" (right-half-plane roots {left} → {right})"


def _omega_estimate(fam, u) -> float | None:
    try:
        with np.errstate(all="ignore"):
            c = np.array([float(_ball(v, 64).mid()) for v in fam._coeffs_internal((u,), 64)[::-1]])
            if not np.isfinite(c).all() or c[0] == 0 or len(c) < 2:
                return None
            r = np.roots(c)
        if not len(r):
            return None
        k = int(np.argmin(np.abs(r.real)))
        return float(abs(r[k].imag))
    except (ValueError, np.linalg.LinAlgError, TypeError):  # pragma: no cover
        return None


def stability_intervals(family: CharacteristicFamily, lo, hi, *, rel_width: float = 1e-12,
                        prec: int = 128, max_prec: int = 4096) -> StabilityIntervals:
    """Certified stability intervals of a one-parameter family over p ∈ [lo, hi].

    Every p where the closed loop changes stability is enclosed in a bracket of
    relative width ``rel_width`` (stability boundaries: a₀(p) = 0, a real root
    through 0; Δ_{n−1}(p) = 0 with a change of the right-half-plane count, a pair ±jω;
    a_n(p) = 0, a degree drop), and the state between brackets is proved by Routh's
    array at one interior point; see the module docstring for the argument.  Exact
    families (rational data) are analysed in exact arithmetic, polynomial families
    with ball coefficients by certified subdivision with Taylor-form enclosures
    (Δ_{n−1} interpolated in ball arithmetic at Chebyshev nodes, piecewise on
    sub-ranges spanning a factor ≤ 2), callable families by subdivision with interval
    evaluation.  The precision is doubled until everything is decided or
    ``max_prec`` is reached (then ``undecided`` says what is left).

    Parameters
    ----------
    family : CharacteristicFamily
        A one-parameter family (:func:`polynomial_family`, :func:`loop_family`,
        :func:`callable_family`).
    lo, hi : float, int, str or Fraction
        The range, lo < hi (taken exactly).  A squared parameter (a frequency scale)
        needs lo ≥ 0.
    rel_width : float
        Target relative width of the boundary brackets, in (0, 0.01].
    prec : int
        Initial working precision in bits.
    max_prec : int
        Largest precision tried.

    Returns
    -------
    StabilityIntervals

    Raises
    ------
    CertificationError
        The subdivision did not terminate within its budget at ``max_prec``.

    Examples
    --------
    s² + (k − 1)s + 2 − k: stable iff 1 < k < 2 (Routh for a quadratic: both
    coefficients positive); k = 1 is a pair ±j√1 crossing (Δ₁ = a₁ = 0), k = 2 a real
    root through s = 0:

    >>> fam = polynomial_family([1, [1, -1], [-1, 2]], "k")
    >>> res = stability_intervals(fam, 0, 3)
    >>> [(float(i.lo), float(i.hi)) for i in res.stable]
    [(1.0, 2.0)]
    >>> [b.crossing for b in res.boundaries]          # doctest: +NORMALIZE_WHITESPACE
    ['a pair ±jω crosses the imaginary axis (right-half-plane roots 2 → 0)',
     'a real root crosses s = 0 (right-half-plane roots 0 → 1)']
    """
    if not isinstance(family, CharacteristicFamily):
        raise ValueError(f"family must be a CharacteristicFamily, got {type(family).__name__}")
    if len(family.parameters) != 1:
        raise ValueError(f"stability_intervals needs a one-parameter family, this one has "
                         f"{family.parameters}; use stability_map for two")
    a, b = _q(lo, "lo"), _q(hi, "hi")
    if not (_is_exact_value(a) and _is_exact_value(b)):
        raise ValueError("lo and hi must be numbers, not balls")
    if not a < b:
        raise ValueError(f"the range must have lo < hi, got [{lo}, {hi}]")
    rel_width = _validate.positive(rel_width, "rel_width")
    if rel_width > 0.01:
        raise ValueError(f"rel_width must be <= 0.01, got {rel_width}")
    prec = _validate.prec(prec, minimum=32)
    max_prec = _validate.prec(max_prec, minimum=prec)
    if max_prec > _MAX_PREC:
        raise ValueError(f"max_prec must be <= {_MAX_PREC}, got {max_prec}")
    sq = family.squared[0]
    if sq and a < 0:
        raise ValueError(f"{family.parameters[0]} is a squared parameter (p ≥ 0), got lo = {lo}")
    ua, ub = (a * a, b * b) if sq else (a, b)
    method = "exact" if family.exact else ("ball" if family.is_polynomial else "generic")
    p = prec
    while True:
        try:
            scan = _scan(family, ua, ub, rel_width, p, method, final=2 * p > max_prec)
        except CertificationError:
            if 2 * p > max_prec:
                raise
            p *= 2
            continue
        if scan.complete or 2 * p > max_prec:
            break
        p *= 2
    return _assemble(family, a, b, ua, ub, scan)


def _assemble(fam, a, b, ua, ub, scan: _Scan) -> StabilityIntervals:
    flint = _flint()
    prec = scan.prec
    sq = fam.squared[0]
    var = f"{fam.parameters[0]}²" if sq else fam.parameters[0]

    def to_p(x, y):
        with flint.ctx.workprec(prec):
            h = _hull(x, y, prec) if x != y else _ball(x, prec)
            return h.sqrt() if sq else h

    A, B = _ball(a, prec), _ball(b, prec)
    desc = fam.description
    if scan.all_unstable is not None:
        why = {ZERO: "a_0 ≡ 0: s = 0 is a root for every parameter value",
               PAIR: "Δ_{n-1} ≡ 0: for every parameter value two roots sum to 0, so some root "
                     "lies in Re s ≥ 0 (Orlando's formula)"}[scan.all_unstable]
        iv = StabilityInterval(A, B, False, (), (), why)
        return StabilityIntervals(fam.parameters[0], A, B, (iv,), (), (), prec, scan.method, desc)
    items = scan.items
    gaps = []  # (lo_enc, hi_enc, rhp, witness_p, certificate)
    bounds = []
    undecided = []
    arith = "exact rational arithmetic" if scan.method == "exact" else \
        f"ball arithmetic, {prec} bits"
    for i, it in enumerate(items):
        if it[0] == "gap":
            _, x, y, rhp, t = it
            lo_enc = to_p(items[i - 1][1], items[i - 1][2]) if i > 0 else A
            hi_enc = to_p(items[i + 1][1], items[i + 1][2]) if i + 1 < len(items) else B
            wit = to_p(t, t)
            if rhp is None:
                cert = f"Routh array undecided at the witness points ({arith})"
            elif rhp == -1:
                cert = (f"at {fam.parameters[0]} = {_decimal(wit, 12)} a coefficient has the sign "
                        "opposite to a_n or is 0 (not Hurwitz) and no root lies on the axis "
                        f"({arith}) ⇒ a root in Re s > 0; constant on the interval")
            else:
                cert = (f"Routh array at {fam.parameters[0]} = {_decimal(wit, 12)} ({arith}): no 0 "
                        f"in the first column, {rhp} sign change(s) ⇒ {rhp} root(s) in Re s > 0; "
                        "constant on the interval (a_n, a_0, Δ_{n-1} have no zero in it)")
            gaps.append([lo_enc, hi_enc, rhp, wit, cert, i])
        else:
            _, x, y, rs = it
            left = items[i - 1][3] if i > 0 and items[i - 1][0] == "gap" else None
            right = items[i + 1][3] if i + 1 < len(items) and items[i + 1][0] == "gap" else None
            s_left = None if left is None else left == 0
            s_right = None if right is None else right == 0
            left, right = _count(left), _count(right)
            kinds = tuple(sorted({r.kind for r in rs}))
            unique = len(rs) == 1 and rs[0].status in ("exact", "unique")
            changes = None if s_left is None or s_right is None else s_left != s_right
            certified = any(r.status != "possible" for r in rs) or bool(changes) or (
                left is not None and right is not None and left != right)
            method = "; ".join(
                f"{r.kind}: " + _ROOT_METHOD[r.status].format(v=var, m=r.mult, prec=prec)
                for r in rs)
            where = to_p(x, y)
            mid_u = (x + y) / 2
            bounds.append(StabilityBoundary(
                where, kinds, changes, unique, certified, left, right, method,
                _crossing(kinds, left, right), _omega_estimate(fam, mid_u)))
            if _cluster_undecided(items, i, scan.width):
                undecided.append((where, where))
    # merge unstable neighbours across a bracket; keep stable ones separate
    intervals = []
    for g in gaps:
        lo_enc, hi_enc, rhp, wit, cert, idx = g
        stable = None if rhp is None else rhp == 0
        if intervals and stable is False and intervals[-1].stable is False \
                and intervals[-1]._idx + 2 == idx:
            prev = intervals[-1]
            merged = StabilityInterval(prev.lo, hi_enc, False, prev.rhp + (_count(rhp),),
                                       prev.witness + (wit,), prev.certificate + " | " + cert)
            object.__setattr__(merged, "_idx", idx)
            intervals[-1] = merged
            continue
        iv = StabilityInterval(lo_enc, hi_enc, stable, () if rhp is None else (_count(rhp),),
                               (wit,), cert)
        object.__setattr__(iv, "_idx", idx)
        intervals.append(iv)
        if stable is None:
            undecided.append((lo_enc, hi_enc))
    for iv in intervals:
        object.__delattr__(iv, "_idx")
    return StabilityIntervals(fam.parameters[0], A, B, tuple(intervals), tuple(bounds),
                              tuple(undecided), prec, scan.method, desc)


# --------------------------------------------------------------------------
# two parameters: a certified map by subdivision
# --------------------------------------------------------------------------
@dataclass(frozen=True)
class MapBox:
    """One leaf of a :class:`StabilityMap`: a box, its status and what proves it.

    Attributes
    ----------
    level : int
        Subdivision level (the box is 2^−level of the map's box along each axis).
    index : tuple of int
        (i, j): position along the first and second parameter at that level.
    bounds : tuple of fmpq
        (lo1, hi1, lo2, hi2), exact.
    status : str
        ``"stable"``, ``"unstable"`` or ``"undecided"``.
    certificate : str
        ``"zero-exclusion"`` (a_n, a_0, Δ_{n−1} certainly nonzero on the box, state
        from Routh's array at the centre), ``"coefficient sign"`` (some a_k·a_n ≤ 0 on
        the whole box) or ``""`` (undecided).
    rhp : int or None
        Right-half-plane roots at the centre (zero-exclusion boxes).
    """

    level: int
    index: tuple
    bounds: tuple
    status: str
    certificate: str
    rhp: int | None

    def float_bounds(self) -> tuple[float, float, float, float]:
        """(lo1, hi1, lo2, hi2) rounded to float64 (for plots; the exact ones are ``bounds``)."""
        return tuple(float(v) for v in self.bounds)


@dataclass(frozen=True)
class StabilityMap:
    """The result of :func:`stability_map`: leaves of a quadtree over the box.

    Attributes
    ----------
    parameters : tuple of str
    box : tuple of fmpq
        (lo1, hi1, lo2, hi2), exact.
    depth : int
        Finest subdivision level: the resolution is 2^depth per axis.
    boxes : tuple of MapBox
        The leaves (they tile the box).
    prec : int
        Working precision (bits).
    description : str
    """

    parameters: tuple
    box: tuple
    depth: int
    boxes: tuple
    prec: int
    description: str

    @property
    def counts(self) -> dict[str, int]:
        """Number of leaves per status."""
        out = {"stable": 0, "unstable": 0, "undecided": 0}
        for b in self.boxes:
            out[b.status] += 1
        return out

    @property
    def fractions(self) -> dict[str, float]:
        """Fraction of the box's area per status (exact dyadic sums, as floats)."""
        acc = {"stable": Fraction(0), "unstable": Fraction(0), "undecided": Fraction(0)}
        for b in self.boxes:
            acc[b.status] += Fraction(1, 4 ** b.level)
        return {k: float(v) for k, v in acc.items()}

    def grid(self) -> np.ndarray:
        """The map rasterised at the finest level: int8 array of shape (2^depth, 2^depth),
        [i, j] for the i-th cell of the first parameter and j-th of the second;
        1 stable, 0 unstable, −1 undecided.

        Returns
        -------
        numpy.ndarray

        Examples
        --------
        >>> m = stability_map(polynomial_family([1, 1, {(1, 0): 1}, {(0, 1): 1}], ("p", "q")),
        ...                   ((0.5, 1.5), (0.5, 1.5)), depth=3)
        >>> m.grid().shape
        (8, 8)
        """
        n = 2 ** self.depth
        g = np.full((n, n), -1, dtype=np.int8)
        code = {"stable": 1, "unstable": 0, "undecided": -1}
        for b in self.boxes:
            k = 2 ** (self.depth - b.level)
            i, j = b.index
            g[i * k:(i + 1) * k, j * k:(j + 1) * k] = code[b.status]
        return g

    def to_dict(self) -> dict:
        """Counts, area fractions and the leaves with float bounds (JSON-ready).

        Returns
        -------
        dict

        Examples
        --------
        s² + p s + q is stable iff p > 0 and q > 0, a quarter of the box; the certified
        fractions bracket it:

        >>> m = stability_map(polynomial_family([1, {(1, 0): 1}, {(0, 1): 1}], ("p", "q")),
        ...                   ((-1, 1), (-1, 1)), depth=4)
        >>> f = m.to_dict()["fractions"]
        >>> f["stable"] <= 0.25 <= f["stable"] + f["undecided"], f["unstable"] <= 0.75
        (True, True)
        """
        return {"parameters": list(self.parameters),
                "box": [float(v) for v in self.box], "depth": self.depth,
                "counts": self.counts, "fractions": self.fractions, "prec": self.prec,
                "boxes": [{"bounds": list(b.float_bounds()), "status": b.status,
                           "certificate": b.certificate, "rhp": b.rhp} for b in self.boxes]}


def _classify_box(fam, balls, centre, prec, region=None, local=None):
    """(status, certificate, rhp) of one box from coefficient enclosures on it, or None.

    With a bivariate ``region`` representation (:class:`_Bivariate`) and the box in its
    local coordinates, a_n, a_0 and Δ_{n−1} are enclosed by their Taylor form on the box
    (tight); otherwise by interval evaluation of the coefficients and a ball determinant."""
    desc = fam._coeffs_internal(fam._internal(balls, prec), prec)[::-1]
    sn = _sgn(desc[0])
    if sn not in (1, -1):
        if region is None:
            return None
        sn = _sgn(_biv_range(region.lead, *local, region.prec))
        if sn not in (1, -1):
            return None
    with _flint().ctx.workprec(prec):
        for c in desc[1:]:
            if c * sn <= 0:
                return "unstable", "coefficient sign", None
    if region is not None:
        naive = {id(region.lead): desc[0], id(region.const): desc[-1]}
        ok = all(_sgn(naive[id(g)]) not in (None, 0) if id(g) in naive
                 and _sgn(naive[id(g)]) not in (None, 0)
                 else _sgn(_biv_range(g, *local, region.prec)) not in (None, 0)
                 for g in (region.lead, region.const, region.delta))
        wprec = region.prec
    else:
        ok = _sgn(desc[-1]) not in (None, 0) and _sgn(_hurwitz_det(desc, prec)) not in (None, 0)
        wprec = prec
    if ok:
        rhp = _routh(fam._coeffs_internal(fam._internal(centre, wprec), wprec)[::-1], wprec)
        if rhp is not None:
            return ("stable" if rhp == 0 else "unstable"), "zero-exclusion", rhp
    return None


class _Bivariate(NamedTuple):
    """a_n, a_0 and Δ_{n−1} of a two-parameter polynomial family on a region
    [x0, x1] × [y0, y1] of the internal variables, in local coordinates s, t ∈ [−1, 1]
    (u1 = c1 + r1 s, u2 = c2 + r2 t): each a list of arb_poly in t, the coefficients of
    s^0, s^1, …"""

    region: tuple
    lead: list
    const: list
    delta: list
    prec: int


def _local_dict(d: dict, region, prec: int) -> list:
    """A polynomial {(e1, e2): c} in (u1, u2) as [P_i(t)] with Σ_i P_i(t) s^i."""
    flint = _flint()
    x0, x1, y0, y1 = region
    with flint.ctx.workprec(prec):
        S = flint.arb_poly([_ball((x0 + x1) / 2, prec), _ball((x1 - x0) / 2, prec)])
        T = flint.arb_poly([_ball((y0 + y1) / 2, prec), _ball((y1 - y0) / 2, prec)])
        deg1 = max((e[0] for e in d), default=0)
        out = [flint.arb_poly([0]) for _ in range(deg1 + 1)]
        for (e1, e2), c in d.items():
            ts = (T ** e2) * _ball(c, prec)
            for i, a in enumerate((S ** e1).coeffs()):
                out[i] = out[i] + ts * a
        return out


def _bivariate(fam, region, prec: int, max_prec: int) -> _Bivariate | None:
    """The region's representation: Δ_{n−1}(s, t) interpolated on a Chebyshev tensor grid of
    ball determinants (degrees bounded per variable as in :func:`_degree_bound`), refused
    (None) if fewer than 20 bits survive at ``max_prec``; a_n and a_0 substituted exactly."""
    flint = _flint()
    x0, x1, y0, y1 = region
    while True:
        dicts = fam._dicts(prec)
        n = len(dicts) - 1
        degs1 = [max((e[0] for e in d), default=-1) for d in dicts][::-1]
        degs2 = [max((e[1] for e in d), default=-1) for d in dicts][::-1]
        D1, D2 = _degree_bound(degs1), _degree_bound(degs2)
        lead, const = _local_dict(dicts[n], region, prec), _local_dict(dicts[0], region, prec)
        with flint.ctx.workprec(prec):
            lead, const = _with_transpose(lead), _with_transpose(const)
        if n < 2:
            return _Bivariate(region, lead, const, _with_transpose([flint.arb_poly([1])]), prec)
        if D1 < 0 or D2 < 0:
            return _Bivariate(region, lead, const, _with_transpose([flint.arb_poly([0])]), prec)
        sn, tn = _cheb_nodes(D1 + 1), _cheb_nodes(D2 + 1)
        c1, r1, c2, r2 = (x0 + x1) / 2, (x1 - x0) / 2, (y0 + y1) / 2, (y1 - y0) / 2

        def delta_at(s_, t_):
            us = (c1 + r1 * s_, c2 + r2 * t_)
            return _hurwitz_det(fam._coeffs_internal(us, prec)[::-1], prec)

        with flint.ctx.workprec(prec):
            tb = [_ball(t, prec) for t in tn]
            rows = []
            for s_ in sn:
                p = flint.arb_poly.interpolate(tb, [delta_at(s_, t) for t in tn],
                                               algorithm="newton").coeffs()
                rows.append(p + [flint.arb(0)] * (D2 + 1 - len(p)))
            sb = [_ball(x, prec) for x in sn]
            cols = []
            for j in range(D2 + 1):
                q = flint.arb_poly.interpolate(sb, [row[j] for row in rows],
                                               algorithm="newton").coeffs()
                cols.append(q + [flint.arb(0)] * (D1 + 1 - len(q)))
            delta = [flint.arb_poly([cols[j][i] for j in range(D2 + 1)]) for i in range(D1 + 1)]
            s_, t_ = flint.fmpq(1, 3), flint.fmpq(1, 5)
            got = sum((P(_ball(t_, prec)) * _ball(s_, prec) ** i for i, P in enumerate(delta)),
                      flint.arb(0))
            ref = delta_at(s_, t_)
            if not got.overlaps(ref):  # pragma: no cover - the degree bounds are theorems
                raise CertificationError(
                    "Δ_{n-1}: 2-D interpolation disagrees with the degree bound")
            good = 0 not in got and got.rad() <= abs(got.mid()) * flint.arb(2) ** -20
        if good:
            with flint.ctx.workprec(prec):
                return _Bivariate(region, lead, const, _with_transpose(delta), prec)
        if 2 * prec > max_prec:
            return None
        prec *= 2


def _with_transpose(polys: list) -> tuple:
    """(P_i(t) per power of s, R_j(s) per power of t) of one bivariate polynomial."""
    flint = _flint()
    cols = [P.coeffs() for P in polys]
    width = max((len(c) for c in cols), default=1)
    R = [flint.arb_poly([c[j] if j < len(c) else flint.arb(0) for c in cols])
         for j in range(width)]
    return polys, R


def _biv_range(rep: tuple, s0, s1, t0, t1, prec: int):
    """Enclosure of g(s, t) = Σ_i P_i(t) s^i = Σ_j R_j(s) t^j on [s0, s1] × [t0, t1]: the
    Taylor form at the centre, q_00 + Σ_{(k,j)≠(0,0)} |q_kj| r_s^k r_t^j · [−1, 1] (shift
    every R_j in s, regroup by powers of s, shift in t, then Horner at the zero-centred
    ball [−r_t, r_t], which bounds Σ_j q_kj t^j by q_k0 ± Σ_{j≥1} |q_kj| r_t^j)."""
    flint = _flint()
    _P, R = rep
    with flint.ctx.workprec(prec):
        sc, tc = _ball((s0 + s1) / 2, prec), _ball((t0 + t1) / 2, prec)
        rs, rt = _ball((s1 - s0) / 2, prec).upper(), _ball((t1 - t0) / 2, prec).upper()
        sshift, tshift = flint.arb_poly([sc, 1]), flint.arb_poly([tc, 1])
        shifted = [Rj(sshift).coeffs() for Rj in R]
        m = max((len(c) for c in shifted), default=1)
        zero = flint.arb(0)
        T0 = flint.arb(0, rt)
        total = None
        rsk = flint.arb(1)
        for k in range(m):
            Qk = flint.arb_poly([c[k] if k < len(c) else zero for c in shifted])(tshift)
            v = Qk(T0)
            if total is None:
                total = v
            else:
                total = total + abs(v).upper() * rsk * flint.arb(0, 1)
            rsk = rsk * rs
        return total if total is not None else zero


def _region_level(box, squared, ratio: int = 4) -> int:
    """The quadtree level from which every box spans at most a factor ``ratio`` of its
    internal variables away from 0 (the regions of the bivariate representation)."""
    (l1, h1, l2, h2) = box
    level = 0
    for lo, hi, sq in ((l1, h1, squared[0]), (l2, h2, squared[1])):
        k = 0
        while k < 12:
            w = (hi - lo) / 2 ** k
            worst = 1
            for lo_b in (lo, hi - w):
                a, b = lo_b, lo_b + w
                if sq:
                    a, b = a * a, b * b
                if a > 0:
                    worst = max(worst, float(b / a))
                elif b < 0:
                    worst = max(worst, float(a / b))
            if worst <= ratio:
                break
            k += 1
        level = max(level, k)
    return level


def stability_map(family: CharacteristicFamily, box, *, depth: int = 6, prec: int = 128,
                  max_prec: int = 2048) -> StabilityMap:
    """A certified stability map over a box of two parameters.

    The box is subdivided (quadtree) down to 2^−``depth`` of its sides; each box is

    * **proved stable or unstable** by *zero-exclusion*: the enclosures of a_n, a_0 and
      Δ_{n−1} over the box exclude 0, so no root meets the imaginary axis and the degree
      does not drop anywhere on the (connected) box, and the state is that of its centre
      (Routh's array).  For a polynomial family the enclosures are Taylor forms of a_n,
      a_0 and of Δ_{n−1}(u₁, u₂) itself, interpolated once per region (boxes spanning at
      most a factor 4 of each internal variable) on a Chebyshev tensor grid of ball
      Hurwitz determinants, at ≥ 256 bits and more until 20 bits survive; for a callable
      family, interval evaluation of the coefficients and a ball determinant; or
    * **proved unstable** by a *coefficient sign*: a_k·a_n ≤ 0 on the whole box for some
      k < n, while a Hurwitz polynomial has all its coefficients strictly of one sign;
    * otherwise split, and **undecided** at the finest level.

    Parameters
    ----------
    family : CharacteristicFamily
        A two-parameter family.
    box : ((lo1, hi1), (lo2, hi2))
        The parameter ranges (numbers, taken exactly); a squared parameter needs lo ≥ 0.
    depth : int
        Finest level, 0 ≤ depth ≤ 12.
    prec : int
        Working precision in bits (coefficient enclosures, Routh at the centres).
    max_prec : int
        Largest precision of the bivariate interpolation of Δ_{n−1}; a region where it
        keeps fewer than 20 bits falls back to interval evaluation.

    Returns
    -------
    StabilityMap

    Examples
    --------
    s³ + a s² + b s + 1 is stable iff a > 0, b > 0 and ab > 1 (Routh).  Every box proved
    stable lies in that region, every box proved unstable outside it:

    >>> fam = polynomial_family([1, {(1, 0): 1}, {(0, 1): 1}, 1], ("a", "b"))
    >>> m = stability_map(fam, ((0, 4), (0, 4)), depth=5)
    >>> all(float(b.bounds[0] * b.bounds[2]) >= 1 for b in m.boxes if b.status == "stable")
    True
    >>> all(float(b.bounds[1] * b.bounds[3]) <= 1 for b in m.boxes if b.status == "unstable")
    True
    >>> m.counts["undecided"] < m.counts["stable"]
    True
    """
    flint = _flint()
    if not isinstance(family, CharacteristicFamily):
        raise ValueError(f"family must be a CharacteristicFamily, got {type(family).__name__}")
    if len(family.parameters) != 2:
        raise ValueError(f"stability_map needs a two-parameter family, this one has "
                         f"{family.parameters}")
    try:
        (l1, h1), (l2, h2) = box
    except (TypeError, ValueError) as exc:
        raise ValueError(f"box must be ((lo1, hi1), (lo2, hi2)), got {box!r}") from exc
    l1, h1, l2, h2 = (_q(v, n) for v, n in ((l1, "lo1"), (h1, "hi1"), (l2, "lo2"), (h2, "hi2")))
    if not all(_is_exact_value(v) for v in (l1, h1, l2, h2)):
        raise ValueError("the box bounds must be numbers, not balls")
    if not (l1 < h1 and l2 < h2):
        raise ValueError("the box must have lo < hi along both axes")
    for lo_, name, sq in ((l1, family.parameters[0], family.squared[0]),
                          (l2, family.parameters[1], family.squared[1])):
        if sq and lo_ < 0:
            raise ValueError(f"{name} is a squared parameter (≥ 0), got lo = {lo_}")
    depth = _validate.integer(depth, "depth", minimum=0, maximum=12)
    prec = _validate.prec(prec, minimum=32)
    max_prec = _validate.prec(max_prec, minimum=prec)
    if max_prec > _MAX_PREC:
        raise ValueError(f"max_prec must be <= {_MAX_PREC}, got {max_prec}")
    root = (l1, h1, l2, h2)
    L0 = min(_region_level(root, family.squared), depth) if family.is_polynomial else None
    regions: dict = {}

    def coords(level, i, j):
        n = flint.fmpq(2) ** level
        return (l1 + (h1 - l1) * i / n, l1 + (h1 - l1) * (i + 1) / n,
                l2 + (h2 - l2) * j / n, l2 + (h2 - l2) * (j + 1) / n)

    def internal(v, sq):
        return v * v if sq else v

    def region_of(level, i, j):
        """The bivariate representation of the level-L0 box holding this one, and the box
        in its local coordinates."""
        k = level - L0
        key = (i >> k, j >> k)
        if key not in regions:
            a1_, b1_, a2_, b2_ = coords(L0, *key)
            sq1, sq2 = family.squared
            reg = (internal(a1_, sq1), internal(b1_, sq1), internal(a2_, sq2), internal(b2_, sq2))
            regions[key] = _bivariate(family, reg, min(max(prec, 256), max_prec), max_prec)
        rep = regions[key]
        if rep is None:
            return None, None
        x0, x1, y0, y1 = rep.region
        a1_, b1_, a2_, b2_ = coords(level, i, j)
        sq1, sq2 = family.squared

        def loc(v, lo_, hi_):
            return (2 * v - lo_ - hi_) / (hi_ - lo_)
        return rep, (loc(internal(a1_, sq1), x0, x1), loc(internal(b1_, sq1), x0, x1),
                     loc(internal(a2_, sq2), y0, y1), loc(internal(b2_, sq2), y0, y1))

    leaves = []
    stack = [(0, 0, 0)]
    while stack:
        level, i, j = stack.pop()
        a1, b1, a2, b2 = coords(level, i, j)
        rep, local = region_of(level, i, j) if L0 is not None and level >= L0 else (None, None)
        with flint.ctx.workprec(prec):
            balls = (_hull(a1, b1, prec), _hull(a2, b2, prec))
            got = _classify_box(family, balls, ((a1 + b1) / 2, (a2 + b2) / 2), prec, rep, local)
        if got is not None:
            leaves.append(MapBox(level, (i, j), (a1, b1, a2, b2), got[0], got[1], got[2]))
        elif level < depth:
            for di in (1, 0):
                for dj in (1, 0):
                    stack.append((level + 1, 2 * i + di, 2 * j + dj))
        else:
            leaves.append(MapBox(level, (i, j), (a1, b1, a2, b2), "undecided", "", None))
    return StabilityMap(family.parameters, (l1, h1, l2, h2), depth, tuple(leaves), prec,
                        family.description)


# --------------------------------------------------------------------------
# margins with certified enclosures
# --------------------------------------------------------------------------
class Bound(NamedTuple):
    """A certified enclosure [lower, upper] of a real number, as float64 rounded outward.

    ``upper`` may be ``math.inf`` where the quantity is proved infinite or unbounded
    (an infinite gain margin), always with a note in ``Margins.notes``.
    """

    lower: float
    upper: float

    @property
    def mid(self) -> float:
        """The midpoint (or the finite end when the other is infinite)."""
        if math.isinf(self.upper) or math.isinf(self.lower):
            return self.upper if math.isinf(self.lower) else (
                self.lower if math.isinf(self.upper) and self.lower == self.upper else self.upper)
        return 0.5 * (self.lower + self.upper)

    @property
    def rel_width(self) -> float:
        """(upper − lower)/``|upper|`` (0 for an exact value, inf if unbounded)."""
        if self.lower == self.upper:
            return 0.0
        if math.isinf(self.upper) or math.isinf(self.lower):
            return math.inf
        return (self.upper - self.lower) / max(abs(self.upper), abs(self.lower))

    def contains(self, value: float, rtol: float = 0.0) -> bool:
        """lower − rtol``|value|`` ≤ value ≤ upper + rtol``|value|``."""
        value = float(value)
        slack = rtol * abs(value)
        return bool(self.lower - slack <= value <= self.upper + slack)

    @classmethod
    def of(cls, x) -> Bound:
        """The outward-rounded enclosure of an arb ball."""
        return cls(_float_down(x), _float_up(x))


@dataclass(frozen=True)
class Margins:
    """Certified stability margins of a stable unity-feedback loop L = P C.

    Every value is a :class:`Bound` whose relative width is at most ``rtol`` (unless
    exact or infinite).  Definitions (python-control's, where it has them):

    Attributes
    ----------
    gain_margin : Bound
        The one of ``gain_margin_upper``/``gain_margin_lower`` nearer to 1 on a log
        scale, as ``control.stability_margins`` returns it (inf if neither exists).
    gain_margin_upper : Bound
        k_u: the loop k·L is stable for 1 ≤ k < k_u and not at k_u (inf: stable for every
        k ≥ 1).
    gain_margin_lower : Bound
        k_l: stable for k_l < k ≤ 1 and not at k_l (0: stable for every 0 < k ≤ 1).
    phase_margin : Bound
        180° + arg L(jω_c) in (−180°, 180°] at the gain crossover with the smallest
        ``|phase margin|`` (degrees; inf if ``|L(jω)|`` never equals 1).
    gain_crossovers : tuple of Bound
        All ω_c > 0 with ``|L(jω_c)|`` = 1 (rad per time unit).
    phase_margins : tuple of Bound
        The phase margin at each crossover (degrees).
    delay_margin : Bound
        The smallest delay τ that destabilises e^{−sτ}L: min over crossovers of
        (phase margin in [0, 2π)) / ω_c (time units; inf if ``|L|`` < 1 everywhere, 0 if
        ``|L(j∞)|`` > 1).
    modulus_margin : Bound
        min over ω ≥ 0 of ``|1 + L(jω)|`` (the distance of the Nyquist curve to −1).
    hinf_S, hinf_T : Bound
        ‖S‖∞ = 1/modulus margin and ‖T‖∞ = sup ``|L/(1 + L)|`` on the imaginary axis
        (H∞ norms: the closed loop is proved stable).
    rtol : float
        Requested relative tolerance.
    prec : int
        Working precision (bits).
    notes : tuple of str
        Infinite or zero values and their reasons.
    """

    gain_margin: Bound
    gain_margin_upper: Bound
    gain_margin_lower: Bound
    phase_margin: Bound
    gain_crossovers: tuple
    phase_margins: tuple
    delay_margin: Bound
    modulus_margin: Bound
    hinf_S: Bound
    hinf_T: Bound
    rtol: float
    prec: int
    notes: tuple

    @property
    def gain_margin_db(self) -> Bound:
        """``gain_margin`` in decibels (20 log₁₀), outward rounded (−inf for 0)."""
        def db(v, up):
            if v == 0:
                return -math.inf
            if math.isinf(v):
                return math.inf
            d = 20 * math.log10(v)
            return math.nextafter(d, math.inf if up else -math.inf)
        return Bound(db(self.gain_margin.lower, False), db(self.gain_margin.upper, True))

    def to_dict(self) -> dict:
        """JSON-ready: each bound as ``{"lower": …, "upper": …}`` (floats; inf as "inf").

        Returns
        -------
        dict

        Examples
        --------
        >>> import control
        >>> d = margins(control.tf([2], [1, 1])).to_dict()
        >>> d["gain_margin_upper"]
        {'lower': 'inf', 'upper': 'inf'}
        """
        def b(x: Bound) -> dict:
            return {"lower": _num(x.lower), "upper": _num(x.upper)}
        return {"gain_margin": b(self.gain_margin), "gain_margin_db": b(self.gain_margin_db),
                "gain_margin_upper": b(self.gain_margin_upper),
                "gain_margin_lower": b(self.gain_margin_lower),
                "phase_margin_deg": b(self.phase_margin),
                "gain_crossovers": [b(x) for x in self.gain_crossovers],
                "phase_margins_deg": [b(x) for x in self.phase_margins],
                "delay_margin": b(self.delay_margin), "modulus_margin": b(self.modulus_margin),
                "hinf_S": b(self.hinf_S), "hinf_T": b(self.hinf_T), "rtol": self.rtol,
                "prec": self.prec, "notes": list(self.notes)}


def _num(v: float):
    return ("inf" if v > 0 else "-inf") if math.isinf(v) else v


def _closer_to_one(up: Bound, low: Bound) -> Bound:
    """The gain margin nearer to 1 on a log scale (python-control's choice), decided on
    the enclosures: ``|log k_u|`` ≤ ``|log k_l|`` certainly, or the reverse; else the midpoints."""
    if low.upper == 0 and math.isinf(up.lower):
        return Bound(math.inf, math.inf)
    if low.upper == 0 or (low.lower == 0 and math.isinf(up.lower) is False
                          and math.log(up.upper) <= -math.log(low.upper)):
        return up
    if math.isinf(up.lower):
        return low
    if math.log(up.upper) <= -math.log(low.upper):
        return up
    if low.lower > 0 and -math.log(low.lower) <= math.log(up.lower):
        return low
    return up if math.log(up.mid) <= -math.log(low.mid) else low


class _NeedPrecision(Exception):
    """Internal: retry at a higher precision."""


def _jw_parts(q: list, prec: int):
    """(R, I) with q(jω) = R(ω²) + jω I(ω²), as arb_poly in w = ω²."""
    flint = _flint()
    with flint.ctx.workprec(prec):
        R = [(-1) ** (k // 2) * _ball(c, prec) for k, c in enumerate(q) if k % 2 == 0]
        I = [(-1) ** (k // 2) * _ball(c, prec) for k, c in enumerate(q) if k % 2 == 1]
        return flint.arb_poly(R or [0]), flint.arb_poly(I or [0])


def _abs2(q: list, prec: int):
    """``|q(jω)|²`` as an arb_poly in w = ω²."""
    flint = _flint()
    R, I = _jw_parts(q, prec)
    with flint.ctx.workprec(prec):
        return R * R + flint.arb_poly([0, 1]) * I * I


def _reverse(p, deg: int):
    """v^deg p(1/v) (coefficients reversed, padded to ``deg``)."""
    flint = _flint()
    cs = p.coeffs()
    cs = cs + [flint.arb(0)] * (deg + 1 - len(cs))
    return flint.arb_poly(cs[::-1])


def _split_point(P, W0, prec):
    """A splitting frequency² W near W0 where the arb_poly P is certainly nonzero."""
    flint = _flint()
    with flint.ctx.workprec(prec):
        for k in range(60):
            for W in (W0 * flint.fmpq(3, 2) ** k, W0 / flint.fmpq(3, 2) ** (k + 1)):
                if _sgn(P(_ball(W, prec))) not in (None, 0):
                    return W
    raise _NeedPrecision


def _float_ratio(P, Q, W: float):
    """float64 sqrt(P(w)/Q(w)) on arrays of w (reversed polynomials beyond W, so no overflow);
    for locating candidates only — every value used as a bound is recomputed in balls."""
    p = np.array([float(c.mid()) for c in P.coeffs()][::-1])
    q = np.array([float(c.mid()) for c in Q.coeffs()][::-1])
    D = max(len(p), len(q)) - 1
    pv = np.r_[np.zeros(D + 1 - len(p)), p][::-1]
    qv = np.r_[np.zeros(D + 1 - len(q)), q][::-1]

    def f(w):
        w = np.asarray(w, dtype=float)
        with np.errstate(all="ignore"):
            near = np.polyval(p, w) / np.polyval(q, w)
            far = np.polyval(pv, 1 / w) / np.polyval(qv, 1 / w)
            r = np.where(w <= W, near, far)
            return np.sqrt(np.where(np.isfinite(r) & (r >= 0), r, np.inf))
    return f


def _certified_min(P, Q, rtol: float, prec: int, hints=(), restarts: int = 60):
    """Enclosure (lo, hi) of min over w ∈ [0, ∞] of sqrt(P(w)/Q(w)), P ≥ 0, Q ≥ 0.

    *Upper bound*: the ball value at candidate points (a float64 log-grid over the roots'
    scale, the ``hints``, local minima refined by ``scipy.optimize.minimize_scalar``).
    *Lower bound* μ = (1 − rtol/2)·upper: certified by proving H = P − μ²Q > 0 on [0, W] and
    H̃ = v^D H(1/v) > 0 on v ∈ [0, 1/W] by subdivision with Taylor-form enclosures (then
    sqrt(P/Q) > μ wherever Q > 0).  Where H is not positive the point found improves the
    upper bound and the proof restarts.
    """
    from scipy.optimize import minimize_scalar

    flint = _flint()
    D = max(P.degree(), Q.degree())
    Pv, Qv = _reverse(P, D), _reverse(Q, D)
    W = _split_point(P + Q, flint.fmpq(1), prec)
    Wf = float(W)
    ff = _float_ratio(P, Q, Wf)

    def ball_value(w):
        """sqrt(P/Q) at the exact float w ≥ 0 (w = inf: the limit), or None (Q = 0)."""
        with flint.ctx.workprec(prec):
            if math.isinf(w):
                p, q = Pv(flint.arb(0)), Qv(flint.arb(0))
            else:
                x = _ball(_q(w, "w"), prec)
                p, q = P(x), Q(x)
            if not q > 0 or not p >= 0:
                return None
            return (p / q).sqrt()

    # candidates: a log grid over the scale of the polynomials' coefficients, the hints
    def scale(poly):
        cs = [abs(float(c.mid())) for c in poly.coeffs()]
        nz = [(k, c) for k, c in enumerate(cs) if c > 0]
        if len(nz) < 2:
            return 1.0, 1.0
        (k0, c0), (k1, c1) = nz[0], nz[-1]
        return (c0 / max(cs)) ** (1 / max(1, k1 - k0)), (max(cs) / c1) ** (1 / max(1, k1 - k0))
    lows, highs = zip(scale(P), scale(Q))
    w_lo = max(min(lows) * 1e-4, 1e-30)
    w_hi = min(max(max(highs) * 1e4, 1e-28), 1e30)
    grid = np.geomspace(w_lo, max(w_hi, 10 * w_lo), 4000)
    grid = np.r_[grid, [h for h in hints if np.isfinite(h) and h > 0]]
    grid.sort()
    vals = ff(grid)
    cands = [0.0, math.inf] + [float(grid[i]) for i in _local_minima(vals)[:12]]
    best = None

    def polish(w0):
        if not (np.isfinite(w0) and w0 > 0):
            return [w0]
        lo_, hi_ = math.log(w0) - 0.05, math.log(w0) + 0.05
        try:
            r = minimize_scalar(lambda t: float(ff(math.exp(t))), bounds=(lo_, hi_),
                                method="bounded", options={"xatol": 1e-13})
            return [w0, math.exp(r.x)]
        except (ValueError, OverflowError):  # pragma: no cover
            return [w0]

    def offer(ws):
        nonlocal best
        for w in ws:
            v = ball_value(w)
            if v is not None and (best is None or v.upper() < best):
                best = v.upper()

    for w in cands:
        offer(polish(w))
    if best is None:
        raise _NeedPrecision
    for _ in range(restarts):
        with flint.ctx.workprec(prec):
            mu = _lower(best * (1 - _ball(_q(rtol, "rtol"), prec) / 2))
            mu2 = _ball(mu * mu, prec)
            H, Hv = P - mu2 * Q, Pv - mu2 * Qv
        bad = _first_nonpositive(((H, flint.fmpq(0), W), (Hv, flint.fmpq(0), 1 / W)), prec)
        if bad is None:
            return _ball(mu, prec), best
        d, t = bad
        w = float(t) if d == 0 else (1 / float(t) if t != 0 else math.inf)
        old = best
        offer(polish(w))
        if not best < old:
            raise _NeedPrecision
    raise _NeedPrecision


def _local_minima(vals: np.ndarray) -> list[int]:
    """Indices of the local minima of a sampled function, smallest value first."""
    v = np.where(np.isfinite(vals), vals, np.inf)
    idx = [i for i in range(len(v))
           if (i == 0 or v[i] <= v[i - 1]) and (i == len(v) - 1 or v[i] <= v[i + 1])
           and np.isfinite(v[i])]
    return sorted(idx, key=lambda i: v[i])


def _first_nonpositive(domains, prec: int, max_steps: int = 200000):
    """None if each arb_poly is certainly > 0 on its interval, else (domain, point) where it
    is ≤ 0 (or not provably positive at the finest width)."""
    flint = _flint()
    with flint.ctx.workprec(prec):
        for d, (g, lo, hi) in enumerate(domains):
            stack = [(lo, hi)]
            steps = 0
            tiny = (hi - lo) * flint.fmpq(1, 2 ** 60)
            while stack:
                steps += 1
                if steps > max_steps:
                    raise _NeedPrecision
                a, b = stack.pop()
                rng, centre, rest = _range(g, a, b, prec, parts=True)
                if rng > 0:
                    continue
                m = (a + b) / 2
                if not centre > 0:
                    if centre.rad() > rest and 0 in centre:
                        raise _NeedPrecision
                    return d, m
                if b - a <= tiny:
                    return d, m
                stack.append((m, b))
                stack.append((a, m))
    return None


def _axis_hints(polys: list) -> list[float]:
    """ω² of the float64 roots of the polynomials (ascending coefficients): where ``|1 + L|``
    and ``|T|`` have their sharp extrema (lightly damped closed-loop or open-loop roots)."""
    out = []
    for q in polys:
        c = np.array([float(_ball(v, 64).mid()) for v in q][::-1])
        if len(c) < 2 or not np.isfinite(c).all() or c[0] == 0:
            continue
        with np.errstate(all="ignore"):
            r = np.roots(c)
        out += [float(z.imag) ** 2 for z in r if abs(z.imag) > 0]
        out += [float(abs(z)) ** 2 for z in r if abs(z) > 0]
    return out


def _gain_family(loop: _Loop, inverse: bool) -> CharacteristicFamily:
    """χ = d_L + k n_L (k ∈ [0, 1]) or, with ``inverse``, u d_L + n_L (u = 1/k ∈ [0, 1])."""
    def build(prec):
        nL, dL = loop.loop(prec)
        a, b = (dL, nL) if not inverse else (nL, dL)
        n = max(len(a), len(b))
        out = []
        for i in range(n):
            d = {}
            if i < len(a) and not _is_zero(a[i]):
                d[(0,)] = a[i]
            if i < len(b) and not _is_zero(b[i]):
                d[(1,)] = b[i]
            out.append(d)
        return out
    return CharacteristicFamily(parameters=("u" if inverse else "k",), squared=(False,),
                                builder=build, description=loop.description)


def margins(plant, controller=None, *, x: float | None = None, sensor: str = "position",
            rtol: float = 1e-6, prec: int = 128, max_prec: int = 2048) -> Margins:
    """Gain, phase, delay and modulus margins and ‖S‖∞, ‖T‖∞ of L = P C, certified.

    The closed loop 1/(1 + L) (unity negative feedback) must be stable — proved first
    by Routh's array.  Then, in ball arithmetic on the imaginary axis (w = ω²,
    ``|q(jω)|²`` = R(w)² + w I(w)² for each polynomial q):

    * the gain margins are the ends of the stable interval around k = 1 of
      d_L + k n_L, from :func:`stability_intervals` on k ∈ [0, 1] and on u = 1/k ∈ [0, 1];
    * the gain crossovers are the roots of ``|n_L(jω)|²`` − ``|d_L(jω)|²`` in w > 0, isolated
      with a certified sign change and a nonvanishing derivative (unique simple roots),
      then bisected until the phase margin arg(−L(jω_c)) and the delay margin
      (phase margin mod 2π)/ω_c are enclosed to ``rtol``;
    * the modulus margin min ``|1 + L|`` = min sqrt(P/Q) with P = ``|χ|²``, Q = ``|d_L|²``
      and ‖T‖∞ = 1/min sqrt(P/``|n_L|²``) over w ∈ [0, ∞]: the upper bound is a ball value
      at the best of a float64 candidate search, the lower bound μ = (1 − rtol/2)·upper is
      proved by showing P − μ²Q > 0 on w ∈ [0, W] and its reversal on 1/w ∈ [0, 1/W]
      (subdivision with Taylor-form enclosures; a failure yields a better candidate);
      ‖S‖∞ is the reciprocal of the modulus margin.

    The precision is doubled when an enclosure stalls.

    Parameters
    ----------
    plant : control.TransferFunction, control.StateSpace, (num, den) or BeamModel
        The plant (a BeamModel needs ``x``), as in :func:`loop_family`.
    controller : same types, or None
        The controller (None: C = 1).
    x : float
        Sensor position on a BeamModel.
    sensor : {"position", "rate"}
        What a BeamModel's sensor measures.
    rtol : float
        Relative tolerance of every enclosure, in [1e-12, 0.1].
    prec : int
        Initial working precision (bits).
    max_prec : int
        Largest precision tried.

    Returns
    -------
    Margins

    Raises
    ------
    AssumptionError
        The closed loop is not stable (margins are defined here for stable loops).
    CertificationError
        An enclosure could not be obtained at ``max_prec`` (e.g. ``|L(jω)|`` = 1 at a
        tangency, or ``|L(0)|`` = 1).

    Examples
    --------
    L = 2/(s + 1): ``|L(jω)|`` = 1 at ω_c = √3, phase margin 180° − atan √3 = 120°, delay
    margin (2π/3)/√3; the closed loop s + 3 stays stable for every gain k > −1/2, so no
    gain margin; min ``|1 + L|`` = 1 (as ω → ∞), ‖T‖∞ = ``|T(0)|`` = 2/3:

    >>> import control, math
    >>> m = margins(control.tf([2], [1, 1]))
    >>> m.phase_margin.contains(120.0), m.gain_crossovers[0].contains(math.sqrt(3))
    (True, True)
    >>> m.delay_margin.contains(2 * math.pi / 3 / math.sqrt(3))
    True
    >>> m.modulus_margin.contains(1.0, 1e-6), m.hinf_T.contains(2 / 3)
    (True, True)
    >>> m.gain_margin_upper.upper, m.gain_margin_lower
    (inf, Bound(lower=0.0, upper=0.0))

    A third-order loop, checked against python-control:

    >>> L = control.tf([4], [1, 3, 3, 1])     # (s + 1)³ + 4k is stable for k < 2 (Routh)
    >>> m = margins(L)
    >>> m.gain_margin_upper.contains(2.0)
    True
    >>> gm, pm, sm, *_ = control.stability_margins(L)
    >>> m.gain_margin.contains(gm, 1e-9), m.phase_margin.contains(pm, 1e-9)
    (True, True)
    >>> m.modulus_margin.contains(sm, 1e-9)
    True
    """
    rtol = _validate.positive(rtol, "rtol")
    if not 1e-12 <= rtol <= 0.1:
        raise ValueError(f"rtol must lie in [1e-12, 0.1], got {rtol}")
    prec = _validate.prec(prec, minimum=32)
    max_prec = _validate.prec(max_prec, minimum=prec)
    if max_prec > _MAX_PREC:
        raise ValueError(f"max_prec must be <= {_MAX_PREC}, got {max_prec}")
    loop = _Loop(plant, controller, x, sensor, None)
    p = prec
    while True:
        try:
            return _margins_at(loop, rtol, p, max_prec)
        except _NeedPrecision:
            if 2 * p > max_prec:
                raise CertificationError(
                    f"the margins could not be enclosed to rtol = {rtol} with {p} bits") from None
            p *= 2


def _margins_at(loop: _Loop, rtol: float, prec: int, max_prec: int) -> Margins:
    flint = _flint()
    notes: list[str] = []
    nL, dL = loop.loop(prec)
    with flint.ctx.workprec(prec):
        zero = flint.fmpq(0)
        chi = [(dL[i] if i < len(dL) else zero) + (nL[i] if i < len(nL) else zero)
               for i in range(max(len(dL), len(nL)))]
    while len(chi) > 1 and _is_zero(chi[-1]):
        chi.pop()
    with flint.ctx.workprec(prec):
        rhp = _routh(chi[::-1] if all(_is_exact_value(c) for c in chi)
                     else [_ball(c, prec) for c in chi[::-1]], prec)
    if rhp is None and all(_is_exact_value(c) for c in chi):
        rhp = _rhp_exact(chi)
    if rhp is None:
        raise _NeedPrecision
    if rhp:
        raise AssumptionError(f"the closed loop is not stable ({rhp} root(s) in Re s > 0, "
                              "Routh's array); margins are defined here for stable loops")
    if len(chi) < len(dL):
        raise AssumptionError("the loop is ill-posed (1 + L(∞) = 0)")
    # -- gain margins -------------------------------------------------------------
    rw = rtol / 8
    low = stability_intervals(_gain_family(loop, False), 0, 1, rel_width=rw, prec=prec,
                              max_prec=max_prec)
    up = stability_intervals(_gain_family(loop, True), 0, 1, rel_width=rw, prec=prec,
                             max_prec=max_prec)
    last_l, last_u = low.intervals[-1], up.intervals[-1]
    if last_l.stable is not True or last_u.stable is not True:
        raise _NeedPrecision
    kl = last_l.lo
    if kl.is_exact() and kl == 0:
        g_low = Bound(0.0, 0.0)
        notes.append("no lower gain margin: the loop k·L is stable for every 0 < k ≤ 1")
    else:
        g_low = Bound(max(0.0, _float_down(kl)), _float_up(kl))
    u_star = last_u.lo
    with flint.ctx.workprec(prec):
        if u_star.lower() <= 0:
            hi_k = math.inf
            lo_k = math.inf if (u_star.is_exact() and u_star == 0) else _float_down(
                1 / _ball(_upper(u_star), prec))
            notes.append("no upper gain margin: the loop k·L is stable for every k ≥ 1"
                         if math.isinf(lo_k) else "the upper gain margin exceeds 1/rel_width")
            g_up = Bound(lo_k, hi_k)
        else:
            g_up = Bound.of(1 / u_star)
    if 0 < g_low.upper and not kl.is_exact() and kl.lower() <= 0:
        notes.append(f"the lower gain margin is at most {g_low.upper:.3g} (its bracket at k = 0 "
                     "is limited by the precision: e.g. open-loop poles on the imaginary axis "
                     "make k = 0 a multiple zero of Δ_{n-1})")
    gm = _closer_to_one(g_up, g_low)
    # -- gain crossovers: |n_L|² − |d_L|² = 0 ---------------------------------------
    C2, B2 = _abs2(nL, prec), _abs2(dL, prec)
    with flint.ctx.workprec(prec):
        G = C2 - B2
        D = max(C2.degree(), B2.degree())
        Gv = _reverse(G, D)
        if _sgn(G(flint.arb(0))) in (None, 0):
            raise CertificationError("|L(0)| = 1 (or cannot be excluded): a gain crossover at "
                                     "ω = 0 is not handled")
        at_inf = _sgn(Gv(flint.arb(0)))
        if at_inf in (None, 0):
            raise CertificationError("|L(j∞)| = 1 (or cannot be excluded): a gain crossover at "
                                     "ω = ∞ is not handled")
    W = _split_point(G, flint.fmpq(1), prec)
    width = _width_fn(rtol / 16, flint.fmpq(1))
    brackets = []
    for dom, g, hi in ((0, G, W), (1, Gv, 1 / W)):
        for r in _isolate(g, flint.fmpq(0), hi, width, prec, "gain crossover"):
            if r.status not in ("unique", "exact"):
                raise _NeedPrecision
            if dom == 1 and r.lo == 0:
                continue
            brackets.append((dom, g, r))
    crossings, pms, dms = [], [], []
    with flint.ctx.workprec(prec):
        nLp = flint.acb_poly([_ball(c, prec) for c in nL])
        dLp = flint.acb_poly([_ball(c, prec) for c in dL])
    for dom, g, r in brackets:
        w, pm, dm = _refine_crossover(g, dom, r, nLp, dLp, rtol, prec)
        with flint.ctx.workprec(prec):
            crossings.append(Bound.of(w.sqrt()))
        pms.append(pm)
        dms.append(dm)
    order = sorted(range(len(crossings)), key=lambda i: crossings[i].mid)
    crossings = [crossings[i] for i in order]
    pms = [pms[i] for i in order]
    dms = [dms[i] for i in order]
    with flint.ctx.workprec(prec):
        deg = 180 / flint.arb.pi()
        pm_deg = [Bound.of(p * deg) for p in pms]
        if not crossings:
            pmb = Bound(math.inf, math.inf)
            notes.append("no gain crossover: |L(jω)| " + ("< 1" if at_inf < 0 else "> 1") +
                         " for every ω")
        else:
            k = min(range(len(pm_deg)), key=lambda i: abs(pm_deg[i].mid))
            pmb = pm_deg[k]
        if at_inf > 0:
            dmb = Bound(0.0, 0.0)
            notes.append("|L(j∞)| > 1: arbitrarily small delays destabilise the loop")
        elif not crossings:
            dmb = Bound(math.inf, math.inf)
            notes.append("no delay margin: |L(jω)| < 1 for every ω (small-gain theorem)")
        else:
            dmb = Bound(min(_float_down(d) for d in dms), min(_float_up(d) for d in dms))
    # -- modulus margin, ‖S‖∞, ‖T‖∞ ----------------------------------------------------
    A2 = _abs2(chi, prec)
    hints = _axis_hints([chi, nL, dL])
    lo_m, hi_m = _certified_min(A2, B2, rtol, prec, hints)
    with flint.ctx.workprec(prec):
        mm = Bound(_float_down(lo_m), _float_up(hi_m))
        hs = Bound(_float_down(1 / _ball(hi_m, prec)), _float_up(1 / _ball(lo_m, prec)) if
                   lo_m > 0 else math.inf)
        lo_t, hi_t = _certified_min(A2, C2, rtol, prec, hints)
        ht = Bound(_float_down(1 / _ball(hi_t, prec)), _float_up(1 / _ball(lo_t, prec)) if
                   lo_t > 0 else math.inf)
    if math.isinf(hs.upper) or math.isinf(ht.upper):
        raise _NeedPrecision
    return Margins(gm, g_up, g_low, pmb, tuple(crossings), tuple(pm_deg), dmb, mm, hs, ht,
                   rtol, prec, tuple(notes))


def _rhp_exact(chi: list) -> int:
    """Right-half-plane roots of an exact polynomial whose Routh array is singular:
    certified root enclosures (fmpq_poly.complex_roots) at increasing precision; a root
    whose real part stays enclosed with 0 lies on the imaginary axis (raises)."""
    flint = _flint()
    poly = flint.fmpq_poly(chi)
    for prec in (64, 256, 1024, 4096):
        with flint.ctx.workprec(prec):
            roots = poly.complex_roots()
        if all(0 not in r.real for r, _m in roots):
            return sum(m for r, m in roots if r.real > 0)
        if any(r.real.is_zero() for r, _m in roots):
            break
    raise AssumptionError("the closed loop has a root on the imaginary axis (not stable)")


def _refine_crossover(g, dom: int, r: _Root, nLp, dLp, rtol: float, prec: int):
    """Bisect a crossover bracket until the phase and delay margins meet ``rtol``.

    Returns (w ball, phase margin ball in rad, delay margin ball)."""
    with _flint().ctx.workprec(prec):
        return _refine_crossover_at(g, dom, r, nLp, dLp, rtol, prec)


def _refine_crossover_at(g, dom, r, nLp, dLp, rtol, prec):
    flint = _flint()
    a, b = r.lo, r.hi
    sa = _sgn(g(_ball(a, prec)))
    for _ in range(400):
        with flint.ctx.workprec(prec):
            wb = _hull(a, b, prec) if dom == 0 else 1 / _hull(a, b, prec)
            om = wb.sqrt()
            jw = flint.acb(0, om)
            den = dLp(jw)
            if 0 not in den.real or 0 not in den.imag:
                L = nLp(jw) / den
                pm = (-L).arg()
                if 0 not in pm:
                    theta = pm if pm > 0 else pm + 2 * flint.arb.pi()
                    dm = theta / om
                    if pm.rad() <= rtol * abs(pm).lower() / 4 and \
                            dm.rad() <= rtol * dm.lower() / 4:
                        return wb, pm, dm
        if a == b:
            raise _NeedPrecision
        m = (a + b) / 2
        sm = _sgn(g(_ball(m, prec)))
        if sm is None:
            raise _NeedPrecision
        if sm == 0:
            a = b = m
        elif sm == sa:
            a = m
        else:
            b = m
    raise _NeedPrecision
