"""Equations for the report: SymPy → LaTeX → SVG with matplotlib's mathtext.

The HTML report must be readable offline and without scripts, so equations are
typeset here, once, into SVG images (glyphs as paths, no fonts needed at view
time) and embedded as data URIs.  mathtext understands a large subset of TeX
but no environments; matrices written as ``\\begin{bmatrix} … \\end{bmatrix}``
(or SymPy's ``\\left[\\begin{matrix} … \\end{matrix}\\right]``), and the
``aligned``, ``gathered``, ``array`` and ``cases`` environments of the printed
equations, are laid out as a CSS grid of typeset cells instead (between
brackets for a matrix, after a brace for cases; no nested tables).

The LaTeX itself comes from :func:`flexsym.latex.tex` (SymPy's printer in the
subscript notation of [Thesis]_), which the claims use below this layer.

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

__all__ = ["tex_error", "tex_to_svg", "html_math", "MathError", "svg_cache", "seed_svg"]


class MathError(ValueError):
    """A LaTeX string that mathtext cannot typeset."""


_MATRIX = re.compile(
    r"\\left\[\s*\\begin\{matrix\}(?P<a>.*?)\\end\{matrix\}\s*\\right\]"
    r"|\\begin\{(?P<env>bmatrix|pmatrix|matrix|aligned|gathered|array|cases)\}(?:\{[^}]*\})?"
    r"(?P<b>.*?)\\end\{(?P=env)\}", re.S)
# how each environment is drawn: brackets for matrices, none for aligned/gathered/array,
# a brace for cases
_STYLE = {"bmatrix": "matrix", "pmatrix": "matrix", "matrix": "matrix", "aligned": "aligned",
          "gathered": "aligned", "array": "aligned", "cases": "cases"}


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


# (math string, font size) -> SVG bytes, filled by tex_to_svg here or by seed_svg with SVGs
# that tex_to_svg made in a worker process (see flexsym.report.prerender)
_SVG: dict[tuple[str, float], bytes] = {}


def tex_to_svg(s: str, fontsize: float = 12.0) -> bytes:
    """SVG (bytes) of the math-mode string ``s``; :class:`MathError` if it cannot be typeset.

    The SVG carries no date, so the same input gives the same bytes; each string is
    typeset once per process (or once in the worker that :func:`seed_svg` got it from).
    """
    key = (s, float(fontsize))
    svg = _SVG.get(key)
    if svg is None:
        svg = _SVG[key] = _typeset(s, fontsize)
    return svg


def _typeset(s: str, fontsize: float = 12.0) -> bytes:
    """:func:`tex_to_svg` without the cache.

    mathtext parses the string while laying the figure out; a string it cannot
    parse raises there, before anything is written, and is reported as
    :class:`MathError` with mathtext's one-line complaint (the same one
    :func:`tex_error` gives).
    """
    from matplotlib.figure import Figure

    fig = Figure(figsize=(0.01, 0.01))
    fig.text(0, 0, f"${s}$", fontsize=fontsize)
    buf = io.BytesIO()
    try:
        fig.savefig(buf, format="svg", bbox_inches="tight", pad_inches=0.02, transparent=True,
                    metadata={"Date": None, "Creator": None})
    except (ValueError, RuntimeError) as exc:
        err = str(exc).strip().splitlines()[0] if str(exc).strip() else type(exc).__name__
        raise MathError(f"mathtext cannot typeset {s[:80]!r}: {err}") from None
    return buf.getvalue()


def svg_cache() -> dict[tuple[str, float], bytes]:
    """A copy of this process's typeset equations, keyed by (math string, font size)."""
    return dict(_SVG)


def seed_svg(svgs: dict[tuple[str, float], bytes]) -> None:
    """Take equations typeset by :func:`tex_to_svg` in another process (same flexsym, same matplotlib)."""
    _SVG.update(svgs)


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
