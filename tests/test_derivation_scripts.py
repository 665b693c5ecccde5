"""Every script in derivations/ runs, passes its own checks and writes its .tex (and PDF)."""
from __future__ import annotations

import importlib.util
from pathlib import Path

import pytest

from flexsym.latex import tex_engine

SCRIPTS = sorted((Path(__file__).resolve().parents[1] / "derivations").glob("ch*.py"))


def _load(path: Path):
    spec = importlib.util.spec_from_file_location(f"_derivation_{path.stem}", path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


# slow step: each script re-derives what the claims derive (about a minute in all); the full
# reproduction (tests/test_claims.py::test_full_reproduce, slow) builds every one of them too
@pytest.mark.slow
@pytest.mark.parametrize("script", SCRIPTS, ids=[s.stem for s in SCRIPTS])
def test_derivation_script(script, tmp_path, capsys):
    mod = _load(script)
    assert (mod.__doc__ or "").strip(), "each derivation opens with a docstring naming its source"
    assert "[Thesis]" in mod.__doc__
    rc = mod.main(["--out", str(tmp_path)])
    assert rc == 0, capsys.readouterr().err
    tex = tmp_path / f"{script.stem}.tex"
    assert tex.is_file() and r"\begin{document}" in tex.read_text(encoding="utf-8")
    if tex_engine() is not None:
        assert tex.with_suffix(".pdf").is_file()
