"""Tests of flexsym.loci: branch tracking and certified events."""
from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from flexsym.exact import exact_first_nmp_zero
from flexsym.loci import (
    ConvergenceTable, convergence_table, interlacing_range, nmp_onset, sum_one_positions,
    track_loci,
)
from flexsym.thesis import beam_3ft
from flexsym.model import BeamModel
from flexsym.zeros import gain_sum, zeros

BEAM = beam_3ft()


@pytest.fixture(scope="module")
def loci3():
    return track_loci(BEAM, 3, points=61)


def test_branches_are_continuous(loci3):
    a = 1.0 / loci3.lam
    rel = np.abs(np.diff(a, axis=0)) / (np.maximum(np.abs(a[1:]), np.abs(a[:-1])) + 0.1 / BEAM.omega(3) ** 2)
    assert rel.max() < 0.25
    assert loci3.max_rel_radius <= 1e-12


def test_events_are_certified_and_consistent(loci3):
    assert loci3.events and all(e.certified for e in loci3.events)
    for e in loci3.events:
        x = e.xf
        if e.kind == "zero at infinity":
            assert abs(gain_sum(BEAM, 3, x) - 1) < 1e-11
        elif e.kind == "pole crossing":
            lam = zeros(BEAM, 3, x).lam
            p = float(e.lam)
            assert np.min(np.abs(lam - p)) < 1e-8 * abs(p)
        elif e.kind == "collision":
            lam = zeros(BEAM, 3, x * (1 + 1e-9)).lam
            d = np.abs(lam[:, None] - lam[None, :]) + np.eye(3) * 1e300
            assert d.min() < 1e-3 * np.abs(lam).max()


def test_nmp_onset_bracket_is_certified_and_sharp():
    ev = nmp_onset(BEAM, 4)
    lo, hi = [float(v) for v in ev.detail.split("[")[1].rstrip("]").split(", ")]
    assert ev.certified and hi - lo <= 2e-12 * hi
    assert zeros(BEAM, 4, lo).n_nmp == 0 and zeros(BEAM, 4, hi).n_nmp > 0


def test_onset_agrees_with_sum_one_when_that_is_first():
    for n in (1, 2, 6):
        first_up = [e for e in sum_one_positions(BEAM, n) if "above" in e.detail][0]
        assert abs(nmp_onset(BEAM, n).xf - first_up.xf) < 2e-12 * first_up.xf


def test_interlacing_range_ends_where_3_12_fails():
    xd = interlacing_range(BEAM, 4)
    w2 = BEAM.omegas(4) ** 2

    def interlaced(x):
        zs = zeros(BEAM, 4, x)
        p = np.sort(-zs.lam.real)
        return (all(z.kind == "imaginary-axis" for z in zs.zeros) and (p > w2).all()
                and (p[:-1] < w2[1:]).all())

    assert interlaced(xd * (1 - 1e-9))
    assert not interlaced(xd * (1 + 1e-6))  # the top zero has passed through ∞


# Onset of NMP zeros of the n-mode models: the first root of Σ Φ_iφ_i(x) = 1 (computed here, by
# bisection of the float64 Σ K_i at 1e-9 ft, before the certified nmp_onset existed)
ONSETS = {1: 2.207225255, 2: 1.258777485, 5: 0.510977793, 10: 0.256124408, 20: 0.128142136}


@pytest.mark.parametrize("n", sorted(ONSETS))
def test_nmp_onset_values(n):
    ev = nmp_onset(BEAM, n)
    assert ev.certified and "(Σ K_i = 1)" in ev.detail
    assert abs(ev.xf - ONSETS[n]) < 2e-9
    # while Σ K_i < 1 and every K_i ≥ 0 the zeros are real negative (a symmetric eigenproblem)
    xs = np.linspace(0, ev.xf, 400)[1:-1]
    assert (BeamModel(BEAM, n).gains(xs) > 0).all()


def test_nmp_onset_decreasing_and_example_3_1():
    xs = [nmp_onset(BEAM, n).xf for n in range(1, 21)]
    assert all(a > b for a, b in zip(xs, xs[1:]))
    assert 0.3 < xs[4] < 0.55  # Example 3.1: n = 5 is MP at 0.3 ft, NMP at 0.55 ft


def test_gibbs_overshoot_of_sum_K():
    """Σ Φ_iφ_i(x) → 1 for x > 0 with an overshoot ≈ 1.207 near the clamp (why x_n → 0)."""
    xs = np.linspace(0.0, 3.0, 6001)
    S20, S40 = gain_sum(BEAM, 20, xs), gain_sum(BEAM, 40, xs)
    assert 1.20 < S20.max() < 1.21 and 1.20 < S40.max() < 1.21
    assert abs(np.interp(1.5, xs, S40) - 1) < abs(np.interp(1.5, xs, S20) - 1) + 0.05


