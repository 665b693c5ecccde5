"""Shared test configuration: Hypothesis profiles, precision reset."""
from __future__ import annotations

import os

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
