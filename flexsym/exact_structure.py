"""The exact (infinite-dimensional) transfer function of a uniform structure, and its zeros.

Beyond [Thesis]_: :mod:`flexsym.exact` solves the PDE of the dissertation's translating
clamped–free beam; this module does the same for every single-segment uniform
:class:`flexsym.structure.Structure`, with the actuator that
:func:`flexsym.family.structure_family` uses by default (a hub torque, a base force, or
a force at the tip) and the displacement w(x) as output.

Boundary value problem
----------------------
In the Laplace domain (zero initial conditions) EI W'''' + ρ s² W = 0 on [0, L], so with
β⁴ = −ρ s²/EI, W = A cos βx + B sin βx + C cosh βx + D sinh βx.  The boundary conditions
are the natural ones of Hamilton's principle with the attachments (point mass m, rotary
inertia J) and the actuator's generalised force on the right::

    =================  ============================  =======================================
    end                x = 0 (base)                  x = L (tip)
    =================  ============================  =======================================
    clamped            W = 0, W' = 0                 W = 0, W' = 0
    pinned             W = 0, EI W'' = J s² W'       W = 0, EI W'' = −J s² W'
    free               EI W'' = J s² W',             EI W'' = −J s² W',
                       EI W''' = −m s² W             EI W''' = m s² W  (− F: tip force)
    sliding            W' = 0, EI W''' = −m s² W     W' = 0, EI W''' = m s² W  (− F)
    translating        W' = 0, EI W''' = F − M s² W  —
    hub                W = 0, EI W'' = J_h s² W' − τ —
    =================  ============================  =======================================

(the work of the input is τ δW'(0), F δW(0) or F δW(L), the same generalised forces
b_k = φ_k'(0), φ_k(0), φ_k(L) as the modal family, so P_n → P).  SymPy forms the 4×4
boundary matrix M(β) once per configuration (base kind, tip kind), with the input column
r; by Cramer's rule

    P(s; x) = W(x)/u = N(β, x)/D(β),   D = det M,   N = −det [[M, r], [φ(x)ᵀ, 0]],

φ = (cos βx, sin βx, cosh βx, sinh βx).  M(iβ) = M(β)T with a constant T, so N and D are
β^k times entire functions of β⁴ with real Taylor coefficients: on the imaginary s axis
(β > 0 real) N is real, on the real s axis (β = e^{iπ/4}q) e^{−ikπ/4}N is real; k is
found (and checked) numerically.

Zeros and poles
---------------
Zeros in λ = s² on the two real branches: λ < 0 (s = ±jω, the real roots β of N) and
λ > 0 (a non-minimum-phase pair s = ±σ, the real roots q of the continuation).  Each is
bracketed by a sign-change scan in μ = βL, then certified in ball arithmetic (python-flint):
the real function has opposite strict signs at the ends of a small bracket, and D,
evaluated on the whole bracket as a ball, excludes 0 (no pole there, so the root of N is a
zero of P).  The scan is not a completeness proof (two roots closer than its step could
be missed, and complex zeros off the real λ axis are not searched); the poles (roots of D
on λ < 0) are certified the same way and coincide with the certified natural frequencies
of :func:`flexsym.eigenmodes.natural_modes` (tests/test_exact_structure.py).

References
----------
.. [Thesis] The dissertation "Robust Control of Flexible Structures",
   ``shared/seeds/000_42def49a44f32580.txt``.
"""
from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from functools import lru_cache
from typing import Any, Sequence

import mpmath
import numpy as np
import sympy as sp

from . import _validate
from .errors import CertificationError
from .structure import Structure

__all__ = [
    "ExactStructureDerivation",
    "derive_structure_transfer_function",
    "StructureTransferFunction",
    "structure_transfer_function",
    "ExactStructureZero",
    "exact_structure_zeros",
    "exact_structure_poles",
    "ZeroConvergence",
    "zero_convergence",
]

_beta, _x = sp.symbols("beta x")
_L, _EI, _rho = sp.symbols("L EI rho", positive=True)
_mb, _Jb, _mt, _Jt = sp.symbols("m_b J_b m_t J_t", nonnegative=True)
_ARGS = (_beta, _x, _L, _EI, _rho, _mb, _Jb, _mt, _Jt)


