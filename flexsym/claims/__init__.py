"""Registry of the dissertation's statements and their verdicts.

Every check of a statement of [Thesis]_ is a function registered with
:func:`claim`; it receives a :class:`ClaimContext` (where to put figures) and
returns an :class:`Outcome`: the printed value, the computed value, a
:class:`Verdict` and a one-line reason, plus any misprints found
(:class:`Finding`).  The per-chapter modules (``ch2``, …) hold the claims;
:func:`run_claims` runs them, never letting one crash abort the others.

References
----------
.. [Thesis] ``shared/seeds/000_42def49a44f32580.txt``.
"""
from __future__ import annotations

import contextlib
import enum
import importlib
import os
import time
import traceback
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Callable, Iterable

__all__ = [
    "Verdict",
    "Finding",
    "Outcome",
    "Claim",
    "ClaimContext",
    "ClaimResult",
    "claim",
    "registry",
    "load_all",
    "select",
    "run_claims",
    "run_all",
    "Job",
    "EXPECTED_SECONDS",
    "CHAPTER_MODULES",
]

CHAPTER_MODULES = ("ch2", "ch2_spillover", "ch3_zeros", "ch3_minimax", "ch3_minimax_hinf",
                   "ch3_minimax_statespace", "ch3_leadlag", "ch4", "coverage", "prose",
                   "robust")
"""Claim modules (under :mod:`flexsym.claims`) loaded by :func:`load_all`."""


class Verdict(str, enum.Enum):
    """How a statement fared."""

    VERIFIED = "verified"
    REFUTED = "refuted"
    DEVIATION = "reproduced with deviation"
    NOT_CHECKABLE = "not checkable"
    ERROR = "error"  # the check itself crashed: a defect of flexsym, not a verdict


@dataclass(frozen=True)
class Finding:
    """A misprint or error of the dissertation: what is printed vs what is right."""

    claim: str
    printed: str
    computed: str
    why: str
    printed_tex: str = ""
    """The printed form as LaTeX (mathtext subset, see :mod:`flexsym.report.mathrender`), if any."""
    computed_tex: str = ""
    """The correct form as LaTeX, produced from the derived SymPy object, if any."""


@dataclass(frozen=True)
class Outcome:
    """What a check returns."""

    verdict: Verdict
    printed: str
    computed: str
    reason: str
    findings: tuple[Finding, ...] = ()
    figures: tuple[str, ...] = ()
    details: dict = field(default_factory=dict)
    printed_tex: str = ""
    """The printed equation as LaTeX (typed from [Thesis]_: it is what is printed), if any."""
    computed_tex: str = ""
    """The derived equation as LaTeX, printed from the SymPy result (never typed), if any."""


@dataclass(frozen=True)
class Claim:
    """A registered statement of [Thesis]_ and the function that decides it."""

    id: str
    chapter: str
    source: str
    statement: str
    func: Callable[["ClaimContext"], Outcome]
    group: str | None = None
    """Claims of one group share a per-process cache: a parallel run gives them one worker."""

    @property
    def check(self) -> str:
        """Dotted name of the deciding function, e.g. ``flexsym.claims.ch2:check_x``."""
        return f"{self.func.__module__}:{self.func.__qualname__}"


@dataclass
class ClaimContext:
    """Passed to every check: where figures go (None: do not draw)."""

    figure_dir: Path | None = None

    def save_figure(self, fig, name: str) -> str | None:
        """Save a matplotlib figure as ``figure_dir/name.png``; return its relative path."""
        if self.figure_dir is None:
            import matplotlib.pyplot as plt

            plt.close(fig)
            return None
        self.figure_dir.mkdir(parents=True, exist_ok=True)
        path = self.figure_dir / f"{name}.png"
        fig.savefig(path, dpi=110, bbox_inches="tight", metadata={"Software": None})
        import matplotlib.pyplot as plt

        plt.close(fig)
        return f"{self.figure_dir.name}/{path.name}"


