"""State-space H∞ cross-check of Kwakernaak's minimax design (§3.2 of [Thesis]_), and its figures.

The minimax problem (3.19) — minimise ``sup_ω |VS|² + |WT|²`` over stabilising
compensators — is the mixed-sensitivity H∞ problem for the stacked
[VS; WT]: its optimal ‖·‖∞ is λ of the stabilising equalizer (3.20).  Here it
is solved a second, independent way with slycot's H∞ solver (SB10AD, through
python-control's :func:`control.mixsyn` / :func:`control.hinfsyn`).

Two things stand in the way and are dealt with explicitly:

* **jω-axis singularities.**  The weights (3.21) contain the imaginary-axis
  poles Φ₀, Ψ₀ of the plant (assumption d)).  The state-space (Glover–Doyle)
  solution requires (A, B₁, C₂, D₂₁) to have no invariant zeros on the
  imaginary axis and every unstable weight state to be detectable from the
  measurement; both fail for jω-axis plant poles and weight poles
  (SB10AD stops: ``the matrix |A − jωI B₁; C₂ D₂₁| had not full row rank``).
  :func:`shifted_problem` moves every imaginary-axis root r of Φ, Ψ, β₁, β₂ to
  r − ε (the substitution s → s + ε in the factors Φ₀, Ψ₀ only), giving a
  problem without axis singularities that satisfies a)–d) with Φ₀ = Ψ₀ = 1
  and tends to the original as ε → 0.  Kwakernaak's method needs no shift.
* **an improper weight.**  W = (τ₂s)^{m+2}/Ψ of (3.26) is improper, so it
  cannot be mixsyn's T weight W₃.  Since T = P·KS, W·T = (WP)·KS exactly, and
  WP = τ₂^{m+2}s^{m+2}/Φ is proper (assumption a): a₂ = b₂ + e): it is passed as
  the KS weight W₂ and W₃ is not used.  The H∞ norm of [W₁S; W₂KS] is then
  exactly ``sup_ω (|VS|² + |WT|²)^{1/2}``.

SB10AD's γ is the end of a bisection in which a γ is accepted when *its
controller's closed loop is stable* (``job=3``), not when the γ-suboptimal
Riccati conditions are certified; it can therefore report a γ below the
optimum.  Every :class:`HinfResult` carries an independent check: the cost
``sup_ω (|VS|² + |WT|²)^{1/2}`` that the returned controller actually achieves
(dense logarithmic grid, a lower bound of the true supremum) and the
closed-loop poles.

References
----------
.. [Thesis] ``shared/seeds/000_42def49a44f32580.txt``, §3.2.
"""
from __future__ import annotations

import importlib.util
import time
from dataclasses import dataclass, field
from typing import Sequence

import numpy as np

from .errors import HinfError
from .minimax import (
    MinimaxResult,
    Weights,
    _shift_axis,
    minimax_parametrized,
    stable_params_from_poly,
)
from .polynomials import AXIS_TOL, as_poly, cancel_common_roots, polymul

__all__ = [
    "HAVE_SLYCOT",
    "shift_axis",
    "shifted_problem",
    "HinfResult",
    "mixsyn_design",
    "mixsyn_closed_loop",
    "MixsynLimit",
    "mixsyn_limit",
    "equalizer_shift_track",
    "ShiftRow",
    "mixsyn_sweep",
    "cost_profile",
]

HAVE_SLYCOT: bool = importlib.util.find_spec("slycot") is not None
"""slycot (SB10AD, python-control's H∞ solver) is importable; detected once at import."""


def shift_axis(p, eps: float) -> np.ndarray:
    """p with its imaginary-axis factor p₀(s) replaced by p₀(s + ε).

    p = g p₋ p₀ p₊ (:func:`flexsym.polynomials.split_by_axis`, tolerance
    :data:`~flexsym.polynomials.AXIS_TOL`); every root jω of p₀ becomes
    −ε + jω, the other roots are kept.

    Examples
    --------
    >>> shift_axis([1.0, 0.0, 4.0, 0.0, 0.0], 0.1)    # s²(s²+4) -> (s+.1)²((s+.1)²+4)
    array([1.    , 0.4   , 4.06  , 0.804 , 0.0401])
    """
    if not (eps >= 0 and np.isfinite(eps)):
        raise ValueError("eps must be finite and ≥ 0")
    return _shift_axis(p, float(eps))


