"""Natural modes of any beam structure: derived from Hamilton's principle, certified numerically.

For a :class:`~flexsym.structure.Structure` (uniform segments, an end condition at each
side, point masses and rotary inertias, a translating base of mass M or a hub of
inertia J_h) this module

* **derives** the equations of motion with SymPy (:func:`derive_configuration`): the
  kinetic and potential energies of the segments and of the attachments are varied,
  every derivative acting on a variation is integrated by parts (the machinery of
  :mod:`flexsym.hamilton`), and the boundary terms of the variation give the natural
  boundary conditions — the attachments' dynamic ones included — and the joint
  conditions between segments.  Each is compared with its textbook form as a zero
  difference; orthogonality of the modes in the configuration's mass inner product is
  proved as in §2.1.1 of [Thesis]_ (integration by parts, the boundary bracket vanishes).
* derives the **characteristic equation** of a uniform configuration as the determinant
  of its boundary matrix, simplified (:func:`characteristic_equation`): cos βL cosh βL + 1
  for the clamped–free beam (2.18), the tip-mass and hub equations with their parameters,
  compared with the printed forms of [Blevins]_.
* computes the **natural modes** to any number of digits (:func:`natural_modes`), each
  β_iL enclosed in a python-flint ball by a sign change of the boundary determinant,
  and no mode skipped: the Wittrick–Williams count (:func:`modes_below`) proves how many
  natural frequencies lie below every bracket [WW]_.  Mode shapes are normalised in the mass
  inner product and evaluated in float64 (stable for every mode number), mpmath and arb.

Kinematics
----------
``v(t, x)`` is the absolute transverse deflection.  For the ordinary ends (clamped,
pinned, free, sliding) the field is v itself.  For the two driven bases the motion is
split, as in [Thesis]_ (2.5) for the translating beam and as in the slewing-link
literature (the "clamped" rotating frame) for the hub:

* ``translating``: v = z(t) + w(t, x), w(t, 0) = w_x(t, 0) = 0 — a base of mass M at
  position z, slope clamped, pushed by a force f(t);
* ``hub``: v = θ(t) x + w(t, x), w(t, 0) = w_x(t, 0) = 0 — w is the deflection measured
  in the frame rotating with the hub (inertia J_h, torque τ(t)); θ = v_x(t, 0).

Small rotations are assumed (the linear slewing-link model: no centrifugal stiffening,
no foreshortening).  The natural modes of the hub–beam are those of a pinned end
carrying the rotary inertia J_h, those of the translating base of a sliding end carrying
the point mass M; the derivation proves both.

The frequency parameter
-----------------------
Every structure is measured by κ = β₁L, with β₁⁴ = ρ₁ω²/EI₁ of the first segment (at
x = 0) and L the total length: ω = κ²(EI₁/ρ₁)^{1/2}/L².  For a uniform beam κ is the
usual β_iL.  Segment j has β_jℓ_j = κ (ℓ_j/L)(ρ_jEI₁/(ρ₁EI_j))^{1/4}.  A float parameter
of the structure stands for the decimal number its ``repr`` shows (0.1 means 1/10), so
digits beyond float64 are meaningful.

References
----------
.. [Thesis] The dissertation "Robust Control of Flexible Structures",
   ``shared/seeds/000_42def49a44f32580.txt``.
.. [Blevins] R. D. Blevins, *Formulas for Natural Frequency and Mode Shape*, Van Nostrand
   Reinhold, 1979, Table 8-1.
.. [WW] W. H. Wittrick and F. W. Williams, "A general algorithm for computing natural
   frequencies of elastic structures", Q. J. Mech. Appl. Math. 24 (1971) 263–284.
"""
from __future__ import annotations

import functools
import math
from dataclasses import dataclass, field
from collections.abc import Sequence
from typing import Any

import mpmath
import numpy as np
import sympy as sp
from sympy.core.function import AppliedUndef

from . import _validate
from .model import _arb_from_mp  # mpmath → exact arb, one home
from .errors import CertificationError
from .modes import _two_prod  # Dekker's error-free product, one home
from .hamilton import first_variation, move_derivatives_off, variation_coefficients
from .structure import End, Segment, Structure

__all__ = [
    "ConfigurationSymbols",
    "ModalRow",
    "ConfigurationDerivation",
    "derive_configuration",
    "CharacteristicEquation",
    "characteristic_equation",
    "modes_below",
    "ModeShape",
    "NaturalModes",
    "natural_modes",
]

# ==========================================================================================
# Part 1 — Hamilton's principle for a configuration
# ==========================================================================================

_t, _x = sp.symbols("t x", real=True)
_t0, _t1 = sp.symbols("t_0 t_1", real=True)
_eps = sp.Symbol("epsilon")
_omega = sp.Symbol("omega", positive=True)


def _at(expr: sp.Expr, var: sp.Symbol, value: sp.Expr) -> sp.Expr:
    """``expr`` at ``var = value``, derivatives in ``var`` kept as ``Subs`` (as in hamilton)."""
    held = expr.replace(lambda e: isinstance(e, sp.Derivative) and var in e.variables,
                        lambda e: sp.Subs(e, var, value))
    return held.subs(var, value)


def _lift(expr: sp.Expr, value: sp.Expr, funcs: Sequence[Any]) -> sp.Expr:
    """Inverse of :func:`_at` for one point: ``Subs(e, x, X) -> e``, ``f(t, X) -> f(t, x)``.

    Lets an expression whose every term is evaluated at the same ``X`` be transformed
    (substitutions, ``doit``) as a function of x and evaluated again; ``Subs.doit`` is
    never called (SymPy would turn ``Subs(w_xx, x, L)`` into a derivative in L).
    """
    e = expr.replace(lambda a: isinstance(a, sp.Subs) and a.variables == (_x,)
                     and a.point == (value,), lambda a: a.expr)
    return e.replace(lambda a: isinstance(a, AppliedUndef) and a.func in funcs
                     and a.args[-1] == value, lambda a: a.func(*a.args[:-1], _x))


def _pt(f: sp.Expr, n: int, X: sp.Expr) -> sp.Expr:
    """The n-th x-derivative of ``f(…, x)`` at x = X, as :func:`_at` writes it."""
    return _at(f.diff(_x, n) if n else f, _x, X)


@dataclass(frozen=True)
class ConfigurationSymbols:
    """The symbols of a configuration: N segments between joints X_0 = 0 < … < X_N = L.

    ``w[j]`` is the field on segment j (the elastic deflection; for a driven base
    measured relative to the moving base, see the module docstring), ``v[j]`` the
    absolute deflection function used to state results, ``phi[j]`` the mode shape,
    ``q`` the rigid coordinate of a driven base (z or θ, else None), ``r`` its shape
    (1 for z, x for θ, 0 without), ``force`` the force f or torque τ acting on it.
    ``base_mass``, ``base_inertia``, ``tip_mass``, ``tip_inertia`` are positive symbols
    where the end can carry them (else 0); for a translating base ``base_mass`` is M,
    for a hub ``base_inertia`` is J_h.
    """

    base: str
    tip: str
    n: int
    t: sp.Symbol
    x: sp.Symbol
    L: sp.Symbol
    omega: sp.Symbol
    joints: tuple[sp.Expr, ...]
    EI: tuple[sp.Symbol, ...]
    rho: tuple[sp.Symbol, ...]
    w: tuple[sp.Expr, ...]
    dw: tuple[sp.Expr, ...]
    v: tuple[sp.Expr, ...]
    phi: tuple[sp.Expr, ...]
    q: sp.Expr | None
    dq: sp.Expr | None
    force: sp.Expr | None
    r: sp.Expr
    base_mass: sp.Expr
    base_inertia: sp.Expr
    tip_mass: sp.Expr
    tip_inertia: sp.Expr

    @property
    def variations(self) -> tuple:
        """The undefined-function classes of the virtual displacements."""
        return tuple(d.func for d in self.dw) + ((self.dq.func,) if self.dq is not None else ())

    @property
    def parameters(self) -> tuple[sp.Symbol, ...]:
        """Every physical parameter symbol (EI_j, ρ_j, joints, L, attachments)."""
        out = list(self.EI) + list(self.rho) + [X for X in self.joints[1:-1]] + [self.L]
        out += [a for a in (self.base_mass, self.base_inertia, self.tip_mass,
                            self.tip_inertia) if a != 0]
        return tuple(out)


_MOVES = {"clamped": (False, False), "pinned": (False, True), "free": (True, True),
          "sliding": (True, False), "translating": (True, False), "hub": (False, True)}


def _symbols(base: str, tip: str, n: int) -> ConfigurationSymbols:
    L = sp.Symbol("L", positive=True)
    one = n == 1
    idx = [""] if one else [f"_{j}" for j in range(1, n + 1)]
    EI = tuple(sp.Symbol("EI" + k, positive=True) for k in idx)
    rho = tuple(sp.Symbol("rho" + k, positive=True) for k in idx)
    inner = tuple(sp.Symbol(f"X_{j}", positive=True) for j in range(1, n))
    joints = (sp.Integer(0),) + inner + (L,)
    w = tuple(sp.Function("w" + k)(_t, _x) for k in idx)
    dw = tuple(sp.Function("δw" + k)(_t, _x) for k in idx)
    v = tuple(sp.Function("v" + k)(_t, _x) for k in idx)
    phi = tuple(sp.Function("phi" + k)(_x) for k in idx)
    q = dq = force = None
    r: sp.Expr = sp.Integer(0)
    if base == "translating":
        q, dq, force, r = (sp.Function("z")(_t), sp.Function("δz")(_t), sp.Function("f")(_t),
                           sp.Integer(1))
    elif base == "hub":
        q, dq, force, r = (sp.Function("theta")(_t), sp.Function("δθ")(_t),
                           sp.Function("tau")(_t), _x)
    bm, bi = _MOVES[base]
    base_mass = sp.Symbol("M", positive=True) if base == "translating" else (
        sp.Symbol("m_0", positive=True) if bm else sp.Integer(0))
    base_inertia = sp.Symbol("J_h", positive=True) if base == "hub" else (
        sp.Symbol("J_0", positive=True) if bi else sp.Integer(0))
    tm, ti = _MOVES[tip]
    tip_mass = sp.Symbol("m", positive=True) if tm else sp.Integer(0)
    tip_inertia = sp.Symbol("J", positive=True) if ti else sp.Integer(0)
    return ConfigurationSymbols(base, tip, n, _t, _x, L, _omega, joints, EI, rho, w, dw, v,
                                phi, q, dq, force, r, base_mass, base_inertia, tip_mass,
                                tip_inertia)


@dataclass(frozen=True)
class ModalRow:
    """One boundary or joint condition of the eigenproblem, Σ_n a_n φ^(n) = 0.

    ``where`` is ``"base"``, ``"tip"`` or ``"joint j"`` (between segments j and j+1,
    1-based).  ``left`` holds (segment, (a_0, a_1, a_2, a_3)) for the values of φ, φ',
    φ'', φ''' at the point on that segment; ``right`` likewise for the segment on the
    right of a joint (None at an end).  Coefficients are SymPy expressions in ω, EI_j,
    ρ_j and the attachments.  ``kind`` is ``"geometric"`` or ``"natural"``.
    """

    where: str
    kind: str
    equation: sp.Expr
    left: tuple[int, tuple[sp.Expr, ...]]
    right: tuple[int, tuple[sp.Expr, ...]] | None = None


@dataclass(frozen=True)
class ConfigurationDerivation:
    """Everything :func:`derive_configuration` produced, each step checked.

    Attributes
    ----------
    symbols : ConfigurationSymbols
    steps : list of (str, sympy object)
        Titled intermediate results in order (for LaTeX output).
    kinetic, potential : sympy.Expr
        T and V (integrals over the segments plus the attachments' terms).
    field_equations : list of sympy.Eq
        Coefficient of δw_j(t, x) = 0 on each segment.
    rigid_body_equation : sympy.Eq or None
        Coefficient of δz (δθ) = 0, an integral form, for a driven base.
    base_equation : sympy.Eq or None
        The rigid-body equation reduced with the field equations and the other natural
        conditions to a condition at x = 0 (e.g. EI v_xx(t, 0) = J_h v_xtt(t, 0) − τ),
        written in the absolute deflection v.
    boundary_conditions : dict
        ``{"base": [...], "tip": [...], "joint j": [...]}``: every condition (geometric
        and natural) in the absolute deflection v, each an expression equal to zero.
    rows : list of ModalRow
        The conditions of the eigenproblem v = φ(x) e^{iωt} (free vibration, no force).
    mass_operator : sympy.Expr
        ⟨φ, ψ⟩_M read off the kinetic energy: ∫ρφψ dx summed over the segments plus the
        attachments' m φψ and J φ'ψ' at their ends (J_h φ'ψ'(0) for a hub, M φψ(0) for a
        translating base), in the functions ``mass_operator_functions``.
    mass_operator_functions : (tuple, tuple)
        The functions (p_j), (q_j) of x, one per segment, in which ``mass_operator`` is written.
    checks : dict of str -> bool
        Every statement proved (zero differences); all True when the derivation closes.
    """

    symbols: ConfigurationSymbols
    steps: list[tuple[str, Any]]
    kinetic: sp.Expr
    potential: sp.Expr
    field_equations: list[sp.Eq]
    rigid_body_equation: sp.Eq | None
    base_equation: sp.Eq | None
    boundary_conditions: dict[str, list[sp.Expr]]
    rows: list[ModalRow]
    mass_operator: sp.Expr
    mass_operator_functions: tuple[sp.Expr, sp.Expr]
    checks: dict[str, bool] = field(default_factory=dict)


def _signature(structure: Structure) -> tuple[str, str, int]:
    n = 1 if structure.uniform else len(structure.segments)
    return structure.base.kind, structure.tip.kind, n


def derive_configuration(structure: Structure | tuple[str, str, int]) -> ConfigurationDerivation:
    """Equations of motion, natural boundary and joint conditions from Hamilton's principle.

    Generalises §2.1.1, eqs. (2.5)–(2.14), of [Thesis]_ to any end kinds, attachments
    and segments.  The action ∫(T − V) dt plus the virtual work of the base force or hub
    torque is varied (:func:`flexsym.hamilton.first_variation`); derivatives acting on
    variations are removed by integration by parts in t and in x
    (:func:`flexsym.hamilton.move_derivatives_off`); the geometric conditions restrict
    the variations at the ends and joints; the coefficients of the remaining independent
    variations give the field equations, the natural conditions and the rigid-body
    equation.  The parameters are symbols: a derivation serves every structure with the
    same end kinds and number of segments (a uniform structure counts as one segment).

    Parameters
    ----------
    structure : Structure or (base kind, tip kind, number of segments)

    Returns
    -------
    ConfigurationDerivation

    Examples
    --------
    The hub–beam: the rigid-body (hub) equation reduces to EI v''(0) = J_h v̈'(0) − τ, and
    the slewing link's first mode (J_h = ρL³, computed by :func:`natural_modes` from these
    very conditions) satisfies its free-vibration form EI φ''(0) = −J_h ω² φ'(0):

    >>> d = derive_configuration(("hub", "free", 1))
    >>> d.base_equation
    Eq(EI*Subs(Derivative(v(t, x), (x, 2)), x, 0)
       - J_h*Subs(Derivative(v(t, x), (t, 2), x), x, 0) + tau(t), 0)
    >>> all(d.checks.values())
    True
    >>> from flexsym.structure import preset
    >>> m = natural_modes(preset("slewing-link"), 1, digits=25)     # EI = ρ = L = J_h = 1
    >>> phi = m.shape(1)
    >>> with mpmath.workdps(30):
    ...     residual = phi.mp(0, 2) + 1 * m.omega[0] ** 2 * phi.mp(0, 1)
    >>> abs(residual) < 1e-22, abs(phi.mp(0, 2)) > 1
    (True, True)
    """
    if isinstance(structure, Structure):
        sig = _signature(structure)
    else:
        base, tip, n = structure
        sig = (str(base), str(tip), _validate.mode_number(n, "n"))
        End(sig[0]), End(sig[1])  # validates the kinds
        if sig[1] in ("translating", "hub"):
            raise ValueError(f"tip kind {sig[1]!r}: translating and hub are base kinds")
    return _derive(*sig)


