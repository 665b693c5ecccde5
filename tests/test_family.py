"""Tests of the plant families (flexsym.family) and of the zeros and loci on any structure.

Two kinds of statements are checked:

* the refactoring: a :class:`BeamFamily` is the thesis path itself — its zeros, loci and
  events are those of :mod:`flexsym.zeros` / :mod:`flexsym.loci` on the Beam, equal to the
  last bit;
* the mathematics on other structures, as Hypothesis properties: Lemma 3.1 of [Thesis]_
  (collocated actuator and sensor ⇒ the zeros interlace the poles) and Theorem 3.1 part 3
  generalised (a zero passes through ∞ exactly where the numerator's leading coefficient
  Σ K_k(x) vanishes, and the right-half-plane count changes by one there).  The cases
  where a statement fails are kept as *findings* (``test_finding_*``), each asserting what
  happens instead.
"""
from __future__ import annotations

import math

import flint
import numpy as np
import pytest
from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st

from flexsym.errors import CertificationError
from flexsym.family import BeamFamily, ModalFamily, as_family, structure_family
from flexsym.loci import (interlacing_range, nmp_onset, pole_crossings, sum_one_positions,
                          track_loci)
from flexsym.modal import Actuator
from flexsym.model import BeamModel
from flexsym.structure import End, Segment, Structure, preset
from flexsym.thesis import beam_3ft
from flexsym.zeros import approximate_roots, gain_sum, poles, zeros, zeros_sweep

BEAM = beam_3ft()


# ---------------------------------------------------------------------------
# the beam: the family is the thesis path, bit for bit
# ---------------------------------------------------------------------------


def test_beam_family_secular_form_is_3_14():
    f = BeamFamily(BEAM, 4)
    m = BeamModel(BEAM, 4)
    xs = np.linspace(0, BEAM.length, 7)
    c, g = f.secular(xs)
    assert np.array_equal(g, m.gains(xs)) and np.array_equal(c, 1.0 - m.gains(xs).sum(axis=-1))
    assert np.array_equal(f.approx(xs), approximate_roots(m.omega**2, m.gains(xs)))
    assert f.shift == 0 and np.array_equal(f.w, m.omega**2)


def test_beam_family_zeros_and_loci_are_the_beams():
    f = BeamFamily(BEAM, 3)
    for x in (0.0, 0.7, 3.0):
        assert np.array_equal(f.zeros(x).lam, zeros(BEAM, 3, x).lam)
    assert np.array_equal(f.poles().lam, poles(BEAM, 3).lam)
    for a, b in zip(zeros_sweep(f, None, [0.5, 2.5]), zeros_sweep(BEAM, 3, [0.5, 2.5])):
        assert np.array_equal(a.lam, b.lam)
    a = track_loci(BEAM, 3, points=13)
    b = track_loci(f, points=13)
    assert np.array_equal(a.x, b.x) and np.array_equal(a.lam, b.lam)
    assert np.array_equal(a.kinds, b.kinds) and a.events == b.events
    assert a.beam is BEAM and isinstance(a.family, BeamFamily)
    assert nmp_onset(f) == nmp_onset(BEAM, 3)
    assert interlacing_range(f) == interlacing_range(BEAM, 3)
    assert gain_sum(f, None, 1.1) == gain_sum(BEAM, 3, 1.1)


def test_as_family_checks_its_input():
    f = BeamFamily(BEAM, 2)
    assert as_family(f) is f and as_family(f, 2) is f
    with pytest.raises(ValueError, match="n = 3"):
        as_family(f, 3)
    with pytest.raises(ValueError, match="needs the number of modes"):
        as_family(BEAM)
    with pytest.raises(ValueError, match="Beam or a PlantFamily"):
        as_family("beam", 2)


# ---------------------------------------------------------------------------
# modal families from data: Lemma 3.1 and the zeros at infinity
# ---------------------------------------------------------------------------

# flexible ω_k² built from positive gaps (so never repeated); residues log-uniform
_gaps = st.lists(st.floats(0.2, 3.0), min_size=2, max_size=6)
_logs = st.lists(st.floats(-2.0, 2.0), min_size=8, max_size=8)


def _poles(gaps, rigid):
    w2 = np.cumsum([(1 + g) ** 2 for g in gaps])
    return np.r_[np.zeros(rigid), w2]


def _constant_family(d, b, c):
    """A modal family whose sensor shapes do not depend on x (c_k constant)."""
    c = np.asarray(c, dtype=float)

    def shape(x):
        x = np.asarray(x, dtype=float)
        return np.broadcast_to(c, x.shape + c.shape).copy()

    return ModalFamily(d, Actuator("force", 1.0, b), "displacement", shape, length=1.0)


