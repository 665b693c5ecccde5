"""Write the reproduction report: ``claims.json``, ``report.md``, ``report.html``, figures.

The JSON schema (one object per claim) is documented in README.md.  The HTML
page is self-contained and offline: figures are embedded as data URIs and no
script or stylesheet is fetched.
"""
from __future__ import annotations

import base64
import html
import json
import platform
from collections import Counter
from pathlib import Path
from typing import Sequence

from ..claims import ClaimResult, Verdict
from .mathrender import html_math

__all__ = ["write_report", "summary_counts", "write_html", "prerender"]

_ORDER = [Verdict.VERIFIED, Verdict.DEVIATION, Verdict.REFUTED, Verdict.NOT_CHECKABLE, Verdict.ERROR]


def summary_counts(results: Sequence[ClaimResult]) -> dict[str, dict[str, int]]:
    """Counts per verdict, overall and per chapter."""
    out: dict[str, dict[str, int]] = {"all": dict(Counter(r.outcome.verdict.value for r in results))}
    for r in results:
        ch = out.setdefault(r.claim.chapter, {})
        ch[r.outcome.verdict.value] = ch.get(r.outcome.verdict.value, 0) + 1
    return out


def _prose_rows(results: Sequence[ClaimResult]) -> list:
    """Ledger entries of the text's numerical statements that this run decides.

    A full run shows every entry; a partial run those that name a claim it ran.
    """
    from ..claims import registry
    from ..thesis.prose import ledger

    ran = {r.claim.id for r in results}
    if ran >= set(registry()):
        return list(ledger())
    return [e for e in ledger() if set(e.claims) & ran]


def _md_escape(text: str) -> str:
    return text.replace("|", "\\|").replace("\n", " ")


def _md_with_tex(text: str, tex: str) -> str:
    """A markdown cell: the text, then the equation as ``$…$`` if there is one."""
    return text + (f" ${tex}$" if tex else "")


def write_report(results: Sequence[ClaimResult], out_dir: Path, *,
                 timings: bool = True, artifacts: Sequence[str] = ()) -> dict[str, Path]:
    """Write ``claims.json`` and ``report.md`` into ``out_dir``.

    Parameters
    ----------
    results : sequence of ClaimResult
    out_dir : Path
    timings : bool
        Include per-claim seconds in claims.json (False for byte-identical runs).
    artifacts : sequence of str
        Status lines of the derivations and notebooks built beside the report.

    Returns
    -------
    dict
        Paths of the written files.
    """
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    records = [r.to_dict() for r in results]
    if not timings:
        for rec in records:
            rec.pop("seconds", None)
    doc = {
        "tool": "flexsym",
        "python": platform.python_version(),
        "counts": summary_counts(results),
        "claims": records,
    }
    jpath = out_dir / "claims.json"
    jpath.write_text(json.dumps(doc, indent=2, ensure_ascii=False) + "\n", encoding="utf-8")

    counts = summary_counts(results)
    lines = ["# flexsym reproduction report", "",
             "Every registered statement of the dissertation with its verdict.", "",
             "## Counts", "", "| chapter | " + " | ".join(v.value for v in _ORDER) + " |",
             "|---|" + "---|" * len(_ORDER)]
    for ch in ["all"] + sorted(k for k in counts if k != "all"):
        row = counts[ch]
        lines.append(f"| {ch} | " + " | ".join(str(row.get(v.value, 0)) for v in _ORDER) + " |")
    lines += ["", "## Claims", "", "| id | source | verdict | printed | computed | reason |",
              "|---|---|---|---|---|---|"]
    for r in results:
        o = r.outcome
        lines.append("| " + " | ".join(_md_escape(s) for s in (
            r.claim.id, r.claim.source, o.verdict.value, _md_with_tex(o.printed, o.printed_tex),
            _md_with_tex(o.computed, o.computed_tex), o.reason)) + " |")
    findings = [(r.claim.id, f) for r in results for f in r.outcome.findings]
    lines += ["", "## Errata (misprints and errors found)", ""]
    if findings:
        lines += ["| claim id | statement | printed | correct | evidence |", "|---|---|---|---|---|"]
        for cid, f in findings:
            lines.append("| " + " | ".join(_md_escape(s) for s in (
                cid, f.claim, _md_with_tex(f.printed, f.printed_tex),
                _md_with_tex(f.computed, f.computed_tex), f.why)) + " |")
    else:
        lines.append("None found.")
    prose = _prose_rows(results)
    if prose:
        lines += ["", "## Numerical statements of the text", "",
                  f"{len(prose)} statements of the prose (line of the thesis file, quote) and the "
                  "claims that decide them, or why none is needed.", "",
                  "| line | quote | decided by | note |", "|---|---|---|---|"]
        for e in prose:
            lines.append("| " + " | ".join(_md_escape(s) for s in (
                str(e.line), e.quote, ", ".join(e.claims) or "—", e.reason)) + " |")
    if artifacts:
        lines += ["", "## Derivations and notebooks", ""] + [f"- {a}" for a in artifacts]
    figs = [(r.claim.id, p) for r in results for p in r.outcome.figures]
    if figs:
        lines += ["", "## Figures", ""]
        for cid, p in figs:
            lines += [f"![{cid}]({p})", ""]
    mpath = out_dir / "report.md"
    mpath.write_text("\n".join(lines) + "\n", encoding="utf-8")
    hpath = write_html(results, out_dir, artifacts)
    return {"json": jpath, "markdown": mpath, "html": hpath}