@dataclass(frozen=True)
class ClaimResult:
    """A claim together with its outcome and the time it took."""

    claim: Claim
    outcome: Outcome
    seconds: float

    def to_dict(self) -> dict:
        """The claims.json record (schema in README)."""
        o = self.outcome
        return {
            "id": self.claim.id,
            "chapter": self.claim.chapter,
            "source": self.claim.source,
            "statement": self.claim.statement,
            "printed": o.printed,
            "computed": o.computed,
            "verdict": o.verdict.value,
            "reason": o.reason,
            "printed_tex": o.printed_tex,
            "computed_tex": o.computed_tex,
            "check": self.claim.check,
            "findings": [asdict(f) for f in o.findings],
            "figures": list(o.figures),
            "seconds": round(self.seconds, 3),
        }


_REGISTRY: dict[str, Claim] = {}


def claim(id: str, *, chapter: str, source: str, statement: str, group: str | None = None):
    """Decorator registering a check function under ``id``.

    ``group`` names a per-process cache the check shares with other claims
    (e.g. a costly symbolic derivation); with ``jobs > 1`` the claims of one
    group run one after the other in the same worker, so it is computed once.

    Examples
    --------
    >>> @claim("doc.example", chapter="doc", source="nowhere", statement="1 + 1 = 2")
    ... def _check(ctx):
    ...     return Outcome(Verdict.VERIFIED, "2", str(1 + 1), "arithmetic")
    >>> registry()["doc.example"].check.endswith("_check")
    True
    >>> _ = _REGISTRY.pop("doc.example")
    """

    def deco(func: Callable[[ClaimContext], Outcome]):
        if id in _REGISTRY and _REGISTRY[id].func is not func:
            raise ValueError(f"claim id {id!r} registered twice")
        _REGISTRY[id] = Claim(id=id, chapter=chapter, source=source, statement=statement,
                              func=func, group=group)
        return func

    return deco


def registry() -> dict[str, Claim]:
    """All registered claims (load the chapter modules first with :func:`load_all`)."""
    return dict(_REGISTRY)


def load_all() -> dict[str, Claim]:
    """Import every chapter module of :data:`CHAPTER_MODULES` and return the registry."""
    for mod in CHAPTER_MODULES:
        importlib.import_module(f"{__name__}.{mod}")
    return registry()


def select(only: str | None = None, claim_id: str | Iterable[str] | None = None) -> list[Claim]:
    """Claims of chapter ``only`` (e.g. ``"CH2"``, case-insensitive) or those with ``claim_id``.

    ``claim_id`` is one id or several (in the order given, duplicates dropped).
    """
    claims = list(load_all().values())
    if claim_id is not None:
        ids = [claim_id] if isinstance(claim_id, str) else list(dict.fromkeys(claim_id))
        unknown = [i for i in ids if i not in _REGISTRY]
        if unknown:
            raise ValueError(f"unknown claim id {unknown[0]!r}" if len(unknown) == 1 else
                             f"unknown claim ids {', '.join(map(repr, unknown))}")
        return [_REGISTRY[i] for i in ids]
    if only is not None:
        chap = only.lower()
        claims = [c for c in claims if c.chapter.lower() == chap]
        if not claims:
            chapters = sorted({c.chapter for c in _REGISTRY.values()})
            raise ValueError(f"no claims for chapter {only!r}; chapters: {', '.join(chapters)}")
    return claims


def _run_one(c: Claim, ctx: ClaimContext) -> ClaimResult:
    t0 = time.perf_counter()
    try:
        out = c.func(ctx)
        if not isinstance(out, Outcome):
            raise TypeError(f"check returned {type(out).__name__}, not Outcome")
    except Exception as exc:  # a crash is reported, never aborts the run
        tb = traceback.format_exc(limit=3)
        out = Outcome(Verdict.ERROR, "", "", f"check crashed: {type(exc).__name__}: {exc}",
                      details={"traceback": tb})
    return ClaimResult(c, out, time.perf_counter() - t0)