def test_convergence_low_zeros_decrease_in_n():
    ns = (2, 4, 8, 12, 16, 20)
    tb = convergence_table(BEAM, 0.3, ns, 5)
    for k in range(4):
        errs = [tb.rel_error[n][k] for n in ns]
        assert all(a > b for a, b in zip(errs, errs[1:])), (k, errs)
    assert tb.rel_error[20][0] < 1e-9
    assert "n=20" in tb.format()


def test_convergence_is_not_monotone_everywhere():
    """Observation pinned: at 0.55 ft the first zero is better at n = 16 than at n = 20."""
    tb = convergence_table(BEAM, 0.55, (12, 16, 20), 6)
    assert tb.rel_error[20][0] > tb.rel_error[16][0]
    assert tb.rel_error[20][0] < tb.rel_error[12][0]
    # the NMP zero (6th) converges to the PDE's real zero 58879.37
    assert tb.kinds[5] == "real axis" and tb.rel_error[20][5] < 5e-3


def test_nmode_nmp_zero_converges_to_pde_zero():
    lp = float(exact_first_nmp_zero(BEAM, 0.55, 15))
    errs = []
    for n in (5, 12, 20):
        pos = [z.mid.real for z in zeros(BEAM, n, 0.55).zeros if z.kind == "real (NMP pair)"]
        errs.append(min(abs(z - lp) / lp for z in pos))
    assert errs[0] > errs[1] > errs[2] and errs[2] < 5e-3


def test_convergence_plot(tmp_path):
    from flexsym.plots import convergence_plot

    tb = convergence_table(BEAM, 3.0, (2, 4), 2)
    fig = convergence_plot(tb)
    assert len(fig.axes[0].lines) == len(tb.exact)  # one line per exact zero
    fig.savefig(tmp_path / "c.png")
    assert (tmp_path / "c.png").stat().st_size > 1000
    with pytest.raises(ValueError):
        convergence_plot({"not": "a table"})


def test_bad_input():
    with pytest.raises(ValueError, match="points"):
        track_loci(BEAM, 2, points=1)
    with pytest.raises(ValueError, match="n"):
        nmp_onset(BEAM, 0)
    with pytest.raises(ValueError, match="n_values"):
        convergence_table(BEAM, 0.3, (), 2)
    with pytest.raises(TypeError):
        convergence_table(BEAM, 0.3, (2,), 2, engine=None)  # unknown keyword
    assert isinstance(convergence_table(BEAM, 0.0, (2,), 1), ConvergenceTable)


@pytest.mark.parametrize("lie", [0.0, 1e-9, -1e-9])
def test_first_failure_quick_bisection_is_checked(lie):
    """The float64 pre-bisection of _first_failure returns the certified bisection's bracket
    when its decisions are right, and falls back to it when one is wrong (here: shifted by
    `lie`), so the bracket always has certified ends."""
    from flexsym.loci import _first_failure

    onset = 0.3141592653589793
    xs = np.linspace(0.0, 1.0, 11)
    flagged = np.nonzero(xs > onset)[0]
    calls = []

    def failed(x):
        calls.append(x)
        return x > onset

    ref = _first_failure(xs, flagged, failed, "test", 0.0)
    n_ref = len(calls)
    calls.clear()
    got = _first_failure(xs, flagged, failed, "test", 0.0, quick=lambda x: x > onset + lie)
    a, b, ok = got
    assert ok and failed(a) is False and failed(b) is True and b - a <= 1e-12 * b
    if lie == 0.0:
        assert got == ref and len(calls) - 2 < n_ref / 5   # same bracket, few certified sets
    else:
        assert got == ref                                    # fell back to the certified one


@pytest.mark.parametrize("n", [15, 46])
def test_nmp_onset_near_infinity_prebisection_is_the_certified_bracket(n, monkeypatch):
    """The onset through ∞ is bisected on the certified sign of Σ K_i − 1 where the float64
    zeros decide nothing; the bracket is the certified bisection's bit for bit, from 4
    certified zero sets (the scan's two ends and the bracket's) instead of ~35."""
    import flexsym.loci as loci_mod
    import flexsym.zeros as zeros_mod

    calls = []
    real_zeros = zeros_mod.zeros

    def counted(*args, **kwargs):
        calls.append(args)
        return real_zeros(*args, **kwargs)

    monkeypatch.setattr(zeros_mod, "zeros", counted)
    fast = loci_mod.nmp_onset(BEAM, n, grid=1201)
    n_fast = len(calls)
    plain = loci_mod._first_failure

    def certified_only(xs, flagged, failed, what, floor, quick=None, near=None):
        return plain(xs, flagged, failed, what, floor)

    monkeypatch.setattr(loci_mod, "_first_failure", certified_only)
    calls.clear()
    ref = loci_mod.nmp_onset(BEAM, n, grid=1201)
    assert "through ∞" in fast.detail and fast.certified
    assert (fast.xf, fast.detail) == (ref.xf, ref.detail)
    assert n_fast == 4 < len(calls)


