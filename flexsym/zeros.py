"""Certified zeros and poles of the n-mode beam, eqs. (3.7)–(3.15) of [Thesis]_.

The numerator of P = C(s²M + K)⁻¹F / (ρL) (3.7) is, in λ = s² (3.8), (3.14),

    a_n(λ) = Π(λ + ω_i²) − λ Σ K_i Π_{j≠i}(λ + ω_j²),   K_i = Φ_i φ_i(x_j),

and the denominator is λ d_n(λ) with d_n = a_n|_{K_i → Φ_i²} (Schur complement
of M).  The engine:

1. **Float64 approximation without coefficients.**  Dividing by Π(λ + ω_i²),
   a_n = 0 ⟺ c + Σ K_i ω_i²/(λ + ω_i²) = 0 with c = 1 − ΣK_i, i.e. μ = −λ is an
   eigenvalue of the diagonal-plus-rank-one matrix diag(ω_i²) + (1/c) u vᵀ,
   u_i = ω_i, v_i = K_i ω_i.  Batched LAPACK over all sensor positions.  No
   polynomial coefficient is ever
   formed in float64 (they span ~10³⁰⁰ at n = 50, where ``numpy.roots``
   overflows).
2. **Certification in ball arithmetic (python-flint).**  a_n is built as an
   ``arb_poly`` from certified ω_i², Φ_i, φ_i(x_j) (:mod:`flexsym.modes`), and
   each approximate zero is certified by the Krawczyk test in complex ball
   arithmetic: for a box D around the candidate c, if
   K(D) = c − Y a(c) + (1 − Y a'(D))(D − c) lies in the interior of D, a has
   exactly one zero in D, and it lies in K(D).  A box centred on the real axis
   proves the zero real (a has real coefficients).  With n pairwise disjoint
   boxes and a leading coefficient 1 − ΣK_i certified non-zero, *all* zeros
   are enclosed.  When a test fails the precision is doubled and the centres
   refined; when the maximum precision is reached, :class:`~flexsym.errors.CertificationError`
   is raised — unverified numbers are never returned.
3. **Many positions at once** (:func:`zeros_sweep`).  The Krawczyk test in Python costs
   milliseconds per position; the sweep certifies all positions together in numpy
   (:mod:`flexsym._vcert`): in the form g(z) = 1 − z Σ K_k/(z + ω_k²), with rigorous
   floating-point bounds on g(z₀), g'(z₀) and ``|g''|`` on a disk, a Rouché inequality
   proves one zero in each of n pairwise disjoint disks around the Newton points (and
   1 − ΣK_k ≠ 0 proves the degree), first in float64, then in extended precision.  A
   position the vectorised test cannot decide goes to the ball-arithmetic certificate
   above, so every returned zero is certified by one of the two; the sets for the
   vectorised positions are materialised lazily.

Any structure, not only the beam: :func:`zeros`, :func:`zeros_sweep`, :func:`poles` and
:func:`gain_sum` also take a :class:`flexsym.family.PlantFamily` (``n`` None) — the modal
model of a structure with the sensor moving along it — and then certify its zeros by
the family's own numerator in the same secular form.

References
----------
.. [Thesis] ``shared/seeds/000_42def49a44f32580.txt``.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable, Sequence

import numpy as np

from . import _validate
from .errors import CertificationError
from .model import (
    Beam, BeamModel, _check_beam, denominator_poly, numerator_poly, secular_poly, sensor_gains,
)

__all__ = [
    "Zero",
    "ZeroSet",
    "approximate_roots",
    "certify_roots",
    "zeros",
    "secular_zeros",
    "certified_zero_set",
    "poles",
    "zeros_sweep",
    "gain_sum",
    "float_up",
]

_KINDS = ("imaginary-axis", "real (NMP pair)", "complex (quadruple)")


def float_up(x) -> float:
    """A float64 upper bound of the arb ball ``x`` (rounded outward, never to 0 if x > 0).

    ``float()`` of a ball's bound rounds to nearest and underflows to 0 below
    ~2.5e-324; a radius printed as 0 would claim an exact result.
    """
    u = x.upper()
    v = float(u)
    if v < u:
        v = math.nextafter(v, math.inf)
    return v


def _check_rel_radius(rel_radius):
    """A target relative radius: a float or an arb ball in (0, 1)."""
    import flint

    if isinstance(rel_radius, flint.arb):
        if not (rel_radius > 0 and rel_radius < 1):
            raise ValueError(f"rel_radius must lie in (0, 1), got {rel_radius}")
        return rel_radius
    r = _validate.positive(rel_radius, "rel_radius")
    if r >= 1:
        raise ValueError(f"rel_radius must be < 1, got {rel_radius!r}")
    return r


@dataclass(frozen=True)
class Zero:
    """One zero of a_n(λ), with a rigorous enclosure.

    Attributes
    ----------
    lam : flint.acb
        Box containing exactly one zero λ = s² of a_n.
    kind : str
        ``"imaginary-axis"`` (λ < 0: s = ±j√−λ), ``"real (NMP pair)"`` (λ > 0:
        s = ±√λ, one zero in the right half plane), ``"complex (quadruple)"``
        (λ and its conjugate, also listed, give s = ±√λ, ±√λ̄: two in the
        right half plane).  Certified: a real zero
        is proved real, the sign of λ and of Im λ are proved.
    """

    lam: object
    kind: str
    prec: int = 128
    """Working precision (bits) of the certificate; derived enclosures are computed at it."""

    @property
    def s(self) -> tuple:
        """Enclosures of the s-plane zeros ±√λ (the principal root first, Re ≥ 0).

        Computed at the certificate's precision ``prec``, so √λ is as tight as λ.
        """
        import flint

        with flint.ctx.workprec(self.prec):
            r = self.lam.sqrt()
        return (r, -r)

    @property
    def rel_radius(self) -> float:
        """Radius of the enclosure relative to ``|λ|``: a float64 rounded *up* (an upper bound)."""
        import flint

        with flint.ctx.workprec(64):
            return float_up(flint.arb(self.lam.rad()) / abs(self.lam).lower())

    @property
    def mid(self) -> complex:
        return complex(self.lam.mid())


@dataclass(frozen=True)
class ZeroSet:
    """All zeros of a_n(λ) for one sensor position, certified.

    ``zeros`` holds one entry per zero in λ (complex ones in conjugate pairs),
    sorted by ``|λ|``; ``leading`` encloses 1 − ΣK_i; ``prec`` is the precision in
    bits at which the certificate was obtained.
    """

    n: int
    x: float
    zeros: tuple[Zero, ...]
    leading: object
    prec: int

    @property
    def lam(self) -> np.ndarray:
        """Midpoints of the λ enclosures (complex128)."""
        return np.array([z.mid for z in self.zeros], dtype=complex)

    @property
    def s(self) -> np.ndarray:
        """Midpoints of all 2n s-plane zeros (complex128)."""
        r = np.sqrt(self.lam.astype(complex))
        return np.concatenate([r, -r])

    @property
    def max_rel_radius(self) -> float:
        return max((z.rel_radius for z in self.zeros), default=0.0)

    @property
    def n_nmp(self) -> int:
        """Number of s-plane zeros in the open right half plane.

        Each λ off the negative real axis gives exactly one: √λ (Re > 0) and
        −√λ; a conjugate pair λ, λ̄ is listed twice and gives the quadruple's two.
        """
        return sum(z.kind != _KINDS[0] for z in self.zeros)

    def kinds(self) -> dict[str, int]:
        out = {k: 0 for k in _KINDS}
        for z in self.zeros:
            out[z.kind] += 1
        return out


# ---------------------------------------------------------------------------
# Σ K_i (Theorem 3.1 part 3)
# ---------------------------------------------------------------------------


def _family(beam, n):
    """The :class:`flexsym.family.PlantFamily` passed where a beam is expected, else None."""
    if isinstance(beam, Beam):
        return None
    from .family import PlantFamily, as_family

    return as_family(beam, n) if isinstance(beam, PlantFamily) else None


def gain_sum(beam: Beam, n: int | None, x, exact: bool = False):
    """Σ K_i(x) (float64, vectorised over x), or an arb ball when ``exact``.

    Theorem 3.1 part 3 of [Thesis]_: a zero is at infinity when Σ K_i = 1.  ``beam`` may
    be a :class:`flexsym.family.PlantFamily` (``n`` None): then Σ of its residues (for a
    modal family a zero is at infinity when it is 0).
    """
    fam = _family(beam, n)
    if fam is not None:
        return fam.gain_sum(x, exact)
    n = _validate.mode_number(n, "n")
    if exact:
        import flint

        with flint.ctx.workprec(128):
            return sum(sensor_gains(beam, n, x, 128), flint.arb(0))
    total = BeamModel(beam, n).gains(x).sum(axis=-1)
    return total if np.ndim(x) else float(total)


# ---------------------------------------------------------------------------
# float64 approximation (batched)
# ---------------------------------------------------------------------------


def approximate_roots(omega2: np.ndarray, K: np.ndarray, newton_steps: int = 0, *,
                      c: np.ndarray | None = None) -> np.ndarray:
    """Float64 zeros of a_n(λ) from the diagonal-plus-rank-one eigenproblem.

    Parameters
    ----------
    omega2 : (n,) array
        ω_i².
    K : (..., n) array
        Gains K_i, any leading batch shape.
    c : (...) array, optional
        The constant of the secular function c + Σ K_i ω_i²/(λ + ω_i²); default 1 − ΣK_i
        (then its zeros are those of a_n).  Any other c gives the zeros of
        c Π(λ + ω_i²) + Σ K_i ω_i² Π_{j≠i}(λ + ω_j²), the shifted modal numerator of
        :class:`flexsym.family.ModalFamily`.

    newton_steps : int
        Optional float64 Newton polish on the secular function.  Off by default:
        near the largest zeros its terms cancel and the polish can *lose*
        accuracy (measured at n = 50: 2.5e-15 → 5e-7 relative); the
        eigenvalues themselves are good to ~1e-15 and the certificate polishes
        in ball arithmetic.

    Returns
    -------
    (..., n) complex array, λ values (sorted by ``|λ|``).  Where 1 − ΣK_i = 0 to
    rounding the matrix is infinite and the row is NaN.

    Notes
    -----
    Near a zero at infinity (0 < ``|c| ≤ 1e-10 Σ|K_i|``) the rank-one part w(Kw)ᵀ/c
    dominates the matrix and the eigensolver's error ε‖A‖ swamps every zero but
    the largest (at c = −3.4e-13 the next one is off by 2e-6 relative, too far
    for the certificate's Newton steps).  There the other n − 1 zeros are taken
    from the bordered pencil [[Ω², w], [(Kw)ᵀ, −c]] − μ[[I, 0], [0, 0]] (the
    secular equation without the division by c: entries O(1), a QZ backward
    error of O(ε)), the largest one from the matrix as before.  Rows with larger
    ``|c|`` are unchanged (bit for bit).
    """
    omega2 = np.asarray(omega2, dtype=float)
    K = np.asarray(K, dtype=float)
    c = 1.0 - K.sum(axis=-1) if c is None else np.broadcast_to(np.asarray(c, dtype=float),
                                                              K.shape[:-1])
    w = np.sqrt(omega2)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        A = np.zeros(K.shape + (K.shape[-1],))
        A += np.einsum("i,...j->...ij", w, K * w) / c[..., None, None]
        idx = np.arange(K.shape[-1])
        A[..., idx, idx] += omega2
        bad = ~np.isfinite(A).all(axis=(-1, -2))
        A[bad] = 0.0
        lam = -np.linalg.eigvals(A).astype(complex)
        for _ in range(newton_steps):
            d = lam[..., :, None] + omega2
            g = c[..., None] + np.sum(K[..., None, :] * omega2 / d, axis=-1)
            dg = -np.sum(K[..., None, :] * omega2 / d**2, axis=-1)
            step = g / dg
            # a polish only: the eigenvalues are already close, so a large step means the
            # secular function is degenerate there (e.g. K_i = 0 at a node) and is refused
            ok = np.isfinite(step) & (np.abs(step) < 1e-6 * np.abs(lam))
            lam = np.where(ok, lam - step, lam)
    near = ~bad & (np.abs(c) <= _NEAR_INFINITY * np.abs(K).sum(axis=-1)) & (c != 0)
    for row in zip(*np.nonzero(near)):
        lam[row] = _bordered_roots(omega2, K[row], float(c[row]), lam[row])
    lam[bad] = np.nan
    order = np.argsort(np.abs(lam), axis=-1)
    return np.take_along_axis(lam, order, axis=-1)


_NEAR_INFINITY = 1e-10
"""``|c|/Σ|K_i|`` below which :func:`approximate_roots` takes the smaller zeros from the
bordered pencil (a zero near ∞)."""


def _bordered_roots(omega2, K, c, lam):
    """The zeros of c + Σ K_i ω_i²/(λ + ω_i²) for a small c (see :func:`approximate_roots`).

    ``lam`` are the matrix's eigenvalues (λ values): its largest one is kept, the
    n − 1 others are the pencil's n − 1 smallest (its two largest are that zero and
    the infinite eigenvalue of the singular right-hand matrix).
    """
    import scipy.linalg

    n = omega2.size
    w = np.sqrt(omega2)
    A = np.zeros((n + 1, n + 1))
    A[:n, :n] = np.diag(omega2)
    A[:n, n] = w
    A[n, :n] = K * w
    A[n, n] = -c
    B = np.zeros((n + 1, n + 1))
    B[:n, :n] = np.eye(n)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        mu = scipy.linalg.eigvals(A, B)
    mu = mu[np.argsort(np.where(np.isfinite(mu), np.abs(mu), np.inf))][:n - 1]
    big = lam[np.argmax(np.abs(lam))]
    out = np.concatenate([-mu.astype(complex), [big]])
    return out if np.isfinite(out).all() else lam


# ---------------------------------------------------------------------------
# certification
# ---------------------------------------------------------------------------


def _symmetrise(approx: Sequence[complex]) -> list[complex]:
    """Make the approximations exactly conjugate-symmetric (real ones exactly real).

    A value whose imaginary part is below 1e-9 of the gap to its nearest
    neighbour is made real; the others are paired with their nearest
    conjugate partner (within 1e-6 relative) and averaged.  Only the starting
    points change: the certificate decides what is real.
    """
    z = np.asarray(approx, dtype=complex)
    n = z.size
    dist = np.abs(z[:, None] - z[None, :])
    np.fill_diagonal(dist, np.inf)
    gap = dist.min(axis=1) if n > 1 else np.abs(z) + 1.0
    conj = np.abs(z[None, :] - np.conj(z)[:, None])  # conj[i, j] = |z_j − conj(z_i)|
    np.fill_diagonal(conj, np.inf)
    out = z.copy()
    used = np.zeros(n, dtype=bool)
    for i in np.argsort(-np.abs(z.imag), kind="stable"):
        if used[i]:
            continue
        used[i] = True
        if abs(z[i].imag) <= 1e-9 * max(gap[i], 1e-300):
            out[i] = z[i].real
            continue
        row = np.where(used, np.inf, conj[i])
        j = int(np.argmin(row))
        if not np.isfinite(row[j]) or row[j] > 1e-6 * abs(z[i]):
            continue  # no partner: leave it, the test will decide
        m = complex((z[i].real + z[j].real) / 2, (abs(z[i].imag) + abs(z[j].imag)) / 2)
        out[i], out[j] = (m, m.conjugate()) if z[i].imag > 0 else (m.conjugate(), m)
        used[j] = True
    return [complex(v) for v in out]


def _inclusion_disks(pc, lc, zb):
    """Weierstrass–Gerschgorin disks (centre ball, radius) for the points ``zb``.

    For a polynomial p of degree n with leading coefficient lc and distinct
    points z_i, the Weierstrass corrections W_i = p(z_i)/(lc Π_{j≠i}(z_i − z_j))
    make p/lc the characteristic polynomial of diag(z_i) − W·1ᵀ (both are monic
    of degree n and agree at the n points z_i).  By Gerschgorin's theorem (rows)
    every root lies in a disk ``|λ − (z_i − W_i)|`` ≤ (n − 1)``|W_i|``, and a disk
    disjoint from all others contains exactly one root.  Only point
    evaluations are needed, each an exact point in ball arithmetic.
    """
    import flint

    n = len(zb)
    q = flint.acb_poly.from_roots(zb)
    dq = q.derivative()
    out = []
    for zi in zb:
        W = pc(zi) / (lc * dq(zi))
        c = zi - W
        r = (n - 1) * abs(W).upper() + max(c.real.rad(), c.imag.rad()) * 2
        out.append((c, flint.arb(r.upper() if isinstance(r, flint.arb) else r)))
    return out


def _newton_points(pc, dpc, zb):
    """One Newton step at each exact point (midpoints kept, at the working precision)."""
    import flint

    out = []
    for zi in zb:
        d = dpc(zi)
        if d.contains(0):
            out.append(zi)
            continue
        nz = zi - pc(zi) / d
        im = nz.imag.mid() if not zi.imag.is_zero() else 0
        out.append(flint.acb(nz.real.mid(), im))
    return out


_MAX_PREC = 4096
"""Largest working precision (bits) the certificates escalate to."""


def certify_roots(poly, approx: Sequence[complex], rel_radius: float = 1e-12,
                  prec: int = 128, max_prec: int = 4096, rebuild: Callable | None = None):
    """Certify that ``approx`` approximate all the roots of the real ``arb_poly`` ``poly``.

    Uses the Weierstrass–Gerschgorin inclusion (see ``_inclusion_disks``):
    pairwise disjoint disks, each containing exactly one root, hence all n
    roots of the degree-n polynomial.  A disk whose mirror image meets no other
    disk encloses a *real* root (its conjugate would be a second root in it).
    Centres are refined by Newton steps in ball arithmetic and the precision
    is doubled until the disks are disjoint and small enough.

    Parameters
    ----------
    poly : flint.arb_poly or None
        Real polynomial of degree len(approx) (ascending coefficients); may be
        None when ``rebuild`` is given.
    approx : sequence of complex
        Approximations (conjugate pairs for non-real roots).
    rel_radius : float
        Target upper bound of (radius)/``|root|``.
    prec, max_prec : int
        Starting and largest precision in bits.
    rebuild : callable, optional
        ``rebuild(prec) -> arb_poly`` recomputing the polynomial (from certified
        data) at each precision.

    Returns
    -------
    (list of flint.acb, int, flint.arb)
        One enclosure per root (a real root has an exactly zero imaginary
        part), the precision used, and the leading coefficient's enclosure.

    Raises
    ------
    CertificationError
        If the roots cannot all be certified below ``max_prec`` bits.
    """
    import flint

    z = _symmetrise(approx)
    n = len(z)
    if any(not (math.isfinite(a.real) and math.isfinite(a.imag)) for a in z):
        raise CertificationError("approximate roots contain NaN/inf (a zero at infinity?)")
    zb = None
    while prec <= max_prec:
        with flint.ctx.workprec(prec):
            if rebuild is not None:
                poly = rebuild(prec)
            lc = poly.coeffs()[-1] if poly.degree() >= 0 else flint.arb(0)
            if poly.degree() != n or lc.contains(0):
                prec *= 2
                continue
            pc = flint.acb_poly(poly)
            dpc = pc.derivative()
            if zb is None:
                zb = [flint.acb(a.real, a.imag) for a in z]
            for _attempt in range(3):
                # float64 centres are good to ~1e-13 relative: polish before each test
                zb = _newton_points(pc, dpc, zb)
                disks = _inclusion_disks(pc, flint.acb(lc), zb)
                result = _accept(disks, rel_radius)
                if result is not None:
                    return result, prec, lc
        prec *= 2
    raise CertificationError(
        f"could not certify all {n} roots to relative radius {float(rel_radius):g} "
        f"below {max_prec} bits (clustered or multiple roots?)")


def _accept(disks, rel_radius):
    """Enclosures if the disks are small, pairwise disjoint and classifiable; else None.

    The O(n²) separation tests run in float64 on rigorous bounds: each centre
    is rounded to the nearest double (error ≤ 2⁻⁵³|c|, plus its ball radius),
    and a computed distance is trusted only beyond a relative margin of 2⁻⁵⁰,
    which dominates the rounding of the subtraction and the modulus.
    """
    import flint

    cm = np.array([complex(c.mid()) for c, _ in disks])
    slack = np.array([float(r) for _, r in disks]) + np.array(
        [float(max(c.real.rad(), c.imag.rad())) * 1.5 for c, _ in disks])
    slack = (slack + np.abs(cm) * 2.0**-52) * (1 + 2.0**-50)
    margin = 1 - 2.0**-50
    dist = np.abs(cm[:, None] - cm[None, :]) * margin
    need = slack[:, None] + slack[None, :]
    np.fill_diagonal(dist, np.inf)
    if not (dist > need).all():
        return None
    mirror = np.abs(np.conj(cm)[:, None] - cm[None, :]) * margin
    np.fill_diagonal(mirror, np.inf)
    real = (mirror > need).all(axis=1)
    boxes = []
    for i, (c, r) in enumerate(disks):
        if real[i]:  # the mirror disk meets no other disk: the root is real
            boxes.append(flint.acb(flint.arb(c.real.mid(), (r + abs(c.imag).upper()).upper())))
        elif abs(c.imag).lower() > r:  # the root is non-real
            boxes.append(flint.acb(flint.arb(c.real.mid(), r), flint.arb(c.imag.mid(), r)))
        else:
            return None
        if not (boxes[-1].rad() <= rel_radius * abs(boxes[-1]).lower()):
            return None
    return boxes


def _classify(box) -> str:
    if box.imag.is_exact() and box.imag.is_zero():
        if box.real < 0:
            return _KINDS[0]
        if box.real > 0:
            return _KINDS[1]
        raise CertificationError("a real zero box contains λ = 0")
    if box.imag > 0 or box.imag < 0:
        return _KINDS[2]
    raise CertificationError("could not decide whether a zero is real")


def _zero_set(n, x, poly, approx, rel_radius, prec, rebuild) -> ZeroSet:
    rel_radius = _check_rel_radius(rel_radius)
    prec = _validate.prec(prec, minimum=53)
    if prec > _MAX_PREC:
        raise ValueError(f"prec must be <= {_MAX_PREC} bits, got {prec}")
    boxes, used, lead = certify_roots(poly, approx, rel_radius=rel_radius, prec=prec,
                                      rebuild=rebuild, max_prec=_MAX_PREC)
    zs = sorted((Zero(b, _classify(b), used) for b in boxes), key=lambda z: (abs(z.mid), z.mid.imag))
    return ZeroSet(n=n, x=float(x), zeros=tuple(zs), leading=lead, prec=used)


def zeros(beam: Beam, n: int | None, x: float, rel_radius: float = 1e-12,
          prec: int = 128) -> ZeroSet:
    """All zeros of the n-mode transfer function (3.7) at sensor position x, certified.

    Parameters
    ----------
    beam : Beam or PlantFamily
        The beam, or any plant family (:mod:`flexsym.family`: a structure's modal model
        with the sensor at x; then ``n`` is None or the family's own).
    n : int
        Number of flexible modes.
    x : float
        Sensor position in [0, L] (units of ``beam.length``).
    rel_radius : float or flint.arb
        Upper bound of each enclosure's radius relative to ``|λ|``, in (0, 1) (an
        arb ball for targets below the float64 range, e.g. 10^-400).
    prec : int
        Starting precision in bits (raised automatically).

    Returns
    -------
    ZeroSet

    Raises
    ------
    CertificationError
        If 1 − ΣK_i cannot be separated from 0 (a zero at infinity) or the
        roots cannot be isolated.

    Examples
    --------
    >>> from flexsym.thesis import beam_3ft
    >>> zs = zeros(beam_3ft(), 5, 0.0)
    >>> [z.kind for z in zs.zeros] == ["imaginary-axis"] * 5    # Lemma 3.1
    True
    """
    fam = _family(beam, n)
    if fam is not None:
        return fam.zeros(x, rel_radius=rel_radius, prec=prec)
    beam = _check_beam(beam)
    n = _validate.mode_number(n, "n")
    x = _validate.position(x, beam.length)
    m = BeamModel(beam, n)
    approx = approximate_roots(m.omega**2, m.gains(x)[None, :])[0]
    return _certify_one(beam, n, x, approx, rel_radius, prec)


def _certify_one(beam, n, x, approx, rel_radius, prec):
    def rebuild(p):
        return numerator_poly(beam, n, x, p)

    return _zero_set(n, x, None, approx, rel_radius, prec, rebuild)


def secular_zeros(omega2: Sequence[float], K: Sequence[float], rel_radius: float = 1e-12,
                  prec: int = 128) -> ZeroSet:
    """Certified zeros of Π(λ + ω_i²) − λ Σ K_i Π_{j≠i}(λ + ω_j²) for any data.

    The numerator (3.14) of [Thesis]_ for a user's own plant of class (3.3):
    ``omega2`` (ω_i² > 0) and gains ``K`` are taken as exact binary numbers.
    """
    omega2 = np.asarray(omega2, dtype=float)
    K = np.asarray(K, dtype=float)
    if omega2.ndim != 1 or omega2.shape != K.shape or omega2.size == 0:
        raise ValueError("omega2 and K must be 1-d arrays of the same positive length")
    if not (np.isfinite(omega2).all() and np.isfinite(K).all()):
        raise ValueError("omega2 and K must be finite")
    if (omega2 <= 0).any():
        raise ValueError("omega2 must be positive")
    if len(set(omega2.tolist())) != omega2.size:
        raise ValueError("omega2 must be distinct")
    approx = approximate_roots(omega2, K[None, :])[0]
    return _zero_set(omega2.size, math.nan, None, approx, rel_radius, prec,
                     lambda p: secular_poly(omega2, K, p))


def certified_zero_set(approx: Sequence[complex], rebuild: Callable, n: int | None = None,
                       x: float = math.nan, rel_radius: float = 1e-12,
                       prec: int = 128) -> ZeroSet:
    """Certified, classified zeros in λ = s² of any real polynomial given by its builder.

    The engine of :func:`zeros` for a polynomial that is not a_n(λ): ``rebuild(prec)``
    returns the real ``arb_poly`` (ascending coefficients, exact degree
    ``len(approx)``) from certified data at ``prec`` bits, ``approx`` are float64
    approximations of all its roots, and :func:`certify_roots` encloses each root in a
    disk that holds exactly one; the kinds (jω-axis, real NMP pair, complex quadruple)
    are proved as for :func:`zeros`.  :mod:`flexsym.modal` uses it for the numerator
    of a modal sum.

    Parameters
    ----------
    approx : sequence of complex
        Approximations of all the roots (conjugate pairs for non-real ones).
    rebuild : callable
        ``rebuild(prec) -> flint.arb_poly``, the polynomial at ``prec`` bits.
    n : int, optional
        The number of modes recorded in the result (default: the number of roots).
    x : float
        The sensor position recorded in the result (NaN when there is none).
    rel_radius : float or flint.arb
        Upper bound of each enclosure's radius relative to ``|λ|``, in (0, 1).
    prec : int
        Starting precision in bits (raised automatically up to 4096).

    Returns
    -------
    ZeroSet

    Raises
    ------
    CertificationError
        If the leading coefficient cannot be separated from 0 or the roots cannot
        be isolated.

    Examples
    --------
    (λ + 1)(λ − 4) = λ² − 3λ − 4: a zero pair on the jω-axis (s = ±j) and a real pair
    s = ±2, one of them in the right half plane:

    >>> import flint
    >>> zs = certified_zero_set([-1.0, 4.0], lambda p: flint.arb_poly([-4, -3, 1]))
    >>> [z.kind for z in zs.zeros], zs.n_nmp
    (['imaginary-axis', 'real (NMP pair)'], 1)
    >>> [complex(r.mid()) for r in zs.zeros[1].s]
    [(2+0j), (-2+0j)]
    """
    approx = [complex(a) for a in approx]
    n = len(approx) if n is None else _validate.integer(n, "n", minimum=0)
    if not callable(rebuild):
        raise ValueError(f"rebuild must be callable (prec -> arb_poly), got {rebuild!r}")
    return _zero_set(n, x, None, approx, rel_radius, prec, rebuild)


def poles(beam: Beam, n: int | None, rel_radius: float = 1e-12, prec: int = 128) -> ZeroSet:
    """The invariant poles: zeros of d_n(λ) (plus the double pole s = 0, not listed).

    All lie on the imaginary axis (M is positive definite); returned as a
    :class:`ZeroSet` for uniformity, with ``x`` = NaN.  For a
    :class:`flexsym.family.PlantFamily` (``n`` None): its certified poles.
    """
    fam = _family(beam, n)
    if fam is not None:
        return fam.poles(rel_radius=rel_radius, prec=prec)
    n = _validate.mode_number(n, "n")
    m = BeamModel(beam, n)
    approx = approximate_roots(m.omega**2, (m.Phi**2)[None, :])[0]

    def rebuild(p):
        return denominator_poly(beam, n, p)

    return _zero_set(n, math.nan, None, approx, rel_radius, prec, rebuild)


class _SweepZeroSet(ZeroSet):
    """A :class:`ZeroSet` certified by the vectorised certificate (:mod:`flexsym._vcert`).

    Holds the disks as arrays; the ``Zero`` objects (python-flint boxes) and the ball of
    the leading coefficient are built on first access, so a sweep over thousands of
    positions does not pay for 10⁵ flint objects it may never look at.  Each box contains
    its Rouché disk: a real zero gets an exactly real box (midpoint ± ρ), a complex one
    the square box of half-width ρ.  ``prec`` is 64: the certificate's arithmetic is
    float64 and 64-bit extended (with ball arithmetic for the rare hard zero).
    """

    def __init__(self, n: int, x: float, centre: np.ndarray, radius: np.ndarray,
                 real: np.ndarray, lead, elead: float) -> None:
        object.__setattr__(self, "n", n)
        object.__setattr__(self, "x", float(x))
        object.__setattr__(self, "prec", 64)
        object.__setattr__(self, "_centre", centre)
        object.__setattr__(self, "_radius", radius)
        object.__setattr__(self, "_real", real)
        object.__setattr__(self, "_lead", (lead, elead))
        object.__setattr__(self, "_cache", {})

    def _boxes(self):
        import flint

        out = []
        for c, r, re in zip(self._centre.tolist(), self._radius.tolist(), self._real.tolist()):
            if re:
                b = flint.acb(flint.arb(c.real, r))
                kind = _KINDS[0] if c.real < 0 else _KINDS[1]
            else:
                b = flint.acb(flint.arb(c.real, r), flint.arb(c.imag, r))
                kind = _KINDS[2]
            out.append(Zero(b, kind, 64))
        return tuple(out)

    @property
    def zeros(self) -> tuple:  # type: ignore[override]
        if "zeros" not in self._cache:
            self._cache["zeros"] = self._boxes()
        return self._cache["zeros"]

    @property
    def leading(self):  # type: ignore[override]
        if "leading" not in self._cache:
            import flint

            from ._vcert import _arb_exact_ld

            v, e = self._lead
            with flint.ctx.workprec(128):
                self._cache["leading"] = _arb_exact_ld(v) + flint.arb(0, e)
        return self._cache["leading"]

    @property
    def lam(self) -> np.ndarray:
        return self._centre.copy()

    @property
    def n_nmp(self) -> int:
        return int(np.count_nonzero(~(self._real & (self._centre.real < 0))))

    def kinds(self) -> dict[str, int]:
        neg = int(np.count_nonzero(self._real & (self._centre.real < 0)))
        pos = int(np.count_nonzero(self._real)) - neg
        return {_KINDS[0]: neg, _KINDS[1]: pos, _KINDS[2]: int(self._real.size) - neg - pos}

    def __reduce__(self):  # the arrays pickle; flint boxes do not
        return (type(self), (self.n, self.x, self._centre, self._radius, self._real,
                             self._lead[0], self._lead[1]))


def zeros_sweep(beam: Beam, n: int | None, xs: Sequence[float], rel_radius: float = 1e-12,
                prec: int = 128, progress: Callable[[int, int, float], None] | None = None
                ) -> list[ZeroSet]:
    """Certified zeros of (3.7) at many sensor positions, eq. (3.8) of [Thesis]_.

    The float64 stage (:func:`approximate_roots`) runs once, batched over all positions;
    the certificate is then vectorised over positions and zeros (:mod:`flexsym._vcert`):
    Rouché's theorem for each zero with rigorous float64/extended-precision error bounds,
    gains K_k(x) enclosed without library elementary functions.  A position that test
    cannot decide (a zero at a pole, 1 − ΣK too small, near-multiple zeros, or a
    ``rel_radius`` below 1e-14) is certified by the ball-arithmetic certificate of
    :func:`zeros` — same enclosures, same kinds, same exceptions — so nothing returned is
    less certain than :func:`zeros`.

    Returns one :class:`ZeroSet` per position (a lazily materialising subclass for the
    positions certified by the vectorised test).  ``progress(k, total, x)`` is called as
    positions are finished.  ``beam`` may be a :class:`flexsym.family.PlantFamily`
    (``n`` None): then each position is certified by the family's own :meth:`zeros`.
    """
    from . import _vcert

    fam = _family(beam, n)
    if fam is not None:
        return fam.zeros_sweep(xs, rel_radius=rel_radius, prec=prec, progress=progress)
    beam = _check_beam(beam)
    n = _validate.mode_number(n, "n")
    xs = np.atleast_1d(_validate.positions(xs, beam.length)).astype(float)
    rel_radius = _check_rel_radius(rel_radius)
    prec = _validate.prec(prec, minimum=53)
    m = BeamModel(beam, n)
    approx = approximate_roots(m.omega**2, m.gains(xs))
    out: list = [None] * len(xs)
    fast = isinstance(rel_radius, float) and rel_radius >= 1e-14 and len(xs) > 0
    if fast:
        with np.errstate(all="ignore"):
            cert = _vcert.certify(_vcert.modal_data(beam, n), xs, approx, float(rel_radius))
        for k in np.nonzero(cert.ok)[0]:
            out[k] = _SweepZeroSet(n, xs[k], cert.centre[k], cert.radius[k], cert.real[k],
                                   cert.lead[k], float(cert.elead[k]))
    done = sum(z is not None for z in out)
    if progress is not None:
        progress(done, len(xs), float(xs[0]) if len(xs) else math.nan)
    for k, x in enumerate(xs):
        if out[k] is None:
            out[k] = _certify_one(beam, n, float(x), approx[k], rel_radius, prec)
            done += 1
            if progress is not None:
                progress(done, len(xs), float(x))
    if progress is not None:
        progress(len(xs), len(xs), float(xs[-1]) if len(xs) else math.nan)
    return out
