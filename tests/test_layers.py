"""The package's layers point one way: no module imports from a layer above its own.

From the bottom: the shared base (exceptions, validation, polynomials, LaTeX
printing), the methods (flat modules, as python-control keeps them), the
plots, the dissertation (``thesis/``: its text and printed data), the claims,
the report and the command line.  Every import is checked, also those inside
functions (a lazy import is still a dependency).  ``flexsym/__init__.py`` is
the public face and may name any method module.
"""
from __future__ import annotations

import ast
from pathlib import Path

import pytest

PKG = Path(__file__).resolve().parents[1] / "flexsym"

LAYERS = (
    ("base", {"errors", "_validate", "polynomials", "latex"}),
    ("methods", None),  # every other top-level module
    ("plots", {"plots"}),
    ("thesis", {"thesis"}),
    ("claims", {"claims"}),
    ("report", {"report"}),
    ("cli", {"cli", "__main__"}),  # flexsym/__main__.py: ``python -m flexsym``
)


def _layer(top: str) -> int:
    for k, (_name, members) in enumerate(LAYERS):
        if members is not None and top in members:
            return k
    return 1


def _modules():
    for path in sorted(PKG.rglob("*.py")):
        rel = path.relative_to(PKG).with_suffix("")
        parts = list(rel.parts)
        if parts[-1] == "__init__":
            parts = parts[:-1]
        yield path, parts


def _imports(path: Path, parts: list[str]):
    """Top-level flexsym modules imported by ``path`` (absolute or relative, any depth)."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    is_pkg = path.name == "__init__.py"
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for a in node.names:
                if a.name.startswith("flexsym."):
                    yield a.name.split(".")[1], node.lineno
        elif isinstance(node, ast.ImportFrom):
            if node.level == 0:
                mod = node.module or ""
                if mod == "flexsym":
                    for a in node.names:
                        yield a.name, node.lineno
                elif mod.startswith("flexsym."):
                    yield mod.split(".")[1], node.lineno
                continue
            base = parts if is_pkg else parts[:-1]
            up = node.level - 1
            anchor = base[: len(base) - up] if up else base
            target = anchor + (node.module.split(".") if node.module else [])
            if target:
                yield target[0], node.lineno
            else:  # from . import x at the package root
                for a in node.names:
                    yield a.name, node.lineno


CASES = [(p, parts) for p, parts in _modules() if parts]


@pytest.mark.parametrize("path,parts", CASES, ids=[".".join(p) for _, p in CASES])
def test_no_upward_import(path, parts):
    own = _layer(parts[0])
    bad = [(top, line) for top, line in _imports(path, parts)
           if top != parts[0] and _layer(top) > own]
    assert not bad, (f"{path.relative_to(PKG.parent)} (layer {LAYERS[own][0]}) imports from "
                     + ", ".join(f"{t} (layer {LAYERS[_layer(t)][0]}, line {ln})" for t, ln in bad))


def test_the_checker_sees_relative_and_lazy_imports(tmp_path):
    """The checker itself: a lazy relative import two levels up is found."""
    pkg = tmp_path / "flexsym" / "claims"
    pkg.mkdir(parents=True)
    f = pkg / "x.py"
    f.write_text("def f():\n    from ..report import write_report\n    from . import y\n")
    found = {t for t, _ in _imports(f, ["claims", "x"])}
    assert found == {"report", "claims"}