@functools.lru_cache(maxsize=None)
def _derive(base: str, tip: str, n: int) -> ConfigurationDerivation:
    S = _symbols(base, tip, n)
    t, x, L, X = S.t, S.x, S.L, S.joints
    variations = S.variations
    fields = [(w, dw) for w, dw in zip(S.w, S.dw)]
    if S.q is not None:
        fields.append((S.q, S.dq))
    vel = [w + S.r * S.q if S.q is not None else w for w in S.w]   # v_j in the fields
    steps: list[tuple[str, Any]] = []
    checks: dict[str, bool] = {}
    kin_desc = {"translating": "v = z(t) + w(t, x), w(t,0) = w_x(t,0) = 0",
                "hub": "v = θ(t) x + w(t, x), w(t,0) = w_x(t,0) = 0 (rotating frame)"}
    steps.append(("Kinematics", kin_desc.get(base, "v = w(t, x) (absolute deflection)")))

    # -- the energies ---------------------------------------------------------------------
    seg_T = [S.rho[j] * vel[j].diff(t) ** 2 / 2 for j in range(n)]
    seg_V = [S.EI[j] * S.w[j].diff(x, 2) ** 2 / 2 for j in range(n)]
    # point terms: (density in x, point, segment)
    points = []
    if S.base_mass != 0 and base != "translating":
        points.append((S.base_mass * vel[0].diff(t) ** 2 / 2, X[0], 0))
    if S.base_inertia != 0 and base != "hub":
        points.append((S.base_inertia * vel[0].diff(x, t) ** 2 / 2, X[0], 0))
    if S.tip_mass != 0:
        points.append((S.tip_mass * vel[-1].diff(t) ** 2 / 2, L, n - 1))
    if S.tip_inertia != 0:
        points.append((S.tip_inertia * vel[-1].diff(x, t) ** 2 / 2, L, n - 1))
    rigid_T = sp.Integer(0)
    if base == "translating":
        rigid_T = S.base_mass * S.q.diff(t) ** 2 / 2
    elif base == "hub":
        rigid_T = S.base_inertia * S.q.diff(t) ** 2 / 2
    T = sum((sp.Integral(seg_T[j], (x, X[j], X[j + 1])) for j in range(n)), sp.Integer(0))
    T += sum((_at(dens, x, P) for dens, P, _j in points), sp.Integer(0)) + rigid_T
    V = sum((sp.Integral(seg_V[j], (x, X[j], X[j + 1])) for j in range(n)), sp.Integer(0))
    work = S.force * S.dq if S.q is not None else sp.Integer(0)
    steps += [("Kinetic energy T", T), ("Potential energy V", V)]
    if S.q is not None:
        steps.append(("Virtual work of the base force / hub torque", work))

    # -- first variations and integration by parts in t (kinetic terms) --------------------
    def t_parts(density):
        dT = first_variation(density, fields, _eps)
        pt = move_derivatives_off(dT, t, _t0, _t1, variations)
        return dT, pt

    def vanish_at_time_ends(expr):
        # Hamilton's principle: every variation vanishes at t0 and t1
        return expr.replace(lambda a: isinstance(a, AppliedUndef) and a.func in variations
                            and a.args[0] in (_t0, _t1), lambda a: sp.Integer(0)).doit()

    time_ok = True
    interior_kin = []
    for j in range(n):
        dT, pt = t_parts(seg_T[j])
        if j == 0:
            steps.append(("δ of the kinetic density (segment 1)", dT))
            steps += [("Integration by parts in t", eq) for eq in pt.steps]
        time_ok &= sp.expand(vanish_at_time_ends(pt.boundary)) == 0
        interior_kin.append(pt.remaining)
    point_terms = sp.Integer(0)
    for dens, P, _j in points:
        dT, pt = t_parts(dens)
        time_ok &= sp.expand(vanish_at_time_ends(pt.boundary)) == 0
        ev = _at(pt.remaining, x, P)
        steps.append(("Attachment: δ of " + str(dens) + " at x = " + str(P)
                      + ", after integration by parts in t", ev))
        point_terms += ev
    rigid_terms = sp.Integer(0)
    if rigid_T != 0:
        dT, pt = t_parts(rigid_T)
        time_ok &= sp.expand(vanish_at_time_ends(pt.boundary)) == 0
        rigid_terms = pt.remaining
        steps.append(("Base: δ of its kinetic energy after integration by parts in t",
                      rigid_terms))
    checks["time-boundary terms vanish (variations zero at t0, t1)"] = bool(time_ok)

    # -- potential: integration by parts in x on each segment ------------------------------
    interior_pot, boundary_pot = [], sp.Integer(0)
    for j in range(n):
        dV = first_variation(seg_V[j], fields, _eps)
        px = move_derivatives_off(dV, x, X[j], X[j + 1], variations)
        if j == 0:
            steps.append(("δ of the potential density (segment 1)", dV))
            steps += [("Integration by parts in x", eq) for eq in px.steps]
        interior_pot.append(px.remaining)
        boundary_pot += px.upper - px.lower

    # -- assemble δA ----------------------------------------------------------------------
    field_eqs, rigid_integrals = [], []
    for j in range(n):
        coeff = variation_coefficients(sp.expand(interior_kin[j] - interior_pot[j]), variations)
        if not set(coeff) <= {S.dw[j]} | ({S.dq} if S.dq is not None else set()):
            raise RuntimeError(f"derivatives still act on variations: {set(coeff)}")
        field_eqs.append(sp.Eq(coeff[S.dw[j]], 0))
        if S.dq is not None:
            rigid_integrals.append(sp.Integral(coeff.get(S.dq, 0), (x, X[j], X[j + 1])))
    boundary = sp.expand(point_terms + rigid_terms - boundary_pot + work)
    steps.append(("Boundary terms of δ∫(T − V + W) dt (integrand in t)", boundary))

    # -- geometric conditions on the variations -------------------------------------------
    geo: dict[sp.Expr, sp.Expr] = {}
    geo_v: dict[str, list[sp.Expr]] = {"base": [], "tip": []}
    dw0, dwN = S.dw[0], S.dw[-1]
    if base in ("clamped", "pinned", "translating", "hub"):
        geo[_pt(dw0, 0, 0)] = 0
    if base in ("clamped", "sliding", "translating", "hub"):
        geo[_pt(dw0, 1, 0)] = 0
    # in v: v = w + r q; the base conditions on w become
    if base == "clamped":
        geo_v["base"] += [_pt(S.v[0], 0, 0), _pt(S.v[0], 1, 0)]
    elif base in ("pinned", "hub"):
        geo_v["base"].append(_pt(S.v[0], 0, 0))
    elif base in ("sliding", "translating"):
        geo_v["base"].append(_pt(S.v[0], 1, 0))
    rq = S.dq if S.dq is not None else sp.Integer(0)
    if tip in ("clamped", "pinned"):
        geo[_pt(dwN, 0, L)] = -S.r.subs(x, L) * rq
        geo_v["tip"].append(_pt(S.v[-1], 0, L))
    if tip in ("clamped", "sliding"):
        geo[_pt(dwN, 1, L)] = -sp.diff(S.r, x).subs(x, L) * rq
        geo_v["tip"].append(_pt(S.v[-1], 1, L))
    for j in range(1, n):
        geo[_pt(S.dw[j], 0, X[j])] = _pt(S.dw[j - 1], 0, X[j])
        geo[_pt(S.dw[j], 1, X[j])] = _pt(S.dw[j - 1], 1, X[j])
    steps.append(("Admissible variations (geometric conditions)",
                  [sp.Eq(k, val) for k, val in geo.items()]))
    bcoef = variation_coefficients(sp.expand(boundary.xreplace(geo)), variations)

    # -- natural conditions ---------------------------------------------------------------
    natural: dict[str, list[tuple[sp.Expr, sp.Expr]]] = {"base": [], "tip": []}
    for j in range(1, n):
        natural[f"joint {j}"] = []
    for atom, c in bcoef.items():
        if atom == S.dq:
            continue
        P = atom.point[0] if isinstance(atom, sp.Subs) else atom.args[-1]
        where = "base" if P == 0 else "tip" if P == L else f"joint {X.index(P)}"
        natural[where].append((atom, c))
    rigid_eq = None
    if S.dq is not None:
        rigid_eq = sp.Eq(sp.Add(*rigid_integrals) + bcoef.get(S.dq, 0), 0)
        steps.append(("Coefficient of " + str(S.dq) + " = 0 (rigid-body equation)", rigid_eq))
    for j, eq in enumerate(field_eqs):
        steps.append((f"Coefficient of {S.dw[j]} = 0 (field equation, segment {j + 1})", eq))
    for where, items in natural.items():
        for atom, c in items:
            steps.append((f"Coefficient of {atom} = 0 (natural condition, {where})",
                          sp.Eq(c, 0)))

    # -- the absolute deflection v --------------------------------------------------------
    funcs = [w.func for w in S.w] + [v.func for v in S.v]
    to_v = {S.w[j]: S.v[j] - S.r * S.q if S.q is not None else S.v[j] for j in range(n)}

    def in_v(expr, P):
        """An expression evaluated at the point P, in the absolute deflection v."""
        e = _lift(expr, P, funcs).subs(to_v).doit()
        if S.q is not None and P == 0:   # q = v(t, 0) (translating) or v_x(t, 0) (hub)
            qv = S.v[0] if base == "translating" else S.v[0].diff(x)
            e = e.subs(S.q, qv).doit()
        e = sp.expand(_at(e, x, P))
        if S.q is not None and e.has(S.q):
            raise RuntimeError(f"the rigid coordinate remains in {e}")
        return e

    bcs: dict[str, list[sp.Expr]] = {k: list(geo_v.get(k, [])) for k in natural}
    for where, items in natural.items():
        P = 0 if where == "base" else L if where == "tip" else X[int(where.split()[1])]
        for _atom, c in items:
            bcs[where].append(in_v(c, P))
    for j in range(1, n):   # geometric joint conditions (continuity of v, v')
        bcs[f"joint {j}"] = [_pt(S.v[j - 1], 0, X[j]) - _pt(S.v[j], 0, X[j]),
                             _pt(S.v[j - 1], 1, X[j]) - _pt(S.v[j], 1, X[j])] + bcs[f"joint {j}"]

    base_eq = None
    if S.q is not None:
        base_eq, red_steps, red_ok = _reduce_rigid(S, rigid_eq, field_eqs, natural, in_v)
        steps += red_steps
        checks.update(red_ok)
        bcs["base"].append(base_eq.lhs)

    # -- checks against the textbook forms -----------------------------------------------
    for where, derived in bcs.items():
        text = _textbook_conditions(S, where)
        checks[f"{where} conditions = textbook form"] = _same_conditions(derived, text)
    if base == "translating" and tip == "free" and n == 1:   # Fig. 2.1 of [Thesis]_
        checks.update(_compare_with_thesis(S, field_eqs, rigid_eq, natural))

    # -- the eigenproblem -----------------------------------------------------------------
    rows = _modal_rows(S, bcs)
    steps.append(("Eigenproblem v = φ(x) e^{iωt}: field equation",
                  [sp.Eq(S.EI[j] * S.phi[j].diff(x, 4), S.rho[j] * S.omega ** 2 * S.phi[j])
                   for j in range(n)]))
    steps.append(("Eigenproblem: boundary and joint conditions", [r.equation for r in rows]))
    fe_ok = all(sp.expand(_modal(S, _in_v_field(S, eq.lhs, j))
                          - (S.rho[j] * S.omega ** 2 * S.phi[j]
                             - S.EI[j] * S.phi[j].diff(x, 4))) == 0
                for j, eq in enumerate(field_eqs))
    checks["modal field equation EI φ'''' = ρω²φ"] = bool(fe_ok)
    if base in ("hub", "translating"):
        checks.update(_equivalent_end(S, rows))

    # -- mass operator and orthogonality --------------------------------------------------
    mop, pair, mop_ok = _mass_operator(S, seg_T, points, rigid_T)
    steps.append(("Mass inner product M(φ, ψ) read off T", mop))
    checks["2T = M(v_t, v_t): the mass inner product is read off T"] = mop_ok
    orth_ok, orth_steps = _prove_orthogonality(S, rows, mop, pair)
    steps += orth_steps
    checks["orthogonality: (ω_i² − ω_j²) M(φ_i, φ_j) = boundary bracket = 0"] = orth_ok
    return ConfigurationDerivation(
        symbols=S, steps=steps, kinetic=T, potential=V, field_equations=field_eqs,
        rigid_body_equation=rigid_eq, base_equation=base_eq, boundary_conditions=bcs,
        rows=rows, mass_operator=mop, mass_operator_functions=pair, checks=checks)


def _in_v_field(S: ConfigurationSymbols, expr: sp.Expr, j: int) -> sp.Expr:
    """A field-equation expression (a function of t, x) in the absolute deflection v_j."""
    sub = {S.w[k]: S.v[k] - S.r * S.q if S.q is not None else S.v[k] for k in range(S.n)}
    return sp.expand(expr.subs(sub).doit())


def _modal(S: ConfigurationSymbols, expr: sp.Expr, P: sp.Expr | None = None) -> sp.Expr:
    """Free vibration: v_j(t, x) = φ_j(x) e^{iωt}, forces zero, the factor e^{iωt} divided out.

    ``expr`` is a function of (t, x), or, with ``P``, an expression evaluated at x = P.
    """
    e = expr if P is None else _lift(expr, P, [v.func for v in S.v])
    e = e.subs({v: phi * sp.exp(sp.I * S.omega * S.t) for v, phi in zip(S.v, S.phi)})
    if S.force is not None:
        e = e.subs(S.force, 0)
    e = sp.expand(sp.powsimp(sp.expand(e.doit() * sp.exp(-sp.I * S.omega * S.t))))
    return e if P is None else sp.expand(_at(e, S.x, P))


def _reduce_rigid(S, rigid_eq, field_eqs, natural, in_v):
    """Reduce the rigid-body equation to a condition at x = 0 on solutions.

    On a solution of the field equations (coefficient f_j of δw_j zero) the integrand
    g_j of the rigid-body equation may be replaced by g_j − r f_j = r EI_j w_j''''; its
    antiderivative B_j = EI_j (r w_j''' − r' w_j'') (verified by differentiation, r'' = 0)
    turns each integral into end values; the joint and tip natural conditions then
    cancel every value away from x = 0.
    """
    x, X = S.x, S.joints
    steps, ok = [], {}
    lhs = rigid_eq.lhs
    integrals = [a for a in sp.Add.make_args(lhs) if isinstance(a, sp.Integral)]
    rest = sp.Add(*[a for a in sp.Add.make_args(lhs) if not isinstance(a, sp.Integral)])
    reduced = rest
    anti_ok = True
    for j, I in enumerate(integrals):
        g = I.function
        (_var, a, b), = I.limits
        g_sol = sp.expand(g - S.r * field_eqs[j].lhs)
        B = S.EI[j] * (S.r * S.w[j].diff(x, 3) - sp.diff(S.r, x) * S.w[j].diff(x, 2))
        anti_ok &= sp.expand(B.diff(x) - g_sol) == 0
        reduced += _at(B, x, b) - _at(B, x, a)
        steps.append((f"On solutions: integrand {g} → {g_sol}; antiderivative", B))
    ok["rigid-body integrand: antiderivative verified by differentiation"] = bool(anti_ok)
    reduced = sp.expand(reduced)
    # natural conditions at the joints and the tip, solved for the highest derivatives
    subs = {}
    for where, items in natural.items():
        if where == "base":
            continue
        P = S.L if where == "tip" else X[int(where.split()[1])]
        seg = S.n - 1 if where == "tip" else int(where.split()[1])  # right segment at joint
        targets = [_pt(S.w[seg], 3, P), _pt(S.w[seg], 2, P)]
        eqs = [c for _a, c in items]
        dummies = {a: sp.Dummy() for a in targets}
        sol = sp.solve([e.xreplace(dummies) for e in eqs],
                       [d for a, d in dummies.items() if any(e.has(a) for e in eqs)], dict=True)
        if sol:
            inv = {d: a for a, d in dummies.items()}
            subs.update({inv[d]: val.xreplace(inv) for d, val in sol[0].items()})
    reduced = sp.expand(reduced.xreplace(subs))
    # everything left must be at x = 0 (or the rigid coordinate and the force)
    away = reduced.free_symbols & ({S.L} | set(X[1:-1]))
    ok["reduced rigid-body equation involves x = 0 only"] = not away
    steps.append(("Rigid-body equation on solutions (joint and tip conditions used)",
                  sp.Eq(reduced, 0)))
    base_eq = sp.Eq(in_v(reduced, 0), 0)
    steps.append(("... in the absolute deflection v: the base condition", base_eq))
    return base_eq, steps, ok


