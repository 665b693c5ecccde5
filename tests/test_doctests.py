"""The doctests of every module of the flexsym package, one test per module.

The modules are found by walking the package (:mod:`pkgutil`), so a new module's
doctests run without being listed here.  Doctests follow the project's conventions:
``ELLIPSIS`` (long or rigorous numbers are shown as ``[31414.3557395711 +/- ...]``)
and ``NORMALIZE_WHITESPACE``.  mpmath's working precision and flint's are global state:
they are reset before and after every docstring, so no docstring depends on another
one's precision, and none leaks into the next test.
"""
from __future__ import annotations

import doctest
import importlib
import io
import pkgutil

import mpmath
import pytest

import flexsym

FLAGS = doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE

# importing these runs a program: they have no doctests to find
NOT_IMPORTABLE = {"flexsym.cli.__main__": "`python -m flexsym.cli` entry point (calls sys.exit)",
                  "flexsym.__main__": "`python -m flexsym` entry point (calls sys.exit)"}

# modules whose doctests fail today (each reason names the failure); xfail_strict is on,
# so a module that is fixed fails here until its entry is removed
XFAIL: dict[str, str] = {}

# modules whose doctests take longer than ~20 s on the 2-core development machine
SLOW: set[str] = set()


def _modules() -> list[str]:
    names = ["flexsym"] + [m.name for m in pkgutil.walk_packages(flexsym.__path__, "flexsym.")]
    return sorted(n for n in names if n not in NOT_IMPORTABLE)


def _param(name: str):
    marks = []
    if name in XFAIL:
        marks.append(pytest.mark.xfail(strict=True, reason=XFAIL[name]))
    if name in SLOW:
        marks.append(pytest.mark.slow)
    return pytest.param(name, marks=marks, id=name)


def _reset_precision() -> None:
    import flint

    mpmath.mp.dps = 15
    flint.ctx.prec = 53


def test_the_walk_finds_the_package():
    names = _modules()
    assert {"flexsym.modes", "flexsym.zeros", "flexsym.claims", "flexsym.claims.ch2",
            "flexsym.thesis.prose", "flexsym.report.mathrender"} <= set(names)
    assert set(XFAIL) <= set(names) and SLOW <= set(names)


@pytest.mark.parametrize("name", [_param(n) for n in _modules()])
def test_module_doctests(name):
    module = importlib.import_module(name)
    runner = doctest.DocTestRunner(optionflags=FLAGS)
    report = io.StringIO()
    for test in doctest.DocTestFinder(exclude_empty=True).find(module, name):
        _reset_precision()
        try:
            runner.run(test, out=report.write)
        finally:
            _reset_precision()
    result = runner.summarize(verbose=False)
    assert result.failed == 0, f"{result.failed} of {result.attempted} examples failed:\n" + \
        report.getvalue()
