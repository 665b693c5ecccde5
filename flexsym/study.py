"""Parameter studies at scale: Monte Carlo and grid stability studies as Dask tasks.

The dissertation ([Thesis]_) tests robustness at single points (one 30 % drop of all
modal frequencies in Table 3.3, 25 % in Table 3.6, 35 % in Table 4.2).  A *study*
asks the question over many points: what fraction of closed loops stays stable when
every mode's frequency and damping is uncertain, or where in the (sensor position ×
frequency scale) plane the loop is stable.  Every sample's stability is *certified*:
the closed-loop characteristic polynomial χ = d_P d_C + k n_P n_C is formed in exact
rational arithmetic from the sample's float64 data (every float64 is a binary
rational) and its right-half-plane roots are counted by Routh's array
(:func:`flexsym.robust.routh_count`): in 128-bit ball arithmetic on balls enclosing the
exact coefficients (this decides almost every sample, about 4x faster), in exact rational
arithmetic where a first-column ball contains 0.  A sample whose Routh array meets an
exact zero in its first column (a root on the imaginary axis, or Routh's singular case)
is recorded as *undecided* — except χ(0) = 0, which proves a root at s = 0 (not
asymptotically stable: unstable).

The plant is a modal sum (the generalisation of (3.7) of [Thesis]_)

    P(s) = Σ_i K_i / (s² + 2ζ_iω_i s + ω_i²)   (times s for a velocity sensor),

and χ uses the unreduced d_P = Π_i (s² + 2ζ_iω_i s + ω_i²), the characteristic
polynomial of the modal realisation: its roots are all closed-loop eigenvalues,
hidden modes included (internal stability).

Study kinds
-----------
``monte-carlo``
    ``samples`` random perturbations: each flexible mode's frequency ω_i → ω_i (1 + u_i),
    u_i uniform in ±``frequency_pct`` %, a common scale of all frequencies (±``scale_pct``
    %), each flexible mode's damping ζ_i uniform in ``damping = [lo, hi]``, the loop gain
    (±``gain_pct`` %).  The summary is the fraction of certified stable loops with a
    **Wilson score interval** [Wilson]_ (:func:`wilson_interval`, checked against the
    published cases of [Newcombe]_).
``grid``
    A map over sensor position x × frequency scale f (ω_i → f ω_i, the residues fixed:
    the dissertation's perturbation, as :func:`flexsym.robust.loop_family`): each cell
    point certified stable, unstable or undecided.
``minimax``
    The convergence of the direct method (3.22)–(3.23) of [Thesis]_
    (:func:`flexsym.minimax.minimax_direct`) from ``samples`` random starts: the unknowns
    θ, ξ uniform in [``starts.low``, ``starts.high``], λ in (0, ``starts.high``).  A start
    *succeeds* when the result carries the equalizer certificate (``converged``) and its
    closed loop Φσ + Ψρ is certified stable (Routh on its float64 coefficients, exactly);
    the fraction of successes gets a Wilson interval.  The plant is a ``tf``; the
    ``[weights]`` are ``kind = "double-integrator"`` or ``"flexible"`` ((3.26), with
    ``tau1``, ``tau2``, ``reading``) or ``"explicit"`` (``alpha1``, ``beta1``, ``alpha2``,
    ``beta2``: V = α₁/β₁, W = α₂/β₂ of (3.21)).

Plants: ``modal`` (frequencies and residues), ``beam`` (a user's uniform translating
beam, :class:`flexsym.model.BeamModel`), ``structure`` (a :mod:`flexsym.structure`
preset or table, its certified natural modes from :func:`flexsym.eigenmodes.natural_modes`)
and ``tf`` (a transfer function num/den; Monte Carlo over the common frequency scale,
P_f(s) = f⁻² P(s/f), and the gain only).

Reproducibility
---------------
The samples are cut into chunks of ``chunk`` samples (cells for a grid); chunk i draws
its numbers from ``numpy.random.default_rng(SeedSequence(seed).spawn(n_chunks)[i])``.
A chunk's numbers depend only on the seed, the spec (``chunk`` included: another chunk
size draws other numbers) and i — never on which worker runs it or when — and the rows
are assembled in chunk order, so the table is byte-identical with any number of workers, on a ``distributed.LocalCluster`` (one worker per core by
default) or on an existing cluster given by its scheduler address.

Spec (TOML)
-----------
::

    study = "monte-carlo"   # or "grid"
    seed = 2026
    samples = 2000          # monte-carlo
    chunk = 250             # samples (cells) per task
    confidence = 0.95       # of the Wilson interval

    [plant]                 # kind = "modal" | "beam" | "structure" | "tf"
    kind = "beam"
    length = 1.0
    EI = 1.0
    rho = 1.0
    modes = 3               # flexible modes (a rigid-body mode is added by the beam)
    x = 0.0                 # sensor position (monte-carlo)
    sensor = "displacement" # or "velocity" ("slope" for a structure)
    damping = 0.01          # one ζ or one per flexible mode

    [controller]            # C(s) = gain · num(s)/den(s), descending coefficients
    num = [1.0, 2.0]
    den = [1.0, 20.0]
    gain = 20.0

    [perturbation]          # monte-carlo: at least one
    frequency_pct = 20.0
    damping = [0.0, 0.02]

    [grid]                  # grid: lists, or {start, stop, num[, spacing = "log"]}
    x = {start = 0.0, stop = 1.0, num = 11}
    frequency_scale = {start = 0.5, stop = 2.0, num = 16, spacing = "log"}

A ``modal`` plant has ``frequencies`` (rad/s, 0 for a rigid-body mode) and
``residues`` K_i; a ``structure`` plant ``preset`` (a name of
:data:`flexsym.structure.PRESETS`) or a ``[plant.structure]`` table (the structure
TOML schema), ``actuator`` (``torque``, ``base-force``, ``force``; ``actuator_x``
for a force, default the tip); a ``tf`` plant ``num`` and ``den``.  Unknown keys are
refused with a message naming them.

References
----------
.. [Thesis] ``shared/seeds/000_42def49a44f32580.txt``.
.. [Wilson] E. B. Wilson, "Probable inference, the law of succession, and statistical
   inference", *J. Amer. Statist. Assoc.* 22 (1927) 209–212.
.. [Newcombe] R. G. Newcombe, "Two-sided confidence intervals for the single proportion:
   comparison of seven methods", *Statistics in Medicine* 17 (1998) 857–872.
"""
from __future__ import annotations

import json
import math
import os
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from statistics import NormalDist
from typing import Any

import numpy as np

from . import __version__, _validate
from .errors import CertificationError
from .robust import routh_count

__all__ = [
    "STUDY_KINDS",
    "PLANT_KINDS",
    "StudySpec",
    "load_spec",
    "StudyResult",
    "run_study",
    "wilson_interval",
]

STUDY_KINDS = ("monte-carlo", "grid", "minimax")
"""The kinds of study (the spec's ``study`` key)."""