def _textbook_conditions(S: ConfigurationSymbols, where: str) -> list[sp.Expr]:
    """The standard forms (e.g. Meirovitch, *Principles and Techniques of Vibrations*, §7).

    At the tip (x = L) a free end carrying m and J: EI v'' = −J v̈', (EI v'')' = m v̈; at the
    base (x = 0) the signs of the end forces flip: EI v'' = J v̈', (EI v'')' = −m v̈.  A hub:
    v(0) = 0, EI v''(0) = J_h v̈'(0) − τ; a translating base: v'(0) = 0,
    (EI v'')'(0) = f − M v̈(0).  Joints: v, v', EI v'', (EI v'')' continuous.
    """
    x, t = S.x, S.t
    if where.startswith("joint"):
        j = int(where.split()[1])
        P, a, b = S.joints[j], S.v[j - 1], S.v[j]
        return [_pt(a, n, P) * (S.EI[j - 1] if n >= 2 else 1)
                - _pt(b, n, P) * (S.EI[j] if n >= 2 else 1) for n in range(4)]
    if where == "base":
        kind, v, P, EI, sgn = S.base, S.v[0], sp.Integer(0), S.EI[0], -1
        m, J = S.base_mass, S.base_inertia
    else:
        kind, v, P, EI, sgn = S.tip, S.v[-1], S.L, S.EI[-1], 1
        m, J = S.tip_mass, S.tip_inertia
    val, slope = _pt(v, 0, P), _pt(v, 1, P)
    moment = EI * _pt(v, 2, P) + sgn * J * _at(v.diff(x, t, t), x, P)
    shear = EI * _pt(v, 3, P) - sgn * m * _at(v.diff(t, 2), x, P)
    if kind == "hub":
        return [val, EI * _pt(v, 2, P) - J * _at(v.diff(x, t, t), x, P) + S.force]
    if kind == "translating":
        return [slope, EI * _pt(v, 3, P) + m * _at(v.diff(t, 2), x, P) - S.force]
    return {"clamped": [val, slope], "pinned": [val, moment], "free": [moment, shear],
            "sliding": [slope, shear]}[kind]


def _same_conditions(derived: Sequence[sp.Expr], textbook: Sequence[sp.Expr]) -> bool:
    """Each derived condition is ± one textbook condition, and they pair off one to one."""
    if len(derived) != len(textbook):
        return False
    left = list(textbook)
    for d in derived:
        for k, e in enumerate(left):
            if sp.expand(d - e) == 0 or sp.expand(d + e) == 0:
                del left[k]
                break
        else:
            return False
    return True


def _compare_with_thesis(S, field_eqs, rigid_eq, natural) -> dict[str, bool]:
    """The translating beam with M = 0 is [Thesis]_'s: compare with derive_beam_equations."""
    from .hamilton import derive_beam_equations

    d = derive_beam_equations(uniform=True)
    M0 = {S.base_mass: 0, S.tip_mass: 0, S.tip_inertia: 0}   # no payload in Fig. 2.1
    # the thesis' symbols have the same names and assumptions; map them by name
    names = {str(a): a for a in (d.symbols.rho, d.symbols.EI, d.symbols.L)}
    ren = {S.rho[0]: names["rho"], S.EI[0]: names["EI"], S.L: names["L"]}

    def same(a, b):
        a = sp.expand(a.xreplace(M0).xreplace(ren))
        return sp.expand(a - b) == 0

    def integral_parts(e):
        ints = {a.limits: a.function for a in sp.Add.make_args(sp.expand(e))
                if isinstance(a, sp.Integral)}
        rest = sp.Add(*[a for a in sp.Add.make_args(sp.expand(e))
                        if not isinstance(a, sp.Integral)])
        return ints, rest

    mine_i, mine_r = integral_parts(rigid_eq.lhs.xreplace(M0).xreplace(ren))
    th_i, th_r = integral_parts(d.rigid_body_equation.lhs)
    rigid_ok = (set(mine_i) == set(th_i) and all(sp.expand(mine_i[k] - th_i[k]) == 0
                                                 for k in th_i) and sp.expand(mine_r - th_r) == 0)
    tip = dict(natural["tip"])
    dw = S.dw[0]
    bc_ok = (same(tip.get(_pt(dw, 1, S.L), sp.nan), d.boundary_conditions[0])
             and same(tip.get(_pt(dw, 0, S.L), sp.nan), d.boundary_conditions[1]))
    return {"M = 0: field equation = derive_beam_equations (2.14)":
                same(field_eqs[0].lhs, d.field_equation.lhs),
            "M = 0: rigid-body equation = derive_beam_equations (2.13)": bool(rigid_ok),
            "M = 0: tip conditions = derive_beam_equations": bool(bc_ok)}


def _point_coefficients(expr: sp.Expr, phi: sp.Expr, P: sp.Expr) -> tuple[sp.Expr, ...]:
    """(a_0, …, a_3) with expr = Σ a_n φ^(n)(P), else ValueError."""
    atoms = [_pt(phi, k, P) for k in range(4)]
    dummies = [sp.Dummy() for _ in atoms]
    e = sp.expand(expr.xreplace(dict(zip(atoms, dummies))))
    coeffs = tuple(sp.expand(e.coeff(d)) for d in dummies)
    rest = sp.expand(e - sum(c * d for c, d in zip(coeffs, dummies)))
    return coeffs, rest


def _modal_rows(S: ConfigurationSymbols, bcs: dict[str, list[sp.Expr]]) -> list[ModalRow]:
    rows = []
    for where, items in bcs.items():
        for k, e in enumerate(items):
            if where == "base":
                P, segs = sp.Integer(0), [0]
            elif where == "tip":
                P, segs = S.L, [S.n - 1]
            else:
                j = int(where.split()[1])
                P, segs = S.joints[j], [j - 1, j]
            m = _modal(S, e, P)
            parts = []
            rest = m
            for sgi in segs:
                c, rest = _point_coefficients(rest, S.phi[sgi], P)
                parts.append((sgi, c))
            if rest != 0:
                raise RuntimeError(f"condition {e} is not linear in the end values: {rest}")
            kind = "geometric" if not m.has(S.omega) and all(
                c == 0 for _sg, cs in parts for c in cs[2:]) else "natural"
            rows.append(ModalRow(where, kind, sp.Eq(m, 0), parts[0],
                                 parts[1] if len(parts) > 1 else None))
    return rows


def _equivalent_end(S, rows) -> dict[str, bool]:
    """The driven base's eigen-conditions equal an ordinary end carrying the base inertia."""
    base_rows = [r.left[1] for r in rows if r.where == "base"]
    if S.base == "hub":
        want = [(1, 0, 0, 0), (0, S.base_inertia * S.omega ** 2, S.EI[0], 0)]
    else:
        want = [(0, 1, 0, 0), (S.base_mass * S.omega ** 2, 0, 0, -S.EI[0])]

    def prop(a, b):
        M = sp.Matrix([a, b])
        return M.rank(simplify=True) == 1

    ok = all(any(prop(r, w) for r in base_rows) for w in want)
    name = ("hub base = pinned end carrying the rotary inertia J_h (natural modes)"
            if S.base == "hub"
            else "translating base = sliding end carrying the point mass M (natural modes)")
    return {name: bool(ok)}


def _mass_form(S: ConfigurationSymbols, f: Sequence[sp.Expr], g: Sequence[sp.Expr]) -> sp.Expr:
    """The bilinear mass form on fields f_j, g_j: Σ∫ρ_j f_j g_j dx + m f g + J f' g' at the ends."""
    out = sp.Integer(0)
    for j in range(S.n):
        out += sp.Integral(S.rho[j] * f[j] * g[j], (S.x, S.joints[j], S.joints[j + 1]))
    for mass, inertia, P, j in ((S.base_mass, S.base_inertia, sp.Integer(0), 0),
                                (S.tip_mass, S.tip_inertia, S.L, S.n - 1)):
        if mass != 0:
            out += mass * _pt(f[j], 0, P) * _pt(g[j], 0, P)
        if inertia != 0:
            out += inertia * _pt(f[j], 1, P) * _pt(g[j], 1, P)
    return out


def _integrals_vanish(expr: sp.Expr) -> bool:
    """Zero test for a sum of integrals and other terms: integrands merged by their limits."""
    groups: dict[tuple, sp.Expr] = {}
    rest = sp.Integer(0)
    for term in sp.Add.make_args(sp.expand(expr)):
        ints = [f for f in sp.Mul.make_args(term) if isinstance(f, sp.Integral)]
        if len(ints) == 1:
            key = ints[0].limits
            groups[key] = groups.get(key, 0) + term / ints[0] * ints[0].function
        else:
            rest += term
    return sp.expand(rest) == 0 and all(sp.expand(g) == 0 for g in groups.values())


def _mass_operator(S: ConfigurationSymbols, seg_T, points, rigid_T):
    """⟨φ, ψ⟩_M, with the proof that 2T = ⟨v_t, v_t⟩_M for the derived T.

    T is written in the absolute deflection (w = v − r q; q = v(t, 0) for a translating
    base, q = v_x(t, 0) for a hub), and compared with the bilinear form evaluated on v_t.
    """
    x = S.x
    p = tuple(sp.Function("p" + ("" if S.n == 1 else f"_{j + 1}"))(x) for j in range(S.n))
    q = tuple(sp.Function("q" + ("" if S.n == 1 else f"_{j + 1}"))(x) for j in range(S.n))
    mop = _mass_form(S, p, q)
    to_v = {S.w[j]: S.v[j] - S.r * S.q if S.q is not None else S.v[j] for j in range(S.n)}
    Tv = sp.Integer(0)
    for j in range(S.n):
        Tv += sp.Integral(sp.expand(seg_T[j].subs(to_v).doit()), (x, S.joints[j], S.joints[j + 1]))
    for dens, P, _j in points:
        Tv += _at(sp.expand(dens.subs(to_v).doit()), x, P)
    if S.q is not None:
        qv = S.v[0] if S.base == "translating" else S.v[0].diff(x)
        Tv += _at(rigid_T.subs(S.q, qv).doit(), x, 0)
    vt = [v.diff(S.t) for v in S.v]
    ok = not Tv.has(*(w.func for w in S.w)) and _integrals_vanish(2 * Tv - _mass_form(S, vt, vt))
    return mop, (p, q), ok


def _prove_orthogonality(S, rows, mop, pair):
    """(ω_i² − ω_j²)⟨φ_i, φ_j⟩_M = 0 from the derived conditions, as in §2.1.1 of [Thesis]_.

    With EI φ'''' = ρω²φ on each segment, (ω_i² − ω_j²)∫ρφ_iφ_j = ∫(EIφ_i''''φ_j −
    φ_iEIφ_j'''') = Σ_segments [EI(φ_i'''φ_j − φ_i''φ_j' + φ_i'φ_j'' − φ_iφ_j''')] (the
    antiderivative verified by differentiation).  Adding (ω_i² − ω_j²) times the
    attachments' part of ⟨φ_i, φ_j⟩_M and eliminating, at every end and joint, the values
    that the derived conditions determine leaves zero.
    """
    x = S.x
    wi, wj = sp.symbols("omega_i omega_j", positive=True)
    p, q = pair
    steps = []
    anti = True
    total = sp.Integer(0)
    for j in range(S.n):
        a, b = p[j], q[j]
        br = S.EI[j] * (a.diff(x, 3) * b - a.diff(x, 2) * b.diff(x) + a.diff(x) * b.diff(x, 2)
                        - a * b.diff(x, 3))
        anti &= sp.expand(br.diff(x) - S.EI[j] * (a.diff(x, 4) * b - a * b.diff(x, 4))) == 0
        total += _at(br, x, S.joints[j + 1]) - _at(br, x, S.joints[j])
    attach = sp.Add(*[a for a in sp.Add.make_args(mop) if not isinstance(a, sp.Integral)])
    expr = sp.expand(total + (wi ** 2 - wj ** 2) * attach)
    steps.append(("Orthogonality: bracket + (ω_i² − ω_j²) × attachment terms", expr))
    # the derived conditions for φ_i = p (ω_i) and φ_j = q (ω_j): solve for determined values
    subs = {}
    for funcs, om in ((p, wi), (q, wj)):
        for where in dict.fromkeys(r.where for r in rows):
            rs = [r for r in rows if r.where == where]
            eqs, unknowns = [], []
            for r in rs:
                e = sp.Integer(0)
                for seg, coeffs in [r.left] + ([r.right] if r.right else []):
                    P = _row_point(S, r, seg)
                    e += sum(c.subs(S.omega, om) * _pt(funcs[seg], n, P)
                             for n, c in enumerate(coeffs))
                eqs.append(e)
            segs = sorted({seg for r in rs
                           for seg, _c in [r.left] + ([r.right] if r.right else [])})
            # unknowns: at an end, two of (φ, φ', φ'', φ''') — the highest present in each
            # row first; at a joint the four values on the right segment
            if where.startswith("joint"):
                P = S.joints[int(where.split()[1])]
                unknowns = [_pt(funcs[segs[-1]], n, P) for n in range(4)]
            else:
                P = _row_point(S, rs[0], segs[0])
                for e in eqs:
                    for n in (3, 2, 1, 0):
                        a = _pt(funcs[segs[0]], n, P)
                        if e.has(a) and a not in unknowns:
                            unknowns.append(a)
                            break
            dummies = {a: sp.Dummy() for a in unknowns}
            sol = sp.solve([e.xreplace(dummies) for e in eqs], list(dummies.values()), dict=True)
            if not sol:
                return False, steps
            inv = {d: a for a, d in dummies.items()}
            subs.update({inv[d]: val.xreplace(inv) for d, val in sol[0].items()})
    # joints first substituted values may contain others: iterate to a fixed point
    res = expr
    for _ in range(2 * S.n + 2):
        new = sp.expand(res.xreplace(subs))
        if new == res:
            break
        res = new
    res = sp.cancel(sp.together(res))
    steps.append(("... with the derived conditions substituted", res))
    return bool(anti and res == 0), steps


def _row_point(S, row: ModalRow, seg: int) -> sp.Expr:
    if row.where == "base":
        return sp.Integer(0)
    if row.where == "tip":
        return S.L
    return S.joints[int(row.where.split()[1])]


# ==========================================================================================
# Part 2 — the characteristic equation of a uniform configuration
# ==========================================================================================

_u = sp.Symbol("u", positive=True)             # βL
_c, _s, _C, _S = sp.symbols("c s C S")          # cos u, sin u, cosh u, sinh u
_E = sp.Symbol("E", positive=True)              # e^{-u}
_RATIOS = {"base_mass": sp.Symbol("mu_0", nonnegative=True),
           "base_inertia": sp.Symbol("eta_0", nonnegative=True),
           "tip_mass": sp.Symbol("mu_L", nonnegative=True),
           "tip_inertia": sp.Symbol("eta_L", nonnegative=True)}
"""Dimensionless attachments: μ = m/(ρL) (M/(ρL) for a translating base), η = J/(ρL³)
(J_h/(ρL³) for a hub); index 0 at the base, L at the tip."""


def _trig_to_cs(expr: sp.Expr) -> sp.Expr:
    return expr.xreplace({sp.cos(_u): _c, sp.sin(_u): _s, sp.cosh(_u): _C, sp.sinh(_u): _S})


def _pythagoras(expr: sp.Expr) -> sp.Expr:
    """Normal form modulo c² + s² − 1 and C² − S² − 1 (sin² → 1 − cos², sinh² → cosh² − 1)."""
    _q, r = sp.reduced(sp.expand(expr), [_s**2 + _c**2 - 1, _S**2 - _C**2 + 1],
                       _s, _S, _c, _C, order="lex")
    return sp.expand(r)


