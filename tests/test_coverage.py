"""Every numbered theorem, lemma, definition, example, table and figure has a claim."""
from __future__ import annotations

import importlib
import re

import pytest

from flexsym import claims as reg
from flexsym import thesis

THESIS = thesis.THESIS
_ITEM = re.compile(r"\b(Theorem|Lemma|Definition|Example|Table|Fig\.|Figs\.|Figures)\s*(\d+)\.(\d+)")
_KIND = {"Fig.": "Fig", "Figs.": "Fig", "Figures": "Fig"}


def _items(text: str) -> set[tuple[str, int, int]]:
    """(kind, chapter, number) of every item named in text.

    Lists and ranges after one keyword are expanded: "Figs. 3.2, 3.3 and 3.5–3.7".
    """
    found = set()
    for m in _ITEM.finditer(text):
        kind = _KIND.get(m.group(1), m.group(1))
        ch, last = int(m.group(2)), int(m.group(3))
        found.add((kind, ch, last))
        rest = text[m.end():]
        while True:
            nxt = re.match(r"\s*(,|and|[–-])\s*(\d+)\.(\d+)", rest)
            if not nxt or int(nxt.group(2)) != ch:
                break
            k = int(nxt.group(3))
            if nxt.group(1) in "–-":
                found |= {(kind, ch, j) for j in range(last, k + 1)}
            found.add((kind, ch, k))
            last, rest = k, rest[nxt.end():]
    return found


@pytest.mark.skipif(not THESIS.is_file(), reason="the dissertation text is not beside the checkout")
def test_every_numbered_item_has_a_claim():
    printed = _items(THESIS.read_text(encoding="utf-8"))
    covered = set()
    for c in reg.load_all().values():
        covered |= _items(c.source + " " + c.statement)
    missing = sorted(printed - covered)
    assert not missing, f"numbered items with no claim: {missing}"


def test_range_expansion_of_the_coverage_parser():
    assert _items("Figs. 3.7–3.10 and Table 4.2") == {
        ("Fig", 3, 7), ("Fig", 3, 8), ("Fig", 3, 9), ("Fig", 3, 10), ("Table", 4, 2)}
    assert _items("Figs. 3.2, 3.3 and 3.5") == {("Fig", 3, 2), ("Fig", 3, 3), ("Fig", 3, 5)}


def test_every_check_name_resolves():
    for c in reg.load_all().values():
        module, _, qual = c.check.partition(":")
        obj = importlib.import_module(module)
        for part in qual.split("."):
            obj = getattr(obj, part)
        assert obj is c.func
