"""Tests of flexsym.model: (2.19)–(2.26), (3.5), (3.7)."""
from __future__ import annotations

import math

import control
import mpmath
import numpy as np
import pytest
import sympy as sp
from hypothesis import given
from hypothesis import strategies as st

from flexsym.model import Beam, BeamModel, derive_model_matrices
from flexsym.modes import Phi, kL, mode_shape
from flexsym.thesis import beam_3ft
from flexsym.thesis.printed import P4_EXAMPLE_3_3
from flexsym.thesis.printed import model_matrices as printed_model_matrices

BEAM = beam_3ft()


@pytest.mark.parametrize("n", [1, 2, 3, 5])
def test_model_matrices_derived_equal_printed(n):
    d = derive_model_matrices(n)
    Mp, Kp, Fp = printed_model_matrices(n)
    assert sp.simplify(d["M"] - Mp) == sp.zeros(n + 1, n + 1)
    assert sp.simplify(d["K"] - Kp) == sp.zeros(n + 1, n + 1)
    assert sp.simplify(d["F"] - Fp) == sp.zeros(n + 1, 1)


def test_model_matrix_comparison_can_fail():
    d = derive_model_matrices(2)
    Mp, _, _ = printed_model_matrices(2)
    wrong = Mp.copy()
    wrong[1, 2] = wrong[2, 1] = sp.Symbol("Phi1") * sp.Symbol("Phi2")
    assert sp.simplify(d["M"] - wrong) != sp.zeros(3, 3)


def test_omega_formula_2_19():
    b = Beam(length=2.0, EI=5.0, rho=0.5)
    for i in (1, 4):
        assert math.isclose(b.omega(i), float(kL(i, 20)) ** 2 / 4.0 * math.sqrt(10.0), rel_tol=1e-15)
    assert np.allclose(b.omegas(4), [b.omega(i) for i in range(1, 5)], rtol=1e-15, atol=0)


def test_frequency_scaling():
    low = BEAM.frequency_scaled(0.7)
    assert np.allclose(low.omegas(5), 0.7 * BEAM.omegas(5), rtol=1e-14, atol=0)
    assert low.rho == BEAM.rho and low.length == BEAM.length


def test_calibration_reproduces_P4():
    """Example 3.3: P_4 = 0.0121 (s² + 6.67)/(s²(s² + 17.24)); gain & zero fitted, pole predicted."""
    P = BeamModel(BEAM, 1).transfer_function(0.0)
    num, den = P.num[0][0], P.den[0][0]
    assert den[0] == 1.0
    assert math.isclose(num[0], P4_EXAMPLE_3_3.gain, rel_tol=1e-12)
    assert math.isclose(num[2] / num[0], P4_EXAMPLE_3_3.zero_sq, rel_tol=1e-12)
    assert abs(den[2] - P4_EXAMPLE_3_3.pole_sq) <= 0.005  # the prediction, ½ unit of 17.24


def test_collocated_zeros_are_clamped_frequencies():
    """At x_j = 0, a_n(λ) = Π(λ + ω_i²) (all φ_i(0) = 0): zeros at ±jω_i (Lemma 3.1)."""
    m = BeamModel(BEAM, 5)
    num, _den = m.polynomials(0.0, digits=None)
    roots = np.sort(-np.roots(num).real)
    assert np.allclose(roots, m.omega**2, rtol=1e-9)


@given(st.floats(0.0, 3.0), st.floats(0.1, 50.0), st.floats(-3.0, 3.0))
def test_transfer_function_equals_matrix_formula(x, w, sigma_):
    """P(s) = C(s²M + K)⁻¹F/(ρL) (3.7) at random s, against the tf and the state space."""
    m = BeamModel(BEAM, 4)
    s = complex(sigma_, w)
    direct = (m.output_matrix(x) @ np.linalg.solve(s * s * m.M + m.K, m.F))[0, 0] / BEAM.mass
    P = m.transfer_function(x)
    G = m.state_space([x])
    scale = max(1.0, abs(direct))
    # warn_infinite=False: python-control would otherwise evaluate under np.errstate(all="warn")
    # and report harmless underflow in its polyval; an infinite value fails the comparison anyway
    assert abs(P(s, warn_infinite=False) - direct) <= 1e-9 * scale
    g = G(s)
    g = g[0, 0] if np.ndim(g) else g
    assert abs(g - direct) <= 1e-9 * scale