_PRIORITY = [_c * _C, _s * _C, _s * _S, _c * _S, _C, _S, _c, _s, sp.Integer(1)]


def _normalise_sign(F: sp.Expr) -> sp.Expr:
    """Fix the sign: the first monomial of c·C, s·C, s·S, c·S, … present has a coefficient
    whose lowest-degree term is positive."""
    P = sp.Poly(F, _c, _s, _C, _S)
    for mono in _PRIORITY:
        coeff = P.coeff_monomial(mono)
        if coeff != 0:
            terms = sp.Poly(coeff, *sorted(coeff.free_symbols, key=str)).terms() \
                if coeff.free_symbols else [((), coeff)]
            lowest = min(terms, key=lambda tc: (sum(tc[0]), tc[0]))[1]
            return F if lowest > 0 else -F
    return F


def _textbook_characteristic(base: str, tip: str) -> tuple[sp.Expr, dict] | None:
    """Textbook characteristic functions (u = βL) of uniform beams, for comparison only.

    Blevins (1979) Table 8-1 for the classical ends: clamped–free 1 + cos cosh, free–free and
    clamped–clamped cos cosh − 1, pinned–free and clamped–pinned tan u = tanh u, sliding–free
    and clamped–sliding tan u + tanh u = 0, pinned–pinned and sliding–sliding sin u = 0,
    sliding–pinned cos u = 0.  The cantilever with a tip mass μ = m/(ρL) and rotary inertia
    η = J/(ρL³): the classical 1 + cC + μu(cS − sC) − ηu³(sC + cS) + μηu⁴(1 − cC) (its
    η = 0 case is the equation behind the printed table of Mathematical Problems in
    Engineering 2017, article 1568019, Table 1).  The hub (η_0 = J_h/(ρL³)) and the
    translating base (μ_0 = M/(ρL)) are written from their limits — J_h → 0 pinned–free,
    J_h → ∞ clamped–free; M → 0 sliding–free, M → ∞ clamped–free — with the sign that makes
    added inertia lower the roots; they are not typed from a printed source, and
    tests/test_eigenmodes.py checks them (and the tip-mass one) by Rayleigh–Ritz on the
    energies.  Returns (expression, attachments set to 0), or None when none is on file.
    """
    c, s, C, S, u = _c, _s, _C, _S, _u
    pair = frozenset((base, tip))
    mu0, eta0, muL, etaL = (_RATIOS[k] for k in ("base_mass", "base_inertia", "tip_mass",
                                                 "tip_inertia"))
    zero_all = {mu0: 0, eta0: 0, muL: 0, etaL: 0}
    if (base, tip) == ("clamped", "free"):
        return (1 + c * C + muL * u * (c * S - s * C) - etaL * u**3 * (s * C + c * S)
                + muL * etaL * u**4 * (1 - c * C)), {mu0: 0, eta0: 0}
    if (base, tip) == ("hub", "free"):
        return eta0 * u**3 * (1 + c * C) + (s * C - c * S), {muL: 0, etaL: 0, mu0: 0}
    if (base, tip) == ("translating", "free"):
        return mu0 * u * (1 + c * C) + (s * C + c * S), {muL: 0, etaL: 0, eta0: 0}
    table = {frozenset(("clamped", "free")): 1 + c * C,
             frozenset(("free",)): c * C - 1, frozenset(("clamped",)): c * C - 1,
             frozenset(("pinned",)): s * S, frozenset(("sliding",)): s * S,
             frozenset(("pinned", "free")): s * C - c * S,
             frozenset(("clamped", "pinned")): s * C - c * S,
             frozenset(("sliding", "free")): s * C + c * S,
             frozenset(("clamped", "sliding")): s * C + c * S,
             frozenset(("sliding", "pinned")): c * C}
    if pair in table:
        return table[pair], zero_all
    return None


@dataclass(frozen=True)
class CharacteristicEquation:
    """The characteristic equation F(βL) = 0 of a uniform configuration, as derived.

    Attributes
    ----------
    u : sympy.Symbol
        βL (positive), β⁴ = ρω²/EI.
    matrix : sympy.Matrix
        The 4×4 boundary matrix of the derived conditions on the coefficients of
        φ = A cosh βx + B sinh βx + C cos βx + D sin βx, made dimensionless.
    determinant : sympy.Expr
        Its determinant.
    expr : sympy.Expr
        The characteristic function: the determinant freed of its factors that do not
        vanish (powers of βL, constants), reduced with cos² + sin² = 1 and cosh² − sinh² = 1,
        in cos u, sin u, cosh u, sinh u and the attachment ratios (see ``ratios``).
    bounded : sympy.Expr
        e^{-d u}·``expr`` (d its degree in cosh, sinh) written in e^{-u}, cos u, sin u:
        no exponentially large terms — the form that stays well conditioned for high modes.
    ratios : dict of str -> sympy.Symbol
        μ_0, η_0, μ_L, η_L (for ``symbolic=True``; otherwise substituted by their values).
    textbook : sympy.Expr or None
        The printed form it was compared with (None when none is on file).
    checks : dict of str -> bool

    Examples
    --------
    Free–free: cos βL cosh βL = 1 (Blevins 1979, Table 8-1); its bounded form (divided by e^{u}/2)
    is cos u (1 + e^{-2u}) − 2e^{-u}, and the certified root 4.73004074 makes it vanish:

    >>> from flexsym.structure import End, Segment, Structure
    >>> s = Structure([Segment(1.0, 1.0, 1.0)], End("free"), End("free"))
    >>> ce = characteristic_equation(s)
    >>> ce.equation, ce.bounded
    (Eq(cos(u)*cosh(u) - 1, 0), E**2*c/2 - E + c/2)
    >>> r = natural_modes(s, 1, digits=25).kL[0]
    >>> bool(abs(ce.evaluate(r)) < 1e-23 * ce.magnitude(r)), mpmath.nstr(r, 9)
    (True, '4.73004074')
    """

    u: sp.Symbol
    matrix: sp.Matrix
    determinant: sp.Expr
    expr: sp.Expr
    bounded: sp.Expr
    ratios: dict[str, sp.Symbol]
    textbook: sp.Expr | None
    checks: dict[str, bool]

    @property
    def equation(self) -> sp.Eq:
        """``Eq(expr, 0)`` with cos βL, … written out."""
        return sp.Eq(self.expr.xreplace(_CS_BACK), 0)

    def magnitude(self, kL) -> mpmath.mpf:
        """The sum of the moduli of the terms of ``bounded`` at βL = ``kL``, e^{-u}, cos u and
        sin u bounded by 1.

        An upper bound of the modulus of ``bounded`` near ``kL``, the scale against which a
        residual at a root is judged (its u-derivative is bounded by a few times this too).

        Parameters
        ----------
        kL : number

        Returns
        -------
        mpmath.mpf
        """
        uu = mpmath.mpf(kL)
        return sum((abs(f(uu)) for f in _compiled_magnitude(self.bounded)), mpmath.mpf(0))

    def evaluate(self, kL, digits: int = 30):
        """The bounded form at βL = ``kL`` (mpmath, ``digits`` digits).

        Parameters
        ----------
        kL : number or str
            βL (exact if a string).
        digits : int
            Working precision.

        Returns
        -------
        mpmath.mpf
        """
        digits = _validate.digits(digits)
        f = _compiled_bounded(self.bounded)
        with mpmath.workdps(digits + 10):
            uu = mpmath.mpf(kL)
            val = f(mpmath.exp(-uu), mpmath.cos(uu), mpmath.sin(uu), uu)
        with mpmath.workdps(digits):
            return +val


_CS_BACK = {_c: sp.cos(_u), _s: sp.sin(_u), _C: sp.cosh(_u), _S: sp.sinh(_u)}


@functools.lru_cache(maxsize=256)
def _compiled_bounded(expr: sp.Expr):
    return _compile_mp(expr, (_E, _c, _s, _u))


@functools.lru_cache(maxsize=256)
def _compiled_magnitude(expr: sp.Expr) -> tuple:
    """The coefficients (functions of u) of the terms of a bounded form, compiled."""
    return tuple(_compile_mp(t.as_independent(_E, _c, _s, as_Add=False)[0], (_u,))
                 for t in sp.Add.make_args(sp.expand(expr)))


def characteristic_equation(structure: Structure, *,
                            symbolic: bool = False) -> CharacteristicEquation:
    """The characteristic equation of a uniform structure, derived from its boundary matrix.

    The natural conditions of :func:`derive_configuration`, with v = φ(x)e^{iωt} and
    ω² = EIβ⁴/ρ, act on φ = A cosh βx + B sinh βx + C cos βx + D sin βx; the determinant
    of the 4×4 matrix is freed of its non-vanishing factors and reduced (cos² + sin² = 1,
    cosh² − sinh² = 1).  This is (2.18) of [Thesis]_ for the clamped–free beam.

    Parameters
    ----------
    structure : Structure
        A uniform one (equal EI and ρ on every segment).
    symbolic : bool
        Keep the attachment ratios μ = m/(ρL), η = J/(ρL³) as symbols (else substitute the
        structure's values, exactly, from their decimal ``repr``).

    Returns
    -------
    CharacteristicEquation

    Examples
    --------
    The clamped–free beam gives (2.18), and a tip mass m = ρL the classical equation with
    its βL term; its first root (ω₁ = (βL)²(EI/ρ)^{1/2}/L²) is Hindawi's printed
    (β₁L)² = 1.557298 and makes the equation vanish:

    >>> from flexsym.structure import End, Segment, Structure
    >>> beam = Structure([Segment(1.0, 1.0, 1.0)], End("clamped"), End("free"))
    >>> characteristic_equation(beam).equation
    Eq(cos(u)*cosh(u) + 1, 0)
    >>> payload = Structure([Segment(1.0, 1.0, 1.0)], End("clamped"), End("free", mass=1.0))
    >>> ce = characteristic_equation(payload)
    >>> ce.equation
    Eq(-u*sin(u)*cosh(u) + u*cos(u)*sinh(u) + cos(u)*cosh(u) + 1, 0)
    >>> r = natural_modes(payload, 1, digits=20).kL[0]
    >>> mpmath.nstr(r**2, 7), abs(ce.evaluate(r)) < 1e-18
    ('1.557298', True)
    """
    if not isinstance(structure, Structure):
        raise ValueError(f"structure must be a Structure, got {structure!r}")
    if not structure.uniform:
        raise ValueError("characteristic_equation: the structure is not uniform (segments "
                         "differ in EI or rho); natural_modes handles it by segment matrices")
    sig = _signature(structure)
    ce = _characteristic(sig[0], sig[1])
    if symbolic:
        return ce
    vals = _ratio_values(structure)
    sub = {ce.ratios[k]: v for k, v in vals.items() if k in ce.ratios}
    expr = sp.expand(ce.expr.xreplace(sub))
    bounded = sp.expand(ce.bounded.xreplace(sub))
    # the numeric form may lose its sign normalisation or a common factor
    expr_n = _normalise_sign(_primitive(expr))
    factor = sp.cancel(expr / expr_n) if expr_n != 0 else 1
    return CharacteristicEquation(
        u=ce.u, matrix=ce.matrix.xreplace(sub), determinant=sp.expand(ce.determinant.xreplace(sub)),
        expr=expr_n, bounded=sp.expand(bounded / factor), ratios={},
        textbook=None if ce.textbook is None else sp.expand(ce.textbook.xreplace(sub)),
        checks=dict(ce.checks))


def _ratio_values(structure: Structure) -> dict[str, sp.Rational]:
    seg = structure.segments[0]
    L = sum((_exact(sg.length) for sg in structure.segments), sp.Integer(0))
    rhoL = _exact(seg.rho) * L
    rhoL3 = rhoL * L**2
    return {"base_mass": _exact(structure.base.mass) / rhoL,
            "base_inertia": _exact(structure.base.inertia) / rhoL3,
            "tip_mass": _exact(structure.tip.mass) / rhoL,
            "tip_inertia": _exact(structure.tip.inertia) / rhoL3}


def _exact(value: float) -> sp.Rational:
    """A float as the decimal number its repr shows (0.1 -> 1/10)."""
    return sp.Rational(repr(float(value)))


def _primitive(F: sp.Expr, scales: Sequence[sp.Symbol] = ()) -> sp.Expr:
    """F divided by the gcd of its coefficients (polynomials in u and the ratios) as a
    polynomial in c, s, C, S — only the gcd's numbers, powers of u and of the positive
    scales (EI, ρ, L) are divided out, never a factor that can vanish."""
    F = sp.expand(F)
    if F == 0:
        return F
    num, _den = sp.fraction(sp.together(F))
    P = sp.Poly(sp.expand(num), _c, _s, _C, _S)
    g = sp.gcd_list([sp.expand(cf) for cf in P.coeffs()])
    # keep parameters: divide only by the part of the gcd that is a monomial in u and numbers
    g = sp.factor(g)
    keep = sp.Integer(1)
    for fac in sp.Mul.make_args(g):
        base, _e = fac.as_base_exp()
        if base.is_number or base == _u or base in scales:
            keep *= fac
    return sp.expand(sp.expand(num) / keep)


@functools.lru_cache(maxsize=None)
def _characteristic(base: str, tip: str) -> CharacteristicEquation:
    d = _derive(base, tip, 1)
    S = d.symbols
    beta = _u / S.L
    x = S.x
    basis = [sp.cosh(beta * x), sp.sinh(beta * x), sp.cos(beta * x), sp.sin(beta * x)]
    scale = {S.omega: sp.sqrt(S.EI[0] / S.rho[0]) * beta**2}
    dimless = {}
    rho_L = S.rho[0] * S.L
    for key, sym in (("base_mass", S.base_mass), ("base_inertia", S.base_inertia),
                     ("tip_mass", S.tip_mass), ("tip_inertia", S.tip_inertia)):
        if sym != 0:
            dimless[sym] = _RATIOS[key] * (rho_L if key.endswith("mass") else rho_L * S.L**2)
    rows = []
    for r in d.rows:
        seg, coeffs = r.left
        P = _row_point(S, r, seg)
        rows.append([_trig_to_cs(sp.expand(sum(c.xreplace(scale).xreplace(dimless)
                                               * _at(bk.diff(x, n) if n else bk, x, P).doit()
                                               for n, c in enumerate(coeffs)))) for bk in basis])
    Mx = sp.Matrix(rows).xreplace({v: k for k, v in _CS_BACK.items()})
    # each row is (a factor in EI, ρ, L, βL) × (the same row at EI = ρ = L = 1): the
    # determinant is the product of those factors times the dimensionless one
    unit = {S.EI[0]: 1, S.rho[0]: 1, S.L: 1}
    ratios = {k: _RATIOS[k] for k, sym in (("base_mass", S.base_mass),
              ("base_inertia", S.base_inertia), ("tip_mass", S.tip_mass),
              ("tip_inertia", S.tip_inertia)) if sym != 0}
    factors, scaled_ok = [], True
    for row in rows:
        urow = [sp.expand(e.xreplace(unit)) for e in row]
        k0 = next(k for k, e in enumerate(urow) if e != 0)
        lam = sp.cancel(row[k0] / urow[k0])
        scaled_ok &= all(sp.expand(e - lam * ue) == 0 for e, ue in zip(row, urow))
        scaled_ok &= not (lam.free_symbols & ({_c, _s, _C, _S} | set(ratios.values())))
        factors.append(lam)
    U = sp.Matrix([[sp.expand(e.xreplace(unit)) for e in row] for row in rows])
    det_unit = sp.expand(U.det(method="berkowitz"))
    det = sp.Mul(*factors) * det_unit
    checks = {"each row = (factor in EI, ρ, L, βL) × its dimensionless form": bool(scaled_ok)}
    F = _normalise_sign(_primitive(_pythagoras(det_unit)))
    # the dimensionless determinant depends on u and the ratios only
    checks["determinant depends on βL and the attachment ratios only"] = F.free_symbols <= (
        {_c, _s, _C, _S, _u} | set(ratios.values()))
    # det = (non-vanishing factor) × F, the factor free of trigonometric terms
    ratio = sp.cancel(_pythagoras(det_unit) / F)
    checks["det = (power of βL, constant) × characteristic function"] = not (
        ratio.free_symbols & {_c, _s, _C, _S}) and not (ratio.free_symbols & set(ratios.values()))
    # bounded form
    hyper = sp.Poly(F, _C, _S).total_degree()
    Eh = {_C: (1 + _E**2) / (2 * _E), _S: (1 - _E**2) / (2 * _E)}
    bounded = sp.expand(sp.cancel(F.xreplace(Eh) * _E**hyper))
    back = bounded.xreplace({_E: sp.exp(-_u), _c: sp.cos(_u), _s: sp.sin(_u)})
    checks["bounded form = e^{-du} × characteristic function"] = sp.expand(sp.powsimp(sp.expand(
        (back - sp.exp(-hyper * _u) * F.xreplace(_CS_BACK)).rewrite(sp.exp)))) == 0
    text = _textbook_characteristic(base, tip)
    tb = None
    if text is not None:
        tb, zero = text
        Fz = _pythagoras(F.xreplace(zero))
        tbz = _pythagoras(tb.xreplace(zero))
        q = sp.cancel(Fz / tbz) if tbz != 0 else sp.nan
        checks["characteristic function = printed form (up to a constant)"] = bool(
            q.is_number and q != 0)
    return CharacteristicEquation(u=_u, matrix=Mx, determinant=det, expr=F, bounded=bounded,
                                  ratios=ratios, textbook=tb, checks=checks)


