"""The HTML report opens in headless Chromium and shows the verdict table."""
from __future__ import annotations

import json
import re
import shutil
import subprocess

import pytest

from flexsym import thesis
from flexsym.cli import main

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync"]


@pytest.fixture(scope="module")
def report(tmp_path_factory):
    out = tmp_path_factory.mktemp("html")
    assert main(["reproduce", "--only", "CH2", "--out", str(out), "--quiet"]) == 0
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
