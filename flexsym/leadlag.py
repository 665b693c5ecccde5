"""Generalized lead-lag compensation, §3.3 of [Thesis]_: (3.38)–(3.41), Definition 3.1,
Lemmas 3.3–3.5, Theorem 3.3 and the design procedure of §3.3.3.

Contents
--------
* :func:`derive_departure_angles` — SymPy derives the departure angle of the
  root-locus branch that leaves a simple open-loop pole of K·b(s)/a(s), from
  the characteristic equation a + σKb = 0 (σ = +1: negative feedback, σ = −1:
  positive feedback) and, equivalently, from the angle condition; then the
  form it takes at a pole ±jP_k of a plant of class (3.38) under a compensator
  (3.41): x^k = −π/2 + π(N_Z − N_P) + Σ(θ_i^k − α_i^k), i.e. ±π/2 + Σ(θ − α)
  of Theorem 3.3.
* :func:`~flexsym.rootlocus.departure_angles`, :func:`~flexsym.rootlocus.k_stability` — numerics of Definition 3.1 (in :mod:`flexsym.rootlocus`):
  per open-loop pole, does its branch enter the open left half plane for
  K ∈ (0, K₀), and K₀.  Multiple poles (the rigid-body double pole at s = 0)
  by the Puiseux expansion s − p = (−g₀K)^{1/2} − g₁K/2 + O(K^{3/2}).
* :func:`classify_plant`, :func:`classify_beam` — membership of class (3.38):
  r and n_1 < … < n_r.
* :class:`GeneralizedLeadLag` (3.41), :func:`theorem33_conditions`,
  :func:`design_leadlag` (§3.3.3 steps 1–4), :func:`choose_gain`,
  :func:`closed_loop_poles`, :func:`frequency_drop_margin`.
* Figures: :func:`flexsym.plots.root_locus_plot` (departure-angle arrows, Figs. 3.20–3.21),
  :func:`flexsym.plots.bode_plot` (Figs. 3.22–3.27), :func:`flexsym.plots.step_plot` (Fig. 3.28).

Conventions
-----------
The open loop is L(s) = K·c·Π(s − z_i)/Π(s − p_j) with K > 0 and a real
``gain`` c ≠ 0; Definition 3.1 takes b, a monic and c = 1.  Angles are in
radians, wrapped to (−π, π].  A compensator factor (s + Z) of (3.39)–(3.41)
has its zero at s = −Z; θ is the phase of a compensator zero seen from the
plant pole, arg(jP_k + Z), and α that of a compensator pole (the notation of
Theorem 3.3).

References
----------
.. [Thesis] ``shared/seeds/000_42def49a44f32580.txt``.
"""
from __future__ import annotations

import functools
import math
from dataclasses import dataclass, field
from typing import Sequence

import numpy as np
import sympy as sp

from .rootlocus import OpenLoop, _wrap, rigid_body_slope

__all__ = [
    "DepartureDerivation",
    "derive_departure_angles",
    "PlantClass",
    "classify_plant",
    "classify_beam",
    "structure_model",
    "class_plant",
    "plant_from_structure",
    "GeneralizedLeadLag",
    "theorem33_conditions",
    "closed_loop_poles",
    "min_damping",
    "choose_gain",
    "DesignResult",
    "design_leadlag",
    "frequency_drop_margin",
]


# --------------------------------------------------------------------------
# symbolic derivation
# --------------------------------------------------------------------------


@dataclass(frozen=True)
class DepartureDerivation:
    """Steps and results of :func:`derive_departure_angles`.

    Attributes
    ----------
    steps : list of (str, sympy object)
        Readable derivation steps (for LaTeX).
    velocity : sympy.Expr
        ds/dK at K = 0, s = p, from implicit differentiation of a + σKb = 0.
    general : sympy.Expr
        Departure angle φ = arg(−σ) + Σ arg(p − z_i) − Σ_{j≠} arg(p − p_j).
    jw_axis : sympy.Expr
        The angle at a pole jP_k of class (3.38) in terms of the counts
        N_Z (plant zero pairs below P_k), N_P (other plant pole pairs below
        P_k) and the compensator phases Σθ − Σα, before reduction mod 2π.
    theorem : dict
        ``"even"``/``"odd"``: the reduced forms for the sets j = 0, 2, …
        (N_Z − N_P = 1) and j = 1, 3, … (N_Z − N_P = 0), negative feedback, in the
        real symbols ``Sigma_theta``, ``Sigma_alpha``.
    checks : dict
        Each step of the derivation proved (zero difference, mod 2π where stated).
    """

    steps: list
    velocity: sp.Expr
    general: sp.Expr
    jw_axis: sp.Expr
    theorem: dict
    checks: dict


