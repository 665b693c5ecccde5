"""Zero loci as the sensor moves: branches and events, for the beam and for any structure.

Theorem 3.1 of [Thesis]_ describes how the zeros of (3.7) move as x_j goes
from 0 to L.  This module tracks them (every sample certified by
:func:`flexsym.zeros.zeros`) as continuous, labelled branches and locates the
events to ≥ 10 digits.  Every function takes the dissertation's beam (a
:class:`flexsym.model.Beam` and a number of modes n) or any
:class:`flexsym.family.PlantFamily` — the modal model of a structure with a fixed
actuator and the sensor moving along it (:func:`flexsym.family.structure_family`,
:func:`flexsym.family.fem_family`); the event logic is the same for both, the family
supplies its secular form:

* ``"zero at infinity"`` — Σ K_i(x) = 1 (for a modal family: Σ K_k(x) = 0, the
  numerator's leading coefficient): a zero passes through ∞ from the
  imaginary axis to the real axis (Theorem 3.1 part 3);
* ``"pole crossing"`` — an imaginary-axis zero passes an invariant pole
  (a pole–zero cancellation at that x; for a modal family the residue of that pole
  vanishes, and a zero may also pass through the rigid-body pole s = 0);
* ``"collision"`` — two real λ-roots meet and leave into the complex plane
  (or a complex pair returns to the real axis);
* ``"first NMP"`` — the smallest x with a zero in the open right half plane.

Branches are followed in the reversed variable α = 1/λ of (3.15): Ψ(α) has
degree n for every x (its leading coefficient Π ω_i² never vanishes), so its
roots are continuous in x even where a zero of a_n passes through infinity.
Consecutive samples are matched by a minimum-cost assignment in a relative
metric; an interval whose matching is not clearly unambiguous is bisected.

References
----------
.. [Thesis] ``shared/seeds/000_42def49a44f32580.txt``.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable

import numpy as np

from . import _validate
from .errors import CertificationError
from .family import BeamFamily, PlantFamily, as_family
from .model import Beam
from .zeros import ZeroSet

__all__ = [
    "Event",
    "Loci",
    "track_loci",
    "sum_one_positions",
    "collisions",
    "pole_crossings",
    "nmp_onset",
    "interlacing_range",
    "ConvergenceTable",
    "convergence_table",
]

EVENT_KINDS = ("zero at infinity", "pole crossing", "collision", "first NMP")

MAX_POINTS = 20000
"""Largest number of initial samples of :func:`track_loci` (each is a certified zero set)."""

_NODE_STEP = 1e-6
"""Where a family vanishes identically at an end (every mode has a node there, e.g. a
displacement sensor at a clamped end), samples are taken 1e-6 L inside: the mode shapes
vanish like (x/L)^k there (k ≤ 2 for w, w' fixed), and their float64 values (absolute error
~1e-16) must keep a relative accuracy (~1e-4 at k = 2) good enough to start the
certificate's Newton iteration."""


@dataclass(frozen=True)
class Event:
    """An event along the loci, located to ``digits`` significant digits.

    ``x`` is a decimal string (the position, in the beam's length unit),
    ``certified`` says whether a sign change was verified in ball arithmetic
    on a bracket of relative width 1e-12 around it.
    """

    kind: str
    x: str
    detail: str
    certified: bool = False
    lam: str = ""

    @property
    def xf(self) -> float:
        return float(self.x)


@dataclass
class Loci:
    """Tracked zero branches of the n-mode beam (or a plant family) over sensor positions.

    Attributes
    ----------
    beam : Beam or Structure
        What the loci are of (``family.structure``).
    n : int
        Number of flexible modes.
    x : (P,) array
        Sample positions (adaptively refined).
    lam : (P, n) complex array
        λ = s² of each branch (column) at each position (midpoints of the
        certified enclosures; ∞ is never reached at a sample).
    kinds : (P, n) array of str
        Certified kind of each zero (see :class:`flexsym.zeros.Zero`).
    max_rel_radius : float
        Largest relative enclosure radius over all samples.
    events : list of Event
    poles : (n,) array
        λ of the invariant poles (negative reals).
    family : PlantFamily
        The family tracked (a :class:`flexsym.family.BeamFamily` for a beam).
    """

    beam: Beam
    n: int
    x: np.ndarray
    lam: np.ndarray
    kinds: np.ndarray
    max_rel_radius: float
    poles: np.ndarray
    events: list[Event] = field(default_factory=list)
    family: PlantFamily | None = None

    def n_nmp(self) -> np.ndarray:
        """Number of right-half-plane zeros at each sample."""
        return (self.kinds != "imaginary-axis").sum(axis=1)

    def to_dict(self) -> dict:
        return {
            "n": self.n,
            "x": [float(v) for v in self.x],
            "branches": [
                {"label": f"z{k + 1}",
                 "lambda_re": [float(v) for v in self.lam[:, k].real],
                 "lambda_im": [float(v) for v in self.lam[:, k].imag],
                 "kind": [str(v) for v in self.kinds[:, k]]}
                for k in range(self.lam.shape[1])],
            "events": [e.__dict__ for e in self.events],
            "poles_lambda": [float(v) for v in self.poles],
            "max_rel_radius": self.max_rel_radius,
        }


# ---------------------------------------------------------------------------
# tracking
# ---------------------------------------------------------------------------


def _sample(fam: PlantFamily, x: float) -> ZeroSet:
    """Certified zeros at x; a sample exactly on a double root is nudged (1e-9 L)."""
    try:
        return fam.zeros(x)
    except CertificationError:
        for dx in (1e-9, -1e-9, 1e-7, -1e-7):
            xx = min(max(x + dx * fam.length, 0.0), fam.length)
            try:
                return fam.zeros(xx)
            except CertificationError:
                continue
        raise


def _loci_family(loci: "Loci") -> PlantFamily:
    return loci.family if loci.family is not None else BeamFamily(loci.beam, loci.n)