PLANT_KINDS = ("modal", "beam", "structure", "tf")
"""The kinds of plant (``[plant] kind``)."""

_MAX_SAMPLES = 10_000_000
_MAX_MODES = 60

_TOP = {"study", "seed", "samples", "chunk", "confidence", "plant", "controller",
        "perturbation", "grid", "weights", "starts"}
_PLANT = {
    "modal": {"kind", "frequencies", "residues", "damping", "sensor"},
    "beam": {"kind", "length", "EI", "rho", "unit", "modes", "x", "sensor", "damping"},
    "structure": {"kind", "preset", "structure", "modes", "x", "sensor", "damping",
                  "actuator", "actuator_x"},
    "tf": {"kind", "num", "den"},
}
_CONTROLLER = {"num", "den", "gain"}
_PERTURBATION = {"frequency_pct", "scale_pct", "damping", "gain_pct"}
_GRID = {"x", "frequency_scale"}
_RANGE = {"start", "stop", "num", "spacing"}
_WEIGHTS = {"double-integrator": {"kind", "tau1", "tau2"},
            "flexible": {"kind", "tau1", "tau2", "reading"},
            "explicit": {"kind", "alpha1", "beta1", "alpha2", "beta2"}}
_STARTS = {"low", "high", "max_nfev"}


# ---------------------------------------------------------------------------
# the confidence interval
# ---------------------------------------------------------------------------
def wilson_interval(successes: int, n: int, confidence: float = 0.95) -> tuple[float, float]:
    """The Wilson score interval of a binomial proportion (Wilson, 1927).

    With p̂ = k/n and z the (1 + confidence)/2 quantile of the standard normal
    distribution, the interval is

        (p̂ + z²/2n ± z √(p̂(1 − p̂)/n + z²/4n²)) / (1 + z²/n),

    the set of p whose score test does not reject p at level 1 − confidence.  Unlike the
    Wald interval p̂ ± z√(p̂(1−p̂)/n) it stays inside [0, 1] and has sensible width at
    k = 0 and k = n (where a Monte Carlo stability study often is).

    Parameters
    ----------
    successes : int
        k, 0 ≤ k ≤ n.
    n : int
        Number of trials, ≥ 1.
    confidence : float
        In (0, 1).

    Returns
    -------
    (float, float)
        Lower and upper end.

    Examples
    --------
    Newcombe's example (a) (Statistics in Medicine 17, 1998, Table II, method 3): 81 of
    263, 95 %:

    >>> lo, hi = wilson_interval(81, 263)
    >>> round(lo, 4), round(hi, 4)
    (0.2553, 0.3662)

    Verifying the definition: at each end the score statistic equals z:

    >>> z = 1.959963984540054
    >>> [round(abs(81 / 263 - p) / math.sqrt(p * (1 - p) / 263), 9) for p in (lo, hi)]
    [1.959963985, 1.959963985]
    """
    n = _validate.integer(n, "n", minimum=1)
    k = _validate.integer(successes, "successes", minimum=0, maximum=n)
    c = _validate.real(confidence, "confidence")
    if not 0 < c < 1:
        raise ValueError(f"confidence must lie in (0, 1), got {confidence!r}")
    z = NormalDist().inv_cdf((1 + c) / 2)
    p = k / n
    z2 = z * z
    centre = (p + z2 / (2 * n)) / (1 + z2 / n)
    half = z * math.sqrt(p * (1 - p) / n + z2 / (4 * n * n)) / (1 + z2 / n)
    lo = 0.0 if k == 0 else max(0.0, centre - half)  # the ends are exactly 0 and 1 there
    hi = 1.0 if k == n else min(1.0, centre + half)
    return lo, hi


# ---------------------------------------------------------------------------
# the spec
# ---------------------------------------------------------------------------
def _keys(doc: Any, allowed: set, where: str) -> None:
    if not isinstance(doc, Mapping):
        raise ValueError(f"study spec: [{where}] must be a table")
    for k in doc:
        if k not in allowed:
            name = f"{where}.{k}" if where else k
            raise ValueError(f"study spec: unknown key {name!r} (allowed in "
                             f"{'[' + where + ']' if where else 'the top level'}: "
                             f"{', '.join(sorted(allowed))})")


def _floats(value: Any, name: str, *, min_len: int = 1) -> tuple[float, ...]:
    if isinstance(value, (str, bytes)) or not isinstance(value, Sequence):
        raise ValueError(f"study spec: {name} must be a list of numbers, got {value!r}")
    out = tuple(_validate.real(v, name) for v in value)
    if len(out) < min_len:
        raise ValueError(f"study spec: {name} needs at least {min_len} value(s)")
    return out


def _pct(value: Any, name: str) -> float:
    v = _validate.real(value, name)
    if not 0 <= v < 100:
        raise ValueError(f"study spec: {name} must lie in [0, 100), got {value!r}")
    return v


def _axis(value: Any, name: str) -> tuple[float, ...]:
    if isinstance(value, Mapping):
        _keys(value, _RANGE, name)
        for k in ("start", "stop", "num"):
            if k not in value:
                raise ValueError(f"study spec: {name}.{k} is missing")
        a = _validate.real(value["start"], f"{name}.start")
        b = _validate.real(value["stop"], f"{name}.stop")
        num = _validate.integer(value["num"], f"{name}.num", minimum=1, maximum=100_000)
        spacing = value.get("spacing", "linear")
        if spacing == "log":
            if a <= 0 or b <= 0:
                raise ValueError(f"study spec: {name} with spacing = 'log' needs start, stop > 0")
            vals = np.geomspace(a, b, num)
        elif spacing == "linear":
            vals = np.linspace(a, b, num)
        else:
            raise ValueError(f"study spec: {name}.spacing must be 'linear' or 'log', "
                             f"got {spacing!r}")
        return tuple(float(v) for v in vals)
    return _floats(value, name)


def _poly(value: Any, name: str) -> tuple[float, ...]:
    c = _floats(value, name)
    if c[0] == 0:
        raise ValueError(f"study spec: {name}: the leading coefficient must be nonzero")
    return c


