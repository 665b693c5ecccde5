"""Finite beam models: M, K, F (2.20)–(2.21), C (3.5), C̃_k (2.25), P (3.7), (2.26).

The translating clamped-free beam of §2.1.1 of [Thesis]_ truncated to n
flexible modes.  With θ = (z, q_1, …, q_n) and the mode shapes normalised by
(1/L)∫φ_i² dx = 1, the equations of motion are ρL (M θ̈ + K θ) = F f with

    M = [[1, Φᵀ], [Φ, I]],  K = diag(0, ω_1², …, ω_n²),  F = (1, 0, …, 0)ᵀ,

which :func:`derive_model_matrices` derives from the energies (2.5), (2.6)
and the virtual work (2.8) with SymPy.  Note the factor ρL: the printed
(2.20) is the model divided by the beam mass, so the transfer function (3.7)
carries a gain 1/(ρL) (the "ρL b_n = a_n" of (3.8)).

References
----------
.. [Thesis] ``shared/seeds/000_42def49a44f32580.txt``.
"""
from __future__ import annotations

import functools
import math
from dataclasses import dataclass, replace
from typing import TYPE_CHECKING, Any, Sequence

import mpmath
import numpy as np

from . import _validate
from .modes import Phi, _kL_cached, kL_float, mode_shapes

if TYPE_CHECKING:  # SymPy is imported by derive_model_matrices only (the numerics start fast)
    import sympy as sp

__all__ = [
    "Beam",
    "BeamModel",
    "derive_model_matrices",
    "FT",
    "secular_basis",
    "secular_poly",
    "modal_balls",
    "sensor_gains",
    "numerator_poly",
    "denominator_poly",
]

FT = 0.3048
"""One foot in metres."""