def _match(prev: np.ndarray, new: np.ndarray, floor: float) -> tuple[np.ndarray, float]:
    from scipy.optimize import linear_sum_assignment

    a, b = 1.0 / prev, 1.0 / new
    cost = np.abs(a[:, None] - b[None, :]) / (np.maximum(np.abs(a)[:, None], np.abs(b)[None, :]) + floor)
    rows, cols = linear_sum_assignment(cost)
    perm = np.empty_like(cols)
    perm[rows] = cols
    return perm, float(cost[rows, cols].max())


def track_loci(beam: Beam | PlantFamily, n: int | None = None, points: int = 121,
               tol: float = 0.05, max_depth: int = 8,
               progress: Callable[[int, int, float], None] | None = None,
               events: bool = True) -> Loci:
    """Track the n zero branches of (3.7) for x_j from 0 to L.

    Parameters
    ----------
    beam : Beam or PlantFamily
        The beam, or any plant family (:mod:`flexsym.family`: the sensor moves along a
        structure, the actuator stays; then one branch per zero of the family).
    n : int
        Number of flexible modes (for a Beam; for a family None or its own ``n``).
    points : int
        Initial uniform samples (>= 2); intervals are bisected (up to
        ``max_depth`` times) until every branch moves by less than ``tol``
        (relative, in α = 1/λ) between neighbouring samples.
    tol : float
        Largest relative motion of a branch (in α = 1/λ) between neighbouring samples.
    max_depth : int
        Largest number of bisections of an initial interval.
    progress : callable, optional
        ``progress(k, total, x)`` after each initial sample.
    events : bool
        Locate the events (to ≥ 10 digits).

    Returns
    -------
    Loci
        The samples, the n branches (one column each), their certified kinds
        and, if ``events``, the events sorted by position.

    Examples
    --------
    >>> import numpy as np
    >>> from flexsym.model import BeamModel
    >>> from flexsym.thesis import beam_3ft
    >>> from flexsym.zeros import gain_sum
    >>> beam = beam_3ft()
    >>> seen = []
    >>> loci = track_loci(beam, 3, points=11, progress=lambda k, total, x: seen.append(k))
    >>> seen == list(range(1, 12)), loci.lam.shape[1], loci.max_rel_radius < 1e-12
    (True, 3, True)
    >>> sorted({e.kind for e in loci.events}), all(e.certified for e in loci.events)
    (['collision', 'first NMP', 'pole crossing', 'zero at infinity'], True)

    Substituting back: at x = 1.5 ft each tracked λ solves the secular
    equation 1 − Σ K_i + Σ K_i ω_i²/(λ + ω_i²) = 0 ((3.14) divided by
    Π(λ + ω_i²)), to rounding relative to its terms:

    >>> m = BeamModel(beam, 3)
    >>> w2 = m.omega**2
    >>> j = int(np.argmin(np.abs(loci.x - 1.5)))
    >>> K = m.gains(loci.x[j])
    >>> terms = [np.r_[1.0, -K, K * w2 / (lam + w2)] for lam in loci.lam[j]]
    >>> bool(max(abs(t.sum()) / np.abs(t).sum() for t in terms) < 1e-12)
    True

    The first right-half-plane zero appears between the two samples across
    which Σ K_i passes 1 (a zero through ∞, Theorem 3.1 part 3):

    >>> k = int(np.argmax(loci.n_nmp() > 0))
    >>> float(gain_sum(beam, 3, loci.x[k - 1])) < 1 < float(gain_sum(beam, 3, loci.x[k]))
    True
    """
    if n is not None or not isinstance(beam, PlantFamily):
        n = _validate.mode_number(n, "n")
    points = _validate.integer(points, "points", 2, MAX_POINTS)
    fam = as_family(beam, n)
    xs0 = np.linspace(0.0, fam.length, points)
    # an end where the family vanishes identically (a node of every mode) has no zeros:
    # sample just inside it (never for the beam)
    nodes = fam.vanishes(xs0)
    xs0[nodes & (xs0 == 0)] = _NODE_STEP * fam.length
    xs0[nodes & (xs0 == fam.length)] = fam.length * (1 - _NODE_STEP)
    # α-roots are at least ~1/ω_n² in modulus except one passing through α = 0 (a zero
    # through ∞); a floor of 0.1/ω_n² lets that one be matched by its absolute motion
    floor = fam.match_floor
    samples: list[tuple[float, ZeroSet]] = []
    for k, x in enumerate(xs0):
        samples.append((float(x), _sample(fam, float(x))))
        if progress is not None:
            progress(k + 1, points, float(x))
    # adaptive refinement
    out_x = [samples[0][0]]
    order = np.argsort(np.abs(1.0 / samples[0][1].lam))[::-1]
    cur = samples[0][1].lam[order]
    cur_k = np.array([samples[0][1].zeros[i].kind for i in order])
    lam_rows, kind_rows = [cur], [cur_k]
    worst = samples[0][1].max_rel_radius

    def advance(xa, za_lam, xb, zb, depth):
        nonlocal worst
        perm, c = _match(za_lam, zb.lam, floor)
        if c > tol and depth < max_depth:
            xm = 0.5 * (xa + xb)
            zm = _sample(fam, xm)
            mid_lam = advance(xa, za_lam, xm, zm, depth + 1)
            return advance(xm, mid_lam, xb, zb, depth + 1)
        new = zb.lam[perm]
        out_x.append(xb)
        lam_rows.append(new)
        kind_rows.append(np.array([zb.zeros[i].kind for i in perm]))
        worst = max(worst, zb.max_rel_radius)
        return new

    for (xa, _za), (xb, zb) in zip(samples[:-1], samples[1:]):
        cur = advance(xa, cur, xb, zb, 0)
    ps = fam.poles().lam.real
    loci = Loci(beam=fam.structure, n=fam.n, x=np.array(out_x), lam=np.array(lam_rows),
                kinds=np.array(kind_rows), max_rel_radius=worst, poles=np.sort(ps), family=fam)
    if events:
        loci.events = find_events(loci)
    return loci