@dataclass(frozen=True)
class StudySpec:
    """A parameter study, as read from its TOML spec (see the module docstring).

    Build one with :meth:`from_toml`, :meth:`from_dict` or :func:`load_spec`; every
    field is validated there (unknown keys and bad values raise ``ValueError`` naming
    them).

    Attributes
    ----------
    study : str
        One of :data:`STUDY_KINDS`.
    seed : int
        The root of every chunk's random numbers.
    samples : int
        Monte Carlo samples (the number of cells for a grid).
    chunk : int
        Samples (cells) per task.
    confidence : float
        Of the Wilson interval.
    plant, controller, perturbation, grid : dict
        The validated tables (plain values).
    minimax : dict
        ``weights`` and ``starts`` of a minimax convergence study.
    text : str
        The spec's TOML text (written into the result's metadata).

    Examples
    --------
    >>> spec = StudySpec.from_toml('''
    ... study = "monte-carlo"
    ... seed = 1
    ... samples = 10
    ... [plant]
    ... kind = "modal"
    ... frequencies = [0.0, 2.0]
    ... residues = [1.0, 1.0]
    ... [controller]
    ... num = [1.0, 1.0]
    ... den = [1.0, 10.0]
    ... [perturbation]
    ... frequency_pct = 10
    ... ''')
    >>> spec.samples, spec.n_chunks, spec.plant["kind"]
    (10, 1, 'modal')
    >>> StudySpec.from_toml('study = "grid"\\nsead = 1')
    Traceback (most recent call last):
    ...
    ValueError: study spec: unknown key 'sead' (allowed in the top level: ...)
    """

    study: str
    seed: int
    samples: int
    chunk: int
    confidence: float
    plant: Mapping[str, Any]
    controller: Mapping[str, Any]
    perturbation: Mapping[str, Any] = field(default_factory=dict)
    grid: Mapping[str, Any] = field(default_factory=dict)
    minimax: Mapping[str, Any] = field(default_factory=dict)
    text: str = ""

    @property
    def n_chunks(self) -> int:
        """Number of tasks: ⌈samples / chunk⌉."""
        return -(-self.samples // self.chunk)

    @classmethod
    def from_toml(cls, text: str) -> "StudySpec":
        """Parse a spec's TOML text.

        Parameters
        ----------
        text : str

        Returns
        -------
        StudySpec
        """
        try:
            import tomllib
        except ModuleNotFoundError:  # pragma: no cover - Python 3.10
            import tomli as tomllib
        if not isinstance(text, str):
            raise ValueError(f"study spec: TOML text expected, got {type(text).__name__}")
        try:
            doc = tomllib.loads(text)
        except tomllib.TOMLDecodeError as exc:
            raise ValueError(f"study spec: not valid TOML ({exc})") from exc
        return cls.from_dict(doc, text=text)

    @classmethod
    def from_dict(cls, doc: Mapping[str, Any], text: str | None = None) -> "StudySpec":
        """Validate a spec given as a dict (the TOML schema).

        Parameters
        ----------
        doc : mapping
        text : str, optional
            The source text (default: the dict as sorted JSON).

        Returns
        -------
        StudySpec
        """
        _keys(doc, _TOP, "")
        for k in ("study", "seed", "plant"):
            if k not in doc:
                raise ValueError(f"study spec: {k!r} is missing")
        study = doc["study"]
        if study not in STUDY_KINDS:
            raise ValueError(f"study spec: study must be one of {', '.join(STUDY_KINDS)}, "
                             f"got {study!r}")
        if study == "minimax":
            return cls._minimax(doc, text)
        if "controller" not in doc:
            raise ValueError("study spec: 'controller' is missing")
        for k in ("weights", "starts"):
            if k in doc:
                raise ValueError(f"study spec: [{k}] is only used by study = 'minimax'")
        seed = _validate.integer(doc["seed"], "seed", minimum=0)
        confidence = _validate.real(doc.get("confidence", 0.95), "confidence")
        if not 0 < confidence < 1:
            raise ValueError(f"study spec: confidence must lie in (0, 1), got {confidence!r}")
        plant = _plant_table(doc["plant"])
        controller = _controller_table(doc["controller"])
        perturbation: dict = {}
        grid: dict = {}
        if study == "monte-carlo":
            if "grid" in doc:
                raise ValueError("study spec: [grid] is only used by study = 'grid'")
            if "samples" not in doc:
                raise ValueError("study spec: 'samples' is missing (study = 'monte-carlo')")
            samples = _validate.integer(doc["samples"], "samples", minimum=1,
                                        maximum=_MAX_SAMPLES)
            perturbation = _perturbation_table(doc.get("perturbation", {}), plant)
        else:
            if "perturbation" in doc or "samples" in doc:
                raise ValueError("study spec: study = 'grid' takes [grid], not "
                                 "[perturbation] or samples")
            if plant["kind"] not in ("beam", "structure"):
                raise ValueError("study spec: a grid over the sensor position needs a plant of "
                                 f"kind 'beam' or 'structure', got {plant['kind']!r}")
            if "x" in plant:
                raise ValueError("study spec: plant.x is not used by a grid (give grid.x)")
            if "grid" not in doc:
                raise ValueError("study spec: [grid] is missing (study = 'grid')")
            g = doc["grid"]
            _keys(g, _GRID, "grid")
            for k in _GRID:
                if k not in g:
                    raise ValueError(f"study spec: grid.{k} is missing")
            grid = {"x": _axis(g["x"], "grid.x"),
                    "frequency_scale": _axis(g["frequency_scale"], "grid.frequency_scale")}
            if min(grid["frequency_scale"]) <= 0:
                raise ValueError("study spec: grid.frequency_scale values must be > 0")
            samples = len(grid["x"]) * len(grid["frequency_scale"])
            if samples > _MAX_SAMPLES:
                raise ValueError(f"study spec: the grid has {samples} cells (at most "
                                 f"{_MAX_SAMPLES})")
        chunk = _validate.integer(doc.get("chunk", 500), "chunk", minimum=1,
                                  maximum=_MAX_SAMPLES)
        if text is None:
            text = json.dumps(doc, sort_keys=True, default=str)
        return cls(study, seed, samples, chunk, confidence, plant, controller, perturbation,
                   grid, text=text)

    @classmethod
    def _minimax(cls, doc: Mapping[str, Any], text: str | None) -> "StudySpec":
        for k in ("controller", "perturbation", "grid"):
            if k in doc:
                raise ValueError(f"study spec: study = 'minimax' designs the controller; "
                                 f"[{k}] is not used")
        seed = _validate.integer(doc["seed"], "seed", minimum=0)
        confidence = _validate.real(doc.get("confidence", 0.95), "confidence")
        if not 0 < confidence < 1:
            raise ValueError(f"study spec: confidence must lie in (0, 1), got {confidence!r}")
        plant = _plant_table(doc["plant"])
        if plant["kind"] != "tf":
            raise ValueError("study spec: a minimax study needs a plant of kind 'tf' (num, den)")
        if "samples" not in doc:
            raise ValueError("study spec: 'samples' (the number of starts) is missing")
        samples = _validate.integer(doc["samples"], "samples", minimum=1, maximum=_MAX_SAMPLES)
        chunk = _validate.integer(doc.get("chunk", 25), "chunk", minimum=1,
                                  maximum=_MAX_SAMPLES)
        weights, starts = _minimax_tables(doc)
        if text is None:
            text = json.dumps(doc, sort_keys=True, default=str)
        return cls("minimax", seed, samples, chunk, confidence, plant, {},
                   minimax={"weights": weights, "starts": starts}, text=text)


def _minimax_tables(doc: Mapping[str, Any]) -> tuple[dict, dict]:
    """The validated [weights] and [starts] of a minimax convergence study."""
    w = doc.get("weights")
    if not isinstance(w, Mapping):
        raise ValueError("study spec: [weights] is missing (study = 'minimax')")
    kind = w.get("kind")
    if kind not in _WEIGHTS:
        raise ValueError(f"study spec: weights.kind must be one of {', '.join(_WEIGHTS)}, "
                         f"got {kind!r}")
    _keys(w, _WEIGHTS[kind], "weights")
    weights: dict = {"kind": kind}
    for k in sorted(_WEIGHTS[kind] - {"kind", "reading"}):
        if k not in w:
            raise ValueError(f"study spec: weights.{k} is missing")
        weights[k] = _validate.positive(w[k], f"weights.{k}") if k.startswith("tau") else \
            _poly(w[k], f"weights.{k}")
    if kind == "flexible":
        reading = w.get("reading", "power")
        if reading not in ("power", "printed"):
            raise ValueError(f"study spec: weights.reading must be 'power' or 'printed', "
                             f"got {reading!r}")
        weights["reading"] = reading
    st = doc.get("starts", {})
    _keys(st, _STARTS, "starts")
    lo = _validate.real(st.get("low", -10.0), "starts.low")
    hi = _validate.real(st.get("high", 10.0), "starts.high")
    if not lo < hi or hi <= 0:
        raise ValueError(f"study spec: starts needs low < high and high > 0, got {lo}, {hi}")
    nfev = _validate.integer(st.get("max_nfev", 400), "starts.max_nfev", minimum=1,
                             maximum=100_000)
    return weights, {"low": lo, "high": hi, "max_nfev": nfev}


def load_spec(path: str | Path) -> StudySpec:
    """Read a study spec from a TOML file.

    Parameters
    ----------
    path : str or Path

    Returns
    -------
    StudySpec

    Examples
    --------
    A grid spec written to a file and read back; the grid axes are expanded:

    >>> import tempfile
    >>> text = '''
    ... study = "grid"
    ... seed = 0
    ... [plant]
    ... kind = "beam"
    ... length = 1.0
    ... EI = 1.0
    ... rho = 1.0
    ... modes = 2
    ... [controller]
    ... num = [1.0, 2.0]
    ... den = [1.0, 20.0]
    ... [grid]
    ... x = {start = 0.0, stop = 1.0, num = 3}
    ... frequency_scale = {start = 0.5, stop = 2.0, num = 3, spacing = "log"}
    ... '''
    >>> with tempfile.TemporaryDirectory() as d:
    ...     path = Path(d) / "grid.toml"
    ...     _ = path.write_text(text)
    ...     spec = load_spec(path)
    >>> spec.grid["x"], spec.grid["frequency_scale"], spec.samples
    ((0.0, 0.5, 1.0), (0.5, 1.0, 2.0), 9)
    >>> spec.text == text
    True
    """
    p = Path(path)
    if not p.is_file():
        raise ValueError(f"study spec {path}: file not found")
    return StudySpec.from_toml(p.read_text(encoding="utf-8"))


def _plant_table(t: Any) -> dict:
    if not isinstance(t, Mapping):
        raise ValueError("study spec: [plant] must be a table")
    kind = t.get("kind")
    if kind not in PLANT_KINDS:
        raise ValueError(f"study spec: plant.kind must be one of {', '.join(PLANT_KINDS)}, "
                         f"got {kind!r}")
    _keys(t, _PLANT[kind], "plant")
    out: dict = {"kind": kind}
    if kind == "tf":
        for k in ("num", "den"):
            if k not in t:
                raise ValueError(f"study spec: plant.{k} is missing")
        out["num"], out["den"] = _poly(t["num"], "plant.num"), _poly(t["den"], "plant.den")
        if len(out["num"]) > len(out["den"]):
            raise ValueError("study spec: the plant num/den is improper")
        return out
    if kind == "modal":
        for k in ("frequencies", "residues"):
            if k not in t:
                raise ValueError(f"study spec: plant.{k} is missing")
        w = _floats(t["frequencies"], "plant.frequencies")
        K = _floats(t["residues"], "plant.residues")
        if len(w) != len(K):
            raise ValueError(f"study spec: plant.frequencies has {len(w)} values, "
                             f"plant.residues {len(K)}")
        if min(w) < 0:
            raise ValueError("study spec: plant.frequencies must be >= 0")
        if len(w) > _MAX_MODES:
            raise ValueError(f"study spec: at most {_MAX_MODES} modes")
        out["frequencies"], out["residues"] = w, K
    elif kind == "beam":
        for k in ("length", "EI", "rho", "modes"):
            if k not in t:
                raise ValueError(f"study spec: plant.{k} is missing")
        for k in ("length", "EI", "rho"):
            out[k] = _validate.positive(t[k], f"plant.{k}")
        out["unit"] = str(t.get("unit", "m"))
    else:
        if ("preset" in t) == ("structure" in t):
            raise ValueError("study spec: a structure plant needs exactly one of plant.preset "
                             "and [plant.structure]")
        if "preset" in t:
            from .structure import PRESETS

            if t["preset"] not in PRESETS:
                raise ValueError(f"study spec: plant.preset must be one of "
                                 f"{', '.join(PRESETS)}, got {t['preset']!r}")
            out["preset"] = t["preset"]
        else:
            from .structure import Structure

            try:
                Structure.from_dict(t["structure"])
            except ValueError as exc:
                raise ValueError(f"study spec: [plant.structure]: {exc}") from exc
            out["structure"] = t["structure"]
        act = t.get("actuator")
        if act is not None and act not in ("torque", "base-force", "force"):
            raise ValueError(f"study spec: plant.actuator must be 'torque', 'base-force' or "
                             f"'force', got {act!r}")
        out["actuator"] = act
        if "actuator_x" in t:
            if act != "force":
                raise ValueError("study spec: plant.actuator_x is only used with "
                                 "actuator = 'force'")
            out["actuator_x"] = _validate.real(t["actuator_x"], "plant.actuator_x")
    if kind in ("beam", "structure"):
        if "modes" not in t:
            raise ValueError("study spec: plant.modes is missing")
        out["modes"] = _validate.integer(t["modes"], "plant.modes", minimum=1,
                                         maximum=_MAX_MODES)
        if "x" in t:
            out["x"] = _validate.real(t["x"], "plant.x")
    sensors = ("displacement", "velocity", "slope") if kind == "structure" else \
        ("displacement", "velocity")
    sensor = t.get("sensor", "displacement")
    if sensor not in sensors:
        raise ValueError(f"study spec: plant.sensor must be one of {', '.join(sensors)}, "
                         f"got {sensor!r}")
    out["sensor"] = sensor
    if "damping" in t:
        z = t["damping"]
        zs = _floats(z, "plant.damping") if isinstance(z, list) else \
            (_validate.real(z, "plant.damping"),)
        if any(not 0 <= v < 1 for v in zs):
            raise ValueError("study spec: plant.damping values must lie in [0, 1)")
        out["damping"] = zs if isinstance(z, list) else zs[0]
    return out


def _controller_table(t: Any) -> dict:
    _keys(t, _CONTROLLER, "controller")
    for k in ("num", "den"):
        if k not in t:
            raise ValueError(f"study spec: controller.{k} is missing")
    num = _floats(t["num"], "controller.num")
    den = _poly(t["den"], "controller.den")
    gain = _validate.real(t.get("gain", 1.0), "controller.gain")
    if gain == 0 or not any(num):
        raise ValueError("study spec: the controller is zero (the loop is open)")
    return {"num": num, "den": den, "gain": gain}


def _perturbation_table(t: Any, plant: dict) -> dict:
    _keys(t, _PERTURBATION, "perturbation")
    if not t:
        raise ValueError("study spec: [perturbation] needs at least one of "
                         f"{', '.join(sorted(_PERTURBATION))}")
    out: dict = {}
    for k in ("frequency_pct", "scale_pct", "gain_pct"):
        if k in t:
            out[k] = _pct(t[k], f"perturbation.{k}")
    if "damping" in t:
        d = _floats(t["damping"], "perturbation.damping")
        if len(d) != 2 or not 0 <= d[0] <= d[1] < 1:
            raise ValueError("study spec: perturbation.damping must be [lo, hi] with "
                             f"0 <= lo <= hi < 1, got {list(d)}")
        out["damping"] = d
    if plant["kind"] == "tf" and ({"frequency_pct", "damping"} & set(out)):
        raise ValueError("study spec: a 'tf' plant has no modes: perturb scale_pct or "
                         "gain_pct")
    if plant["kind"] in ("beam", "structure") and "x" not in plant:
        raise ValueError("study spec: plant.x (the sensor position) is missing")
    return out


# ---------------------------------------------------------------------------
# the prepared problem: plain float64 data shipped to the workers
# ---------------------------------------------------------------------------
@dataclass(frozen=True)
class _Problem:
    study: str
    omega: tuple              # all modes, 0 for rigid-body modes
    zeta: tuple               # nominal ζ per mode (0 for rigid-body modes)
    residues: tuple           # one tuple of K_i per sensor position (one for monte-carlo)
    velocity: bool
    tf: tuple | None          # (num, den) of a tf plant, descending
    cnum: tuple
    cden: tuple
    gain: float
    perturbation: tuple       # sorted (key, value) pairs
    xs: tuple
    fs: tuple
    samples: int
    chunk: int
    seed: int

    @property
    def degree(self) -> int:
        """deg d_P d_C, the degree of every well-posed closed loop's χ."""
        dP = 2 * len(self.omega) if self.tf is None else len(self.tf[1]) - 1
        return dP + len(self.cden) - 1

    @property
    def flexible(self) -> np.ndarray:
        return np.flatnonzero(np.asarray(self.omega) > 0)


def _zetas(plant: dict, n_flex: int, default) -> list[float]:
    z = plant.get("damping", default)
    if callable(z):
        return [float(z(i)) for i in range(1, n_flex + 1)]
    if isinstance(z, tuple):
        if len(z) != n_flex:
            raise ValueError(f"study spec: plant.damping has {len(z)} values but the plant has "
                             f"{n_flex} flexible modes")
        return list(z)
    return [float(z)] * n_flex


def _with_zeta(omega: Sequence[float], zflex: list[float]) -> tuple:
    out, it = [], iter(zflex)
    for w in omega:
        out.append(next(it) if w > 0 else 0.0)
    return tuple(out)


_FIX_W = ("clamped", "pinned", "hub")
_FIX_SLOPE = ("clamped", "sliding", "translating")


def _fixed(structure, x: float, derivative: int) -> bool:
    """φ^(derivative)(x) = 0 for every mode because an end condition fixes it there."""
    fixed = _FIX_W if derivative == 0 else _FIX_SLOPE
    return (x == 0 and structure.base.kind in fixed) or \
        (x == structure.length and structure.tip.kind in fixed)


def _structure_modes(plant: dict, xs: Sequence[float]):
    """(ω, ζ per flexible mode, residues per x) of a structure from its natural modes."""
    from .eigenmodes import natural_modes
    from .structure import Structure, preset

    st = preset(plant["preset"]) if "preset" in plant else \
        Structure.from_dict(plant["structure"])
    act = plant.get("actuator")
    if act is None:
        act = {"hub": "torque", "translating": "base-force"}.get(st.base.kind, "force")
    if act == "torque":
        at, der = 0.0, 1
    elif act == "base-force":
        at, der = 0.0, 0
    else:
        at, der = float(plant.get("actuator_x", st.length)), 0
        _validate.position(at, st.length, "plant.actuator_x")
    if _fixed(st, at, der):
        raise ValueError(f"study spec: a {act} actuator does nothing on this structure (an end "
                         "condition fixes it)")
    modes = natural_modes(st, plant["modes"], digits=20)
    R = modes.rigid_body_modes
    shapes = [modes.rigid_shape(k) for k in range(1, R + 1)] + \
        [modes.shape(i) for i in range(1, plant["modes"] + 1)]
    omega = [0.0] * R + [float(w) for w in modes.omega]
    b = np.array([float(s(at, der)) for s in shapes])
    deriv = 1 if plant["sensor"] == "slope" else 0
    res = []
    for x in xs:
        x = _validate.position(x, st.length, "x")
        c = np.zeros(len(shapes)) if _fixed(st, x, deriv) else \
            np.array([float(s(x, deriv)) for s in shapes])
        res.append(tuple(float(v) for v in b * c / modes.modal_mass))
    return omega, _zetas(plant, plant["modes"], st.zeta_of), res


def _beam_modes(plant: dict, xs: Sequence[float]):
    from .modal import ModalModel
    from .model import Beam, BeamModel

    beam = Beam(plant["length"], plant["EI"], plant["rho"], name="study beam",
                unit=plant["unit"])
    bm = BeamModel(beam, plant["modes"])
    kind = "velocity" if plant["sensor"] == "velocity" else "displacement"
    omega, res = None, []
    for x in xs:
        _validate.position(x, beam.length, "x")
        G = ModalModel.from_beam_model(bm, [(kind, x)])
        omega = [float(w) for w in G.frequencies]
        res.append(tuple(float(v) for v in G.residues()))
    return omega, _zetas(plant, plant["modes"], 0.0), res


@dataclass(frozen=True)
class _MinimaxProblem:
    num: tuple
    den: tuple
    weights: Any              # flexsym.minimax.Weights
    unknowns: int             # θ₂…θ_t, ξ₁…ξ_z, λ
    low: float
    high: float
    max_nfev: int
    samples: int
    chunk: int
    seed: int
    study: str = "minimax"


def _prepare_minimax(spec: StudySpec) -> _MinimaxProblem:
    from .minimax import (Weights, check_assumptions, direct_structure,
                          double_integrator_weights, flexible_weights)

    num, den = spec.plant["num"], spec.plant["den"]
    w = spec.minimax["weights"]
    if w["kind"] == "double-integrator":
        weights = double_integrator_weights(w["tau1"], w["tau2"])
    elif w["kind"] == "flexible":
        weights = flexible_weights(num, den, w["tau1"], w["tau2"], reading=w["reading"])
    else:
        weights = Weights(w["alpha1"], w["beta1"], w["alpha2"], w["beta2"])
    check_assumptions(num, den, weights)
    d = direct_structure(num, den, weights)
    st = spec.minimax["starts"]
    return _MinimaxProblem(num, den, weights, d.t - 1 + d.z + 1, st["low"], st["high"],
                           st["max_nfev"], spec.samples, spec.chunk, spec.seed)


def _prepare(spec: StudySpec):
    if spec.study == "minimax":
        return _prepare_minimax(spec)
    plant = spec.plant
    xs = spec.grid.get("x", ()) if spec.study == "grid" else (plant.get("x", 0.0),)
    tf = None
    if plant["kind"] == "tf":
        omega, zflex, res = (), [], ((),)
        tf = (plant["num"], plant["den"])
    elif plant["kind"] == "modal":
        omega = plant["frequencies"]
        zflex = _zetas(plant, sum(1 for w in omega if w > 0), 0.0)
        res = (plant["residues"],)
        if len({w for w in omega if w > 0}) != sum(1 for w in omega if w > 0):
            raise ValueError("study spec: plant.frequencies: the positive ones must be distinct")
    elif plant["kind"] == "beam":
        omega, zflex, res = _beam_modes(plant, xs)
    else:
        omega, zflex, res = _structure_modes(plant, xs)
    c = spec.controller
    prob = _Problem(spec.study, tuple(float(w) for w in omega), _with_zeta(omega, zflex),
                    tuple(tuple(r) for r in res), plant.get("sensor") == "velocity", tf,
                    c["num"], c["den"], c["gain"], tuple(sorted(spec.perturbation.items())),
                    tuple(spec.grid.get("x", ())), tuple(spec.grid.get("frequency_scale", ())),
                    spec.samples, spec.chunk, spec.seed)
    # the nominal loop must be proper (χ of full degree); any other failure raises here
    for r in prob.residues:
        chi = _chi(prob, np.asarray(prob.omega), np.asarray(prob.zeta), r, 1.0)
        if chi.degree() > prob.degree:
            raise ValueError("study spec: the loop P·C is improper (deg n_P n_C > deg d_P d_C)")
        if chi.degree() < prob.degree:
            raise ValueError("study spec: the nominal loop is ill-posed (1 + P·C = 0 at s = ∞)")
    return prob


# ---------------------------------------------------------------------------
# one sample: the exact characteristic polynomial and its certified Routh count
# ---------------------------------------------------------------------------
def _fq(v: float):
    import flint

    n, d = float(v).as_integer_ratio()
    return flint.fmpq(n, d)


def _chi(prob: _Problem, omega: np.ndarray, zeta: np.ndarray, residues, k: float,
         scale: float = 1.0):
    """χ(s) = d_P d_C + k·gain·n_P n_C as an exact ``fmpq_poly`` (ascending).

    Every float64 input is the exact binary rational it denotes.  For a modal plant
    d_P = Π(s² + 2ζ_iω_i s + ω_i²) and n_P = Σ K_i Π_{j≠i}(…) (times s for a velocity
    sensor); for a tf plant P_f(s) = f⁻² P(s/f) with f = ``scale``.
    """
    import flint

    P = flint.fmpq_poly
    nC = P([_fq(v) for v in reversed(prob.cnum)])
    dC = P([_fq(v) for v in reversed(prob.cden)])
    if prob.tf is not None:
        f = _fq(scale)
        num, den = prob.tf
        m = len(den) - 1
        # f^m d(s/f) and f^(m-2) n(s/f): coefficient of s^j times f^(m-j), f^(m-2-j)
        dP = P([_fq(c) * f ** (m - j) for j, c in enumerate(reversed(den))])
        nP = P([_fq(c) * f ** (m - 2 - j) if m - 2 - j >= 0 else _fq(c) / f ** (j + 2 - m)
                for j, c in enumerate(reversed(num))])
    else:
        quads = []
        for w, z in zip(omega, zeta):
            wq = _fq(w)
            quads.append(P([wq * wq, 2 * _fq(z) * wq, 1]))
        pre = [P([1])]
        for q in quads:
            pre.append(pre[-1] * q)
        suf = [P([1])]
        for q in reversed(quads):
            suf.append(suf[-1] * q)
        suf = suf[::-1]
        nP = P([0])
        for i, Ki in enumerate(residues):
            if Ki != 0:
                nP += pre[i] * suf[i + 1] * _fq(Ki)
        if prob.velocity:
            nP = nP * P([0, 1])
        dP = pre[-1]
    return dP * dC + nP * nC * (_fq(k) * _fq(prob.gain))


_BALL_PREC = 128
"""Bits of the ball Routh array tried first (exact rational arithmetic if it cannot decide)."""


def _certify(chi, degree: int) -> tuple[int, int]:
    """(state, rhp): state 1 stable, 0 unstable, −1 undecided; rhp −1 when undecided.

    ``degree`` is deg d_P d_C: a χ of lower degree (a biproper loop with 1 + P·C = 0 at
    s = ∞, ill-posed) is undecided."""
    c = chi.coeffs()  # ascending
    if chi.degree() != degree:
        return -1, -1
    if c[0] == 0:
        return 0, -1  # an exact root at s = 0: not asymptotically stable
    desc = list(reversed(c))
    try:  # balls enclosing the exact coefficients decide almost always, and fast
        import flint

        with flint.ctx.workprec(_BALL_PREC):
            balls = [flint.arb(v) for v in desc]
        r = routh_count(balls, prec=_BALL_PREC)
    except CertificationError:
        try:  # the exact rational array: an exact zero in the first column is undecided
            r = routh_count(desc)
        except CertificationError:
            return -1, -1
    return (1 if r == 0 else 0), r


# ---------------------------------------------------------------------------
# one task: a chunk of samples
# ---------------------------------------------------------------------------
def _run_chunk(prob, index: int) -> dict:
    """The rows of chunk ``index`` as a dict of numpy columns (deterministic in its index)."""
    lo = index * prob.chunk
    count = min(prob.chunk, prob.samples - lo)
    # SeedSequence(seed).spawn(n)[index], built directly (its spawn_key is (index,))
    child = np.random.SeedSequence(prob.seed, spawn_key=(index,))
    rng = np.random.default_rng(child)
    if prob.study == "grid":
        return _grid_chunk(prob, lo, count)
    if prob.study == "minimax":
        return _minimax_chunk(prob, rng, lo, count)
    return _mc_chunk(prob, rng, lo, count)


def _minimax_chunk(prob: _MinimaxProblem, rng, lo: int, count: int) -> dict:
    """Random starts of :func:`flexsym.minimax.minimax_direct`; each result's closed loop
    Φσ + Ψρ certified by Routh (its float64 coefficients taken exactly)."""
    import flint

    from .errors import FlexsymError
    from .minimax import minimax_direct

    k = prob.unknowns
    x0 = np.empty((count, k))
    x0[:, :-1] = rng.uniform(prob.low, prob.high, size=(count, k - 1))
    x0[:, -1] = rng.uniform(0.0, prob.high, size=count)  # λ > 0
    cols: dict[str, np.ndarray] = {"sample": np.arange(lo, lo + count, dtype=np.int64)}
    cols.update({f"x0_{j + 1}": x0[:, j] for j in range(k)})
    solved = np.zeros(count, dtype=bool)
    converged = np.zeros(count, dtype=bool)
    lam = np.full(count, np.nan)
    dev = np.full(count, np.nan)
    state = np.full(count, -1, dtype=np.int8)
    rhp = np.full(count, -1, dtype=np.int16)
    for r in range(count):
        try:
            res = minimax_direct(prob.num, prob.den, prob.weights, x0[r],
                                 max_nfev=prob.max_nfev, check=False)
        except (ValueError, ArithmeticError, np.linalg.LinAlgError, FlexsymError):
            continue
        chi = np.asarray(res.chi, dtype=float)
        if not (np.isfinite(chi).all() and np.isfinite(res.lam) and chi[0] != 0):
            continue
        solved[r] = True
        converged[r] = bool(res.converged)
        lam[r], dev[r] = float(res.lam), float(res.max_deviation)
        poly = flint.fmpq_poly([_fq(c) for c in reversed(chi)])
        state[r], rhp[r] = _certify(poly, chi.size - 1)
    cols.update(solved=solved, converged=converged, lam=lam, max_deviation=dev, rhp=rhp,
                state=state, stable=state == 1, success=converged & (state == 1))
    return cols


def _mc_chunk(prob: _Problem, rng, lo: int, count: int) -> dict:
    pert = dict(prob.perturbation)
    omega0 = np.asarray(prob.omega, dtype=float)
    flex = prob.flexible
    nf = flex.size
    cols: dict[str, np.ndarray] = {"sample": np.arange(lo, lo + count, dtype=np.int64)}
    # draws in a fixed order: per-mode frequency, common scale, damping, gain
    ff = np.ones((count, nf))
    if "frequency_pct" in pert:
        p = pert["frequency_pct"] / 100
        ff = 1 + rng.uniform(-p, p, size=(count, nf))
    scale = np.ones(count)
    if "scale_pct" in pert:
        p = pert["scale_pct"] / 100
        scale = 1 + rng.uniform(-p, p, size=count)
    zeta0 = np.asarray(prob.zeta, dtype=float)
    zz = np.tile(zeta0[flex], (count, 1))
    if "damping" in pert:
        a, b = pert["damping"]
        zz = rng.uniform(a, b, size=(count, nf))
    gain = np.ones(count)
    if "gain_pct" in pert:
        p = pert["gain_pct"] / 100
        gain = 1 + rng.uniform(-p, p, size=count)
    if "scale_pct" in pert:
        cols["frequency_scale"] = scale
    if "frequency_pct" in pert:
        cols.update({f"frequency_factor_{j + 1}": ff[:, j] for j in range(nf)})
    if "damping" in pert:
        cols.update({f"zeta_{j + 1}": zz[:, j] for j in range(nf)})
    if "gain_pct" in pert:
        cols["gain_factor"] = gain
    total = ff * scale[:, None]
    cols["mean_frequency_factor"] = total.mean(axis=1) if nf else scale.copy()
    state = np.empty(count, dtype=np.int8)
    rhp = np.empty(count, dtype=np.int16)
    for r in range(count):
        omega = omega0.copy()
        omega[flex] = omega0[flex] * total[r]
        zeta = zeta0.copy()
        zeta[flex] = zz[r]
        chi = _chi(prob, omega, zeta, prob.residues[0], float(gain[r]), float(scale[r]))
        state[r], rhp[r] = _certify(chi, prob.degree)
    cols["rhp"] = rhp
    cols["state"] = state
    cols["stable"] = state == 1
    return cols


def _grid_chunk(prob: _Problem, lo: int, count: int) -> dict:
    nf = len(prob.fs)
    cells = np.arange(lo, lo + count, dtype=np.int64)
    xi, fi = cells // nf, cells % nf
    omega0 = np.asarray(prob.omega, dtype=float)
    zeta = np.asarray(prob.zeta, dtype=float)
    state = np.empty(count, dtype=np.int8)
    rhp = np.empty(count, dtype=np.int16)
    for r in range(count):
        f = prob.fs[fi[r]]
        chi = _chi(prob, omega0 * f, zeta, prob.residues[xi[r]], 1.0)
        state[r], rhp[r] = _certify(chi, prob.degree)
    return {"cell": cells, "x": np.asarray(prob.xs)[xi], "frequency_scale":
            np.asarray(prob.fs)[fi], "rhp": rhp, "state": state, "stable": state == 1}


# ---------------------------------------------------------------------------
# running: serial, a LocalCluster, or an existing scheduler
# ---------------------------------------------------------------------------
@dataclass(frozen=True)
class StudyResult:
    """The outcome of :func:`run_study`: the tidy table and its summary.

    Attributes
    ----------
    spec : StudySpec
    table : pyarrow.Table
        One row per sample (cell); its schema metadata holds ``flexsym.seed``,
        ``flexsym.spec`` (the TOML text) and ``flexsym.version``.  Columns: ``sample``
        (``cell``, ``x``, ``frequency_scale`` for a grid), the drawn perturbations,
        ``rhp`` (the certified number of right-half-plane roots; −1 undecided or a root
        at s = 0), ``state`` (1 stable, 0 unstable, −1 undecided) and ``stable``.
    summary : dict
        Counts (``samples``, ``stable``, ``unstable``, ``undecided``), for a Monte Carlo
        study ``fraction_stable`` (certified stable / samples) with its Wilson interval
        ``ci_low``, ``ci_high`` at ``confidence``, and ``nominal_rhp`` (the nominal loop);
        for a minimax study ``solved``, ``converged``, ``success`` and
        ``fraction_success`` with its Wilson interval.  A minimax table has the starts
        ``x0_*``, ``solved``, ``converged``, ``lam``, ``max_deviation`` (null where the
        solver returned nothing), ``rhp``, ``state``, ``stable`` and ``success``.
    """

    spec: StudySpec
    table: Any
    summary: dict

    def write(self, path: str | Path) -> Path:
        """Write the table: Parquet (``.parquet``, ``.pq``) or CSV (``.csv``).

        A CSV file starts with comment lines (``#``) holding the metadata, the spec's
        lines each prefixed by ``# spec:`` and a space.

        Parameters
        ----------
        path : str or Path

        Returns
        -------
        Path
        """
        p = Path(path)
        ext = p.suffix.lower()
        if ext in (".parquet", ".pq"):
            import pyarrow.parquet as pq

            pq.write_table(self.table, p)
        elif ext == ".csv":
            import io

            import pyarrow.csv as pcsv

            meta = {k.decode(): v.decode() for k, v in self.table.schema.metadata.items()}
            buf = io.BytesIO()
            pcsv.write_csv(self.table.replace_schema_metadata(None), buf)
            head = [f"# flexsym.version: {meta['flexsym.version']}",
                    f"# flexsym.seed: {meta['flexsym.seed']}"]
            head += [f"# spec: {line}" for line in meta["flexsym.spec"].splitlines()]
            p.write_bytes(("\n".join(head) + "\n").encode() + buf.getvalue())
        else:
            raise ValueError(f"{path}: unknown table format {p.suffix!r} (.parquet or .csv)")
        return p


def _client(scheduler, workers: int | None):
    """(client, owned objects to close): an existing Client, an address, or a LocalCluster."""
    from distributed import Client

    if isinstance(scheduler, Client):
        return scheduler, []
    if scheduler is not None:
        if not isinstance(scheduler, str) or not scheduler:
            raise ValueError(f"scheduler must be an address such as tcp://HOST:PORT or a "
                             f"distributed.Client, got {scheduler!r}")
        try:
            client = Client(scheduler, timeout="10s")
        except (OSError, TimeoutError) as exc:
            raise ValueError(f"scheduler {scheduler}: cannot connect ({exc})") from exc
        return client, [client]
    import logging

    from distributed import LocalCluster

    if workers is None:
        workers = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") \
            else (os.cpu_count() or 1)
    cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                           dashboard_address=":0", silence_logs=logging.ERROR)
    client = Client(cluster)
    return client, [client, cluster]