def shifted_problem(num, den, weights: Weights, eps: float) -> tuple[np.ndarray, np.ndarray, Weights]:
    """The minimax problem with every imaginary-axis singularity moved left by ε.

    Returns (Ψ_ε, Φ_ε, weights_ε): the imaginary-axis factors Φ₀, Ψ₀ of the
    plant and of β₁, β₂ (3.21) are shifted by :func:`shift_axis`; α₁, α₂ are
    unchanged.  For the weights (3.26), β₁ = τ₁²Φ and β₂ = Ψ become τ₁²Φ_ε and
    Ψ_ε, so assumption d) holds for the shifted plant (Φ₀ = Ψ₀ = 1).
    """
    Psi, Phi = as_poly(num), as_poly(den)
    w = weights
    we = Weights(w.alpha1, shift_axis(w.beta1, eps), w.alpha2, shift_axis(w.beta2, eps),
                 label=f"{w.label} shifted by eps={eps:g}")
    return shift_axis(Psi, eps), shift_axis(Phi, eps), we


@dataclass(frozen=True)
class HinfResult:
    """One state-space H∞ design for the ε-shifted minimax problem, with an independent check."""

    eps: float
    gamma: float                 # SB10AD's γ estimate
    rcond: np.ndarray            # SB10AD's reciprocal condition estimates (4)
    controller: object = field(repr=False)   # python-control StateSpace K (u = K·e)
    achieved: float = np.nan     # sup_ω (|V_εS|² + |W_εT|²)^{1/2} of K on P_ε (dense grid, K in
    #                              high-precision zero/pole/gain form)
    achieved_min: float = np.nan  # inf_ω of the same (flat ⟺ equalizer)
    closed_loop_poles: np.ndarray = field(default_factory=lambda: np.zeros(0, complex), repr=False)
    stable: bool = False         # closed loop of K and P_ε stable (eigenvalues with 40 digits)
    realization: str = "augw"
    seconds: float = 0.0

    @property
    def consistent(self) -> bool:
        """γ is attained by its own controller (``|achieved/γ − 1| ≤ 1e-3``), the loop stable."""
        return bool(self.stable and abs(self.achieved / self.gamma - 1.0) <= 1e-3)


def _second_weight(num, den, w: Weights, on: str):
    """The C·S weight (numerator, denominator): W·P for ``on="T"`` (W·T = (W·P)·C·S), W_u for "KS"."""
    if on not in ("T", "KS"):
        raise ValueError(f"on must be 'T' or 'KS', got {on!r}")
    Psi, Phi = as_poly(num), as_poly(den)
    if on == "KS":
        return cancel_common_roots(w.alpha2, w.beta2)
    return cancel_common_roots(polymul(w.alpha2, Psi), polymul(w.beta2, Phi))


def _lift_order(num, den, w: Weights, on: str) -> int:
    """How many poles (s + a) the plant must take so that the C·S weight becomes proper."""
    wn, wd = _second_weight(num, den, w, on)
    return max(0, wn.size - wd.size)


def _weight_tfs(num, den, w: Weights, on: str = "T", lift: int = 0, a: float = 1.0):
    """(P, V, W₂) as python-control transfer functions, W₂ the C·S weight; with ``lift`` = k the
    plant and W₂ carry F = 1/(s + a)^k (P·F, W₂·F proper; the compensator is then F·K̃)."""
    import control

    Psi, Phi = as_poly(num), as_poly(den)
    wn, wd = _second_weight(Psi, Phi, w, on)
    F = np.poly(-a * np.ones(lift)) if lift else np.ones(1)
    if wn.size > polymul(wd, F).size:
        raise ValueError(f"the C·S weight {'W·P' if on == 'T' else 'W_u'} is improper by "
                         f"{wn.size - wd.size}: pass lift >= {wn.size - wd.size}")
    return (control.tf(Psi, polymul(Phi, F)), control.tf(w.alpha1, w.beta1),
            control.tf(wn, polymul(wd, F)))


def _minimal_generalized_plant(P, V, WP):
    """[z₁; z₂; e] = [[V, −VP], [0, WP], [1, −P]] [w; u] with P and WP sharing their states."""
    import control

    Pn, Pd = np.asarray(P.num[0][0], float), np.asarray(P.den[0][0], float)
    Wn, Wd = np.asarray(WP.num[0][0], float), np.asarray(WP.den[0][0], float)
    Pj = control.ss(control.tf([[Pn], [Wn]], [[Pd], [Wd]]))
    Vs = control.ss(V)
    Ap, Bp, Cp, Dp = Pj.A, Pj.B, Pj.C, Pj.D
    Av, Bv, Cv, Dv = Vs.A, Vs.B, Vs.C, Vs.D
    n1, n2 = Ap.shape[0], Av.shape[0]
    A = np.block([[Ap, np.zeros((n1, n2))], [-Bv @ Cp[:1], Av]])
    B = np.block([[np.zeros((n1, 1)), Bp], [Bv, -Bv * Dp[0, 0]]])
    C = np.block([[-Dv * Cp[:1], Cv], [Cp[1:], np.zeros((1, n2))], [-Cp[:1], np.zeros((1, n2))]])
    D = np.array([[Dv[0, 0], -Dv[0, 0] * Dp[0, 0]], [0.0, Dp[1, 0]], [1.0, -Dp[0, 0]]])
    return control.ss(A, B, C, D)