def _run_by_ids(claim_ids: list[str], figure_dir):
    """Worker of the parallel run: load the registry, run the claims, return picklable parts."""
    load_all()
    out = []
    for cid in claim_ids:
        res = _run_one(_REGISTRY[cid], ClaimContext(figure_dir=figure_dir))
        out.append((cid, res.outcome, res.seconds))
    return out


@dataclass(frozen=True)
class Job:
    """Work that is not a claim (a derivation, a notebook), run by :func:`run_all` beside them.

    ``func(*args)`` is called in a worker process, so ``func`` must be a module-level
    function (the pool pickles it by name) and ``args`` picklable; its return value is
    handed back.  ``cost`` is the expected time in seconds, used only to order the work.
    ``after`` names claims whose work the job repeats (a derivation re-deriving what
    they derived): in a parallel run the job goes into the same task as those claims,
    after them, so it finds their results in the worker's in-process caches.  Only
    where the work runs changes, never what it returns.
    """

    id: str
    func: Callable
    args: tuple = ()
    cost: float = 1.0
    after: tuple[str, ...] = ()


EXPECTED_SECONDS: dict[str, float] = {
    "ch3.table3.2.tau1.6": 25, "ch3.nmp_trend": 16, "ch3.eq3.8": 15, "ch3.ex3.2.convergence": 12,
    "ch3.table3.3.statespace.fit": 9, "ch3.minimax.mixsyn": 8, "ch4.example4.2.optimum": 6,
    "ch3.leadlag.design_procedure": 6, "ch3.leadlag.lead_unstable": 5, "ch3.exact.poles": 5,
    "robust.table4.2": 4, "robust.table3.6": 4, "robust.table3.2.tau0.5": 4,
    "ch3.sumK_near_zero": 4, "ch2.hamilton.pde": 4, "robust.table3.3.minimax": 3, "ch4.thm4.2": 3,
    "ch3.thm3.1.part1": 3, "ch3.table3.6.nominal": 3, "ch2.spillover.eq2.32": 3, "ch4.thm4.1": 2,
    "ch4.table4.1": 2, "ch3.table3.4": 2, "ch3.exact.convergence": 2,
}
"""Expected seconds of the slower claims on the 2-core machine, for ordering only.

Wall seconds per claim of a full ``flexsym reproduce`` (2 workers, derivations and
notebooks beside them) on 2026-12-15 (second session), rounded.

:func:`run_all` starts the costliest tasks first; a claim not listed here counts
1 s.  ``flexsym reproduce`` overrides these with the timings of the
previous report in its output directory, when there is one.  Wrong numbers cost time,
never a result: the report does not depend on the order.
"""

_DEFAULT_SECONDS = 1.0


def _run_job(job: Job):
    """Worker side of a :class:`Job`: its value, or a one-line error (never raises)."""
    import mpmath
    import numpy as np

    prec, err = mpmath.mp.prec, np.geterr()
    try:
        return job.func(*job.args)
    except Exception as exc:  # a crash is reported, never aborts the run
        return f"{job.id}: ERROR {type(exc).__name__}: {exc}"
    finally:  # a job leaves the worker's global numeric state as it found it
        mpmath.mp.prec = prec
        np.seterr(**err)


_BLAS_THREADS = ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS")


@contextlib.contextmanager
def _one_blas_thread():
    """Environment of the worker processes: BLAS/LAPACK on one thread each.

    The pool already keeps every core busy with a process of its own; a
    multi-threaded BLAS in each of them (OpenBLAS starts one thread per core
    and lets them spin while waiting) only competes for the same cores: on the
    2-core machine a notebook of the full report took 19.4 s beside a busy core with
    two BLAS threads and 16.6 s with one (``benchmarks/README.md``).  The variables are
    set while the pool starts its processes (spawned processes inherit them, and so
    do the kernels they start for notebooks), then restored; a variable the user set
    is left as it is.
    """
    saved = {k: os.environ.get(k) for k in _BLAS_THREADS}
    for k, v in saved.items():
        if v is None:
            os.environ[k] = "1"
    try:
        yield
    finally:
        for k, v in saved.items():
            if v is None:
                os.environ.pop(k, None)