def run_study(spec: StudySpec, *, scheduler=None, workers: int | None = None,
              serial: bool = False,
              progress: Callable[[int, int, Any], None] | None = None) -> StudyResult:
    """Run a study as Dask tasks (one per chunk) and assemble its table.

    Parameters
    ----------
    spec : StudySpec
    scheduler : str, distributed.Client or None
        An existing cluster: its scheduler address (``tcp://HOST:PORT``) or a Client.
        None: a ``distributed.LocalCluster`` on this machine, started and closed here.
    workers : int or None
        Workers of the LocalCluster (default: one per usable core, one thread each).
    serial : bool
        Run the chunks in this process, in order (no Dask); the same table.
    progress : callable or None
        ``progress(done, total, chunk_index)`` after each completed chunk (in completion
        order: ``distributed.as_completed``).

    Returns
    -------
    StudyResult

    Examples
    --------
    A rigid body under PD-like lead control, its two flexible modes uncertain by ±30 %;
    the serial run and a run on an in-process cluster give the same table:

    >>> spec = StudySpec.from_toml('''
    ... study = "monte-carlo"
    ... seed = 7
    ... samples = 40
    ... chunk = 16
    ... [plant]
    ... kind = "modal"
    ... frequencies = [0.0, 3.0, 9.0]
    ... residues = [1.0, 1.5, 2.0]
    ... damping = 0.02
    ... [controller]
    ... num = [1.0, 1.0]
    ... den = [1.0, 8.0]
    ... gain = 4.0
    ... [perturbation]
    ... frequency_pct = 30
    ... ''')
    >>> res = run_study(spec, serial=True)
    >>> res.summary["samples"], res.summary["stable"] + res.summary["unstable"]
    (40, 40)

    Verifying one row against the eigenvalues of the closed loop (float64 cross-check):

    >>> import control
    >>> row = res.table.slice(3, 1).to_pylist()[0]
    >>> w = [0.0, 3.0 * row["frequency_factor_1"], 9.0 * row["frequency_factor_2"]]
    >>> P = sum(control.tf([K], [1, 2 * z * wi, wi ** 2])
    ...         for K, z, wi in zip([1.0, 1.5, 2.0], [0, 0.02, 0.02], w))
    >>> L = control.feedback(P * control.tf([4.0, 4.0], [1.0, 8.0]))
    >>> bool((control.poles(L).real < 0).all()) == row["stable"]
    True
    """
    if not isinstance(spec, StudySpec):
        raise ValueError(f"spec must be a StudySpec, got {type(spec).__name__}")
    if workers is not None:
        workers = _validate.integer(workers, "workers", minimum=1, maximum=1024)
    prob = _prepare(spec)
    n = spec.n_chunks
    chunks: list = [None] * n
    if serial:
        for i in range(n):
            chunks[i] = _run_chunk(prob, i)
            if progress is not None:
                progress(i + 1, n, i)
    else:
        from distributed import as_completed

        client, owned = _client(scheduler, workers)
        try:
            shared = client.scatter(prob, broadcast=True)
            futures = [client.submit(_run_chunk, shared, i, pure=False) for i in range(n)]
            index = {f.key: i for i, f in enumerate(futures)}
            for done, fut in enumerate(as_completed(futures), start=1):
                i = index[fut.key]
                chunks[i] = fut.result()
                if progress is not None:
                    progress(done, n, i)
        finally:
            for obj in owned:
                obj.close()
    return _assemble(spec, prob, chunks)