def cost_profile(num, den, weights: Weights, K, omega, *, on: str = "T") -> tuple[np.ndarray, np.ndarray]:
    """``|V S(jω)|²`` and ``|W T(jω)|²`` (or ``|W_u K S(jω)|²``) of a controller K on P = Ψ/Φ.

    K is a python-control LTI system with u = K·e (or a (μ, p, D) triple of
    ``_eig_form_hp``).  S = 1/(1 + PK), T = PK/(1 + PK); W·T is evaluated as
    (WP)·K·S so the improper W of (3.26) and the cancelled axis factors cause no 0/0
    (an improper C·S weight is evaluated as a polynomial ratio, K·S decaying).
    """
    return _cost_from_response(num, den, weights, _freq(K, omega), omega, on)


def _cost_from_response(num, den, weights: Weights, Ks, omega, on: str):
    wn, wd = _second_weight(num, den, weights, on)
    s = 1j * np.asarray(omega, float)
    P = np.polyval(as_poly(num), s) / np.polyval(as_poly(den), s)
    S = 1.0 / (1.0 + P * Ks)
    V = np.polyval(weights.alpha1, s) / np.polyval(weights.beta1, s)
    W2 = np.polyval(wn, s) / np.polyval(wd, s)
    return np.abs(V * S) ** 2, np.abs(W2 * Ks * S) ** 2


def _freq(K, omega) -> np.ndarray:
    """K(jω) for a python-control LTI or an (μ, p, D) triple of :func:`_eig_form_hp`."""
    s = 1j * np.asarray(omega, float)
    if isinstance(K, tuple):
        mu, p, d = K
        out = np.ones(s.shape, complex)
        for mi, pi in zip(mu, p):
            out = out * ((s - mi) / (s - pi))
        return out - 1.0 + d
    import control

    return np.asarray(control.frequency_response(K, np.asarray(omega, float)).complex).reshape(-1)


def _eig_form_hp(K, dps: int = 40):
    """(μ, p, D) with K(s) = Π(s − μ_i)/Π(s − p_i) − 1 + D, eigenvalues with ``dps`` digits.

    For SISO K = (A, B, C, D): det(sI − A + BC) = det(sI − A)(1 + C(sI − A)⁻¹B),
    so μ = eig(A − BC), p = eig(A) (mpmath).  Evaluating the ratio as a
    product of factors (s − μ_i)/(s − p_i) avoids the float64 cancellation of
    the solver's realization (entries spanning ≈ 10¹² in magnitude), which
    makes ``frequency_response`` wrong by ~1 % at low frequency.  The
    subtraction of 1 is harmless while |K| ≳ 1e-6, true on the grids used here.
    """
    import mpmath

    A, B, C, D = (np.asarray(M, float) for M in (K.A, K.B, K.C, K.D))
    if A.size == 0:
        return np.zeros(0, complex), np.zeros(0, complex), float(D[0, 0])
    with mpmath.workdps(dps):   # A − BC formed in high precision too (float64 B·C rounds ~1e-6 here)
        M = mpmath.matrix(A.tolist()) - mpmath.matrix(B.tolist()) * mpmath.matrix(C.tolist())
        mu = _mp_eigvals(M)
    return mu, _eig_hp(A, dps), float(D[0, 0])


def _mp_eigvals(M) -> np.ndarray:
    """Eigenvalues of a real mpmath matrix as complex128, computed at mpmath's working precision.

    The entries are taken exactly into arb balls and the eigenvalues enclosed by
    Arb's ``acb_mat_eig_multiple`` (certified: every eigenvalue, counted with
    multiplicity, lies in the returned balls; the radii here are ≈ 1e-25 or
    smaller at 40 digits) — ten times faster than ``mpmath.eig``'s QR.  The
    ball midpoints are rounded to complex128.  If Arb cannot isolate the
    eigenvalues (clusters closer than the precision resolves), mpmath's QR at
    the same precision is used, as before.  (mpmath.eig mishandles 0×0 and 1×1
    matrices; those are answered directly.)
    """
    import mpmath

    if M.rows == 0:
        return np.zeros(0, complex)
    if M.rows == 1:
        return np.array([complex(M[0, 0])])
    enclosed = _arb_eigvals(M, mpmath.mp.prec)
    if enclosed is not None:
        return enclosed
    return np.array([complex(e) for e in mpmath.eig(M, left=False, right=False)])


def _arb_eigvals(M, prec: int) -> np.ndarray | None:
    """Midpoints of :func:`_arb_eig_balls`, each part the nearest double (None if not isolated).

    Where an eigenvalue is exactly halfway between two doubles (e.g. (a + d)/2 of a 2 × 2
    matrix) the midpoint and mpmath's QR value may round to neighbours, one ulp apart.
    """
    import mpmath

    from .model import _arb_to_mpf

    balls = _arb_eig_balls(M, prec)
    if balls is None:
        return None
    # the midpoints exactly (≤ prec bits); mpmath's complex() rounds to nearest, ties to even
    with mpmath.workprec(max(int(prec), 53)):
        return np.array([complex(mpmath.mpc(_arb_to_mpf(e.real), _arb_to_mpf(e.imag)))
                         for e in balls])


