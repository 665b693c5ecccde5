"""Write the reproduction report: ``claims.json``, ``report.md`` and figures.

The JSON schema (one object per claim) is documented in README.md.
"""
from __future__ import annotations

import json
import platform
from collections import Counter
from pathlib import Path
from typing import Sequence

from .claims import ClaimResult, Verdict

__all__ = ["write_report", "summary_counts"]

_ORDER = [Verdict.VERIFIED, Verdict.DEVIATION, Verdict.REFUTED, Verdict.NOT_CHECKABLE, Verdict.ERROR]


def summary_counts(results: Sequence[ClaimResult]) -> dict[str, dict[str, int]]:
    """Counts per verdict, overall and per chapter."""
    out: dict[str, dict[str, int]] = {"all": dict(Counter(r.outcome.verdict.value for r in results))}
    for r in results:
        ch = out.setdefault(r.claim.chapter, {})
        ch[r.outcome.verdict.value] = ch.get(r.outcome.verdict.value, 0) + 1
    return out


def _md_escape(text: str) -> str:
    return text.replace("|", "\\|").replace("\n", " ")


def write_report(results: Sequence[ClaimResult], out_dir: Path, *,
                 timings: bool = True) -> dict[str, Path]:
    """Write ``claims.json`` and ``report.md`` into ``out_dir``.

    Parameters
    ----------
    results : sequence of ClaimResult
    out_dir : Path
    timings : bool
        Include per-claim seconds in claims.json (False for byte-identical runs).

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
            r.claim.id, r.claim.source, o.verdict.value, o.printed, o.computed, o.reason)) + " |")
    findings = [(r.claim.id, f) for r in results for f in r.outcome.findings]
    lines += ["", "## Errata (misprints and errors found)", ""]
    if findings:
        lines += ["| claim id | statement | printed | correct | evidence |", "|---|---|---|---|---|"]
        for cid, f in findings:
            lines.append("| " + " | ".join(_md_escape(s) for s in (
                cid, f.claim, f.printed, f.computed, f.why)) + " |")
    else:
        lines.append("None found.")
    figs = [(r.claim.id, p) for r in results for p in r.outcome.figures]
    if figs:
        lines += ["", "## Figures", ""]
        for cid, p in figs:
            lines += [f"![{cid}]({p})", ""]
    mpath = out_dir / "report.md"
    mpath.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return {"json": jpath, "markdown": mpath}