def _certainly_interlaced(fam, zs, strict: bool) -> bool:
    """Every zero λ_i (sorted by −Re λ) has −λ_i in [d_{i−1}, d_i] (ball arithmetic):
    ``strict`` asks for the open interval, certainly; else no zero is certainly outside."""
    if any(z.kind != "imaginary-axis" for z in zs.zeros):
        return False
    d = fam._pole_balls(128)
    p = sorted((-z.lam.real for z in zs.zeros), key=lambda b: float(b.mid()))
    if len(p) != len(d) - 1:
        return False
    for pi, lo, hi in zip(p, d[:-1], d[1:]):
        if strict and not (pi > lo and pi < hi):
            return False
        if not strict and (pi < lo or pi > hi):
            return False
    return True


@given(_gaps, _logs, st.integers(0, 2))
@example([1.0, 1.0], [0.0] * 8, 1)
def test_lemma_3_1_collocated_modal_data_interlace(gaps, logs, rigid):
    """Lemma 3.1: K_k = b_k²/m_k > 0 for every pole ⇒ the zeros interlace the poles.

    Proof: N(λ)/Π(λ + d_k) = Σ K_k/(λ + d_k) is strictly decreasing between consecutive
    poles and runs from +∞ to −∞ there, so it has exactly one root in each of the
    ``degree`` gaps, and there are no others (N has that degree).
    """
    d = _poles(gaps, rigid)
    b = np.exp(logs[: d.size])
    fam = _constant_family(d, b, b)
    zs = fam.zeros(0.3)
    assert _certainly_interlaced(fam, zs, strict=True), zs.lam
    assert interlacing_range(fam) == 1.0


@given(_gaps, _logs, st.integers(0, 2), st.integers(0, 6))
def test_certified_zeros_solve_the_modal_sum(gaps, logs, rigid, flip):
    """A residue of the wrong sign (a non-collocated pair) can take zeros off the jω-axis;
    wherever they are, the certified zeros make the modal sum Σ K_k/(λ + d_k) vanish
    (relative to its terms, to float64 rounding of the box's midpoint)."""
    d = _poles(gaps, rigid)
    b = np.exp(logs[: d.size])
    c = b.copy()
    c[min(flip, d.size - 1)] *= -1
    fam = _constant_family(d, b, c)
    try:
        zs = fam.zeros(0.5)
    except CertificationError:  # Σ K_k = 0 to rounding: a zero at ∞
        return
    R = fam.residues(0.5)
    for z in zs.zeros:
        lam = complex(z.mid)
        terms = R / (lam + fam.poles2)
        assert abs(terms.sum()) <= 1e-9 * np.abs(terms).sum(), (lam, terms)


def _cosine_family(d, b, freqs, phases):
    """Sensor shapes c_k(x) = cos(f_k x + p_k): smooth, with sign changes along [0, 1]."""
    f, p = np.asarray(freqs, float), np.asarray(phases, float)

    def shape(x):
        x = np.asarray(x, dtype=float)
        return np.cos(x[..., None] * f + p)

    def shape_ball(x, prec):
        xb = x if isinstance(x, flint.arb) else flint.arb(x)
        return [(xb * flint.arb(fk) + flint.arb(pk)).cos() for fk, pk in zip(f, p)]

    return ModalFamily(d, Actuator("force", 1.0, b), "displacement", shape, length=1.0,
                       shape_ball=shape_ball)


@settings(max_examples=25, suppress_health_check=[HealthCheck.too_slow])
@given(_gaps, _logs, st.lists(st.floats(1.0, 9.0), min_size=8, max_size=8),
       st.lists(st.floats(0.0, 3.0), min_size=8, max_size=8), st.integers(0, 1))
# two modes with one shape: every residue vanishes at x = π/2 − 1, P ≡ 0 there and no zero
# passes through ∞ (it was reported as one; now not an event)
@example(gaps=[1.0, 1.0], logs=[0.0] * 8, freqs=[1.0] * 8, phases=[1.0, 1.0] + [0.0] * 6, rigid=0)
def test_zero_at_infinity_exactly_where_the_gain_sum_vanishes(gaps, logs, freqs, phases,
                                                              rigid):
    """Theorem 3.1 part 3 for a modal sum: N(λ) = (ΣK_k) λ^D + …, so a zero passes through
    ∞ exactly at a simple root x_e of Σ K_k(x); its largest zero is λ ≈ ΣK_k d_k/ΣK_k
    there, so the zero is on the real s-axis on the side where ΣK_k d_k and ΣK_k have the
    same sign: the count of zeros off the jω-axis changes by exactly one, as the event's
    detail says ("enters" / "leaves")."""
    d = _poles(gaps, rigid)
    n = d.size
    fam = _cosine_family(d, np.exp(logs[:n]), freqs[:n], phases[:n])
    for e in sum_one_positions(fam):
        if not e.certified:
            continue
        xe = e.xf
        lo, hi = xe * (1 - 1e-7), min(xe * (1 + 1e-7), 1.0)
        s_lo, s_hi = fam.gain_sum(lo, exact=True), fam.gain_sum(hi, exact=True)
        assert (s_lo < 0 and s_hi > 0) or (s_lo > 0 and s_hi < 0)
        try:
            a, b = fam.zeros(lo), fam.zeros(hi)
        except CertificationError:  # another root of the certificate's own
            continue
        change = b.n_nmp - a.n_nmp
        other = [z for z in a.zeros + b.zeros if z.kind == "complex (quadruple)"]
        if other:   # a complex pair nearby can also move: only the real count is checked
            continue
        assert change == (1 if "enters" in e.detail else -1), (e, a.kinds(), b.kinds())