class _Secular:
    """A stand-in family: one row of the secular form c + Σ g_i w_i/(μ + w_i), μ = λ + σ."""

    def __init__(self, w, g, c, shift):
        self.w, self.degree, self.shift = np.asarray(w, float), len(w), float(shift)
        self._g, self._c = np.asarray(g, float), float(c)

    def secular(self, xs):
        return np.full(np.shape(xs), self._c), np.broadcast_to(self._g, np.shape(xs) + self._g.shape)


@st.composite
def _secular_rows(draw):
    n = draw(st.integers(1, 7))
    gaps = draw(st.lists(st.floats(0.05, 20.0), min_size=n, max_size=n))
    w = np.cumsum(gaps)
    mags = draw(st.lists(st.floats(1e-3, 3.0), min_size=n, max_size=n))
    # mostly one sign, as a sensor near the base gives; sometimes mixed
    flip = draw(st.lists(st.booleans(), min_size=n, max_size=n)) if draw(st.booleans()) else [False] * n
    g = np.array([-m if f else m for m, f in zip(mags, flip)])
    c = draw(st.floats(-3.0, 3.0).filter(lambda v: abs(v) > 1e-3))
    shift = draw(st.sampled_from([0.0, 0.0, 0.5, 3.0]))
    return w, g, c, shift


@given(_secular_rows())
def test_sign_count_proves_only_zeros_on_the_axis(row):
    """Where the signs at the poles account for every zero (:func:`_on_axis_by_signs`), the zeros
    of the secular numerator — roots in 40 digits — are real with λ = μ − σ < 0, one between
    consecutive poles: the NMP scan may skip the eigenvalues there."""
    import mpmath

    from flexsym.loci import _on_axis_by_signs

    w, g, c, shift = row
    proven = bool(_on_axis_by_signs(_Secular(w, g, c, shift), np.zeros(1))[0])
    with mpmath.workdps(40):
        mu = mpmath.mpf
        poly = [mu(c)]
        for wi in w:           # c Π(μ + w_i)
            poly = [a + b for a, b in zip(poly + [0], [0] + [p * mu(wi) for p in poly])]
        for i, (wi, gi) in enumerate(zip(w, g)):   # + g_i w_i Π_{j≠i}(μ + w_j)
            term = [mu(gi) * mu(wi)]
            for j, wj in enumerate(w):
                if j != i:
                    term = [a + b for a, b in zip(term + [0], [0] + [p * mu(wj) for p in term])]
            poly = [a + b for a, b in zip(poly, [0] * (len(poly) - len(term)) + term)]
        roots = mpmath.polyroots(poly, maxsteps=200, extraprec=200)
        on_axis = all(abs(mpmath.im(r)) <= mpmath.mpf(10) ** -25 * abs(r) and mpmath.re(r) < shift
                      for r in roots)
    if proven:
        assert on_axis, (w, g, c, shift, roots)
        mus = sorted(float(mpmath.re(r)) for r in roots)
        # simple and separated: a pole between any two consecutive zeros
        assert all(((-w > a) & (-w < b)).any() for a, b in zip(mus, mus[1:]))
    if len(w) == 1 and on_axis:
        m0 = float(mpmath.re(roots[0]))
        if abs(m0 + w[0]) > 1e-6 * w[0] and abs(m0 - shift) > 1e-6 * (1 + abs(m0)):
            assert proven      # one zero: then the sign count is also necessary


def test_nmp_scan_skips_only_rows_the_eigenvalues_put_on_the_axis():
    """On the 3 ft beam the sign count decides nearly every row before the onset, and never a row
    the float64 eigenvalues flag."""
    from flexsym.loci import _family_of, _off_axis_rows, _on_axis_by_signs

    for n in (3, 12):
        fam = _family_of(BEAM, n)
        xs = np.linspace(0.0, BEAM.length, 301)[1:]
        proven = _on_axis_by_signs(fam, xs)
        flagged = _off_axis_rows(fam.approx(xs))
        assert proven.any() and not (proven & flagged).any()
        for x in xs[proven][:: max(1, proven.sum() // 4)]:
            assert fam.zeros(float(x)).kinds()["imaginary-axis"] == n
