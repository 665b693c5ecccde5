"""Tests of the certified zero engine (flexsym.zeros)."""
from __future__ import annotations

import flint
import mpmath
import numpy as np
import pytest
from hypothesis import assume, example, given
from hypothesis import strategies as st

from flexsym.errors import CertificationError
from flexsym.model import BeamModel, numerator_poly, sensor_gains
from flexsym.thesis import beam_3ft
from flexsym.zeros import approximate_roots, gain_sum, poles, secular_zeros, zeros, zeros_sweep

BEAM = beam_3ft()


def _mp_roots(beam, n, x, digits=60):
    """Independent oracle: mpmath polyroots on the 60-digit coefficients of (3.8)."""
    num, _den = BeamModel(beam, n).polynomials(x, digits=digits)
    with mpmath.workdps(digits):
        return mpmath.polyroots(num, maxsteps=400, extraprec=4 * digits)


@pytest.mark.parametrize("n, x", [(1, 0.0), (3, 1.2), (5, 0.3), (5, 0.55), (5, 3.0), (8, 2.2),
                                  (12, 0.9), (12, 3.0)])
def test_boxes_contain_mpmath_roots(n, x):
    zs = zeros(BEAM, n, x)
    assert len(zs.zeros) == n
    roots = _mp_roots(BEAM, n, x)
    for r in roots:
        hits = [z for z in zs.zeros if abs(z.mid - complex(r)) <= 1e-9 * abs(complex(r))]
        assert len(hits) == 1, (r, zs.lam)
    for z in zs.zeros:
        assert z.rel_radius <= 1e-12


def test_example_3_1_pattern():
    """The numbers behind Example 3.1 (n = 5): counts by kind at the four positions."""
    kinds = {x: zeros(BEAM, 5, x).kinds() for x in (0.0, 0.3, 0.55, 3.0)}
    assert kinds[0.0]["imaginary-axis"] == 5
    assert kinds[0.3]["imaginary-axis"] == 5
    assert kinds[0.55]["real (NMP pair)"] == 1
    assert kinds[3.0]["imaginary-axis"] == 0


@given(st.lists(st.floats(0.1, 100.0), min_size=1, max_size=8, unique=True),
       st.lists(st.floats(0.001, 1.0), min_size=8, max_size=8))
@example([1.0, 4.0], [0.3, 0.3])
def test_interlacing_when_gains_positive_and_sum_below_one(w2, raw):
    """K_i > 0 and ΣK_i < 1 ⇒ all zeros on the jω-axis, interlaced with the ω_i.

    Proof (also in notebooks/ch3_zero_loci.py): a_n/Π(λ+ω_i²) = c + ΣK_iω_i²/(λ+ω_i²),
    c = 1 − ΣK_i > 0, is strictly decreasing on each interval between consecutive
    −ω_i² and runs from +∞ to −∞ there, and from c > 0 to −∞ on (−∞, −ω_n²).
    """
    w2 = sorted(w2)
    assume(min(np.diff(w2), default=1.0) > 1e-3)
    K = np.array(raw[: len(w2)])
    K = 0.999 * K / max(1.0, K.sum() * 1.0001)
    zs = secular_zeros(w2, K)
    assert all(z.kind == "imaginary-axis" for z in zs.zeros)
    lam = sorted(-zs.lam.real)  # = z_i²
    for i, w in enumerate(w2):
        assert lam[i] > w
        if i + 1 < len(w2):
            assert lam[i] < w2[i + 1]


@given(st.integers(1, 20), st.floats(0.0, 3.0))
def test_symmetry_and_count(n, x):
    zs = zeros(BEAM, n, x)
    assert len(zs.zeros) == n
    s = zs.s
    assert len(s) == 2 * n
    # ±s symmetry is built in; conjugate symmetry: every complex λ has its conjugate
    for z in zs.zeros:
        if z.kind.startswith("complex"):
            assert any(abs(w.mid - z.mid.conjugate()) <= 1e-9 * abs(z.mid) for w in zs.zeros)
    assert zs.n_nmp == sum(1 for v in s if v.real > 0 and abs(v.real) > 1e-9 * abs(v))


@given(st.integers(1, 8), st.floats(0.0, 3.0), st.floats(-50.0, 50.0), st.floats(-50.0, 50.0))
def test_arb_polynomial_equals_mpmath_and_float(n, x, re, im):
    """a_n(λ): arb ball ∋ mpmath value; float64 path agrees to its rounding level."""
    p = numerator_poly(BEAM, n, x, 128)
    lam = complex(re, im)
    ball = flint.acb_poly(p)(flint.acb(lam))
    num, _ = BeamModel(BEAM, n).polynomials(x, digits=40)
    with mpmath.workdps(40):
        ref = mpmath.polyval([c * BEAM.mass for c in num], mpmath.mpc(lam))
    scale = max(1.0, float(abs(ref)))
    assert abs(complex(ball.mid()) - complex(ref)) <= 1e-25 * scale + float(ball.rad()) * 2
    numf, _ = BeamModel(BEAM, n).polynomials(x, digits=None)
    assert abs(np.polyval(np.array(numf) * BEAM.mass, lam) - complex(ref)) <= 1e-8 * scale * (
        1 + abs(lam)) ** n


def test_leading_and_constant_coefficients():
    p = numerator_poly(BEAM, 6, 1.3, 128)
    K = sensor_gains(BEAM, 6, 1.3, 128)
    lead = p.coeffs()[-1]
    assert (lead - (1 - sum(K))).contains(0) and lead.rad() < 1e-30
    w2 = np.prod([BEAM.omega(i) ** 2 for i in range(1, 7)])
    assert abs(float(p.coeffs()[0]) / w2 - 1) < 1e-12