def _assemble(spec: StudySpec, prob: _Problem, chunks: list) -> StudyResult:
    import pyarrow as pa

    names = list(chunks[0])
    cols = {k: np.concatenate([c[k] for c in chunks]) for k in names}
    meta = {"flexsym.seed": str(spec.seed), "flexsym.spec": spec.text,
            "flexsym.version": __version__, "flexsym.study": spec.study,
            "flexsym.chunk": str(spec.chunk)}
    nullable = {"lam", "max_deviation"}  # null where the solver returned nothing usable
    table = pa.table({k: pa.array(v, from_pandas=k in nullable) for k, v in cols.items()},
                     metadata=meta)
    state = cols["state"]
    summary: dict = {"study": spec.study, "samples": int(state.size),
                     "stable": int((state == 1).sum()), "unstable": int((state == 0).sum()),
                     "undecided": int((state == -1).sum()), "seed": spec.seed}
    if spec.study == "minimax":
        summary.update(solved=int(cols["solved"].sum()), converged=int(cols["converged"].sum()),
                       success=int(cols["success"].sum()))
        lo, hi = wilson_interval(summary["success"], summary["samples"], spec.confidence)
        summary.update(fraction_success=summary["success"] / summary["samples"], ci_low=lo,
                       ci_high=hi, confidence=spec.confidence, ci_method="Wilson score")
        return StudyResult(spec, table, summary)
    nominal = _certify(_chi(prob, np.asarray(prob.omega), np.asarray(prob.zeta),
                            prob.residues[0], 1.0), prob.degree) \
        if spec.study == "monte-carlo" else None
    if nominal is not None:
        summary["nominal_rhp"] = nominal[1]
        summary["nominal_stable"] = nominal[0] == 1
        lo, hi = wilson_interval(summary["stable"], summary["samples"], spec.confidence)
        summary.update(fraction_stable=summary["stable"] / summary["samples"], ci_low=lo,
                       ci_high=hi, confidence=spec.confidence, ci_method="Wilson score")
    return StudyResult(spec, table, summary)
