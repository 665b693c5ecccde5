"""Tests of the claims registry and `flexsym reproduce`.

``tests/expected_verdicts.json`` pins the verdict of every registered claim (taken from a
full ``flexsym reproduce``).  It is the contract: a claim whose verdict moves (VERIFIED →
REFUTED, say) fails the suite, and an entry is changed only in a commit that says why.
The default run checks the pinned verdicts of Chapter II (run by the ``report`` fixture)
and that the table names exactly the registered claims; the slow full reproduction checks
every claim.
"""
from __future__ import annotations

import importlib
import json
from pathlib import Path

import pytest

from flexsym import claims as reg
from flexsym.cli import main

REQUIRED_KEYS = {"id", "chapter", "source", "statement", "printed", "computed", "verdict",
                 "reason", "printed_tex", "computed_tex", "check", "findings", "figures", "seconds"}
FINDING_KEYS = {"claim", "printed", "computed", "why", "printed_tex", "computed_tex"}
VERDICTS = {v.value for v in reg.Verdict}
EXPECTED_VERDICTS: dict[str, str] = json.loads(
    (Path(__file__).with_name("expected_verdicts.json")).read_text(encoding="utf-8"))


def _verdict_changes(doc) -> dict[str, tuple[str | None, str]]:
    """{claim id: (pinned verdict, verdict of this run)} for every claim whose verdict moved."""
    return {c["id"]: (EXPECTED_VERDICTS.get(c["id"]), c["verdict"]) for c in doc["claims"]
            if EXPECTED_VERDICTS.get(c["id"]) != c["verdict"]}


def _reproduce(out, *extra):
    rc = main(["reproduce", "--out", str(out), "--quiet", *extra])
    return rc, out, json.loads((out / "claims.json").read_text(encoding="utf-8"))


@pytest.fixture(scope="module")
def report(ch2_report):
    """Chapter II only in the default run (shared with test_report_html, see conftest.py);
    the whole ledger in the slow test below."""
    rc, out = ch2_report
    return rc, out, json.loads((out / "claims.json").read_text(encoding="utf-8"))


@pytest.mark.slow
def test_full_reproduce(tmp_path):
    rc, out, doc = _reproduce(tmp_path)
    assert rc == 0
    chapters = {c["chapter"] for c in doc["claims"]}
    assert chapters >= {"CH2", "CH3", "CH4"}
    assert not [c["id"] for c in doc["claims"] if c["verdict"] == "error"]
    assert {c["id"] for c in doc["claims"]} == set(reg.load_all())
    assert {c["id"] for c in doc["claims"]} == set(EXPECTED_VERDICTS)
    assert _verdict_changes(doc) == {}
    for c in doc["claims"]:
        assert set(c) == REQUIRED_KEYS and c["reason"].strip()
        for fig in c["figures"]:
            assert (out / fig).is_file()
    # every equation of the ledger is typeset (none falls back to TeX source)
    page = (out / "report.html").read_text(encoding="utf-8")
    from flexsym.thesis.prose import ledger

    md = (out / "report.md").read_text(encoding="utf-8")
    assert f"{len(ledger())} statements of the prose" in md
    # derivations as .tex (+ .pdf with a TeX engine) and every notebook executed to HTML
    from flexsym.latex import tex_engine
    from flexsym.report.artifacts import project_root

    root = project_root()
    for script in (root / "derivations").glob("ch*.py"):
        assert (out / "derivations" / f"{script.stem}.tex").is_file(), script.stem
        if tex_engine():
            assert (out / "derivations" / f"{script.stem}.pdf").is_file(), script.stem
    for nb in (root / "notebooks").glob("*.py"):
        assert (out / "notebooks" / f"{nb.stem}.html").is_file(), nb.stem
    assert "FAILED" not in md and "A CHECK FAILED" not in md
    assert "tex-fallback" not in page
    assert sum(bool(c["printed_tex"]) + bool(c["computed_tex"]) for c in doc["claims"]) >= 20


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
            assert set(f) == FINDING_KEYS
        for fig in c["figures"]:
            assert (out / fig).is_file()


def test_pinned_verdicts_name_every_registered_claim():
    reg.load_all()
    ids, pinned = set(reg.registry()), set(EXPECTED_VERDICTS)
    assert {"unpinned": sorted(ids - pinned), "not registered": sorted(pinned - ids)} == {
        "unpinned": [], "not registered": []}
    assert set(EXPECTED_VERDICTS.values()) <= VERDICTS - {"error"}


def test_chapter_two_verdicts_are_the_pinned_ones(report):
    doc = report[2]
    ch2 = {cid for cid, c in reg.load_all().items() if c.chapter == "CH2"}
    assert {c["id"] for c in doc["claims"]} == ch2
    assert _verdict_changes(doc) == {}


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


# one claim per claim module, including seeded random searches, a figure and two groups of
# claims that share a per-process cache (run by one worker when parallel)
DETERMINISM_SUBSET = ("ch2.k_values", "ch2.eq2.17", "ch2.thm2.2", "ch3.ex3.1.x0.55",
                      "ch3.lemma3.3", "ch3.lemma3.2", "ch3.table3.1.direct", "ch4.eq4.13",
                      "ch4.table4.1", "ch2.thm2.3", "ch4.thm4.1", "ch4.example4.2.optimum")


