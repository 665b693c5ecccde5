"""Shared test configuration: Hypothesis profiles, precision reset, the Chapter II report."""
from __future__ import annotations

import os

from flexsym.claims import _BLAS_THREADS

if os.environ.get("PYTEST_XDIST_WORKER"):
    # one worker per core already (-n auto): a multi-threaded BLAS in each only competes
    # for the same cores (as in flexsym reproduce's pool, flexsym.claims._one_blas_thread);
    # set before NumPy is first imported, which reads them once
    for _k in _BLAS_THREADS:
        os.environ.setdefault(_k, "1")

import mpmath
import pytest
from hypothesis import HealthCheck, Phase, settings

# the "explain" phase imports libcst, whose import raises a DeprecationWarning (an error here)
_PHASES = [p for p in Phase if p is not Phase.explain]
settings.register_profile("default", max_examples=60, deadline=None, phases=_PHASES)
settings.register_profile("ci", max_examples=200, deadline=None, derandomize=True, phases=_PHASES,
                          suppress_health_check=[HealthCheck.too_slow])
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "ci" if os.environ.get("CI") else "default"))


@pytest.fixture(autouse=True)
def _restore_precision():
    """Every test starts and ends with mpmath at 15 digits and flint at 53 bits."""
    import flint

    mpmath.mp.dps = 15
    old = flint.ctx.prec
    yield
    mpmath.mp.dps = 15
    flint.ctx.prec = old


@pytest.fixture(scope="session")
def ch2_report(tmp_path_factory):
    """``flexsym reproduce --only CH2`` run once per session: (exit code, output directory).

    tests/test_claims.py and tests/test_report_html.py read the same report (nothing
    writes into it), so the Chapter II claims are computed once, not once per file (once
    per pytest-xdist worker).  In one process (``--jobs 1``): the xdist workers already
    fill the cores, and a pool of its own would only add its start-up (alone on the
    machine: 21.8 s CPU with one process, 28.8 s with two).  That the report does not
    depend on ``--jobs`` is ``test_deterministic_output``'s check.
    """
    from flexsym.cli import main

    out = tmp_path_factory.mktemp("ch2_report")
    rc = main(["reproduce", "--only", "CH2", "--out", str(out), "--quiet", "--jobs", "1"])
    return rc, out
