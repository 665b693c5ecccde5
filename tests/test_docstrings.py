"""numpydoc sections of the public functions: Parameters, Returns, Examples.

Modelled on python-control's ``control/tests/docstrings_test.py``: every function
named in a module's ``__all__`` documents each argument of its signature (and no
argument it does not have) in a numpydoc ``Parameters`` section, says what it gives
back in ``Returns``, and has an ``Examples`` section with a doctest.  The doctests
themselves run in ``tests/test_doctests.py``; STYLE.md asks that they check the
mathematics (substitute a result back, compare with an independent computation),
which a reviewer judges and this test cannot.

Add a module to ``MODULES`` once its docstrings are complete.
"""
from __future__ import annotations

import importlib
import inspect
import re

import pytest

MODULES = [
    "flexsym.spillover",
    "flexsym.exact_structure",
    "flexsym.polynomials",
    "flexsym.placement",
    "flexsym.minimax",
    "flexsym.loci",
    "flexsym.leadlag",
    "flexsym.rootlocus",
    "flexsym.study",
    "flexsym.family",
]

_HEADER_RULE = re.compile(r"-{3,}")
# one entry of a Parameters section: "name : type", "a, b : type", "*ps : type" or "name"
_ENTRY = re.compile(r"(?P<names>\*{0,2}\w+(?:\s*,\s*\*{0,2}\w+)*)\s*(?::.*)?")


def _public_functions(modname: str) -> list[tuple[str, str]]:
    mod = importlib.import_module(modname)
    return [(modname, name) for name in mod.__all__
            if inspect.isfunction(getattr(mod, name))]


CASES = [case for m in MODULES for case in _public_functions(m)]


def sections(doc: str) -> dict[str, list[str]]:
    """numpydoc sections of a cleaned docstring: title -> its lines (underline excluded)."""
    lines = inspect.cleandoc(doc).splitlines()
    out: dict[str, list[str]] = {}
    current = None
    i = 0
    while i < len(lines):
        line = lines[i]
        nxt = lines[i + 1].strip() if i + 1 < len(lines) else ""
        if line.strip() and _HEADER_RULE.fullmatch(nxt) and len(nxt) == len(line.strip()):
            current = line.strip()
            out[current] = []
            i += 2
            continue
        if current is not None:
            out[current].append(line)
        i += 1
    return out


def documented_parameters(section: list[str]) -> list[str]:
    """Names in a Parameters section (entries start in column 0; descriptions are indented)."""
    names = []
    for line in section:
        if not line.strip() or line[0].isspace():
            continue
        m = _ENTRY.fullmatch(line.strip())
        assert m, f"not a numpydoc parameter line: {line!r}"
        names += [n.strip() for n in m.group("names").split(",")]
    return names


def signature_parameters(func) -> list[str]:
    out = []
    for name, par in inspect.signature(func).parameters.items():
        if name in ("self", "cls"):
            continue
        prefix = {inspect.Parameter.VAR_POSITIONAL: "*",
                  inspect.Parameter.VAR_KEYWORD: "**"}.get(par.kind, "")
        out.append(prefix + name)
    return out


def test_sections_parser():
    """The parser reads numpydoc as numpydoc writes it."""
    doc = """Summary.

    Parameters
    ----------
    a, b : array_like
        Two things.
    *ps : float
    tol

    Returns
    -------
    float
        The answer.

    Examples
    --------
    >>> 1 + 1
    2
    """
    s = sections(doc)
    assert list(s) == ["Parameters", "Returns", "Examples"]
    assert documented_parameters(s["Parameters"]) == ["a", "b", "*ps", "tol"]
    assert signature_parameters(lambda a, b, *ps, tol=1, **kw: 0) == \
        ["a", "b", "*ps", "tol", "**kw"]


@pytest.mark.parametrize("modname, name", CASES, ids=[f"{m}.{n}" for m, n in CASES])
def test_numpydoc_sections(modname, name):
    func = getattr(importlib.import_module(modname), name)
    doc = inspect.getdoc(func)
    assert doc, f"{modname}.{name} has no docstring"
    s = sections(doc)
    expected = signature_parameters(func)
    if expected:
        assert "Parameters" in s, f"{modname}.{name}: no Parameters section"
        documented = documented_parameters(s["Parameters"])
        plain = [p.lstrip("*") for p in documented]
        missing = [p for p in expected if p not in documented and p.lstrip("*") not in plain]
        assert not missing, f"{modname}.{name}: parameters not documented: {missing}"
        extra = [p for p in plain if p not in [q.lstrip("*") for q in expected]]
        assert not extra, f"{modname}.{name}: documented but not in the signature: {extra}"
    assert "Returns" in s or "Yields" in s, f"{modname}.{name}: no Returns section"
    assert any(line.strip() for line in s.get("Returns", s.get("Yields", []))), \
        f"{modname}.{name}: empty Returns section"
    assert "Examples" in s, f"{modname}.{name}: no Examples section"
    assert any(line.lstrip().startswith(">>> ") for line in s["Examples"]), \
        f"{modname}.{name}: the Examples section has no doctest"