# ---------------------------------------------------------------------------
# events
# ---------------------------------------------------------------------------


_REL = 1e-12  # relative half-width of the certified brackets
_QUICK_INFINITY = 1e-10  # |Σ K_i − 1| below which the float64 zeros decide nothing (a zero near ∞)


def _bracket(x: float, L: float) -> tuple[float, float]:
    d = max(abs(x) * _REL, L * 1e-15)
    return max(x - d, 0.0), min(x + d, L)


def _locate(f: Callable[[float], float], a: float, b: float) -> float:
    """Root of the float function f on [a, b] by Brent's method to full float64 accuracy."""
    from scipy.optimize import brentq

    return brentq(f, a, b, xtol=1e-300, rtol=4 * np.finfo(float).eps, maxiter=500)


_PREC = 160  # bits of the event certificates

_PER_MODE = 20
"""Scan points per mode: K_i(x) = Φ_iφ_i(x) oscillates with half-wavelength ≈ L/i, so a grid
finer than L/(20 n) puts ≥ 10 points in every half-wave of the fastest mode; a coarser
grid could step over a sign change (and miss an event), so it is refused."""


def _check_grid(grid, n: int, default: int, name: str = "grid") -> int:
    """``grid`` checked against the resolution n needs; None: ``default``, raised if n needs it."""
    need = max(101, _PER_MODE * n + 1)
    if grid is None:
        return max(default, need)
    return _validate.integer(grid, name, minimum=need)


def _certify_sign_change(g_ball: Callable, x: float, L: float) -> bool:
    """g (a ball function of the position, an exact float) has certainly opposite signs
    at x(1 ± 1e-12)."""
    import flint

    with flint.ctx.workprec(_PREC):
        lo, hi = _bracket(x, L)
        glo, ghi = g_ball(lo), g_ball(hi)
        return bool((glo < 0 and ghi > 0) or (glo > 0 and ghi < 0))


def _certified_root(g_ball: Callable, x: float, L: float) -> tuple[float, bool]:
    """(x, certified): the float64 root x of an event function, its sign change certified.

    When the sign change at x(1 ± 1e-12) cannot be certified, the float64 function the
    root was found with may be less accurate than that bracket (a mode shape's float64
    values have an absolute error ~1e-16 of its scale, and where the function's slope is
    small the root moves by more than 1e-12 x): x is then refined by secant steps on the
    midpoints of the ball function itself (at ``_PREC`` bits) and certified again.  The
    first attempt is the one the beam's events always had, so a root certified there is
    returned unchanged.
    """
    import flint

    if _certify_sign_change(g_ball, x, L):
        return x, True
    xk = x
    with flint.ctx.workprec(_PREC):
        for _ in range(6):
            lo, hi = _bracket(xk, L)
            glo, ghi = g_ball(lo), g_ball(hi)
            den = float((ghi - glo).mid())
            if den == 0 or hi <= lo:
                break
            step = float(g_ball(xk).mid()) * (hi - lo) / den
            if not np.isfinite(step):
                break
            xk = min(max(xk - step, 0.0), L)
            if _certify_sign_change(g_ball, xk, L):
                return xk, True
    return x, False


def _fmt(x: float) -> str:
    return f"{x:.15g}"


def sum_one_positions(beam: Beam | PlantFamily, n: int | None = None,
                      grid: int | None = None) -> list[Event]:
    """All x ∈ [0, L] with Σ K_i(x) = 1 (a zero at infinity, Theorem 3.1 part 3).

    Sign changes of Σ K_i − 1 on a grid, Brent refinement in float64, and a
    certified sign change in ball arithmetic on x(1 ± 1e-12).  For a modal
    family (:class:`flexsym.family.ModalFamily`) the positions where Σ K_k(x) = 0,
    the leading coefficient of its numerator; ``detail`` says whether the zero
    enters or leaves the right half plane.

    Parameters
    ----------
    beam : Beam or PlantFamily
        The beam, or a plant family.
    n : int
        Number of flexible modes (for a Beam).
    grid : int, optional
        Points of the scan on [0, L] (at least 20 n + 1 and 101; default
        4001 or that minimum).

    Returns
    -------
    list of Event
        Kind ``"zero at infinity"``, sorted by x; ``detail`` says whether
        Σ K_i goes above 1 or back below.

    Examples
    --------
    >>> from flexsym.thesis import beam_3ft
    >>> from flexsym.zeros import gain_sum
    >>> beam = beam_3ft()
    >>> ev = sum_one_positions(beam, 3)
    >>> [e.x[:8] for e in ev], all(e.certified for e in ev)
    (['0.846642', '1.787122', '2.679385'], True)

    Verifying: Σ K_i = 1 at each position to rounding, and Σ K_i − 1 changes
    sign across it in the stated direction:

    >>> all(abs(gain_sum(beam, 3, e.xf) - 1) < 1e-13 for e in ev)
    True
    >>> [("above" in e.detail) == (gain_sum(beam, 3, e.xf * (1 + 1e-9)) > 1) for e in ev]
    [True, True, True]
    """
    return [e for e, _enters in _infinity_events(_family_of(beam, n), grid)]


def _family_of(beam, n) -> PlantFamily:
    """The family of a public call: ``n`` checked first (as the beam functions always did)."""
    if n is not None or not isinstance(beam, PlantFamily):
        n = _validate.mode_number(n, "n")
    return as_family(beam, n)


def _infinity_events(fam: PlantFamily, grid: int | None) -> list[tuple[Event, bool]]:
    """The zero-at-infinity events with, for each, whether a zero enters the RHP there."""
    xs = np.linspace(0, fam.length, _check_grid(grid, fam.n, 4001))
    f = fam.infinity_value(xs)
    out = []
    for k in np.nonzero(np.sign(f[:-1]) * np.sign(f[1:]) < 0)[0]:
        root = _locate(lambda x: float(fam.infinity_value(x)), xs[k], xs[k + 1])
        root, ok = _certified_root(fam.infinity_ball, root, fam.length)
        detail, enters = fam.infinity_detail(root, f[k])
        if enters is None:  # Σ K = 0 only because the whole numerator vanishes there
            continue
        out.append((Event("zero at infinity", _fmt(root), detail, ok), enters))
    return out


