"""The sea-star learning comparison's pre-registered analysis (experiments/preregistration/seastar_learning.md):
episodes to criterion, one-sided log-rank tests, the Fig. 10 learning test, Holm over the report's claims, and
four-way verdicts with their power.

Claims (the family Holm adjusts over, alpha = 0.05):
  C1 (primary)  hybrid reaches the criterion in fewer episodes than competitive (the paper's Conclusion);
  C2            hybrid reaches it in fewer episodes than the monolithic FQL (the Introduction's argument);
  F10           under hybrid coordination the robots learn to find the light: they arrive more often in the last
                third of their episodes than in the first (Fig. 10 and the Conclusion), one arm, not pooled.
Each claim is tested in both directions; its two-sided p = min(1, 2 min(p_forward, p_reverse)) enters Holm; a
claim is held when its adjusted p < alpha and the forward test is the smaller, contradicted when the reverse one
is, else inconclusive with the power of the forward test at this n against the observed effect, at the one-sided
level alpha / (2 m) (the Bonferroni bound of Holm's steps, m the family size)."""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import pandas as pd

from legbots_cli.report.rank_tests import TestResult, paired_less
from legbots_cli.report.survival import logrank_sooner
from legbots_cli.report.verdicts import ALPHA, Verdict, decide, resample_pairs, simulated_power
from legbots_cli.results.multiplicity import holm

WINDOW: int = 2  # criterion: this many consecutive episodes that reach the light (pre-registered)
N_SIM: int = 2000  # bootstrap resamples of a power estimate
POWER_SEED: int = 20  # the power estimates' own generator (issue 20), so a report is reproducible


def episodes_to_criterion(e: pd.DataFrame, window: int = WINDOW) -> int:
    """First episode that starts `window` consecutive arrivals of one robot; n_episodes + 1 when it never does
    (censored at its last episode)."""
    e = e.sort_values("episode")
    hit = e["success"].astype(bool).to_numpy()
    for i in range(0, len(hit) - window + 1):
        if hit[i : i + window].all():
            return int(e["episode"].iloc[i])
    return len(hit) + 1


def etc_by_arm(eps: pd.DataFrame, window: int = WINDOW) -> dict[str, np.ndarray]:
    """Episodes to criterion of every robot, per coordinator."""
    return {
        str(k): np.array([episodes_to_criterion(u, window) for _, u in g.groupby("unit_id", sort=True)])
        for k, g in eps.groupby("coordinator", sort=True)
    }


def sooner(n_episodes: int) -> Callable[[np.ndarray, np.ndarray], TestResult]:
    """One-sided log-rank of 'a meets the criterion sooner than b' on episodes to criterion (> n_episodes:
    censored)."""

    def test(a: np.ndarray, b: np.ndarray) -> TestResult:
        a, b = np.asarray(a, float), np.asarray(b, float)
        return logrank_sooner(np.minimum(a, n_episodes), a <= n_episodes, np.minimum(b, n_episodes), b <= n_episodes)

    return test


def thirds(eps: pd.DataFrame) -> tuple[np.ndarray, np.ndarray]:
    """Per robot, the arrivals in its first and in its last third of episodes (n_episodes // 3 each)."""
    n = int(eps["episode"].max())
    k = max(1, n // 3)
    first, last = [], []
    for _, u in eps.groupby("unit_id", sort=True):
        s = u.set_index("episode")["success"].astype(bool)
        first.append(int(s.loc[1:k].sum()))
        last.append(int(s.loc[n - k + 1 : n].sum()))
    return np.array(first, float), np.array(last, float)


@dataclass(frozen=True)
class Claim:
    """One tested claim: its name, the forward (paper's direction) and reverse one-sided tests, the power function
    of the forward test at a one-sided level, and the evidence text."""

    key: str
    forward: TestResult
    reverse: TestResult
    power: Callable[[float], float]
    evidence: str


def comparison_claim(key: str, a: np.ndarray, b: np.ndarray, n_episodes: int, names: tuple[str, str]) -> Claim:
    """Claim 'arm a meets the criterion sooner than arm b' (C1, C2)."""
    test = sooner(n_episodes)
    fwd, rev = test(a, b), test(b, a)
    met_a, met_b = int((a <= n_episodes).sum()), int((b <= n_episodes).sum())

    def power(level: float) -> float:
        return simulated_power(test, a, b, np.random.default_rng(POWER_SEED), n_sim=N_SIM, alpha=level)

    ev = (
        f"criterion ({WINDOW} consecutive arrivals) met by {met_a}/{a.size} {names[0]} and {met_b}/{b.size} "
        f"{names[1]} robots within {n_episodes} episodes; median episodes to criterion {_med(a, n_episodes)} vs "
        f"{_med(b, n_episodes)}; {fwd.text()}, reverse p = {rev.p_value:.3f}"
    )
    return Claim(key, fwd, rev, power, ev)


def learning_claim(key: str, eps: pd.DataFrame) -> Claim:
    """Claim F10: the arm's robots arrive more often in their last third of episodes than in their first."""
    first, last = thirds(eps)
    fwd, rev = paired_less(first, last), paired_less(last, first)

    def power(level: float) -> float:  # resample robots (pairs kept), at this n
        rng = np.random.default_rng(POWER_SEED)
        draw = resample_pairs(first, last)
        return simulated_power(paired_less, first, last, rng, n_sim=N_SIM, alpha=level, draw=draw)

    k = max(1, int(eps["episode"].max()) // 3)
    ev = (
        f"arrivals per robot in episodes 1-{k}: mean {first.mean():.2f}, in the last {k}: mean {last.mean():.2f} "
        f"({first.size} robots; {int((last > first).sum())} improved, {int((last < first).sum())} worsened); "
        f"{fwd.text()}, reverse p = {rev.p_value:.3f}"
    )
    return Claim(key, fwd, rev, power, ev)


def _med(v: np.ndarray, n: int) -> str:
    m = float(np.median(v))
    return "never" if m > n else f"{m:g}"


def decide_family(
    claims: list[Claim], alpha: float = ALPHA, family_size: int | None = None
) -> dict[str, tuple[Verdict, float, float]]:
    """Holm over the claims' two-sided p; per claim its verdict, Holm-adjusted p and power (NaN unless
    inconclusive).  family_size > len(claims): the pre-registered family had claims this run could not test; each
    enters Holm with p = 1, so the correction stays the pre-registered one."""
    two = [
        min(1.0, 2.0 * min(c.forward.p_value, c.reverse.p_value))
        if np.isfinite(c.forward.p_value) and np.isfinite(c.reverse.p_value)
        else math.nan
        for c in claims
    ]
    untested = max(0, (family_size or 0) - len(claims))
    adj = holm(two + [1.0] * untested)[: len(two)]
    m = sum(np.isfinite(two)) + untested
    out: dict[str, tuple[Verdict, float, float]] = {}
    for c, q in zip(claims, adj, strict=True):
        fwd_wins = c.forward.p_value <= c.reverse.p_value
        p_min = min(1.0, 2.0 * max(m, 1) * c.forward.p_min)
        f = TestResult(q if fwd_wins else 1.0, p_min, c.forward.name + ", Holm-adjusted", c.forward.n)
        r = TestResult(1.0 if fwd_wins else q, p_min, c.reverse.name + ", Holm-adjusted", c.reverse.n)
        pre = decide(f, r, alpha=alpha)
        power = math.nan
        if pre.label == "inconclusive":
            power = c.power(alpha / (2 * max(m, 1)))
        v = decide(f, r, power=power, effect="the observed effect", alpha=alpha)
        out[c.key] = (v, q, power)
    return out
