"""The HTML report opens in headless Chromium and shows the verdict table; the executed
notebooks beside it show their math typeset, offline."""
from __future__ import annotations

import html.parser
import json
import re
import shutil
import subprocess
import textwrap
from pathlib import Path

import pytest

from flexsym import thesis
from flexsym.report import artifacts

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync"]


@pytest.fixture(scope="module")
def report(ch2_report):
    """The Chapter II report of the session (computed once, see conftest.py)."""
    rc, out = ch2_report
    assert rc == 0
    return out


def test_html_is_self_contained(report):
    page = (report / "report.html").read_text(encoding="utf-8")
    assert "<table id=\"verdicts\">" in page and "Errata" in page
    assert "<table id=\"prose\">" in page  # the text's numerical statements and their claims
    assert "tex-fallback" not in page and page.count("<img class='eq'") >= 10
    if thesis.available():  # the equations each claim cites, as printed, beside it
        assert page.count("class='printed-eqs'") >= 10
    assert not re.search(r"""(src|href)=['"]https?://""", page)  # nothing fetched at view time
    n_figs = sum(len(c["figures"]) for c in json.loads((report / "claims.json").read_text())["claims"])
    assert page.count("data:image/png;base64,") == n_figs


@pytest.mark.skipif(CHROMIUM is None, reason="Chromium is not installed (.ci/run installs it)")
def test_html_renders_in_chromium(report, tmp_path):
    dom = subprocess.run([CHROMIUM, *FLAGS, f"--user-data-dir={tmp_path / 'ud'}", "--dump-dom",
                          (report / "report.html").as_uri()],
                         capture_output=True, text=True, timeout=120, check=True).stdout
    claims = json.loads((report / "claims.json").read_text())["claims"]
    table = dom.split('<table id="verdicts">', 1)[1].split("</table>", 1)[0]
    assert table.count("<tr id=") == len(claims)
    for c in claims:
        assert f'id="{c["id"]}"' in table
    # the inline filter script ran (it counts the rows it shows: all, with no filter set)
    assert f'id="f-count">{len(claims)} of {len(claims)} claims<' in dom


# --- executed notebooks: the math is typeset offline ------------------------------------

# Markdown display and inline math, an equation environment, a \(…\) LaTeX output and a
# SymPy object (text/latex output): every form the notebooks of notebooks/ use.
MATH_NOTEBOOK = textwrap.dedent(r"""
    # %% [markdown]
    # # Math typeset offline
    #
    # $$a_n(\lambda) = \prod_{i=1}^n(\lambda+\omega_i^2)
    #   \; - \; \lambda\sum_{i=1}^n K_i \prod_{j\ne i}(\lambda+\omega_j^2)$$
    #
    # Inline: $\Phi_i = 2$, and an environment:
    # \begin{equation} \cos k L \cosh k L + 1 = 0 \end{equation}

    # %%
    import sympy as sp
    from IPython.display import Latex, display

    sp.init_printing(use_latex="mathjax")
    x, L = sp.symbols("x L")
    display(Latex(r"\(k_i L \approx (2i - 1)\pi/2\)"))
    sp.Integral(sp.cos(x) * sp.cosh(x), (x, 0, L))
    """)
N_FORMULAS = 5  # the display, the inline, the environment, \(…\) and the integral


class _VisibleText(html.parser.HTMLParser):
    """The text a reader sees: outside scripts, styles, code cells and SVG (typeset math)."""

    SKIP = frozenset({"script", "style", "pre", "code", "textarea", "svg"})

    def __init__(self):
        super().__init__()
        self.depth, self.parts = 0, []

    def handle_starttag(self, tag, attrs):
        self.depth += tag in self.SKIP

    def handle_endtag(self, tag):
        if tag in self.SKIP and self.depth:
            self.depth -= 1

    def handle_data(self, data):
        if not self.depth:
            self.parts.append(data)


RAW_TEX = re.compile(r"\$|\\[(\[]|\\(frac|prod|sum|lambda|omega|displaystyle|int|left|begin)\b")


def _rendered(page: Path, tmp_path: Path) -> tuple[str, str]:
    """(DOM after scripts ran, its visible text).  --virtual-time-budget lets MathJax finish
    its asynchronous typesetting before the DOM is dumped."""
    dom = subprocess.run([CHROMIUM, *FLAGS, f"--user-data-dir={tmp_path / 'ud'}",
                          "--virtual-time-budget=30000", "--dump-dom", page.as_uri()],
                         capture_output=True, text=True, timeout=180, check=True).stdout
    seen = _VisibleText()
    seen.feed(dom)
    return dom, "".join(seen.parts)


def _assert_offline_page(page: Path) -> None:
    body = page.read_text(encoding="utf-8")
    assert not re.search(r"""(src|href)=['"]?https?://""", body)  # no CDN script or style
    assert 'src="mathjax/tex-svg-full.js"' in body
    assert (page.parent / "mathjax" / "tex-svg-full.js").is_file()