@functools.lru_cache(maxsize=None)
def derive_departure_angles() -> DepartureDerivation:
    """Derive the departure angle of a root-locus branch (Definition 3.1, Theorem 3.3 of [Thesis]_).

    1. F(s, K) = (s − p)A(s) + σK b(s), A(p) ≠ 0 (p a simple pole).  Implicit
       differentiation: ds/dK = −F_K/F_s → −σ b(p)/A(p) at (p, 0); the branch
       leaves p along s ≈ p − σK b(p)/A(p), so its angle is
       arg(−σ) + arg b(p) − arg A(p).
    2. The angle condition arg(K b(s)/a(s)) = arg(−1/σ) on the locus, with
       s = p + ε e^{jφ} and a(s) = ε e^{jφ} (A(p) + O(ε)), gives the same φ
       (checked as a zero difference mod 2π).
    3. At s = jP_k of (3.38): each plant zero pair ±jZ_m contributes
       arg(j(P_k − Z_m)) + arg(j(P_k + Z_m)) = π if Z_m < P_k and 0 if
       Z_m > P_k; each other pole pair the same with a minus sign; the
       conjugate pole −jP_k contributes −π/2 and the double pole at 0
       contributes −π.  SymPy evaluates each arg on positive symbols.

    The jω-axis form is checked against step 1 evaluated numerically at the
    poles of random plants with jω-axis poles and zeros and random compensators.

    Returns
    -------
    DepartureDerivation
        The steps, the derived forms and the self-checks.  Cached: the
        derivation runs once.

    Examples
    --------
    Every step is proved, and the derived general form (negative feedback,
    three zeros, poles p, p2, p3, p4) gives the angle of the closed-loop root
    found at K = 1e-30 in mpmath (:func:`flexsym.rootlocus.numerical_departure_angle`):

    >>> import math
    >>> import sympy as sp
    >>> from flexsym.rootlocus import OpenLoop, numerical_departure_angle
    >>> d = derive_departure_angles()
    >>> all(d.checks.values())
    True
    >>> p, z, q = 1j, [-1.0, -2 + 1j, -2 - 1j], [-3.0, -0.5 + 2j, -0.5 - 2j]
    >>> values = dict(zip(sp.symbols("p z1:4 p2:5"), [p, *z, *q]))
    >>> phi = float(d.general.subs(values).evalf())
    >>> check = numerical_departure_angle(OpenLoop(z, [p, *q]), p)
    >>> abs(math.remainder(phi - check, 2 * math.pi)) < 1e-12
    True

    The reduced forms at a pole jP_k, for N_Z − N_P = 1 and 0:

    >>> d.theorem["even"], d.theorem["odd"]
    (-Sigma_alpha + Sigma_theta + pi/2, -Sigma_alpha + Sigma_theta - pi/2)

    The first at the pole 2j of a plant with zeros ±j, poles 0, 0, ±2j (N_Z = 1,
    N_P = 0) under the lead (s + 0.5)/(s + 5): θ = arg(2j + 0.5), α = arg(2j + 5),
    against the closed-loop root at K = 1e-30:

    >>> L = OpenLoop((1j, -1j, -0.5), (0, 0, 2j, -2j, -5))
    >>> th, al = sp.symbols("Sigma_theta Sigma_alpha", real=True)
    >>> x = float(d.theorem["even"].subs({th: math.atan2(2, 0.5), al: math.atan2(2, 5)}))
    >>> abs(math.remainder(x - numerical_departure_angle(L, 2j), 2 * math.pi)) < 1e-12
    True
    """
    s, K, p = sp.symbols("s K p")
    sigma = sp.Symbol("sigma")
    A, b = sp.Function("A"), sp.Function("b")
    F = (s - p) * A(s) + sigma * K * b(s)
    dsdK = -sp.diff(F, K) / sp.diff(F, s)
    velocity = sp.simplify(dsdK.subs(K, 0).subs(s, p))
    checks = {"ds/dK at K=0 equals -sigma b(p)/A(p)":
              sp.simplify(velocity - (-sigma * b(p) / A(p))) == 0}

    # general form with concrete counts (3 zeros, 4 poles) of symbols: the argument of a
    # product is the sum of the arguments modulo 2π; check numerically at random points
    z = sp.symbols("z1:4")
    q = sp.symbols("p2:5")
    bp = sp.Mul(*[p - zi for zi in z])
    Ap = sp.Mul(*[p - qi for qi in q])
    phi_sym = sp.Symbol("phi")
    general = {}
    for sg in (1, -1):
        general[sg] = sp.arg(-sg) + sum(sp.arg(p - zi) for zi in z) - sum(sp.arg(p - qi) for qi in q)
    rng = np.random.default_rng(0)
    ok_general = ok_angle = True
    f_vel = sp.lambdify((p, *z, *q, sigma), velocity.subs({b(p): bp, A(p): Ap}), "mpmath")
    f_gen = {sg: sp.lambdify((p, *z, *q), general[sg], "mpmath") for sg in (1, -1)}
    import mpmath

    for _ in range(40):
        vals = [complex(*rng.normal(size=2)) for _ in range(1 + len(z) + len(q))]
        for sg in (1, -1):
            v = f_vel(*vals, sg)
            d = float(mpmath.arg(v)) - float(f_gen[sg](*vals))
            ok_general &= abs(math.remainder(d, 2 * math.pi)) < 1e-12
            # angle condition: arg b(p) − φ − arg A(p) = arg(−1/σ) for φ = departure angle
            bpv = complex(sp.lambdify((p, *z), bp)(*vals[:1 + len(z)]))
            Apv = complex(sp.lambdify((p, *q), Ap)(vals[0], *vals[1 + len(z):]))
            phi = float(f_gen[sg](*vals))
            res = np.angle(bpv) - phi - np.angle(Apv) - np.angle(-1.0 / sg)
            ok_angle &= abs(math.remainder(res, 2 * math.pi)) < 1e-12
    checks["arg of ds/dK equals arg(-sigma) + sum arg(p - z_i) - sum arg(p - p_j) (mod 2 pi)"] = bool(ok_general)
    checks["angle condition at s = p + eps e^{j phi} gives the same phi (mod 2 pi)"] = bool(ok_angle)

    # jω-axis pole of (3.38): per-pair contributions on positive symbols
    P, Zm, d = sp.symbols("P_k Z_m d", positive=True)
    below_zero_pair = sp.arg(sp.I * d) + sp.arg(sp.I * (2 * Zm + d))   # Z_m = P_k − d
    above_zero_pair = sp.arg(sp.I * (-d)) + sp.arg(sp.I * (2 * P + d))  # Z_m = P_k + d
    conj_pole = sp.arg(2 * sp.I * P)
    origin_double = 2 * sp.arg(sp.I * P)
    checks["zero pair below P_k contributes pi"] = sp.simplify(below_zero_pair - sp.pi) == 0
    checks["zero pair above P_k contributes 0"] = sp.simplify(above_zero_pair) == 0
    checks["conjugate pole -jP_k contributes pi/2"] = sp.simplify(conj_pole - sp.pi / 2) == 0
    checks["double pole at 0 contributes pi"] = sp.simplify(origin_double - sp.pi) == 0
    NZ, NP = sp.symbols("N_Z N_P", integer=True, nonnegative=True)
    theta, alpha = sp.symbols("Sigma_theta Sigma_alpha", real=True)
    jw = sp.pi + NZ * below_zero_pair - conj_pole - NP * below_zero_pair - origin_double + theta - alpha
    jw = sp.simplify(jw)
    even = sp.simplify(jw.subs({NZ: NP + 1}))
    odd = sp.simplify(jw.subs({NZ: NP}))
    checks["N_Z - N_P = 1 and 0: the reduced forms do not depend on N_P"] = not (
        (even.free_symbols | odd.free_symbols) & {NZ, NP})
    checks["x^k at jP_k equals the general form at random jw-axis plants (mod 2 pi)"] = \
        _jw_form_matches_general(sp.lambdify((NZ, NP, theta, alpha), jw), rng)
    steps = [
        ("characteristic equation near a simple pole p", sp.Eq(F, 0)),
        ("implicit differentiation at K = 0", sp.Eq(sp.Symbol("ds/dK"), velocity)),
        ("departure angle, negative feedback (sigma = 1)", sp.Eq(phi_sym, general[1])),
        ("departure angle, positive feedback (sigma = -1)", sp.Eq(phi_sym, general[-1])),
        ("zero pair below P_k (Z_m = P_k - d)", sp.Eq(sp.Symbol("c_below"), below_zero_pair)),
        ("zero pair above P_k (Z_m = P_k + d)", sp.Eq(sp.Symbol("c_above"), above_zero_pair)),
        ("pole jP_k of (3.38)", sp.Eq(sp.Symbol("x^k"), jw)),
    ]
    return DepartureDerivation(steps=steps, velocity=velocity, general=general[1], jw_axis=jw,
                               theorem={"even": even, "odd": odd}, checks=checks)


def _jw_form_matches_general(jw, rng: np.random.Generator, trials: int = 40) -> bool:
    """The jω-axis form ``jw(N_Z, N_P, Σθ, Σα)`` against φ = π + Σarg(p − z) − Σarg(p − p_j).

    Random plants: the double pole at 0, pole pairs ±jP_m and zero pairs ±jZ_m at
    distinct frequencies; random compensator zeros −Z^c and poles −P^c in the open
    LHP (real or conjugate pairs).  Every plant pole jP_k is checked.
    """
    ok = True
    for _ in range(trials):
        nz, npl = int(rng.integers(0, 4)), int(rng.integers(1, 4))
        w = rng.permutation(np.cumsum(rng.uniform(0.2, 2.0, nz + npl)))
        Z, P = w[:nz], w[nz:]
        cz, cp = [], []
        for c in (cz, cp):
            for _ in range(int(rng.integers(1, 3))):
                a, b = rng.uniform(0.1, 5.0), rng.uniform(0.0, 5.0) * int(rng.integers(0, 2))
                c.extend([complex(a, b), complex(a, -b)] if b else [complex(a, 0.0)])
        zeros = [s * 1j * v for v in Z for s in (1, -1)] + [-c for c in cz]
        for k, Pk in enumerate(P):
            p = 1j * Pk
            poles = [0.0, 0.0, -p] + [s * 1j * v for m, v in enumerate(P) if m != k
                                       for s in (1, -1)] + [-c for c in cp]
            phi = math.pi + sum(np.angle(p - z) for z in zeros) - sum(np.angle(p - q) for q in poles)
            x = jw(int((Z < Pk).sum()), int((np.delete(P, k) < Pk).sum()),
                   sum(np.angle(p + c) for c in cz), sum(np.angle(p + c) for c in cp))
            ok &= abs(math.remainder(float(x) - phi, 2 * math.pi)) < 1e-10
    return bool(ok)