def pole_crossings(loci: Loci) -> list[Event]:
    """Imaginary-axis zeros crossing invariant poles λ = −p_k².

    At a crossing a_n(−p_k²) = 0, i.e. g(x) = 1 + p_k² Σ K_i(x)/(ω_i² − p_k²) = 0
    (3.14 divided by Π(ω_i² − p_k²)); located by Brent, certified by a sign
    change of g in ball arithmetic (p_k² from the certified poles).

    Parameters
    ----------
    loci : Loci
        Tracked branches (:func:`track_loci`; its events are not needed).

    Returns
    -------
    list of Event
        Kind ``"pole crossing"``, grouped by pole; ``lam`` is λ = −p_k² and
        ``detail`` names the zero, the pole and the direction.

    Examples
    --------
    >>> import numpy as np
    >>> from flexsym.thesis import beam_3ft
    >>> from flexsym.zeros import poles, zeros
    >>> beam = beam_3ft()
    >>> ev = pole_crossings(track_loci(beam, 3, points=11, events=False))
    >>> len(ev), all(e.certified for e in ev)
    (6, True)

    Verifying: at each crossing position a certified zero of (3.7) coincides
    with an invariant pole (a pole–zero cancellation):

    >>> p = poles(beam, 3).lam
    >>> def gap(x):
    ...     z = zeros(beam, 3, x).lam
    ...     return float(np.min(np.abs(z[:, None] - p[None, :]) / np.abs(p[None, :])))
    >>> all(gap(e.xf) < 1e-10 for e in ev)
    True
    """
    fam = _loci_family(loci)
    out = []
    for pole in fam.crossing_poles():
        p2 = pole.p2
        for b in range(loci.lam.shape[1]):
            col = loci.lam[:, b]
            if pole.rigid:  # s = 0: a real λ-root changes sign (jω-axis ↔ real axis)
                d = np.where(loci.kinds[:, b] != "complex (quadruple)", col.real, np.nan)
            else:
                d = np.where(loci.kinds[:, b] == "imaginary-axis", col.real + p2, np.nan)
            sgn = np.sign(d)
            for j in np.nonzero((sgn[:-1] * sgn[1:]) < 0)[0]:
                root = _locate_near(pole.value, loci.x, j)
                if root is None:
                    continue
                root, ok = _certified_root(pole.ball, root, fam.length)
                if pole.rigid:
                    way = ("from the real axis onto the jω-axis" if d[j] > 0
                           else "from the jω-axis onto the real axis")
                    detail = f"zero z{b + 1} passes through the pole {pole.label}, {way}"
                else:
                    up = "upward" if d[j] > 0 else "downward"
                    detail = f"zero z{b + 1} crosses pole {pole.label} ({up} along the jω-axis)"
                out.append(Event("pole crossing", _fmt(root), detail, ok,
                                 lam="0" if pole.rigid else f"{-p2:.12g}"))
    return out


def _locate_near(f: Callable[[float], float], xs: np.ndarray, j: int) -> float | None:
    """Root of f in [xs[j], xs[j+1]], where a branch changed sign; None if f has none there.

    When the crossing is at a sample itself (to rounding, e.g. x = 1/3 on a grid of
    thirds), the float signs of f and of the branch may disagree at that sample: the
    neighbouring interval on either side is tried as well.
    """
    for a, b in ((j, j + 1), (j - 1, j + 1), (j, j + 2)):
        if a < 0 or b >= len(xs):
            continue
        try:
            return _locate(f, xs[a], xs[b])
        except ValueError:
            continue
    return None


def _n_complex(fam: PlantFamily, x: float) -> int:
    zs = fam.zeros(x)
    return sum(z.kind == "complex (quadruple)" for z in zs.zeros)


def collisions(loci: Loci) -> list[Event]:
    """Two real λ-roots meeting and leaving into the complex plane (or the reverse).

    Located by Newton on the double-root conditions F = ∂F/∂λ = 0 of the
    secular function F(λ, x) = 1 − ΣK_i + ΣK_iω_i²/(λ + ω_i²); certified by the
    certified zero kinds on both sides of x(1 ± 1e-12): the number of complex
    zeros changes by two there.

    Parameters
    ----------
    loci : Loci
        Tracked branches (:func:`track_loci`; its events are not needed).

    Returns
    -------
    list of Event
        Kind ``"collision"``; ``lam`` is the double root λ.

    Examples
    --------
    On the 3 ft beam with three modes, two real s-axis zeros meet at 2.7076 ft:

    >>> import numpy as np
    >>> from flexsym.model import BeamModel
    >>> from flexsym.thesis import beam_3ft
    >>> from flexsym.zeros import zeros
    >>> beam = beam_3ft()
    >>> (e,) = collisions(track_loci(beam, 3, points=11, events=False))
    >>> e.x[:6], e.certified, e.detail
    ('2.7075', True, 'z1, z2 meet on the real s-axis and leave the real λ-axis')

    Substituting back: (λ, x) is a double root of the secular function, F = 0
    and ∂F/∂λ = 0 (each relative to its terms; λ is given to 12 digits):

    >>> m = BeamModel(beam, 3)
    >>> w2, K, lam = m.omega**2, m.gains(e.xf), float(e.lam)
    >>> F = np.r_[1.0, -K, K * w2 / (lam + w2)]
    >>> dF = K * w2 / (lam + w2) ** 2
    >>> bool(abs(F.sum()) / np.abs(F).sum() < 1e-14), bool(abs(dF.sum()) / np.abs(dF).sum() < 1e-10)
    (True, True)

    and the certified zero sets on either side differ by a complex pair:

    >>> zeros(beam, 3, e.xf * (1 - 1e-6)).kinds(), zeros(beam, 3, e.xf * (1 + 1e-6)).kinds()
    ({'imaginary-axis': 0, 'real (NMP pair)': 3, 'complex (quadruple)': 0},
     {'imaginary-axis': 0, 'real (NMP pair)': 1, 'complex (quadruple)': 2})
    """
    fam = _loci_family(loci)
    out = []
    real = loci.kinds != "complex (quadruple)"
    for j in range(len(loci.x) - 1):
        became = np.nonzero(real[j] & ~real[j + 1])[0]
        returned = np.nonzero(~real[j] & real[j + 1])[0]
        for group, word in ((became, "leave the real λ-axis"), (returned, "return to the real λ-axis")):
            if len(group) < 2:
                continue
            side = j if word.startswith("leave") else j + 1
            pairs = [(a, b) for ai, a in enumerate(group) for b in group[ai + 1:]]
            used: set = set()
            for a, b in sorted(pairs, key=lambda ab: abs(loci.lam[side, ab[0]] - loci.lam[side, ab[1]])):
                if a in used or b in used:
                    continue
                used |= {a, b}
                lam0 = 0.5 * (loci.lam[side, a] + loci.lam[side, b]).real
                x, lam, ok = _refine_collision(fam, loci.x[j], loci.x[j + 1], lam0)
                where = "jω-axis" if lam0 < 0 else "real s-axis"
                out.append(Event("collision", _fmt(x), f"z{a + 1}, z{b + 1} meet on the {where} and "
                                 f"{word}", ok, lam=f"{lam:.12g}"))
    return out


