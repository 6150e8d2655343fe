"""Verdicts of report findings: "held", "not reproduced" or "not testable at this n", and the helpers that decide."""

from __future__ import annotations

import numpy as np

from legbots_cli.report.rank_tests import TestResult

ALPHA: float = 0.05  # a directional claim holds when its one-sided test's p-value is below this level
HELD, NOT_REPRODUCED, NOT_TESTABLE = "held", "not reproduced", "not testable at this n"


def label(held: bool | None) -> str:
    """The verdict text of a finding's `held` value (None: the data cannot decide the claim at this n)."""
    return {True: HELD, False: NOT_REPRODUCED, None: NOT_TESTABLE}[held]


def testable(*tests: TestResult, alpha: float = ALPHA) -> bool:
    """Every test can reach p < alpha at its sample sizes."""
    return all(np.isfinite(t.p_min) and t.p_min < alpha for t in tests)


def by_test(test: TestResult, direction_ok: bool = True, alpha: float = ALPHA) -> bool | None:
    """Held if p < alpha (and the effect points the claimed way); None if no data at this n could pass."""
    if not testable(test, alpha=alpha):
        return None
    return bool(np.isfinite(test.p_value) and test.p_value < alpha and direction_ok)


def all_of(verdicts: list[bool | None]) -> bool | None:
    """A claim over several parts: not reproduced if any part fails, untestable if any part cannot be tested."""
    if not verdicts:
        return None
    if any(v is False for v in verdicts):
        return False
    if any(v is None for v in verdicts):
        return None
    return True


def by_interval(lo: float, hi: float, above: float | None = None, below: float | None = None) -> bool | None:
    """Held if the interval lies above `above` (or below `below`); None when n gave no interval."""
    if np.isnan(lo) or np.isnan(hi):
        return None
    if above is not None:
        return bool(lo > above)
    if below is not None:
        return bool(hi < below)
    raise ValueError("by_interval needs above or below")