def _arb_eig_balls(M, prec: int) -> list | None:
    """Arb's certified eigenvalue balls (``acb``) of the real mpmath matrix M at ``prec`` bits.

    None when Arb cannot isolate them (or an entry is not a finite real).
    """
    import flint

    from .model import _arb_from_mp

    with flint.ctx.workprec(max(int(prec), 53)):
        try:
            A = flint.acb_mat([[_arb_from_mp(M[i, j]) for j in range(M.cols)]
                               for i in range(M.rows)])
            E = A.eig(multiple=True)
        except (ValueError, AttributeError, TypeError):   # not isolated; mpc or special entries
            return None
    return list(E) if all(e.is_finite() for e in E) else None


def _omega_grid(num, den, weights, n=20001):
    r = np.concatenate([np.roots(as_poly(p)) for p in (num, den, weights.alpha1, weights.beta1,
                                                        weights.alpha2, weights.beta2) if as_poly(p).size > 1])
    a = np.abs(r[np.abs(r) > 1e-12])
    lo, hi = (a.min(), a.max()) if a.size else (1.0, 1.0)
    return np.logspace(np.log10(lo) - 3, np.log10(hi) + 3, n)


def _augw_plant(P, V, W2):
    """The generalized plant of :func:`control.mixsyn` (``augw``): P, V and W₂ with separate states."""
    import control

    Ps, Vs, Ws = control.ss(P), control.ss(V), control.ss(W2)
    Ap, Bp, Cp, Dp = Ps.A, Ps.B, Ps.C, Ps.D
    Av, Bv, Cv, Dv = Vs.A, Vs.B, Vs.C, Vs.D
    Aw, Bw, Cw, Dw = Ws.A, Ws.B, Ws.C, Ws.D
    n1, n2, n3 = Ap.shape[0], Av.shape[0], Aw.shape[0]
    A = np.block([[Ap, np.zeros((n1, n2)), np.zeros((n1, n3))],
                  [-Bv @ Cp, Av, np.zeros((n2, n3))],
                  [np.zeros((n3, n1)), np.zeros((n3, n2)), Aw]])
    B = np.block([[np.zeros((n1, 1)), Bp], [Bv, -Bv @ Dp], [np.zeros((n3, 1)), Bw]])
    C = np.block([[-Dv @ Cp, Cv, np.zeros((1, n3))], [np.zeros((1, n1 + n2)), Cw],
                  [-Cp, np.zeros((1, n2 + n3))]])
    D = np.block([[Dv, -Dv @ Dp], [np.zeros((1, 1)), Dw], [np.ones((1, 1)), -Dp]])
    return A, B, C, D


def _check_stabilisable(A, B2, C2, realization: str) -> None:
    """PBH tests before SB10AD, whose γ-iteration does not return when they fail.

    (A, B₂) must be stabilisable (every mode with Re λ > 0 moved by u) and every
    mode with Re λ > 0 detectable from the measurement; imaginary-axis modes are
    left to SB10AD, which reports them (its rank conditions on the jω axis).
    """
    n = A.shape[0]
    if n == 0:
        return
    scale = max(1.0, float(np.linalg.norm(A, 2)))
    for lam in np.linalg.eigvals(A):
        tol = AXIS_TOL * max(1.0, abs(lam))
        if lam.real <= tol:     # stable, or on the axis (SB10AD's own rank tests report those)
            continue
        M = A - lam * np.eye(n)
        sv = np.linalg.svd(np.hstack([M, B2]), compute_uv=False)
        if sv[-1] <= 1e-10 * scale:
            hint = (" (realization='augw' gives the C·S weight its own copy of the plant's unstable "
                    "poles; use realization='minimal')" if realization == "augw" else "")
            raise HinfError(f"the generalized plant is not stabilisable: its mode at {lam:.6g} is not "
                            f"moved by the control input, so no H∞ controller exists and SB10AD's "
                            f"γ-iteration would not terminate{hint}")
        if lam.real > tol:
            sv = np.linalg.svd(np.vstack([M, C2]), compute_uv=False)
            if sv[-1] <= 1e-10 * scale:
                raise HinfError(f"the generalized plant is not detectable: its unstable mode at {lam:.6g} "
                                "is not seen by the measurement (an unstable weight pole that is not a "
                                "plant pole?)")


def _frequency_scale(num, den, weights: Weights) -> float:
    r = np.concatenate([np.roots(as_poly(p)) for p in (num, den, weights.alpha1, weights.beta1,
                                                        weights.alpha2, weights.beta2) if as_poly(p).size > 1])
    a = np.abs(r[np.abs(r) > 1e-12])
    return float(np.exp(np.mean(np.log(a)))) if a.size else 1.0