@dataclass(frozen=True)
class ExactStructureDerivation:
    """The symbolic boundary value problem of one configuration.

    Attributes
    ----------
    base, tip, actuator : str
        End kinds and the actuator (``"torque"``, ``"base-force"``, ``"force"`` at the tip).
    matrix : sympy.Matrix
        The 4×4 boundary matrix M(β) acting on (A, B, C, D).
    rhs : sympy.Matrix
        The input column r (unit input).
    numerator, denominator : sympy.Expr
        N(β, x) and D(β) = det M, P = N/D.
    solution : sympy.Expr
        W(x) for a unit input (the solved coefficients substituted).
    """

    base: str
    tip: str
    actuator: str
    matrix: sp.Matrix
    rhs: sp.Matrix
    numerator: sp.Expr
    denominator: sp.Expr
    solution: sp.Expr


def _basis(x):
    b = _beta * x
    return sp.Matrix([[sp.cos(b), sp.sin(b), sp.cosh(b), sp.sinh(b)]])


def _rows(kind: str, at: str, actuator: str):
    """Boundary rows (linear forms in the coefficients) and their input entries."""
    X = 0 if at == "base" else _L
    phi = _basis(_x)
    d = [sp.simplify(phi.diff(_x, k).subs(_x, X)) for k in range(4)]
    s2 = -_EI * _beta**4 / _rho
    m, J = (_mb, _Jb) if at == "base" else (_mt, _Jt)
    sg = 1 if at == "base" else -1              # base: EI W'' = J s² W'; tip: −J s² W'
    moment = _EI * d[2] - sg * J * s2 * d[1]
    shear = _EI * d[3] + sg * m * s2 * d[0]     # base: EI W''' + m s² W; tip: − m s² W
    if kind == "clamped":
        return [(d[0], 0), (d[1], 0)]
    if kind == "pinned":
        return [(d[0], 0), (moment, 0)]
    if kind == "hub":
        return [(d[0], 0), (moment, -1 if actuator == "torque" else 0)]
    if kind == "free":
        return [(moment, 0), (shear, -1 if (at == "tip" and actuator == "force") else 0)]
    if kind == "sliding":
        return [(d[1], 0), (shear, -1 if (at == "tip" and actuator == "force") else 0)]
    if kind == "translating":
        return [(d[1], 0), (shear, 1 if actuator == "base-force" else 0)]
    raise ValueError(f"unknown end kind {kind!r}")


@lru_cache(maxsize=None)
def _derive(base: str, tip: str, actuator: str) -> ExactStructureDerivation:
    rows = _rows(base, "base", actuator) + _rows(tip, "tip", actuator)
    M = sp.Matrix.vstack(*[r for r, _ in rows])
    r = sp.Matrix([v for _, v in rows])
    D = sp.expand(M.det(method="berkowitz"))
    B = sp.Matrix.vstack(M.row_join(r), _basis(_x).row_join(sp.Matrix([[0]])))
    N = sp.expand(-B.det(method="berkowitz"))
    coeffs = M.LUsolve(r)
    W = (_basis(_x) * coeffs)[0, 0]
    return ExactStructureDerivation(base, tip, actuator, M, r, N, D, W)


def _configuration(structure: Structure) -> tuple[str, str, str]:
    from .family import _default_actuator

    if not isinstance(structure, Structure):
        raise ValueError(f"structure must be a Structure, got {type(structure).__name__}")
    if len(structure.segments) != 1:
        raise ValueError("the exact transfer function needs a single uniform segment, got "
                         f"{len(structure.segments)} segments")
    akind, _ = _default_actuator(structure)
    if akind == "force" and structure.tip.kind in ("clamped", "pinned"):
        raise ValueError(f"a force at a {structure.tip.kind} tip does nothing (w(L) = 0)")
    return structure.base.kind, structure.tip.kind, akind


