"""The package's public API: flexsym.EXPORTS mirrors every method module's __all__, lazily.

Every flat module of the package except the private ones (``_validate``) and
the presentation helper ``latex`` is a method module whose ``__all__`` is the
public API; ``flexsym`` exports each name, importing its module only on first
use (so ``import flexsym`` does not import SymPy: the command line starts fast).
"""
from __future__ import annotations

import importlib
import pkgutil
import subprocess
import sys

import pytest

import flexsym

SUBMODULES = {m.name for m in pkgutil.iter_modules(flexsym.__path__)}
FLAT = sorted(m.name for m in pkgutil.iter_modules(flexsym.__path__)
              if not m.ispkg and not m.name.startswith("_") and m.name != "latex")


def test_every_method_module_is_exported():
    assert sorted(flexsym.EXPORTS) == FLAT, "add the module to .ci/gen_init.py and run it"


@pytest.mark.parametrize("mod", FLAT)
def test_exports_equal_the_module_all(mod):
    """A name that is also a submodule (the function zeros.zeros) stays in its module only:
    importing flexsym.zeros binds the package attribute to the module."""
    module = importlib.import_module(f"flexsym.{mod}")
    public = tuple(n for n in module.__all__ if n not in SUBMODULES)
    assert public == flexsym.EXPORTS[mod], "run python3 .ci/gen_init.py"
    for name in public:
        assert getattr(flexsym, name) is getattr(module, name)


def test_no_name_is_exported_twice():
    names = [n for v in flexsym.EXPORTS.values() for n in v]
    assert len(names) == len(set(names)) == len(flexsym.__all__)


def test_unknown_attribute_raises():
    with pytest.raises(AttributeError, match="no attribute 'not_a_function'"):
        flexsym.not_a_function  # noqa: B018


def test_import_is_lazy():
    code = "import sys, flexsym; print('sympy' in sys.modules, 'flexsym.zeros' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.split() == ["False", "False"]


_HEAVY = ("sympy", "matplotlib", "scipy", "slycot", "control")


def _imported(code: str, names: tuple[str, ...] = _HEAVY) -> set[str]:
    """Which of ``names`` (default: the heavy optional libraries) are in sys.modules after
    running ``code`` in a fresh interpreter."""
    probe = (f"{code}\nimport sys\n"
             f"print(*sorted(m for m in {names!r} if m in sys.modules))")
    out = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, check=True)
    return set(out.stdout.split())


@pytest.mark.parametrize("code", [
    "import flexsym.cli; flexsym.cli._parser()",
    ("from flexsym.modes import kL, mode_shape, mode_constants, sigma, Phi\n"
     "kL(7, 30); mode_shape(40, [0.0, 0.5, 1.0]); mode_constants(1, 50, 20); sigma(3); Phi(2)"),
    "from flexsym.thesis import beam_3ft; from flexsym.zeros import zeros; zeros(beam_3ft(), 5, 1.5)",
], ids=["cli-parser", "modes-numerics", "zeros"])
def test_numerics_and_cli_start_without_sympy(code):
    """The command line builds its parser, and the numerics of modes and zeros run, without
    importing SymPy, matplotlib, SciPy, slycot or python-control (start-up time)."""
    assert _imported(code) == set()


def test_the_import_probe_can_fail():
    assert _imported("import sympy") == {"sympy"}


_COMPUTE_LIBRARIES = ("scipy", "control", "flint", "dask", "pyarrow", "sympy", "matplotlib",
                      "tqdm")


def test_the_cli_parser_imports_no_computing_library():
    """The full parser (every subcommand's options and --help) is built without importing a
    library any subcommand computes with: each subcommand imports them when it runs."""
    assert _imported("import flexsym.cli; flexsym.cli._parser()", _COMPUTE_LIBRARIES) == set()


def test_a_subcommand_imports_only_its_own_cli_module():
    """``flexsym modes …`` registers the modes subcommand alone (its --structure option comes
    from flexsym.cli.structure), and its run needs neither NumPy nor a progress bar."""
    from flexsym.cli import SUBCOMMANDS

    names = tuple(f"flexsym.cli.{n}" for n in SUBCOMMANDS) + ("numpy", "tqdm")
    code = ("import contextlib, io, flexsym.cli\n"
            "with contextlib.redirect_stdout(io.StringIO()):\n"
            "    assert flexsym.cli.main(['modes', '--count', '5']) == 0")
    assert _imported(code, names) == {"flexsym.cli.modes", "flexsym.cli.structure"}
    assert _imported(code + "\nimport numpy", names) >= {"numpy"}  # the probe sees numpy
