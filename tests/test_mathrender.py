"""Equations of the report: SymPy → LaTeX (mathtext subset) → SVG."""
from __future__ import annotations

import base64
import re
import xml.etree.ElementTree as ET

import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

from flexsym import thesis
from flexsym.latex import display_form, tex
from flexsym.report.mathrender import MathError, _typeset, html_math, tex_error, tex_to_svg

t, x, L = sp.symbols("t x L")
w = sp.Function("w")(t, x)
EI = sp.Function("EI")(x)


def test_display_form_writes_derivatives_as_subscripts():
    assert display_form(sp.Subs(w.diff(x, 3), x, L)) == sp.Function("w_{xxx}")(t, L)
    assert display_form(w.diff(t, 2)) == sp.Function("w_{tt}")(t, x)
    # a derivative of a product is kept (printed as (EI w_xx)_xx)
    held = sp.Derivative(EI * w.diff(x, 2), (x, 2))
    assert isinstance(display_form(held), sp.Derivative)
    assert tex(held) == (
        r"\left(\operatorname{EI}{\left(x \right)} w_{xx}{\left(t,x \right)}\right)_{xx}")


def test_svg_is_valid_deterministic_and_sized():
    a = tex_to_svg(r"\frac{\partial J_i}{\partial u} = 2 G^{T} G u")
    b = _typeset(r"\frac{\partial J_i}{\partial u} = 2 G^{T} G u")  # uncached
    assert a == b  # no date or random ids in the file
    root = ET.fromstring(a)
    assert root.tag.endswith("svg")
    assert float(re.sub("pt$", "", root.get("width"))) > 20
    assert b"<text" not in a  # glyphs are paths: no font needed to view it


def test_untypesettable_tex_is_reported_and_falls_back_visibly():
    bad = r"\begin{tikzpicture} a \end{tikzpicture}"
    assert tex_error(bad) is not None
    with pytest.raises(MathError, match="cannot typeset"):
        tex_to_svg(bad)
    assert "tex-fallback" in html_math(bad)
    assert html_math("") == ""


def test_matrices_become_bracketed_grids_of_typeset_entries():
    s = "M = " + tex(sp.Matrix([[1, sp.Symbol("Phi_1")], [sp.Symbol("Phi_1"), 1]]))
    h = html_math(s)
    assert "repeat(2,auto)" in h and "class='matrix'" in h and "tex-fallback" not in h
    assert "<table" not in h  # the report's tables stay flat
    # each cell is its own image whose alt text is the entry's TeX
    assert h.count("<img class='eq'") == 5
    first = re.search(r"src='data:image/svg\+xml;base64,([^']+)'", h).group(1)
    ET.fromstring(base64.b64decode(first))


_atoms = st.sampled_from([t, x, L, sp.Symbol("omega_1"), sp.Symbol("Phi_2"), sp.pi, sp.Integer(3),
                          sp.Rational(1, 3), w, EI, sp.Function("z")(t)])


def _combine(children):
    def build(kind, a, b):
        if kind == "add":
            return a + b
        if kind == "mul":
            return a * b
        if kind == "pow":
            return a ** 2
        if kind == "div":
            return a / (b + 1)
        if kind == "trig":
            return sp.cos(a) * sp.cosh(b)
        if kind == "sqrt":
            return sp.sqrt(a + 2)
        if kind == "dx":
            return sp.Derivative(a, x, 2) if a.has(x) else a
        if kind == "subs":
            return sp.Subs(sp.Derivative(w, x, 2), x, L) * a
        return sp.Integral(a, (x, 0, L))

    kinds = st.sampled_from(["add", "mul", "pow", "div", "trig", "sqrt", "dx", "subs", "int"])
    return st.builds(build, kinds, children, children)


@settings(max_examples=60, deadline=None)
@given(st.recursive(_atoms, _combine, max_leaves=8).flatmap(
    lambda a: st.one_of(st.just(a), st.builds(lambda b: sp.Eq(a, b, evaluate=False), _atoms))))
def test_sympy_output_stays_within_mathtext(expr):
    """Whatever the claims derive, the printer's LaTeX is typeset (no fallback in the report)."""
    s = tex(expr)
    assert tex_error(s) is None, s


def test_environments_of_the_printed_equations_become_grids():
    h = html_math(r"\begin{aligned} \dot x &= A x + B u \\ y &= C x \end{aligned}")
    assert "class='aligned'" in h and "repeat(2,auto)" in h and h.count("<img class='eq'") == 4
    h = html_math(r"f = \begin{cases} 1 & x > 0 \\ 0 & x \leq 0 \end{cases}")
    assert "class='cases'" in h and "tex-fallback" not in h


@pytest.mark.skipif(not thesis.available(), reason="the dissertation text is not beside the checkout")
def test_every_numbered_equation_of_the_text_is_typeset():
    eqs = thesis.numbered_equations()
    assert len(eqs) >= 90 and {"2.18", "3.24", "4.11"} <= set(eqs)
    assert {n: tex_error(s) for n, s in eqs.items() if tex_error(s)} == {}


def test_cited_equation_ranges_are_expanded():
    assert thesis.cited_equations("§2.1.1, eqs. (2.5)–(2.8), (3.8) and (3.8)") == [
        "2.5", "2.6", "2.7", "2.8", "3.8"]
    assert thesis.cited_equations("Table 3.1, §3.2") == []
