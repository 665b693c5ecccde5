"""The exact transfer function of a uniform structure: poles, zeros, convergence."""
from __future__ import annotations

import mpmath
import pytest

from flexsym.model import Beam
from flexsym.eigenmodes import natural_modes
from flexsym.exact import exact_zeros
from flexsym.exact_structure import (exact_structure_poles, exact_structure_zeros,
                                     structure_transfer_function, zero_convergence)
from flexsym.structure import End, Segment, Structure, preset


@pytest.mark.parametrize("name", ["slewing-link", "cantilever-tip-mass"])
def test_poles_are_natural_frequencies(name):
    st = preset(name)
    poles = exact_structure_poles(st, 3)
    modes = natural_modes(st, 3)
    for p, k in zip(poles, modes.kL_arb):
        assert p.kL.overlaps(k), (p.kL, k)


def test_translating_beam_matches_flexsym_exact():
    # the dissertation's translating clamped-free beam (M = 0), non-unit EI and rho
    st = Structure([Segment(1.0, 2.0, 0.5)], End("translating"), End("free"))
    beam = Beam(length=1.0, EI=2.0, rho=0.5, unit="m")
    for x in (0.4, 1.0):
        ours = exact_structure_zeros(st, x, count=3)
        theirs = exact_zeros(beam, x, count=3)
        for a, b in zip(ours, theirs):
            assert a.kind.split()[0].split("-")[0] in ("imaginary", "real")
            assert abs(mpmath.mpf(a.mid) / mpmath.re(b) - 1) < 1e-12, (x, a, b)
            assert (a.mid < 0) == (mpmath.re(b) < 0)


def test_transfer_function_value_matches_modal_sum():
    # far below the first mode the n-mode sum of the same structure converges to P
    from flexsym.family import structure_family

    st = preset("cantilever-tip-mass")
    P = structure_transfer_function(st, 0.6)
    G = structure_family(st, 20).model(0.6)
    w = 0.7
    assert abs(complex(P(1j * w)) / G.frequency_response(w, 0) - 1) < 1e-6


def test_convergence_errors_decrease():
    t = zero_convergence(preset("slewing-link"), 1.0, ns=(5, 20), count=3)
    assert (t.errors[1] < t.errors[0]).all(), t.rows()


@pytest.mark.slow
def test_convergence_table_slewing_link():
    t = zero_convergence(preset("slewing-link"), 1.0, ns=(5, 10, 20, 40), count=4)
    assert (t.errors[-1] < t.errors[0]).all(), t.rows()


def test_bad_input():
    two = Structure([Segment(0.5, 1.0, 1.0), Segment(0.5, 1.0, 1.0)], End("clamped"),
                    End("free"))
    with pytest.raises(ValueError, match="single uniform segment"):
        structure_transfer_function(two, 0.5)
    cc = Structure([Segment(1.0, 1.0, 1.0)], End("clamped"), End("clamped"))
    with pytest.raises(ValueError, match="does nothing"):
        structure_transfer_function(cc, 0.5)
    with pytest.raises(ValueError):
        structure_transfer_function(preset("free-free"), 2.0)
