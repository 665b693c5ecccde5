"""Tests of flexsym.hinf: the ε-shifted problem, slycot's H∞ γ against Kwakernaak's λ, figures."""
from __future__ import annotations

import functools

import numpy as np
import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st

from flexsym.errors import HinfError
from flexsym.plots import equalizer_plot
from flexsym.hinf import (
    HAVE_SLYCOT,
    cost_profile,
    equalizer_shift_track,
    mixsyn_design,
    shift_axis,
    shifted_problem,
)
from flexsym.minimax import Weights, check_assumptions, flexible_weights, minimax_design
from flexsym.model import BeamModel
from flexsym.thesis import beam_3ft

needs_slycot = pytest.mark.skipif(not HAVE_SLYCOT, reason="slycot (python-control's H∞ solver SB10AD) "
                                                          "is not installed")


@functools.lru_cache(maxsize=None)
def _ex33():
    tf = BeamModel(beam_3ft(), 1).transfer_function(0.0)
    num, den = np.array(tf.num[0][0], float), np.array(tf.den[0][0], float)
    w = flexible_weights(num, den, 0.5, 0.1)
    return num, den, w, minimax_design(num, den, w, starts=40, seed=0)


def test_shift_axis_moves_only_axis_roots():
    p = np.polymul([1.0, 3.0], [1.0, 0.0, 4.0, 0.0, 0.0])       # (s+3) s² (s²+4)
    q = shift_axis(p, 0.05)
    expected = np.poly([-3.0, -0.05, -0.05, -0.05 + 2j, -0.05 - 2j]).real   # (s+3)(s+.05)²((s+.05)²+4)
    # the axis factor is rebuilt from computed roots; the double root at 0 carries ~√ε_mach ≈ 1.5e-8
    assert np.allclose(q, expected, rtol=0, atol=1e-7)
    assert np.allclose(shift_axis(p, 0.0), p)
    with pytest.raises(ValueError):
        shift_axis(p, -1.0)


def test_shifted_problem_satisfies_assumptions_without_axis_factors():
    num, den, w, _ = _ex33()
    Pn, Pd, we = shifted_problem(num, den, w, 1e-2)
    assert set(check_assumptions(Pn, Pd, we)) == {"a", "b", "c", "d"}
    assert np.all(np.roots(Pd).real < 0) and np.all(np.roots(Pn).real < 0)
    # V_ε S and W_ε T keep the form of the unshifted problem: β₁ = τ₁²Φ_ε, β₂ = Ψ_ε
    assert np.allclose(we.beta1, 0.5**2 * Pd) and np.allclose(we.beta2, Pn)


def test_cost_profile_of_the_equalizer_is_flat():
    """Independent of the solver's grid: |VS|² + |WT|² = λ² on a grid it never saw."""
    import control

    num, den, w, r = _ex33()
    omega = np.geomspace(3.7e-4, 2.9e3, 1511)
    zs, zt = cost_profile(num, den, w, control.tf(r.rho, r.sigma), omega)
    assert np.max(np.abs((zs + zt) / r.lam**2 - 1)) < 1e-9
    assert np.all(zs > 0) and np.all(zt > 0)


def test_equalizer_track_is_certified_and_continuous():
    num, den, w, r0 = _ex33()
    tr = equalizer_shift_track(num, den, w, r0, [1e-3, 1e-2])
    for res in tr:
        assert res.converged and res.stable and res.max_deviation < 1e-9
    # λ(ε) → λ(0): the gap shrinks by about the factor of ε (a smooth, first-order dependence)
    g3, g2 = (abs(res.lam / r0.lam - 1) for res in tr)
    assert g3 < g2 and 5 < g2 / g3 < 20


@needs_slycot
def test_mixsyn_gamma_matches_lambda_of_the_shifted_problem():
    num, den, w, r0 = _ex33()
    (lam,) = [res.lam for res in equalizer_shift_track(num, den, w, r0, [1e-2])]
    for realization in ("augw", "minimal"):
        h = mixsyn_design(num, den, w, 1e-2, realization=realization)
        assert h.stable
        # any stabilising controller costs at least the optimum λ(ε); SB10AD's controller attains ~γ
        assert h.achieved >= lam * (1 - 1e-9)
        assert abs(h.gamma / lam - 1) < 1e-6, (realization, h.gamma, lam)
        assert abs(h.achieved / h.gamma - 1) < 1e-3


@needs_slycot
def test_state_space_hinf_rejects_the_jw_axis_singularities():
    num, den, w, _ = _ex33()
    with pytest.raises(HinfError, match="full row rank"):
        mixsyn_design(num, den, w, 0.0)


@needs_slycot
def test_mixsyn_design_argument_errors():
    num, den, w, _ = _ex33()
    with pytest.raises(ValueError, match="realization"):
        mixsyn_design(num, den, w, 1e-2, realization="nope")
    with pytest.raises(TypeError):
        mixsyn_design(num, den, w, 1e-2, bogus=1)
    with pytest.raises(ValueError, match="on must be"):
        mixsyn_design(num, den, w, 1e-2, on="S")