def _refine_collision(fam: PlantFamily, xa, xb, lam0):
    from scipy.optimize import fsolve

    w2 = fam.w
    shift = fam.shift

    def F(v):
        # the secular function c + Σ g_i w_i/(μ + w_i), μ = λ + σ, and its λ-derivative
        lam, x = v
        x = min(max(x, 0.0), fam.length)
        c, K = fam.secular(x)
        d = (lam + shift) + w2
        scale = abs(lam)
        return [c + np.sum(K * w2 / d), -np.sum(K * w2 / d**2) * scale]

    sol, _info, _ier, _msg = fsolve(F, [lam0, 0.5 * (xa + xb)], full_output=True, xtol=1e-15)
    lam, x = float(sol[0]), float(sol[1])
    ok = False
    width = abs(xb - xa)
    # the solver's own flag is not needed: the certificate below decides
    if min(xa, xb) - width <= x <= max(xa, xb) + width:
        lo, hi = _bracket(x, fam.length)
        try:
            ok = abs(_n_complex(fam, lo) - _n_complex(fam, hi)) == 2
        except CertificationError:
            ok = False
    return x, lam, ok


def find_events(loci: Loci) -> list[Event]:
    """All events of the loci, sorted by position."""
    fam = _loci_family(loci)
    ev = sum_one_positions(fam)
    ev += pole_crossings(loci)
    ev += collisions(loci)
    first = nmp_onset(fam)
    if first is not None:
        ev.append(first)
    return sorted(ev, key=lambda e: (e.xf, EVENT_KINDS.index(e.kind)))


def _first_failure(xs: np.ndarray, flagged: np.ndarray, failed: Callable[[float], bool | None],
                   what: str, floor: float,
                   quick: Callable[[float], bool] | None = None,
                   near: Callable[[float, float, float], bool | None] | None = None
                   ) -> tuple[float, float, bool]:
    """Certified bracket [a, b] of the first x where a property of the zeros fails.

    ``flagged`` are the grid indices where the float64 scan saw it fail;
    ``failed(x)`` decides it with certified zero sets (None: not decidable at
    x, e.g. Σ K_i = 1 to rounding — the midpoint is nudged).  Bisection stops
    at relative width 1e-12; the flag says whether it got there.

    With ``quick`` (the float64 scan's own test at one x; None where float64 cannot
    be trusted, e.g. Σ K_i ≈ 1) the bisection is first run on ``quick`` alone, up to
    the first None or to the final width, and that bracket is then certified:
    ``failed`` must be False at its left end and True at its right end, and the
    certified bisection goes on from it.  Where every float64 decision agrees with
    the certified one this is the bracket the certified bisection returns, bit for
    bit (the same midpoints), for a few certified zero sets instead of ~35; where
    one does not, an end of the bracket fails that check and the certified
    bisection runs from the start.

    ``near(mid, qa, qb)`` decides the midpoints where ``quick`` cannot (see
    :func:`_infinity_test`), with the bracket [qa, qb] of the pre-bisection; its
    decisions are checked in the same way, by the certified ends.
    """
    k = int(flagged[0])
    a = float(xs[k - 1]) if k > 0 else floor
    b = float(xs[k])
    if failed(a) is not False or failed(b) is not True:
        raise CertificationError(f"{what} scan and certified zero sets disagree")
    if quick is not None:
        qa, qb = a, b
        while qb - qa > _REL * qb:
            mid = 0.5 * (qa + qb)
            verdict = quick(mid)
            if verdict is None and near is not None:
                verdict = near(mid, qa, qb)
            if verdict is None:
                break
            if verdict:
                qb = mid
            else:
                qa = mid
        if (qa, qb) != (a, b) and failed(qa) is False and failed(qb) is True:
            a, b = qa, qb
    while b - a > _REL * b:
        mid = 0.5 * (a + b)
        verdict = failed(mid)
        for j in (1, -1, 2, -2):  # nudge off a point where the certificate is undecidable
            if verdict is not None:
                break
            mid = 0.5 * (a + b) + j * 0.1 * (b - a)
            verdict = failed(mid)
        if verdict is None:
            break
        if verdict:
            b = mid
        else:
            a = mid
    return a, b, b - a <= _REL * b