def mixsyn_design(num, den, weights: Weights, eps: float, *, on: str = "T", realization: str = "augw",
                  n_grid: int = 20001) -> HinfResult:
    """Mixed-sensitivity H∞ design (slycot SB10AD) of the ε-shifted minimax problem.

    Parameters
    ----------
    num, den : array_like
        Plant Ψ/Φ (descending powers).
    weights : Weights
        V = α₁/β₁ and the second weight α₂/β₂ (W on T, or W_u on C·S) of (3.21) of
        [Thesis]_ (unshifted).
    eps : float
        Shift of the imaginary-axis singularities (:func:`shifted_problem`);
        ``eps = 0`` is the problem itself, which SB10AD rejects whenever the
        plant or the weights have imaginary-axis poles.
    on : {"T", "KS"}
        The second weight multiplies T (passed to SB10AD as the C·S weight W·P,
        since W·T = (W·P)·C·S) or C·S.
    realization : {"augw", "minimal"}
        ``"augw"``: :func:`control.mixsyn` (P, W₁ = V_ε, W₂ = the C·S weight,
        W₃ = None) — python-control's augmented plant with separate states for
        P, W₁, W₂; ``"minimal"``: :func:`control.hinfsyn` on the generalized
        plant in which P and W₂ share their states (needed when W₂ = W·P
        carries an unstable plant pole).
    n_grid : int
        Frequencies of the independent check of the attained cost.

    Returns
    -------
    HinfResult
        γ, the compensator, the cost it attains, its closed-loop poles.

    Raises
    ------
    HinfError
        When SB10AD rejects the problem (its message names the failed rank
        condition), or the generalized plant is not stabilisable/detectable (then
        SB10AD would never return; checked before calling it).

    Notes
    -----
    An improper C·S weight (an improper W·P, or W_u, by k degrees — e.g. (3.26)
    on a plant of relative degree ≠ 2) cannot be given to SB10AD.  The plant and
    the weight then take F = 1/(s + a)^k (a the frequency scale of the data):
    compensators K of relative degree ≥ k and proper K̃ = K/F correspond one to
    one, with the same loop P·K = (P·F)·K̃, the same S, the same C·S weight
    response and the same closed loop, so the optimum is unchanged.

    Examples
    --------
    A 1×1 problem (P = 1/(s + 1), V = 1, W_u = 0.5(s + 1)/(s + 1) = 0.5): SB10AD's γ
    is attained by its own controller:

    >>> h = mixsyn_design([1.0], [1.0, 1.0], Weights([1.0], [1.0], [0.5], [1.0]), 0.0, on="KS")
    >>> h.stable, bool(abs(h.achieved / h.gamma - 1) < 1e-3)
    (True, True)

    With an unstable plant, ``augw`` cannot work (W·P's copy of the pole 1 is not
    stabilisable); the error says so instead of SB10AD running forever:

    >>> mixsyn_design([1.0], [1.0, -1.0], Weights([1.0], [1.0], [0.5, 0.5], [1.0]), 0.0)
    Traceback (most recent call last):
        ...
    flexsym.errors.HinfError: the generalized plant is not stabilisable: its mode at 1 is not moved by the control input, so no H∞ controller exists and SB10AD's γ-iteration would not terminate (realization='augw' gives the C·S weight its own copy of the plant's unstable poles; use realization='minimal')
    >>> mixsyn_design([1.0], [1.0, -1.0], Weights([1.0], [1.0], [0.5, 0.5], [1.0]), 0.0,
    ...               realization="minimal").stable
    True
    """
    if not HAVE_SLYCOT:
        raise ImportError("mixsyn_design needs slycot (python-control's H∞ solver)")
    if realization not in ("augw", "minimal"):
        raise ValueError("realization must be 'augw' or 'minimal'")
    if on not in ("T", "KS"):
        raise ValueError(f"on must be 'T' or 'KS', got {on!r}")
    import warnings

    import control

    Pn, Pd, we = shifted_problem(num, den, weights, eps)
    k = _lift_order(Pn, Pd, we, on)
    a = _frequency_scale(num, den, weights)
    P, V, W2 = _weight_tfs(Pn, Pd, we, on, lift=k, a=a)
    if realization == "augw":
        A, B, C, _ = _augw_plant(P, V, W2)
        gen = None
    else:
        gen = _minimal_generalized_plant(P, V, W2)
        A, B, C = gen.A, gen.B, gen.C
    _check_stabilisable(np.asarray(A), np.asarray(B)[:, -1:], np.asarray(C)[-1:, :], realization)
    t0 = time.perf_counter()
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", FutureWarning)   # augw uses the deprecated connect()
            if realization == "augw":
                K, _, (gam, rcond) = control.mixsyn(P, w1=V, w2=W2)
            else:
                K, _, gam, rcond = control.hinfsyn(gen, 1, 1)
    except Exception as exc:  # slycot raises SlycotArithmeticError / SlycotParameterError
        if type(exc).__module__.startswith("slycot") or "slycot" in type(exc).__name__.lower():
            raise HinfError(" ".join(str(exc).split())) from exc
        raise
    dt = time.perf_counter() - t0
    omega = _omega_grid(Pn, Pd, we, n_grid)
    Fjw = 1.0 / np.polyval(np.poly(-a * np.ones(k)), 1j * omega) if k else 1.0
    Ks = Fjw * _freq(_eig_form_hp(K), omega)
    zs, zt = _cost_from_response(Pn, Pd, we, Ks, omega, on)
    Z = zs + zt
    cl = _closed_loop_poles_hp(control.ss(P), K)
    if k:   # the compensator of the original plant, u = F·K̃·e
        K = control.series(K, control.ss(control.tf([1.0], np.poly(-a * np.ones(k)))))
    return HinfResult(float(eps), float(gam), np.asarray(rcond, float), K, float(np.sqrt(Z.max())),
                      float(np.sqrt(Z.min())), cl, bool(np.all(cl.real < 0)), realization, dt)


