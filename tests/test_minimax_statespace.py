"""Tests of flexsym.claims.ch3_minimax_statespace (Table 3.3/3.5 state-space columns)."""
import numpy as np
import pytest
from hypothesis import given

from flexsym.claims import ch3_minimax_statespace as m


def test_gains_place_the_polynomials_roots():
    """K and L of the 8 coefficients (python-control's acker) place eig(A − BK) and eig(A − LC)."""
    A, B, C = m._abc(1.0, 1)
    rc = np.array([-1.0 + 2j, -1.0 - 2j, -3.0, -0.5])
    ro = np.array([-2.0 + 1j, -2.0 - 1j, -4.0, -1.5])
    K, L = m.observer_controller_gains(np.r_[np.real(np.poly(rc))[1:], np.real(np.poly(ro))[1:]])
    assert np.allclose(np.sort_complex(np.linalg.eigvals(A - B @ K)), np.sort_complex(rc), atol=1e-8)
    assert np.allclose(np.sort_complex(np.linalg.eigvals(A - L @ C)), np.sort_complex(ro), atol=1e-8)


def test_separation_on_design_model():
    # on P_4 itself the closed loop is eig(A-BK) ∪ eig(A-LC) (separation principle)
    pc, po = [-1.0, -2.0, -3.0, -4.0], [-1.5 + 1j, -1.5 - 1j, -5.0, -6.0]
    p = np.r_[np.real(np.poly(pc))[1:], np.real(np.poly(po))[1:]]
    z = np.sort_complex(m.closed_loop_poles(p, scale=1.0, n_modes=1))
    assert np.allclose(z, np.sort_complex(np.r_[pc, po]), atol=1e-6)


def test_bad_inputs_raise():
    A, B, C = m._abc(1.0, 1)
    with pytest.raises(ValueError):
        m._gain(A, B, [1.0, 2.0])
    with pytest.raises(ValueError):
        m.observer_controller_gains(np.ones(7))


def test_fit_low_poles_and_instability():
    err, x = m.fit_statespace_design()[0]
    pert = m.closed_loop_poles(np.asarray(x), scale=0.7)
    printed = m._full(m._printed_table33())
    low = printed[np.abs(printed) < 12]
    # each printed low pole has a fitted pole within half a unit of its last digit (0.005)
    for p in low:
        assert np.min(np.abs(pert - p)) < 0.5e-2 * np.sqrt(2)
    assert pert.real.max() > 0  # the drop destabilises it, as printed


def _acker_cases():
    from hypothesis import strategies as st

    A, B, C = m._abc(1.0, 1)
    pair = st.tuples(st.floats(-20.0, -0.01), st.floats(0.0, 30.0))
    return st.tuples(st.sampled_from([(A, B), (A.T, C.T)]), st.lists(pair, min_size=2, max_size=2))


@given(_acker_cases())
def test_cached_ackermann_is_python_controls_bit_for_bit(case):
    """The gain from :func:`_ackermann` (python-control's formula with the (A, B) parts formed
    once) equals ``control.acker``'s bit for bit, for the controller and the observer pair."""
    import control

    (A, B), pairs = case
    poles = np.array([complex(a, s * b) for a, b in pairs for s in (1, -1)])
    K = m._gain(A, B, np.real(np.poly(poles))[1:])
    ref = np.asarray(control.acker(A, B, np.roots(np.r_[1.0, np.real(np.poly(poles))[1:]])), float)
    assert K.tobytes() == ref.reshape(1, -1).tobytes()


def test_cached_ackermann_rejects_unreachable_pairs():
    with pytest.raises(ValueError, match="not reachable"):
        m._gain(np.eye(2), np.array([[1.0], [1.0]]), [1.0, 2.0])