@dataclass(frozen=True)
class Beam:
    """Uniform clamped-free beam translated at x = 0 (Fig. 2.1 of [Thesis]_).

    Parameters
    ----------
    length : float
        L > 0.
    EI : float
        Bending rigidity > 0.
    rho : float
        Mass per unit length > 0.
    name : str
        Label used in reports.
    unit : str
        Length unit of ``length`` and of sensor positions (informative).

    Notes
    -----
    ω_i = k_i² (EI/ρ)^{1/2} (2.19) with k_i = (k_i L)/L.  Any consistent unit
    system works; the dissertation's beam, :func:`flexsym.thesis.beam_3ft`, is in feet and
    seconds.
    """

    length: float
    EI: float
    rho: float
    name: str = "beam"
    unit: str = "m"

    def __post_init__(self) -> None:
        for attr in ("length", "EI", "rho"):
            object.__setattr__(self, attr, _validate.positive(getattr(self, attr), attr))

    @property
    def mass(self) -> float:
        """Total mass ρL."""
        return self.rho * self.length

    @property
    def wave_coefficient(self) -> float:
        """(EI/ρ)^{1/2}, the factor of (2.19)."""
        return math.sqrt(self.EI / self.rho)

    def omega(self, i: int) -> float:
        """Modal frequency ω_i (rad per time unit), eq. (2.19)."""
        i = _validate.mode_number(i)
        return float(_kL_cached(i, 20)[0]) ** 2 / self.length**2 * self.wave_coefficient

    def omegas(self, n: int) -> np.ndarray:
        """ω_1 … ω_n as a float64 array."""
        return kL_float(n) ** 2 / self.length**2 * self.wave_coefficient

    def omega_mp(self, i: int, digits: int = 30) -> mpmath.mpf:
        """ω_i to ``digits`` digits (beam data taken as exact)."""
        i = _validate.mode_number(i)
        with mpmath.workdps(digits + 10):
            u = _kL_cached(i, digits + 5)[0]
            return u**2 / mpmath.mpf(self.length) ** 2 * mpmath.sqrt(
                mpmath.mpf(self.EI) / mpmath.mpf(self.rho))

    def position(self, x: float, unit: str | None = None) -> float:
        """A sensor position given in ``unit`` ("ft", "m", "L" = fraction of the length, or
        None = the beam's own unit), converted to the beam's unit and checked to lie on it."""
        x = _validate.real(x, "x")
        unit = self.unit if unit is None else unit
        if unit == "L":
            v = x * self.length
        elif unit == self.unit:
            v = float(x)
        elif (unit, self.unit) == ("m", "ft"):
            v = x / FT
        elif (unit, self.unit) == ("ft", "m"):
            v = x * FT
        else:
            raise ValueError(f"cannot convert unit {unit!r} to the beam's unit {self.unit!r}")
        if not 0.0 <= v <= self.length:
            raise ValueError(f"x = {x} {unit} lies outside the beam [0, {self.length} {self.unit}]")
        return v

    def frequency_scaled(self, factor: float) -> "Beam":
        """The same beam with every ω_i multiplied by ``factor``.

        Implemented as EI → factor²·EI, which leaves ρ, the mode shapes and
        Φ_i unchanged.  "All frequency modes lowered by 30 %" is
        ``frequency_scaled(0.7)``.
        """
        factor = _validate.positive(factor, "factor")
        return replace(self, EI=self.EI * factor**2, name=f"{self.name} (ω×{factor:g})")

    @classmethod
    def from_first_mode(cls, length: float, omega1: float, mass: float,
                        name: str = "beam", unit: str = "m") -> "Beam":
        """Beam with first clamped-free frequency ``omega1`` and total mass ``mass``."""
        length = _validate.positive(length, "length")
        omega1 = _validate.positive(omega1, "omega1")
        mass = _validate.positive(mass, "mass")
        rho = mass / length
        c = omega1 * length**2 / float(_kL_cached(1, 20)[0]) ** 2
        return cls(length=length, EI=c**2 * rho, rho=rho, name=name, unit=unit)

    @classmethod
    def from_reduced_model(cls, length: float, gain: float, zero_sq: float,
                           name: str = "beam", unit: str = "m") -> "Beam":
        """Calibrate a beam from a collocated rigid + 1-mode model.

        For n = 1 and x_j = 0, (3.7) is
        P = (s² + ω_1²) / (ρL (1 − Φ_1²) s² (s² + ω_1²/(1 − Φ_1²))),
        so the zero gives ω_1² = ``zero_sq`` and the gain gives
        ρL = 1/(``gain``·(1 − Φ_1²)).  The pole ω_1²/(1 − Φ_1²) is then a
        prediction, not an input.
        """
        gain = _validate.positive(gain, "gain")
        zero_sq = _validate.positive(zero_sq, "zero_sq")
        mass = 1.0 / (gain * (1.0 - Phi(1) ** 2))
        return cls.from_first_mode(length, math.sqrt(zero_sq), mass, name=name, unit=unit)


# --------------------------------------------------------------------------
# symbolic derivation of (2.20)–(2.21)
# --------------------------------------------------------------------------