_CSS = """
body{font-family:system-ui,sans-serif;margin:2em auto;max-width:1200px;color:#222}
table{border-collapse:collapse;margin:1em 0;width:100%}
th,td{border:1px solid #ccc;padding:4px 6px;vertical-align:top;font-size:13px}
th{background:#f0f0f0}
.v-verified{background:#e3f6e3}.v-refuted{background:#fbe0e0}
.v-reproduced-with-deviation{background:#fff5d6}.v-not-checkable{background:#eee}
.v-error{background:#f3c0c0}
figure img{max-width:560px;margin:6px;border:1px solid #ddd}
code{font-size:12px}
.toc,.filters{font-size:14px}.filters select,.filters input{margin-right:6px}
.math{display:block;max-width:46vw;overflow-x:auto;margin-top:4px}
.math img.eq{vertical-align:middle}
.matrix{display:inline-block;position:relative;padding:0 5px;margin:0 3px;vertical-align:middle}
.matrix::before,.matrix::after{content:"";position:absolute;top:0;bottom:0;width:5px;
  border:1.5px solid #222}
.matrix::before{left:0;border-right:none}.matrix::after{right:0;border-left:none}
.matrix .grid,.aligned .grid,.cases .grid{display:inline-grid;align-items:center;
  justify-items:center}
.grid>span{padding:1px 5px}
.aligned,.cases{display:inline-block;vertical-align:middle;margin:0 3px}
.aligned .grid>span:nth-child(odd){justify-self:end}
.aligned .grid>span:nth-child(even){justify-self:start}
.cases{border-left:2px solid #222;border-radius:8px 0 0 8px;padding-left:6px}
.cases .grid>span{justify-self:start}
.printed-eqs{margin-top:4px}.printed-eqs .tag{color:#666;font-size:11px;margin-right:4px}
"""


# progressive enhancement: without scripts every row stays visible
_FILTER_JS = """
(function () {
  var v = document.getElementById('f-verdict'), c = document.getElementById('f-chapter'),
      t = document.getElementById('f-text'), n = document.getElementById('f-count');
  var rows = document.querySelectorAll('#verdicts tr[data-verdict]');
  function apply() {
    var q = t.value.toLowerCase(), shown = 0;
    rows.forEach(function (r) {
      var ok = (!v.value || r.dataset.verdict === v.value) &&
               (!c.value || r.dataset.chapter === c.value) &&
               (!q || r.textContent.toLowerCase().indexOf(q) >= 0);
      r.style.display = ok ? '' : 'none';
      shown += ok ? 1 : 0;
    });
    n.textContent = shown + ' of ' + rows.length + ' claims';
  }
  [v, c].forEach(function (el) { el.addEventListener('change', apply); });
  t.addEventListener('input', apply);
  apply();
})();
"""