# ==========================================================================================
# compiled numerics of SymPy expressions (numpy, mpmath, arb)
# ==========================================================================================

from sympy.printing.pycode import PythonCodePrinter


class _ExactPrinter(PythonCodePrinter):
    """Python code in which every number is exact in the target arithmetic (mpmath, arb)."""

    def _print_Rational(self, e):
        return f"_Q({e.p}, {e.q})"

    _print_Half = _print_Rational

    def _print_Integer(self, e):
        return f"_Z({e.p})"

    def _print_Pow(self, e, rational=False):
        b, x = e.args
        if x.is_Integer:
            return f"({self._print(b)})**{int(x)}"
        if x == sp.Rational(1, 2):
            return f"_sqrt({self._print(b)})"
        return f"({self._print(b)})**({self._print(x)})"

    def _print_Function(self, e):
        return f"_{e.func.__name__}({', '.join(self._print(a) for a in e.args)})"

    def _print_Abs(self, e):
        return f"abs({self._print(e.args[0])})"


for _name in ("exp", "cos", "sin", "cosh", "sinh", "sqrt"):
    setattr(_ExactPrinter, f"_print_{_name}", _ExactPrinter._print_Function)


def _mp_namespace() -> dict:
    return {"_Q": lambda p, q: mpmath.mpf(p) / q, "_Z": mpmath.mpf, "_exp": mpmath.exp,
            "_cos": mpmath.cos, "_sin": mpmath.sin, "_cosh": mpmath.cosh,
            "_sinh": mpmath.sinh, "_sqrt": mpmath.sqrt}


def _arb_namespace() -> dict:
    import flint

    return {"_Q": lambda p, q: flint.arb(p) / q, "_Z": flint.arb, "_exp": lambda z: z.exp(),
            "_cos": lambda z: z.cos(), "_sin": lambda z: z.sin(), "_cosh": lambda z: z.cosh(),
            "_sinh": lambda z: z.sinh(), "_sqrt": lambda z: z.sqrt()}


def _compile_mp(expr, args):
    return sp.lambdify(args, expr, modules=[_mp_namespace()], printer=_ExactPrinter)


def _compile_arb(expr, args):
    return sp.lambdify(args, expr, modules=[_arb_namespace()], printer=_ExactPrinter)


# ==========================================================================================
# Part 3 — one segment in the bounded basis e^{-βs}, e^{β(s-ℓ)}, cos βs, sin βs
# ==========================================================================================

_tau = sp.Symbol("t_s", nonnegative=True)       # s/ℓ ∈ [0, 1] on a segment


def _to_Ecs(expr: sp.Expr) -> sp.Expr:
    """Write exp(k u), cos u, sin u of ``expr`` as E^{-k}, c, s (E = e^{-u})."""
    e = sp.expand(sp.expand_trig(sp.expand(expr)))

    def is_exp_u(a):
        return isinstance(a, sp.exp) and (a.args[0] / _u).is_number

    e = e.replace(is_exp_u, lambda a: _E ** sp.nsimplify(-a.args[0] / _u))
    return sp.expand(e.xreplace({sp.cos(_u): _c, sp.sin(_u): _s}))


@dataclass(frozen=True)
class _Pieces:
    """Symbolic pieces of one segment, u = βℓ, in E = e^{-u}, c = cos u, s = sin u.

    ``hat[n][k](τ)`` is the n-th derivative of basis function k divided by β^n at s = τℓ;
    ``ends[P][n][k]`` its value at τ = P ∈ {0, 1}; ``G`` maps the coefficients to
    (φ, φ'/β) at both ends, ``F`` to the end forces (φ'''/β³, −φ''/β², −φ'''/β³, φ''/β²)
    — the dynamic stiffness is EIβ³·D F G⁻¹ D, D = diag(1, 1/β, 1, 1/β).
    """

    basis: tuple
    hat: tuple
    ends: dict
    G: sp.Matrix
    F: sp.Matrix
    checks: dict


def _basis() -> tuple:
    u, t = _u, _tau
    return (sp.exp(-u * t), sp.exp(u * (t - 1)), sp.cos(u * t), sp.sin(u * t))


@functools.lru_cache(maxsize=None)
def _segment() -> _Pieces:
    u, t = _u, _tau
    basis = _basis()
    hat = tuple(tuple(sp.expand(b.diff(t, n) / u**n) for b in basis) for n in range(4))
    ends = {P: [[_to_Ecs(hat[n][k].subs(t, P)) for k in range(4)] for n in range(4)]
            for P in (0, 1)}
    G = sp.Matrix([ends[0][0], ends[0][1], ends[1][0], ends[1][1]])
    F = sp.Matrix([ends[0][3], [-a for a in ends[0][2]], [-a for a in ends[1][3]], ends[1][2]])
    checks = {
        "basis solves φ'''' = β^4 φ": all(sp.expand(b.diff(t, 4) - u**4 * b) == 0 for b in basis),
        # cosh βs = (e^u e^{β(s−ℓ)} + e^{-βs})/2, sinh βs = (e^u e^{β(s−ℓ)} − e^{-βs})/2:
        # the change of basis has determinant e^u/2 ≠ 0
        "bounded basis spans cosh, sinh, cos, sin": all(sp.expand((a - b).rewrite(sp.exp)) == 0
            for a, b in ((sp.cosh(u * t), (sp.exp(u) * basis[1] + basis[0]) / 2),
                         (sp.sinh(u * t), (sp.exp(u) * basis[1] - basis[0]) / 2))),
        # G is singular exactly at the clamped-clamped frequencies
        "det G = 2(2E − c(1 + E²)), the sign of 1 − cos u cosh u (clamped-clamped)":
            sp.expand(_pythagoras(sp.expand(G.det())) - 2 * (2 * _E - _c * (1 + _E**2))) == 0,
    }
    return _Pieces(basis, hat, ends, G, F, checks)


@functools.lru_cache(maxsize=None)
def _gram() -> sp.Matrix:
    """∫_0^1 b_k b_l dτ of the bounded basis, in E, c, s and u (checked by quadrature in
    tests/test_eigenmodes.py)."""
    basis = _basis()
    g = {(k, l): _to_Ecs(sp.expand_complex(_integral01(basis[k] * basis[l])))
         for k in range(4) for l in range(k, 4)}
    return sp.Matrix(4, 4, lambda k, l: g[min(k, l), max(k, l)])


def _integral01(expr: sp.Expr) -> sp.Expr:
    """∫_0^1 expr dτ for a sum of exponentials (trigonometric functions rewritten): each
    c·e^{λτ} integrates to c (e^λ − 1)/λ, or c for λ = 0 (checked by quadrature in
    ``_segment().checks``)."""
    e = sp.expand(sp.powsimp(sp.expand(expr.rewrite(sp.exp))))
    out = sp.Integer(0)
    for term in sp.Add.make_args(e):
        coeff, rest = term.as_independent(_tau, as_Add=False)
        rest = sp.powsimp(rest)
        if rest == 1:
            out += coeff
            continue
        if not isinstance(rest, sp.exp) or sp.expand(rest.args[0] / _tau).has(_tau):
            raise ValueError(f"not an exponential in τ: {term}")
        lam = sp.expand(rest.args[0] / _tau)
        out += coeff * (sp.exp(lam) - 1) / lam
    return out


# ==========================================================================================
# Part 4 — the numerical eigenproblem of a structure
# ==========================================================================================

def _merged(structure: Structure) -> Structure:
    """A uniform structure as one segment (joints of equal EI, ρ impose full continuity)."""
    if len(structure.segments) == 1 or not structure.uniform:
        return structure
    s0 = structure.segments[0]
    return Structure((Segment(structure.length, s0.EI, s0.rho),), structure.base, structure.tip,
                     structure.zeta, name=structure.name, unit=structure.unit)


class _Problem:
    """The eigenproblem of one structure in the frequency parameter κ = β₁L.

    Dimensionless units: lengths in L, EI in EI₁, ρ in ρ₁ (so ω̂ = κ²); segment j has
    β̂_j = κγ_j, γ_j = (ρ̂_j/EÎ_j)^{1/4}, u_j = κγ_jℓ̂_j.  The unknowns are the four
    bounded-basis coefficients of every segment; the rows are the derived conditions,
    each divided by the sum of the moduli of its coefficients (bounded entries).
    """

    def __init__(self, structure: Structure) -> None:
        self.structure = st = _merged(structure)
        self.derivation = d = _derive(st.base.kind, st.tip.kind, len(st.segments))
        S = d.symbols
        # the exact total length: the sum of the decimal segment lengths (fsum of the floats
        # may differ from it in the last bit, e.g. 0.1 + 0.2)
        L = sum((_exact(sg.length) for sg in st.segments), sp.Integer(0))
        EI1, rho1 = _exact(st.segments[0].EI), _exact(st.segments[0].rho)
        self.n = n = len(st.segments)
        self.lengths = [_exact(sg.length) / L for sg in st.segments]
        self.EI = [_exact(sg.EI) / EI1 for sg in st.segments]
        self.rho = [_exact(sg.rho) / rho1 for sg in st.segments]
        # γ_j = (ρ̂_j/EÎ_j)^{1/4} enters as a symbol, evaluated in each arithmetic
        self.gsyms = sp.symbols(f"g_0:{n}", positive=True)
        self.attach = {"base_mass": _exact(st.base.mass) / (rho1 * L),
                       "base_inertia": _exact(st.base.inertia) / (rho1 * L**3),
                       "tip_mass": _exact(st.tip.mass) / (rho1 * L),
                       "tip_inertia": _exact(st.tip.inertia) / (rho1 * L**3)}
        self.scale = (L, EI1, rho1)
        k = sp.Symbol("kappa", positive=True)
        self.kappa = k
        sub = {S.omega: k**2, S.L: 1}
        for j in range(n):
            sub[S.EI[j]] = self.EI[j]
            sub[S.rho[j]] = self.rho[j]
        for j in range(1, n):
            sub[S.joints[j]] = sum(self.lengths[:j])
        for key in self.attach:
            sym = getattr(S, key)
            if sym != 0:
                sub[sym] = self.attach[key]
        # row r: Σ over its parts (segment, end τ ∈ {0,1}) of Σ_n c_n φ^(n)/β^n, with
        # c_n = a_n β^n divided by the row's Σ_n |a_n| β^n (so |c_n| ≤ 1)
        specs, coef_exprs = [], []
        for r in d.rows:
            parts, raw, norm = [], [], sp.Integer(0)
            for side, part in (("left", r.left), ("right", r.right)):
                if part is None:
                    continue
                seg, coeffs = part
                at = 1 if (r.where == "tip"
                           or (r.where.startswith("joint") and side == "left")) else 0
                beta = k * self.gsyms[seg]
                cs = [sp.expand(a.xreplace(sub)) * beta**m_ for m_, a in enumerate(coeffs)]
                norm += sum((sp.Abs(c) for c in cs), sp.Integer(0))
                parts.append((seg, at, len(coef_exprs) + len(raw)))
                raw += cs
            coef_exprs += [sp.cancel(c / norm) for c in raw]
            specs.append(parts)
        self._specs = specs
        self.coefficients = coef_exprs
        args = (k,) + tuple(self.gsyms)
        self._coef_np = sp.lambdify(args, coef_exprs, "numpy")
        self._coef_mp = _compile_mp(coef_exprs, args)
        self._coef_arb = _compile_arb(coef_exprs, args)
        self._gamma_mp: dict[int, list] = {}

    # -- γ_j and the phases u_j/κ = γ_jℓ̂_j in each arithmetic ----------------------------
    def gamma_np(self) -> list[float]:
        return [float(mpmath.root(_mpq(r) / _mpq(e), 4)) for r, e in zip(self.rho, self.EI)]

    def gamma_mp(self) -> list:
        key = mpmath.mp.prec
        if key not in self._gamma_mp:
            self._gamma_mp[key] = [mpmath.root(_mpq(r) / _mpq(e), 4)
                                   for r, e in zip(self.rho, self.EI)]
        return self._gamma_mp[key]

    def gamma_arb(self) -> list:
        return [(_arb_const(r) / _arb_const(e)).root(4) for r, e in zip(self.rho, self.EI)]

    @property
    def total_phase(self) -> float:
        """Σ_j γ_jℓ̂_j: roots are spaced ≈ π/Σγℓ apart for high modes."""
        return float(sum(g * float(ell) for g, ell in zip(self.gamma_np(), self.lengths)))

    def _phases_mp(self, kappa):
        return [kappa * g * _mpq(ell) for g, ell in zip(self.gamma_mp(), self.lengths)]

    # -- evaluation of the boundary matrix ------------------------------------------------

    def _assemble(self, coefs, ends, zero):
        N = 4 * self.n
        A = [[zero] * N for _ in range(N)]
        for i, parts in enumerate(self._specs):
            for seg, at, off in parts:
                ev = ends[seg]
                for kk in range(4):
                    A[i][4 * seg + kk] = sum(coefs[off + m] * ev[16 * at + 4 * m + kk]
                                             for m in range(4))
        return A

    def det_np(self, kappa: np.ndarray) -> np.ndarray:
        kappa = np.asarray(kappa, dtype=float)
        g = self.gamma_np()
        coefs = [np.broadcast_to(np.asarray(c, dtype=float), kappa.shape)
                 for c in self._coef_np(kappa, *g)]
        fn = _ends_compiled("np")
        ends = []
        for gj, ell in zip(g, self.lengths):
            u = kappa * (gj * float(ell))
            ends.append([np.broadcast_to(np.asarray(v, dtype=float), kappa.shape)
                         for v in fn(np.exp(-u), np.cos(u), np.sin(u))])
        A = self._assemble(coefs, ends, np.zeros(kappa.shape))
        M = np.stack([np.stack(row, axis=-1) for row in A], axis=-2)
        return np.linalg.det(M)

    def _matrix_list_mp(self, kappa) -> list[list]:
        coefs = self._coef_mp(kappa, *self.gamma_mp())
        fn = _ends_compiled("mp")
        ends = [fn(mpmath.exp(-u), mpmath.cos(u), mpmath.sin(u)) for u in self._phases_mp(kappa)]
        return self._assemble(coefs, ends, mpmath.mpf(0))

    def matrix_mp(self, kappa) -> mpmath.matrix:
        return mpmath.matrix(self._matrix_list_mp(kappa))

    def det_mp(self, kappa) -> mpmath.mpf:
        return _det_list(self._matrix_list_mp(kappa))

    def matrix_arb(self, kappa):
        import flint

        g = self.gamma_arb()
        coefs = self._coef_arb(kappa, *g)
        fn = _ends_compiled("arb")
        ends = []
        for gj, ell in zip(g, self.lengths):
            u = kappa * gj * _arb_const(ell)
            ends.append(fn((-u).exp(), u.cos(), u.sin()))
        return flint.arb_mat(self._assemble(coefs, ends, flint.arb(0)))

    def det_arb(self, kappa):
        return self.matrix_arb(kappa).det()

    # -- Wittrick–Williams count ----------------------------------------------------------
    def count_below(self, kappa, prec: int = 128) -> int | None:
        """Natural frequencies (rigid included) with κ_i < ``kappa``, or None if undecided.

        N(ω) = J₀ + s{K(ω)} (Wittrick & Williams 1971): J₀ counts the clamped–clamped
        frequencies of the segments below ω, s{K} the negative eigenvalues of the dynamic
        stiffness matrix (negative pivots of its LDLᵀ factorisation, Sylvester's law of
        inertia).  Every quantity is a ball; None when a pivot or a sign cannot be decided
        at ``prec``.
        """
        import flint

        with flint.ctx.workprec(prec):
            k = flint.arb(kappa) if not isinstance(kappa, flint.arb) else kappa
            Gf, Ff = _segment_numeric_arb()
            nodes = self.n + 1
            K = [[flint.arb(0)] * (2 * nodes) for _ in range(2 * nodes)]
            J0 = 0
            gam = self.gamma_arb()
            for j in range(self.n):
                u = k * gam[j] * _arb_const(self.lengths[j])
                E, c, s = (-u).exp(), u.cos(), u.sin()
                # clamped-clamped count: i = floor(u/π), J0 = i − (1 − (−1)^i sg(1 − cos cosh))/2
                q = u / flint.arb.pi()
                i = q.floor().unique_fmpz()
                if i is None or (q - int(i)).contains(0):
                    return None
                i = int(i)
                sg_val = 2 * E - c * (1 + E * E)      # ∝ 1 − cos u cosh u, positive factor
                if sg_val.contains(0):
                    return None
                sg = 1 if sg_val > 0 else -1
                J0 += i - (1 - (-1) ** i * sg) // 2
                Gm = flint.arb_mat(Gf(E, c, s))
                Fm = flint.arb_mat(Ff(E, c, s))
                try:
                    Kt = Fm * Gm.inv()       # F G⁻¹ (symmetric up to rounding)
                except ZeroDivisionError:
                    return None
                g = gam[j]
                w = _arb_const(self.EI[j]) * g**3
                dsc = [1, 1 / g, 1, 1 / g]
                idx = [2 * j, 2 * j + 1, 2 * j + 2, 2 * j + 3]
                for a in range(4):
                    for b in range(4):
                        K[idx[a]][idx[b]] += w * dsc[a] * dsc[b] * Kt[a, b]
            # attachments at the ends (scaled: −m̂κ on w, −Ĵκ³ on θ/κ)
            for key, dof in (("base_mass", 0), ("base_inertia", 1), ("tip_mass", 2 * self.n),
                             ("tip_inertia", 2 * self.n + 1)):
                val = self.attach[key]
                if val != 0:
                    K[dof][dof] -= _arb_const(val) * (k if dof % 2 == 0 else k**3)
            keep = list(range(2 * nodes))
            drop = set()
            for kind, (dw, dt) in ((self.structure.base.kind, (0, 1)),
                                   (self.structure.tip.kind, (2 * self.n, 2 * self.n + 1))):
                if kind == "clamped":
                    drop |= {dw, dt}
                elif kind in ("pinned", "hub"):
                    drop.add(dw)
                elif kind in ("sliding", "translating"):
                    drop.add(dt)
            keep = [a for a in keep if a not in drop]
            A = [[K[a][b] for b in keep] for a in keep]
            neg = 0
            m = len(A)
            for p in range(m):
                piv = A[p][p]
                if piv.contains(0):
                    return None
                if piv < 0:
                    neg += 1
                for i2 in range(p + 1, m):
                    f = A[i2][p] / piv
                    for j2 in range(p + 1, m):
                        A[i2][j2] = A[i2][j2] - f * A[p][j2]
            return J0 + neg