@functools.lru_cache(maxsize=None)
def derive_model_matrices(n: int) -> dict:
    """Derive M, K, F from T (2.5), V (2.6), δW (2.8) with w = Σ φ_i q_i (2.15).

    SymPy expands T and V for n modes; each spatial integral of a product of
    mode shapes is replaced by its value, which :func:`flexsym.modes.derive_modes`
    proved: ∫φ_i dx = LΦ_i, ∫φ_iφ_j dx = Lδ_ij, and ∫φ_i''φ_j'' dx = L k_i⁴ δ_ij
    (two integrations by parts with (2.4), then (2.16)).  The mass and
    stiffness matrices are the Hessians of T and V, F the coefficient of δz in
    δW, all divided by ρL; ω_i² = k_i⁴ EI/ρ is (2.19).

    The symbols are ``Phi1…`` (Φ_i) and ``omega1…`` (ω_i, positive); the claims
    compare the result with (2.20)–(2.21) as printed.

    Returns
    -------
    dict
        ``M``, ``K``, ``F`` (sympy matrices), ``T``, ``V`` (the reduced energies).
    """
    import sympy as sp

    n = _validate.mode_number(n, "n")
    t = sp.Symbol("t")
    L, rho, EI = sp.symbols("L rho EI", positive=True)
    z = sp.Function("z")(t)
    q = [sp.Function(f"q{i}")(t) for i in range(1, n + 1)]
    k = sp.symbols(f"k1:{n + 1}", positive=True)
    Ph = sp.symbols(f"Phi1:{n + 1}")
    phi = [sp.Function(f"phi{i}") for i in range(1, n + 1)]
    X = sp.Symbol("x")

    v_t = z.diff(t) + sum(phi[i](X) * q[i].diff(t) for i in range(n))
    w_xx = sum(phi[i](X).diff(X, 2) * q[i] for i in range(n))
    T_density = sp.expand(rho * v_t**2 / 2)
    V_density = sp.expand(EI * w_xx**2 / 2)

    def integrate(density: sp.Expr) -> sp.Expr:
        out = sp.Integer(0)
        for term in sp.Add.make_args(density):
            spatial = [f for f in sp.Mul.make_args(term) if f.has(X)]
            const = sp.Mul(*[f for f in sp.Mul.make_args(term) if not f.has(X)])
            out += const * _modal_integral(sp.Mul(*spatial), phi, X, L, k, Ph)
        return sp.expand(out)

    T = integrate(T_density)
    V = integrate(V_density)
    theta = [z] + q
    dtheta = [th.diff(t) for th in theta]
    # Hessians, the first derivatives formed once per row (diff(E, a, b) = diff(diff(E, a), b))
    dT = [sp.diff(T, d) for d in dtheta]
    dV = [sp.diff(V, th) for th in theta]
    Msym = sp.Matrix(n + 1, n + 1, lambda a, b: sp.diff(dT[a], dtheta[b])) / (rho * L)
    w = sp.symbols(f"omega1:{n + 1}", positive=True)
    Ksym = sp.Matrix(n + 1, n + 1, lambda a, b: sp.diff(dV[a], theta[b])) / (rho * L)
    Ksym = Ksym.subs({k[i] ** 4: w[i] ** 2 * rho / EI for i in range(n)})
    # generalised forces: coefficients of the virtual displacements in δW (2.8)
    f = sp.Symbol("f")
    dth = sp.symbols(f"delta_theta0:{n + 1}")
    dW = f * dth[0]  # δW = f δz, δz = δθ_0
    Fsym = sp.Matrix([sp.diff(dW, d) for d in dth]) / f
    return {"M": Msym, "K": Ksym, "F": Fsym, "T": T, "V": V}


def _modal_integral(expr, phi, X, L, k, Ph):
    """∫_0^L expr dx for expr = 1, φ_i, φ_iφ_j or φ_i''φ_j'' (proved identities)."""
    import sympy as sp

    if expr == 1:
        return L
    fac = sp.Mul.make_args(expr)
    powers = sp.Mul(*fac).as_powers_dict()
    items = []
    for base, e in powers.items():
        items += [base] * int(e)
    idx = []
    order = []
    for it in items:
        if isinstance(it, sp.Derivative):
            f = it.expr.func
            order.append(it.derivative_count)
        else:
            f = it.func
            order.append(0)
        idx.append([p for p in range(len(phi)) if phi[p] == f][0])
    if len(items) == 1 and order == [0]:
        return L * Ph[idx[0]]
    if len(items) == 2 and order == [0, 0]:
        return L if idx[0] == idx[1] else 0
    if len(items) == 2 and order == [2, 2]:
        return L * k[idx[0]] ** 4 if idx[0] == idx[1] else 0
    raise ValueError(f"no modal identity for ∫ {expr} dx")


# --------------------------------------------------------------------------
# numeric model
# --------------------------------------------------------------------------


def _check_beam(beam: Any, name: str = "beam") -> "Beam":
    """``beam`` if it is a :class:`Beam`, else ValueError naming the argument."""
    if not isinstance(beam, Beam):
        raise ValueError(f"{name} must be a flexsym Beam, got {type(beam).__name__}")
    return beam