def _vclass(v: str) -> str:
    return "v-" + v.replace(" ", "-")


def _cell(text: str, tex: str) -> str:
    """An HTML cell body: the text, and the equation typeset below it if there is one.

    A long text beside an equation (SymPy's plain-text form of it) is folded
    into a ``<details>`` element: the typeset form is the one to read.
    """
    if tex and len(text) > 60:
        return (html_math(tex) + "<details><summary>as text</summary>"
                f"{html.escape(text)}</details>")
    return html.escape(text) + html_math(tex)


def _printed_equations(claim) -> str:
    """The equations the claim cites, typeset as printed in the text (empty without the text)."""
    from ..thesis import cited_equations, numbered_equations

    eqs = numbered_equations()
    rows = [f"<div class='printed-eqs'><span class='tag'>({n})</span>{html_math(eqs[n])}</div>"
            for n in cited_equations(claim.source + " " + claim.statement) if n in eqs]
    return "".join(rows)


def _ledger_row(r: ClaimResult) -> str:
    """The claim's row of the verdict table (its equations typeset)."""
    e, o = html.escape, r.outcome
    return (f'<tr id="{e(r.claim.id)}" class="{_vclass(o.verdict.value)}" '
            f'data-verdict="{e(o.verdict.value)}" data-chapter="{e(r.claim.chapter)}">'
            f"<td><code>{e(r.claim.id)}"
            f"</code></td><td>{e(r.claim.source)}</td><td>{e(r.claim.statement)}"
            f"{_printed_equations(r.claim)}</td>"
            f"<td>{e(o.verdict.value)}</td><td>{_cell(o.printed, o.printed_tex)}</td>"
            f"<td>{_cell(o.computed, o.computed_tex)}</td>"
            f"<td>{e(o.reason)}</td><td><code>{e(r.claim.check)}</code></td></tr>")


def _errata_rows(r: ClaimResult) -> list[str]:
    """The rows of the errata table for the claim's findings."""
    e = html.escape
    return [f"<tr><td><a href='#{e(r.claim.id)}'>{e(r.claim.id)}</a></td><td>{e(f.claim)}</td>"
            f"<td>{_cell(f.printed, f.printed_tex)}</td><td>{_cell(f.computed, f.computed_tex)}</td>"
            f"<td>{e(f.why)}</td></tr>" for f in r.outcome.findings]


def prerender(result: ClaimResult) -> dict[tuple[str, float], bytes]:
    """Typeset the equations of ``result``'s rows of report.html, here; returns the new SVGs.

    Run in the worker that checked the claim (``run_all(..., finish=prerender)``),
    so that the equations are typeset in parallel while other claims run; the
    report's process takes them with :func:`~flexsym.report.mathrender.seed_svg`.
    The rows themselves are built again by :func:`write_html` from the same
    strings, so what is typeset cannot drift from what is shown.
    """
    from .mathrender import svg_cache

    before = svg_cache().keys()
    _ledger_row(result)
    _errata_rows(result)
    return {k: v for k, v in svg_cache().items() if k not in before}


