"""Tests of flexsym.polynomials: adjoint, axis split, spectral factor, (3.33), Lemma 3.2."""
from __future__ import annotations

import numpy as np
import pytest
import sympy as sp
from hypothesis import assume, given, strategies as st

from flexsym.polynomials import (adjoint, polymul, solve_diophantine, spectral_factor, split_by_axis,
                                 sylvester, sylvester_exact, sylvester_report)

roots_st = st.lists(st.integers(-6, 6), min_size=1, max_size=4)


@given(roots_st, roots_st)
def test_lemma_3_2_exact(rp, rq):
    """Lemma 3.2 in exact arithmetic: det S(Φ, Ψ) ≠ 0 ⟺ gcd(Φ, Ψ) = 1 (deg Ψ < deg Φ)."""
    rq = rq[:len(rp)]                     # deg Ψ ≤ deg Φ − 1
    s = sp.Symbol("s")
    Phi = sp.Poly(sp.prod([s - r for r in rp + [7]]), s)   # one extra root: deg Ψ < deg Φ
    Psi = sp.Poly(sp.prod([s - r for r in rq]), s)
    S = sylvester_exact(Phi.all_coeffs(), Psi.all_coeffs())
    coprime = sp.degree(sp.gcd(Phi.as_expr(), Psi.as_expr()), s) == 0
    assert (S.det() != 0) == coprime


@given(st.floats(1e-10, 1e-1), st.floats(-3, 3))
def test_lemma_3_2_near_common_root(delta, r):
    """σ_min(S) → 0 linearly as a root of Ψ approaches a root of Φ; the condition number reports it."""
    # the premise: r + δ is the only near-common root — Ψ's other root (10) is ≥ 5.5 from every
    # root of Φ, and r + δ must stay away from Φ's fixed root −2 (else they share a root)
    assume(abs(r + 2.0) > 2 * delta + 0.1)
    Phi = np.poly([r, r + 1.5, -2.0])
    near = sylvester_report(Phi, np.poly([r + delta, 10.0]))
    assert near.root_distance == pytest.approx(delta, rel=1e-6, abs=1e-12)
    # Weyl: S(Φ, (s−r)(s−10)) is singular (Lemma 3.2), so σ_min(S_δ) ≤ ‖S_δ − S_0‖₂ = O(δ)
    gap = np.linalg.norm(sylvester(Phi, np.poly([r + delta, 10.0])) - sylvester(Phi, np.poly([r, 10.0])), 2)
    assert near.smallest_sv <= gap * (1 + 1e-9) + 1e-13


def test_sylvester_layout_and_diophantine():
    S = sylvester([1, 2, 3, 4], [5, 6, 7])
    assert S.shape == (5, 5) and S[0, 0] == 1 and S[3, 1] == 3 and S[4, 4] == 7 and S[0, 2] == 5
    Phi, Psi = np.array([1.0, 0, 17.24, 0, 0]), np.array([0.0121, 0, 0.0807])
    chi = np.poly(-np.arange(1, 8.0))
    sig, rho = solve_diophantine(Phi, Psi, chi)
    assert np.allclose(np.polyadd(np.polymul(Phi, sig), np.polymul(Psi, rho)), chi, rtol=1e-12, atol=1e-9)
    with pytest.raises(ValueError, match="not coprime"):
        solve_diophantine([1.0, 0.0, 0.0], [1.0, 0.0], [1, 3, 3, 1])


@given(st.lists(st.tuples(st.floats(0.1, 5), st.floats(0, 5)), min_size=1, max_size=4))
def test_spectral_factor_roundtrip(pairs):
    q0 = polymul(*[[1.0, 2 * a, a * a + b * b] for a, b in pairs])
    p = polymul(q0, adjoint(q0))
    q, res = spectral_factor(p)
    assert res < 1e-9
    assert np.all(np.roots(q).real < 0)
    assert np.allclose(q, q0, rtol=1e-5, atol=1e-6 * np.max(np.abs(q0)))


def test_split_by_axis():
    sp_ = split_by_axis(polymul([1, 1], [1, 0, 17.24, 0, 0], [1, -2]))
    assert sp_.degrees == (1, 4, 1)
    assert np.allclose(sp_.zero, [1, 0, 17.24, 0, 0], atol=1e-9)


_coef = st.floats(-1e3, 1e3, allow_nan=False, allow_infinity=False)


@given(st.lists(st.lists(_coef, min_size=1, max_size=6), max_size=5))
def test_polymul_is_numpy_polymul(factors):
    """polymul (np.convolve of stripped factors) equals np.polymul bit for bit, zero factors too."""
    expected = np.ones(1)
    for p in factors:
        a = np.asarray(p, float)
        nz = np.flatnonzero(a)
        expected = np.polymul(expected, a[nz[0]:] if nz.size else np.zeros(1))
    got = polymul(*factors)
    assert got.shape == np.shape(expected) and np.array_equal(got, expected)