def _det_list(A: list[list]) -> Any:
    """Determinant by Gaussian elimination with partial pivoting (small dense matrices)."""
    n = len(A)
    A = [row[:] for row in A]
    det = 1
    for k in range(n):
        p = max(range(k, n), key=lambda r: abs(A[r][k]))
        if A[p][k] == 0:
            return A[p][k] * 0
        if p != k:
            A[k], A[p] = A[p], A[k]
            det = -det
        piv = A[k][k]
        det = det * piv
        for r in range(k + 1, n):
            f = A[r][k] / piv
            if f:
                Ar, Ak = A[r], A[k]
                for c in range(k + 1, n):
                    Ar[c] -= f * Ak[c]
    return det


@functools.lru_cache(maxsize=None)
def _segment_numeric_arb():
    P = _segment()
    Gf = _compile_arb([list(r) for r in P.G.tolist()], (_E, _c, _s))
    Ff = _compile_arb([list(r) for r in P.F.tolist()], (_E, _c, _s))
    return Gf, Ff


def _arb_const(p):
    import flint

    if isinstance(p, (int,)):
        return flint.arb(p)
    p = sp.sympify(p)
    if p.is_Rational:
        return flint.arb(p.p) / p.q
    return _compile_arb(p, ())()


# -- locating, polishing and certifying the roots --------------------------------------------

def _bracket_roots(P: _Problem, lo: float, hi: float, h: float) -> list[tuple[float, float]]:
    """Sign changes of the float64 boundary determinant on a grid of step ≤ h in (lo, hi]."""
    n = max(int(math.ceil((hi - lo) / h)), 1)
    grid = np.linspace(lo, hi, n + 1)
    d = P.det_np(grid)
    out = []
    for a, b, fa, fb in zip(grid[:-1], grid[1:], d[:-1], d[1:]):
        if fa == 0:
            out.append((a - h * 1e-3, a + h * 1e-3))
        elif fa * fb < 0:
            out.append((a, b))
    return out


def _polish(P: _Problem, a, b, dps: int):
    """The root of the boundary determinant in [a, b] (a sign change) to ``dps`` digits.

    Anderson–Björck's variant of regula falsi (superlinear, the bracket always holds a sign
    change) until the bracket is narrower than 10^-(dps+3) relative; bisection steps if it
    stalls.  The result is certified afterwards (:func:`_certify`), so this only has to be
    accurate, not rigorous.
    """
    with mpmath.workdps(dps + 10):
        a, b = mpmath.mpf(a), mpmath.mpf(b)
        fa, fb = P.det_mp(a), P.det_mp(b)
        if fa == 0:
            return a
        if fb == 0:
            return b
        if fa * fb > 0:
            raise CertificationError(f"no sign change of the boundary determinant on [{a}, {b}]")
        tol = mpmath.mpf(10) ** (-dps - 3)
        for it in range(300):
            if abs(b - a) <= tol * abs(b):
                break
            if it % 12 == 11:                       # a bisection now and then: never stalls
                c = (a + b) / 2
            else:
                c = b - fb * (b - a) / (fb - fa)
            fc = P.det_mp(c)
            if fc == 0:
                return c
            if fc * fb < 0:
                a, fa = b, fb
            else:
                m = 1 - fc / fb
                fa = fa * m if m > 0 else fa / 2
            b, fb = c, fc
        return (a + b) / 2


def _certify(P: _Problem, kappa, bits: int):
    """A ball [κ(1 − 2^-bits), κ(1 + 2^-bits)] on which the boundary determinant changes sign."""
    import flint

    for work in (bits + 40, 2 * bits + 60, 4 * bits + 120):
        with flint.ctx.workprec(work):
            mid = _arb_from_mp(kappa)
            r = mid * flint.arb(2) ** (-bits)
            lo, hi = mid - r, mid + r
            dlo, dhi = P.det_arb(lo), P.det_arb(hi)
            if dlo.contains(0) or dhi.contains(0):
                continue
            if (dlo > 0) == (dhi > 0):
                raise CertificationError(f"no sign change around κ = {mpmath.nstr(kappa, 20)}")
            return mid + flint.arb(0, r.mid())
    raise CertificationError(f"could not certify κ = {mpmath.nstr(kappa, 20)} at {bits} bits")


def _certified_count(P: _Problem, kappa: float) -> int:
    """The Wittrick–Williams count at κ, raising precision (64 → 512 bits) until decided."""
    for prec in (64, 128, 256, 512):
        n = P.count_below(_arb_from_mp(kappa), prec)
        if n is not None:
            return n
    raise CertificationError(f"Wittrick–Williams count undecided at κ = {kappa}")


def _count_at_gap(P: _Problem, a: float, b: float) -> tuple[float, int]:
    """A point of (a, b), near its middle, where the count can be decided, and the count."""
    for frac in (0.5, 0.4, 0.6, 0.3, 0.7, 0.45, 0.55, 0.2, 0.8):
        x = a + frac * (b - a)
        try:
            return x, _certified_count(P, x)
        except CertificationError:
            continue
    raise CertificationError(f"Wittrick–Williams count undecided on ({a}, {b})")


def _count_near(P: _Problem, x: float, step: float) -> tuple[float, int]:
    """The count at x, or at a point moved by a few ``step`` if it is undecided at x."""
    for k in (0, 1, -1, 2, -2, 3, -3):
        try:
            y = x + k * step
            return y, _certified_count(P, y)
        except CertificationError:
            continue
    raise CertificationError(f"Wittrick–Williams count undecided near κ = {x}")


@functools.lru_cache(maxsize=64)
def _isolated(structure: Structure, count: int):
    """Brackets of the first ``count`` + 1 flexible roots and the counts separating them.

    Returns (brackets, separators).  Separator k = (κ_k, N(κ_k)), k = 0 … count, with
    N(κ_k) = R + k certified natural frequencies below κ_k (R rigid-body modes) and
    bracket k (1-based) between κ_{k−1} and κ_k, so bracket k holds exactly the k-th
    flexible root.  The float64 scan proposes the brackets; the counts decide: where a
    count exceeds R + k a root hides in a scan cell (rescanned finer), where it falls
    short a sign change was float64 noise (dropped).
    """
    P = _problem(structure)
    R = structure.rigid_body_modes
    total = P.total_phase
    h = math.pi / (8 * total)           # ≥ 8 grid points per asymptotic root spacing
    hi, n_hi = _count_near(P, (count + R + 3) * math.pi / total, h / 7)
    while n_hi < R + count + 1:
        hi, n_hi = _count_near(P, hi * 1.25, h / 7)
    lo, n_lo = _count_near(P, h / 64, h / 1024)
    for _ in range(24):
        if n_lo == R:
            break
        lo, n_lo = _count_near(P, lo / 16, lo / 1024)
    else:
        raise CertificationError(f"more than {R} natural frequencies below κ = {lo:g}")
    brackets = _bracket_roots(P, lo, hi, h)
    for _attempt in range(64):
        seps = [(lo, n_lo)]
        for k in range(1, len(brackets)):
            a, b = brackets[k - 1][1], brackets[k][0]
            seps.append(_count_at_gap(P, a, b) if b > a
                        else _count_near(P, a, (a - brackets[k - 1][0]) / 64))
        seps.append((hi, n_hi))
        bad = next((k for k, (_x, n) in enumerate(seps) if n != R + k), None)
        if bad is None:
            break
        a, b = seps[bad - 1][0], seps[bad][0]
        inside = [br for br in brackets if a < br[0] and br[1] < b]
        rest = [br for br in brackets if not (a < br[0] and br[1] < b)]
        if seps[bad][1] < R + bad:       # a sign change without a natural frequency: noise
            if not inside:
                raise CertificationError(f"the counts disagree with the scan near κ = {b:g}")
            brackets = sorted(rest + inside[1:])
            continue
        step = max((b - a) / 256, (b - a) * 1e-12)
        if inside and all(br[1] - br[0] < 1e-9 * b for br in inside):
            raise CertificationError(f"a repeated (or nearly repeated) natural frequency near "
                                     f"κ = {b:g}: the sign changes cannot separate it")
        brackets = sorted(rest + _bracket_roots(P, a, b, step / (16 ** (_attempt % 4))))
    else:
        raise CertificationError("could not isolate the roots")
    if len(brackets) < count + 1:
        raise CertificationError("fewer roots than the counts require")  # pragma: no cover
    return tuple(_narrow(P, brackets[:count + 1])), tuple(seps[:count + 1])


def _narrow(P: _Problem, brackets) -> list[tuple[float, float]]:
    """Bisect every bracket 36 times at once in float64 (vectorised), then widen the result
    by 10⁻¹⁰ relative: a bracket for the mpmath polish that it checks before use."""
    a = np.array([br[0] for br in brackets], dtype=float)
    b = np.array([br[1] for br in brackets], dtype=float)
    fa = P.det_np(a)
    for _ in range(36):
        m = 0.5 * (a + b)
        fm = P.det_np(m)
        left = np.sign(fm) == np.sign(fa)
        a = np.where(left, m, a)
        fa = np.where(left, fm, fa)
        b = np.where(left, b, m)
    mid = 0.5 * (a + b)
    w = np.maximum(1e-10 * mid, b - a)
    return [(float(lo), float(hi), float(m - ww), float(m + ww))
            for (lo, hi), m, ww in zip(brackets, mid, w)]


@functools.lru_cache(maxsize=64)
def _problem(structure: Structure) -> _Problem:
    return _Problem(structure)


# ==========================================================================================
# Part 5 — mode shapes, normalised in the mass inner product
# ==========================================================================================

# n-th derivative / β^n of (e^{-a}, e^{a-u}, cos a, sin a): signs and which function
_HAT_COS = [(1, "cos"), (-1, "sin"), (-1, "cos"), (1, "sin")]     # cos(a + nπ/2)
_HAT_SIN = [(1, "sin"), (1, "cos"), (-1, "sin"), (-1, "cos")]     # sin(a + nπ/2)


def _dd(value) -> tuple[float, float]:
    """An mpmath number as a double-double (hi, lo)."""
    hi = float(value)
    with mpmath.workprec(160):
        lo = float(mpmath.mpf(value) - hi)
    return hi, lo


@functools.lru_cache(maxsize=None)
def _hat_compiled(kind: str):
    P = _segment()
    flat = [P.hat[n][k] for n in range(4) for k in range(4)]
    return (_compile_mp if kind == "mp" else _compile_arb)(flat, (_u, _tau))


@functools.lru_cache(maxsize=None)
def _gram_compiled(kind: str):
    return (_compile_mp if kind == "mp" else _compile_arb)(list(_gram()), (_E, _c, _s, _u))


