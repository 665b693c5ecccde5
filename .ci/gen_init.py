"""Regenerate flexsym/__init__.py's explicit export table from the modules' __all__.

Run ``python3 .ci/gen_init.py`` after changing a method module's ``__all__``
(tests/test_api.py fails until then).
"""
import importlib
import pathlib
import textwrap
MODULES = ['errors', 'polynomials', 'hamilton', 'modes', 'model', 'numerator', 'exact', 'zeros',
           'loci', 'rootlocus', 'leadlag', 'minimax', 'hinf', 'spillover', 'placement', 'plots',
           'structure', 'robust', 'modal', 'fem', 'eigenmodes', 'study', 'family',
           'exact_structure']
import pkgutil, flexsym
SUBMODULES = {x.name for x in pkgutil.iter_modules(flexsym.__path__)}
lines = []
for m in MODULES:
    names = [n for n in importlib.import_module('flexsym.' + m).__all__ if n not in SUBMODULES]
    body = ", ".join(f'"{n}"' for n in names)
    wrapped = textwrap.wrap(body, 90)
    lines.append(f'    "{m}": (\n' + "\n".join("        " + w for w in wrapped) + ",\n    ),")
table = "\n".join(lines)
src = f'''"""flexsym: rebuild, check and extend a dissertation on robust control of flexible structures.

The public API of every method module is importable from the package itself
(``from flexsym import zeros, BeamModel``), lazily: a name's module is imported
on first use, so ``import flexsym`` costs nothing and the command line starts
fast.  :data:`EXPORTS` lists, per module, the names it exports (its
``__all__``, less a name that is also a submodule's, such as the function
``flexsym.zeros.zeros``, since importing the submodule rebinds the name;
``tests/test_api.py`` keeps the two in step).  The layers above the
methods are sub-packages: :mod:`flexsym.thesis` (the dissertation's text and
printed data), :mod:`flexsym.claims`, :mod:`flexsym.report`, :mod:`flexsym.cli`.
See README.md for a tour.
"""
from __future__ import annotations

import importlib

__version__ = "0.1.0"

EXPORTS: dict[str, tuple[str, ...]] = {{
{table}
}}
"""Public names of each method module (``flexsym.<module>``), exported by the package."""

_WHERE = {{name: mod for mod, names in EXPORTS.items() for name in names}}

__all__ = sorted(_WHERE)


def __getattr__(name: str):
    mod = _WHERE.get(name)
    if mod is None:
        raise AttributeError(f"module 'flexsym' has no attribute {{name!r}}")
    value = getattr(importlib.import_module(f"flexsym.{{mod}}"), name)
    globals()[name] = value  # cache: later lookups bypass __getattr__
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(__all__))
'''
(pathlib.Path(__file__).resolve().parents[1] / 'flexsym' / '__init__.py').write_text(src)