class BeamModel:
    """A beam truncated to ``n_modes`` flexible modes (plus the rigid-body mode).

    Parameters
    ----------
    beam : Beam
    n_modes : int
        Number n of flexible modes (>= 1).  The state-space model has order
        2(n + 1); "the 12th-order evaluation model" of [Thesis]_ is n = 5.

    Examples
    --------
    >>> from flexsym.thesis import beam_3ft
    >>> m = BeamModel(beam_3ft(), 1)
    >>> P = m.transfer_function(0.0)
    >>> [round(float(abs(p)**2), 2) for p in sorted(P.poles(), key=abs)][-1]
    17.24
    """

    def __init__(self, beam: Beam, n_modes: int) -> None:
        self.beam = _check_beam(beam)
        self.n_modes = _validate.mode_number(n_modes, "n_modes")
        n = self.n_modes
        with np.errstate(over="ignore", under="ignore"):
            self.omega = beam.omegas(n)
            w2 = self.omega**2
        if not (np.isfinite(w2).all() and w2[0] > 1e-300 and w2[-1] < 1e300):
            raise ValueError(
                f"the modal frequencies of this beam with {n} modes (ω_1² = {w2[0]:.3g}, "
                f"ω_{n}² = {w2[-1]:.3g}) are outside the float64 range [1e-300, 1e300]; "
                "rescale the units of length, EI or rho")
        self.Phi = np.array([Phi(i) for i in range(1, n + 1)])

    def __repr__(self) -> str:
        return f"BeamModel({self.beam!r}, n_modes={self.n_modes})"

    # -- matrices (2.20)–(2.21), normalised by ρL ------------------------
    @property
    def M(self) -> np.ndarray:
        """Mass matrix of (2.20)–(2.21) (normalised by ρL)."""
        n = self.n_modes
        M = np.eye(n + 1)
        M[0, 1:] = M[1:, 0] = self.Phi
        return M

    @property
    def K(self) -> np.ndarray:
        """Stiffness matrix diag(0, ω_1², …, ω_n²) of (2.20)."""
        return np.diag(np.r_[0.0, self.omega**2])

    @property
    def F(self) -> np.ndarray:
        """Input vector (1, 0, …, 0)ᵀ of (2.21), as an (n+1)×1 array."""
        F = np.zeros((self.n_modes + 1, 1))
        F[0, 0] = 1.0
        return F

    def _positions(self, x) -> np.ndarray:
        return np.atleast_1d(_validate.positions(x, self.beam.length))

    def gains(self, x) -> np.ndarray:
        """Modal gains K_i = Φ_i φ_i(x_j), i = 1..n, of Theorem 3.1 of [Thesis]_ (float64).

        The residues of (3.7) in the secular form (3.14): a_n(λ) = Π(λ + ω_i²) −
        λ Σ K_i Π_{j≠i}(λ + ω_j²).  Vectorised: ``x`` of shape S gives shape
        S + (n,).  Accurate to ~1e-15 absolute (Φ_i correctly rounded, φ_i from
        :func:`flexsym.modes.mode_shape`); :func:`sensor_gains` gives certified
        balls.

        Examples
        --------
        The clamped base has φ_i(0) = 0, so K_i(0) = 0; at the free tip
        φ_i(L) = 2(−1)^{i+1}, so K_i(L) = ±2Φ_i:

        >>> from flexsym.thesis import beam_3ft
        >>> m = BeamModel(beam_3ft(), 3)
        >>> bool(np.allclose(m.gains(0.0), 0) and np.allclose(m.gains(3.0), 2 * m.Phi * [1, -1, 1]))
        True
        """
        return self.Phi * mode_shapes(self.n_modes, x, self.beam.length)

    def output_matrix(self, x) -> np.ndarray:
        """C = [1, φ_1(x_j), …, φ_n(x_j)] of (3.5), one row per position in ``x``.

        The output is the absolute displacement v = z + w at x_j.
        """
        xs = self._positions(x)
        rows = np.ones((xs.size, self.n_modes + 1))
        rows[:, 1:] = mode_shapes(self.n_modes, xs, self.beam.length)
        return rows

    def sensor_matrix(self, positions: Sequence[float], a: Sequence[float],
                      b: Sequence[float]) -> np.ndarray:
        """C̃_k of (2.25) on the state x̃ = [q_1, q̇_1, …, q_n, q̇_n] (2.23).

        Sensor i contributes two rows, (a_i φ_j(x_i), 0) and (0, b_i φ_j(x_i)),
        exactly as printed; the scalar measurement (2.24) y_i = a_i w + b_i ẇ
        is the sum of the two rows.  Outputs are of the flexure w, as (2.24).
        """
        xs = self._positions(positions)
        a = np.atleast_1d(np.asarray(a, dtype=float))
        b = np.atleast_1d(np.asarray(b, dtype=float))
        if a.shape != xs.shape or b.shape != xs.shape:
            raise ValueError("positions, a and b must have the same length")
        if not (np.isfinite(a).all() and np.isfinite(b).all()):
            raise ValueError("sensor gains a, b must be finite")
        n = self.n_modes
        C = np.zeros((2 * xs.size, 2 * n))
        ph = mode_shapes(n, xs, self.beam.length)   # (sensors, modes)
        C[0::2, 0::2] = a[:, None] * ph
        C[1::2, 1::2] = b[:, None] * ph
        return C

    # -- transfer function (3.7) -----------------------------------------
    def transfer_function(self, x: float):
        """P = C(s²M + K)⁻¹F / (ρL) of (3.7) as a python-control TransferFunction.

        Numerator a_n(λ) (3.8) and denominator λ d_n(λ), λ = s², with
        d_n(λ) = Π(λ + ω_i²) − λ Σ Φ_i² Π_{j≠i}(λ + ω_j²) (Schur complement of
        M), in descending powers of s.  The coefficients are the float64
        roundings of certified balls (:meth:`polynomials`), so they are correct;
        but a polynomial of degree 2n in float64 loses accuracy when evaluated
        far from its roots' scale: for many modes use :meth:`state_space` (the
        modal form) or :meth:`polynomials` with ``digits``.

        Raises
        ------
        OverflowError
            If a coefficient exceeds the float64 range (n ≳ 45 for a 1 m beam
            with EI = ρ = 1).
        """
        import control

        num, den = self.polynomials(x, digits=None)
        lead = den[0]  # monic denominator
        tf = control.tf(_lambda_to_s([c / lead for c in num]),
                        _lambda_to_s([c / lead for c in den]))
        self._validate_tf(tf, x)
        return tf

    def frequency_response(self, x: float, omega) -> np.ndarray:
        """P(jω) of (3.7) from the modal form, accurate for any number of modes (float64).

        With the M-orthonormal modes v_k and frequencies Ω_k of :meth:`modal_basis`,
        P(s) = Σ_k (C v_k)(v_kᵀ F) / (ρL (s² + Ω_k²)): a sum of n + 1 simple terms,
        each computed to ~1e-15 relative, so the result is accurate to ~1e-15 times
        Σ_k ``|term_k|`` (cancellation between terms is the only loss).

        Returns ``(P, scale)``: the values and Σ_k ``|term_k|`` at each ω.
        """
        w = np.asarray(omega, dtype=float)
        Om, V = self.modal_basis()
        c = (self.output_matrix(x) @ V)[0]
        f = (V.T @ self.F)[:, 0]
        r = c * f / self.beam.mass
        with np.errstate(divide="ignore"):
            terms = r[None, :] / (Om[None, :] ** 2 - w.ravel()[:, None] ** 2)
        return terms.sum(axis=1).reshape(w.shape), np.abs(terms).sum(axis=1).reshape(w.shape)

    def _validate_tf(self, tf, x: float) -> None:
        """Refuse a float64 TransferFunction whose evaluation has lost its accuracy.

        The coefficients are correctly rounded, but Horner evaluation of a degree
        2n + 2 polynomial with coefficients spanning hundreds of decades cancels
        catastrophically (n = 44 for a 1 m beam: P(100j) = 0, P(300j) = NaN).  The
        TransferFunction is compared with the modal form (:meth:`frequency_response`)
        on 200 frequencies from ω_1/10 to 10 ω_n (skipping ±1e-6 of every pole);
        an error above 1e-8 times the modal terms' magnitude raises.
        """
        w = np.geomspace(self.omega[0] / 10, self.omega[-1] * 10, 200)
        Om, _V = self.modal_basis()
        far = np.min(np.abs(w[:, None] - Om[None, 1:]) / Om[None, 1:], axis=1) > 1e-6
        w = w[far]
        ref, scale = self.frequency_response(x, w)
        import warnings

        with np.errstate(all="ignore"), warnings.catch_warnings():
            warnings.simplefilter("ignore", RuntimeWarning)
            got = np.asarray(tf(1j * w), dtype=complex).ravel()
            err = np.abs(got - ref) / scale
        bad = ~np.isfinite(err) | (err > 1e-8)
        if bad.any():
            k = int(np.argmax(np.where(np.isfinite(err), err, np.inf)))
            raise ValueError(
                f"the float64 transfer function of {self.n_modes} modes cannot be evaluated "
                f"accurately (relative error {err[k]:.1e} at ω = {w[k]:.4g}); use state_space() "
                "(the modal form), frequency_response(), or polynomials(digits=...)")

    def polynomials(self, x: float, digits: int | None = 30):
        """Numerator and denominator of (3.7) as coefficient lists in λ = s².

        Returns ``(num, den)``, descending powers of λ, including the gain
        1/(ρL) in ``num``: ``num`` is a_n(λ)/(ρL) (3.8), ``den`` is λ d_n(λ).
        Both are built in ball arithmetic (:func:`numerator_poly`,
        :func:`denominator_poly`; beam data and x taken as exact binary
        numbers) at a precision where every coefficient's ball is far below
        the requested accuracy, then rounded: to mpmath numbers correct to
        ``digits`` significant digits, or (``digits=None``) to float64.

        Raises
        ------
        OverflowError
            ``digits=None`` and a coefficient exceeds the float64 range.
        """
        import flint

        xs = self._positions(x)
        if xs.size != 1:
            raise ValueError("polynomials() takes a single sensor position")
        xj = float(xs[0])
        n = self.n_modes
        if digits is not None:
            digits = _validate.digits(digits)
        # the coefficients have relative radius ~ n·2^-prec (sums of products of
        # certified balls without cancellation beyond the n terms of a sum)
        prec = 64 + 4 * n + (int(3.33 * digits) if digits is not None else 53)
        num = numerator_poly(self.beam, n, xj, prec)
        den = denominator_poly(self.beam, n, prec)
        with flint.ctx.workprec(prec):
            mass = flint.arb(self.beam.length) * flint.arb(self.beam.rho)
            num_c = [c / mass for c in num.coeffs()[::-1]]
            den_c = den.coeffs()[::-1] + [flint.arb(0)]
        if digits is None:
            out = [[_arb_to_float(c, "a coefficient of P(λ)") for c in cs] for cs in (num_c, den_c)]
        else:
            with mpmath.workdps(digits + 10):
                out = [[_arb_to_mpf(c) for c in cs] for cs in (num_c, den_c)]
        return out[0], out[1]

    # -- state space (2.26) ---------------------------------------------
    def modal_basis(self) -> tuple[np.ndarray, np.ndarray]:
        """Frequencies and M-orthonormal modes of the (n+1)-DOF model (2.3).

        Solves K v = Ω² M v with Vᵀ M V = I; the first mode is the rigid-body
        mode (Ω_0 = 0).  M is positive definite since det M = 1 − Σ Φ_i² > 0.
        """
        import scipy.linalg

        ev, V = scipy.linalg.eigh(self.K, self.M)
        ev[0] = 0.0 if abs(ev[0]) < 1e-12 * ev[-1] else ev[0]
        return np.sqrt(np.maximum(ev, 0.0)), V

    def state_space(self, positions: Sequence[float] = (0.0,), rates: Sequence[float] = ()):
        """Modal state space (2.26): x_k = (η_0, η̇_0, …, η_n, η̇_n).

        Parameters
        ----------
        positions : sequence of float
            Locations of position sensors (absolute displacement v, as (3.5)).
        rates : sequence of float
            Locations of rate sensors (v̇).

        Returns
        -------
        control.StateSpace
            Order 2(n + 1), input f, outputs the position then the rate sensors.
        """
        import control

        Om, V = self.modal_basis()
        n1 = self.n_modes + 1
        A = np.zeros((2 * n1, 2 * n1))
        for j in range(n1):
            A[2 * j, 2 * j + 1] = 1.0
            A[2 * j + 1, 2 * j] = -Om[j] ** 2
        Bm = V.T @ self.F / self.beam.mass
        B = np.zeros((2 * n1, 1))
        B[1::2, 0] = Bm[:, 0]
        rows = []
        pos = list(np.atleast_1d(positions)) if len(np.atleast_1d(positions)) else []
        rat = list(np.atleast_1d(rates)) if len(np.atleast_1d(rates)) else []
        if not pos and not rat:
            raise ValueError("at least one position or rate sensor is needed")
        for xj in pos:
            r = np.zeros(2 * n1)
            r[0::2] = (self.output_matrix(xj) @ V)[0]
            rows.append(r)
        for xj in rat:
            r = np.zeros(2 * n1)
            r[1::2] = (self.output_matrix(xj) @ V)[0]
            rows.append(r)
        C = np.array(rows)
        return control.ss(A, B, C, np.zeros((C.shape[0], 1)))