# ---------------------------------------------------------------------------
# structures
# ---------------------------------------------------------------------------


def test_slewing_link_tip_zeros_match_the_fem_path():
    """The certified tip zeros against scikit-fem's modes (an independent discretisation):
    the FEM frequencies converge like h⁴, so 128 elements give ~1e-9 relative."""
    from flexsym.family import fem_family

    s = preset("slewing-link")
    a = structure_family(s, 3).zeros(1.0)
    b = fem_family(s, 3, elements=128).zeros(1.0)
    assert a.kinds() == b.kinds() and a.n_nmp > 0
    assert np.allclose(np.sort_complex(a.lam), np.sort_complex(b.lam), rtol=1e-7)


def test_free_free_rigid_residue_vanishes_at_the_centre_of_percussion():
    """Free–free, force at the tip: the rigid-body residue is 1·1 + √12(1 − ½)·√12(x − ½)
    = 6x − 2 (translation φ = 1, rotation φ = √12 (x − ½), both mass-normalised), so a zero
    passes through s = 0 at x = 1/3, the centre of percussion of the tip."""
    f = structure_family(preset("free-free"), 3)
    loci = track_loci(f, points=31, events=False)
    ev = [e for e in pole_crossings(loci) if "s = 0" in e.detail]
    assert len(ev) == 1 and ev[0].certified
    assert abs(ev[0].xf - 1 / 3) < 1e-12


@pytest.mark.parametrize("name, sensor, actuator", [
    ("slewing-link", "slope", "torque"),          # hub torque, hub angle
    ("free-free", "displacement", ("force", 0.37)),
    ("cantilever-tip-mass", "displacement", ("force", 1.0)),
])
def test_lemma_3_1_collocated_presets(name, sensor, actuator):
    s = preset(name)
    f = structure_family(s, 4, actuator=actuator, sensor=sensor)
    xa = 0.0 if actuator == "torque" else actuator[1]
    assert _certainly_interlaced(f, f.zeros(xa), strict=True)


_KINDS = [("hub", "free"), ("translating", "free"), ("clamped", "free"), ("free", "free"),
          ("pinned", "free"), ("clamped", "sliding")]


@st.composite
def structures(draw):
    """A uniform or two-segment beam of a drawn configuration, attachments included."""
    base, tip = draw(st.sampled_from(_KINDS))
    segs = [Segment(draw(st.sampled_from([0.5, 0.8, 1.0, 1.3])),
                    draw(st.sampled_from([0.5, 1.0, 2.0])), draw(st.sampled_from([0.5, 1.0])))
            for _ in range(draw(st.integers(1, 2)))]
    bmass = draw(st.sampled_from([0.0, 0.3])) if base in ("translating", "free") else 0.0
    binert = draw(st.sampled_from([0.0, 0.2, 1.0])) if base in ("hub", "pinned") else 0.0
    tmass = draw(st.sampled_from([0.0, 0.5])) if tip in ("free", "sliding") else 0.0
    tinert = draw(st.sampled_from([0.0, 0.1])) if tip == "free" else 0.0
    return Structure(segs, End(base, mass=bmass, inertia=binert),
                     End(tip, mass=tmass, inertia=tinert))


def _collocated(s: Structure, where: float):
    """(actuator, sensor, x) of a collocated pair: the base's drive with its own output,
    else a point force and the displacement under it."""
    if s.base.kind == "hub":
        return "torque", "slope", 0.0
    if s.base.kind == "translating":
        return "base-force", "displacement", 0.0
    x = round(where * s.length, 3)
    return ("force", x), "displacement", x