def _run_task(task):
    """Worker entry: ``(claim ids, figure_dir, jobs, work)``: the claims, ``work`` on their results, the jobs.

    Returns ``(parts, job values, work values)``.
    """
    ids, figure_dir, jobs, work = task
    parts = _run_by_ids(ids, figure_dir) if ids else []
    made = []
    for cid, outcome, secs in parts if work is not None else ():
        try:
            made.append(work(ClaimResult(_REGISTRY[cid], outcome, secs)))
        except Exception:  # only a head start: the caller does the work itself if missing
            pass
    return parts, [_run_job(job) for job in jobs], made


def _tasks(claims: list[Claim]) -> list[list[str]]:
    """One task per claim, except that the claims of a group form one task (at its first)."""
    tasks: list[list[str]] = []
    where: dict[str, list[str]] = {}
    for c in claims:
        if c.group is None:
            tasks.append([c.id])
        elif c.group in where:
            where[c.group].append(c.id)
        else:
            where[c.group] = [c.id]
            tasks.append(where[c.group])
    return tasks


def _with_jobs(groups: list[list[str]], extra: list[Job]) -> list[tuple[list[str], list[int]]]:
    """The tasks of a parallel run: ``(claim ids, indices into extra)``.

    A job with ``after`` joins the task of the first of those claims that is being run,
    and the tasks of the others are merged into it (claims first, in their order); a
    job without (or whose claims are not run) is a task of its own.

    >>> jobs = [Job("d", str, after=("b", "c")), Job("e", str)]
    >>> _with_jobs([["a"], ["b"], ["c", "c2"]], jobs)
    [(['a'], []), (['b', 'c', 'c2'], [0]), ([], [1])]
    """
    tasks: list[tuple[list[str], list[int]] | None] = [(list(g), []) for g in groups]
    home = {cid: k for k, g in enumerate(groups) for cid in g}
    alone: list[tuple[list[str], list[int]]] = []
    for j, job in enumerate(extra):
        ks = list(dict.fromkeys(home[cid] for cid in job.after if cid in home))
        if not ks:
            alone.append(([], [j]))
            continue
        first = ks[0]
        for k in ks[1:]:
            tasks[first][0].extend(tasks[k][0])
            tasks[first][1].extend(tasks[k][1])
            for cid in tasks[k][0]:
                home[cid] = first
            tasks[k] = None
        tasks[first][1].append(j)
    return [t for t in tasks if t is not None] + alone


def _schedule(tasks: list, costs: list[float]) -> list[int]:
    """Indices of ``tasks`` costliest first (ties in the given order): longest processing time.

    >>> _schedule(["a", "b", "c", "d"], [1.0, 5.0, 1.0, 3.0])
    [1, 3, 0, 2]
    """
    return sorted(range(len(tasks)), key=lambda i: -costs[i])


def run_claims(claims: Iterable[Claim], ctx: ClaimContext | None = None,
               progress: Callable[[int, int, Claim], None] | None = None,
               jobs: int = 1, costs: dict[str, float] | None = None) -> list[ClaimResult]:
    """Run ``claims``; ``progress(k, total, claim)`` is called as they start (or finish).

    With ``jobs > 1`` independent claims run in that many worker processes, the
    costliest first (see :func:`run_all`); the results are returned in the order
    of ``claims`` whatever order they finish in, so the report does not depend on
    ``jobs``.
    """
    return run_all(claims, (), ctx, progress=progress, jobs=jobs, costs=costs)[0]