def _lambda_to_s(coeffs: list) -> list[float]:
    """Descending coefficients in λ = s² → descending coefficients in s."""
    out: list[float] = []
    for c in coeffs:
        out += [float(c), 0.0]
    return out[:-1]


# --------------------------------------------------------------------------
# the secular polynomial (3.14) in ball arithmetic
# --------------------------------------------------------------------------


def secular_basis(omega2: Sequence, prec: int = 128):
    """The x-independent part of (3.14): P(λ) = Π(λ + ω_i²) and λ Π_{j≠i}(λ + ω_j²).

    ``omega2`` are arb balls or exact floats (taken at their binary value).
    Built with prefix and suffix products, O(n²) ball operations.  Returns
    ``(P, others)`` as ``flint.arb_poly`` (ascending coefficients).
    """
    import flint

    with flint.ctx.workprec(prec):
        lin = [flint.arb_poly([w if isinstance(w, flint.arb) else flint.arb(float(w)), 1])
               for w in omega2]
        pre = [flint.arb_poly([1])]
        for p in lin:
            pre.append(pre[-1] * p)
        suf = [flint.arb_poly([1])]
        for p in reversed(lin):
            suf.append(suf[-1] * p)
        suf = suf[::-1]
        lam = flint.arb_poly([0, 1])
        others = tuple(lam * pre[i] * suf[i + 1] for i in range(len(lin)))
        return pre[-1], others


