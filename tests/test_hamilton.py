"""Tests of flexsym.hamilton: section 2.1.1, eqs. (2.4)-(2.14), of [Thesis].

The comparison with the printed equations is the claims' (flexsym.claims.ch2:
check_against_printed, hamilton_findings; targets from flexsym.thesis.printed); its tests
are here, beside the derivation they check.
"""
from __future__ import annotations

import pytest
import sympy as sp
from sympy.calculus.euler import euler_equations

from flexsym.claims.ch2 import check_against_printed, hamilton_findings
from flexsym.hamilton import (
    beam_symbols, derive_beam_equations, first_variation, integrate_by_parts,
    is_identically_zero, move_derivatives_off, sign_factor, variation_coefficients)
from flexsym.thesis.printed import hamilton_equations as printed_equations

KEYS = {"2.10", "2.11", "2.12", "2.13", "2.14", "bc_L"}


@pytest.fixture(scope="module", params=[False, True], ids=["general", "uniform"])
def derivation(request):
    return derive_beam_equations(uniform=request.param)


def test_derived_equations_equal_printed(derivation):
    verdicts = check_against_printed(derivation)
    assert set(verdicts) == KEYS
    assert all(verdicts.values()), verdicts


def test_boundary_terms_at_x0_vanish_only_under_geometric_bcs(derivation):
    s = derivation.symbols
    x0 = derivation.boundary_terms_x0
    assert x0 != 0
    dw0 = s.dw.subs(s.x, 0)
    dwx0 = sp.Subs(s.dw.diff(s.x), s.x, 0)
    assert x0.has(dw0) and x0.has(dwx0)
    assert sp.simplify(x0.xreplace({dw0: 0, dwx0: 0})) == 0


def test_time_boundary_terms_depend_on_dv_only(derivation):
    s = derivation.symbols
    bt = derivation.time_boundary_terms
    assert not bt.has(s.dz.func) and not bt.has(s.dw.func)
    ends = {s.dv.subs(s.t, ti): 0 for ti in (s.t0, s.t1)}
    assert sp.simplify(bt.xreplace(ends)) == 0


def test_natural_bcs_uniform():
    d = derive_beam_equations(uniform=True)
    s = d.symbols
    wxx, wxxx = (sp.Subs(s.w.diff(s.x, n), s.x, s.L) for n in (2, 3))
    assert sp.simplify(d.boundary_conditions[0] + s.EI * wxx) == 0
    assert sp.simplify(d.boundary_conditions[1] - s.EI * wxxx) == 0


def test_field_equation_is_exactly_minus_printed(derivation):
    # the derivation is not normalised: coefficient of δw = -(2.14)
    printed = printed_equations(derivation.symbols.uniform)["2.14"]
    assert sp.simplify(derivation.field_equation.lhs + printed.doit()) == 0


@pytest.mark.parametrize("key, perturb", [
    ("2.14", lambda p, s: p + s.EI * s.w.diff(s.x, 2)),
    ("2.13", lambda p, s: p + s.f),
    ("2.11", lambda p, s: -p),           # a sign error in an identity is caught
    ("2.10", lambda p, s: -p),
    ("2.12", lambda p, s: p + sp.Integral(s.f * s.dz, (s.t, s.t0, s.t1))),
    ("bc_L", lambda p, s: [p[0], p[0]]),  # a singular set of conditions
])
def test_checker_detects_perturbed_target(derivation, key, perturb):
    s = derivation.symbols
    printed = printed_equations(s.uniform)
    printed[key] = perturb(printed[key], s)
    verdicts = check_against_printed(derivation, printed)
    assert verdicts[key] is False
    assert all(ok for k, ok in verdicts.items() if k != key)


@pytest.mark.parametrize("uniform", [False, True])
def test_field_equation_agrees_with_euler_equations(uniform):
    d = derive_beam_equations(uniform=uniform)
    s = d.symbols
    lagrangian = s.rho * (s.z + s.w).diff(s.t) ** 2 / 2 - s.EI * s.w.diff(s.x, 2) ** 2 / 2
    (eq,) = euler_equations(lagrangian, [s.w], [s.t, s.x])
    assert sp.simplify(d.field_equation.lhs - (eq.lhs - eq.rhs)) == 0


def test_findings(derivation):
    findings = hamilton_findings(derivation)
    claims = [f["claim"] for f in findings]
    assert all(set(f) == {"claim", "printed", "computed", "why"} for f in findings)
    assert any(c.startswith("(2.9)") for c in claims)
    assert any(c.startswith("(2.11)") for c in claims)
    assert "overall sign of (2.12), (2.13), (2.14)" in claims
    assert not any("factor is" in f["why"] for f in findings)  # no sign error


def test_zero_tests_tell_right_from_wrong():
    """sign_factor finds ±1 and nothing else; integrals over one domain merge by linearity."""
    x, L = sp.symbols("x L")
    f = sp.Function("f")(x)
    I = sp.Integral(f, (x, 0, L))
    assert is_identically_zero(sp.Integral(3 * f, (x, 0, L)) - 3 * I)
    assert not is_identically_zero(sp.Integral(3 * f, (x, 0, L)) - 2 * I)
    assert (sign_factor(I, I), sign_factor(I, -I), sign_factor(I, 2 * I)) == (1, -1, None)


def test_integrate_by_parts_is_an_identity():
    x = sp.Symbol("x")
    g = sp.Function("g")
    term = (x**2 + 1) * g(x).diff(x, 2)
    up, low, rem = integrate_by_parts(term, x, 0, 1, [g])
    concrete = sp.Lambda(x, sp.exp(x) * sp.sin(x))
    lhs = sp.integrate(term.replace(g, concrete).doit(), (x, 0, 1))
    rhs = (up - low).replace(g, concrete).doit() \
        + sp.integrate(rem.replace(g, concrete).doit(), (x, 0, 1))
    assert sp.simplify(lhs - rhs) == 0


def test_move_derivatives_off_leaves_no_derivative_on_variation():
    s = beam_symbols()
    res = move_derivatives_off(s.EI * s.w.diff(s.x, 2) * s.dw.diff(s.x, 2),
                               s.x, 0, s.L, [s.dw.func])
    assert len(res.steps) == 3
    assert set(variation_coefficients(res.remaining, [s.dw.func])) == {s.dw}


def test_variation_coefficients_rejects_nonlinear():
    s = beam_symbols()
    with pytest.raises(ValueError):
        variation_coefficients(s.dw**2, [s.dw.func])


def test_first_variation_of_quadratic():
    s = beam_symbols(uniform=True)
    dV = first_variation(s.EI * s.w.diff(s.x, 2) ** 2 / 2, [(s.w, s.dw)], s.eps)
    assert sp.simplify(dV - s.EI * s.w.diff(s.x, 2) * s.dw.diff(s.x, 2)) == 0


def test_unknown_keyword_raises():
    with pytest.raises(TypeError):
        derive_beam_equations(uniform=True, normalise=True)