# --------------------------------------------------------------------------
# class (3.38)
# --------------------------------------------------------------------------


@dataclass(frozen=True)
class PlantClass:
    """Result of :func:`classify_plant`.

    ``types[k]`` is ``"A"`` when Z_k ∈ (P_{k−1}, P_k) (P_0 = 0; sets j = 0, 2, …)
    and ``"B"`` when Z_k ∈ (P_k, P_{k+1}) (P_{n+1} = ∞; sets j = 1, 3, …);
    ``n`` = (n_1, …, n_r); ``in_class`` with a ``reason`` when not.
    """

    Kg: float
    Z: tuple
    P: tuple
    types: tuple
    r: int
    n: tuple
    in_class: bool
    reason: str
    condition: str = ""
    """The condition of (3.38) that fails (empty when ``in_class``), e.g. ``"K_g > 0"``."""

    def set_of(self, k: int) -> int:
        """The set index j (0-based) of pole P_k (k = 1 … n_r)."""
        for j, nj in enumerate(self.n):
            if k <= nj:
                return j
        raise ValueError(f"k = {k} out of range")

    def tf(self):
        """G(s) of (3.38) as a python-control TransferFunction."""
        import control

        num = np.array([self.Kg])
        den = np.array([1.0, 0.0, 0.0])
        for z in self.Z:
            num = np.polymul(num, [1.0, 0.0, z * z])
        for q in self.P:
            den = np.polymul(den, [1.0, 0.0, q * q])
        return control.tf(num, den)

    def open_loop(self, H: "GeneralizedLeadLag" | None = None) -> OpenLoop:
        """G·H/K_h as an :class:`~flexsym.rootlocus.OpenLoop` (K plays the role of K_h)."""
        z = [s * 1j * Z for Z in self.Z for s in (1, -1)]
        p = [0.0, 0.0] + [s * 1j * q for q in self.P for s in (1, -1)]
        gain = self.Kg
        if H is not None:
            z += list(H.zeros)
            p += list(H.poles)
        return OpenLoop(tuple(z), tuple(p), gain)

    def to_dict(self) -> dict:
        return {"in_class": self.in_class, "reason": self.reason, "r": self.r, "n": list(self.n),
                "types": "".join(self.types), "Kg": self.Kg, "Z": list(self.Z), "P": list(self.P)}


def classify_plant(Z: Sequence[float], P: Sequence[float], Kg: float = 1.0) -> PlantClass:
    """Find r and n_1 < … < n_r of class (3.38) of [Thesis]_ for jω-axis zeros ±jZ_k, poles ±jP_k.

    Parameters
    ----------
    Z, P : sequences of positive floats
        Zero and pole frequencies (plus the double pole at the origin implied).
    Kg : float
        Leading gain; the class needs K_g > 0.

    Returns
    -------
    PlantClass
        ``in_class`` with r, n = (n_1, …, n_r) and the type of each pole, or
        the ``reason`` the plant is outside the class.

    Examples
    --------
    Z_1 < P_1 (type A), then Z_2, Z_3 above their poles (type B): two sets,
    n = (1, 3):

    >>> pc = classify_plant([1.0, 3.5, 4.5], [2.0, 3.0, 4.0])
    >>> pc.in_class, pc.types, pc.r, pc.n
    (True, ('A', 'B', 'B'), 2, (1, 3))

    Verifying against the root locus: without compensation (Σθ − Σα = 0),
    Theorem 3.3 puts the departure from jP_k at +π/2 in the set j = 0 and at
    −π/2 in the set j = 1; the closed-loop roots at K = 1e-30 agree:

    >>> import math
    >>> from flexsym.rootlocus import numerical_departure_angle
    >>> [round(numerical_departure_angle(pc.open_loop(), 1j * P) / (math.pi / 2), 12)
    ...  for P in pc.P]
    [1.0, -1.0, -1.0]

    A plant whose first zero lies above the first pole is not in the class:

    >>> c = classify_plant([3.0], [2.0])
    >>> c.condition, c.reason.endswith("got Z_1 = 3 > P_1 = 2")
    ('0 < n_1', True)

    Each failing condition is named, with the offending values:

    >>> classify_plant([1.0], [2.0], -0.5).reason
    'condition K_g > 0 of (3.38) violated: K_g = -0.5'
    >>> c = classify_plant([1.0, 1.5], [2.0, 3.0])
    >>> c.condition
    'Z_k ∈ (P_{k-1}, P_k) or Z_k ∈ (P_k, P_{k+1})'
    >>> c.reason.split("violated ")[1]
    'at k = 2: Z_2 = 1.5, P_1 = 2, P_2 = 3, P_3 = inf'
    """
    Z = tuple(sorted(float(z) for z in Z))
    P = tuple(sorted(float(q) for q in P))
    bad = cond = None
    if not Kg > 0:
        cond, bad = "K_g > 0", f"K_g = {Kg:g}"
    elif any(not (v > 0 and np.isfinite(v)) for v in Z + P):
        v = next(v for v in Z + P if not (v > 0 and np.isfinite(v)))
        cond, bad = ("zeros ±jZ_k and poles ±jP_k on the jω-axis",
                     f"a frequency {v:g} is not positive and finite")
    elif len(Z) != len(P):
        cond, bad = ("n_r zero pairs and n_r pole pairs (relative degree 2)",
                     f"{len(Z)} zero pairs and {len(P)} pole pairs")
    elif len(set(Z + P)) != len(Z) + len(P):
        v = next(v for v in Z + P if (Z + P).count(v) > 1)
        cond, bad = ("P_i < P_{i+1}, Z_i < Z_{i+1} and no Z_k = P_j",
                     f"the frequency {v:.6g} is repeated (a coincident or cancelled pair)")
    types: list[str] = []
    if bad is None:
        Pext = (0.0,) + P + (math.inf,)
        for k in range(1, len(P) + 1):
            z = Z[k - 1]
            if Pext[k - 1] < z < Pext[k]:
                types.append("A")
            elif Pext[k] < z < Pext[k + 1]:
                types.append("B")
            else:
                cond = "Z_k ∈ (P_{k-1}, P_k) or Z_k ∈ (P_k, P_{k+1})"
                bad = (f"at k = {k}: Z_{k} = {z:.6g}, P_{k-1} = {Pext[k - 1]:.6g}, "
                       f"P_{k} = {Pext[k]:.6g}, P_{k+1} = {Pext[k + 1]:.6g}")
                break
    if bad is None and types and types[0] != "A":
        cond = "0 < n_1"
        bad = f"the first set needs Z_1 < P_1, got Z_1 = {Z[0]:.6g} > P_1 = {P[0]:.6g}"
    if bad is not None:
        return PlantClass(float(Kg), Z, P, tuple(types), 0, (), False,
                          f"condition {cond} of (3.38) violated: {bad}"
                          if not bad.startswith("at k") else
                          f"condition {cond} of (3.38) violated {bad}", cond)
    n = []
    for k in range(1, len(types)):
        if types[k] != types[k - 1]:
            n.append(k)
    n.append(len(types))
    return PlantClass(float(Kg), Z, P, tuple(types), len(n), tuple(n), True,
                      f"class (3.38) with r = {len(n)}, n = {tuple(n)}")


