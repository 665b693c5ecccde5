"""Equations for the report: SymPy → LaTeX → SVG with matplotlib's mathtext.

The HTML report must be readable offline and without scripts, so equations are
typeset here, once, into SVG images (glyphs as paths, no fonts needed at view
time) and embedded as data URIs.  mathtext understands a large subset of TeX
but no environments; matrices written as ``\\begin{bmatrix} … \\end{bmatrix}``
(or SymPy's ``\\left[\\begin{matrix} … \\end{matrix}\\right]``), and the
``aligned``, ``gathered``, ``array`` and ``cases`` environments of the printed
equations, are laid out as a CSS grid of typeset cells instead (between
brackets for a matrix, after a brace for cases; no nested tables).

:func:`display_form` rewrites derivatives of undefined functions in the compact
subscript notation of [Thesis]_ (``w_xx(t, L)`` rather than
``∂²w/∂x²|_{x=L}``), which is what makes SymPy's output comparable at a glance
with the printed equations.

References
----------
.. [Thesis] ``shared/seeds/000_42def49a44f32580.txt``.
"""
from __future__ import annotations

import base64
import html
import io
import re
from functools import lru_cache

import sympy as sp
from sympy.core.function import AppliedUndef

from .latex import _math_unicode, _Printer

__all__ = ["display_form", "tex", "tex_error", "tex_to_svg", "html_math", "MathError"]


class MathError(ValueError):
    """A LaTeX string that mathtext cannot typeset."""


def _subscript(counts) -> str:
    """``((x, 2), (t, 1))`` → ``"xxt"``: the variables of a derivative as a subscript."""
    return "".join(str(v) * int(n) for v, n in counts)


def _subscripted(f: AppliedUndef, counts, args) -> sp.Expr:
    return sp.Function(f"{f.func.__name__}_{{{_subscript(counts)}}}")(*args)


def display_form(expr: sp.Basic) -> sp.Basic:
    """``expr`` with derivatives of undefined functions written as subscripts.

    ``Derivative(w(t, x), (x, 2))`` becomes ``w_{xx}(t, x)`` and
    ``Subs(Derivative(w(t, x), (x, 3)), x, L)`` becomes ``w_{xxx}(t, L)``;
    everything else is left alone.  The result is for display only (the new
    functions are unrelated symbols to SymPy).

    Examples
    --------
    >>> t, x, L = sp.symbols("t x L")
    >>> w = sp.Function("w")(t, x)
    >>> display_form(sp.Subs(w.diff(x, 2), x, L))
    w_{xx}(t, L)
    """
    def subs_rule(e):
        if isinstance(e, sp.Subs) and isinstance(e.expr, sp.Derivative) and isinstance(
                e.expr.expr, AppliedUndef):
            d = e.expr
            mapping = dict(zip(e.variables, e.point))
            args = [a.xreplace(mapping) for a in d.expr.args]
            return _subscripted(d.expr, d.variable_count, args)
        if isinstance(e, sp.Subs) and isinstance(e.expr, AppliedUndef):
            return e.expr.xreplace(dict(zip(e.variables, e.point)))
        return None

    def deriv_rule(e):
        if isinstance(e, sp.Derivative) and isinstance(e.expr, AppliedUndef):
            return _subscripted(e.expr, e.variable_count, e.expr.args)
        return None

    expr = expr.replace(lambda e: subs_rule(e) is not None, subs_rule)
    return expr.replace(lambda e: deriv_rule(e) is not None, deriv_rule)


_MATRIX = re.compile(
    r"\\left\[\s*\\begin\{matrix\}(?P<a>.*?)\\end\{matrix\}\s*\\right\]"
    r"|\\begin\{(?P<env>bmatrix|pmatrix|matrix|aligned|gathered|array|cases)\}(?:\{[^}]*\})?"
    r"(?P<b>.*?)\\end\{(?P=env)\}", re.S)
# how each environment is drawn: brackets for matrices, none for aligned/gathered/array,
# a brace for cases
_STYLE = {"bmatrix": "matrix", "pmatrix": "matrix", "matrix": "matrix", "aligned": "aligned",
          "gathered": "aligned", "array": "aligned", "cases": "cases"}


def tex(obj, *, compact: bool = True) -> str:
    """LaTeX of a SymPy object (or an ``Eq``/list of them) that mathtext can typeset.

    Parameters
    ----------
    obj : sympy object, or a list/tuple of them (joined by ``,\\;``)
    compact : bool
        Apply :func:`display_form` first.
    """
    if isinstance(obj, (list, tuple)):
        return r",\quad ".join(tex(o, compact=compact) for o in obj)
    obj = sp.sympify(obj)
    if compact:
        obj = display_form(obj)
    return _math_unicode(_DisplayPrinter().doprint(obj)).replace(r"\limits", "")