def test_poles_are_invariant_and_on_axis():
    ps = poles(BEAM, 5)
    assert all(z.kind == "imaginary-axis" for z in ps.zeros)
    G = BeamModel(BEAM, 5).state_space([0.0])
    ev = np.sort(np.abs(np.linalg.eigvals(G.A)))[2:][::2]
    assert np.allclose(np.sort(np.sqrt(-ps.lam.real)), ev, rtol=1e-9)


def test_sweep_matches_pointwise():
    xs = [0.0, 0.7, 2.9]
    sw = zeros_sweep(BEAM, 7, xs)
    for x, zs in zip(xs, sw):
        assert np.allclose(zs.lam, zeros(BEAM, 7, x).lam, rtol=1e-13)


def test_n50_and_n100_certified():
    for n in (50, 100):
        zs = zeros(BEAM, n, 2.0)
        assert len(zs.zeros) == n and zs.max_rel_radius <= 1e-12


def test_float64_coefficients_overflow_at_n50_but_engine_does_not():
    """The coefficients of a_50 overflow float64 (numpy.roots is unusable); the engine is not.

    The float64 coefficients are refused (OverflowError, never inf or NaN); the float64
    stage of the engine works without coefficients."""
    with pytest.raises(OverflowError, match="float64 range"):
        BeamModel(BEAM, 50).polynomials(1.0, digits=None)
    with pytest.raises(OverflowError):
        BeamModel(BEAM, 50).transfer_function(1.0)
    num, _ = BeamModel(BEAM, 50).polynomials(1.0, digits=20)
    assert max(abs(c) for c in num) > 1e308  # really beyond float64 (the constant Π ω_i²/ρL)
    m = BeamModel(BEAM, 50)
    approx = approximate_roots(m.omega**2, m.gains(1.0)[None])
    assert np.isfinite(approx).all()
    zs = zeros(BEAM, 50, 1.0)
    assert np.allclose(np.sort_complex(zs.lam), np.sort_complex(approx[0]), rtol=1e-9)


def test_uncertifiable_request_raises():
    with pytest.raises(CertificationError):
        secular_zeros([1.0, 4.0], [0.5, 0.5])  # ΣK = 1 exactly: a zero at infinity


def test_gain_sum_float_and_ball_agree():
    for x in (0.0, 0.4, 3.0):
        ball = gain_sum(BEAM, 10, x, exact=True)
        assert abs(float(ball.mid()) - gain_sum(BEAM, 10, x)) < 1e-13


@pytest.mark.parametrize("args, name", [
    ((BEAM, 0, 0.5), "n"), ((BEAM, 5, -1.0), "x"), ((BEAM, 5, 3.5), "x"), ((BEAM, 5, float("nan")), "x"),
])
def test_bad_input(args, name):
    with pytest.raises(ValueError, match=name):
        zeros(*args)


@pytest.mark.parametrize("n, x", [(15, 0.170828525696758), (27, 0.0949290213928632)])
def test_approximate_roots_near_a_zero_at_infinity(n, x):
    """Within 1e-12 of Σ K_i = 1 (here c = 1 − Σ K_i ~ 1e-13, the onset of a non-minimum-phase
    zero through ∞) the n − 1 smaller float64 zeros are still within a backward-stable
    eigensolver's error, 100 ε ω_n², of mpmath's 60-digit roots: they come from the
    bordered pencil, which the rank-one matrix's eigenvalues (off by ~1e-6 relative
    there) are not, and the certificate succeeds at 128 bits.  The largest zero, ≈ −Σ K_i ω_i²/c, inherits the relative error ε/|c| of c
    rounded to float64 (~1e-3 here, for the certificate's Newton steps to remove)."""
    m = BeamModel(BEAM, n)
    K = m.gains(x)
    c = 1.0 - K.sum()
    assert 0 < abs(c) < 1e-11
    roots = sorted((complex(r) for r in _mp_roots(BEAM, n, x)), key=abs)
    got = approximate_roots(m.omega**2, K[None, :])[0]
    eps = np.finfo(float).eps
    bound = 100 * eps * m.omega[-1] ** 2
    err = max(abs(g - r) for g, r in zip(got[:-1], roots[:-1]))
    w = np.sqrt(m.omega**2)
    A = np.diag(m.omega**2) + np.outer(w, K * w) / c          # the plain matrix, for contrast
    plain = sorted(-np.linalg.eigvals(A).astype(complex), key=abs)
    err_plain = max(abs(g - r) for g, r in zip(plain[:-1], roots[:-1]))
    assert err < bound < err_plain
    assert abs(got[-1] - roots[-1]) / abs(roots[-1]) < 10 * eps / abs(c)
    assert zeros(BEAM, n, x).prec == 128


def test_approximate_roots_rows_away_from_infinity_unchanged():
    """Rows with |1 − Σ K_i| above the threshold are the plain matrix's eigenvalues, bit for bit,
    whatever other rows of the batch are near ∞."""
    m = BeamModel(BEAM, 15)
    xs = np.array([0.05, 0.170828525696758, 1.3, 2.9])
    K = m.gains(xs)
    got = approximate_roots(m.omega**2, K)
    for k in (0, 2, 3):
        alone = approximate_roots(m.omega**2, K[k:k + 1])[0]
        w = np.sqrt(m.omega**2)
        A = np.diag(m.omega**2) + np.outer(w, K[k] * w) / (1.0 - K[k].sum())
        plain = -np.linalg.eigvals(A).astype(complex)
        assert np.array_equal(got[k], alone)
        assert np.array_equal(np.sort_complex(got[k]), np.sort_complex(plain))