def secular_poly(omega2: Sequence, K: Sequence, prec: int = 128, basis=None):
    """Π(λ + ω_i²) − λ Σ K_i Π_{j≠i}(λ + ω_j²), eqs. (3.8)/(3.14) of [Thesis]_, as an arb_poly.

    The numerator of every plant of class (3.3): ω_i² > 0 and residues K_i
    (arb balls or exact floats).  ``basis`` is :func:`secular_basis` of
    ``omega2`` when the caller has it cached.  Ascending coefficients.

    Examples
    --------
    n = 1: (λ + ω²) − K λ, i.e. coefficients ω² and 1 − K:

    >>> p = secular_poly([4.0], [0.25])
    >>> [float(c.mid()) for c in p.coeffs()]
    [4.0, 0.75]
    """
    import flint

    P, others = secular_basis(omega2, prec) if basis is None else basis
    if len(K) != len(others):
        raise ValueError(f"need one residue per mode: {len(others)} modes, {len(K)} residues")
    with flint.ctx.workprec(prec):
        acc = flint.arb_poly([0])
        for k, o in zip(K, others):
            acc += o * (k if isinstance(k, flint.arb) else flint.arb(float(k)))
        return P - acc


@functools.lru_cache(maxsize=64)
def _modal_balls_cached(length: float, EI: float, rho: float, n: int, prec: int):
    import flint

    from .modes import Phi_arb, kL_arb

    with flint.ctx.workprec(prec):
        scale = flint.arb(EI) / (flint.arb(rho) * flint.arb(length) ** 4)
        w2 = tuple(kL_arb(i, prec) ** 4 * scale for i in range(1, n + 1))
        Ph = tuple(Phi_arb(i, prec) for i in range(1, n + 1))
    P, others = secular_basis(w2, prec)
    return w2, Ph, P, others