def classify_beam(beam, n: int, x: float) -> PlantClass:
    """Classify the beam's (3.7) at sensor position x with certified zeros and poles.

    Uses :func:`flexsym.zeros.zeros` and :func:`flexsym.zeros.poles`; the order
    of the frequencies is decided on the certified enclosures (an overlap
    raises).  Outside the class when an NMP (real) or complex zero exists, or
    when Σ K_i ≥ 1 (gain K_g = (1 − ΣK_i)/ρL ≤ 0).

    Parameters
    ----------
    beam : flexsym.model.Beam
        The beam.
    n : int
        Number of flexible modes.
    x : float
        Sensor position, in the beam's length unit.

    Returns
    -------
    PlantClass
        The class of (3.7) at x, with K_g, Z and P.

    Examples
    --------
    The 3 ft beam with three modes and the sensor at 0.8 ft:

    >>> from flexsym.model import BeamModel
    >>> from flexsym.thesis import beam_3ft
    >>> from flexsym.zeros import gain_sum
    >>> beam = beam_3ft()
    >>> pc = classify_beam(beam, 3, 0.8)
    >>> pc.types, pc.r, pc.n
    (('A', 'A', 'B'), 2, (2, 3))

    Verifying: the class plant (3.38) has the frequency response of the modal
    model (3.7):

    >>> G = BeamModel(beam, 3).transfer_function(0.8)
    >>> all(abs(complex(pc.tf()(1j * w)) / complex(G(1j * w)) - 1) < 1e-12
    ...     for w in (1.0, 10.0, 100.0))
    True

    At 1 ft, Σ K_i > 1: a zero has passed through ∞ into the right half plane
    (Theorem 3.1 part 3), and the plant is outside the class:

    >>> float(gain_sum(beam, 3, 1.0)) > 1, classify_beam(beam, 3, 1.0).in_class
    (True, False)
    """
    from .zeros import poles as _poles
    from .zeros import zeros as _zeros

    zs, ps = _zeros(beam, n, x), _poles(beam, n)
    kinds = zs.kinds()
    from .model import BeamModel

    num, den = BeamModel(beam, n).polynomials(x, digits=30)
    Kg = float(num[0] / den[0])  # (1 − ΣK_i) / (ρL (1 − ΣΦ_i²)): leading gain of (3.38)
    if kinds["imaginary-axis"] != len(zs.zeros) or len(zs.zeros) != n:
        pc = PlantClass(Kg, (), (), (), 0, (), False,
                        f"zeros not all on the imaginary axis: {kinds} (NMP/complex zeros: "
                        "outside class (3.38))")
        return pc
    zb = sorted((-z.lam.real for z in zs.zeros), key=lambda a: float(a.mid()))
    pb = sorted((-q.lam.real for q in ps.zeros), key=lambda a: float(a.mid()))
    allb = sorted(zb + pb, key=lambda a: float(a.mid()))
    for u, v in zip(allb, allb[1:]):
        if not (u < v):
            raise ValueError(f"certified enclosures overlap at x = {x}: order undecided")
    return classify_plant([math.sqrt(float(b.mid())) for b in zb],
                          [math.sqrt(float(b.mid())) for b in pb], Kg)


# base kinds whose end condition fixes w(0) (resp. w'(0)) for every mode, and tip kinds
# fixing w(L) (resp. w'(L)); a hub's v = θx + w vanishes at 0, a translating base's slope is
# clamped (flexsym.eigenmodes, Kinematics)
_BASE_FIX = {0: ("clamped", "pinned", "hub"), 1: ("clamped", "sliding", "translating")}
_TIP_FIX = {0: ("clamped", "pinned"), 1: ("clamped", "sliding")}


def _fixed(structure, x: float, derivative: int) -> bool:
    """φ^(derivative)(x) = 0 for every mode because an end condition fixes it."""
    if derivative > 1:
        return False
    return (x == 0 and structure.base.kind in _BASE_FIX[derivative]) or \
        (x == structure.length and structure.tip.kind in _TIP_FIX[derivative])


def _actuator_of(structure, actuator) -> tuple[str, float]:
    if actuator is None:
        kind = {"hub": "torque", "translating": "base-force"}.get(structure.base.kind)
        return (kind, 0.0) if kind else ("force", structure.length)
    if isinstance(actuator, str):
        if actuator == "force":
            return "force", structure.length
        if actuator in ("torque", "base-force"):
            return actuator, 0.0
        raise ValueError(f"actuator must be 'torque', 'base-force', 'force' or ('force', x), "
                         f"got {actuator!r}")
    try:
        kind, x = actuator
    except (TypeError, ValueError):
        raise ValueError(f"actuator must be a kind or (kind, x), got {actuator!r}") from None
    if kind != "force":
        raise ValueError(f"only a force takes a position, got {actuator!r}")
    return "force", structure.position(x)


def structure_model(structure, n: int, sensors: Sequence = (("displacement", None),),
                    actuator=None, *, modes=None):
    """The modal model (:class:`flexsym.modal.ModalModel`) of a structure, actuator and sensors.

    The first ``n`` flexible natural modes of :func:`flexsym.eigenmodes.natural_modes`
    (certified frequencies, mass-normalised shapes) and the rigid-body modes: ω_k, modal
    mass Σρ_jℓ_j, damping ζ_k of the structure, b_k = φ_k'(0) (hub torque), φ_k(0) (base
    force) or φ_k(x_a) (point force), c_k = φ_k(x) (displacement, velocity) or φ_k'(x)
    (slope).  A value an end condition fixes (φ(0) at a clamped base, …) is exactly 0.
    For the dissertation's translating beam this is the modal form of (3.7) of [Thesis]_
    with the exact mode shapes.

    Parameters
    ----------
    structure : flexsym.structure.Structure
    n : int
        Number of flexible modes.
    sensors : sequence of (kind, x)
        ``"displacement"``, ``"slope"`` or ``"velocity"`` at x (None: the tip).
    actuator : str or (str, float), optional
        ``"torque"``, ``"base-force"``, ``"force"`` (at the tip) or ``("force", x)``;
        default the base's own drive (hub: torque, translating: base force), else a tip
        force.
    modes : flexsym.eigenmodes.NaturalModes, optional
        Precomputed modes of ``structure`` (at least ``n``).

    Returns
    -------
    flexsym.modal.ModalModel

    Examples
    --------
    The slewing link with the sensor at the hub side: a torque and a slope sensor at 0
    are collocated, every residue K_k = φ_k'(0)²/m ≥ 0 (Lemma 3.1 of [Thesis]_):

    >>> from flexsym.structure import preset
    >>> G = structure_model(preset("slewing-link"), 2, [("slope", 0.0)])
    >>> G.rigid_body_modes, bool((G.residues() >= 0).all())
    (1, True)
    """
    from .eigenmodes import natural_modes
    from .modal import Actuator, ModalModel, Sensor
    from .structure import Structure

    if not isinstance(structure, Structure):
        raise ValueError(f"structure must be a Structure, got {type(structure).__name__}")
    n = int(n)
    if n < 1:
        raise ValueError(f"n must be >= 1 flexible mode, got {n}")
    akind, ax = _actuator_of(structure, actuator)
    if akind == "torque" and structure.base.kind in _BASE_FIX[1]:
        raise ValueError(f"a torque at a {structure.base.kind} base does nothing (w'(0) = 0)")
    if akind == "base-force" and structure.base.kind in _BASE_FIX[0]:
        raise ValueError(f"a base force at a {structure.base.kind} base does nothing (w(0) = 0)")
    if modes is None or modes.count < n or modes.structure != structure:
        modes = natural_modes(structure, n)
    R = modes.rigid_body_modes
    shapes = [modes.rigid_shape(k) for k in range(1, R + 1)] + \
        [modes.shape(i) for i in range(1, n + 1)]
    omega = [0.0] * R + [float(w) for w in modes.omega[:n]]

    def values(x: float, derivative: int) -> list[float]:
        if _fixed(structure, x, derivative):
            return [0.0] * len(shapes)
        return [float(sh(x, derivative)) for sh in shapes]

    a_at, a_der = {"torque": (0.0, 1), "base-force": (0.0, 0)}.get(akind, (ax, 0))
    b = values(a_at, a_der)
    if not any(b):
        raise ValueError(f"the {akind} actuator at x = {a_at:g} excites no mode")
    sens = []
    for k, spec in enumerate(sensors):
        try:
            kind, x = spec
        except (TypeError, ValueError):
            raise ValueError(f"sensors[{k}] must be (kind, x), got {spec!r}") from None
        x = structure.length if x is None else structure.position(x)
        if kind not in ("displacement", "slope", "velocity"):
            raise ValueError(f"sensors[{k}]: kind must be displacement, slope or velocity, "
                             f"got {kind!r}")
        sens.append(Sensor(kind, x, values(x, 1 if kind == "slope" else 0)))
    damping = [0.0] * R + [structure.zeta_of(i) for i in range(1, n + 1)]
    return ModalModel(omega, Actuator(akind, a_at if akind != "force" else ax, b), sens,
                      modal_masses=[modes.modal_mass] * len(shapes), damping=damping,
                      name=structure.name, unit=structure.unit, length=structure.length)