class _DisplayPrinter(_Printer):
    """Derivatives of products and sums as ``(EI w_{xx})_{xx}``, as [Thesis]_ writes them."""

    def _print_Derivative(self, expr):
        if isinstance(expr.expr, (sp.Add, sp.Mul)):
            return r"\left(%s\right)_{%s}" % (self._print(expr.expr),
                                               _subscript(expr.variable_count))
        return super()._print_Derivative(expr)


@lru_cache(maxsize=None)
def _parser():
    from matplotlib.mathtext import MathTextParser

    return MathTextParser("path")


def _parse_error(s: str, fontsize: float = 12.0) -> str | None:
    """mathtext's one-line complaint about the math-mode string ``s``, or None."""
    from matplotlib.font_manager import FontProperties

    try:
        _parser().parse(f"${s}$", 72, FontProperties(size=fontsize))
    except (ValueError, RuntimeError) as exc:
        return str(exc).strip().splitlines()[0]
    return None


def tex_error(s: str) -> str | None:
    """Why mathtext cannot typeset ``s`` (one line), or None if it can."""
    for piece in _pieces(s):
        for c in ([c for row in piece for c in row] if isinstance(piece, _Grid) else [piece]):
            err = _parse_error(c) if c.strip() else None
            if err is not None:
                return err + f" in {c[:60]!r}"
    return None


class _Grid(list):
    """Rows of cell strings of an environment, with the style it is drawn in."""

    style = "matrix"


def _pieces(s: str) -> list:
    """Split ``s`` into math strings and grids (:class:`_Grid`: rows of cell strings)."""
    s = s.replace("$", " ")  # stray inline-math delimiters of OCR'd text
    out, pos = [], 0
    for m in _MATRIX.finditer(s):
        out.append(s[pos:m.start()])
        body = m.group("a") if m.group("a") is not None else m.group("b")
        grid = _Grid([c.strip() for c in row.split("&")]
                     for row in re.split(r"\\\\", body) if row.strip())
        grid.style = _STYLE.get(m.group("env") or "matrix", "matrix")
        out.append(grid)
        pos = m.end()
    out.append(s[pos:])
    return out


@lru_cache(maxsize=4096)
def tex_to_svg(s: str, fontsize: float = 12.0) -> bytes:
    """SVG (bytes) of the math-mode string ``s``; :class:`MathError` if it cannot be typeset.

    The SVG carries no date, so the same input gives the same bytes.
    """
    from matplotlib.figure import Figure

    err = _parse_error(s, fontsize)
    if err is not None:
        raise MathError(f"mathtext cannot typeset {s[:80]!r}: {err}")
    fig = Figure(figsize=(0.01, 0.01))
    fig.text(0, 0, f"${s}$", fontsize=fontsize)
    buf = io.BytesIO()
    fig.savefig(buf, format="svg", bbox_inches="tight", pad_inches=0.02, transparent=True,
                metadata={"Date": None, "Creator": None})
    return buf.getvalue()


def _img(s: str) -> str:
    data = base64.b64encode(tex_to_svg(s)).decode("ascii")
    return (f"<img class='eq' alt='{html.escape(s, quote=True)}' "
            f"src='data:image/svg+xml;base64,{data}'>")


def html_math(s: str) -> str:
    """HTML for the LaTeX string ``s``: typeset SVG images, matrices as bracketed grids.

    A string mathtext cannot typeset is shown as its TeX source in
    ``<code class="tex-fallback">`` (the report test requires there be none).
    """
    if not s:
        return ""
    parts = []
    try:  # each cell is parsed once, by tex_to_svg
        for piece in _pieces(s):
            if isinstance(piece, _Grid):
                ncol = max(len(row) for row in piece)
                cells = "".join(f"<span>{_img(c) if c else ''}</span>"
                                for row in piece for c in row + [""] * (ncol - len(row)))
                parts.append(f"<span class='{piece.style}'><span class='grid' style="
                             f"'grid-template-columns:repeat({ncol},auto)'>{cells}</span></span>")
            elif piece.strip():
                parts.append(_img(piece.strip()))
    except MathError:
        return f"<code class='tex-fallback'>{html.escape(s)}</code>"
    return "<span class='math'>" + "".join(parts) + "</span>"