@needs_slycot
def test_mixsyn_design_small_and_unstable_problems():
    """Issue 14: a 1×1 problem raised TypeError (mpmath's eig); augw hung on an unstable plant."""
    h = mixsyn_design([1.0], [1.0, 1.0], Weights([1.0], [1.0], [0.5, 0.5], [1.0]), 0.0)
    assert h.stable and abs(h.achieved / h.gamma - 1) < 1e-3
    with pytest.raises(HinfError, match="not stabilisable"):
        mixsyn_design([1.0], [1.0, -1.0], Weights([1.0], [1.0], [0.5, 0.5], [1.0]), 0.0)
    h = mixsyn_design([1.0], [1.0, -1.0], Weights([1.0], [1.0], [0.5, 0.5], [1.0]), 0.0,
                      realization="minimal")
    assert h.stable and abs(h.achieved / h.gamma - 1) < 1e-3


@needs_slycot
def test_mixsyn_design_lifts_an_improper_control_weight():
    """W_u = 0.1(s + 2) is improper: SB10AD gets P·F, W_u·F with F = 1/(s + a); its γ is the
    optimum of the original problem, which the polynomial equalizer method finds directly."""
    from flexsym.minimax import mixed_sensitivity

    w = Weights([1.0], [1.0, 0.1], [0.1, 0.2], [1.0])
    h = mixsyn_design([1.0], [1.0, 1.0], w, 0.0, on="KS")
    r = mixed_sensitivity([1.0], [1.0, 1.0], w, on="KS")
    assert h.stable and r.stable and r.converged
    assert abs(h.gamma / r.lam - 1) < 1e-6     # SB10AD's γ-iteration stops within ~1e-8
    assert len(r.sigma) > len(r.rho)            # the optimum rolls off: K·S must stay proper


def test_equalizer_plot_draws_the_flat_line():
    import matplotlib.pyplot as plt

    num, den, w, r = _ex33()
    fig = equalizer_plot(r, num, den, w)
    total = [ln for ln in fig.axes[0].get_lines() if ln.get_label() == "$|VS|^2+|WT|^2$"][0]
    assert np.max(np.abs(np.asarray(total.get_ydata()) / r.lam**2 - 1)) < 1e-9
    plt.close(fig)


@settings(max_examples=25, deadline=None)
@given(st.integers(2, 9), st.integers(0, 2**32 - 1), st.booleans())
@example(2, 133, False)      # eigenvalues' real part exactly halfway between two doubles
def test_arb_eigenvalues_are_enclosed_and_agree_with_mpmath_qr(n, seed, cluster):
    """The certified Arb path of the high-precision eigenvalues against mpmath's QR at 40 digits.

    Random real matrices, and ones with a cluster of nearly equal eigenvalues (as in the
    H∞ controllers that cancel lightly damped poles): every mpmath eigenvalue is within
    1e-25·‖A‖ of an Arb ball (compared in 80 digits; the balls are certified, mpmath's QR
    is not), the balls are that tight, and each complex128 value is the double nearest to
    its ball's midpoint (ties to even).  The example is a 2 × 2 matrix whose eigenvalues'
    real part (a + d)/2 lies exactly halfway between two doubles: there the midpoint (not
    exactly the tie) and mpmath's QR value round to neighbouring doubles, one ulp apart —
    which is why the comparison with mpmath is made in high precision, not in float64.
    """
    import mpmath

    from flexsym.hinf import _arb_eig_balls, _arb_eigvals, _mp_eigvals

    rng = np.random.default_rng(seed)
    A = rng.standard_normal((n, n))
    if cluster:
        Q = rng.standard_normal((n, n))
        D = np.diag(np.r_[np.full(2, -0.1) + 1e-9 * rng.standard_normal(2), rng.standard_normal(n - 2)])
        A = Q @ D @ np.linalg.inv(Q)
    scale = np.abs(A).sum()
    with mpmath.workdps(40):
        M = mpmath.matrix(A.tolist())
        balls = _arb_eig_balls(M, mpmath.mp.prec)
        assert balls is not None and len(balls) == n
        qr = mpmath.eig(M, left=False, right=False)
        assert max(float(b.rad()) for b in balls) <= 1e-25 * scale
        got = _arb_eigvals(M, mpmath.mp.prec)
        np.testing.assert_array_equal(_mp_eigvals(M), got)
    with mpmath.workdps(80):
        mids = [mpmath.mpc(mpmath.mpf(b.real.mid().str(80, radius=False)),
                           mpmath.mpf(b.imag.mid().str(80, radius=False))) for b in balls]
        for z in qr:
            assert min(abs(z - m) for m in mids) <= 1e-25 * scale
        for d, m in zip(got, mids):          # each part the nearest double, ties to even
            for x, t in ((d.real, m.real), (d.imag, m.imag)):
                err, half = abs(mpmath.mpf(x) - t), mpmath.mpf(np.spacing(abs(x))) / 2
                assert err <= half and (err < half or int(np.frexp(x)[0] * 2**53) % 2 == 0)


def test_mp_eigvals_falls_back_to_mpmath_when_arb_cannot_isolate(monkeypatch):
    import mpmath

    import flexsym.hinf as H

    monkeypatch.setattr(H, "_arb_eigvals", lambda M, prec: None)
    with mpmath.workdps(40):
        M = mpmath.matrix([[0, -1], [1, 0]])
        np.testing.assert_array_equal(np.sort_complex(H._mp_eigvals(M)), [-1j, 1j])
        assert H._mp_eigvals(mpmath.matrix([[3.5]])).tolist() == [3.5]
        assert H._mp_eigvals(mpmath.zeros(0, 0)).size == 0