def derive_structure_transfer_function(structure: Structure) -> ExactStructureDerivation:
    """The boundary value problem of a uniform structure with its default actuator, solved.

    Extends the derivation of :func:`flexsym.exact.derive_exact_transfer_function`
    (§2.1.1 of [Thesis]_, infinitely many modes) to every end configuration.

    Parameters
    ----------
    structure : Structure
        One uniform segment; the actuator is :func:`flexsym.family.structure_family`'s
        default (hub → torque, translating → base force, else a force at the tip).

    Returns
    -------
    ExactStructureDerivation

    Examples
    --------
    The solution solves the ODE EI W'''' + ρ s² W = 0 and every boundary condition
    (zero differences); for the slewing link the moment condition at the hub carries
    the torque:

    >>> from flexsym.structure import preset
    >>> d = derive_structure_transfer_function(preset("slewing-link"))
    >>> d.base, d.tip, d.actuator
    ('hub', 'free', 'torque')
    >>> s2 = -_EI * _beta**4 / _rho
    >>> W = d.solution
    >>> at = {_beta: sp.Rational(13, 10), _L: 1, _EI: 2, _rho: 3, _Jb: sp.Rational(1, 2),
    ...       _mt: sp.Rational(1, 5), _Jt: sp.Rational(1, 7)}
    >>> ode = (_EI * W.diff(_x, 4) + _rho * s2 * W).subs(at).subs(_x, sp.Rational(3, 10))
    >>> bc = (_EI * W.diff(_x, 2) - _Jb * s2 * W.diff(_x) + 1).subs(at).subs(_x, 0)
    >>> import mpmath
    >>> with mpmath.workdps(50):      # 50 digits: each would be ~1e-50 if it vanishes
    ...     [abs(sp.lambdify([], e, "mpmath")()) < 1e-25 for e in (ode, bc, W.subs(at).subs(_x, 0))]
    [True, True, True]
    """
    return _derive(*_configuration(structure))


def _exact_q(v) -> Fraction:
    return Fraction(repr(float(v)))


def _params(structure: Structure) -> tuple[Fraction, ...]:
    seg = structure.segments[0]
    return tuple(_exact_q(v) for v in (seg.length, seg.EI, seg.rho, structure.base.mass,
                                       structure.base.inertia, structure.tip.mass,
                                       structure.tip.inertia))


@lru_cache(maxsize=None)
def _compiled(base: str, tip: str, actuator: str):
    from .eigenmodes import _arb_namespace, _ExactPrinter, _mp_namespace

    d = _derive(base, tip, actuator)

    def comp(expr, ns):
        # common subexpressions: each cos, sinh, … of βL and βx is evaluated once
        return sp.lambdify(_ARGS, expr, modules=[ns()], printer=_ExactPrinter, cse=True)

    return (comp(d.numerator, _mp_namespace), comp(d.denominator, _mp_namespace),
            comp(d.numerator, _arb_namespace), comp(d.denominator, _arb_namespace))


class StructureTransferFunction:
    """P(s; x) = N/D of a uniform structure's PDE, evaluated in mpmath.

    Built by :func:`structure_transfer_function`; call it with ``s`` (not a pole, not 0
    when the structure has rigid-body modes).  The value is computed with ``digits`` + 10
    working digits plus the digits the exponentials e^{2|βL|} of the determinants cost.
    """

    def __init__(self, structure: Structure, x: float, digits: int = 30) -> None:
        self.config = _configuration(structure)
        self.structure = structure
        self.x = _validate.position(x, structure.length, "x")
        self.digits = _validate.digits(digits)
        self._p = _params(structure)
        self._xq = _exact_q(self.x)
        self._N, self._D, self._Na, self._Da = _compiled(*self.config)

    def __repr__(self) -> str:
        return f"StructureTransferFunction({self.structure.name!r}, x={self.x})"

    def _mp_args(self):
        return [mpmath.mpf(q.numerator) / q.denominator for q in (self._xq,) + self._p]

    def nd(self, beta):
        """(N(β, x), D(β)) in mpmath at the current working precision."""
        return self._N(beta, *self._mp_args()), self._D(beta, *self._mp_args())

    def __call__(self, s):
        s = mpmath.mpmathify(s)
        if s == 0:
            raise ValueError("s = 0: evaluate P at s ≠ 0")
        L, EI, rho = (float(v) for v in self._p[:3])
        extra = int(2 * abs(complex(s)) ** 0.5 * (rho / EI) ** 0.25 * L / 2.3) + 10
        with mpmath.workdps(self.digits + extra):
            EIm, rhom = self._mp_args()[2:4]
            beta = mpmath.root(-rhom * s**2 / EIm, 4)
            N, D = self.nd(beta)
            if D == 0:
                raise ValueError(f"s = {s} is a pole")
            val = N / D
        with mpmath.workdps(self.digits):
            return +mpmath.mpc(val)