def _outside(why: str, condition: str, Kg: float = math.nan) -> PlantClass:
    return PlantClass(Kg, (), (), (), 0, (), False,
                      f"condition {condition} of (3.38) violated: {why}", condition)


def class_plant(model, sensor: int = 0, *, ignore_damping: bool = False) -> PlantClass:
    """The plant (3.38) of [Thesis]_ of a modal model: K_g, Z_k, P_k and the class, certified.

    The transfer function Σ K_k/(s² + ω_k²) from the actuator to ``sensor`` of a
    :class:`flexsym.modal.ModalModel` (any structure, :func:`structure_model`; or imported
    modal data).  Its zeros are certified (:meth:`flexsym.modal.ModalModel.zeros`) and
    the order of zeros and poles decided on the enclosures.  When the plant is outside
    the class, ``condition`` names the condition of (3.38) that fails and ``reason`` gives
    the offending value: no double pole at the origin (no rigid-body mode), damping (the
    poles of (3.38) lie on the jω-axis), a zero at s = 0 (velocity sensor), a mode the
    sensor or actuator does not see (K_k = 0: a cancelled pole-zero pair), a degree drop
    (ΣK_k = 0: relative degree > 2), zeros off the jω-axis (non-minimum-phase or
    complex), K_g ≤ 0, or the interlacing conditions (:func:`classify_plant`).

    Parameters
    ----------
    model : flexsym.modal.ModalModel
    sensor : int
        Index of the sensor.
    ignore_damping : bool
        Classify the undamped plant of a damped model (the dissertation's beam is undamped).

    Returns
    -------
    PlantClass

    Examples
    --------
    The dissertation's beam as a structure (translating base, free tip), three modes,
    displacement sensor at 0.8 ft: the class of :func:`classify_beam`, found from the
    exact mode shapes:

    >>> from flexsym.structure import End, Segment, Structure
    >>> from flexsym.thesis import beam_3ft
    >>> b = beam_3ft()
    >>> st = Structure([Segment(b.length, b.EI, b.rho)], End("translating"), End("free"))
    >>> pc = class_plant(structure_model(st, 3, [("displacement", 0.8)]))
    >>> pc.in_class, pc.n, pc.n == classify_beam(b, 3, 0.8).n
    (True, (2, 3), True)

    A cantilever has no rigid-body mode, hence no double pole at the origin:

    >>> c = class_plant(structure_model(Structure([Segment(1.0, 1.0, 1.0)], End("clamped"),
    ...                                           End("free")), 2, [("displacement", 1.0)]))
    >>> c.condition
    'double pole s² at the origin (rigid-body mode)'
    """
    from .modal import ModalModel

    if not isinstance(model, ModalModel):
        raise ValueError(f"model must be a flexsym ModalModel, got {type(model).__name__}")
    k = model._sensor_index(sensor)
    flex = model.frequencies > 0
    if model.rigid_body_modes == 0:
        return _outside("the model has no rigid-body mode (ω = 0)",
                        "double pole s² at the origin (rigid-body mode)")
    if not ignore_damping and np.any(model.damping[flex] > 0):
        i = int(np.flatnonzero(flex & (model.damping > 0))[0])
        return _outside(f"damping[{i}] = {model.damping[i]:g} > 0 moves the poles off the axis "
                        "(ignore_damping=True classifies the undamped plant)",
                        "poles ±jP_k on the jω-axis")
    if model.sensors[k].kind == "velocity":
        return _outside("a velocity sensor adds a zero at s = 0 (use a displacement sensor)",
                        "no zero at s = 0")
    K = model.residues(k)
    if float(np.sum(K[~flex])) == 0.0:
        return _outside("the rigid-body residue is 0 (the sensor does not see the rigid body)",
                        "double pole s² at the origin (rigid-body mode)")
    zs = model.zeros(k)
    Kg = float(zs.leading.mid())
    if zs.cancelled:
        return _outside(f"K_k = 0 at ω = {zs.cancelled[0]:.6g} (a node of the actuator or "
                        "sensor): a cancelled pole-zero pair", "no Z_k = P_j", Kg)
    if zs.degree_drop:
        return _outside(f"ΣK_k = 0: the numerator lost {zs.degree_drop} degree(s) in s²",
                        "n_r zero pairs and n_r pole pairs (relative degree 2)", Kg)
    kinds = zs.kinds()
    if kinds.get("imaginary-axis", 0) != len(zs.zeros):
        return _outside(f"zeros off the axis: {kinds}", "zeros ±jZ_k on the jω-axis", Kg)
    if not zs.leading > 0:
        return _outside(f"K_g = ΣK_k = {Kg:.6g} (negate the sensor or use positive feedback)",
                        "K_g > 0", Kg)
    import flint

    zb = sorted((-z.lam.real for z in zs.zeros), key=lambda a: float(a.mid()))
    pb = sorted(flint.arb(float(w)) ** 2 for w in model.frequencies[flex])
    allb = sorted(zb + pb, key=lambda a: float(a.mid()))
    for u, v in zip(allb, allb[1:]):
        if not (u < v):
            raise ValueError(f"certified enclosures of a zero and a pole overlap near "
                             f"{math.sqrt(float(u.mid())):.6g}: their order is undecided")
    return classify_plant([math.sqrt(float(b.mid())) for b in zb],
                          [float(w) for w in sorted(model.frequencies[flex])], Kg)


def plant_from_structure(structure, n: int, x: float | None = None, *,
                         sensor: str = "displacement", actuator=None) -> PlantClass:
    """:func:`class_plant` of :func:`structure_model` with one sensor at x (None: the tip).

    Parameters
    ----------
    structure : flexsym.structure.Structure
    n : int
        Number of flexible modes.
    x : float, optional
        Sensor position (default: the tip).
    sensor : str
        Its kind.
    actuator : str or (str, float), optional
        See :func:`structure_model`.

    Returns
    -------
    PlantClass

    Examples
    --------
    The free-free boom with a force at one end and the sensor beside it: collocated, one
    interlacing set (Lemma 3.1 of [Thesis]_), so a real lead suffices:

    >>> from flexsym.structure import preset
    >>> pc = plant_from_structure(preset("free-free"), 3, 0.0, actuator=("force", 0.0))
    >>> pc.in_class, pc.r
    (True, 1)
    """
    return class_plant(structure_model(structure, n, [(sensor, x)], actuator))