def modal_balls(beam: Beam, n: int, prec: int = 128):
    """Certified ω_i², Φ_i (arb) and the x-independent polynomials of (3.14).

    Returns ``(omega2, Phi, P, others)``: ball lists ω_i², Φ_i, the ``arb_poly``
    P(λ) = Π(λ + ω_i²) and ``others[i]`` = λ Π_{j≠i}(λ + ω_j²)
    (:func:`secular_basis`).  The beam data are taken as exact binary numbers.
    """
    beam = _check_beam(beam)
    n = _validate.mode_number(n, "n")
    return _modal_balls_cached(beam.length, beam.EI, beam.rho, n, _validate.prec(prec, minimum=16))


def sensor_gains(beam: Beam, n: int, x, prec: int = 128) -> list:
    """K_i = Φ_i φ_i(x_j), i = 1..n, as arb balls (Theorem 3.1 of [Thesis]_).

    ``x`` is a float (taken exactly) or an arb ball; the float64 version is
    :meth:`BeamModel.gains`.
    """
    import flint

    from .modes import mode_shape_ball

    beam = _check_beam(beam)
    if not isinstance(x, flint.arb):
        x = _validate.position(x, beam.length)
    _w2, Ph, _P, _o = modal_balls(beam, n, prec)
    with flint.ctx.workprec(prec):
        t = (x if isinstance(x, flint.arb) else flint.arb(x)) / flint.arb(beam.length)
        return [Ph[i - 1] * mode_shape_ball(i, t, prec) for i in range(1, n + 1)]