def mixsyn_closed_loop(num, den, weights: Weights, eps: float, *, on: str = "T") -> np.ndarray:
    """The closed-loop polynomial of slycot's H∞ compensator for the ε-shifted problem.

    ``realization="augw"`` when the generalized plant allows it, else
    ``"minimal"``; used by :func:`flexsym.minimax.mixed_sensitivity` as a
    starting point (its roots approximate the optimal closed loop, plus
    the poles the optimum drops).

    Parameters
    ----------
    num, den : array_like
        Plant, descending powers of s.
    weights : Weights
        V and the second weight.
    eps : float
        Shift of the imaginary-axis singularities (0 when there are none).
    on : {"T", "KS"}
        Whether the second weight multiplies T or C·S.

    Returns
    -------
    numpy.ndarray
        The monic polynomial whose roots are the closed-loop poles (real coefficients).

    Examples
    --------
    For P = 1/(s + 1), V = 1, W_u = 0.5 the closed loop has one pole per plant and
    compensator state, all stable:

    >>> chi = mixsyn_closed_loop([1.0], [1.0, 1.0], Weights([1.0], [1.0], [0.5], [1.0]), 0.0, on="KS")
    >>> bool(np.all(np.roots(chi).real < 0))
    True
    """
    try:
        h = mixsyn_design(num, den, weights, eps, on=on, realization="augw", n_grid=2001)
    except HinfError:
        h = mixsyn_design(num, den, weights, eps, on=on, realization="minimal", n_grid=2001)
    return np.real(np.poly(h.closed_loop_poles))


@dataclass(frozen=True)
class MixsynLimit:
    """slycot's γ for a problem, directly or extrapolated from ε-shifted problems to ε → 0."""

    gamma: float                 # γ at ε = 0, or the polynomial extrapolation of γ(ε) to ε = 0
    designs: tuple               # the HinfResult of every ε used
    extrapolated: bool           # True when the problem needed the shift
    spread: float                # |γ₀ − γ₀'|/γ₀ with one point fewer: the extrapolation's own error estimate

    @property
    def consistent(self) -> bool:
        """Every design stabilises and attains its γ to 1e-3 (see :attr:`HinfResult.consistent`)."""
        return all(h.consistent for h in self.designs)


def _needs_shift(num, den, w: Weights) -> bool:
    from .polynomials import split_by_axis

    return any(split_by_axis(p).zero.size > 1 for p in (num, den, w.beta1, w.beta2))


def _neville0(x, y) -> float:
    """The interpolating polynomial through (x_i, y_i) evaluated at 0 (Neville)."""
    x, p = list(map(float, x)), list(map(float, y))
    n = len(x)
    for k in range(1, n):
        for i in range(n - k):
            p[i] = (x[i + k] * p[i] - x[i] * p[i + 1]) / (x[i + k] - x[i])
    return p[0]