# --------------------------------------------------------------------------
# compensator (3.41) and Theorem 3.3
# --------------------------------------------------------------------------


@dataclass(frozen=True)
class GeneralizedLeadLag:
    """H(s) = K_h (s + Z_1)(Π (s + Z_i)(s + Z_i*)) / ((s + P_1) Π (s + P_i)(s + P_i*)), (3.41).

    ``lead = (Z_1^c, P_1^c)`` real; ``pairs`` a sequence of (Z_i^c, P_i^c) complex
    numbers (their conjugates are added).  The zeros of H are at −Z, −Z*.
    """

    Kh: float
    lead: tuple
    pairs: tuple = ()

    def __post_init__(self) -> None:
        if not np.isfinite(self.Kh) or self.Kh <= 0:
            raise ValueError("K_h must be positive")
        z1, p1 = (float(v) for v in self.lead)
        object.__setattr__(self, "lead", (z1, p1))
        object.__setattr__(self, "pairs", tuple((complex(a), complex(b)) for a, b in self.pairs))

    @property
    def zeros(self) -> tuple:
        out = [-self.lead[0]]
        for Z, _ in self.pairs:
            out += [-Z, -np.conj(Z)]
        return tuple(complex(v) for v in out)

    @property
    def poles(self) -> tuple:
        out = [-self.lead[1]]
        for _, P in self.pairs:
            out += [-P, -np.conj(P)]
        return tuple(complex(v) for v in out)

    def with_gain(self, Kh: float) -> "GeneralizedLeadLag":
        return GeneralizedLeadLag(Kh, self.lead, self.pairs)

    def tf(self):
        """python-control TransferFunction of H (real coefficients)."""
        import control

        num = self.Kh * np.real(np.poly(self.zeros))
        den = np.real(np.poly(self.poles))
        return control.tf(num, den)

    def phase(self, w: float) -> float:
        """Σθ − Σα at s = jw: Σ arg(jw − zero) − Σ arg(jw − pole)."""
        s = 1j * w
        return float(sum(np.angle(s - z) for z in self.zeros) - sum(np.angle(s - p) for p in self.poles))

    def to_dict(self) -> dict:
        return {"Kh": self.Kh, "zeros": [[z.real, z.imag] for z in self.zeros],
                "poles": [[p.real, p.imag] for p in self.poles]}


def theorem33_conditions(pc: PlantClass, H: GeneralizedLeadLag) -> dict:
    """Conditions 1–2 of Theorem 3.3 of [Thesis]_ and the rigid-body condition.

    For each pole P_k: S_k = Σ_i (θ_i^k − α_i^k) = Σ arg(jP_k − zero) −
    Σ arg(jP_k − pole) of H, wrapped to (−π, π]; condition 1 (sets j even):
    0 < S_k < π; condition 2 (j odd): −π < S_k < 0.  The departure angle is
    x^k = ±π/2 + S_k.  The rigid-body double pole needs, besides, g₁ > 0
    (:func:`~flexsym.rootlocus.rigid_body_slope`), which the theorem's list of conditions omits.

    Parameters
    ----------
    pc : PlantClass
        A plant of class (3.38) (``pc.in_class``; otherwise ValueError).
    H : GeneralizedLeadLag
        The compensator (3.41).

    Returns
    -------
    dict
        ``poles``: one dict per P_k (``k``, ``P``, ``set`` (1-based), ``S``,
        ``departure``, ``ok``); ``conditions_hold``; ``rigid_g0``,
        ``rigid_g1``, ``rigid_ok``; ``compensator_poles_lhp``.

    Examples
    --------
    The 3 ft beam at 0.8 ft (sets n = (2, 3)) with a lead and a generalized lag
    pair between P_2 and P_3:

    >>> from flexsym.thesis import beam_3ft
    >>> pc = classify_beam(beam_3ft(), 3, 0.8)
    >>> H = GeneralizedLeadLag(5900.0, (1.1, 17.0), [(41 + 35.5j, 4.1 + 35.5j)])
    >>> c = theorem33_conditions(pc, H)
    >>> [(r["set"], r["ok"]) for r in c["poles"]], c["rigid_ok"]
    ([(1, True), (1, True), (2, True)], True)

    Verifying the departure angles x^k = ±π/2 + S_k against the closed-loop
    roots at K = 1e-30 (mpmath):

    >>> from flexsym.rootlocus import numerical_departure_angle
    >>> loop = pc.open_loop(H)
    >>> [abs(numerical_departure_angle(loop, 1j * r["P"]) - r["departure"]) < 1e-12
    ...  for r in c["poles"]]
    [True, True, True]
    """
    if not pc.in_class:
        raise ValueError(f"plant outside class (3.38): {pc.reason}")
    rows = []
    for k, P in enumerate(pc.P, start=1):
        j = pc.set_of(k)
        S = float(_wrap(H.phase(P)))
        ok = (0 < S < math.pi) if j % 2 == 0 else (-math.pi < S < 0)
        x = float(_wrap((math.pi / 2 if j % 2 == 0 else -math.pi / 2) + S))
        rows.append({"k": k, "P": P, "set": j + 1, "S": S, "departure": x, "ok": bool(ok)})
    g0, g1 = rigid_body_slope(pc.open_loop(H), 0.0)
    return {"poles": rows, "conditions_hold": all(r["ok"] for r in rows),
            "rigid_g0": g0.real, "rigid_g1": g1.real, "rigid_ok": bool(g0.real > 0 and g1.real > 0),
            "compensator_poles_lhp": all(p.real < 0 for p in H.poles)}


# --------------------------------------------------------------------------
# closed loop, gain choice, design procedure §3.3.3
# --------------------------------------------------------------------------


def closed_loop_poles(G, H) -> np.ndarray:
    """Poles of the unity negative-feedback loop of G and H (python-control systems).

    Computed from a state-space realisation (eigenvalues), sorted by ``|Im|``
    then Re.

    Parameters
    ----------
    G : control.TransferFunction or control.StateSpace
        The plant.
    H : GeneralizedLeadLag or python-control system
        The compensator, in series with G.

    Returns
    -------
    numpy.ndarray
        The closed-loop poles (complex).

    Examples
    --------
    A lead on the double integrator: the characteristic polynomial of
    2(s + 1)/(s²(s + 4)) is s³ + 4s² + 2s + 2; each pole is a root of it:

    >>> import control
    >>> import numpy as np
    >>> G = control.tf([1.0], [1.0, 0.0, 0.0])
    >>> H = GeneralizedLeadLag(2.0, (1.0, 4.0))
    >>> p = closed_loop_poles(G, H)
    >>> bool(np.abs(np.polyval([1.0, 4.0, 2.0, 2.0], p)).max() < 1e-12), bool(np.all(p.real < 0))
    (True, True)
    >>> bool(np.allclose(closed_loop_poles(G, H.tf()), p))
    True
    """
    import control

    Hs = H.tf() if isinstance(H, GeneralizedLeadLag) else H
    cl = control.feedback(control.series(Hs, G), 1)
    p = np.asarray(control.ss(cl).poles())
    return p[np.lexsort((p.real, np.abs(p.imag)))]


