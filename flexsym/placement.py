"""Robust eigenstructure assignment and optimal sensor placement, Chapter IV of [Thesis]_.

Eigenvalue condition numbers (4.1), the condition number κ₂(F) (4.2), the
quadratic robustness index J = ‖F − Q‖_F² (Definition 4.1, (4.3)–(4.4)), the
closed forms of Theorem 4.2 (4.6), (4.8)–(4.11), the gain (4.13) and the
five-step sensor-placement procedure of §4.1.3.

Conventions
-----------
The observer problem "assign Λ to A − LC" is solved through its dual
A^t − C^t L^t, whose eigenvectors are f_i = Ψ_i C^t u_i with
Ψ_i = (λ_i I − A^t)^{-1} (4.8).  For complex λ_i the transposes of (4.6),
(4.9)–(4.11) must be conjugate transposes (the printed ^t is right only for
real λ_i): the minimiser of ‖f_i − q_i‖² over f_i ∈ R(Ψ_i C^t) is the
orthogonal projection of q_i on that range, u_i* = (G_i^H G_i)^{-1} G_i^H q_i
with G_i = Ψ_i C^t.  To obtain a real gain L, conjugate eigenvalues must
receive conjugate target vectors q_i; :func:`orthonormal_targets` builds such a
unitary Q from F¹ by a real QR (Gram–Schmidt) of [Re f, Im f].

References
----------
.. [Thesis] ``shared/seeds/000_42def49a44f32580.txt``.
"""
from __future__ import annotations

import functools
import math
from dataclasses import dataclass, field
from typing import Callable, Sequence

import numpy as np

__all__ = [
    "eigenvalue_condition_numbers",
    "kappa2",
    "robustness_index",
    "eigenvector_subspaces",
    "optimal_eigenvectors",
    "optimal_index",
    "initial_eigenvectors",
    "orthonormal_targets",
    "gain_from_eigenstructure",
    "assign_observer",
    "place_poles_observer",
    "state_feedback_gain",
    "EigenstructureDesign",
    "PlacementResult",
    "optimal_sensor_placement",
    "beam_placement_problem",
    "derive_theorem_4_2",
    "PLACEMENT_KINDS",
    "PlacementProblem",
    "placement_problem",
    "index_gradient",
    "CertifiedPlacement",
    "certified_placement",
    "ClosedLoopStability",
    "closed_loop_stability",
]


# --------------------------------------------------------------------------
# (4.1), (4.2)
# --------------------------------------------------------------------------