def mixsyn_limit(num, den, weights: Weights, *, on: str = "T", eps: Sequence[float] | None = None,
                 realization: str | None = None) -> MixsynLimit:
    """slycot's optimum γ for the problem itself: at ε = 0 when it applies, else γ(ε) extrapolated to 0.

    Plants and weights with imaginary-axis roots violate SB10AD's rank conditions,
    so the problem is shifted (:func:`shifted_problem`) by ε = 0.04·ω_s, halved
    until four designs are self-consistent (SB10AD's controller stabilises and
    attains its γ to 1e-3; larger shifts of lightly damped plants make SB10AD
    accept γ below the optimum), ω_s the frequency scale of the data; the
    interpolating cubic of γ(ε) is evaluated at ε = 0.  The optimum of the
    shifted problem is a smooth function of ε (its data are polynomial in ε), so
    the error is O(ε⁴); the polynomial through the smaller shifts gives the
    error estimate ``spread``.

    Parameters
    ----------
    num, den : array_like
        Plant, descending powers of s.
    weights : Weights
        V and the second weight.
    on : {"T", "KS"}
        Whether the second weight multiplies T or C·S.
    eps : sequence of float, optional
        The shifts (absolute), at least 2, all used; default as above.
    realization : {"augw", "minimal"}, optional
        Passed to :func:`mixsyn_design`; default "augw" when the generalized plant
        allows it, else "minimal".

    Returns
    -------
    MixsynLimit
        γ₀, the designs, whether extrapolated, and the extrapolation's spread.

    Examples
    --------
    The double integrator of Example 3.2 of [Thesis]_ (τ₁ = τ₂ = 1): SB10AD cannot
    take it at ε = 0; the extrapolated γ agrees with Kwakernaak's λ = 2.396525…
    (Table 3.1's stable solution):

    >>> from flexsym.minimax import double_integrator_weights
    >>> lim = mixsyn_limit([1.0], [1.0, 0.0, 0.0], double_integrator_weights(1.0, 1.0))
    >>> lim.extrapolated, bool(abs(lim.gamma / 2.39652524017 - 1) < 1e-6)
    (True, True)
    """
    if not HAVE_SLYCOT:
        raise ImportError("mixsyn_limit needs slycot (python-control's H∞ solver)")

    def design(e):
        if realization is not None:
            return mixsyn_design(num, den, weights, e, on=on, realization=realization, n_grid=4001)
        try:
            return mixsyn_design(num, den, weights, e, on=on, realization="augw", n_grid=4001)
        except HinfError as exc:
            if "stabilisable" not in str(exc) and "detectable" not in str(exc):
                raise
            return mixsyn_design(num, den, weights, e, on=on, realization="minimal", n_grid=4001)

    if not _needs_shift(num, den, weights):
        h = design(0.0)
        return MixsynLimit(h.gamma, (h,), False, 0.0)
    if eps is not None:
        es = sorted((float(e) for e in eps), reverse=True)
        if len(es) < 2 or min(es) <= 0:
            raise ValueError("eps needs at least two positive shifts")
        hs = [design(e) for e in es]
    else:   # halve ε from 0.04·ω_s until four designs are self-consistent (at most 8 designs)
        e, hs = 0.04 * _frequency_scale(num, den, weights), []
        for _ in range(8):
            try:
                h = design(e)
            except HinfError:
                h = None
            if h is not None and h.consistent:
                hs.append(h)
                if len(hs) == 4:
                    break
            e /= 2
        if len(hs) < 2:
            raise HinfError("SB10AD gave fewer than two self-consistent designs of the shifted problem")
    es = [h.eps for h in hs]
    g0 = _neville0(es, [h.gamma for h in hs])
    g1 = _neville0(es[1:], [h.gamma for h in hs[1:]]) if len(es) > 2 else hs[-1].gamma
    return MixsynLimit(float(g0), tuple(hs), True, float(abs(g0 - g1) / abs(g0)))


def _closed_loop_poles_hp(P, K, dps: int = 40) -> np.ndarray:
    """Poles of the loop u = K·e, e = −y (SISO state space), matrix formed and solved with ``dps`` digits.

    With h = 1/(1 + D_k D_p), A_cl = [[A_p − h B_p D_k C_p, h B_p C_k],
    [−h B_k C_p, A_k − h D_p B_k C_k]]; forming it in float64 already rounds the
    controller's large entries (≈ 1e10 here).  A static K (no states) is allowed.
    """
    import mpmath

    mat = lambda M: mpmath.matrix(np.asarray(M, float).tolist()) if np.size(M) else None  # noqa: E731
    n1, n2 = np.shape(P.A)[0], np.shape(K.A)[0]
    with mpmath.workdps(dps):
        Ap, Bp, Cp = mat(P.A), mat(P.B), mat(P.C)
        dp = mpmath.mpf(float(np.asarray(P.D, float)[0, 0]))
        dk = mpmath.mpf(float(np.asarray(K.D, float)[0, 0]))
        h = 1 / (1 + dk * dp)
        M = mpmath.zeros(n1 + n2, n1 + n2)
        if n1:
            TL = Ap - Bp * Cp * (h * dk)
            for i in range(n1):
                for j in range(n1):
                    M[i, j] = TL[i, j]
        if n1 and n2:
            Ak, Bk, Ck = mat(K.A), mat(K.B), mat(K.C)
            TR, BL = (Bp * Ck) * h, -(Bk * Cp) * h
            BR = Ak - (Bk * Ck) * (h * dp)
            for i in range(n1):
                for j in range(n2):
                    M[i, n1 + j] = TR[i, j]
            for i in range(n2):
                for j in range(n1):
                    M[n1 + i, j] = BL[i, j]
                for j in range(n2):
                    M[n1 + i, n1 + j] = BR[i, j]
        elif n2:
            BR = mat(K.A)
            for i in range(n2):
                for j in range(n2):
                    M[i, j] = BR[i, j]
        return _mp_eigvals(M)


