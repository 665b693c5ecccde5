"""Plant families: a fixed actuator and a sensor that moves along the structure.

Theorem 3.1 of [Thesis]_ follows the zeros of (3.7) as the sensor x_j moves from the
base to the tip.  The zeros, loci and events of :mod:`flexsym.zeros` and
:mod:`flexsym.loci` work on one small interface, :class:`PlantFamily`, implemented by

* :class:`BeamFamily` — the dissertation's n-mode assumed-modes beam (base force,
  absolute displacement at x): every method calls the beam's own routines
  (:class:`flexsym.model.BeamModel`, :func:`flexsym.zeros.zeros`, …), so its results are
  those of the thesis path, bit for bit;
* :class:`ModalFamily` — the modal sum of any structure,
  P(s; x) = Σ_k K_k(x)/(s² + ω_k²), K_k(x) = b_k c_k(x)/m_k, from its certified natural
  modes (:func:`structure_family`, :mod:`flexsym.eigenmodes`), from scikit-fem
  (:func:`fem_family`, :mod:`flexsym.fem`) or from a user's own mode shapes.

The interface: the secular form
-------------------------------
Both are written in one secular form (the generalisation of (3.14)): the zeros λ = s²
are the roots of

    S(μ; x) = c(x) Π_i(μ + w_i) + Σ_i g_i(x) w_i Π_{j≠i}(μ + w_j),   μ = λ + σ,

i.e. of c(x) + Σ_i g_i(x) w_i/(μ + w_i) = 0.  For the beam σ = 0, w_i = ω_i² (the
clamped–free frequencies), g_i = K_i = Φ_iφ_i(x) and c = 1 − ΣK_i: S is a_n(λ) of
(3.14).  For a modal sum with poles 0 ≤ d_0 < d_1 < … (all rigid-body modes merged into
d_0 = 0, their residues added) σ = d_0, w_h = d_h − d_0, g_h = −K_h and c = Σ_k K_k:
then S(λ + d_0) = Σ_k K_k Π_{j≠k}(λ + d_j) is the numerator of the modal sum
(:func:`flexsym.modal.modal_numerator`).  In both, c(x) = 0 is a zero at infinity
(Theorem 3.1 part 3: Σ K_i = 1 for the beam, Σ K_k = 0 for a modal sum), and the
float64 zeros come from one diagonal-plus-rank-one eigenproblem
(:func:`flexsym.zeros.approximate_roots`).

A family gives ``w``, ``shift`` (σ), :meth:`PlantFamily.secular` (c, g in float64,
vectorised over x), :meth:`PlantFamily.secular_ball` (the same as python-flint balls),
:meth:`PlantFamily.numerator` (the certified polynomial at x), :meth:`PlantFamily.zeros`
(the certified zero set), :meth:`PlantFamily.poles`, and the few facts the events need
(what a zero at infinity and a pole crossing look like, which interval each zero of an
interlaced pattern lies in).  The event logic itself — scans, Brent refinement, sign
changes certified in ball arithmetic, bisection with certified zero sets, branch
matching — lives once, in :mod:`flexsym.loci`.

References
----------
.. [Thesis] ``shared/seeds/000_42def49a44f32580.txt``.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from fractions import Fraction
from typing import Any, Callable, Sequence

import numpy as np

from . import _validate
from .errors import CertificationError
from .model import Beam, BeamModel, _check_beam, modal_balls, numerator_poly, sensor_gains
from .modal import ACTUATOR_KINDS, SENSOR_KINDS, Actuator, ModalModel, ModalZeroSet, Sensor
from .modal import modal_numerator
from .zeros import ZeroSet, Zero, approximate_roots, certified_zero_set

__all__ = [
    "PlantFamily",
    "CrossingPole",
    "BeamFamily",
    "ModalFamily",
    "as_family",
    "structure_family",
    "fem_family",
]

_PREC = 160
"""Bits of the event certificates (as :mod:`flexsym.loci`)."""


@dataclass(frozen=True)
class CrossingPole:
    """An invariant pole −p² a zero branch can cross, and how to detect the crossing.

    ``value(x)`` (float64) and ``ball(x)`` (python-flint, at the working precision) vanish
    exactly where a zero of the family sits on the pole (a pole–zero cancellation); their
    sign change brackets the crossing.  ``rigid``: the pole is s = 0 (a rigid-body mode),
    which a zero crosses from the jω-axis onto the real axis (or back).
    """

    p2: float
    label: str
    value: Callable[[float], float]
    ball: Callable[[Any], Any]
    rigid: bool = False


class PlantFamily:
    """The interface of a plant family P(s; x): one actuator, a sensor at x ∈ [0, L].

    Subclasses set ``length``, ``unit``, ``name``, ``n`` (flexible modes), ``degree``
    (number of zeros in λ), ``w`` and ``shift`` (the secular form of the module
    docstring) and ``structure`` (the Beam or Structure described), and implement the
    methods below.
    """

    length: float
    unit: str
    name: str
    n: int
    degree: int
    w: np.ndarray
    shift: float
    structure: Any

    # -- the secular form -----------------------------------------------------------------
    def secular(self, x) -> tuple[np.ndarray, np.ndarray]:
        """(c, g) of the secular form at x (float64): shapes S and S + (degree,)."""
        raise NotImplementedError

    def secular_ball(self, x, prec: int = 128) -> tuple[Any, list]:
        """(c, g) as python-flint balls (x a float taken exactly)."""
        raise NotImplementedError

    def residues(self, x) -> np.ndarray:
        """The residues K_i(x) of the family (float64, vectorised over x)."""
        raise NotImplementedError

    def gain_sum(self, x, exact: bool = False):
        """Σ K_i(x): float64 (vectorised), or a ball when ``exact``."""
        raise NotImplementedError

    def numerator(self, x, prec: int = 128):
        """The numerator at x as a certified ``flint.arb_poly`` in λ (ascending coefficients)."""
        raise NotImplementedError

    def approx(self, xs) -> np.ndarray:
        """Float64 zeros λ at every position of ``xs``: shape (len(xs), degree), by ``|λ|``."""
        xs = np.atleast_1d(np.asarray(xs, dtype=float))
        c, g = self.secular(xs)
        mu = approximate_roots(self.w, g, c=c)
        if self.shift == 0:
            return mu
        lam = mu - self.shift
        order = np.argsort(np.abs(lam), axis=-1)
        return np.take_along_axis(lam, order, axis=-1)

    def zeros(self, x, rel_radius: float = 1e-12, prec: int = 128) -> ZeroSet:
        """All zeros at sensor position x, certified (a :class:`flexsym.zeros.ZeroSet`)."""
        raise NotImplementedError

    def zeros_sweep(self, xs, rel_radius: float = 1e-12, prec: int = 128,
                    progress: Callable | None = None) -> list:
        """:meth:`zeros` at every position of ``xs`` (``progress(k, total, x)`` after each)."""
        xs = [self.position(x) for x in np.atleast_1d(xs)]
        out = []
        for k, x in enumerate(xs):
            out.append(self.zeros(x, rel_radius, prec))
            if progress is not None:
                progress(k + 1, len(xs), x)
        return out

    def poles(self, rel_radius: float = 1e-12, prec: int = 128) -> ZeroSet:
        """The invariant poles (λ, rigid-body poles s = 0 not listed), certified."""
        raise NotImplementedError

    def position(self, x, unit: str | None = None) -> float:
        """A sensor position given in ``unit`` (None: the family's own; "L": fraction of L)."""
        return self.structure.position(x, unit)

    # -- what the events need -------------------------------------------------------------
    @property
    def match_floor(self) -> float:
        """Absolute floor of the branch-matching metric in α = 1/λ (0.1/largest pole)."""
        raise NotImplementedError

    def infinity_value(self, x):
        """A float64 function of x whose sign change is a zero passing through ∞."""
        raise NotImplementedError

    def infinity_ball(self, x):
        """The same as a ball (at the working precision)."""
        raise NotImplementedError

    def infinity_detail(self, x: float, before: float) -> tuple[str, bool]:
        """(detail text, whether a zero enters the right half plane) of a passage at x,
        ``before`` being :meth:`infinity_value` just left of it; None instead of the bool
        when no zero passes through ∞ there (the whole numerator vanishes at x)."""
        raise NotImplementedError

    def crossing_poles(self) -> list[CrossingPole]:
        """The poles a zero branch can cross (certified poles, with their detectors)."""
        raise NotImplementedError

    def onset_mechanism(self, a: float, b: float) -> str:
        """How the first right-half-plane zero appeared between a and b (text)."""
        raise NotImplementedError

    def interlacing_bounds(self) -> tuple[np.ndarray, np.ndarray]:
        """(lo, hi): the interlaced pattern has lo_i < −λ_i < hi_i (−λ sorted ascending)."""
        raise NotImplementedError

    def vanishes(self, xs) -> np.ndarray:
        """Where the transfer function is identically zero (every residue 0, e.g. a
        displacement sensor on a pinned end): no zero set exists there."""
        return np.zeros(np.shape(xs), dtype=bool)

    # -- models ---------------------------------------------------------------------------
    def model(self, x) -> ModalModel:
        """The :class:`flexsym.modal.ModalModel` with the sensor at x."""
        raise NotImplementedError

    def transfer_function(self, x):
        """P(s; x) as a python-control TransferFunction (validated; see ModalModel)."""
        return self.model(x).transfer_function()

    def state_space(self, positions: Sequence[float] = (), rates: Sequence[float] = ()):
        """Modal state space with displacement sensors at ``positions`` and rate sensors at
        ``rates`` (outputs in that order)."""
        raise NotImplementedError

    def __repr__(self) -> str:
        return f"<{type(self).__name__} {self.name!r}: {self.n} flexible modes>"


# ==========================================================================================
# the dissertation's beam
# ==========================================================================================


class BeamFamily(PlantFamily):
    """The n-mode translating beam of [Thesis]_, (3.7): base force, displacement sensor at x.

    Every method calls the thesis path (:class:`flexsym.model.BeamModel`,
    :func:`flexsym.model.sensor_gains`, :func:`flexsym.zeros.zeros`, …), so the loci and
    events of a BeamFamily are those of the beam, bit for bit.

    Examples
    --------
    The secular form is (3.14): c = 1 − ΣK_i, g = K_i, and its zeros are those of
    :func:`flexsym.zeros.zeros`:

    >>> from flexsym.thesis import beam_3ft
    >>> f = BeamFamily(beam_3ft(), 3)
    >>> c, g = f.secular(1.5)
    >>> bool(abs(c - (1 - g.sum())) == 0), f.zeros(1.5).kinds() == f.approx_kinds(1.5)
    (True, True)
    """

    def __init__(self, beam: Beam, n: int) -> None:
        self.beam = _check_beam(beam)
        self.n = _validate.mode_number(n, "n")
        self._model = BeamModel(beam, self.n)  # checks the float64 range
        self.length, self.unit, self.name = beam.length, beam.unit, beam.name
        self.degree = self.n
        self.w = self._model.omega**2
        self.shift = 0.0
        self._w2b = None

    @property
    def structure(self) -> Beam:
        return self.beam

    def secular(self, x):
        K = self._model.gains(x)
        return 1.0 - K.sum(axis=-1), K

    def secular_ball(self, x, prec: int = 128):
        K = sensor_gains(self.beam, self.n, x, prec)
        return 1 - sum(K), K

    def residues(self, x):
        """K_i = Φ_iφ_i(x), the gains of Theorem 3.1 (float64)."""
        return self._model.gains(x)

    def gain_sum(self, x, exact: bool = False):
        from .zeros import gain_sum

        return gain_sum(self.beam, self.n, x, exact)

    def numerator(self, x, prec: int = 128):
        return numerator_poly(self.beam, self.n, x, prec)

    def approx(self, xs):
        return approximate_roots(self._model.omega**2, self._model.gains(xs))

    def approx_kinds(self, x) -> dict:
        """Kinds of the float64 zeros at x (a quick look; the certified ones: :meth:`zeros`)."""
        lam = self.approx([x])[0]
        real = np.abs(lam.imag) <= 1e-9 * np.abs(lam)
        neg = int(np.count_nonzero(real & (lam.real < 0)))
        pos = int(np.count_nonzero(real)) - neg
        return {"imaginary-axis": neg, "real (NMP pair)": pos,
                "complex (quadruple)": int(lam.size) - neg - pos}

    def zeros(self, x, rel_radius: float = 1e-12, prec: int = 128) -> ZeroSet:
        from .zeros import zeros

        return zeros(self.beam, self.n, x, rel_radius=rel_radius, prec=prec)

    def zeros_sweep(self, xs, rel_radius: float = 1e-12, prec: int = 128,
                    progress: Callable | None = None) -> list:
        from .zeros import zeros_sweep

        return zeros_sweep(self.beam, self.n, xs, rel_radius, prec, progress)

    def poles(self, rel_radius: float = 1e-12, prec: int = 128) -> ZeroSet:
        from .zeros import poles

        return poles(self.beam, self.n, rel_radius=rel_radius, prec=prec)

    def position(self, x, unit: str | None = None) -> float:
        return self.beam.position(x, unit)

    @property
    def match_floor(self) -> float:
        return 0.1 / float(BeamModel(self.beam, self.n).omega[-1] ** 2)

    def infinity_value(self, x):
        total = self._model.gains(x).sum(axis=-1)
        total = total if np.ndim(x) else float(total)
        return total - 1.0

    def infinity_ball(self, x):
        return sum(sensor_gains(self.beam, self.n, x, _PREC)) - 1

    def infinity_detail(self, x: float, before: float) -> tuple[str, bool]:
        direction = "above 1 (a zero enters the RHP through ∞)" if before < 0 else "back below 1"
        return f"Σ K_i = 1; Σ K_i goes {direction}", bool(before < 0)

    def crossing_poles(self) -> list[CrossingPole]:
        from .zeros import poles

        model = self._model
        w2 = model.omega**2
        out = []
        ps = sorted(poles(self.beam, self.n, prec=_PREC).zeros, key=lambda z: -z.mid.real)
        for k, pz in enumerate(ps):
            p2 = -pz.mid.real
            g = (lambda p2: lambda x: 1.0 + p2 * float(np.sum(model.gains(x) / (w2 - p2))))(p2)
            pb = -pz.lam.real

            def gb(xb, pb=pb):
                if self._w2b is None:
                    self._w2b = modal_balls(self.beam, self.n, _PREC)[0]
                K = sensor_gains(self.beam, self.n, xb, _PREC)
                return 1 + pb * sum(kk / (w - pb) for kk, w in zip(K, self._w2b))

            out.append(CrossingPole(p2, f"p{k + 1} = j{math.sqrt(p2):.6g}", g, gb))
        return out

    def onset_mechanism(self, a: float, b: float) -> str:
        s_a, s_b = self.gain_sum(a) - 1, self.gain_sum(b) - 1
        return "a zero through ∞ (Σ K_i = 1)" if s_a < 0 <= s_b else \
            "a collision of two jω-axis zeros"

    def interlacing_bounds(self):
        w2 = self._model.omega**2
        return w2, np.r_[w2[1:], np.inf]

    def model(self, x) -> ModalModel:
        return ModalModel.from_beam_model(self._model, [("displacement", x)])

    def transfer_function(self, x):
        """(3.7) as a python-control TransferFunction (:meth:`flexsym.model.BeamModel.transfer_function`)."""
        return self._model.transfer_function(x)

    def state_space(self, positions: Sequence[float] = (), rates: Sequence[float] = ()):
        return self._model.state_space(positions, rates=rates)


# ==========================================================================================
# modal sums: structures, FEM, a user's mode shapes
# ==========================================================================================


def _exact_ball(v: float):
    import flint

    return flint.arb(float(v))


class ModalFamily(PlantFamily):
    """P(s; x) = Σ_k K_k(x)/(s² + ω_k²), K_k(x) = b_k c_k(x)/m_k, the sensor moving along.

    Parameters
    ----------
    omega2 : sequence of float
        ω_k² >= 0, one per mode (0: a rigid-body mode); positive ones distinct.
    actuator : Actuator
        The fixed input and its mode-shape values b_k (:class:`flexsym.modal.Actuator`).
    sensor : str
        ``"displacement"``, ``"slope"`` or ``"velocity"``.
    shape : callable
        ``shape(x)`` → c_k(x), float64 array of shape ``x.shape + (modes,)``: the sensor's
        mode-shape values (φ_k(x), or φ_k'(x) for a slope sensor).
    length : float
        L; positions lie in [0, L].
    shape_ball : callable, optional
        ``shape_ball(x, prec)`` → list of python-flint balls enclosing c_k(x).  Default:
        ``shape(x)`` taken as exact binary numbers (imported data: the certificate is then
        for the model the floats define).
    omega2_ball, actuator_ball, mass_ball : callable, optional
        ``f(prec)`` → list of balls (ω_k², b_k, m_k); default the floats taken exactly.
    modal_masses : sequence of float, optional
        m_k > 0 (default 1).
    damping : float or sequence of float
        ζ_k (used by :meth:`model`; the zeros are those of the undamped sum).
    name, unit : str
    structure : object, optional
        What the family describes (a Structure), for :meth:`position` and labels.
    n : int, optional
        Flexible modes (default: the number of ω_k > 0).

    Examples
    --------
    Two modes and a rigid body, a force at x = 1 and a sensor whose shapes are
    (1, 1 − x, x²): the family at x is the modal model with those shape values, and its
    certified zeros are the modal model's:

    >>> import numpy as np
    >>> shape = lambda x: np.stack([np.ones_like(np.asarray(x, float)), 1 - np.asarray(x),
    ...                             np.asarray(x) ** 2], axis=-1)
    >>> f = ModalFamily([0.0, 4.0, 25.0], Actuator("force", 1.0, [1.0, 0.5, 1.0]),
    ...                 "displacement", shape, length=1.0)
    >>> zs, ref = f.zeros(0.5), f.model(0.5).zeros()
    >>> bool(np.allclose(zs.lam, ref.lam, rtol=1e-13)), zs.kinds()
    (True, {'imaginary-axis': 2, 'real (NMP pair)': 0, 'complex (quadruple)': 0})

    A mode with K_k(x) = 0 stays a pole of the family, with a zero on it (a pole–zero
    cancellation, the event "pole crossing" of :func:`flexsym.loci.pole_crossings`);
    :meth:`flexsym.modal.ModalModel.zeros` drops such a mode instead.
    """

    def __init__(self, omega2: Sequence[float], actuator: Actuator, sensor: str,
                 shape: Callable, *, length: float, shape_ball: Callable | None = None,
                 omega2_ball: Callable | None = None, actuator_ball: Callable | None = None,
                 mass_ball: Callable | None = None, modal_masses: Sequence[float] | None = None,
                 damping: float | Sequence[float] = 0.0, name: str = "modal family",
                 unit: str = "m", structure: Any = None, n: int | None = None) -> None:
        d = np.asarray(omega2, dtype=float)
        if d.ndim != 1 or d.size < 2 or not np.isfinite(d).all() or (d < 0).any():
            raise ValueError("omega2 must be a list of at least two finite values >= 0")
        pos = d[d > 0]
        if len(set(pos.tolist())) != pos.size:
            raise ValueError("omega2: repeated flexible frequencies are not supported")
        if not isinstance(actuator, Actuator):
            raise ValueError(f"actuator must be an Actuator, got {type(actuator).__name__}")
        if len(actuator.shape) != d.size:
            raise ValueError(f"actuator.shape has {len(actuator.shape)} values but there are "
                             f"{d.size} modes")
        if sensor not in SENSOR_KINDS:
            raise ValueError(f"sensor must be one of {', '.join(SENSOR_KINDS)}, got {sensor!r}")
        if not callable(shape):
            raise ValueError("shape must be callable: x -> mode-shape values")
        self.length = _validate.positive(length, "length")
        m = np.ones(d.size) if modal_masses is None else np.asarray(modal_masses, dtype=float)
        if m.shape != d.shape or not (np.isfinite(m).all() and (m > 0).all()):
            raise ValueError("modal_masses must be one positive value per mode")
        self.omega2 = d
        self.actuator = actuator
        self.sensor = sensor
        self._shape = shape
        self._shape_ball = shape_ball
        self._omega2_ball = omega2_ball
        self._actuator_ball = actuator_ball
        self._mass_ball = mass_ball
        self.modal_masses = m
        self.damping = damping
        self.name, self.unit = str(name), str(unit)
        self._structure = structure
        self.n = int(pos.size) if n is None else _validate.mode_number(n, "n")
        # pole groups: every rigid-body mode (d = 0) in one group, each flexible mode alone
        order = np.argsort(d, kind="stable")
        self._rigid = [int(k) for k in order if d[k] == 0]
        self._flex = [int(k) for k in order if d[k] > 0]
        groups = ([self._rigid] if self._rigid else []) + [[k] for k in self._flex]
        self._groups = groups
        self.poles2 = np.array([d[g[0]] for g in groups])           # d_0 < d_1 < …
        self.degree = len(groups) - 1
        self.shift = float(self.poles2[0])
        self.w = self.poles2[1:] - self.shift
        self._b = np.asarray(actuator.shape, dtype=float) / m
        self._cache: dict = {}

    @property
    def structure(self):
        return self._structure

    @property
    def rigid_body_modes(self) -> int:
        return len(self._rigid)

    def position(self, x, unit: str | None = None) -> float:
        if self._structure is not None and hasattr(self._structure, "position"):
            return self._structure.position(x, unit)
        x = _validate.real(x, "x")
        v = x * self.length if unit == "L" else x
        if unit not in (None, "L", self.unit):
            raise ValueError(f"cannot convert unit {unit!r} to the family's unit {self.unit!r}")
        return _validate.position(v, self.length)

    # -- residues -------------------------------------------------------------------------
    def _sensor_values(self, x) -> np.ndarray:
        xs = _validate.positions(x, self.length)
        c = np.asarray(self._shape(xs), dtype=float)
        if c.shape != xs.shape + (self.omega2.size,) or not np.isfinite(c).all():
            raise ValueError(f"shape(x) must return finite values of shape "
                             f"{xs.shape + (self.omega2.size,)}, got {c.shape}")
        return c

    def mode_residues(self, x) -> np.ndarray:
        """K_k(x) = b_k c_k(x)/m_k of every mode (not merged), float64."""
        return self._b * self._sensor_values(x)

    def residues(self, x) -> np.ndarray:
        """The residues per pole group (rigid-body modes merged first), float64."""
        K = self.mode_residues(x)
        return np.stack([K[..., g].sum(axis=-1) for g in self._groups], axis=-1)

    def _balls(self, what: str, prec: int, make: Callable | None, floats) -> list:
        key = (what, prec)
        if key not in self._cache:
            import flint

            with flint.ctx.workprec(prec):
                vals = make(prec) if make is not None else [_exact_ball(v) for v in floats]
            self._cache[key] = list(vals)
        return self._cache[key]

    def _residue_balls(self, x, prec: int) -> list:
        import flint

        if not isinstance(x, flint.arb):
            x = _validate.position(x, self.length)
        b = self._balls("b", prec, self._actuator_ball, self.actuator.shape)
        m = self._balls("m", prec, self._mass_ball, self.modal_masses)
        with flint.ctx.workprec(prec):
            if self._shape_ball is not None:
                c = list(self._shape_ball(x, prec))
            else:
                c = [_exact_ball(v) for v in self._sensor_values(float(x.mid()) if isinstance(
                    x, flint.arb) else x)]
            K = [bi * ci / mi for bi, ci, mi in zip(b, c, m)]
            return [sum((K[k] for k in g), flint.arb(0)) for g in self._groups]

    def _pole_balls(self, prec: int) -> list:
        d = self._balls("d", prec, self._omega2_ball, self.omega2)
        import flint

        return [d[g[0]] if self.omega2[g[0]] > 0 else flint.arb(0) for g in self._groups]

    def gain_sum(self, x, exact: bool = False):
        """Σ_k K_k(x), the leading coefficient of the numerator (0: a zero at ∞)."""
        if exact:
            import flint

            with flint.ctx.workprec(128):
                return sum(self._residue_balls(x, 128), flint.arb(0))
        total = self.residues(x).sum(axis=-1)
        return total if np.ndim(x) else float(total)

    # -- secular form ---------------------------------------------------------------------
    def secular(self, x):
        R = self.residues(x)
        return R.sum(axis=-1), -R[..., 1:]

    def secular_ball(self, x, prec: int = 128):
        import flint

        R = self._residue_balls(x, prec)
        with flint.ctx.workprec(prec):
            return sum(R, flint.arb(0)), [-r for r in R[1:]]

    def numerator(self, x, prec: int = 128):
        """N(λ) = Σ_k K_k Π_{j≠k}(λ + d_j) at x (:func:`flexsym.modal.modal_numerator`)."""
        return modal_numerator(self._pole_balls(prec), self._residue_balls(x, prec), prec)

    def zeros(self, x, rel_radius: float = 1e-12, prec: int = 128) -> ModalZeroSet:
        """All zeros at x, certified: the roots of :meth:`numerator` (undamped).

        Raises
        ------
        CertificationError
            If Σ K_k(x) = 0 to rounding (a zero at ∞), every residue is zero (the
            transfer function vanishes identically), or the roots cannot be isolated.
        """
        x = self.position(x)
        R = self.residues(x)
        if not R.any():
            raise CertificationError(f"every residue is zero at x = {x:g}: the sensor sees no "
                                     "mode (the transfer function is identically zero)")
        approx = self.approx([x])[0]

        def rebuild(p):
            return self.numerator(x, p)

        base = certified_zero_set(list(approx), rebuild, n=self.n, x=x, rel_radius=rel_radius,
                                  prec=prec)
        return ModalZeroSet(n=base.n, x=base.x, zeros=base.zeros, leading=base.leading,
                            prec=base.prec,
                            zeros_at_origin=1 if self.sensor == "velocity" else 0)

    def poles(self, rel_radius: float = 1e-12, prec: int = 128) -> ZeroSet:
        """The flexible poles λ = −ω_k² as exactly real boxes (the rigid s = 0 not listed)."""
        import flint

        prec = _validate.prec(prec, minimum=53)
        d = self._pole_balls(prec)
        with flint.ctx.workprec(prec):
            zs = [Zero(flint.acb(-dk), "imaginary-axis", prec)
                  for dk, d0 in zip(d, self.poles2) if d0 > 0]
            zs.sort(key=lambda z: (abs(z.mid), z.mid.imag))
            return ZeroSet(n=self.n, x=math.nan, zeros=tuple(zs), leading=flint.arb(1), prec=prec)

    # -- events ---------------------------------------------------------------------------
    @property
    def match_floor(self) -> float:
        return 0.1 / float(self.poles2[-1])

    def infinity_value(self, x):
        return self.gain_sum(x)

    def infinity_ball(self, x):
        import flint

        return sum(self._residue_balls(x, _PREC), flint.arb(0))

    def infinity_detail(self, x: float, before: float) -> tuple[str, bool | None]:
        # near Σ K_k = 0 the largest zero is λ ≈ Σ K_k d_k / Σ K_k
        R = self.residues(x)
        scale = float(np.abs(self.residues(np.linspace(0.0, self.length, 201))).max())
        if float(np.abs(R).max()) <= 1e-9 * scale:
            # every residue vanishes here (a node of every mode shape: P(s; x) ≡ 0): the
            # numerator loses a common factor, no zero passes through ∞ (None: not an event)
            return ("Σ K_i = 0 because every residue vanishes (P ≡ 0 at this x)", None)
        s1 = float(np.sum(R * self.poles2))
        after = -1.0 if before > 0 else 1.0
        enters = (s1 > 0) == (after > 0)
        word = "enters" if enters else "leaves"
        sign = "positive" if after > 0 else "negative"
        return (f"Σ K_i = 0; Σ K_i becomes {sign} (a zero {word} the RHP through ∞)",
                bool(enters))

    def crossing_poles(self) -> list[CrossingPole]:
        out = []
        k_flex = 0
        for k, d0 in enumerate(self.poles2):
            def value(x, k=k):
                return float(self.residues(x)[..., k])

            def ball(xb, k=k):
                return self._residue_balls(xb, _PREC)[k]

            if d0 == 0:
                out.append(CrossingPole(0.0, "s = 0 (rigid body)", value, ball, rigid=True))
            else:
                k_flex += 1
                out.append(CrossingPole(float(d0), f"p{k_flex} = j{math.sqrt(d0):.6g}", value,
                                        ball))
        return out

    def onset_mechanism(self, a: float, b: float) -> str:
        if (self.gain_sum(a) > 0) != (self.gain_sum(b) > 0):
            return "a zero through ∞ (Σ K_i = 0)"
        if self._rigid:
            r0a, r0b = self.residues(a)[0], self.residues(b)[0]
            if (r0a > 0) != (r0b > 0):
                return "a zero through s = 0 (the rigid-body residue vanishes)"
        return "a collision of two jω-axis zeros"

    def interlacing_bounds(self):
        return self.poles2[:-1], self.poles2[1:]

    def vanishes(self, xs) -> np.ndarray:
        return ~self.residues(xs).any(axis=-1)

    # -- models ---------------------------------------------------------------------------
    def model(self, x) -> ModalModel:
        x = self.position(x)
        c = self._sensor_values(x)
        return ModalModel(np.sqrt(self.omega2), self.actuator, Sensor(self.sensor, x, c),
                          modal_masses=self.modal_masses, damping=self.damping, name=self.name,
                          unit=self.unit, length=self.length)

    def state_space(self, positions: Sequence[float] = (), rates: Sequence[float] = ()):
        """Modal state space (:meth:`flexsym.modal.ModalModel.state_space`): displacement
        sensors at ``positions`` and velocity sensors at ``rates``, in that order."""
        pos = [self.position(x) for x in np.atleast_1d(positions)] if len(
            np.atleast_1d(positions)) else []
        rat = [self.position(x) for x in np.atleast_1d(rates)] if len(
            np.atleast_1d(rates)) else []
        if not pos and not rat:
            raise ValueError("at least one position or rate sensor is needed")
        sens = [Sensor("displacement", x, self._sensor_values(x)) for x in pos]
        sens += [Sensor("velocity", x, self._sensor_values(x)) for x in rat]
        return ModalModel(np.sqrt(self.omega2), self.actuator, sens,
                          modal_masses=self.modal_masses, damping=self.damping,
                          name=self.name, unit=self.unit, length=self.length).state_space()


# ==========================================================================================
# constructors
# ==========================================================================================


def as_family(plant, n: int | None = None) -> PlantFamily:
    """A :class:`PlantFamily` from a family (``n`` None or equal to its ``n``) or a Beam.

    Parameters
    ----------
    plant : PlantFamily or flexsym.model.Beam
        A family is returned as it is; a Beam becomes the :class:`BeamFamily` of (3.7).
    n : int, optional
        Number of flexible modes: required for a Beam, checked against a family's own.

    Returns
    -------
    PlantFamily

    Examples
    --------
    A beam's family has the beam's certified zeros (the thesis path itself):

    >>> from flexsym.thesis import beam_3ft
    >>> from flexsym.zeros import zeros
    >>> f = as_family(beam_3ft(), 3)
    >>> bool((f.zeros(1.2).lam == zeros(beam_3ft(), 3, 1.2).lam).all()), as_family(f) is f
    (True, True)
    """
    if isinstance(plant, PlantFamily):
        if n is not None and _validate.mode_number(n, "n") != plant.n:
            raise ValueError(f"n = {n} but the family has {plant.n} flexible modes")
        return plant
    if isinstance(plant, Beam):
        if n is None:
            raise ValueError("a Beam needs the number of modes n")
        return BeamFamily(plant, n)
    raise ValueError(f"beam must be a flexsym Beam or a PlantFamily, got {type(plant).__name__}")


def _default_actuator(structure) -> tuple[str, float]:
    if structure.base.kind == "hub":
        return ("torque", 0.0)
    if structure.base.kind == "translating":
        return ("base-force", 0.0)
    return ("force", structure.length)


def _actuator_spec(spec, structure) -> tuple[str, float]:
    if spec is None:
        return _default_actuator(structure)
    if isinstance(spec, str):
        spec = (spec, 0.0 if spec != "force" else structure.length)
    if not (isinstance(spec, (tuple, list)) and len(spec) == 2 and isinstance(spec[0], str)):
        raise ValueError(f"actuator must be a kind or a (kind, x) pair, got {spec!r}")
    kind, x = spec[0], _validate.real(spec[1], "actuator x")
    if kind not in ACTUATOR_KINDS:
        raise ValueError(f"actuator kind must be one of {', '.join(ACTUATOR_KINDS)}, "
                         f"got {kind!r}")
    if kind != "force" and x != 0:
        raise ValueError(f"a {kind} acts at x = 0, got x = {x!r}")
    x = _validate.position(x, structure.length, "actuator x")
    return kind, x


# which end kinds fix w (displacement) and w' (slope) exactly
_FIX_W = ("clamped", "pinned", "hub")
_FIX_SLOPE = ("clamped", "sliding", "translating")


def _structural_zero(structure, x: float, derivative: int) -> bool:
    """φ^(derivative)(x) = 0 for every mode because an end condition fixes it."""
    fixed = _FIX_W if derivative == 0 else _FIX_SLOPE
    return (x == 0 and structure.base.kind in fixed) or \
        (x == structure.length and structure.tip.kind in fixed)


def _decimal_ball(x):
    """A position as the structure reads its floats: the decimal its ``repr`` shows, exactly
    (so x = L, a float, is the structure's decimal length, not the binary number above or
    below it); a ball is passed through."""
    import flint

    if isinstance(x, flint.arb):
        return x
    q = Fraction(repr(float(x)))
    return flint.arb(flint.fmpq(q.numerator, q.denominator))


def structure_family(structure, n: int, actuator=None, sensor: str = "displacement",
                     digits: int = 20) -> ModalFamily:
    """The modal family of a structure from its certified natural modes.

    The modes of :func:`flexsym.eigenmodes.natural_modes` (rigid-body modes included),
    normalised in the configuration's mass inner product (so every modal mass is the
    segments' mass Σρ_jℓ_j); b_k is φ_k'(0) for a hub torque, φ_k(0) for a base force,
    φ_k(x_a) for a point force; c_k(x) is φ_k(x) (displacement, velocity) or φ_k'(x)
    (slope).  Balls: β_kL re-certified at each precision the zero certificate asks for
    (:meth:`flexsym.eigenmodes.NaturalModes.omega_ball`), shapes by
    :meth:`flexsym.eigenmodes.ModeShape.ball`; a value an end condition fixes (φ(0) at a
    clamped, pinned or hub base, φ'(0) at a clamped, sliding or translating one, likewise
    at the tip) is exactly 0.

    Parameters
    ----------
    structure : flexsym.structure.Structure
    n : int
        Number of flexible modes (the rigid-body modes are added).
    actuator : str or (str, float), optional
        ``"torque"``, ``"base-force"``, ``"force"`` (at the tip) or ``("force", x_a)``;
        default: the base's own drive (hub → torque, translating → base force), else a
        force at the tip.
    sensor : str
        ``"displacement"``, ``"slope"`` or ``"velocity"``.
    digits : int
        Digits of the natural modes (the float64 data; the balls are re-certified).

    Returns
    -------
    ModalFamily

    Examples
    --------
    The slewing link (hub torque, displacement at x): collocated-like near the hub, with
    a non-minimum-phase zero at the tip (the classic non-collocated link):

    >>> from flexsym.structure import preset
    >>> f = structure_family(preset("slewing-link"), 3)
    >>> f.zeros(0.05).n_nmp, f.zeros(1.0).n_nmp > 0
    (0, True)

    Verifying: the certified zeros at the tip make the modal sum vanish:

    >>> G = f.model(1.0)
    >>> all(abs(G.frequency_response(abs(z.mid) ** 0.5, 0)) < 1e-9 for z in f.zeros(1.0).zeros
    ...     if z.kind == "imaginary-axis")
    True
    """
    from .eigenmodes import natural_modes
    from .structure import Structure

    if not isinstance(structure, Structure):
        raise ValueError(f"structure must be a Structure, got {type(structure).__name__}")
    n = _validate.mode_number(n, "n")
    if sensor not in SENSOR_KINDS:
        raise ValueError(f"sensor must be one of {', '.join(SENSOR_KINDS)}, got {sensor!r}")
    akind, ax = _actuator_spec(actuator, structure)
    if akind == "torque" and structure.base.kind in _FIX_SLOPE:
        raise ValueError(f"a torque at a {structure.base.kind} base does nothing (w'(0) = 0)")
    if akind == "base-force" and structure.base.kind in _FIX_W:
        raise ValueError(f"a base force at a {structure.base.kind} base does nothing (w(0) = 0)")
    if akind == "force" and _structural_zero(structure, ax, 0):
        raise ValueError(f"a force at x = {ax:g} does nothing (the end fixes w there)")
    modes = natural_modes(structure, n, digits=max(int(digits), 20))
    R = modes.rigid_body_modes
    shapes = [modes.rigid_shape(k) for k in range(1, R + 1)] + \
        [modes.shape(i) for i in range(1, n + 1)]
    omega2 = [0.0] * R + [float(w) ** 2 for w in modes.omega]
    deriv = 1 if sensor == "slope" else 0
    a_at, a_der = (0.0, 1) if akind == "torque" else ((0.0, 0) if akind == "base-force"
                                                       else (ax, 0))
    b = [0.0 if _structural_zero(structure, a_at, a_der) else float(s(a_at, a_der))
         for s in shapes]
    if not any(b):
        raise ValueError(f"the {akind} actuator excites no mode")

    def shape(xs):
        xs = np.asarray(xs, dtype=float)
        out = np.stack([np.asarray(s(xs, deriv), dtype=float) for s in shapes], axis=-1)
        for end in (0.0, structure.length):
            if _structural_zero(structure, end, deriv):
                out[xs == end] = 0.0
        return out

    def shape_ball(x, prec):
        import flint

        if not isinstance(x, flint.arb) and _structural_zero(structure, float(x), deriv):
            return [flint.arb(0)] * len(shapes)
        xb = _decimal_ball(x)
        return [s.ball(xb, deriv, prec=prec) for s in shapes]

    def omega2_ball(prec):
        import flint

        with flint.ctx.workprec(prec + 20):
            out = [flint.arb(0)] * R + [modes.omega_ball(i, prec + 10) ** 2
                                        for i in range(1, n + 1)]
        return out

    def actuator_ball(prec):
        import flint

        if _structural_zero(structure, a_at, a_der):
            return [flint.arb(0)] * len(shapes)
        return [s.ball(_decimal_ball(a_at), a_der, prec=prec) for s in shapes]

    mass = sum((Fraction(repr(float(s.rho))) * Fraction(repr(float(s.length)))
                for s in structure.segments), Fraction(0))

    def mass_ball(prec):
        import flint

        return [flint.arb(flint.fmpq(mass.numerator, mass.denominator))] * len(shapes)

    damping = [0.0] * R + [structure.zeta_of(i) for i in range(1, n + 1)]
    fam = ModalFamily(omega2, Actuator(akind, a_at if akind != "force" else ax, b), sensor,
                      shape, length=structure.length, shape_ball=shape_ball,
                      omega2_ball=omega2_ball, actuator_ball=actuator_ball, mass_ball=mass_ball,
                      modal_masses=[float(mass)] * len(shapes), damping=damping,
                      name=structure.name, unit=structure.unit, structure=structure, n=n)
    fam.modes = modes
    return fam


def fem_family(beam, n: int, actuator=None, sensor: str = "displacement", elements: int = 64,
               base=None, tip=None, zeta=None) -> ModalFamily:
    """The modal family of a beam from scikit-fem (:mod:`flexsym.fem`): any section.

    The FEM eigenpairs (mass-normalised, rigid-body modes included) and the elements' own
    Hermite interpolation of the mode shapes at any x.  The certificate of the zeros is
    for the model these float64 data define (frequencies, shape values taken as exact
    binary numbers), as for imported modal data (:mod:`flexsym.modal`).

    Parameters
    ----------
    beam : Structure or flexsym.fem.Section
    n : int
        Flexible modes.
    actuator, sensor :
        As :func:`structure_family`.
    elements : int
        Number of elements.
    base, tip, zeta :
        End conditions and damping of a Section (see :func:`flexsym.fem.fem_modal`).

    Returns
    -------
    ModalFamily

    Examples
    --------
    The FEM slewing link has the certified family's tip zeros to ~8 digits:

    >>> import numpy as np
    >>> from flexsym.structure import preset
    >>> a = fem_family(preset("slewing-link"), 3, elements=128).zeros(1.0).lam
    >>> b = structure_family(preset("slewing-link"), 3).zeros(1.0).lam
    >>> bool(np.allclose(a, b, rtol=1e-7))
    True
    """
    from .fem import _probe, _solve

    n = _validate.mode_number(n, "n")
    if sensor not in SENSOR_KINDS:
        raise ValueError(f"sensor must be one of {', '.join(SENSOR_KINDS)}, got {sensor!r}")
    section, base_end, tip_end, zeta_of, rigid, disc, lam, X = _solve(beam, n, elements, base,
                                                                      tip, zeta)
    L = section.length

    class _Ends:  # the end kinds, for the actuator defaults and the structural zeros
        length = L
        base = base_end
        tip = tip_end

    akind, ax = _actuator_spec(actuator, _Ends)
    if akind == "force":
        b = (_probe(disc.basis, [ax], derivative=False) @ X)[0]
    else:
        b = (_probe(disc.basis, [0.0], derivative=(akind == "torque")) @ X)[0]
        ax = 0.0
    deriv = sensor == "slope"

    def shape(xs):
        xs = np.asarray(xs, dtype=float)
        flat = xs.ravel()
        vals = _probe(disc.basis, flat, derivative=deriv) @ X if flat.size else \
            np.zeros((0, X.shape[1]))
        out = vals.reshape(xs.shape + (X.shape[1],))
        for end in (0.0, L):
            if _structural_zero(_Ends, end, int(deriv)):
                out[xs == end] = 0.0
        return out

    damping = [0.0] * rigid + [zeta_of(i) for i in range(1, n + 1)]
    name = getattr(beam, "name", "beam")
    return ModalFamily(np.asarray(lam, dtype=float), Actuator(akind, ax, b), sensor, shape,
                       length=L, damping=damping, name=f"{name} (FEM, {elements} elements)",
                       unit=section.unit, structure=beam if hasattr(beam, "position") else None,
                       n=n)