def write_html(results: Sequence[ClaimResult], out_dir: Path, artifacts: Sequence[str] = ()) -> Path:
    """Write ``out_dir/report.html``: counts, the verdict table, errata and embedded figures."""
    out_dir = Path(out_dir)
    e = html.escape
    counts = summary_counts(results)
    head = "".join(f"<th>{e(v.value)}</th>" for v in _ORDER)
    rows = []
    for ch in ["all"] + sorted(k for k in counts if k != "all"):
        rows.append(f"<tr><td>{e(ch)}</td>" + "".join(
            f"<td>{counts[ch].get(v.value, 0)}</td>" for v in _ORDER) + "</tr>")
    ledger = [_ledger_row(r) for r in results]
    errata = [row for r in results for row in _errata_rows(r)]
    figs = []
    for r in results:
        for rel in r.outcome.figures:
            path = out_dir / rel
            if path.is_file():
                data = base64.b64encode(path.read_bytes()).decode("ascii")
                figs.append(f"<figure><img alt='{e(rel)}' src='data:image/png;base64,{data}'>"
                            f"<figcaption><a href='#{e(r.claim.id)}'>{e(r.claim.id)}</a></figcaption>"
                            "</figure>")
    verdict_of = {r.claim.id: r.outcome.verdict.value for r in results}
    prose = [f"<tr><td>{p.line}</td><td>{e(p.quote)}</td><td>" + ", ".join(
        f"<a href='#{e(c)}' class='{_vclass(verdict_of.get(c, ''))}'>{e(c)}</a>" for c in p.claims)
        + f"</td><td>{e(p.reason)}</td></tr>" for p in _prose_rows(results)]
    arts = "".join(f"<li>{e(a)}</li>" for a in artifacts)
    links = [f"<a href='{e(sub)}/{e(p.name)}'>{e(p.name)}</a>"
             for sub, pattern in (("derivations", "*.pdf"), ("derivations", "*.tex"),
                                  ("notebooks", "*.html"))
             for p in sorted((out_dir / sub).glob(pattern))]
    if links:
        arts += "<li>files: " + ", ".join(links) + "</li>"
    vopts = "".join(f"<option>{e(v.value)}</option>" for v in _ORDER)
    copts = "".join(f"<option>{e(c)}</option>" for c in sorted({r.claim.chapter for r in results}))
    doc = f"""<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>flexsym reproduction report</title>
<style>{_CSS}</style></head><body>
<h1>flexsym reproduction report</h1>
<p>Every registered statement of the dissertation <em>Robust Control of Flexible Structures</em>
with its verdict: printed and computed values side by side, and the reason.</p>
<p class="toc"><a href="#counts">counts</a> · <a href="#errata">errata</a> ·
<a href="#claims">claims</a> · <a href="#prose">numerical statements of the text</a> ·
<a href="#artifacts">derivations and notebooks</a> · <a href="#figures">figures</a></p>
<h2>Counts</h2><table id="counts"><tr><th>chapter</th>{head}</tr>{''.join(rows)}</table>
<h2>Errata (misprints and errors found)</h2>
<table id="errata"><tr><th>claim</th><th>statement</th><th>printed</th><th>correct</th>
<th>evidence</th></tr>{''.join(errata) or '<tr><td colspan=5>none</td></tr>'}</table>
<h2 id="claims">Claims</h2>
<p class="filters">Show: <select id="f-verdict"><option value="">every verdict</option>{vopts}</select>
<select id="f-chapter"><option value="">every chapter</option>{copts}</select>
<input id="f-text" type="search" placeholder="filter by text, e.g. Table 3.2">
<span id="f-count"></span></p>
<table id="verdicts"><tr><th>id</th><th>source</th><th>statement</th><th>verdict</th>
<th>printed</th><th>computed</th><th>reason</th><th>check</th></tr>{''.join(ledger)}</table>
<h2>Numerical statements of the text</h2>
<p>{len(prose)} numerical statements of the prose (line of the thesis file and a verbatim quote),
each with the claims that decide it (coloured by verdict) or the reason none is needed.</p>
<table id="prose"><tr><th>line</th><th>quote</th><th>decided by</th><th>note</th></tr>
{''.join(prose)}</table>
<h2 id="artifacts">Derivations and notebooks</h2><ul>{arts or '<li>not built in this run</li>'}</ul>
<h2 id="figures">Figures</h2>{''.join(figs) or '<p>none</p>'}
<script>{_FILTER_JS}</script>
</body></html>
"""
    path = out_dir / "report.html"
    path.write_text(doc, encoding="utf-8")
    return path