def _eig_hp(A, dps: int = 40) -> np.ndarray:
    """Eigenvalues of a float64 matrix computed with ``dps`` digits (mpmath), rounded to complex128.

    The near-optimal H∞ controllers cancel the lightly damped plant poles
    (damping ≈ ε) with clusters of nearly multiple eigenvalues; a cluster of
    multiplicity k moves by ≈ (u‖A‖)^{1/k} under float64 rounding u, which for
    ε ≤ 1e-3 exceeds ε, so float64 ``eig`` cannot decide the sign of their real
    parts.  With 40 digits the perturbation is ≈ (1e-40‖A‖)^{1/k}.
    """
    import mpmath

    A = np.asarray(A, float)
    if A.size == 0:
        return np.zeros(0, complex)
    with mpmath.workdps(dps):
        return _mp_eigvals(mpmath.matrix(A.tolist()))


def equalizer_shift_track(num, den, weights: Weights, start: MinimaxResult, eps_values: Sequence[float],
                          *, steps_per_decade: int = 5) -> list[MinimaxResult]:
    """Kwakernaak's stabilising equalizer of each ε-shifted problem, by continuation from ε = 0.

    ``start`` is the certified stable equalizer of the unshifted problem;
    ε is raised geometrically from min(eps_values)/10 (``steps_per_decade``
    steps per decade), each step solving (3.28) coefficient by coefficient
    (``equations="coefficients"``) from the previous solution.  The
    point-matching equations of :func:`~flexsym.minimax.minimax_parametrized`
    place their frequencies by the smallest root magnitude (≈ ε here), which
    makes them ill-conditioned for small ε.  Raises RuntimeError when a step
    loses the certified stable equalizer.
    """
    eps_sorted = sorted(float(e) for e in eps_values)
    if not eps_sorted or eps_sorted[0] <= 0:
        raise ValueError("eps_values must be positive")
    x, nr = stable_params_from_poly(start.chi, "quadratic")
    x = np.concatenate([x, [start.lam]])
    lo, hi = eps_sorted[0] / 10.0, eps_sorted[-1]
    k = max(2, int(np.ceil(np.log10(hi / lo) * steps_per_decade)) + 1)
    path = sorted(set(np.geomspace(lo, hi, k).tolist()) | set(eps_sorted))
    out: dict[float, MinimaxResult] = {}
    for e in path:
        Pn, Pd, we = shifted_problem(num, den, weights, e)
        r = minimax_parametrized(Pn, Pd, we, x, form="quadratic", n_real=nr, equations="coefficients")
        if not (r.converged and r.stable):
            raise RuntimeError(f"continuation lost the stable equalizer at eps = {e:.3g} "
                               f"(max deviation {r.max_deviation:.2g})")
        x = r.x
        out[e] = r
    return [out[float(e)] for e in eps_values]


@dataclass(frozen=True)
class ShiftRow:
    """γ(ε) of the state-space solver next to λ(ε) of Kwakernaak's equalizer for the same problem."""

    eps: float
    lam: float                   # certified equalizer level of the ε-shifted problem
    lam_seconds: float
    hinf: HinfResult | None      # None when SB10AD rejected the problem
    error: str = ""

    @property
    def rel_gap(self) -> float:
        """γ/λ(ε) − 1 (nan when SB10AD failed)."""
        return self.hinf.gamma / self.lam - 1.0 if self.hinf is not None else np.nan


def mixsyn_sweep(num, den, weights: Weights, start: MinimaxResult,
                 eps_values: Sequence[float] = (1e-1, 1e-2, 1e-3, 1e-4), *,
                 realization: str = "augw") -> list[ShiftRow]:
    """γ of :func:`mixsyn_design` and λ of :func:`equalizer_shift_track` for each ε, plus ε = 0.

    The last row is ε = 0: λ is ``start.lam`` and the state-space solver's
    error (it cannot handle the imaginary-axis singularities) is recorded.
    """
    t0 = time.perf_counter()
    track = equalizer_shift_track(num, den, weights, start, eps_values)
    t_track = (time.perf_counter() - t0) / max(1, len(track))
    rows = []
    for e, r in zip(eps_values, track):
        try:
            h, err = mixsyn_design(num, den, weights, e, realization=realization), ""
        except HinfError as exc:
            h, err = None, str(exc)
        rows.append(ShiftRow(float(e), r.lam, t_track, h, err))
    try:
        h, err = mixsyn_design(num, den, weights, 0.0, realization=realization), ""
    except HinfError as exc:
        h, err = None, str(exc)
    rows.append(ShiftRow(0.0, start.lam, 0.0, h, err))
    return rows