def _float_test(fam: PlantFamily, fails_rows: Callable[[np.ndarray], np.ndarray]):
    """The ``quick`` test of :func:`_first_failure`: ``fails_rows`` on the float64 zeros at x.

    None (no decision) where |Σ K_i − 1| < 1e-10: near a zero at ∞ the float64 matrix has a
    1/(1 − Σ K_i) rank-one part and its other eigenvalues are noise.
    """
    def quick(x: float) -> bool | None:
        if abs(fam.infinity_value(x)) < _QUICK_INFINITY:
            return None
        return bool(fails_rows(fam.approx(np.array([x])))[0])

    return quick


def _infinity_test(fam: PlantFamily):
    """The ``near`` test of :func:`_first_failure` for a property that fails by a zero through ∞.

    Where |Σ K_i − 1| < 1e-10 the float64 zeros decide nothing, but inside a bracket
    [qa, qb] over which that one zero passes through ∞ (the certified sign of
    :meth:`~flexsym.family.PlantFamily.infinity_ball` differs at qa and qb) the
    property fails at x exactly when that sign at x is the sign at qb: the other zeros
    stay where they were.  One ball of the gains per point instead of a certified zero
    set; None (no decision) where a sign is not certain or the ends' signs agree (then
    the zero does not pass through ∞ in the bracket).
    """
    signs: dict[float, int | None] = {}

    def sign(x: float) -> int | None:
        if x not in signs:
            ball = fam.infinity_ball(x)
            signs[x] = 1 if ball > 0 else -1 if ball < 0 else None
        return signs[x]

    def near(x: float, qa: float, qb: float) -> bool | None:
        sa, sb = sign(qa), sign(qb)
        if sa is None or sb is None or sa == sb:
            return None
        s = sign(x)
        return None if s is None else s == sb

    return near


def _off_axis_rows(lam: np.ndarray) -> np.ndarray:
    """Rows of float64 zero sets with a zero off the jω-axis (or not finite): the NMP scan's test."""
    return ~np.isfinite(lam).all(axis=1) | ((lam.real > 0)
                                            | (np.abs(lam.imag) > 1e-9 * np.abs(lam))).any(axis=1)


_SIGN_MARGIN = 1e-8
"""Relative size below which :func:`_on_axis_by_signs` does not trust a float64 sign."""


def _on_axis_by_signs(fam: PlantFamily, xs: np.ndarray) -> np.ndarray:
    """Rows of ``xs`` where the signs of the secular form at its poles put every zero on the jω-axis.

    With poles −w_1 > −w_2 > … of f(μ) = c + Σ g_i w_i/(μ + w_i) (w_i > 0 increasing,
    μ = λ + σ), f tends to sign(g_i)·∞ just right of −w_i and to −sign(g_i)·∞ just left
    of it, to c at −∞, and takes the value f(σ) at λ = 0.  Each of the intervals
    (−∞, −w_n), (−w_{i+1}, −w_i), (−w_1, σ) whose ends have opposite signs holds a real
    zero: where that makes as many zeros as the family has (``degree``), all of them
    are real with λ < 0, simple and separated by the poles — on the jω-axis (s = ±j√−λ).
    The converse is not claimed (two zeros may share an interval): the other rows
    need the eigenvalues.  A float64 test, as the eigenvalue scan is: a row counts only
    if every sign it uses is larger than 1e-8 of the scale of its terms, so a gain at a
    node or Σ K_i ≈ 1 leaves it to the eigenvalues.  O(n) per position against the
    eigensolver's O(n³).
    """
    xs = np.asarray(xs, float)
    w = np.asarray(fam.w, float)
    if w.size == 0 or w.size != fam.degree or not (np.all(w > 0) and np.all(np.diff(w) > 0)):
        return np.zeros(xs.shape, bool)
    c, g = fam.secular(xs)
    c, g = np.asarray(c, float), np.asarray(g, float)
    f0 = c + (g * (w / (fam.shift + w))).sum(axis=-1)
    scale = np.abs(c) + np.abs(g).sum(axis=-1)
    with np.errstate(invalid="ignore"):
        sure = (np.abs(g) > _SIGN_MARGIN * np.abs(g).max(axis=-1, keepdims=True)).all(axis=-1) \
            & (np.abs(c) > _SIGN_MARGIN * scale) & (np.abs(f0) > _SIGN_MARGIN * scale) \
            & np.isfinite(scale)
    sg = np.sign(g)
    count = (np.sign(c) == sg[..., -1]).astype(int)              # (−∞, −w_n)
    count += (sg[..., 1:] == sg[..., :-1]).sum(axis=-1)            # (−w_{i+1}, −w_i)
    count += (sg[..., 0] != np.sign(f0))                            # (−w_1, σ): λ < 0
    return sure & (count == w.size)


def _off_axis_scan(fam: PlantFamily, xs: np.ndarray) -> np.ndarray:
    """:func:`_off_axis_rows` of ``fam.approx(xs)``, the eigenvalues computed only for the rows
    :func:`_on_axis_by_signs` leaves undecided (the others are on the axis)."""
    flagged = np.zeros(xs.shape, bool)
    rest = ~_on_axis_by_signs(fam, xs)
    if rest.any():
        flagged[rest] = _off_axis_rows(fam.approx(xs[rest]))
    return flagged