def test_denominator_is_schur_complement():
    """det(λM + K) = λ d_n(λ), d_n = Π(λ + ω_i²) − λΣΦ_i²Π_{j≠i}."""
    m = BeamModel(BEAM, 5)
    _num, den = m.polynomials(1.0, digits=None)
    for lam in (-3.0, 2.5, 40.0):
        assert math.isclose(np.linalg.det(lam * m.M + m.K), np.polyval(den, lam), rel_tol=1e-10)


def test_high_precision_polynomials_agree_with_float():
    m = BeamModel(BEAM, 5)
    nf, df = m.polynomials(1.7, digits=None)
    nm, dm = m.polynomials(1.7, digits=40)
    assert np.allclose(nf, [float(c) for c in nm], rtol=1e-10, atol=0)
    assert np.allclose(df, [float(c) for c in dm], rtol=1e-10, atol=0)
    with mpmath.workdps(40):
        # leading coefficient of a_n is (1 − ΣK_i)/(ρL), constant term Πω_i²/(ρL)
        K = [Phi(i, 40) * mpmath.mpf(float(mode_shape(i, 1.7, 3.0))) for i in range(1, 6)]
        assert abs(nm[0] * BEAM.mass - (1 - sum(K))) < 1e-13


def test_state_space_is_12th_order_with_imaginary_poles():
    G = BeamModel(BEAM, 5).state_space([0.0], rates=[3.0])
    assert G.nstates == 12 and G.noutputs == 2
    poles = control.poles(G)
    assert np.abs(poles.real).max() < 1e-9 * np.abs(poles).max()


def test_sensor_matrix_layout():
    m = BeamModel(BEAM, 3)
    C = m.sensor_matrix([0.5, 2.0], [1.0, 0.0], [0.0, 2.0])
    assert C.shape == (4, 6)
    assert C[0, 0] == pytest.approx(mode_shape(1, 0.5, 3.0)) and C[0, 1] == 0
    assert C[3, 5] == pytest.approx(2.0 * mode_shape(3, 2.0, 3.0)) and C[3, 4] == 0


@pytest.mark.parametrize("kwargs, name", [
    (dict(length=0.0, EI=1.0, rho=1.0), "length"),
    (dict(length=1.0, EI=-1.0, rho=1.0), "EI"),
    (dict(length=1.0, EI=1.0, rho=math.nan), "rho"),
    (dict(length=1.0, EI=math.inf, rho=1.0), "EI"),
])
def test_bad_beam(kwargs, name):
    with pytest.raises(ValueError, match=name):
        Beam(**kwargs)


def test_bad_model_input():
    with pytest.raises(ValueError, match="n_modes"):
        BeamModel(BEAM, 0)
    with pytest.raises(ValueError, match="x"):
        BeamModel(BEAM, 2).transfer_function(3.5)
    with pytest.raises(ValueError, match="factor"):
        BEAM.frequency_scaled(0.0)
    with pytest.raises(ValueError, match="beam"):
        BeamModel("beam", 2)


@given(st.floats(allow_nan=False, allow_infinity=False, width=64), st.integers(53, 300))
def test_arb_from_mp_is_exact_with_its_sign(v, prec):
    """mpmath number -> arb exactly, negative ones included (mpmath's ``man_exp`` drops the
    sign), and back through the midpoint without change."""
    import flint

    from flexsym.model import _arb_from_mp, _arb_to_mpf

    with mpmath.workprec(prec), flint.ctx.workprec(prec):
        x = mpmath.mpf(v) / 3            # a prec-bit mantissa
        a = _arb_from_mp(x)
        assert a.is_exact()
        assert _arb_to_mpf(a) == x
        assert _arb_from_mp(-x) == -a
        assert _arb_from_mp(v) == flint.arb(v)