def min_damping(p: np.ndarray) -> float:
    """min over the poles of ζ = −Re λ/``|λ|`` (a real pole at 0 counts as ζ = 0).

    Parameters
    ----------
    p : array_like of complex
        Closed-loop poles.

    Returns
    -------
    float
        The smallest damping ratio (negative when a pole is in the right half plane).

    Examples
    --------
    For λ = ω_n(−ζ ± j(1 − ζ²)^½) the damping ratio is ζ; a pole at the
    origin counts as undamped:

    >>> import numpy as np
    >>> zeta = 0.1
    >>> lam = 3.0 * (-zeta + 1j * np.sqrt(1 - zeta**2))
    >>> round(min_damping([lam, lam.conjugate(), -2.0]), 15)
    0.1
    >>> min_damping([-1.0, 0.0])
    0.0
    """
    p = np.asarray(p)
    mag = np.abs(p)
    z = np.where(mag > 0, -p.real / np.where(mag > 0, mag, 1), 0.0)
    return float(z.min())


def choose_gain(G, H: GeneralizedLeadLag, K_range: tuple = (1e-2, 1e8), points: int = 121):
    """K_h maximising the minimum damping ratio of the closed loop (§3.3.3 step 4).

    Log grid over ``K_range`` then golden-section refinement on the best
    bracket.  Returns ``(Kh, zeta_min)``.

    Parameters
    ----------
    G : python-control system
        The evaluation plant.
    H : GeneralizedLeadLag
        The compensator; its own K_h is ignored.
    K_range : (float, float)
        Range of K_h searched.
    points : int
        Points of the log grid.

    Returns
    -------
    (float, float)
        The gain K_h and the minimum damping ratio of the closed loop at it.

    Examples
    --------
    >>> from flexsym.thesis import beam_3ft
    >>> pc = classify_beam(beam_3ft(), 3, 0.8)
    >>> H = GeneralizedLeadLag(1.0, (1.1, 17.0), [(41 + 35.5j, 4.1 + 35.5j)])
    >>> Kh, zeta = choose_gain(pc.tf(), H, (1e2, 1e5), points=31)

    Verifying: ζ is the minimum damping of the closed loop at K_h, and a
    local maximum over K_h:

    >>> def z(K):
    ...     return min_damping(closed_loop_poles(pc.tf(), H.with_gain(K)))
    >>> abs(z(Kh) - zeta) < 1e-12, z(0.99 * Kh) < zeta, z(1.01 * Kh) < zeta
    (True, True, True)
    """
    Ks = np.geomspace(*K_range, points)
    zs = np.array([min_damping(closed_loop_poles(G, H.with_gain(K))) for K in Ks])
    i = int(np.argmax(zs))
    lo, hi = math.log(Ks[max(i - 1, 0)]), math.log(Ks[min(i + 1, points - 1)])
    f = lambda u: -min_damping(closed_loop_poles(G, H.with_gain(math.exp(u))))  # noqa: E731
    g = (math.sqrt(5) - 1) / 2
    a, b = lo, hi
    c, d = b - g * (b - a), a + g * (b - a)
    fc, fd = f(c), f(d)
    for _ in range(30):
        if fc < fd:
            b, d, fd = d, c, fc
            c = b - g * (b - a)
            fc = f(c)
        else:
            a, c, fc = c, d, fd
            d = a + g * (b - a)
            fd = f(d)
    u = c if fc < fd else d
    best = -min(fc, fd)
    if best < zs[i]:
        return float(Ks[i]), float(zs[i])
    return float(math.exp(u)), float(best)


@dataclass(frozen=True)
class DesignResult:
    """Outcome of :func:`design_leadlag`."""

    plant: PlantClass
    H: GeneralizedLeadLag
    conditions: dict
    k_stable: bool
    zeta_min: float
    closed_loop: np.ndarray
    stable: bool
    log: tuple = field(default_factory=tuple)


def _margins(pc: PlantClass, H: GeneralizedLeadLag) -> float:
    """Smallest distance of the departure conditions from failing (radians-ish)."""
    c = theorem33_conditions(pc, H)
    m = []
    for r in c["poles"]:
        S = r["S"]
        m.append(min(S, math.pi - S) if (r["set"] - 1) % 2 == 0 else min(-S, math.pi + S))
    g1n = c["rigid_g1"] / max(abs(c["rigid_g0"]), 1e-300)
    m.append(math.atan(g1n * (pc.Z[0] if pc.Z else 1.0)))
    return min(m)