def nmp_onset(beam: Beam | PlantFamily, n: int | None = None,
              grid: int | None = None) -> Event | None:
    """First x at which a non-minimum-phase zero appears (None if never on [0, L]).

    The float64 stage is scanned on a grid over [0, x₁] (x₁ the first upward
    passage of Σ K_i through 1, or L; resolution x₁/(grid − 1)); the first
    transition is bisected with *certified* zero sets to a bracket of relative
    width 1e-12 with no right-half-plane zero at its left end and one at its
    right end.  A zero can enter the right half plane only through ∞
    (Σ K_i = 1) or by a collision of two imaginary-axis zeros, because
    a_n(0) = Π ω_i² ≠ 0; the mechanism is reported.  For a modal family with a
    rigid-body mode a third way exists: through s = 0, where the rigid-body residue
    vanishes (N(0) = K_0 Π ω_k²).

    Parameters
    ----------
    beam : Beam or PlantFamily
        The beam, or a plant family.
    n : int
        Number of flexible modes (for a Beam).
    grid : int, optional
        Points of the float64 scan (at least 20 n + 1 and 101; default 3001
        or that minimum).

    Returns
    -------
    Event or None
        Kind ``"first NMP"``, with the certified bracket and the mechanism in
        ``detail``; None when no right-half-plane zero appears on [0, L].

    Examples
    --------
    The 3 ft beam with five modes:

    >>> from flexsym.thesis import beam_3ft
    >>> from flexsym.zeros import gain_sum, zeros
    >>> beam = beam_3ft()
    >>> e = nmp_onset(beam, 5)
    >>> e.x[:8], e.certified, "through ∞" in e.detail
    ('0.510977', True, True)

    Verifying: the onset is a zero through ∞, so Σ K_i = 1 there, and the
    certified zero sets on either side have no and one right-half-plane zero:

    >>> abs(gain_sum(beam, 5, e.xf) - 1) < 1e-12
    True
    >>> zeros(beam, 5, e.xf * (1 - 1e-6)).n_nmp, zeros(beam, 5, e.xf * (1 + 1e-6)).n_nmp
    (0, 1)
    """
    fam = _family_of(beam, n)
    grid = _check_grid(grid, fam.n, 3001)
    # the onset is at or before the first upward passage of Σ K_i through 1 (the first
    # passage of a zero into the RHP through ∞), which a cheap fine scan of Σ K_i finds:
    # only [0, that x] needs the eigenvalue scan
    ups = [e for e, enters in _infinity_events(fam, None) if enters]
    top = min(fam.length, ups[0].xf * (1 + 1e-9)) if ups else fam.length
    xs = np.linspace(0, top, grid)
    xs = xs[~fam.vanishes(xs)]  # a family may vanish identically at an end (no zeros there)
    idx = np.nonzero(_off_axis_scan(fam, xs))[0]
    if idx.size == 0:
        return None

    def certified_nmp(x):
        try:
            return fam.zeros(x).n_nmp > 0
        except CertificationError:  # 1 − Σ K_i = 0 to rounding (a zero at ∞): not decidable
            return None

    if idx[0] == 0 and xs[0] > 0 and fam.vanishes(np.zeros(1))[0]:
        # x = 0 is a node of every mode (P ≡ 0 there) and the zeros just beyond it are
        # already non-minimum-phase: they are so from x = 0+ on
        x0 = _NODE_STEP * fam.length
        if certified_nmp(x0) and certified_nmp(float(xs[0])):
            return Event("first NMP", _fmt(0.0), "a right-half-plane zero for every x > 0 "
                         "(x = 0 is a node of every mode, P ≡ 0 there); certified at "
                         f"x = {x0:.3g} and {float(xs[0]):.15g}", True)
    elif idx[0] == 0 and xs[0] == 0 and certified_nmp(0.0):
        # a family with right-half-plane zeros at the base itself (never the beam, which
        # is interlaced there: Lemma 3.1)
        return Event("first NMP", _fmt(0.0), "a right-half-plane zero already at x = 0 "
                     "(certified)", True)

    a, b, certified = _first_failure(xs, idx, certified_nmp, "NMP onset", 0.0,
                                     quick=_float_test(fam, _off_axis_rows),
                                     near=_infinity_test(fam))
    x = 0.5 * (a + b)
    how = fam.onset_mechanism(a, b)
    return Event("first NMP", _fmt(x), f"first right-half-plane zero, by {how}; certified bracket "
                 f"[{a:.15g}, {b:.15g}]", certified)


def interlacing_range(beam: Beam | PlantFamily, n: int | None = None,
                      grid: int | None = None) -> float:
    """Largest x_d such that (3.12) holds on (0, x_d): the zeros stay interlaced.

    (3.12) requires −ω_{i+1}² < p_i < −ω_i² (i < n) and p_n < −ω_n²: Theorem 3.1
    part 2's "initial portion on the imaginary axis, upward from jω_i".  A root
    leaves its interval only through ∞, through a collision, or across some
    −ω_j² — and a_n(−ω_j²) = ω_j² K_j Π_{k≠j}(ω_k² − ω_j²) vanishes exactly
    when φ_j(x) = 0.  The float64 stage is scanned on a grid; the first
    violation is bisected with certified zero sets to relative width 1e-12
    (the returned value is the midpoint of a certified bracket; grid
    resolution L/(grid − 1)).  For a modal family the interlaced pattern is
    Lemma 3.1's: each zero between two consecutive poles, 0 ≤ d_0 < −λ_1 < d_1 <
    −λ_2 < … (:meth:`flexsym.family.PlantFamily.interlacing_bounds`).

    Parameters
    ----------
    beam : Beam or PlantFamily
        The beam, or a plant family.
    n : int
        Number of flexible modes (for a Beam).
    grid : int, optional
        Points of the float64 scan on [0, L] (at least 20 n + 1 and 101;
        default 3001 or that minimum).

    Returns
    -------
    float
        x_d, in the beam's length unit (L when (3.12) holds on all of (0, L); 0 for a
        family that vanishes at x = 0 and is not interlaced just beyond it).

    Examples
    --------
    >>> import numpy as np
    >>> from flexsym.model import BeamModel
    >>> from flexsym.thesis import beam_3ft
    >>> from flexsym.zeros import gain_sum, zeros
    >>> beam = beam_3ft()
    >>> xd = interlacing_range(beam, 3)
    >>> round(xd, 6)
    0.846643

    Verifying (3.12) just inside: every zero is on the jω-axis and
    ω_1² < −λ_1 < ω_2² < −λ_2 < ω_3² < −λ_3:

    >>> zs = zeros(beam, 3, 0.99 * xd)
    >>> w2, p = BeamModel(beam, 3).omega**2, np.sort(-zs.lam.real)
    >>> zs.kinds()["imaginary-axis"], bool(np.all(np.diff(np.ravel(np.column_stack([w2, p]))) > 0))
    (3, True)

    and at x_d the mechanism is a zero through ∞, Σ K_i = 1:

    >>> abs(gain_sum(beam, 3, xd) - 1) < 1e-12
    True
    """
    fam = _family_of(beam, n)
    grid = _check_grid(grid, fam.n, 3001)
    lo, hi = fam.interlacing_bounds()

    def ok_rows(lam):
        real = np.isfinite(lam).all(axis=-1) & (np.abs(lam.imag) <= 1e-9 * np.abs(lam)).all(axis=-1) \
            & (lam.real < 0).all(axis=-1)
        p = np.sort(-lam.real, axis=-1)
        return real & (p > lo).all(axis=-1) & (p < hi).all(axis=-1)

    xs = np.linspace(0, fam.length, grid)[1:]
    xs = xs[~fam.vanishes(xs)]
    good = ok_rows(fam.approx(xs))
    bad = np.nonzero(~good)[0]
    if bad.size == 0:
        return float(fam.length)

    def holds(x):
        try:
            zs = fam.zeros(x)
        except CertificationError:  # a zero at infinity (Σ K_i = 1): (3.12) fails there
            return False
        if any(z.kind != "imaginary-axis" for z in zs.zeros):
            return False
        return bool(ok_rows(zs.lam[None, :])[0])

    floor = 1e-9 * fam.length
    if fam.vanishes(np.zeros(1))[0]:  # x = 0 is a node of every mode: start just inside
        floor = _NODE_STEP * fam.length
    if bad[0] == 0 and not holds(floor):
        return 0.0  # not interlaced anywhere near the base
    a, b, _ = _first_failure(xs, bad, lambda x: not holds(x), "interlacing", floor,
                             quick=_float_test(fam, lambda lam: ~ok_rows(lam)))
    return 0.5 * (a + b)