class ModeShape:
    """One mode shape φ(x) of a structure, normalised: ⟨φ, φ⟩_M = Σ_j ρ_j ℓ_j.

    The mass inner product is the configuration's (``ConfigurationDerivation.mass_operator``):
    ∫ρφ² dx over the segments plus m φ² and J φ'² of the attachments at the ends (J_h φ'(0)²
    for a hub, M φ(0)² for a translating base).  With this normalisation φ is
    dimensionless and the modal mass is the segments' mass, so for the uniform clamped–free
    beam (1/L)∫φ² dx = 1 as (2.17) of [Thesis]_.  Sign: the first non-zero of φ(0),
    φ'(0), φ''(0) allowed by the base (clamped: φ''(0); pinned, hub: φ'(0); otherwise φ(0))
    is positive — (2.17)'s choice for the clamped–free beam.

    Call it for float64 values (``derivative`` = 0…3 gives φ', φ'', φ''' in the structure's
    units); :meth:`mp` and :meth:`ball` evaluate at any precision.

    Examples
    --------
    The tip-mass beam's first mode: the three evaluations agree, the ball encloses the
    40-digit value, and the mode satisfies the tip condition EIφ'''(L) = −mω²φ(L)
    (m = 0.5, EI = 1) that :func:`derive_configuration` derived:

    >>> import flint
    >>> from flexsym.structure import preset
    >>> m = natural_modes(preset("cantilever-tip-mass"), 2, digits=30)
    >>> phi = m.shape(1)
    >>> abs(phi(0.6) - float(phi.mp(0.6))) < 1e-15
    True
    >>> with flint.ctx.workprec(140):
    ...     inside = phi.ball(0.6).contains(flint.arb(mpmath.nstr(phi.mp(0.6, digits=40), 40)))
    >>> bool(inside)
    True
    >>> with mpmath.workdps(30):
    ...     r = phi.mp(1, 3) + mpmath.mpf("0.5") * m.omega[0] ** 2 * phi.mp(1)
    >>> abs(r) < 1e-25
    True
    """

    def __init__(self, modes: "NaturalModes", i: int, rigid: bool = False) -> None:
        self._modes = modes
        self.i = i
        self.rigid = rigid
        st = modes._problem.structure
        self._L = st.length
        self._joints = np.array(st.joints)
        self._X_exact = [sum(modes._problem.lengths[:j]) for j in range(modes._problem.n + 1)]
        # the joints as double-doubles of their exact (decimal) positions, for the float64
        # local coordinates: s = (x − X_hi) − X_lo, x − X_hi exact (Sterbenz) near the joint
        Lx = modes._problem.scale[0]
        with mpmath.workprec(160):
            self._X_dd = [_dd(_mpq(X * Lx)) for X in self._X_exact]
        if rigid:
            self.kL = mpmath.mpf(0)
            self.omega = mpmath.mpf(0)
        else:
            self.kL = modes.kL[i - 1]
            self.omega = modes.omega[i - 1]

    def __repr__(self) -> str:
        what = (f"rigid-body mode {self.i}" if self.rigid
                else f"mode {self.i}, βL = {mpmath.nstr(self.kL, 12)}")
        return f"<ModeShape {what} of {self._modes.structure.name!r}>"

    # -- float64 --------------------------------------------------------------------------
    def __call__(self, x, derivative: int = 0):
        """φ^(derivative)(x) in float64 (absolute error ~1e-15·max ``|φ|`` for every mode).

        Parameters
        ----------
        x : float or array_like
            Positions in [0, L] (the structure's length unit).
        derivative : int
            0 … 3.

        Returns
        -------
        float or numpy.ndarray
        """
        n = _validate.integer(derivative, "derivative", 0, 3)
        xa = _validate.positions(x, self._L)
        out = np.empty(xa.shape, dtype=float)
        flat_x, flat_o = xa.ravel(), out.reshape(-1)
        if self.rigid:
            poly = self._modes._rigid_float(self.i)
            for j, (a, b) in enumerate(zip(self._joints[:-1], self._joints[1:])):
                last = j == len(self._joints) - 2
                sel = (flat_x >= a) & ((flat_x <= b) if last else (flat_x < b))
                flat_o[sel] = poly(j, flat_x[sel] - a, n)
            return float(out) if np.ndim(x) == 0 else out
        coef, beta = self._modes._float_data(self.i)
        last = len(self._joints) - 2
        for j, (a, b) in enumerate(zip(self._joints[:-1], self._joints[1:])):
            sel = (flat_x >= a) & ((flat_x <= b) if j == last else (flat_x < b))
            if not sel.any():
                continue
            xs = flat_x[sel]
            (xl_h, xl_l), (xr_h, xr_l) = self._X_dd[j], self._X_dd[j + 1]
            s = xs - xl_h                  # distance to the left joint: s − xl_l, the low
            r = (xr_h - xs) + xr_l         # part carried below; distance to the right joint
            bh, bl = beta[j]
            p, e = _two_prod(bh, s)
            e = e + bl * s - bh * xl_l
            cp, sp_ = np.cos(p), np.sin(p)
            ca, sa = cp - sp_ * e, sp_ + cp * e         # cos, sin of a = β s (double-double)
            Ea = np.exp(-(p + e))
            Eau = np.exp(-(bh * r) - bl * r)
            trig = {"cos": ca, "sin": sa}
            c = coef[j]
            val = (c[0] * (-1) ** n * Ea + c[1] * Eau
                   + c[2] * _HAT_COS[n][0] * trig[_HAT_COS[n][1]]
                   + c[3] * _HAT_SIN[n][0] * trig[_HAT_SIN[n][1]])
            flat_o[sel] = val * (bh + bl) ** n
        return float(out) if np.ndim(x) == 0 else out

    # -- mpmath ---------------------------------------------------------------------------
    def mp(self, x, derivative: int = 0, digits: int | None = None) -> mpmath.mpf:
        """φ^(derivative)(x) in mpmath, correct to about ``digits`` significant digits.

        Parameters
        ----------
        x : number or str
            A position in [0, L], taken exactly (a string at the working precision).
        derivative : int
            0 … 3.
        digits : int, optional
            Default: the digits of :func:`natural_modes`.

        Returns
        -------
        mpmath.mpf
        """
        n = _validate.integer(derivative, "derivative", 0, 3)
        digits = self._modes.digits if digits is None else _validate.digits(digits)
        with mpmath.workdps(digits + 15):
            xm = mpmath.mpf(x)
            Lm = _mpq(self._modes._problem.scale[0])
            if not 0 <= xm <= Lm:
                raise ValueError(f"x must lie in [0, L] = [0, {self._L}], got {x!r}")
            xh = xm / Lm
            j = self._segment_of(xh)
            t = (xh - self._X_mp(j)) / self._ell_mp(j)
            if self.rigid:
                val = self._modes._rigid_mp(self.i, j, t, n)
            else:
                coeffs, betas = self._modes._mp_data(self.i, digits + 15)
                u = betas[j] * self._ell_mp(j)
                hat = _hat_compiled("mp")(u, t)
                val = sum(coeffs[j][k] * hat[4 * n + k] for k in range(4)) * betas[j] ** n
            val = val / Lm ** n
        with mpmath.workdps(digits):
            return +val

    def _segment_of(self, xh) -> int:
        X = self._X_exact
        for j in range(len(X) - 1):
            if xh <= mpmath.mpf(X[j + 1].p) / X[j + 1].q:
                return j
        return len(X) - 2

    def _X_mp(self, j):
        X = sp.Rational(self._X_exact[j])
        return mpmath.mpf(X.p) / X.q

    def _ell_mp(self, j):
        ell = self._modes._problem.lengths[j]
        return mpmath.mpf(ell.p) / ell.q

    # -- arb ------------------------------------------------------------------------------
    def ball(self, x, derivative: int = 0, prec: int | None = None):
        """φ^(derivative)(x) as a python-flint ball enclosing the exact value.

        Parameters
        ----------
        x : float, int, str or flint.arb
            A position in [0, L] (a float at its exact binary value).
        derivative : int
            0 … 3.
        prec : int, optional
            Working precision in bits (default from the digits of :func:`natural_modes`).

        Returns
        -------
        flint.arb
        """
        import flint

        n = _validate.integer(derivative, "derivative", 0, 3)
        prec = self._modes._bits + 20 if prec is None else _validate.prec(prec, minimum=16)
        with flint.ctx.workprec(prec):
            xa = x if isinstance(x, flint.arb) else flint.arb(x)
            La = _arb_const(self._modes._problem.scale[0])
            if xa < 0 or xa > La:
                raise ValueError(f"x must lie in [0, L] = [0, {self._L}], got {x!r}")
            xh = xa / La
            X = self._X_exact
            j = len(X) - 2
            for jj in range(len(X) - 1):
                if xh <= _arb_const(X[jj + 1]):
                    j = jj
                    break
            t = (xh - _arb_const(X[j])) / _arb_const(self._modes._problem.lengths[j])
            if self.rigid:
                val = self._modes._rigid_arb(self.i, j, t, n)
            else:
                coeffs, betas = self._modes._arb_data(self.i, prec)
                u = betas[j] * _arb_const(self._modes._problem.lengths[j])
                hat = _hat_compiled("arb")(u, t)
                val = sum((coeffs[j][k] * hat[4 * n + k] for k in range(4)), flint.arb(0))
                val = val * betas[j] ** n
            return val / La ** n


@functools.lru_cache(maxsize=None)
def _ends_compiled(kind: str):
    P = _segment()
    flat = [P.ends[at][n][k] for at in (0, 1) for n in range(4) for k in range(4)]
    if kind == "np":
        return sp.lambdify((_E, _c, _s), flat, "numpy")
    return (_compile_mp if kind == "mp" else _compile_arb)(flat, (_E, _c, _s))


def _end_value(ends, at: int, n: int, coeffs) -> Any:
    return sum(coeffs[k] * ends[16 * at + 4 * n + k] for k in range(4))


_SIGN_ORDER = {"clamped": (2, 3), "pinned": (1, 3), "hub": (1, 3), "sliding": (0, 2),
               "translating": (0, 2), "free": (0, 1)}


class NaturalModes:
    """The natural modes of a structure: certified frequencies and normalised mode shapes.

    Built by :func:`natural_modes`.  Flexible modes are numbered from 1; the rigid-body
    modes (ω = 0) are counted in ``rigid_body_modes`` and available as
    :meth:`rigid_shape`.

    Attributes
    ----------
    structure : Structure
    count, digits : int
    rigid_body_modes : int
        Proved three ways: the null space of the ω = 0 problem, ``Structure.rigid_body_modes``
        and the Wittrick–Williams count just above ω = 0.
    kL : tuple of mpmath.mpf
        κ_i = β_iL (β of the first segment, L the total length), ``digits`` digits.
    kL_arb : tuple of flint.arb
        Enclosures of κ_i: the boundary determinant changes sign on each ball, and the
        Wittrick–Williams counts (``separators``) put exactly one natural frequency
        between consecutive separators, so the ball holds the i-th one.
    omega, omega_arb : tuple
        ω_i = κ_i²(EI₁/ρ₁)^{1/2}/L² (rad per time unit of EI and ρ), mpmath and arb.
    separators : tuple of (float, int)
        (κ_k, N_k), k = 0 … count: N_k natural frequencies (rigid included) lie below κ_k
        (Wittrick–Williams, certified), N_k = R + k; κ_{i−1} < κ_i < κ_i' … so no mode is
        skipped up to κ_count.
    modal_mass : float
        ⟨φ_i, φ_i⟩_M of every mode shape: the segments' mass Σρ_jℓ_j.

    Examples
    --------
    A two-segment cantilever: exactly one root between consecutive separators (the
    Wittrick–Williams counts N_k = k), and the float64 shapes are orthonormal in
    ∫ρφ_iφ_j dx (Gauss–Legendre on each segment):

    >>> import numpy as np
    >>> from flexsym.structure import End, Segment, Structure
    >>> s = Structure([Segment(0.5, 2.0, 1.0), Segment(0.5, 1.0, 0.5)], End("clamped"),
    ...               End("free"))
    >>> m = natural_modes(s, 3)
    >>> [n for _k, n in m.separators]
    [0, 1, 2, 3]
    >>> all(a < r < b for r, (a, _), (b, _) in zip(m.kL, m.separators, m.separators[1:]))
    True
    >>> t, w = np.polynomial.legendre.leggauss(40)
    >>> G = 0
    >>> for a, rho in ((0.0, 1.0), (0.5, 0.5)):
    ...     V = np.array([m.shape(i)(a + 0.25 * (t + 1)) for i in (1, 2, 3)])
    ...     G = G + rho * 0.25 * (V * w) @ V.T
    >>> bool(np.allclose(G, m.modal_mass * np.eye(3), rtol=0, atol=1e-12)), m.modal_mass
    (True, 0.75)
    """

    def __init__(self, structure: Structure, count: int, digits: int) -> None:
        import flint

        self.structure = structure
        self.count = count
        self.digits = digits
        self._problem = P = _problem(structure)
        self._bits = int(math.ceil(digits * math.log2(10))) + 4
        brackets, seps = _isolated(_merged(structure), count)
        self._brackets = brackets
        self.separators = tuple((float(a), int(b)) for a, b in seps[:count + 1])
        self._roots: dict[tuple[int, int], mpmath.mpf] = {}
        self._balls: dict[tuple[int, int], Any] = {}
        kL, balls = [], []
        for i in range(1, count + 1):
            r = self._root(i, digits + 10)
            kL.append(r)
            balls.append(self._ball(i, self._bits))
        with mpmath.workdps(digits):
            self.kL = tuple(+r for r in kL)
        self.kL_arb = tuple(balls)
        L, EI1, rho1 = P.scale
        with mpmath.workdps(digits + 10):
            fac = mpmath.sqrt(_mpq(EI1) / _mpq(rho1)) / _mpq(L) ** 2
            om = [r**2 * fac for r in kL]
        with mpmath.workdps(digits):
            self.omega = tuple(+w for w in om)
        with flint.ctx.workprec(self._bits + 20):
            fa = (_arb_const(EI1) / _arb_const(rho1)).sqrt() / _arb_const(L) ** 2
            self.omega_arb = tuple(b**2 * fa for b in balls)
        self.modal_mass = float(sum(_exact(s.rho) * _exact(s.length) for s in structure.segments))
        self._rigid = _rigid_modes(P)
        self.rigid_body_modes = len(self._rigid)
        R = structure.rigid_body_modes
        if self.rigid_body_modes != R or self.separators[0][1] != R:
            raise CertificationError(f"rigid-body modes: null space {self.rigid_body_modes}, "
                                     f"Structure says {R}, count above ω = 0 says "
                                     f"{self.separators[0][1]}")
        self._float_cache: dict[int, Any] = {}
        self._mp_cache: dict[tuple[int, int], Any] = {}
        self._arb_cache: dict[tuple[int, int], Any] = {}

    def __repr__(self) -> str:
        return (f"<NaturalModes of {self.structure.name!r}: {self.count} flexible, "
                f"{self.rigid_body_modes} rigid, {self.digits} digits>")

    # -- roots ----------------------------------------------------------------------------
    def _root(self, i: int, dps: int):
        key = (i, dps)
        if key not in self._roots:
            better = [r for (j, d), r in self._roots.items() if j == i and d >= dps]
            if better:
                self._roots[key] = better[0]
            else:
                a, b, na, nb = self._brackets[i - 1]
                try:          # the narrowed float64 bracket, if it holds the sign change
                    self._roots[key] = _polish(self._problem, na, nb, dps)
                except CertificationError:
                    self._roots[key] = _polish(self._problem, a, b, dps)
        return self._roots[key]

    def _ball(self, i: int, bits: int):
        key = (i, bits)
        if key not in self._balls:
            seps = self.separators
            r = self._root(i, int(bits * 0.30103) + 8)
            ball = _certify(self._problem, r, bits)
            # the ball lies between the separators around mode i (exactly one root there)
            lo, hi = seps[i - 1][0], seps[i][0]
            if not (ball > _arb_from_mp(mpmath.mpf(lo)) and ball < _arb_from_mp(mpmath.mpf(hi))):
                raise CertificationError(f"mode {i}: the certified root is not between the "
                                         "Wittrick–Williams separators")
            self._balls[key] = ball
        return self._balls[key]

    def omega_ball(self, i: int, prec: int):
        """ω_i as a python-flint ball at ``prec`` bits (β_iL re-certified at that precision).

        ``omega_arb`` holds the enclosures at the precision of ``digits``; a certificate that
        doubles its precision (the zeros of :mod:`flexsym.family`) needs them tighter.

        Parameters
        ----------
        i : int
            Flexible mode, 1 … count.
        prec : int
            Working precision in bits.

        Returns
        -------
        flint.arb

        Examples
        --------
        >>> from flexsym.structure import preset
        >>> m = natural_modes(preset("free-free"), 1)
        >>> w = m.omega_ball(1, 200)
        >>> bool(w.contains(m.omega_arb[0].mid()) or m.omega_arb[0].overlaps(w)), w.rad() < 1e-55
        (True, True)
        """
        import flint

        i = _validate.integer(i, "i", 1, self.count)
        prec = _validate.prec(prec, minimum=16)
        kappa = self._ball(i, prec)
        L, EI1, rho1 = self._problem.scale
        with flint.ctx.workprec(prec + 20):
            return kappa**2 * (_arb_const(EI1) / _arb_const(rho1)).sqrt() / _arb_const(L) ** 2

    # -- shapes ---------------------------------------------------------------------------
    def shape(self, i: int) -> ModeShape:
        """The mode shape of flexible mode ``i`` (1 … count).

        Parameters
        ----------
        i : int

        Returns
        -------
        ModeShape
        """
        i = _validate.integer(i, "i", 1, self.count)
        return ModeShape(self, i)

    def rigid_shape(self, k: int) -> ModeShape:
        """Rigid-body mode ``k`` (1 … rigid_body_modes), normalised and orthogonal.

        Parameters
        ----------
        k : int

        Returns
        -------
        ModeShape
        """
        if self.rigid_body_modes == 0:
            raise ValueError("this structure has no rigid-body mode")
        k = _validate.integer(k, "k", 1, self.rigid_body_modes)
        return ModeShape(self, k, rigid=True)

    def _mp_data(self, i: int, dps: int):
        key = (i, dps)
        if key in self._mp_cache:
            return self._mp_cache[key]
        P = self._problem
        with mpmath.workdps(dps + 10):
            kappa = self._root(i, dps + 10)
            A = P.matrix_mp(kappa)
            U, _sv, V = mpmath.svd_r(A)
            N = A.rows
            vec = [V[N - 1, k] for k in range(N)]
            left = [U[k, N - 1] for k in range(N)]
            coeffs = [vec[4 * j:4 * j + 4] for j in range(P.n)]
            betas = [kappa * g for g in P.gamma_mp()]
            coeffs = _normalise_mp(P, coeffs, betas)
            out = (coeffs, betas)
            self._mp_cache[key] = out
            self._pivots = (max(range(N), key=lambda k: abs(vec[k])),
                            max(range(N), key=lambda k: abs(left[k])))
        return out

    def _float_data(self, i: int):
        if i not in self._float_cache:
            coeffs, betas = self._mp_data(i, 30)
            L = _mpq(self._problem.scale[0])
            with mpmath.workdps(40):
                beta = [_dd(b / L) for b in betas]
            c = [np.array([float(v) for v in cj]) for cj in coeffs]
            self._float_cache[i] = (c, beta)
        return self._float_cache[i]

    def _arb_data(self, i: int, prec: int):
        import flint

        key = (i, prec)
        if key in self._arb_cache:
            return self._arb_cache[key]
        P = self._problem
        self._mp_data(i, int(prec * 0.30103) + 10)
        p, q = self._pivots
        kappa = self._ball(i, max(prec - 10, 16))
        with flint.ctx.workprec(prec + 30):
            A = P.matrix_arb(kappa)
            N = A.nrows()
            rows = [r for r in range(N) if r != q]
            cols = [c for c in range(N) if c != p]
            Ared = flint.arb_mat([[A[r, c] for c in cols] for r in rows])
            rhs = flint.arb_mat([[-A[r, p]] for r in rows])
            try:
                sol = Ared.solve(rhs)
            except ZeroDivisionError:
                raise CertificationError(f"mode {i}: the reduced boundary system is not "
                                         "certifiably regular") from None
            vec = [flint.arb(0)] * N
            vec[p] = flint.arb(1)
            for k, c in enumerate(cols):
                vec[c] = sol[k, 0]
            coeffs = [vec[4 * j:4 * j + 4] for j in range(P.n)]
            betas = [kappa * g for g in P.gamma_arb()]
            coeffs = _normalise_arb(P, coeffs, betas)
        self._arb_cache[key] = (coeffs, betas)
        return coeffs, betas

    # -- rigid-body modes -----------------------------------------------------------------
    # compiled once per mode (lambdify costs ~5 ms; a sweep of a structure with a rigid
    # body evaluates the shapes thousands of times)
    def _rigid_float(self, k: int):
        key = ("rigid-float", k)
        if key in self._float_cache:
            return self._float_cache[key]
        polys, q = self._rigid[k - 1]
        scale = math.sqrt(q.p / q.q) if max(q.p, q.q) < 2**1000 else float(mpmath.sqrt(_mpq(q)))
        L = self._problem.structure.length
        fns = [[sp.lambdify(_tau, sp.diff(pj, _tau, n) / (float(self._problem.lengths[j]) * L) ** n,
                            "numpy") for n in range(4)] for j, pj in enumerate(polys)]

        def ev(j, s, n):
            t = s / (float(self._problem.lengths[j]) * L)
            return np.broadcast_to(scale * np.asarray(fns[j][n](t), dtype=float), np.shape(s))
        self._float_cache[key] = ev
        return ev

    def _rigid_compiled(self, kind: str, k: int, j: int, n: int):
        key = ("rigid-" + kind, k, j, n)
        cache = self._mp_cache if kind == "mp" else self._arb_cache
        if key not in cache:
            polys, q = self._rigid[k - 1]
            e = sp.diff(polys[j], _tau, n) / self._problem.lengths[j] ** n
            g = (_compile_mp if kind == "mp" else _compile_arb)(e, (_tau,))
            if kind == "mp":
                def f(t, g=g, q=q):
                    return mpmath.sqrt(_mpq(q)) * g(t)
            else:
                def f(t, g=g, q=q):
                    import flint

                    return (flint.arb(q.p) / q.q).sqrt() * g(t)
            cache[key] = f
        return cache[key]

    def _rigid_mp(self, k: int, j: int, t, n: int):
        return self._rigid_compiled("mp", k, j, n)(t)

    def _rigid_arb(self, k: int, j: int, t, n: int):
        return self._rigid_compiled("arb", k, j, n)(t)


