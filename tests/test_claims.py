"""Tests of the claims registry and `flexsym reproduce`."""
from __future__ import annotations

import importlib
import json

import pytest

from flexsym import claims as reg
from flexsym.cli import main

REQUIRED_KEYS = {"id", "chapter", "source", "statement", "printed", "computed", "verdict",
                 "reason", "check", "findings", "figures", "seconds"}
VERDICTS = {v.value for v in reg.Verdict}


def _reproduce(out, *extra):
    rc = main(["reproduce", "--out", str(out), "--quiet", *extra])
    return rc, out, json.loads((out / "claims.json").read_text(encoding="utf-8"))


@pytest.fixture(scope="module")
def report(tmp_path_factory):
    """Chapter II only in the default run; the whole ledger in the slow test below."""
    return _reproduce(tmp_path_factory.mktemp("report"), "--only", "CH2")


@pytest.mark.slow
def test_full_reproduce(tmp_path):
    rc, out, doc = _reproduce(tmp_path)
    assert rc == 0
    chapters = {c["chapter"] for c in doc["claims"]}
    assert chapters >= {"CH2", "CH3", "CH4"}
    assert not [c["id"] for c in doc["claims"] if c["verdict"] == "error"]
    assert {c["id"] for c in doc["claims"]} == set(reg.load_all())
    for c in doc["claims"]:
        assert set(c) == REQUIRED_KEYS and c["reason"].strip()
        for fig in c["figures"]:
            assert (out / fig).is_file()


def test_reproduce_writes_chapter_two(report):
    rc, out, doc = report
    assert rc == 0
    ids = {c["id"] for c in doc["claims"]}
    for required in ("ch2.hamilton.pde", "ch2.hamilton.bc", "ch2.eq2.17", "ch2.eq2.18",
                     "ch2.k_values", "ch2.k_asymptotic", "ch2.eq2.20", "ch2.eq2.21.Phi"):
        assert required in ids
    assert (out / "report.md").read_text(encoding="utf-8").startswith("# flexsym reproduction report")


def test_claims_json_schema(report):
    _rc, out, doc = report
    assert set(doc) >= {"tool", "counts", "claims"}
    for c in doc["claims"]:
        assert set(c) == REQUIRED_KEYS, c["id"]
        assert c["verdict"] in VERDICTS and c["verdict"] != "error", (c["id"], c["reason"])
        assert c["reason"].strip() and c["statement"].strip() and c["source"].strip()
        for f in c["findings"]:
            assert set(f) == {"claim", "printed", "computed", "why"}
        for fig in c["figures"]:
            assert (out / fig).is_file()


def test_every_check_names_an_existing_function(report):
    for c in report[2]["claims"]:
        module, _, qual = c["check"].partition(":")
        obj = importlib.import_module(module)
        for part in qual.split("."):
            obj = getattr(obj, part)
        assert callable(obj)


def test_crashing_claim_is_reported_not_raised():
    def boom(ctx):
        raise ZeroDivisionError("on purpose")

    c = reg.Claim(id="test.boom", chapter="T", source="-", statement="-", func=boom)
    (res,) = reg.run_claims([c])
    assert res.outcome.verdict is reg.Verdict.ERROR and "ZeroDivisionError" in res.outcome.reason


def test_duplicate_ids_rejected():
    reg.load_all()
    existing = next(iter(reg.registry().values()))
    with pytest.raises(ValueError, match="twice"):
        reg.claim(existing.id, chapter="x", source="x", statement="x")(lambda ctx: None)


def test_deterministic_output(tmp_path):
    """Two runs of the same claims give byte-identical claims.json without timings."""
    texts = []
    for k in range(2):
        out = tmp_path / f"r{k}"
        assert main(["reproduce", "--out", str(out), "--quiet", "--no-timings",
                     "--claim", "ch2.k_values"]) == 0
        texts.append((out / "claims.json").read_bytes())
    assert texts[0] == texts[1]