def design_leadlag(pc, evaluation=None, *, objective: str = "min_damping",
                   K_range: tuple = (1e-2, 1e8), restarts: int = 6, seed: int = 0) -> DesignResult:
    """Design procedure of §3.3.3 of [Thesis]_, steps 1–4, automated.

    1. Step 1: a real lead (Z_1^c, P_1^c), P_1^c > Z_1^c > 0.
    2. Steps 2–3: for each further set i = 2 … r a conjugate pair with common imaginary
       part b_i in the gap of the interlacing reversal — (P_{n_{i−1}}, P_{n_{i−1}+1})
       for a generalized lag (i even: Re Z > Re P > 0), (Z_{n_{i−1}}, Z_{n_{i−1}+1})
       for a generalized lead (i odd: Re P > Re Z > 0) — minimum-phase.
       The real parts, in log-uniform boxes (Z_1^c ∈ [10⁻³Z_1, Z_1],
       P_1^c/Z_1^c ∈ [1.5, 10⁴], Re/b ∈ [10⁻³, 3], ratio of real parts
       ∈ [1.1, 100]), maximise the smallest margin of the conditions of
       Theorem 3.3 and of the rigid-body condition (Nelder–Mead, restarts).
    3. Step 4: check k-stability; choose K_h by ``objective`` (``"min_damping"``:
       maximise the minimum damping ratio of ``evaluation``, a python-control
       system, default the class plant itself) and check closed-loop stability.

    Parameters
    ----------
    pc : PlantClass or flexsym.modal.ModalModel
        A plant of class (3.38) (``pc.in_class``), or a modal model of any structure
        (:func:`structure_model`; its first sensor), classified by :func:`class_plant`.
        Outside the class: ValueError naming the violated condition of (3.38).
    evaluation : python-control system, optional
        The plant the gain is chosen on and the closed loop is checked with
        (e.g. a model with more modes); default ``pc.tf()``.
    objective : {"min_damping"}
        Criterion of the gain choice (the only one).
    K_range : (float, float)
        Range of K_h searched by :func:`choose_gain`.
    restarts : int
        Nelder–Mead runs (the first from the centre of the boxes, the
        others from random starts).
    seed : int
        Seed of the random starts.

    Returns
    -------
    DesignResult
        The compensator ``H`` (with K_h), the conditions of
        :func:`theorem33_conditions`, ``k_stable``, ``zeta_min``,
        ``closed_loop`` poles, ``stable`` and the optimiser's log.

    Examples
    --------
    The 3 ft beam, three modes, sensor at 0.8 ft (two sets: a lead and a
    generalized lag):

    >>> import numpy as np
    >>> from flexsym.thesis import beam_3ft
    >>> pc = classify_beam(beam_3ft(), 3, 0.8)
    >>> res = design_leadlag(pc, K_range=(1e1, 1e6), restarts=1)
    >>> res.k_stable, res.stable, len(res.H.pairs)
    (True, True, 1)

    Verifying closed-loop stability independently: the roots of the
    characteristic polynomial den_G·den_H + num_G·num_H are the closed-loop
    poles, all in the open left half plane, with the reported damping:

    >>> G, Ht = pc.tf(), res.H.tf()
    >>> char = np.polyadd(np.polymul(G.den[0][0], Ht.den[0][0]),
    ...                   np.polymul(G.num[0][0], Ht.num[0][0]))
    >>> roots = np.roots(char)
    >>> bool(roots.real.max() < 0), abs(min_damping(roots) - res.zeta_min) < 1e-6
    (True, True)

    and the k-stability verdict: every branch leaves its pole into the open
    left half plane (Definition 3.1, :func:`flexsym.rootlocus.k_stability`):

    >>> from flexsym.rootlocus import k_stability
    >>> all(s.k_stabilizable for s in k_stability(pc.open_loop(res.H), compute_K0=False))
    True

    Any structure: a hub-driven slewing link with the slope sensor at the hub (collocated,
    one set, a real lead); a tip sensor is outside the class, and the error names the
    condition:

    >>> from flexsym.structure import preset
    >>> link = structure_model(preset("slewing-link"), 2, [("slope", 0.0)])
    >>> design_leadlag(link, K_range=(1e-2, 1e3), restarts=1).stable
    True
    >>> design_leadlag(structure_model(preset("slewing-link"), 2, [("displacement", 1.0)]))
    Traceback (most recent call last):
    ...
    ValueError: plant outside class (3.38): condition zeros ±jZ_k on the jω-axis of (3.38) ...
    """
    import scipy.optimize

    from .modal import ModalModel

    if objective != "min_damping":
        raise ValueError(f"unknown objective {objective!r}; only 'min_damping'")
    if isinstance(pc, ModalModel):
        pc = class_plant(pc)
    if not isinstance(pc, PlantClass):
        raise ValueError(f"pc must be a PlantClass or a ModalModel, got {type(pc).__name__}")
    if not pc.in_class:
        raise ValueError(f"plant outside class (3.38): {pc.reason}")
    G = evaluation if evaluation is not None else pc.tf()
    Zx = (0.0,) + pc.Z + (math.inf,)
    Px = (0.0,) + pc.P + (math.inf,)
    bs = []
    for i in range(2, pc.r + 1):
        k = pc.n[i - 2]
        lo, hi = (Px[k], Px[k + 1]) if i % 2 == 0 else (Zx[k], Zx[k + 1])
        hi = hi if np.isfinite(hi) else 4 * lo
        bs.append(math.sqrt(lo * hi))
    w1 = pc.Z[0]

    def box(u, lo, hi):  # log-uniform box: u ∈ ℝ ↦ [lo, hi]
        return math.exp(math.log(lo) + (math.log(hi) - math.log(lo)) / (1 + math.exp(-u)))

    def build(u):
        z1 = box(u[0], 1e-3 * w1, w1)
        p1 = z1 * box(u[1], 1.5, 1e4)
        pairs = []
        for i, b in enumerate(bs, start=2):
            a1 = b * box(u[2 * i - 2], 1e-3, 3.0)
            a2 = a1 * box(u[2 * i - 1], 1.1, 100.0)
            # lag (i even): Re Z > Re P; lead (i odd): Re P > Re Z
            Zc, Pc = ((a2 + 1j * b), (a1 + 1j * b)) if i % 2 == 0 else ((a1 + 1j * b), (a2 + 1j * b))
            pairs.append((Zc, Pc))
        return GeneralizedLeadLag(1.0, (z1, p1), tuple(pairs))

    rng = np.random.default_rng(seed)
    dim = 2 + 2 * len(bs)
    best = None
    log = []
    for t in range(restarts):
        u0 = np.zeros(dim) if t == 0 else rng.normal(0.0, 1.5, dim)
        obj = lambda u: -_margins(pc, build(u))  # noqa: E731
        r = scipy.optimize.minimize(obj, u0, method="Nelder-Mead",
                                    options={"maxiter": 400 * dim, "xatol": 1e-6, "fatol": 1e-9})
        log.append(f"restart {t}: margin {-r.fun:.4g}")
        if best is None or r.fun < best.fun:
            best = r
    H = build(best.x)
    cond = theorem33_conditions(pc, H)
    kst = cond["conditions_hold"] and cond["rigid_ok"] and cond["compensator_poles_lhp"]
    Kh, zeta = choose_gain(G, H, K_range)
    H = H.with_gain(Kh)
    cl = closed_loop_poles(G, H)
    return DesignResult(pc, H, cond, bool(kst), zeta, cl, bool(np.all(cl.real < 0)), tuple(log))


def frequency_drop_margin(beam, n: int, x: float, H: GeneralizedLeadLag, *,
                          lo: float = 0.05, tol: float = 1e-4, scan: int = 96) -> dict:
    """Largest uniform frequency drop of the evaluation model the loop survives.

    Scans f from 1 down to ``lo`` (``scan`` points) for the first f at which
    the closed loop of ``BeamModel(beam.frequency_scaled(f), n)`` at x with H
    is unstable, then bisects between it and the last stable f to ``tol``.
    Returns ``f_unstable``, ``f_stable`` (bracket), the drop 1 − f, and the
    closed-loop poles at the first unstable factor.

    Parameters
    ----------
    beam : flexsym.model.Beam
        The nominal beam (its frequencies are scaled by f,
        :meth:`flexsym.model.Beam.frequency_scaled`).
    n : int
        Number of flexible modes of the evaluation model.
    x : float
        Sensor position.
    H : GeneralizedLeadLag
        The compensator.
    lo : float
        Smallest factor f scanned.
    tol : float
        Width of the final bracket [f_unstable, f_stable].
    scan : int
        Number of scan points on [lo, 1].

    Returns
    -------
    dict
        ``f_stable`` (None when the nominal loop is unstable), ``f_unstable``
        (None when stable down to ``lo``), ``drop`` = 1 − f_stable,
        ``unstable_poles`` (the closed-loop poles with Re ≥ 0 at f_unstable, when
        a drop destabilizes) and a ``reason``.  Stability is assumed monotone
        between scan points.

    Examples
    --------
    >>> import numpy as np
    >>> from flexsym.model import BeamModel
    >>> from flexsym.thesis import beam_3ft
    >>> beam = beam_3ft()
    >>> H = GeneralizedLeadLag(5900.0, (1.1, 17.0), [(41 + 35.5j, 4.1 + 35.5j)])
    >>> m = frequency_drop_margin(beam, 3, 0.8, H, scan=12, tol=1e-2)
    >>> 0.05 < m["drop"] < 0.2, m["f_stable"] - m["f_unstable"] <= 1e-2
    (True, True)

    Verifying both ends of the bracket with the roots of the characteristic
    polynomial den_G·den_H + num_G·num_H of the scaled beam:

    >>> def max_real(f):
    ...     G, Ht = BeamModel(beam.frequency_scaled(f), 3).transfer_function(0.8), H.tf()
    ...     c = np.polyadd(np.polymul(G.den[0][0], Ht.den[0][0]),
    ...                    np.polymul(G.num[0][0], Ht.num[0][0]))
    ...     return float(np.roots(c).real.max())
    >>> max_real(m["f_stable"]) < 0 < max_real(m["f_unstable"])
    True
    """
    from .model import BeamModel

    def stable(f):
        G = BeamModel(beam.frequency_scaled(f), n).transfer_function(x)
        p = closed_loop_poles(G, H)
        return bool(np.all(p.real < 0)), p

    if not stable(1.0)[0]:
        return {"f_stable": None, "f_unstable": 1.0, "drop": 0.0, "reason": "nominal loop unstable"}
    fs = np.linspace(1.0, lo, scan)
    prev = 1.0
    for f in fs[1:]:
        ok, _ = stable(float(f))
        if not ok:
            a, b = float(f), prev
            while b - a > tol:
                m = 0.5 * (a + b)
                if stable(m)[0]:
                    b = m
                else:
                    a = m
            p = stable(a)[1]
            return {"f_stable": b, "f_unstable": a, "drop": 1 - b,
                    "unstable_poles": [complex(v) for v in p[p.real >= 0]],
                    "reason": f"stable for f in [{b:.4f}, 1] on the scan; unstable at f = {a:.4f}"}
        prev = float(f)
    return {"f_stable": lo, "f_unstable": None, "drop": 1 - lo, "reason": f"stable down to f = {lo}"}