def test_deterministic_output(tmp_path):
    """Two runs of a subset, serial and in 2 processes, give byte-identical files.

    claims.json (without timings), report.md and every figure must agree: the
    seeded searches repeat and the result does not depend on ``--jobs``.
    """
    runs = []
    for k, jobs in enumerate(("1", "2")):
        out = tmp_path / f"r{k}"
        args = ["reproduce", "--out", str(out), "--quiet", "--no-timings", "--jobs", jobs]
        for cid in DETERMINISM_SUBSET:
            args += ["--claim", cid]
        assert main(args) == 0
        files = sorted(p for p in out.rglob("*") if p.is_file())
        runs.append({p.relative_to(out).as_posix(): p.read_bytes() for p in files})
    assert set(runs[0]) == set(runs[1])
    assert "claims.json" in runs[0] and any(k.startswith("figures/") for k in runs[0])
    assert [k for k in runs[0] if runs[0][k] != runs[1][k]] == []
    ids = [c["id"] for c in json.loads(runs[0]["claims.json"])["claims"]]
    assert ids == list(DETERMINISM_SUBSET)


def test_claim_selection_errors_are_clear():
    with pytest.raises(ValueError, match="unknown claim ids 'nope', 'nada'"):
        reg.select(claim_id=["ch2.k_values", "nope", "nada"])
    assert [c.id for c in reg.select(claim_id=["ch2.k_values", "ch2.k_values"])] == ["ch2.k_values"]


def test_grouped_claims_form_one_task_in_first_position():
    def mk(cid, group=None):
        return reg.Claim(id=cid, chapter="T", source="-", statement="-", func=lambda ctx: None,
                         group=group)

    claims = [mk("a"), mk("b", "g"), mk("c"), mk("d", "g"), mk("e", "h")]
    assert reg._tasks(claims) == [["a"], ["b", "d"], ["c"], ["e"]]
    groups = [t for t in reg._tasks(list(reg.load_all().values())) if len(t) > 1]
    # the claims that use derive_modes / derive_model_matrices / the symbolic a_n: one task
    assert ["ch2.eq2.18", "ch2.eq2.17", "ch2.orthogonality", "ch2.normalisation", "ch2.eq2.21.Phi",
            "ch2.eq2.20", "ch3.eq3.8", "ch3.eq3.13", "ch3.eq3.15", "ch3.an_coefficients",
            "ch3.sumK_near_zero"] in groups


def test_jobs_share_the_pool_and_come_back_in_order():
    """Derivations and notebooks run as Jobs in the claims' pool: their values in the given
    order whatever the schedule (costliest first), a crash reported as a line, not raised."""
    import operator

    jobs = [reg.Job("a", operator.add, (1, 2), cost=1.0),
            reg.Job("b", operator.truediv, (1, 0), cost=5.0),
            reg.Job("c", str.upper, ("x",))]
    for n in (1, 2):
        results, values = reg.run_all([], jobs, jobs=n)
        assert results == []
        assert values[0] == 3 and values[2] == "X"
        assert values[1].startswith("b: ERROR ZeroDivisionError"), values[1]
    assert reg._schedule(jobs, [j.cost for j in jobs]) == [1, 0, 2]


def test_job_after_claims_runs_in_their_task():
    """A job naming claims in ``after`` runs in the same worker as they do (after them, so it
    finds what they cached); two such jobs share one task, a job without ``after`` gets its own."""
    import os

    from flexsym.report.artifacts import AFTER_CLAIMS

    claims = reg.select(claim_id=["ch2.k_values", "ch2.eq2.20"])
    jobs = [reg.Job("p1", os.getpid, after=("ch2.k_values", "ch2.eq2.20")),
            reg.Job("p2", os.getpid, after=("ch2.eq2.20",)),
            reg.Job("p3", os.getpid, after=("not.run",))]
    plan = reg._with_jobs(reg._tasks(claims), jobs)
    assert plan == [(["ch2.k_values", "ch2.eq2.20"], [0, 1]), ([], [2])]
    results, pids = reg.run_all(claims, jobs, jobs=2)
    assert [r.claim.id for r in results] == ["ch2.k_values", "ch2.eq2.20"]
    assert pids[0] == pids[1] != os.getpid()
    known = set(reg.load_all())
    assert all(set(ids) <= known for ids in AFTER_CLAIMS.values())


def test_workers_run_blas_on_one_thread_unless_the_user_says_otherwise(monkeypatch):
    """The pool's processes each get one BLAS thread (they already fill every core); a
    thread count the user set is passed on unchanged, and the parent's environment is
    restored afterwards."""
    import os

    probe = [reg.Job(k, os.getenv, (k,)) for k in reg._BLAS_THREADS]
    monkeypatch.delenv("OPENBLAS_NUM_THREADS", raising=False)
    monkeypatch.delenv("OMP_NUM_THREADS", raising=False)
    monkeypatch.setenv("MKL_NUM_THREADS", "3")
    _, values = reg.run_all([], probe, jobs=2)
    assert dict(zip(reg._BLAS_THREADS, values)) == {
        "OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "1", "MKL_NUM_THREADS": "3"}
    assert "OPENBLAS_NUM_THREADS" not in os.environ and "OMP_NUM_THREADS" not in os.environ
    assert os.environ["MKL_NUM_THREADS"] == "3"
