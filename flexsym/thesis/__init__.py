"""The dissertation itself: its text, its numbered equations, its printed data, its beam.

:mod:`flexsym.thesis.printed` holds the printed plants, compensators and
tables (typed once); :mod:`flexsym.thesis.prose` the ledger of the numerical
statements of the running text; :func:`beam_3ft` the 3 ft beam calibrated
from Example 3.3.  Nothing in the methods below this package depends on it.

The OCR'd text of [Thesis]_ is Markdown with LaTeX; a display equation is a
``$$ … $$`` block ending in ``\\quad (3.24)`` or carrying ``\\tag{2.42}``.  The
report shows, beside each claim, the equations its ``source`` cites, exactly
as printed (OCR errors included: they are what the reader of the thesis sees).

References
----------
.. [Thesis] ``shared/seeds/000_42def49a44f32580.txt``.
"""
from __future__ import annotations

import functools
import re
from pathlib import Path

__all__ = ["THESIS", "available", "numbered_equations", "cited_equations", "beam_3ft",
           "structure_3ft"]

THESIS = Path(__file__).resolve().parents[3] / "shared" / "seeds" / "000_42def49a44f32580.txt"
"""Where a source checkout keeps the text (``../shared/seeds`` beside the project)."""

_BLOCK = re.compile(r"\$\$(.*?)\$\$", re.S)
_NUMBER = re.compile(r"\\quad\s*\((\d+\.\d+)\)\s*$|\\tag\{(\d+\.\d+)\}")
_CITE = re.compile(r"\((\d+)\.(\d+)\)(?:\s*[–-]\s*\((\d+)\.(\d+)\))?")


def available() -> bool:
    """Whether the dissertation's text is present."""
    return THESIS.is_file()


@functools.lru_cache(maxsize=None)
def numbered_equations() -> dict[str, str]:
    """``{"3.24": TeX, …}``: every numbered display equation of the text, number removed.

    Empty when the text is not available.  A number printed twice keeps its
    first equation.
    """
    if not available():
        return {}
    out: dict[str, str] = {}
    for block in _BLOCK.findall(THESIS.read_text(encoding="utf-8")):
        m = _NUMBER.search(block.strip())
        if m:
            out.setdefault(m.group(1) or m.group(2), _NUMBER.sub("", block.strip()).strip())
    return out


def cited_equations(text: str) -> list[str]:
    """Equation numbers cited in ``text``, ranges expanded, in order: "(2.10)–(2.12)" → 2.10, 2.11, 2.12.

    Examples
    --------
    >>> cited_equations("§2.1.1, eqs. (2.16)–(2.18) and (3.8)")
    ['2.16', '2.17', '2.18', '3.8']
    """
    out: list[str] = []
    for m in _CITE.finditer(text):
        ch, first = int(m.group(1)), int(m.group(2))
        last = int(m.group(4)) if m.group(3) and int(m.group(3)) == ch else first
        for k in range(first, max(first, last) + 1):
            key = f"{ch}.{k}"
            if key not in out:
                out.append(key)
    return out


@functools.lru_cache(maxsize=None)
def beam_3ft():
    """The 3 ft aluminium beam of Examples 3.1, 3.3, 3.5 and §4.2 of [Thesis]_.

    Its physical data are not printed.  It is calibrated from the reduced
    model of Example 3.3, P_4 = 0.0121 (s² + 6.67)/(s²(s² + 17.24))
    (:data:`flexsym.thesis.printed.P4_EXAMPLE_3_3`), with
    :meth:`flexsym.model.Beam.from_reduced_model`: ω_1² = 6.67 s⁻² and
    ρL = 1/(0.0121(1 − Φ_1²)).  Length unit: ft; time: s; the force and
    output units are those of P_4 (not stated in the dissertation).  The
    printed pole 17.24 is then a prediction (17.2385…), an independent check
    of the calibration (claim ``ch2.beam_3ft``).

    Returns
    -------
    flexsym.model.Beam
    """
    from ..model import Beam
    from .printed import BEAM_LENGTH_FT, P4_EXAMPLE_3_3

    return Beam.from_reduced_model(BEAM_LENGTH_FT, P4_EXAMPLE_3_3.gain, P4_EXAMPLE_3_3.zero_sq,
                                   name="3 ft aluminium beam", unit="ft")


def structure_3ft():
    """The 3 ft beam of :func:`beam_3ft` as a :class:`flexsym.structure.Structure`.

    Fig. 2.1 of [Thesis]_: one uniform segment (the calibrated EI and ρ), a translating
    base of mass M = 0 driven by a force (slope clamped), a free tip.  Its *natural*
    modes (:func:`flexsym.eigenmodes.natural_modes`) are the sliding–free ones; the
    dissertation's n-mode model instead expands in the clamped–free basis (2.16)–(2.18)
    (assumed modes, :class:`flexsym.model.BeamModel`).  The command line's preset
    ``thesis-3ft``.

    Returns
    -------
    flexsym.structure.Structure

    Examples
    --------
    >>> s = structure_3ft()
    >>> b = beam_3ft()
    >>> (s.length, s.segments[0].EI, s.segments[0].rho) == (b.length, b.EI, b.rho)
    True
    >>> s.base.kind, s.base.mass, s.tip.kind, s.unit
    ('translating', 0.0, 'free', 'ft')
    """
    from ..structure import End, Segment, Structure

    b = beam_3ft()
    return Structure((Segment(b.length, b.EI, b.rho),), End("translating"), End("free"),
                     name=b.name, unit=b.unit)