def structure_transfer_function(structure: Structure, x: float,
                                digits: int = 30) -> StructureTransferFunction:
    """The exact transfer function from the default actuator to the displacement at x.

    The limit n → ∞ of the modal plant (3.7) of [Thesis]_ for any uniform structure.

    Parameters
    ----------
    structure : Structure
        One uniform segment, default actuator (as :func:`derive_structure_transfer_function`).
    x : float
        Sensor position, 0 ≤ x ≤ L.
    digits : int
        Significant digits of the values.

    Returns
    -------
    StructureTransferFunction

    Examples
    --------
    The translating clamped–free beam (M = 0) is :mod:`flexsym.exact`'s PDE:

    >>> from flexsym.model import Beam
    >>> from flexsym.exact import exact_transfer_function
    >>> from flexsym.structure import End, Segment, Structure
    >>> st = Structure([Segment(1.0, 2.0, 0.5)], End("translating"), End("free"))
    >>> P = structure_transfer_function(st, 0.7)
    >>> Q = exact_transfer_function(Beam(length=1.0, EI=2.0, rho=0.5, unit="m"), 0.7)
    >>> bool(abs(P(3j) / Q(3j) - 1) < 1e-25)
    True
    """
    return StructureTransferFunction(structure, x, digits)


@dataclass(frozen=True)
class ExactStructureZero:
    """A certified zero (or pole) of the exact transfer function on a real λ branch.

    Attributes
    ----------
    lam : flint.arb
        Ball containing λ = s² (λ < 0: s = ±j√−λ; λ > 0: a non-minimum-phase pair
        ±√λ).
    kL : flint.arb
        Ball containing μ = βL (``kind`` imaginary axis) or q L with β = e^{iπ/4}q.
    kind : str
        ``"imaginary-axis"`` or ``"real (NMP pair)"``.
    """

    lam: Any
    kL: Any
    kind: str

    @property
    def mid(self) -> float:
        """Midpoint of λ."""
        return float(self.lam.mid())


def _phase_k(tf: StructureTransferFunction) -> int:
    """k with N(iβ) = i^k N(β), checked at two points to 40 digits."""
    with mpmath.workdps(60):
        ks = []
        for b0 in (mpmath.mpf("0.7316"), mpmath.mpf("1.3927")):
            b0 = b0 / mpmath.mpf(float(tf.structure.length))
            r = tf.nd(1j * b0)[0] / tf.nd(b0)[0]
            k = int(round(float(mpmath.arg(r)) / (mpmath.pi / 2))) % 4
            if abs(r - 1j**k) > mpmath.mpf(10) ** -40:
                raise CertificationError(f"N(iβ)/N(β) = {r} is not a power of i")
            ks.append(k)
    if ks[0] != ks[1]:
        raise CertificationError("N(iβ)/N(β) is not constant")
    return ks[0]


def _branch_functions(tf: StructureTransferFunction, which: str):
    """Real functions of μ = βL (mpmath, arb) whose roots are the zeros or poles."""
    import flint

    L = tf._p[0]
    k = _phase_k(tf) if which == "N" else None
    mp_f = tf._N if which == "N" else tf._D
    arb_f = tf._Na if which == "N" else tf._Da

    def arb_args():
        return [flint.arb(flint.fmpq(q.numerator, q.denominator)) for q in (tf._xq,) + tf._p]

    Lm = mpmath.mpf(L.numerator) / L.denominator
    Lb = flint.arb(flint.fmpq(L.numerator, L.denominator))

    def f_mp(mu, branch):
        a = tf._mp_args()
        if branch == "imaginary-axis":
            return mp_f(mu / Lm, *a)
        v = mp_f(mpmath.expjpi(mpmath.mpf(1) / 4) * mu / Lm, *a)
        return mpmath.re(v * mpmath.expjpi(-mpmath.mpf(k) / 4)) if k is not None else v

    def f_arb(mu, branch):
        a = arb_args()
        if branch == "imaginary-axis":
            return arb_f(mu / Lb, *a)
        w = flint.acb(flint.arb(1) / 4).exp_pi_i()
        v = arb_f(w * mu / Lb, *a)
        if k is None:
            return v
        v = v * flint.acb(-flint.arb(k) / 4).exp_pi_i()
        if not v.imag.contains(0):
            raise CertificationError("the continuation is not real on β = e^{iπ/4}q")
        return v.real

    return f_mp, f_arb


def _dps_for(mu: float, digits: int) -> int:
    return digits + 15 + int(2.2 * mu / 2.302585)