# ---------------------------------------------------------------------------
# convergence of the n-mode zeros to the zeros of the PDE
# ---------------------------------------------------------------------------


@dataclass(frozen=True)
class ConvergenceTable:
    """n-mode zeros (3.8) of [Thesis]_ against the exact ones at one sensor position.

    Attributes
    ----------
    x : float
    n_values : tuple of int
    exact : tuple
        Exact zeros (λ, mpmath), sorted by modulus (:func:`flexsym.exact.exact_zero_report`).
    kinds : tuple of str
        Their kinds (see :class:`flexsym.exact.ExactZeros`).
    nearest : dict int -> tuple
        For each n, the certified n-mode zero (midpoint of its enclosure,
        complex128) nearest to each exact zero.
    rel_error : dict int -> tuple of float
        ``|λ_n − λ|``/``|λ|`` for each exact zero (meaningful down to ~1e-15, the
        float64 rounding of the enclosure's midpoint).
    """

    x: float
    n_values: tuple
    exact: tuple
    kinds: tuple
    nearest: dict
    rel_error: dict

    def format(self) -> str:
        """Plain-text table, one row per exact zero, one column per n."""
        import mpmath

        head = "zero        exact λ            " + "".join(f"  n={n:<7d}" for n in self.n_values)
        lines = [f"x = {self.x:g}", head]
        for k, (z, kind) in enumerate(zip(self.exact, self.kinds)):
            row = f"{k + 1:<3d} {mpmath.nstr(z, 10):>22s} {kind[:4]:>5s}"
            row += "".join(f"  {self.rel_error[n][k]:9.2e}" for n in self.n_values)
            lines.append(row)
        return "\n".join(lines)


def convergence_table(beam: Beam, x: float, n_values, count: int, *,
                      digits: int = 15) -> ConvergenceTable:
    """Relative error of the nearest n-mode zero to each of the first ``count`` exact zeros.

    Tests how well the truncations (3.6)–(3.8) of [Thesis]_ represent the PDE:
    the n-mode zeros are the certified ones of :func:`flexsym.zeros.zeros`,
    the exact ones those of :func:`flexsym.exact.exact_zero_report`.

    Parameters
    ----------
    beam : Beam
    x : float
        Sensor position.
    n_values : sequence of int
        Numbers of flexible modes, e.g. (2, 4, 8, 12, 16, 20).
    count : int
        Number of exact zeros (by modulus) to compare.
    digits : int
        Digits of the exact zeros.

    Returns
    -------
    ConvergenceTable

    Examples
    --------
    At x = 0.3 ft on the 3 ft beam the two lowest zeros improve by two orders
    of magnitude from n = 2 to n = 8:

    >>> from flexsym.thesis import beam_3ft
    >>> tb = convergence_table(beam_3ft(), 0.3, (2, 8), 2)
    >>> [bool(tb.rel_error[8][k] < 0.01 * tb.rel_error[2][k]) for k in range(2)]
    [True, True]
    """
    import mpmath

    from .exact import exact_zero_report
    from .model import _check_beam
    from .zeros import zeros

    beam = _check_beam(beam)
    xv = _validate.position(x, beam.length)
    count = _validate.integer(count, "count", 1)
    ns = tuple(_validate.mode_number(n, "n") for n in n_values)
    if not ns:
        raise ValueError("n_values must not be empty")
    rep = exact_zero_report(beam, xv, count=count, digits=digits)
    nearest, rel = {}, {}
    for n in ns:
        zs = list(zeros(beam, n, xv).lam)
        near, err = [], []
        with mpmath.workdps(max(digits, 30) + 10):
            for z in rep.values:
                w = min(zs, key=lambda v: abs(v - z)) if zs else complex("inf")
                near.append(w)
                err.append(float(abs(mpmath.mpc(w) - z) / abs(z)))
        nearest[n], rel[n] = tuple(near), tuple(err)
    return ConvergenceTable(x=xv, n_values=ns, exact=rep.values, kinds=rep.kinds,
                            nearest=nearest, rel_error=rel)
