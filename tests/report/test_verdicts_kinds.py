"""Known answers of the verdict helpers every reporter uses: a fixture per verdict for each kind of claim (two
samples, rates, pairs, trends, intervals, exact measurements, claims over several parts)."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from legbots_cli.report import rank_tests as rt
from legbots_cli.report.qlearning import findings as Q
from legbots_cli.report.qlearning import paper_values as q_paper
from legbots_cli.report.verdicts import (
    CONTRADICTED,
    HELD,
    INCONCLUSIVE,
    MINIMAL,
    NOT_TESTABLE,
    OBSERVED,
    Verdict,
    combine,
    exact,
    interval,
    paired,
    rates,
    trend,
    two_sample,
)

LOW, HIGH = np.arange(8.0), np.arange(8.0) + 20.0
MIXED_A, MIXED_B = np.array([1.0, 3, 5, 7, 9, 11]), np.array([2.0, 4, 6, 8, 10, 12])


def test_two_sample_four_ways() -> None:
    assert two_sample(rt.less, LOW, HIGH)[1].label == HELD
    assert two_sample(rt.less, HIGH, LOW)[1].label == CONTRADICTED
    assert two_sample(rt.less, LOW[:2], HIGH[:2])[1].label == NOT_TESTABLE  # 2 vs 2: p >= 1/6
    t, v = two_sample(rt.less, MIXED_A, MIXED_B)
    assert v.label == INCONCLUSIVE and v.effect == OBSERVED and v.power is not None and v.power < 0.5
    assert t.n == "6 vs 6"


def test_power_against_the_papers_effect_is_used_and_named() -> None:
    _, big = two_sample(rt.less, MIXED_A, MIXED_B, paper_shift=100.0, paper_effect="Table 1's 100 s")
    _, none = two_sample(rt.less, MIXED_A, MIXED_B, paper_shift=0.0, paper_effect="Table 1's 0 s")
    assert big.label == INCONCLUSIVE and big.power == pytest.approx(1.0) and "Table 1's 100 s" in big.text()
    assert none.power is not None and none.power < 0.15  # no effect: the test fires at about its level


def test_wrong_direction_gets_the_stated_minimal_effect() -> None:
    _, v = two_sample(rt.less, MIXED_B, MIXED_A)  # observed effect points against the claim, not significant
    assert v.label == INCONCLUSIVE and v.effect == MINIMAL and "0.5 pooled standard deviation" in v.text()


def test_rates_four_ways() -> None:
    yes, no = np.ones(8, bool), np.zeros(8, bool)
    assert rates(yes, no)[1].label == HELD
    assert rates(no, yes)[1].label == CONTRADICTED
    assert rates(yes[:2], no[:2])[1].label == NOT_TESTABLE
    v = rates(np.array([1, 1, 1, 0, 0, 0, 0, 0], bool), np.array([1, 0, 0, 0, 0, 0, 0, 0], bool))[1]
    assert v.label == INCONCLUSIVE and v.power is not None and 0.0 < v.power < 0.8


def test_paired_four_ways() -> None:
    before = np.arange(10.0) + 10
    assert paired(rt.paired_less, before - 5, before)[1].label == HELD
    assert paired(rt.paired_less, before + 5, before)[1].label == CONTRADICTED
    assert paired(rt.paired_less, before[:3] - 5, before[:3])[1].label == NOT_TESTABLE  # 1/2^3 = 0.125
    noisy = before + np.array([-1.0, 1, -1, 1, -1, 1, -2, 2, -1, 0.5])
    v = paired(rt.paired_less, noisy, before, paper_shift=8.0, paper_effect="Table 2's 15 -> 7 s")[1]
    assert v.label == INCONCLUSIVE and v.power is not None and v.power > 0.9 and "Table 2" in v.text()


def test_trend_four_ways() -> None:
    x = np.repeat([0.25, 0.5, 0.75, 1.0], 4)
    assert trend(x, -x, -1)[2].label == HELD
    assert trend(x, x, -1)[2].label == CONTRADICTED
    assert trend(np.array([1.0, 2, 3]), np.array([3.0, 2, 1]), -1)[2].label == NOT_TESTABLE  # 1/3! = 0.167
    y = np.array([3.0, 1, 2, 4, 2, 3, 1, 4, 1, 3, 4, 2, 2, 1, 3, 4])
    assert trend(x, y, -1)[2].label == INCONCLUSIVE


def test_interval_four_ways() -> None:
    assert interval(np.arange(1.0, 11), above=0.0).label == HELD
    assert interval(-np.arange(1.0, 11), above=0.0).label == CONTRADICTED
    assert interval(np.arange(1.0, 6), above=0.0).label == NOT_TESTABLE  # n < 6: no interval
    v = interval(np.arange(-3.0, 7), above=0.0)
    assert v.label == INCONCLUSIVE and v.power is not None and v.effect == OBSERVED
    assert interval(np.full(10, 1.0) + np.linspace(-0.05, 0.05, 10), within=(0.85, 1.15)).label == HELD
    assert interval(np.full(10, 2.0) + np.linspace(-0.05, 0.05, 10), within=(0.85, 1.15)).label == CONTRADICTED


def test_exact_and_combined_claims() -> None:
    assert exact(True).label == HELD and exact(False).label == CONTRADICTED
    h, c, t = Verdict(HELD), Verdict(CONTRADICTED), Verdict(NOT_TESTABLE)
    i1, i2 = Verdict(INCONCLUSIVE, power=0.5, effect="x", n="5"), Verdict(INCONCLUSIVE, power=0.4, effect="x", n="5")
    assert combine([h, h]).label == HELD
    assert combine([h, i1, c]).label == CONTRADICTED
    assert combine([h, i1, t]).label == NOT_TESTABLE
    both = combine([h, i1, i2])
    assert both.label == INCONCLUSIVE and both.power == pytest.approx(0.2)
    assert combine([]).label == NOT_TESTABLE


def _sides(lefts: int, rights: int) -> pd.DataFrame:
    n = lefts + rights
    return pd.DataFrame(
        {
            "unit_id": [f"u{i}" for i in range(n)],
            "trial": 1,
            "success": True,
            "start_x_m": 1.0,
            "final_x_m": [0.5] * lefts + [1.5] * rights,
        }
    )


@pytest.mark.parametrize(
    "lefts,rights,expect",
    [(2, 3, HELD), (7, 0, CONTRADICTED), (3, 0, INCONCLUSIVE), (1, 0, NOT_TESTABLE)],
)
def test_robots_differ_four_ways(lefts: int, rights: int, expect: str) -> None:
    f = Q.robots_differ(_sides(lefts, rights), q_paper()["findings"])
    assert f.verdict is not None and f.verdict.label == expect
    if expect == INCONCLUSIVE:
        assert f.verdict.power == pytest.approx(1 - 2 * 0.5**3)


def test_share_of_successes_is_tested_not_counted() -> None:
    """'at least half succeed' over sampled units: an exact binomial test, so 2 of 3 decides nothing."""
    from legbots_cli.report.verdicts import share

    assert share(2, 3)[1].label == NOT_TESTABLE  # smallest p at n = 3 is 0.5^3 = 0.125, either way
    assert share(0, 3)[1].label == NOT_TESTABLE
    assert share(6, 6)[1].label == HELD  # p = 1/64
    assert share(0, 6)[1].label == CONTRADICTED
    assert share(4, 18)[1].label == CONTRADICTED  # P(X <= 4 | 18, 0.5) = 0.015
    test, v = share(10, 18)
    assert v.label == INCONCLUSIVE and 0.0 < (v.power or 0.0) < 0.5 and test.p_value > 0.05