def _certify(f_arb, g_arb, a, b, branch, prec):
    """Opposite strict signs of f at a, b; g (the other determinant) ≠ 0 on [a, b]."""
    import flint

    with flint.ctx.workprec(prec):
        fa, fb = f_arb(flint.arb(a), branch), f_arb(flint.arb(b), branch)
        if not ((fa > 0 and fb < 0) or (fa < 0 and fb > 0)):
            return False
        if g_arb is not None:
            box = flint.arb(a).union(flint.arb(b))
            gv = g_arb(box, branch)
            if gv.contains(0):
                return False
    return True


def _roots(tf, which: str, count: int, branches: Sequence[str], step: float,
           mu_max: float, digits: int) -> list[ExactStructureZero]:
    import flint

    f_mp, f_arb = _branch_functions(tf, which)
    other = "D" if which == "N" else None
    g_arb = _branch_functions(tf, other)[1] if other else None
    L, EI, rho = tf._p[:3]
    found: list[tuple[float, str, Any]] = []
    mu, prev = step, {}
    with mpmath.workdps(_dps_for(step, digits)):
        for br in branches:
            prev[br] = f_mp(mpmath.mpf(mu), br)
    while len(found) < count:
        a, mu = mu, mu + step
        if mu > mu_max:
            raise CertificationError(f"only {len(found)} of {count} roots below βL = {mu_max}")
        with mpmath.workdps(_dps_for(mu, digits)):
            for br in branches:
                v = f_mp(mpmath.mpf(mu), br)
                if v == 0 or mpmath.sign(v) != mpmath.sign(prev[br]):
                    r = mpmath.findroot(lambda t: f_mp(t, br), (mpmath.mpf(a), mpmath.mpf(mu)),
                                        solver="anderson")
                    found.append((float(r), br, r))
                prev[br] = v
    found.sort(key=lambda t: t[0])
    out = []
    for _, br, r in found[:count]:
        prec = int(3.33 * _dps_for(float(r), digits)) + 20
        for rel in (mpmath.mpf(10) ** -digits, mpmath.mpf(10) ** -(digits // 2)):
            with mpmath.workdps(_dps_for(float(r), digits) + 10):
                da, db = r * (1 - rel), r * (1 + rel)
                qa, qb = (flint.arb(mpmath.nstr(v, digits + 15)) for v in (da, db))
            if _certify(f_arb, g_arb, qa.mid(), qb.mid(), br, prec):
                break
        else:
            raise CertificationError(f"the {which} root near βL = {float(r):.6g} ({br}) could "
                                     "not be certified")
        with flint.ctx.workprec(prec):
            kL = qa.mid().union(qb.mid())
            c = flint.arb(flint.fmpq(EI.numerator, EI.denominator)) / \
                flint.arb(flint.fmpq(rho.numerator, rho.denominator))
            Lb = flint.arb(flint.fmpq(L.numerator, L.denominator))
            lam = c * (kL / Lb) ** 4
            lam = -lam if br == "imaginary-axis" else lam
        out.append(ExactStructureZero(lam, kL, br))
    return out


def exact_structure_zeros(structure: Structure, x: float, count: int = 5, digits: int = 15,
                          *, step: float = 0.05, mu_max: float = 200.0
                          ) -> list[ExactStructureZero]:
    """The first ``count`` zeros (by ``|λ|``) of the exact P(s; x) on the real λ branches.

    The PDE counterpart of the zeros of §3.1.1 of [Thesis]_ for any uniform structure.
    Found by a sign-change scan in μ = βL (step ``step``, no completeness proof, complex
    zeros not searched), certified in ball arithmetic (module docstring); each ``kL`` ball
    has relative radius ≤ 10^-digits (or 10^-(digits/2) if the tighter one failed).

    Parameters
    ----------
    structure : Structure
    x : float
        Sensor position.
    count : int
        Number of zeros (both branches together, by increasing ``|λ|``).
    digits : int
        Relative width of the βL balls (10^-digits).
    step, mu_max : float
        Scan step in βL and the largest βL scanned.

    Returns
    -------
    list of ExactStructureZero

    Raises
    ------
    CertificationError
        Fewer than ``count`` zeros below ``mu_max``, or a root that cannot be certified.

    Examples
    --------
    A cantilever with a tip force and the tip displacement (collocated): the zeros are
    the clamped–pinned frequencies (Blevins: βL = 3.92660231), on the imaginary axis:

    >>> from flexsym.structure import End, Segment, Structure
    >>> st = Structure([Segment(1.0, 1.0, 1.0)], End("clamped"), End("free"))
    >>> z = exact_structure_zeros(st, 1.0, count=2)
    >>> z[0].kind, z[0].kL
    ('imaginary-axis', [3.92660231204792 +/- ...])
    """
    tf = StructureTransferFunction(structure, x, digits=max(digits, 15))
    count = _validate.mode_number(count, "count")
    return _roots(tf, "N", count, ("imaginary-axis", "real (NMP pair)"), step, mu_max, digits)


def exact_structure_poles(structure: Structure, count: int = 5, digits: int = 15, *,
                          step: float = 0.05, mu_max: float = 200.0
                          ) -> list[ExactStructureZero]:
    """The first ``count`` nonzero poles of the exact P (roots of D = det M, λ < 0), certified.

    They are the natural frequencies of the structure (§2.1 of [Thesis]_ for the
    dissertation's beam); ``kL`` encloses β_iL.

    Parameters
    ----------
    structure : Structure
    count : int
        Number of flexible poles (the rigid-body ones at s = 0 are not listed).
    digits : int
        Relative width of the βL balls.
    step, mu_max : float
        Scan step in βL and the largest βL scanned.

    Returns
    -------
    list of ExactStructureZero

    Examples
    --------
    >>> from flexsym.structure import preset
    >>> p = exact_structure_poles(preset("free-free"), 1)
    >>> p[0].kL
    [4.73004074486270 +/- ...]
    """
    tf = StructureTransferFunction(structure, structure.length, digits=max(digits, 15))
    count = _validate.mode_number(count, "count")
    return _roots(tf, "D", count, ("imaginary-axis",), step, mu_max, digits)


@dataclass(frozen=True)
class ZeroConvergence:
    """Relative errors ``|λ_n − λ|/|λ|`` of the n-mode zeros against the exact ones.

    Attributes
    ----------
    x : float
    exact : list of ExactStructureZero
    ns : tuple of int
    errors : numpy.ndarray
        Shape (len(ns), len(exact)); entry (i, j): the n = ns[i] zero of the same kind
        nearest to exact[j] (inf if the n-mode plant has no zero of that kind).
    """

    x: float
    exact: list
    ns: tuple
    errors: np.ndarray

    def rows(self) -> list[dict]:
        """One dict per n: ``n`` and ``errors`` (a list, one per exact zero)."""
        return [{"n": n, "errors": [float(e) for e in row]} for n, row in zip(self.ns,
                                                                             self.errors)]


def zero_convergence(structure: Structure, x: float, ns: Sequence[int] = (5, 10, 20, 40),
                     count: int = 3) -> ZeroConvergence:
    """How the certified n-mode zeros of ``structure_family(structure, n)`` approach the exact.

    Both sides are certified balls (:meth:`flexsym.family.ModalFamily.zeros` and
    :func:`exact_structure_zeros`); the errors are computed from their midpoints (the balls'
    radii are ≤ 1e-12 relative, far below every error reported).  Generalises the
    convergence of the n-mode models of Chapter III of [Thesis]_ to the PDE limit.

    Parameters
    ----------
    structure : Structure
    x : float
        Sensor position.
    ns : sequence of int
        Numbers of flexible modes of the n-mode plants.
    count : int
        Number of exact zeros compared.

    Returns
    -------
    ZeroConvergence

    Examples
    --------
    The cantilever's collocated tip zeros converge from n = 3 to n = 6:

    >>> from flexsym.structure import End, Segment, Structure
    >>> st = Structure([Segment(1.0, 1.0, 1.0)], End("clamped"), End("free"))
    >>> t = zero_convergence(st, 1.0, ns=(3, 6), count=1)
    >>> bool(t.errors[1, 0] < t.errors[0, 0] < 0.05)
    True
    """
    from .family import structure_family

    ex = exact_structure_zeros(structure, x, count=count)
    ns = tuple(_validate.mode_number(n, "n") for n in ns)
    err = np.full((len(ns), len(ex)), np.inf)
    for i, n in enumerate(ns):
        zs = structure_family(structure, n).zeros(x).zeros
        for j, e in enumerate(ex):
            cand = [complex(z.mid) for z in zs if z.kind == e.kind]
            if cand:
                err[i, j] = min(abs(c - e.mid) for c in cand) / abs(e.mid)
    return ZeroConvergence(float(x), ex, ns, err)
