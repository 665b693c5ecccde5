"""The documentation site of docs/: every module has its API page; the built pages load
nothing from the network and show their math typeset (MathJax shipped in the build).

The build itself is CI's docs step (``python3 -m sphinx -W --keep-going -b html docs
docs/_build/html``, warnings are errors); .ci/run runs this file again after it, so the
checks of the built site run there.  Without a build they are skipped, with the reason.
"""
from __future__ import annotations

import re
import shutil
import subprocess
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parent.parent
DOCS = REPO / "docs"
API = DOCS / "api"
HTML = DOCS / "_build" / "html"

# the layers above the flat mathematics, as documented (README's Layout: thesis/, claims/,
# report/); claims' chapter modules are the checks, not an API (compare and calibration are
# the helpers they share)
SUBPACKAGE_MODULES = ["thesis", "thesis.printed", "thesis.prose", "claims", "claims.compare",
                      "claims.calibration", "report", "report.mathrender", "report.artifacts"]

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync"]


def _flat_modules() -> list[str]:
    return sorted(p.stem for p in (REPO / "flexsym").glob("*.py")
                  if p.stem not in ("__init__", "__main__"))


def test_every_module_has_an_api_page():
    """One page per flat method module and per listed module of the upper layers."""
    toc = (API / "index.rst").read_text(encoding="utf-8")
    for name in _flat_modules() + SUBPACKAGE_MODULES:
        page = API / f"{name}.rst"
        assert page.is_file(), f"docs/api/{name}.rst is missing (add it and list it in index.rst)"
        assert f".. automodule:: flexsym.{name}\n" in page.read_text(encoding="utf-8")
        assert re.search(rf"^   {re.escape(name)}$", toc, re.M), f"{name} not in api/index.rst"


def test_every_notebook_is_a_docs_page():
    """docs/notebooks is the notebooks/ directory itself, so each notebook is rendered."""
    link = DOCS / "notebooks"
    assert link.resolve() == (REPO / "notebooks").resolve()
    assert "notebooks/*" in (DOCS / "notebooks.md").read_text(encoding="utf-8")


built = pytest.mark.skipif(not (HTML / "index.html").is_file(),
                           reason="docs not built (python3 -m sphinx -W --keep-going -b html "
                                  "docs docs/_build/html; .ci/run builds them before this check)")


@built
def test_built_pages_load_nothing_from_the_network():
    assert (HTML / "_static" / "tex-svg-full.js").is_file()  # MathJax shipped in the build
    pages = sorted(HTML.rglob("*.html"))
    assert len(pages) > 20
    for page in pages:
        text = page.read_text(encoding="utf-8")
        assert not re.search(r"""(src|href)=['"]?https?://""", text), page.relative_to(HTML)


@built
@pytest.mark.skipif(CHROMIUM is None, reason="Chromium is not installed (.ci/run installs it)")
def test_built_notebook_page_shows_typeset_math(tmp_path):
    """Opened with no network, the zero-loci notebook's display math is typeset."""
    from test_report_html import RAW_TEX, _VisibleText

    page = HTML / "notebooks" / "ch3_zero_loci.html"
    dom = subprocess.run([CHROMIUM, *FLAGS, f"--user-data-dir={tmp_path / 'ud'}",
                          "--virtual-time-budget=30000", "--dump-dom", page.as_uri()],
                         capture_output=True, text=True, timeout=180, check=True).stdout
    assert dom.count("<mjx-container") >= 3
    seen = _VisibleText()
    seen.feed(dom)
    raw = [m.group(0) for m in RAW_TEX.finditer("".join(seen.parts))]
    assert not raw, f"raw TeX visible: {raw[:5]}"