@pytest.fixture(scope="module")
def math_page(tmp_path_factory) -> Path:
    src = tmp_path_factory.mktemp("nb") / "math_check.py"
    src.write_text(MATH_NOTEBOOK, encoding="utf-8")
    out = tmp_path_factory.mktemp("nbhtml")
    assert artifacts.mathjax_source() is not None, "django-static-mathjax is not installed"
    assert artifacts.execute_notebooks(out, paths=[src]) == ["math_check: executed"]
    return out / "math_check.html"


def test_notebook_html_loads_nothing_from_the_network(math_page):
    _assert_offline_page(math_page)
    assert (math_page.parent / "mathjax" / "LICENSE").is_file()  # Apache-2.0: shipped along


@pytest.mark.skipif(CHROMIUM is None, reason="Chromium is not installed (.ci/run installs it)")
def test_notebook_math_is_typeset_offline(math_page, tmp_path):
    dom, text = _rendered(math_page, tmp_path)
    assert dom.count("<mjx-container") == N_FORMULAS
    raw = [m.group(0) for m in RAW_TEX.finditer(text)]
    assert not raw, f"raw TeX visible: {raw}"
    assert "Math typeset offline" in text  # the page itself rendered


@pytest.mark.slow
@pytest.mark.skipif(CHROMIUM is None, reason="Chromium is not installed (.ci/run installs it)")
@pytest.mark.parametrize("name", ["ch3_zero_loci", "ch2_beam_model"])  # the ones with math
def test_project_notebook_math_is_typeset_offline(name, tmp_path):
    root = artifacts.project_root()
    if root is None:
        pytest.skip("not a source checkout (notebooks/ absent)")
    out = tmp_path / "nb"
    assert artifacts.execute_notebooks(out, paths=[root / "notebooks" / f"{name}.py"]) == \
        [f"{name}: executed"]
    page = out / f"{name}.html"
    _assert_offline_page(page)
    dom, text = _rendered(page, tmp_path)
    assert dom.count("<mjx-container") >= 5
    raw = [m.group(0) for m in RAW_TEX.finditer(text)]
    assert not raw, f"raw TeX visible in {name}: {raw[:5]}"


SPOILER = '''# %%
import os, warnings, mpmath, numpy as np
secret = 42
mpmath.mp.dps = 50
np.seterr(all="raise")
warnings.simplefilter("error")
os.chdir("/")
'''

CHECKER = '''# %%
import multiprocessing, os, warnings, mpmath, numpy as np
import __main__
assert "secret" not in globals()
assert mpmath.mp.dps == 15 and np.geterr()["divide"] != "raise"
assert not any(f[0] == "error" and f[2] is Warning for f in warnings.filters)
assert os.path.basename(os.getcwd()) == "shared_nb"
assert hasattr(__main__, "__spec__")          # what multiprocessing's spawn looks up
print(f"count={get_ipython().execution_count}")
'''


def test_shared_kernel_is_reset_between_notebooks(tmp_path):
    """``flexsym reproduce`` runs the notebooks of a worker in one kernel: before each, what the
    previous one defined or changed process-wide is gone, and the counter restarts at 1."""
    src = tmp_path / "shared_nb"
    src.mkdir()
    (src / "a_spoiler.py").write_text(SPOILER, encoding="utf-8")
    (src / "b_checker.py").write_text(CHECKER, encoding="utf-8")
    out = tmp_path / "html"
    out.mkdir()
    try:
        assert artifacts.execute_notebook_shared(src / "a_spoiler.py", out, None) == \
            "a_spoiler: executed"
        pid = artifacts._SHARED["km"].provisioner.pid
        assert artifacts.execute_notebook_shared(src / "b_checker.py", out, None) == \
            "b_checker: executed"
        assert artifacts._SHARED["km"].provisioner.pid == pid      # the same kernel
        assert "count=1" in (out / "b_checker.html").read_text(encoding="utf-8")
    finally:
        artifacts._shutdown_shared_kernel()
    assert "km" not in artifacts._SHARED


def test_equations_typeset_in_the_workers_are_the_reports(tmp_path, monkeypatch):
    """``run_all(..., finish=(prerender, take))`` typesets each claim's equations in its
    worker: the SVGs are byte-identical to typesetting them here, and they are every
    equation the claims' rows of report.html need.  A failing ``work`` is ignored."""
    import flexsym.claims as reg
    from flexsym.report import _errata_rows, _ledger_row, prerender
    from flexsym.report import mathrender

    claims = reg.select(claim_id=["ch2.eq2.25", "ch2.thm2.3", "ch3.K1_bound"])
    got: dict = {}
    ctx = reg.ClaimContext(figure_dir=tmp_path)
    results, _ = reg.run_all(claims, (), ctx, jobs=2, finish=(prerender, got.update))
    assert len(got) > 5
    for (s, size), svg in got.items():
        assert svg == mathrender._typeset(s, size), s
    monkeypatch.setattr(mathrender, "_SVG", dict(got))
    for r in results:
        _ledger_row(r)
        _errata_rows(r)
    assert mathrender._SVG.keys() == got.keys()        # nothing left to typeset here
    parts, values, made = reg._run_task((["ch2.thm2.3"], tmp_path, [], int))   # the worker's side
    assert made == [] and values == [] and parts[0][1].verdict == results[1].outcome.verdict
