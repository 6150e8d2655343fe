"""Verdicts of report findings - held, contradicted, inconclusive (with its power), not testable at this n - and
the helpers that decide them. `compare` and every reporter share this module."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from legbots_cli.report.rank_tests import TestResult

ALPHA: float = 0.05  # a directional claim holds when its one-sided test's p-value is below this level
HELD, CONTRADICTED, INCONCLUSIVE, NOT_TESTABLE = "held", "contradicted", "inconclusive", "not testable at this n"
NOT_REPRODUCED = "not reproduced"  # the old two-way label of a failed claim; being replaced by the four verdicts
VERDICTS: tuple[str, ...] = (HELD, CONTRADICTED, INCONCLUSIVE, NOT_TESTABLE)


@dataclass(frozen=True)
class Verdict:
    """One of the four verdicts of a finding; an inconclusive one carries the test's power at this n."""

    label: str  # one of VERDICTS
    power: float | None = None  # P(test reaches p < alpha) at this n against `effect` (inconclusive verdicts)
    effect: str = ""  # what the power is computed against: "the observed effect", "the paper's effect", ...
    n: str = ""  # the sample sizes, as the test printed them

    def __post_init__(self) -> None:
        if self.label not in VERDICTS:
            raise ValueError(f"unknown verdict {self.label!r}; one of {', '.join(VERDICTS)}")

    def text(self) -> str:
        """The verdict as printed: 'inconclusive (power 46 % at n = 10 vs 10 against the observed effect)'."""
        if self.label != INCONCLUSIVE or self.power is None or not np.isfinite(self.power):
            return self.label
        against = f" against {self.effect}" if self.effect else ""
        return f"{INCONCLUSIVE} (power {100 * self.power:.0f} % at n = {self.n}{against})"


def decide(
    forward: TestResult,
    reverse: TestResult | None = None,
    *,
    direction_ok: bool = True,
    power: float | None = None,
    effect: str = "",
    alpha: float = ALPHA,
) -> Verdict:
    """Four-way verdict of a directional claim from its one-sided test in the paper's direction (`forward`) and the
    same test the other way (`reverse`): held if forward p < alpha (and the effect points the claimed way),
    contradicted if reverse p < alpha, not testable if neither test can reach alpha at this n, else inconclusive
    with `power` (computed by the caller, e.g. `simulated_power`, against `effect`)."""
    tests = [t for t in (forward, reverse) if t is not None]
    if not any(testable(t, alpha=alpha) for t in tests):
        return Verdict(NOT_TESTABLE, n=forward.n)
    if testable(forward, alpha=alpha) and np.isfinite(forward.p_value) and forward.p_value < alpha and direction_ok:
        return Verdict(HELD, n=forward.n)
    if reverse is not None and testable(reverse, alpha=alpha) and np.isfinite(reverse.p_value):
        if reverse.p_value < alpha:
            return Verdict(CONTRADICTED, n=reverse.n)
    return Verdict(INCONCLUSIVE, power=power, effect=effect, n=forward.n)


def simulated_power(
    test: Callable[[np.ndarray, np.ndarray], TestResult],
    a: np.ndarray,
    b: np.ndarray,
    rng: np.random.Generator,
    n_a: int | None = None,
    n_b: int | None = None,
    n_sim: int = 1000,
    alpha: float = ALPHA,
) -> float:
    """Power of `test` at n_a vs n_b values (default: the observed sizes) against the effect in the samples a, b:
    the share of `n_sim` bootstrap resamples (with replacement, each group from its own sample) with p < alpha."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    if a.size == 0 or b.size == 0:
        return float("nan")
    n_a, n_b = n_a or a.size, n_b or b.size
    hits = 0
    for _ in range(n_sim):
        r = test(rng.choice(a, n_a, replace=True), rng.choice(b, n_b, replace=True))
        hits += bool(np.isfinite(r.p_value) and r.p_value < alpha)
    return hits / n_sim


def label(held: bool | None) -> str:
    """The verdict text of a finding's `held` value (None: the data cannot decide the claim at this n)."""
    return {True: HELD, False: NOT_REPRODUCED, None: NOT_TESTABLE}[held]


def finding_text(held: bool | None, verdict: Verdict | None) -> str:
    """What a finding prints: its four-way verdict when it has one, else the label of its `held` value."""
    return verdict.text() if verdict is not None else label(held)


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