def _mpq(r) -> mpmath.mpf:
    r = sp.Rational(r)
    return mpmath.mpf(r.p) / r.q


def _mass_norm(P: _Problem, coeffs, betas, gram, ends, const, zero_sum):
    """⟨φ, φ⟩_M in dimensionless units (ρ₁L), from the Gram matrices and the end values."""
    total = zero_sum
    for j in range(P.n):
        u = betas[j] * const(P.lengths[j])
        E, c, s = _exp_cos_sin(u)
        G = gram(E, c, s, u)
        cj = coeffs[j]
        quad = sum(cj[a] * G[4 * a + b] * cj[b] for a in range(4) for b in range(4))
        total += const(P.rho[j]) * const(P.lengths[j]) * quad
    for key, seg, at, n in (("base_mass", 0, 0, 0), ("base_inertia", 0, 0, 1),
                            ("tip_mass", P.n - 1, 1, 0), ("tip_inertia", P.n - 1, 1, 1)):
        val = P.attach[key]
        if val != 0:
            u = betas[seg] * const(P.lengths[seg])
            ev = ends(*_exp_cos_sin(u))
            d = _end_value(ev, at, n, coeffs[seg]) * betas[seg] ** n
            total += const(val) * d * d
    return total


def _exp_cos_sin(u):
    if isinstance(u, mpmath.mpf):
        return mpmath.exp(-u), mpmath.cos(u), mpmath.sin(u)
    return (-u).exp(), u.cos(), u.sin()


def _sign_value(P: _Problem, coeffs, betas, ends_fn, const):
    """(order, value) of the base quantity that fixes the sign (see :class:`ModeShape`)."""
    u = betas[0] * const(P.lengths[0])
    ev = ends_fn(*_exp_cos_sin(u))
    return [(n, _end_value(ev, 0, n, coeffs[0])) for n in _SIGN_ORDER[P.structure.base.kind]]


def _normalise_mp(P: _Problem, coeffs, betas):
    target = sum(_mpq(r) * _mpq(l) for r, l in zip(P.rho, P.lengths))
    norm = _mass_norm(P, coeffs, betas, _gram_compiled("mp"), _ends_compiled("mp"), _mpq,
                      mpmath.mpf(0))
    scale = mpmath.sqrt(target / norm)
    vals = _sign_value(P, coeffs, betas, _ends_compiled("mp"), _mpq)
    big = max(abs(v) for cj in coeffs for v in cj)
    for _n, v in vals:
        if abs(v) > big * mpmath.mpf(10) ** (-mpmath.mp.dps // 2):
            if v < 0:
                scale = -scale
            break
    return [[v * scale for v in cj] for cj in coeffs]


def _normalise_arb(P: _Problem, coeffs, betas):
    import flint

    target = sum((_arb_const(r) * _arb_const(l) for r, l in zip(P.rho, P.lengths)), flint.arb(0))
    norm = _mass_norm(P, coeffs, betas, _gram_compiled("arb"), _ends_compiled("arb"),
                      _arb_const, flint.arb(0))
    scale = (target / norm).sqrt()
    vals = _sign_value(P, coeffs, betas, _ends_compiled("arb"), _arb_const)
    for _n, v in vals:
        if not v.contains(0):
            if v < 0:
                scale = -scale
            break
    else:
        raise CertificationError("the sign of the mode shape cannot be decided")
    return [[v * scale for v in cj] for cj in coeffs]


def _rigid_modes(P: _Problem) -> list[tuple[list[sp.Expr], sp.Rational]]:
    """The ω = 0 null space: per segment a cubic in τ = s/ℓ, mass-orthogonal (exact).

    Each mode is returned as (cubics, q): the cubics have rational coefficients and
    √q · cubics is mass-normalised.  The square root is kept apart and taken by the
    evaluators (float64, mpmath, an arb ball) because SymPy, with python-flint's integers
    as its ground type, raises OverflowError looking for perfect powers in the large
    integers that √q times rational coefficients produce (decimal segment data such as
    ρ = 1.5512459801349094 give hundreds of digits).
    """
    d = P.derivation
    S = d.symbols
    n = P.n
    a = sp.symbols(f"a0:{4 * n}")
    X = [sum(P.lengths[:j], sp.Integer(0)) for j in range(n + 1)]
    x = S.x
    polys = [sum(a[4 * j + k] * (x - X[j]) ** k for k in range(4)) for j in range(n)]
    sub = {S.omega: 0, S.L: 1}
    for j in range(n):
        sub[S.EI[j]] = P.EI[j]
        sub[S.rho[j]] = P.rho[j]
    for j in range(1, n):
        sub[S.joints[j]] = X[j]
    for key in P.attach:
        sym = getattr(S, key)
        if sym != 0:
            sub[sym] = P.attach[key]
    eqs = []
    for r in d.rows:
        e = sp.Integer(0)
        for part in (r.left, r.right):
            if part is None:
                continue
            seg, coeffs = part
            Pt = _row_point(S, r, seg).xreplace(sub)
            e += sum(c.xreplace(sub) * sp.diff(polys[seg], x, m).subs(x, Pt)
                     for m, c in enumerate(coeffs))
        eqs.append(sp.expand(e))
    M = sp.Matrix([[sp.diff(e, ai) for ai in a] for e in eqs])
    basis = M.nullspace()

    def shape(vec):
        return [sp.expand(polys[j].xreplace(dict(zip(a, vec)))) for j in range(n)]

    def inner(f, g):
        tot = sum(P.rho[j] * sp.integrate(f[j] * g[j], (x, X[j], X[j + 1])) for j in range(n))
        for key, seg, Pt, m in (("base_mass", 0, X[0], 0), ("base_inertia", 0, X[0], 1),
                                ("tip_mass", n - 1, X[-1], 0), ("tip_inertia", n - 1, X[-1], 1)):
            if P.attach[key] != 0:
                tot += P.attach[key] * sp.diff(f[seg], x, m).subs(x, Pt) * sp.diff(
                    g[seg], x, m).subs(x, Pt)
        tot = sp.expand(tot)
        if not tot.is_Rational:  # exact data, polynomial shapes: the integral is rational
            raise CertificationError(f"rigid-body inner product is not rational: {tot}")
        return tot  # (sp.nsimplify here turned large rationals into nearby radicals)

    target = sum(r * l for r, l in zip(P.rho, P.lengths))
    out: list[list[sp.Expr]] = []
    scales: list[sp.Rational] = []
    for vec in basis:
        f = shape(vec)
        for g in out:
            c = inner(f, g) / inner(g, g)
            f = [sp.expand(fj - c * gj) for fj, gj in zip(f, g)]
        nrm = inner(f, f)
        scales.append(sp.Rational(target / nrm))
        for m in _SIGN_ORDER[P.structure.base.kind] + (0, 1):
            v = sp.diff(f[0], x, m).subs(x, 0)
            if v != 0:
                if v < 0:
                    f = [-fj for fj in f]
                break
        out.append(f)
    # in the local coordinate τ = (x − X_j)/ℓ_j of each segment
    return [([sp.expand(fj.subs(x, X[j] + _tau * P.lengths[j])) for j, fj in enumerate(f)], q)
            for f, q in zip(out, scales)]


def natural_modes(structure: Structure, count: int, digits: int = 15) -> NaturalModes:
    """The first ``count`` flexible natural modes of a structure, certified.

    Every β_iL is a root of the structure's boundary determinant in the bounded basis
    (:func:`derive_configuration`'s conditions; the segments' basis e^{-βs}, e^{β(s−ℓ)},
    cos βs, sin βs keeps every entry ≤ 1, so no digit is lost for high modes, as for
    (2.18) in :mod:`flexsym.modes`).  The Wittrick–Williams count proves how many natural
    frequencies lie below points separating the roots, so none is skipped; a sign change
    in ball arithmetic on a ball of relative radius ≤ 10^-digits then encloses each.

    Parameters
    ----------
    structure : Structure
    count : int
        Number of flexible modes (≥ 1; rigid-body modes are extra).
    digits : int
        Significant digits of β_iL and ω_i (≥ 1).

    Returns
    -------
    NaturalModes

    Raises
    ------
    CertificationError
        If a root or a count cannot be certified (nothing unverified is returned).

    Notes
    -----
    Completeness: at every separator κ_k (a point between consecutive roots) the
    Wittrick–Williams count N(κ_k) = J₀ + s{K} of the exact dynamic stiffness matrix is
    computed in ball arithmetic and must equal R + k; this proves that exactly one natural
    frequency lies between κ_{k−1} and κ_k, so the i-th root found is the i-th natural
    frequency and none is skipped up to κ_count.  The structure's modal damping ζ does not
    change the natural modes (it enters the models built on them).

    Examples
    --------
    The clamped–free preset reproduces :func:`flexsym.modes.kL` (the roots of (2.18)),
    and the float64 mode shape its (2.17) with φ_1(L) = 2:

    >>> from flexsym.structure import End, Segment, Structure
    >>> from flexsym.modes import kL
    >>> beam = Structure([Segment(1.0, 1.0, 1.0)], End("clamped"), End("free"))
    >>> m = natural_modes(beam, 3, digits=30)
    >>> abs(m.kL[2] - kL(3, 30)) < 1e-29
    True
    >>> round(m.shape(1)(1.0), 12)
    2.0

    A free–free beam has two rigid-body modes and its first flexible root in a ball
    (Blevins: 4.73004074):

    >>> ff = natural_modes(Structure([Segment(1.0, 1.0, 1.0)], End("free"), End("free")), 2)
    >>> ff.rigid_body_modes, ff.kL_arb[0]
    (2, [4.730040744862... +/- ...])
    """
    if not isinstance(structure, Structure):
        raise ValueError(f"structure must be a Structure, got {structure!r}")
    count = _validate.mode_number(count, "count")
    digits = _validate.digits(digits)
    return NaturalModes(structure, count, digits)


def modes_below(structure: Structure, kL) -> int:
    """Certified number of natural frequencies (rigid-body modes included) below κ = ``kL``.

    The Wittrick–Williams algorithm (Wittrick & Williams 1971, see the module's
    references): N(ω) = J₀(ω) + s{K(ω)}, with K(ω) the exact dynamic stiffness matrix of
    the structure (segments' matrices from the bounded basis, attachments −mω², −Jω² on
    their degrees of freedom, constrained ones removed), s{K} the number of its negative
    eigenvalues (negative pivots of LDLᵀ, in ball arithmetic) and J₀ the number of
    clamped–clamped frequencies of the segments below ω.

    Parameters
    ----------
    structure : Structure
    kL : float or str
        κ = β₁L; must not be a natural frequency (or a segment's clamped–clamped one).

    Returns
    -------
    int

    Examples
    --------
    Three clamped–free roots lie below κ = 10 (1.875, 4.694, 7.855), and a free–free beam
    has its two rigid-body modes below any κ > 0:

    >>> from flexsym.structure import End, Segment, Structure
    >>> seg = [Segment(1.0, 1.0, 1.0)]
    >>> modes_below(Structure(seg, End("clamped"), End("free")), 10.0)
    3
    >>> modes_below(Structure(seg, End("free"), End("free")), 0.1)
    2
    """
    if not isinstance(structure, Structure):
        raise ValueError(f"structure must be a Structure, got {structure!r}")
    if isinstance(kL, str):
        with mpmath.workdps(60):
            km = mpmath.mpf(kL)
        if not km > 0:
            raise ValueError(f"kL must be positive, got {kL!r}")
    else:
        km = _validate.positive(kL, "kL")
    return _certified_count(_problem(_merged(structure)), km)