def run_all(claims: Iterable[Claim], extra: Iterable[Job] = (), ctx: ClaimContext | None = None,
            progress: Callable[[int, int, object], None] | None = None, jobs: int = 1,
            costs: dict[str, float] | None = None,
            finish: tuple[Callable[[ClaimResult], object], Callable[[object], None]] | None = None,
            ) -> tuple[list[ClaimResult], list]:
    """Run ``claims`` and the ``extra`` jobs, in one pool of ``jobs`` worker processes.

    Parameters
    ----------
    claims : iterable of Claim
    extra : iterable of Job
        Other work (derivations, notebooks) scheduled together with the claims.
    ctx : ClaimContext, optional
    progress : callable, optional
        ``progress(k, total, item)``, called as claims and jobs finish.
    jobs : int
        Worker processes; 1 runs everything here, claims first, in the given order.
    costs : dict, optional
        Expected seconds per claim id (over :data:`EXPECTED_SECONDS`).  With
        ``jobs > 1`` the tasks (a claim, a group of claims, a job) start costliest
        first, so that the longest ones do not finish last on one worker.
    finish : (callable, callable), optional
        ``(work, take)``: with ``jobs > 1``, ``work(result)`` is called in the worker
        on each :class:`ClaimResult` it produced (``work`` a module-level function,
        its value picklable) and ``take(value)`` here on what it returned — work
        on the results (e.g. typesetting their equations) done in parallel while
        other claims run.  A head start only: nothing may depend on it (``work``
        failing is ignored; it is not called with ``jobs == 1``).

    Returns
    -------
    tuple
        The :class:`ClaimResult` list in the order of ``claims`` and the values of
        the ``extra`` jobs in their order, whatever order they finished in.
    """
    ctx = ctx or ClaimContext()
    claims, extra = list(claims), list(extra)
    if isinstance(jobs, bool) or not isinstance(jobs, int) or jobs < 1:
        raise ValueError(f"jobs must be an integer >= 1, got {jobs!r}")
    total = len(claims) + len(extra)
    results: list[ClaimResult] = []
    values: list = []
    if jobs == 1 or total <= 1:
        for k, c in enumerate(claims):
            if progress is not None:
                progress(k, total, c)
            results.append(_run_one(c, ctx))
        for k, job in enumerate(extra, len(claims)):
            if progress is not None:
                progress(k, total, job)
            values.append(_run_job(job))
    else:
        import concurrent.futures as cf
        import multiprocessing

        expected = {**EXPECTED_SECONDS, **(costs or {})}
        by_id = {c.id: c for c in claims}
        done: dict[str, ClaimResult] = {}
        finished: dict[int, object] = {}
        plan = _with_jobs(_tasks(claims), extra)
        work, take = finish if finish is not None else (None, None)
        tasks = [(ids, ctx.figure_dir, [extra[j] for j in js], work) for ids, js in plan]
        cost = [sum(expected.get(cid, _DEFAULT_SECONDS) for cid in ids)
                + sum(extra[j].cost for j in js) for ids, js in plan]
        mp = multiprocessing.get_context("spawn")
        with _one_blas_thread(), cf.ProcessPoolExecutor(max_workers=jobs, mp_context=mp) as pool:
            futs = {pool.submit(_run_task, tasks[i]): i for i in _schedule(tasks, cost)}
            for fut in cf.as_completed(futs):
                ids, js = plan[futs[fut]]
                try:
                    parts, vals, made = fut.result()
                except Exception as exc:  # a worker that died is reported, never aborts
                    parts = [(cid, Outcome(Verdict.ERROR, "", "", f"worker failed: {exc}"), 0.0)
                             for cid in ids]
                    vals = [f"{extra[j].id}: ERROR worker failed: {exc}" for j in js]
                    made = []
                if take is not None:
                    for value in made:
                        take(value)
                for cid, outcome, secs in parts:
                    done[cid] = ClaimResult(by_id[cid], outcome, secs)
                    if progress is not None:
                        progress(len(done) + len(finished), total, by_id[cid])
                for j, val in zip(js, vals):
                    finished[j] = val
                    if progress is not None:
                        progress(len(done) + len(finished), total, extra[j])
        results = [done[c.id] for c in claims]
        values = [finished[k] for k in range(len(extra))]
    if progress is not None and total:
        progress(total, total, extra[-1] if extra else claims[-1])
    return results, values