def numerator_poly(beam: Beam, n: int, x, prec: int = 128, gains=None):
    """a_n(λ) of (3.8) as an ``arb_poly`` (ascending coefficients), gain 1/(ρL) excluded.

    ``gains`` replaces the residues K_i = Φ_iφ_i(x) (then ``x`` is unused).
    """
    w2, _Ph, P, others = modal_balls(beam, n, prec)
    K = gains if gains is not None else sensor_gains(beam, n, x, prec)
    return secular_poly(w2, K, prec, basis=(P, others))


def denominator_poly(beam: Beam, n: int, prec: int = 128):
    """d_n(λ) = a_n with K_i → Φ_i² (the invariant poles, without the root λ = 0).

    The Schur complement of M in (2.20): det(λM + K) = λ d_n(λ).
    """
    import flint

    _w2, Ph, _P, _o = modal_balls(beam, n, prec)
    with flint.ctx.workprec(prec):
        sq = [p * p for p in Ph]
    return numerator_poly(beam, n, 0.0, prec, gains=sq)


def _arb_to_float(c, what: str) -> float:
    """The float64 nearest the ball's midpoint; OverflowError if it is out of range."""
    v = float(c.mid())
    if not math.isfinite(v):
        raise OverflowError(f"{what} ({c.mid().str(5, radius=False)}) is outside the float64 "
                            "range; use digits= for an mpmath result")
    return v


def _arb_to_mpf(c) -> mpmath.mpf:
    """The ball's midpoint as an mpmath number (exact: a binary number)."""
    man, exp = c.mid().man_exp()
    return mpmath.ldexp(mpmath.mpf(int(man)), int(exp))


def _arb_from_mp(value):
    """An exact arb from an mpmath number, or a float or int (its binary mantissa and exponent).

    Exact at any flint precision of at least the mantissa's bits (mpmath's working
    precision for a number it computed).  The sign comes from ``_mpf_``: mpmath's
    ``man_exp`` gives the mantissa's magnitude.
    """
    import flint

    if not isinstance(value, mpmath.mpf):
        with mpmath.workprec(80):      # a float or int converts exactly
            value = mpmath.mpf(value)
    sign, man, exp, _ = value._mpf_
    if not man:
        return flint.arb(0)
    return flint.arb(flint.fmpz(-int(man) if sign else int(man))) * flint.arb(2) ** int(exp)