@pytest.mark.slow
@settings(max_examples=30, suppress_health_check=[HealthCheck.too_slow])
@given(structures(), st.floats(0.05, 1.0))
def test_lemma_3_1_collocated_structures_interlace(s, where):
    """Lemma 3.1 over random configurations: every collocated pair — hub torque / hub angle,
    base force / base displacement, point force / displacement under it — has its zeros
    interlaced with the natural frequencies (K_k = b_k²/m ≥ 0).  At a node of a mode
    (b_k = 0) that zero sits on the pole (a cancellation): then "not certainly outside"."""
    act, sen, x = _collocated(s, where)
    f = structure_family(s, 3, actuator=act, sensor=sen)
    zs = f.zeros(x)
    R = f.residues(x)
    strict = bool((np.abs(R) > 1e-6 * np.abs(R).max()).all())
    assert _certainly_interlaced(f, zs, strict=strict), (s, x, zs.lam, f.poles2)


@pytest.mark.slow
@settings(max_examples=15, suppress_health_check=[HealthCheck.too_slow])
@given(structures(), st.floats(0.1, 1.0))
def test_sum_k_events_over_structures(s, where):
    """Σ K events over random configurations: at every certified zero at infinity the
    count of off-axis zeros changes by one, in the direction the event states."""
    act, sen, _x = _collocated(s, where)
    f = structure_family(s, 3, actuator=act, sensor="displacement")
    for e in sum_one_positions(f):
        lo, hi = e.xf * (1 - 1e-7), min(e.xf * (1 + 1e-7), f.length)
        try:
            a, b = f.zeros(lo), f.zeros(hi)
        except CertificationError:
            continue
        if any(z.kind == "complex (quadruple)" for z in a.zeros + b.zeros):
            continue
        assert e.certified
        assert b.n_nmp - a.n_nmp == (1 if "enters" in e.detail else -1), (s, e)


@pytest.mark.slow
def test_finding_hub_torque_displacement_is_not_interlaced_beyond_the_hub():
    """Finding: a hub torque and the *displacement* at x > 0 are not collocated, however
    close to the hub.  Near x = 0, φ_k(x) = φ_k'(0)(x − J_h ω_k² x²/2 + …) (the hub
    condition EIφ''(0) = −J_h ω² φ'(0)), so the residue of mode k changes sign at
    x ≈ 2EI/(J_h ω_k²): the interval of interlacing shrinks like 1/ω_n² as modes are added
    — the infinite-dimensional link is interlaced only for the hub angle itself."""
    s = preset("slewing-link")
    xd = [interlacing_range(structure_family(s, n)) for n in (2, 3, 4)]
    assert xd[0] > xd[1] > xd[2] > 0
    w2 = [structure_family(s, n).poles2[-1] for n in (2, 3, 4)]
    # the sign change of the last mode's residue bounds x_d: J_h = ρL³ = 1, EI = 1
    for x, w in zip(xd, w2):
        assert x <= 2.0 / w * 1.5


def test_structure_family_refuses_actuators_that_do_nothing():
    with pytest.raises(ValueError, match="does nothing"):
        structure_family(preset("cantilever-tip-mass"), 2, actuator=("force", 0.0))
    with pytest.raises(ValueError, match="torque at a translating"):
        structure_family(Structure([Segment(1, 1, 1)], End("translating"), End("free")), 2,
                         actuator="torque")
    with pytest.raises(ValueError, match="sensor must be"):
        structure_family(preset("free-free"), 2, sensor="strain")


def test_modal_family_validates_its_data():
    b = Actuator("force", 1.0, [1.0, 1.0])
    one = _constant_family([1.0, 4.0], [1.0, 1.0], [1.0, 1.0])
    assert one.degree == 1 and math.isclose(one.shift, 1.0)
    with pytest.raises(ValueError, match="repeated"):
        ModalFamily([4.0, 4.0], b, "displacement", lambda x: x, length=1.0)
    with pytest.raises(ValueError, match="at least two"):
        ModalFamily([4.0], Actuator("force", 1.0, [1.0]), "displacement", lambda x: x,
                    length=1.0)
    bad = ModalFamily([1.0, 4.0], b, "displacement", lambda x: np.zeros(3), length=1.0)
    with pytest.raises(ValueError, match="shape"):
        bad.zeros(0.5)


def test_loci_plot_of_a_family_with_fewer_zeros_than_modes():
    """A cantilever's modal sum has n − 1 finite zeros: the plot takes the branch count from
    the loci (it assumed n columns and raised a matplotlib size mismatch)."""
    import matplotlib

    matplotlib.use("Agg")
    from flexsym.family import structure_family
    from flexsym.loci import track_loci
    from flexsym.plots import loci_plot
    from flexsym.structure import preset

    loci = track_loci(structure_family(preset("cantilever-tip-mass"), 3), points=41, max_depth=2,
                      events=False)
    assert loci.lam.shape[1] < loci.n
    fig = loci_plot(loci)
    (sc,) = fig.axes[0].collections
    assert len(sc.get_offsets()) == 4 * loci.lam.size