def eigenvalue_condition_numbers(M: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Eigenvalues λ_i and condition numbers Cond_i = ‖f_i‖‖z_i‖/``|z_i^H f_i|`` (4.1).

    Implements eq. (4.1) of [Thesis]_ for a matrix with distinct eigenvalues
    (right eigenvectors f_i, left eigenvectors z_i).

    Parameters
    ----------
    M : (n, n) array_like
        A square matrix with distinct eigenvalues.

    Returns
    -------
    lam : numpy.ndarray
        The eigenvalues (complex).
    cond : numpy.ndarray
        Cond_i for each λ_i (≥ 1; = 1 exactly for a normal matrix).

    Examples
    --------
    A symmetric matrix has orthogonal eigenvectors, left = right, so Cond_i = 1; for
    [[1, t], [0, 2]] the closed form is Cond = √(1 + t²):

    >>> np.round(eigenvalue_condition_numbers([[2, 1], [1, 2]])[1], 12)
    array([1., 1.])
    >>> lam, cond = eigenvalue_condition_numbers([[1, 100], [0, 2]])
    >>> bool(np.allclose(cond, np.sqrt(1 + 100**2)))
    True
    """
    import scipy.linalg

    M = _square(M, "M")
    lam, Zl, Fr = scipy.linalg.eig(M, left=True, right=True)
    num = np.linalg.norm(Fr, axis=0) * np.linalg.norm(Zl, axis=0)
    den = np.abs(np.einsum("ij,ij->j", Zl.conj(), Fr))
    return lam, num / den


def kappa2(F: np.ndarray) -> float:
    """κ₂(F) = ‖F‖₂‖F^{-1}‖₂ = σ_max/σ_min (4.2) of [Thesis]_ (inf if singular).

    Parameters
    ----------
    F : (n, n) array_like
        Eigenvector matrix (or any square matrix).

    Returns
    -------
    float

    Examples
    --------
    >>> F = np.array([[1.0, 1.0], [0.0, 1e-3]])
    >>> bool(np.isclose(kappa2(F), np.linalg.norm(F, 2) * np.linalg.norm(np.linalg.inv(F), 2)))
    True
    >>> kappa2(np.array([[0, 1], [1, 0]])), kappa2(np.array([[1, 0], [0, 0]]))   # unitary; singular
    (1.0, inf)
    """
    F = _square(F, "F")
    s = np.linalg.svd(F, compute_uv=False)
    return float(s[0] / s[-1]) if s[-1] > 0 else math.inf


def robustness_index(F: np.ndarray, Q: np.ndarray) -> float:
    """J = ‖F − Q‖_F² (Definition 4.1, (4.3) of [Thesis]_).

    Parameters
    ----------
    F : array_like
        Eigenvector matrix.
    Q : array_like
        Target (unitary) matrix of the same shape.

    Returns
    -------
    float

    Examples
    --------
    J is the sum over columns of ‖f_i − q_i‖²:

    >>> F, Q = np.array([[1.0, 0.5], [0.0, 1.0]]), np.eye(2)
    >>> robustness_index(F, Q), float(sum(np.linalg.norm(F[:, i] - Q[:, i])**2 for i in range(2)))
    (0.25, 0.25)
    """
    F, Q = np.asarray(F), np.asarray(Q)
    if F.shape != Q.shape:
        raise ValueError(f"F {F.shape} and Q {Q.shape} differ in shape")
    return float(np.linalg.norm(F - Q, "fro") ** 2)


# --------------------------------------------------------------------------
# Theorem 4.2
# --------------------------------------------------------------------------


def eigenvector_subspaces(A: np.ndarray, C: np.ndarray, lams: Sequence[complex]) -> list[np.ndarray]:
    """G_i = Ψ_i C^t = (λ_i I − A^t)^{-1} C^t, whose range holds f_i (4.8) of [Thesis]_.

    Parameters
    ----------
    A : (n, n) array_like
        State matrix of the (reduced) model.
    C : (m, n) array_like
        Output matrix (sensors).
    lams : sequence of complex
        n distinct observer eigenvalues, closed under conjugation.

    Returns
    -------
    list of numpy.ndarray
        One complex (n, m) matrix G_i per λ_i.  Raises ``ValueError`` if some λ_i is
        (numerically) an eigenvalue of A.

    Examples
    --------
    >>> import scipy.linalg
    >>> A = scipy.linalg.block_diag([[0, 1], [0, 0]], [[0, 1], [-4, 0]])   # rigid body + one mode
    >>> C = np.array([[1.0, 0, 1, 0], [0, 0, 0.5, 0]])                       # two sensors
    >>> lams = [-1, -2, -1 + 1j, -1 - 1j]
    >>> G = eigenvector_subspaces(A, C, lams)
    >>> all(np.allclose((lam * np.eye(4) - A.T) @ Gi, C.T) for lam, Gi in zip(lams, G))
    True
    """
    A = _square(A, "A")
    C = np.atleast_2d(np.asarray(C, dtype=float))
    if C.shape[1] != A.shape[0]:
        raise ValueError(f"C has {C.shape[1]} columns, A is {A.shape[0]}×{A.shape[0]}")
    lams = _eigs(lams, A.shape[0])
    n = A.shape[0]
    out = []
    for lam in lams:
        M = lam * np.eye(n) - A.T
        if np.linalg.cond(M) > 1e14:
            raise ValueError(f"λ = {lam} is (numerically) an eigenvalue of A; choose another")
        out.append(np.linalg.solve(M, C.T.astype(complex)))
    return out


def optimal_eigenvectors(A, C, lams, Q) -> tuple[np.ndarray, np.ndarray, float]:
    """f_i*, u_i* and J* of Theorem 4.2, eqs. (4.6), (4.10), (4.11) of [Thesis]_.

    u_i* = (G_i^H G_i)^{-1} G_i^H q_i, f_i* = G_i u_i*, J* = Σ‖q_i − f_i*‖²
    (equal to n − Σ q_i^H G_i (G_i^H G_i)^{-1} G_i^H q_i for unit q_i, the
    printed (4.6) with ^t read as ^H).  Computed by least squares (QR), not by
    forming the normal equations.

    Parameters
    ----------
    A : (n, n) array_like
        State matrix of the (reduced) model.
    C : (m, n) array_like
        Output matrix (sensors).
    lams : sequence of complex
        n distinct observer eigenvalues, closed under conjugation.
    Q : (n, n) array_like
        Target eigenvectors q_i (columns).

    Returns
    -------
    F : (n, n) complex numpy.ndarray
        The optimal eigenvectors f_i*.
    U : (m, n) complex numpy.ndarray
        Their parameters u_i*.
    J : float
        The attained index J* = ‖F − Q‖_F².

    Examples
    --------
    >>> import scipy.linalg
    >>> A = scipy.linalg.block_diag([[0, 1], [0, 0]], [[0, 1], [-4, 0]])   # rigid body + one mode
    >>> C = np.array([[1.0, 0, 1, 0], [0, 0, 0.5, 0]])                       # two sensors
    >>> lams = [-1, -2, -1 + 1j, -1 - 1j]
    >>> G = eigenvector_subspaces(A, C, lams)
    >>> F, U, J = optimal_eigenvectors(A, C, lams, np.eye(4))

    f_i* is the orthogonal projection of q_i on R(G_i): the residual is orthogonal to
    G_i, and J is the index (4.3) of F:

    >>> all(np.allclose(G[i].conj().T @ (np.eye(4)[:, i] - F[:, i]), 0) for i in range(4))
    True
    >>> bool(np.isclose(J, robustness_index(F, np.eye(4))))
    True
    """
    G = eigenvector_subspaces(A, C, lams)
    Q = np.asarray(Q, dtype=complex)
    n = len(G)
    if Q.shape != (n, n):
        raise ValueError(f"Q must be {n}×{n}")
    m = G[0].shape[1]
    F = np.zeros((n, n), complex)
    U = np.zeros((m, n), complex)
    J = 0.0
    for i, Gi in enumerate(G):
        ui, *_ = np.linalg.lstsq(Gi, Q[:, i], rcond=None)
        F[:, i] = Gi @ ui
        U[:, i] = ui
        J += float(np.linalg.norm(Q[:, i] - F[:, i]) ** 2)
    return F, U, J


def optimal_index(A, C, lams, Q, *, transpose: str = "H") -> complex:
    """J* of (4.6) of [Thesis]_ in closed form: n − Σ_i q_iᴴ G_i (G_iᴴ G_i)⁻¹ G_iᴴ q_i.

    G_i = Ψ_i Cᵗ with Ψ_i = (λ_i I − Aᵗ)⁻¹ (:func:`eigenvector_subspaces`).  Substituting
    the minimiser u_i* (4.10) of ‖G_i u − q_i‖² into (4.9) gives, for unit columns q_i,
    the minimum (4.11) per eigenvalue and their sum (4.6).  It equals the J of
    :func:`optimal_eigenvectors` (computed there by least squares, not through the
    normal equations used here, which square the condition number of G_i).

    Parameters
    ----------
    A : (n, n) array_like
        State matrix of the (reduced) model.
    C : (m, n) array_like
        Output matrix (sensors).
    lams : sequence of complex
        n distinct observer eigenvalues, closed under conjugation.
    Q : (n, n) array_like
        Target eigenvectors q_i (unit columns).
    transpose : {"H", "T"}
        ``"H"``: conjugate transposes (the minimum for complex λ_i and q_i);
        ``"T"``: plain transposes q_iᵗ, G_iᵗ throughout, the ᵗ of (4.6) read
        literally — equal to "H" for real data, complex (not a minimum) otherwise.

    Returns
    -------
    complex
        J* (real up to rounding for ``"H"``).

    Examples
    --------
    >>> import scipy.linalg
    >>> A = scipy.linalg.block_diag([[0, 1], [0, 0]], [[0, 1], [-4, 0]])   # rigid body + one mode
    >>> C = np.array([[1.0, 0, 1, 0], [0, 0, 0.5, 0]])                       # two sensors
    >>> lams = [-1, -2, -3, -4]
    >>> F, U, J = optimal_eigenvectors(A, C, lams, np.eye(4))
    >>> bool(np.isclose(optimal_index(A, C, lams, np.eye(4)), J))
    True
    >>> bool(np.isclose(optimal_index(A, C, lams, np.eye(4), transpose="T"), J))  # real data
    True
    """
    if transpose not in ("H", "T"):
        raise ValueError(f"transpose must be 'H' or 'T', got {transpose!r}")
    G = eigenvector_subspaces(A, C, lams)
    Q = np.asarray(Q, dtype=complex)
    n = len(G)
    if Q.shape != (n, n):
        raise ValueError(f"Q must be {n}×{n}")
    J = complex(n)
    for i, Gi in enumerate(G):
        q = Q[:, i]
        Gt = Gi.conj().T if transpose == "H" else Gi.T
        qt = q.conj() if transpose == "H" else q
        J -= complex(qt @ Gi @ np.linalg.solve(Gt @ Gi, Gt @ q))
    return J


def initial_eigenvectors(A, C, lams, u0: str | np.ndarray = "ones") -> tuple[np.ndarray, np.ndarray]:
    """Step 2 of §4.1.3 of [Thesis]_: an eigenvector set F¹ with f_i¹ ∈ R(Ψ_i C^t).

    [Thesis]_ does not say which parameter vectors it used, so κ₂(F¹) is not
    determined by the printed data.

    Parameters
    ----------
    A : (n, n) array_like
        State matrix of the (reduced) model.
    C : (m, n) array_like
        Output matrix (sensors).
    lams : sequence of complex
        n distinct observer eigenvalues, closed under conjugation.
    u0 : {"ones", "first"} or array_like
        The parameter vector used for every λ_i: (1, …, 1), (1, 0, …), or an (m,) /
        (m, n) array.  Conjugate eigenvalues get conjugate parameters (a real gain).

    Returns
    -------
    F : (n, n) complex numpy.ndarray
        The eigenvectors f_i¹ = G_i u_i.
    U : (m, n) complex numpy.ndarray
        The parameters used.

    Examples
    --------
    >>> import scipy.linalg
    >>> A = scipy.linalg.block_diag([[0, 1], [0, 0]], [[0, 1], [-4, 0]])   # rigid body + one mode
    >>> C = np.array([[1.0, 0, 1, 0], [0, 0, 0.5, 0]])                       # two sensors
    >>> lams = [-1, -2, -1 + 1j, -1 - 1j]
    >>> F, U = initial_eigenvectors(A, C, lams)
    >>> G = eigenvector_subspaces(A, C, lams)
    >>> all(np.allclose(F[:, i], G[i] @ U[:, i]) for i in range(4))
    True
    >>> bool(np.allclose(F[:, 3], F[:, 2].conj()))    # conjugate λ, conjugate f
    True
    """
    G = eigenvector_subspaces(A, C, lams)
    m, n = G[0].shape[1], len(G)
    if isinstance(u0, str):
        if u0 == "ones":
            Um = np.ones((m, n))
        elif u0 == "first":
            Um = np.zeros((m, n))
            Um[0] = 1.0
        else:
            raise ValueError(f"u0 must be 'ones', 'first' or an array, got {u0!r}")
    else:
        Um = np.asarray(u0, dtype=complex)
        Um = np.repeat(Um.reshape(m, 1), n, axis=1) if Um.shape == (m,) else Um
        if Um.shape != (m, n):
            raise ValueError(f"u0 must have shape ({m},) or ({m}, {n})")
    Um = Um.astype(complex)
    # conjugate eigenvalues get conjugate parameters (real gain)
    lams = _eigs(lams, n)
    for i, lam in enumerate(lams):
        if lam.imag < 0:
            j = _partner(lams, i)
            Um[:, i] = Um[:, j].conj()
    F = np.column_stack([G[i] @ Um[:, i] for i in range(n)])
    return F, Um


def orthonormal_targets(F: np.ndarray, lams: Sequence[complex]) -> np.ndarray:
    """Step 3 of §4.1.3 of [Thesis]_: a unitary Q built from F by Gram–Schmidt.

    For real λ_i the column f_i enters as is; a conjugate pair (λ, λ̄) enters
    as (Re f, Im f).  The real QR of these columns gives orthonormal real a, b;
    the pair receives q = (a ± i b)/√2, so Q is unitary and conjugate
    eigenvalues have conjugate targets (hence, by (4.13), a real L).

    Parameters
    ----------
    F : (n, n) array_like
        Eigenvectors, conjugate columns for conjugate eigenvalues.
    lams : sequence of complex
        The eigenvalues, in the order of F's columns.

    Returns
    -------
    numpy.ndarray
        The unitary target matrix Q.

    Examples
    --------
    >>> import scipy.linalg
    >>> A = scipy.linalg.block_diag([[0, 1], [0, 0]], [[0, 1], [-4, 0]])   # rigid body + one mode
    >>> C = np.array([[1.0, 0, 1, 0], [0, 0, 0.5, 0]])                       # two sensors
    >>> lams = [-1, -2, -1 + 1j, -1 - 1j]
    >>> Q = orthonormal_targets(initial_eigenvectors(A, C, lams)[0], lams)
    >>> bool(np.allclose(Q.conj().T @ Q, np.eye(4))), bool(np.allclose(Q[:, 3], Q[:, 2].conj()))
    (True, True)
    """
    F = np.asarray(F, dtype=complex)
    n = F.shape[0]
    lams = _eigs(lams, n)
    W = np.zeros((n, n))
    k = 0
    done = set()
    slots = []
    for i, lam in enumerate(lams):
        if i in done:
            continue
        if abs(lam.imag) == 0.0:
            W[:, k] = F[:, i].real
            slots.append(("r", i, k))
            k += 1
        else:
            j = _partner(lams, i)
            W[:, k], W[:, k + 1] = F[:, i].real, F[:, i].imag * np.sign(lam.imag)
            slots.append(("c", i if lam.imag > 0 else j, k))
            done.add(j)
            k += 2
        done.add(i)
    Qr, R = np.linalg.qr(W)
    Qr = Qr * np.sign(np.where(np.diag(R) == 0, 1.0, np.diag(R)))
    Q = np.zeros((n, n), complex)
    for kind, i, k in slots:
        if kind == "r":
            Q[:, i] = Qr[:, k]
        else:
            j = _partner(lams, i)
            Q[:, i] = (Qr[:, k] + 1j * Qr[:, k + 1]) / math.sqrt(2)
            Q[:, j] = Q[:, i].conj()
    return Q


def gain_from_eigenstructure(F: np.ndarray, U: np.ndarray, *, tol: float = 1e-8) -> np.ndarray:
    """Observer gain L from L^t = −[u_1 … u_n] F^{-1} (4.13) of [Thesis]_.

    Since (λ_i I − A^t) f_i = C^t u_i and L^t f_i = −u_i, every f_i is an
    eigenvector of A^t − C^t L^t for λ_i: the eigenvalues are assigned.

    Parameters
    ----------
    F : (n, n) array_like
        Eigenvectors f_i = Ψ_i C^t u_i.
    U : (m, n) array_like
        Their parameters u_i.
    tol : float
        Largest relative imaginary part accepted (``ValueError`` above it:
        conjugate eigenvalues did not get conjugate eigenvectors).

    Returns
    -------
    numpy.ndarray
        The real gain L, shape (n, m).

    Examples
    --------
    >>> import scipy.linalg
    >>> A = scipy.linalg.block_diag([[0, 1], [0, 0]], [[0, 1], [-4, 0]])   # rigid body + one mode
    >>> C = np.array([[1.0, 0, 1, 0], [0, 0, 0.5, 0]])                       # two sensors
    >>> lams = [-1, -2, -1 + 1j, -1 - 1j]
    >>> F, U = initial_eigenvectors(A, C, lams)
    >>> L = gain_from_eigenstructure(F, U)
    >>> np.sort_complex(np.round(np.linalg.eigvals(A - L @ C), 10))
    array([-2.+0.j, -1.-1.j, -1.+0.j, -1.+1.j])
    """
    F = np.asarray(F, dtype=complex)
    U = np.asarray(U, dtype=complex)
    try:
        Lt = -np.linalg.solve(F.T, U.T).T  # −U F^{-1}
    except np.linalg.LinAlgError:
        raise ValueError("the eigenvector matrix F is singular: these sensors cannot assign the "
                         "eigenvalues (a mode they do not observe?)") from None
    scale = max(np.abs(Lt).max(), 1e-300)
    if np.abs(Lt.imag).max() > tol * scale:
        raise ValueError("gain (4.13) is not real: conjugate eigenvalues need conjugate targets")
    return Lt.real.T.copy()


def state_feedback_gain(A, B, poles) -> np.ndarray:
    """K with eig(A − BK) = ``poles`` (scipy ``place_poles``; unique for one input).

    Parameters
    ----------
    A : (n, n) array_like
        State matrix.
    B : (n, p) array_like
        Input matrix.
    poles : sequence of complex
        n distinct poles, closed under conjugation.

    Returns
    -------
    numpy.ndarray
        K, shape (p, n).

    Examples
    --------
    For the double integrator, eig(A − BK) = {−1, −2} means s² + k₂s + k₁ = s² + 3s + 2:

    >>> K = state_feedback_gain([[0, 1], [0, 0]], [[0], [1]], [-1, -2])
    >>> np.round(K, 12)
    array([[2., 3.]])
    """
    import scipy.signal

    return scipy.signal.place_poles(np.asarray(A, float), np.asarray(B, float),
                                    _eigs(poles, len(A))).gain_matrix


@dataclass(frozen=True)
class EigenstructureDesign:
    """An observer gain with its eigenstructure (result of :func:`assign_observer`)."""

    L: np.ndarray
    F: np.ndarray
    U: np.ndarray
    Q: np.ndarray
    J: float
    kappa: float
    kappa_closed_loop: float
    max_eig_error: float


def assign_observer(A, C, lams, Q=None, *, u0: str | np.ndarray = "ones") -> EigenstructureDesign:
    """Robust observer gain by Theorem 4.2 and (4.13) of [Thesis]_ for fixed sensors.

    With ``Q`` None, Q is built from F¹ (steps 2–3 of §4.1.3).

    Parameters
    ----------
    A : (n, n) array_like
        State matrix of the (reduced) model.
    C : (m, n) array_like
        Output matrix (sensors).
    lams : sequence of complex
        n distinct observer eigenvalues, closed under conjugation.
    Q : (n, n) array_like, optional
        Target eigenvectors; built from F¹ when omitted.
    u0 : {"ones", "first"} or array_like
        Parameters of F¹ (:func:`initial_eigenvectors`), used when ``Q`` is omitted.

    Returns
    -------
    EigenstructureDesign
        L, F*, U*, Q, J*, κ₂(F*), κ₂ of the unit-column eigenvector matrix of
        A^t − C^t L^t (for comparison with other methods) and the largest
        ``|λ_i(A − LC) − λ_i|`` (the assignment check).

    Examples
    --------
    >>> import scipy.linalg
    >>> A = scipy.linalg.block_diag([[0, 1], [0, 0]], [[0, 1], [-4, 0]])   # rigid body + one mode
    >>> C = np.array([[1.0, 0, 1, 0], [0, 0, 0.5, 0]])                       # two sensors
    >>> lams = [-1, -2, -1 + 1j, -1 - 1j]
    >>> d = assign_observer(A, C, lams)
    >>> d.max_eig_error < 1e-12, bool(np.isclose(d.J, robustness_index(d.F, d.Q)))
    (True, True)
    """
    A = _square(A, "A")
    lams = _eigs(lams, A.shape[0])
    if Q is None:
        F1, _ = initial_eigenvectors(A, C, lams, u0)
        Q = orthonormal_targets(F1, lams)
    F, U, J = optimal_eigenvectors(A, C, lams, Q)
    L = gain_from_eigenstructure(F, U)
    return EigenstructureDesign(L=L, F=F, U=U, Q=np.asarray(Q), J=J, kappa=kappa2(F),
                                kappa_closed_loop=_closed_loop_kappa(A.T - np.atleast_2d(C).T @ L.T),
                                max_eig_error=_eig_error(A - L @ np.atleast_2d(C), lams))


def place_poles_observer(A, C, lams, method: str = "YT") -> EigenstructureDesign:
    """Observer gain from scipy ``place_poles`` on the dual (A^t, C^t), for comparison.

    Parameters
    ----------
    A : (n, n) array_like
        State matrix of the (reduced) model.
    C : (m, n) array_like
        Output matrix (sensors).
    lams : sequence of complex
        n distinct observer eigenvalues, closed under conjugation.
    method : {"YT", "KNV0"}
        Tits–Yang or Kautsky–Nichols–Van Dooren (ref. [34] of [Thesis]_).

    Returns
    -------
    EigenstructureDesign
        ``kappa`` is κ₂ of scipy's (unit-column) eigenvectors; J, U and Q are not
        defined for this method (NaN, empty).

    Examples
    --------
    >>> import scipy.linalg
    >>> A = scipy.linalg.block_diag([[0, 1], [0, 0]], [[0, 1], [-4, 0]])   # rigid body + one mode
    >>> C = np.array([[1.0, 0, 1, 0], [0, 0, 0.5, 0]])                       # two sensors
    >>> lams = [-1, -2, -1 + 1j, -1 - 1j]
    >>> d = place_poles_observer(A, C, lams)
    >>> np.sort_complex(np.round(np.linalg.eigvals(A - d.L @ C), 10))
    array([-2.+0.j, -1.-1.j, -1.+0.j, -1.+1.j])
    """
    import scipy.signal

    if method not in ("YT", "KNV0"):
        raise ValueError(f"method must be 'YT' or 'KNV0', got {method!r}")
    A = _square(A, "A")
    C = np.atleast_2d(np.asarray(C, float))
    lams = _eigs(lams, A.shape[0])
    res = scipy.signal.place_poles(A.T, C.T, lams, method=method, maxiter=200)
    L = res.gain_matrix.T
    X = np.asarray(res.X)
    return EigenstructureDesign(L=L, F=X, U=np.zeros((C.shape[0], 0)), Q=np.zeros((0, 0)),
                                J=math.nan, kappa=kappa2(X),
                                kappa_closed_loop=_closed_loop_kappa(A.T - C.T @ L.T),
                                max_eig_error=_eig_error(A - L @ C, lams))


# --------------------------------------------------------------------------
# §4.1.3: the five-step procedure
# --------------------------------------------------------------------------


@dataclass(frozen=True)
class PlacementResult:
    """Outcome of :func:`optimal_sensor_placement` (the five steps of §4.1.3)."""

    S0: tuple[float, ...]
    F1: np.ndarray
    kappa_initial: float
    J_initial: float
    Q: np.ndarray
    S_opt: tuple[float, ...]
    J_opt: float
    design: EigenstructureDesign
    grid_axes: tuple[np.ndarray, ...]
    grid_J: np.ndarray
    grid_step: float
    lipschitz_estimate: float
    lower_bound_estimate: float
    refinements: list = field(default_factory=list)

    @property
    def kappa_optimal(self) -> float:
        """κ₂(F*) at the optimal sensor positions (step 5)."""
        return self.design.kappa


def optimal_sensor_placement(A: np.ndarray, C_of_S: Callable[[Sequence[float]], np.ndarray],
                             lams: Sequence[complex], S0: Sequence[float],
                             bounds: Sequence[tuple[float, float]], *, grid: int = 61,
                             u0: str | np.ndarray = "ones", refine: int = 5,
                             progress: Callable[[int, int], None] | None = None) -> PlacementResult:
    """Steps 1–5 of §4.1.3 of [Thesis]_: minimise J*(S) (4.7) over S ∈ Ω.

    Parameters
    ----------
    A : (n, n) array
        ROM state matrix.
    C_of_S : callable
        S ↦ C(S), the (m × n) output matrix for sensor positions S.
    lams : sequence
        Distinct observer eigenvalues (closed under conjugation).
    S0 : sequence of float
        Arbitrary initial positions (step 1); Q is built from F¹ there (steps 2–3).
    bounds : sequence of (lo, hi)
        Ω, a box.
    grid : int
        Points per coordinate of the global grid search (spacing h = (hi−lo)/(grid−1)).
    u0 : {"ones", "first"} or array_like
        Parameters of F¹ (:func:`initial_eigenvectors`).
    refine : int
        Number of best grid points refined by bounded L-BFGS-B.
    progress : callable, optional
        ``progress(k, total)`` during the grid search.

    Returns
    -------
    PlacementResult
        The initial design (S0, F¹, κ₂(F¹), J(F¹)), Q, the optimal positions and
        J*, the observer design there, the grid and its estimates.

    Notes
    -----
    J*(S) is non-convex.  Global optimality is *estimated*, not proved: a
    tensor grid of ``grid``^m points, then local refinement of the ``refine``
    best distinct cells; ``lipschitz_estimate`` is the largest finite-difference
    slope of J* on the grid and ``lower_bound_estimate`` = min_grid J* −
    Lip·h·√m/2, a heuristic lower bound on the global minimum.

    Examples
    --------
    One displacement and one rate sensor on a beam with one flexible mode:

    >>> from flexsym.model import Beam, BeamModel
    >>> A, B, C_of_S, box = beam_placement_problem(BeamModel(Beam(1.0, 1.0, 1.0), 1),
    ...                                            ["position", "rate"])
    >>> lams = [-1, -2, -1 + 2j, -1 - 2j]
    >>> r = optimal_sensor_placement(A, C_of_S, lams, [0.5, 0.5], box, grid=11, refine=2)

    The optimum is no worse than the grid, and J* is recomputed at S_opt with the
    same targets Q:

    >>> bool(r.J_opt <= np.nanmin(r.grid_J)), bool(r.J_opt < r.J_initial)
    (True, True)
    >>> bool(np.isclose(optimal_eigenvectors(A, C_of_S(r.S_opt), lams, r.Q)[2], r.J_opt))
    True
    """
    import itertools

    import scipy.optimize

    A = _square(A, "A")
    lams = _eigs(lams, A.shape[0])
    S0 = tuple(float(s) for s in S0)
    bounds = [(float(a), float(b)) for a, b in bounds]
    if len(bounds) != len(S0):
        raise ValueError("S0 and bounds must have the same length")
    if grid < 2:
        raise ValueError("grid must be >= 2")
    C0 = C_of_S(S0)
    F1, _ = initial_eigenvectors(A, C0, lams, u0)
    Q = orthonormal_targets(F1, lams)
    J1 = robustness_index(F1, Q)

    def J_of(S):
        try:
            return optimal_eigenvectors(A, C_of_S(tuple(S)), lams, Q)[2]
        except (ValueError, np.linalg.LinAlgError):
            return math.inf

    axes = tuple(np.linspace(a, b, grid) for a, b in bounds)
    Jg = np.full((grid,) * len(bounds), math.inf)
    total = Jg.size
    for k, idx in enumerate(itertools.product(range(grid), repeat=len(bounds))):
        Jg[idx] = J_of([ax[i] for ax, i in zip(axes, idx)])
        if progress is not None and (k % max(1, total // 100) == 0 or k == total - 1):
            progress(k + 1, total)
    h = max((b - a) / (grid - 1) for a, b in bounds)
    finite = np.where(np.isfinite(Jg), Jg, np.nan)
    slopes = [np.nanmax(np.abs(np.diff(finite, axis=d))) / ((bounds[d][1] - bounds[d][0]) / (grid - 1))
              for d in range(len(bounds))]
    lip = float(max(slopes))
    order = np.argsort(Jg, axis=None)
    starts: list[tuple] = []
    for flat in order:
        idx = np.unravel_index(flat, Jg.shape)
        if all(max(abs(a - b) for a, b in zip(idx, s)) > 2 for s in starts):
            starts.append(idx)
        if len(starts) >= refine:
            break
    best_S = tuple(float(ax[i]) for ax, i in zip(axes, starts[0]))
    best_J = float(Jg[starts[0]])
    refinements = []
    for idx in starts:
        x0 = [ax[i] for ax, i in zip(axes, idx)]
        r = scipy.optimize.minimize(J_of, x0, method="L-BFGS-B", bounds=bounds,
                                    options={"ftol": 1e-14, "gtol": 1e-10})
        refinements.append((tuple(float(v) for v in x0), tuple(float(v) for v in r.x), float(r.fun)))
        if r.fun < best_J:
            best_J, best_S = float(r.fun), tuple(float(v) for v in r.x)
    design = assign_observer(A, C_of_S(best_S), lams, Q)
    return PlacementResult(
        S0=S0, F1=F1, kappa_initial=kappa2(F1), J_initial=J1, Q=Q, S_opt=best_S, J_opt=best_J,
        design=design, grid_axes=axes, grid_J=Jg, grid_step=h, lipschitz_estimate=lip,
        lower_bound_estimate=float(np.nanmin(finite) - lip * h * math.sqrt(len(bounds)) / 2),
        refinements=refinements)


def beam_placement_problem(model, sensors: Sequence[str]):
    """(A, B, C_of_S, bounds) for a :class:`flexsym.model.BeamModel` ROM.

    Sensor i at S[i] measures the absolute displacement v (3.5) of [Thesis]_ or its
    rate, in the modal state space (2.26) of
    :meth:`~flexsym.model.BeamModel.state_space`.

    Parameters
    ----------
    model : flexsym.model.BeamModel
        The reduced-order model.
    sensors : sequence of {"position", "rate"}
        The kind of each sensor.

    Returns
    -------
    A, B : numpy.ndarray
        The modal state space.
    C_of_S : callable
        Sensor positions S ↦ output matrix C(S).
    bounds : list of (float, float)
        (0, L) for every sensor.

    Examples
    --------
    C(S) is the output matrix of the model's own state space with those sensors:

    >>> from flexsym.model import Beam, BeamModel
    >>> m = BeamModel(Beam(length=1.0, EI=1.0, rho=1.0), 1)
    >>> A, B, C_of_S, bounds = beam_placement_problem(m, ["position", "rate"])
    >>> bool(np.allclose(C_of_S([0.7, 0.3]), np.asarray(m.state_space([0.7], rates=[0.3]).C)))
    True
    >>> bounds
    [(0.0, 1.0), (0.0, 1.0)]
    """
    sensors = tuple(sensors)
    if not sensors or any(s not in ("position", "rate") for s in sensors):
        raise ValueError(f"sensors must be 'position' or 'rate', got {sensors!r}")
    G = model.state_space([0.0])
    A, B = np.asarray(G.A), np.asarray(G.B)
    Lb = model.beam.length
    _, V = model.modal_basis()  # the same modal coordinates as state_space (2.26)
    N = 2 * V.shape[1]

    def C_of_S(S):
        S = tuple(float(s) for s in S)
        if len(S) != len(sensors):
            raise ValueError(f"{len(sensors)} sensor positions expected, got {len(S)}")
        modal = model.output_matrix(list(S)) @ V  # v(x_i) in modal coordinates (3.5)
        Cm = np.zeros((len(S), N))
        for i, kind in enumerate(sensors):
            Cm[i, slice(0, None, 2) if kind == "position" else slice(1, None, 2)] = modal[i]
        return Cm

    return A, B, C_of_S, [(0.0, Lb)] * len(sensors)


# --------------------------------------------------------------------------
# any structure, any sensors: the problem, J and its gradient, certified search
# --------------------------------------------------------------------------

_KIND_ALIASES = {"position": "displacement", "rate": "velocity"}
PLACEMENT_KINDS = ("displacement", "slope", "velocity")
"""Sensor kinds of :func:`placement_problem` ("position" and "rate" are aliases of
displacement and velocity, the names of §4.2 of [Thesis]_)."""


@dataclass(frozen=True, eq=False)
class PlacementProblem:
    """A sensor-placement problem (4.7) of [Thesis]_: (A, B), sensor kinds, C(S), Ω.

    Built by :func:`placement_problem`.  ``column(k, x, d)`` is the d-th derivative in x
    of the k-th sensor's output row c_k(x) (float64); ``column_ball(k, lo, hi, d, prec)``
    a list of python-flint balls enclosing it for every x in [lo, hi] (the certified mode
    shapes of :mod:`flexsym.eigenmodes` on an interval).  ``zero_ends[k]`` lists the ends
    e where c_k vanishes for every mode (an end condition) as (e, μ): c_k and its first
    μ − 1 derivatives are 0 there; ``rebuild(n)`` the same problem
    with n flexible modes (the evaluation model).
    """

    A: np.ndarray
    B: np.ndarray
    kinds: tuple
    bounds: tuple
    column: Callable
    column_ball: Callable
    zero_ends: tuple
    rebuild: Callable
    n_modes: int
    name: str = "placement problem"
    unit: str = "m"

    @property
    def m(self) -> int:
        """Number of sensors."""
        return len(self.kinds)

    def C(self, S: Sequence[float]) -> np.ndarray:
        """The output matrix C(S), one row per sensor."""
        S = self._positions(S)
        return np.array([self.column(k, x, 0) for k, x in enumerate(S)])

    def dC(self, S: Sequence[float]) -> np.ndarray:
        """Row k: dc_k/dx_k at x_k (the derivative of C(S) in the k-th position)."""
        S = self._positions(S)
        return np.array([self.column(k, x, 1) for k, x in enumerate(S)])

    def _positions(self, S) -> tuple:
        S = tuple(float(v) for v in np.atleast_1d(np.asarray(S, dtype=float)))
        if len(S) != self.m:
            raise ValueError(f"{self.m} sensor positions expected, got {len(S)}")
        for (lo, hi), x in zip(self.bounds, S):
            if not lo <= x <= hi:
                raise ValueError(f"sensor position {x!r} outside [{lo}, {hi}]")
        return S


def _kinds(kinds) -> tuple:
    if isinstance(kinds, str):
        kinds = (kinds,)
    out = tuple(_KIND_ALIASES.get(k, k) for k in kinds)
    if not out or any(k not in PLACEMENT_KINDS for k in out):
        raise ValueError(f"sensor kinds must be among {', '.join(PLACEMENT_KINDS)} (or position, "
                         f"rate), got {tuple(kinds)!r}")
    return out


def _interval(lo: float, hi: float):
    import flint

    return flint.arb(lo).union(flint.arb(hi)) if hi > lo else flint.arb(lo)


def placement_problem(source, kinds: Sequence[str], *, modes: int = 1,
                      actuator=None) -> PlacementProblem:
    """The placement problem (4.7) of [Thesis]_ for a beam model or any structure.

    Parameters
    ----------
    source : flexsym.model.BeamModel or flexsym.structure.Structure
        A :class:`~flexsym.model.BeamModel` (the dissertation's assumed-modes model (2.26),
        the coordinates of :func:`beam_placement_problem`; ``modes`` is ignored), or a
        :class:`~flexsym.structure.Structure` (the modal state space of
        :meth:`flexsym.modal.ModalModel.state_space` built on its first ``modes`` flexible
        natural modes and its rigid-body modes, :func:`flexsym.leadlag.structure_model`).
    kinds : sequence of str
        One per sensor: ``"displacement"`` (``"position"``), ``"slope"``, ``"velocity"``
        (``"rate"``).
    modes : int
        Flexible modes of a structure's model.
    actuator : str or (str, float), optional
        A structure's actuator (:func:`flexsym.leadlag.structure_model`).

    Returns
    -------
    PlacementProblem

    Examples
    --------
    For a BeamModel the problem reproduces :func:`beam_placement_problem`; for a
    structure, C(S) is the output matrix of the structure's modal model with the
    sensors at S:

    >>> from flexsym.model import Beam, BeamModel
    >>> m = BeamModel(Beam(1.0, 1.0, 1.0), 1)
    >>> p = placement_problem(m, ["position", "rate"])
    >>> A, B, C_of_S, _ = beam_placement_problem(m, ["position", "rate"])
    >>> bool(np.array_equal(p.A, A)), bool(np.allclose(p.C([0.7, 0.3]), C_of_S([0.7, 0.3])))
    (True, True)
    >>> from flexsym.leadlag import structure_model
    >>> from flexsym.structure import preset
    >>> q = placement_problem(preset("slewing-link"), ["slope", "velocity"], modes=2)
    >>> G = structure_model(preset("slewing-link"), 2, [("slope", 0.4), ("velocity", 0.9)])
    >>> bool(np.allclose(q.C([0.4, 0.9]), np.asarray(G.state_space().C), atol=1e-14))
    True
    """
    from .model import BeamModel
    from .structure import Structure

    kinds = _kinds(kinds)
    if isinstance(source, BeamModel):
        return _beam_problem(source, kinds)
    if isinstance(source, Structure):
        return _structure_problem(source, kinds, int(modes), actuator)
    raise ValueError(f"source must be a BeamModel or a Structure, got {type(source).__name__}")


def _beam_problem(model, kinds) -> PlacementProblem:
    from .eigenmodes import natural_modes
    from .model import BeamModel
    from .structure import End, Segment, Structure

    beam = model.beam
    G = model.state_space([0.0])
    A, B = np.asarray(G.A), np.asarray(G.B)
    _, V = model.modal_basis()
    N, n = 2 * V.shape[1], model.n_modes
    # the assumed modes (2.17) are the clamped-free shapes: certified by natural_modes
    cant = Structure((Segment(beam.length, 1.0, 1.0),), End("clamped"), End("free"))
    nm = natural_modes(cant, n)
    shapes = [nm.shape(i) for i in range(1, n + 1)]
    # v = z + Σ φ_i q_i (3.5); slope v' = Σ φ_i' q_i

    def row(kind, vals):
        out = np.zeros(N)
        out[slice(1, None, 2) if kind == "velocity" else slice(0, None, 2)] = vals @ V
        return out

    def column(k, x, d):
        kind = kinds[k]
        dd = d + (1 if kind == "slope" else 0)
        if dd == 0:
            vals = model.output_matrix([x])[0]
        else:
            vals = np.r_[0.0, [float(sh(x, dd)) for sh in shapes]]
        return row(kind, vals)

    Vb = [[float(v) for v in r] for r in V]

    def column_ball(k, lo, hi, d, prec):
        import flint

        kind = kinds[k]
        dd = d + (1 if kind == "slope" else 0)
        if dd > 3:
            raise ValueError("derivative order above 3")
        with flint.ctx.workprec(prec):
            X = _interval(lo, hi)
            vals = [flint.arb(1 if dd == 0 else 0)] + [sh.ball(X, dd, prec) for sh in shapes]
            mod = [sum((vals[j] * Vb[j][c] for j in range(len(vals))), flint.arb(0))
                   for c in range(len(Vb[0]))]
            out = [flint.arb(0)] * N
            for c, v in enumerate(mod):
                out[2 * c + (1 if kind == "velocity" else 0)] = v
        return out

    return PlacementProblem(A=A, B=B, kinds=kinds, bounds=((0.0, beam.length),) * len(kinds),
                            column=column, column_ball=column_ball,
                            # v'(0) = Σ φ_i'(0) q_i = 0: the assumed modes are clamped at 0
                            zero_ends=tuple(((0.0, 1),) if k == "slope" else ()
                                            for k in kinds),
                            rebuild=lambda nn: _beam_problem(BeamModel(beam, nn), kinds),
                            n_modes=n, name=beam.name, unit=beam.unit)


def _structure_problem(structure, kinds, n, actuator) -> PlacementProblem:
    from .eigenmodes import natural_modes
    from .leadlag import _fixed, structure_model

    if n < 1:
        raise ValueError(f"modes must be >= 1, got {n}")
    nm = natural_modes(structure, n)
    model = structure_model(structure, n, [(k, 0.5 * structure.length) for k in kinds],
                            actuator, modes=nm)
    ss = model.state_space()
    A, B = np.asarray(ss.A), np.asarray(ss.B)
    R = nm.rigid_body_modes
    shapes = [nm.rigid_shape(k) for k in range(1, R + 1)] + [nm.shape(i) for i in range(1, n + 1)]
    omega = [0.0] * R + [float(w) for w in nm.omega[:n]]
    N = 2 * len(shapes)
    Lx = structure.length
    multi = len(nm._problem.structure.segments) > 1

    def column(k, x, d):
        kind = kinds[k]
        dd = d + (1 if kind == "slope" else 0)
        out = np.zeros(N)
        for j, (sh, w) in enumerate(zip(shapes, omega)):
            v = 0.0 if (d == 0 and _fixed(structure, x, dd)) else float(sh(x, dd))
            if kind == "velocity":
                out[2 * j + 1] = v
            else:
                out[2 * j] = v / w if w > 0 else v
        return out

    def column_ball(k, lo, hi, d, prec):
        import flint

        if multi:
            raise ValueError("certified placement needs a uniform structure (interval mode "
                             "shapes across the joints of segments are not implemented)")
        kind = kinds[k]
        dd = d + (1 if kind == "slope" else 0)
        if dd > 3:
            raise ValueError("derivative order above 3")
        with flint.ctx.workprec(prec):
            X = _interval(lo, hi)
            out = [flint.arb(0)] * N
            for j, (sh, w) in enumerate(zip(shapes, omega)):
                v = sh.ball(X, dd, prec)
                if kind == "velocity":
                    out[2 * j + 1] = v
                else:
                    out[2 * j] = v / w if w > 0 else v
        return out

    zero = []
    for kind in kinds:
        dd = 1 if kind == "slope" else 0
        ends = []
        for e in (0.0, Lx):
            mu = 0   # c_k and its first mu − 1 derivatives vanish at e for every mode
            while _fixed(structure, e, dd + mu):
                mu += 1
            if mu:
                ends.append((e, mu))
        zero.append(tuple(ends))
    return PlacementProblem(A=A, B=B, kinds=kinds, bounds=((0.0, Lx),) * len(kinds),
                            column=column, column_ball=column_ball, zero_ends=tuple(zero),
                            rebuild=lambda nn: _structure_problem(structure, kinds, nn, actuator),
                            n_modes=n, name=structure.name, unit=structure.unit)


def index_gradient(A, C, dC, lams, Q) -> tuple[float, np.ndarray]:
    """J* of (4.6) of [Thesis]_ and its gradient in the sensor positions.

    J_i = min_u ‖G_i u − q_i‖² with G_i = Ψ_i Cᵗ; the k-th column of G_i depends on x_k
    only, so, with y_i = argmin and r_i = q_i − G_i y_i the residual,

        ∂J_i/∂x_k = −2 Re( conj(y_{ik}) (Ψ_i c_k'(x_k))ᴴ r_i )

    (differentiate J_i = ‖q_i‖² − b_iᴴ M_i⁻¹ b_i, b = Gᴴq, M = GᴴG: the terms in dM and
    db combine into the residual).

    Parameters
    ----------
    A : (n, n) array_like
        State matrix.
    C : (m, n) array_like
        Output matrix C(S).
    dC : (m, n) array_like
        Row k: dc_k/dx_k (:meth:`PlacementProblem.dC`).
    lams : sequence of complex
        Observer eigenvalues.
    Q : (n, n) array_like
        Targets.

    Returns
    -------
    (float, numpy.ndarray)
        J* and its gradient (m,).

    Examples
    --------
    Against central differences on a beam problem:

    >>> from flexsym.model import Beam, BeamModel
    >>> p = placement_problem(BeamModel(Beam(1.0, 1.0, 1.0), 1), ["position", "rate"])
    >>> lams, S = [-1, -2, -1 + 2j, -1 - 2j], np.array([0.6, 0.3])
    >>> Q = orthonormal_targets(initial_eigenvectors(p.A, p.C(S), lams)[0], lams)
    >>> J, g = index_gradient(p.A, p.C(S), p.dC(S), lams, Q)
    >>> h = 1e-6
    >>> fd = [(optimal_eigenvectors(p.A, p.C(S + h * e), lams, Q)[2]
    ...        - optimal_eigenvectors(p.A, p.C(S - h * e), lams, Q)[2]) / (2 * h)
    ...       for e in np.eye(2)]
    >>> bool(np.allclose(g, fd, rtol=1e-6, atol=1e-8))
    True
    """
    A = _square(A, "A")
    C = np.atleast_2d(np.asarray(C, float))
    dC = np.atleast_2d(np.asarray(dC, float))
    lams = _eigs(lams, A.shape[0])
    Q = np.asarray(Q, dtype=complex)
    n = A.shape[0]
    J, grad = 0.0, np.zeros(C.shape[0])
    for i, lam in enumerate(lams):
        M = lam * np.eye(n) - A.T
        G = np.linalg.solve(M, C.T.astype(complex))
        dG = np.linalg.solve(M, dC.T.astype(complex))
        y, *_ = np.linalg.lstsq(G, Q[:, i], rcond=None)
        r = Q[:, i] - G @ y
        J += float(np.vdot(r, r).real)
        grad += -2 * (np.conj(y) * (dG.conj().T @ r)).real
    if not (np.isfinite(J) and np.isfinite(grad).all()):
        raise ValueError("J* or its gradient is not finite (C(S) rank-deficient?)")
    return J, grad


@dataclass(frozen=True)
class CertifiedPlacement:
    """Result of :func:`certified_placement`.

    ``lower_bound`` is proved: J*(S) ≥ lower_bound for every S ∈ Ω (interval
    branch-and-bound); ``upper_bound`` is a certified upper end of J*(S_best), so the
    global minimum lies in [lower_bound, upper_bound].  ``box`` is the hull of the
    ``candidates`` (boxes not excluded, each with its lower bound), which contain every
    global minimiser.  ``converged``: upper − lower ≤ the tolerance.
    """

    S_best: tuple
    J_best: float
    upper_bound: float
    lower_bound: float
    box: tuple
    candidates: tuple
    boxes: int
    converged: bool
    Q: np.ndarray
    lams: np.ndarray

    @property
    def gap(self) -> float:
        """upper_bound − lower_bound."""
        return self.upper_bound - self.lower_bound


class _BoxBounds:
    """Ball evaluation of J* (4.6) over boxes of sensor positions (certified_placement)."""

    def __init__(self, problem: PlacementProblem, lams, Q, prec: int) -> None:
        import flint

        self.p, self.prec = problem, prec
        self.cache: dict = {}
        n = problem.A.shape[0]
        with flint.ctx.workprec(prec):
            At = flint.acb_mat([[flint.acb(float(v)) for v in r] for r in problem.A.T])
            self.psi, self.q, self.qq = [], [], []
            for i, lam in enumerate(lams):
                Mi = flint.acb_mat(n, n, [flint.acb(complex(lam)) if r == c else 0
                                          for r in range(n) for c in range(n)]) - At
                try:
                    self.psi.append(Mi.inv())
                except ZeroDivisionError:
                    raise ValueError(f"λ = {lam} is (numerically) an eigenvalue of A") from None
                q = flint.acb_mat(n, 1, [flint.acb(complex(v)) for v in Q[:, i]])
                self.q.append(q)
                self.qq.append((q.conjugate().transpose() * q)[0, 0].real)

    def col(self, k, lo, hi, d):
        """c_k^(d) on [lo, hi]: the direct enclosure intersected with the mean-value form
        c^(d)(m) + c^(d+1)([lo, hi])·[lo − m, hi − m] (second order in the width)."""
        import flint

        key = (self.p.kinds[k], lo, hi, d)   # the column depends on the kind only
        if key not in self.cache:
            kk = self.p.kinds.index(self.p.kinds[k])
            direct = self.p.column_ball(kk, lo, hi, d, self.prec)
            if hi > lo:
                try:
                    slope = self.col(k, lo, hi, d + 1)
                except ValueError:      # derivative order above what is available
                    slope = None
                if slope is not None:
                    m = 0.5 * (lo + hi)
                    mid = self.col(k, m, m, d)
                    with flint.ctx.workprec(self.prec):
                        h = _interval(lo - m, hi - m)
                        direct = [a.intersection(c + s_ * h) if a.overlaps(c + s_ * h) else a
                                  for a, c, s_ in zip(direct, mid, slope)]
            self.cache[key] = direct
        return self.cache[key]

    def _columns(self, box, force: bool = False):
        """Columns spanning a space that holds range C(S)ᵗ for every S in the box.

        Near a coincidence of same-kind sensors or an end where the output vanishes,
        the Newton divided differences c[x_1, x_2] ∈ hull c'(…), c[x_1, x_2, x_3] ∈
        hull c''(…)/2 (mean value theorem, componentwise) replace the nearly dependent
        columns: the same span for distinct points, a larger one at coincidences, so the
        distance of q_i to it stays a lower bound of J_i.  ``force``: use them at any
        distance (a retry when the plain columns cancel below their enclosure's width).
        Returns (columns, plain)."""
        import flint

        m = self.p.m
        cols: list = [None] * m
        plain = True
        used = [False] * m
        for k in range(m):
            if used[k]:
                continue
            lo, hi = box[k]
            w = max(hi - lo, 1e-300)
            group = [k]
            for l_ in range(k + 1, m):
                if (not used[l_] and self.p.kinds[l_] == self.p.kinds[k]
                        and (force or box[l_][0] - box[group[-1]][1] <= w)):
                    group.append(l_)
            ends = [(e, mu) for e, mu in self.p.zero_ends[k]
                    if force or min(abs(e - lo), abs(e - hi)) <= w or lo <= e <= hi]
            nodes_lo = min([box[g][0] for g in group] + [e for e, _ in ends])
            nodes_hi = max([box[g][1] for g in group] + [e for e, _ in ends])
            # c = (x − e)^mu c[e, …, e, x]: the end enters as a node of multiplicity mu
            off = max([mu for _, mu in ends], default=0)
            if len(group) == 1 and not ends:
                cols[k] = self.col(k, lo, hi, 0)
                used[k] = True
                continue
            plain = False
            for j, g in enumerate(group):
                order = j + off
                used[g] = True
                if order == 0:
                    cols[g] = self.col(g, box[g][0], box[g][1], 0)
                    continue
                try:
                    c = self.col(g, nodes_lo, nodes_hi, order)
                except ValueError:
                    cols[g] = self.col(g, box[g][0], box[g][1], 0)
                    continue
                fac = math.factorial(order)
                cols[g] = [v / fac for v in c] if fac > 1 else c
        with flint.ctx.workprec(self.prec):
            return [[flint.acb(v) for v in c] for c in cols], plain

    def _solve(self, i, cols):
        import flint

        n, m = len(cols[0]), len(cols)
        Ct = flint.acb_mat(n, m, [cols[k][r] for r in range(n) for k in range(m)])
        G = self.psi[i] * Ct
        # precondition by a point matrix T = R⁻¹ of the QR of G's midpoint: the same range,
        # nearly orthonormal columns, so the interval Gram matrix stays invertible
        T = None
        Gm = np.array([[complex(G[r, k].mid()) for k in range(m)] for r in range(n)])
        if np.isfinite(Gm).all():
            R = np.linalg.qr(Gm, mode="r")
            if np.abs(np.diag(R)).min() > 1e-12 * max(np.abs(R).max(), 1e-300):
                Ti = np.linalg.inv(R)
                T = flint.acb_mat(m, m, [complex(v) for v in Ti.ravel()])
        Gt = G if T is None else G * T
        GH = Gt.conjugate().transpose()
        b = GH * self.q[i]
        yt = (GH * Gt).solve(b)
        Ji = self.qq[i] - (b.conjugate().transpose() * yt)[0, 0].real
        return Ji, G, (yt if T is None else T * yt)

    def _support_bound(self, i, cols):
        """J_i ≥ dist(q_i, Ψ_i W)², W spanned by the unit vectors of the entries that are
        not exactly zero in some column (a subspace holding every column, whatever S)."""
        import flint

        supp = tuple(r for r in range(len(cols[0])) if any(not c[r].is_zero() for c in cols))
        key = ("support", i, supp)
        if key not in self.cache:
            n = len(cols[0])
            unit = [[flint.acb(1 if r == j else 0) for j in supp] for r in range(n)]
            try:
                self.cache[key] = self._solve(i, [[unit[r][k] for r in range(n)]
                                                  for k in range(len(supp))])[0]
            except ZeroDivisionError:
                self.cache[key] = flint.arb(0)
        return self.cache[key]

    def point(self, S):
        """Ball of J*(S) at a point."""
        import flint

        with flint.ctx.workprec(self.prec):
            cols = [[flint.acb(v) for v in self.col(k, x, x, 0)] for k, x in enumerate(S)]
            return sum((self._solve(i, cols)[0] for i in range(len(self.psi))), flint.arb(0))

    def lower(self, box) -> float:
        """A proved lower bound of J* over the box (natural and mean-value forms)."""
        first = self._lower(box, False)
        if first[1]:
            return first[0]
        return max(first[0], self._lower(box, True)[0])

    def _lower(self, box, force: bool) -> tuple[float, bool]:
        import flint

        with flint.ctx.workprec(self.prec):
            cols, plain = self._columns(box, force)
            nat = flint.arb(0)
            parts = []
            for i in range(len(self.psi)):
                try:
                    Ji, G, y = self._solve(i, cols)
                except ZeroDivisionError:
                    # M_i not certifiably invertible on the box: range G_i(S) lies in
                    # Ψ_i·span{e_j : j in the structural support of the columns}
                    parts = None
                    Ji = self._support_bound(i, cols)
                if Ji.lower() > 0:
                    nat += Ji.lower()
                if parts is not None:
                    parts.append((Ji, G, y))
            best = max(_down(nat), 0.0)
            if not plain or parts is None:
                return best, parts is not None
            # mean-value form: J(X) ⊆ J(c) + Σ_k ∂_k J(X) (X_k − c_k)
            c = [0.5 * (lo + hi) for lo, hi in box]
            try:
                Jc = self.point(c)
            except ZeroDivisionError:
                return best, True
            dcols = [[flint.acb(v) for v in self.col(k, lo, hi, 1)]
                     for k, (lo, hi) in enumerate(box)]
            mv = Jc
            for k, (lo, hi) in enumerate(box):
                gk = flint.arb(0)
                for i, (Ji, G, y) in enumerate(parts):
                    n = G.nrows()
                    r = self.q[i] - G * y
                    dg = self.psi[i] * flint.acb_mat(n, 1, dcols[k])
                    gk += -2 * (y[k, 0].conjugate() * (dg.conjugate().transpose() * r)[0, 0]).real
                mv += gk * (_interval(lo, hi) - c[k])
            return max(best, _down(mv)), True


def _down(a) -> float:
    """A float64 number ≤ every point of the ball ``a``."""
    import flint

    lo = a.lower()
    f = float(lo)
    if flint.arb(f) > lo:
        f = float(np.nextafter(f, -np.inf))
    return f


def _up(a) -> float:
    """A float64 number ≥ every point of the ball ``a``."""
    import flint

    hi = a.upper()
    f = float(hi)
    if flint.arb(f) < hi:
        f = float(np.nextafter(f, np.inf))
    return f


def certified_placement(problem: PlacementProblem, lams: Sequence[complex], Q, *,
                        tol: float = 1e-6, max_boxes: int = 20000, min_width: float = 1e-9,
                        prec: int = 64, starts: int = 7,
                        progress: Callable[[int, int], None] | None = None) -> CertifiedPlacement:
    """Certified global minimum of J*(S) (4.6)–(4.7) of [Thesis]_ over Ω, for 1–3 sensors.

    Interval branch-and-bound: every box of positions gets a *proved* lower bound of J*
    from python-flint ball arithmetic — the certified mode shapes on the interval
    (:meth:`flexsym.eigenmodes.ModeShape.ball`), Ψ_i = (λ_iI − Aᵗ)⁻¹ enclosed, and J_i =
    ‖q_i‖² − b_iᴴ M_i⁻¹ b_i (4.6) with b = Gᴴq, M = GᴴG evaluated on the boxes (the
    natural form), improved by the mean-value form J(c) + ∇J(X)·(X − c) with the gradient
    of :func:`index_gradient` enclosed on the box.  Near a coincidence of two sensors of
    one kind, or an end where the output vanishes, divided differences keep M invertible
    (see ``_BoxBounds._columns``).  Sensors of one kind are interchangeable, so only
    x_k ≤ x_l is searched for them.  Upper bounds: float64 multistart L-BFGS-B with the
    exact gradient, then J* at the best point in ball arithmetic.  A box is discarded when
    its lower bound exceeds the best upper bound; the search ends when the smallest lower
    bound is within ``tol`` of it (``converged``), or after ``max_boxes`` boxes.

    Parameters
    ----------
    problem : PlacementProblem
    lams : sequence of complex
        Observer eigenvalues (distinct, closed under conjugation).
    Q : (n, n) array_like
        The targets (step 3 of §4.1.3), taken as exact float64 numbers.
    tol : float
        Absolute gap upper − lower at which the search stops.
    max_boxes : int
        Largest number of boxes bounded.
    min_width : float
        Boxes narrower than this (in every coordinate) are not split further; they stay
        candidates with their bound.
    prec : int
        Working precision of the balls, bits.
    starts : int
        Grid points per coordinate for the float64 local starts.
    progress : callable, optional
        ``progress(k, max_boxes)`` as boxes are bounded.

    Returns
    -------
    CertifiedPlacement

    Notes
    -----
    What is proved is about J* of the given data: A, B, λ_i, Q and the modal scalings as
    the float64 numbers the design uses, the mode shapes exact (certified enclosures).

    Examples
    --------
    One displacement sensor on a beam with one flexible mode: the proved lower bound is
    below J* on a dense grid, and the certified upper bound is attained at S_best:

    >>> from flexsym.model import Beam, BeamModel
    >>> p = placement_problem(BeamModel(Beam(1.0, 1.0, 1.0), 1), ["position"])
    >>> lams = [-1, -2, -1 + 2j, -1 - 2j]
    >>> Q = orthonormal_targets(initial_eigenvectors(p.A, p.C([0.5]), lams)[0], lams)
    >>> r = certified_placement(p, lams, Q, tol=1e-6)
    >>> grid = [optimal_eigenvectors(p.A, p.C([x]), lams, Q)[2] for x in np.linspace(0, 1, 201)]
    >>> r.converged, bool(r.lower_bound <= min(grid)), r.lower_bound <= r.J_best <= r.upper_bound
    (True, True, True)
    """
    import heapq
    import itertools

    import scipy.optimize

    if not isinstance(problem, PlacementProblem):
        raise ValueError(f"problem must be a PlacementProblem, got {type(problem).__name__}")
    m = problem.m
    if not 1 <= m <= 3:
        raise ValueError(f"certified_placement handles 1 to 3 sensors, got {m}")
    A = problem.A
    lams = _eigs(lams, A.shape[0])
    Q = np.asarray(Q, dtype=complex)
    if Q.shape != A.shape:
        raise ValueError(f"Q must be {A.shape[0]}×{A.shape[0]}, got {Q.shape}")
    if not (tol > 0 and max_boxes >= 1 and min_width > 0):
        raise ValueError("tol and min_width must be > 0, max_boxes >= 1")
    bounds = [tuple(map(float, b)) for b in problem.bounds]
    same = [(k, l_) for k in range(m) for l_ in range(k + 1, m)
            if problem.kinds[k] == problem.kinds[l_]]

    def ordered(S):
        return all(S[k] <= S[l_] for k, l_ in same)

    def fg(S):
        try:
            return index_gradient(A, problem.C(S), problem.dC(S), lams, Q)
        except (ValueError, np.linalg.LinAlgError):
            return math.inf, np.zeros(m)

    # upper bound: multistart local search with the exact gradient
    axes = [np.linspace(lo, hi, max(2, starts)) for lo, hi in bounds]
    pts = [S for S in itertools.product(*axes) if ordered(S)]
    vals = sorted((fg(S)[0], S) for S in pts)
    best_S, best_f = tuple(float(v) for v in vals[0][1]), vals[0][0]
    for f0, S0 in vals[:max(3, 2 * m)]:
        r = scipy.optimize.minimize(fg, S0, jac=True, method="L-BFGS-B", bounds=bounds)
        S = tuple(np.sort(r.x) if len(same) == m * (m - 1) // 2 and m > 1 else r.x)
        f = fg(S)[0]
        if f < best_f:
            best_S, best_f = tuple(float(v) for v in S), f
    bb = _BoxBounds(problem, lams, Q, prec)
    try:
        UB = _up(bb.point(best_S))
    except ZeroDivisionError:
        raise ValueError(f"J* at the best start {best_S} cannot be certified (C(S) not of "
                         "full rank in ball arithmetic; raise prec)") from None
    counter = itertools.count()
    root = tuple(bounds)
    heap = [(bb.lower(root), next(counter), root)]
    final: list = []
    done = 0
    while heap and done < max_boxes:
        lb, _, box = heapq.heappop(heap)
        if lb > UB:
            continue
        if UB - lb <= tol:
            heapq.heappush(heap, (lb, next(counter), box))
            break
        widths = [(hi - lo) / max(b[1] - b[0], 1e-300) for (lo, hi), b in zip(box, bounds)]
        k = int(np.argmax(widths))
        if box[k][1] - box[k][0] <= min_width:
            final.append((lb, box))
            continue
        mid = 0.5 * (box[k][0] + box[k][1])
        for half in ((box[k][0], mid), (mid, box[k][1])):
            child = box[:k] + (half,) + box[k + 1:]
            if any(child[a][0] > child[b][1] for a, b in same):
                continue  # x_a > x_b everywhere: the mirror box is searched
            c = tuple(0.5 * (lo + hi) for lo, hi in child)
            fc = fg(c)[0] if ordered(c) else math.inf
            if fc < best_f:
                try:
                    ub = _up(bb.point(c))
                except ZeroDivisionError:  # C(c) not certifiably of full rank
                    ub = math.inf
                if ub < UB:
                    UB, best_S, best_f = ub, tuple(float(v) for v in c), fc
            clb = bb.lower(child)
            done += 1
            if clb <= UB:
                heapq.heappush(heap, (clb, next(counter), child))
        if progress is not None and done % 50 == 0:
            progress(min(done, max_boxes), max_boxes)
    if progress is not None:
        progress(max_boxes, max_boxes)
    cands = [(lb, box) for lb, _, box in heap if lb <= UB] + [(lb, b) for lb, b in final
                                                                if lb <= UB]
    LB = min([lb for lb, _ in cands] + [UB])
    hull = tuple((min(b[k][0] for _, b in cands), max(b[k][1] for _, b in cands))
                 for k in range(m)) if cands else tuple((v, v) for v in best_S)
    return CertifiedPlacement(S_best=best_S, J_best=float(best_f), upper_bound=UB,
                              lower_bound=float(LB), box=hull,
                              candidates=tuple(sorted(cands)[:1000]), boxes=done,
                              converged=bool(UB - LB <= tol), Q=Q, lams=lams)


@dataclass(frozen=True)
class ClosedLoopStability:
    """Result of :func:`closed_loop_stability`."""

    poles: np.ndarray
    max_real: float
    rhp_count: int | None
    certified: bool
    note: str

    @property
    def stable(self) -> bool:
        """No closed-loop pole in Re s ≥ 0 (certified when ``certified``)."""
        return self.rhp_count == 0 if self.certified else bool(self.max_real < 0)


def closed_loop_stability(plant: tuple, rom: tuple, K, L) -> ClosedLoopStability:
    """Closed-loop poles of an evaluation plant with a ROM's observer controller, certified.

    The closed-loop matrix of :func:`flexsym.spillover.closed_loop_matrix`; its float64
    eigenvalues give ``max_real``, and the number of eigenvalues in Re s > 0 is proved by
    Routh's array (:func:`flexsym.robust.routh_count`) on the exact characteristic
    polynomial of the matrix (its float64 entries taken as exact rationals: the design
    as built).

    Parameters
    ----------
    plant : tuple
        (A_e, B_e, C_e) of the evaluation model.
    rom : tuple
        (A, B, C) of the ROM.
    K, L : array_like
        Controller and observer gains.

    Returns
    -------
    ClosedLoopStability

    Examples
    --------
    >>> A, B, C = [[0, 1], [0, 0]], [[0], [1]], [[1, 0]]
    >>> s = closed_loop_stability((A, B, C), (A, B, C), [[2, 3]], [[7], [12]])
    >>> s.rhp_count, s.certified, s.max_real < 0
    (0, True, True)
    >>> closed_loop_stability((A, B, C), (A, B, C), [[-2, 3]], [[7], [12]]).rhp_count
    1
    """
    from fractions import Fraction

    import flint

    from .errors import CertificationError
    from .robust import routh_count
    from .spillover import closed_loop_matrix

    M = closed_loop_matrix(plant, rom, K, L)
    if not np.isfinite(M).all():
        raise ValueError("the closed-loop matrix has non-finite entries")
    ev = np.linalg.eigvals(M)
    ev = ev[np.lexsort((ev.imag, np.abs(ev)))]
    Mq = flint.fmpq_mat(M.shape[0], M.shape[1],
                        [flint.fmpq(*Fraction(float(v)).as_integer_ratio()) for v in M.ravel()])
    cp = Mq.charpoly()
    coeffs = [Fraction(int(c.p), int(c.q)) for c in reversed(cp.coeffs())]
    try:
        cnt = routh_count(coeffs)
        ok, note = True, "Routh array on the exact characteristic polynomial"
    except CertificationError as exc:
        cnt, ok, note = None, False, f"not certified: {exc}"
    return ClosedLoopStability(poles=ev, max_real=float(ev.real.max()), rhp_count=cnt,
                               certified=ok, note=note)


# --------------------------------------------------------------------------
# symbolic derivation of Theorem 4.2
# --------------------------------------------------------------------------


def derive_theorem_4_2(n: int = 3, m: int = 2) -> dict:
    """Derive u_i*, f_i*, J_i* of Theorem 4.2 of [Thesis]_ from the cost ‖f_i − q_i‖² with SymPy.

    One column of J = ‖F − Q‖_F² (Definition 4.1) with f_i = Ψ_i C^t u_i (4.8),
    G = Ψ_i C^t: J_i = ‖G u − q‖².  Two routes: (i) matrix calculus on
    MatrixSymbols, ∂J_i/∂u for symbolic dimensions; (ii) explicit n × m symbolic
    entries, gradient of the scalar J_i, linear solve for u, and the minimum value.
    Real λ_i (real G); the complex case is the same with ^H.  The self-checks are
    zero differences: the Hessian is 2 G^t G (convex, so the stationary point is the
    minimum) and the matrix-calculus gradient is 2G^tGu − 2G^tq.

    Parameters
    ----------
    n : int
        Number of states (rows of G).
    m : int
        Number of sensors (columns of G).

    Returns
    -------
    dict
        ``shape`` ((n, m)), ``cost`` (J_i expanded), ``gradient``, ``matrix_gradient``,
        ``u_solved``, ``f_solved`` (G u_solved), ``J_min`` (sympy objects) and
        ``checks`` (name → bool).

    Examples
    --------
    >>> d = derive_theorem_4_2(n=2, m=1)
    >>> all(d["checks"].values()), len(d["checks"])
    (True, 2)

    The stationary point is the least-squares solution, and the minimum its
    residual, checked at numbers:

    >>> import sympy
    >>> g = {sympy.Symbol(f"g{i}0", real=True): v for i, v in enumerate([1.0, 2.0])}
    >>> q = {sympy.Symbol(f"q{i}", real=True): v for i, v in enumerate([0.6, 0.8])}
    >>> u = float(d["u_solved"][0].subs({**g, **q}))
    >>> sol, res, _, _ = np.linalg.lstsq([[1.0], [2.0]], [0.6, 0.8], rcond=None)
    >>> bool(np.isclose(u, sol[0])), bool(np.isclose(float(d["J_min"].subs({**g, **q})), res[0]))
    (True, True)
    """
    import sympy as sp

    d = _derive_theorem_4_2(int(n), int(m))
    # a fresh dict, its mutable matrices copied: the derivation is cached (the claim, the
    # derivation script and the notebook of Chapter IV ask for the same one)
    return {k: (v.copy() if isinstance(v, sp.MutableDenseMatrix) else v) for k, v in d.items()} \
        | {"checks": dict(d["checks"])}


@functools.lru_cache(maxsize=8)
def _derive_theorem_4_2(n: int, m: int) -> dict:
    """:func:`derive_theorem_4_2` itself (cached; callers get copies)."""
    import sympy as sp

    Gs = sp.MatrixSymbol("G", n, m)
    us = sp.MatrixSymbol("u", m, 1)
    qs = sp.MatrixSymbol("q", n, 1)
    Jm = us.T * Gs.T * Gs * us - 2 * qs.T * Gs * us   # ‖Gu − q‖² less the constant, 1×1
    try:
        grad = Jm.diff(us)                               # SymPy matrix calculus, symbolic n, m
    except (TypeError, AttributeError, NotImplementedError):  # older SymPy
        grad = None
    checks: dict[str, bool] = {}
    # explicit entries
    g = sp.Matrix(n, m, lambda i, j: sp.Symbol(f"g{i}{j}", real=True))
    u = sp.Matrix(m, 1, lambda i, j: sp.Symbol(f"u{i}", real=True))
    q = sp.Matrix(n, 1, lambda i, j: sp.Symbol(f"q{i}", real=True))
    f = g * u
    J = sp.expand(((f - q).T * (f - q))[0, 0])  # ‖f_i − q_i‖², one column of (4.3)
    gradJ = sp.Matrix([sp.diff(J, ui) for ui in u])
    sol = sp.solve(list(gradJ), list(u), dict=True)
    if len(sol) != 1:
        raise RuntimeError("stationarity equations did not give a unique solution")
    u_solved = sp.Matrix([sol[0][ui] for ui in u])
    Jmin = sp.simplify(J.subs({ui: vi for ui, vi in zip(u, u_solved)}))
    GtG = g.T * g
    H = sp.hessian(J, list(u))
    checks["Hessian 2 G^t G (convex: the stationary point is the minimum)"] = \
        sp.simplify(H - 2 * GtG) == sp.zeros(m, m)
    if grad is not None:
        # matrix calculus: gradient 2 G^t G u − 2 G^t q
        target = 2 * Gs.T * Gs * us - 2 * Gs.T * qs
        checks["matrix-calculus gradient = 2G^tGu − 2G^tq"] = \
            sp.simplify((grad - target).as_explicit()) == sp.zeros(m, 1)
    return {"shape": (n, m), "cost": J, "gradient": gradJ, "matrix_gradient": grad, "u_solved": u_solved,
            "f_solved": g * u_solved, "J_min": Jmin, "checks": checks}


# --------------------------------------------------------------------------
# helpers
# --------------------------------------------------------------------------


def _square(M, name):
    M = np.asarray(M)
    if M.ndim != 2 or M.shape[0] != M.shape[1]:
        raise ValueError(f"{name} must be a square matrix, got shape {M.shape}")
    if not np.isfinite(M).all():
        raise ValueError(f"{name} has non-finite entries")
    return M


def _eigs(lams, n) -> np.ndarray:
    lams = np.asarray(lams, dtype=complex).ravel()
    if lams.size != n:
        raise ValueError(f"{n} eigenvalues needed, got {lams.size}")
    if not np.isfinite(lams).all():
        raise ValueError("eigenvalues must be finite")
    for i in range(n):
        if np.sum(np.abs(lams - lams[i]) < 1e-12 * max(1.0, abs(lams[i]))) > 1:
            raise ValueError(f"eigenvalues must be distinct (λ = {lams[i]} repeated)")
        if lams[i].imag != 0 and not np.any(np.abs(lams - lams[i].conj()) < 1e-12 * abs(lams[i])):
            raise ValueError(f"eigenvalues must be closed under conjugation ({lams[i]})")
    return lams


def _partner(lams, i) -> int:
    d = np.abs(lams - lams[i].conj())
    d[i] = np.inf
    return int(np.argmin(d))


def _closed_loop_kappa(M) -> float:
    _, V = np.linalg.eig(M)
    return kappa2(V / np.linalg.norm(V, axis=0))


def _eig_error(M, lams) -> float:
    """Largest distance between eig(M) and the assigned set (optimal matching)."""
    import scipy.optimize

    ev = np.linalg.eigvals(M)
    D = np.abs(ev[:, None] - np.asarray(lams)[None, :])
    r, c = scipy.optimize.linear_sum_assignment(D)
    return float(D[r, c].max())
