"""Known answers of the four verdicts: one fixture per verdict, and the power that an inconclusive one states."""

from __future__ import annotations

import numpy as np
import pytest

from legbots_cli.report import rank_tests
from legbots_cli.report.base import Finding
from legbots_cli.report.verdicts import (
    CONTRADICTED,
    HELD,
    INCONCLUSIVE,
    NOT_TESTABLE,
    Verdict,
    decide,
    simulated_power,
)

FAST = np.arange(10.0)  # 0..9 s: clearly faster than SLOW
SLOW = np.arange(10.0) + 20.0  # 20..29 s


def test_held_when_significant_in_the_claimed_direction() -> None:
    v = decide(rank_tests.less(FAST, SLOW), rank_tests.less(SLOW, FAST))
    assert v.label == HELD


def test_contradicted_when_significant_against_it() -> None:
    v = decide(rank_tests.less(SLOW, FAST), rank_tests.less(FAST, SLOW))
    assert v.label == CONTRADICTED


def test_inconclusive_states_its_power() -> None:
    a, b = np.array([1.0, 3, 5, 7, 9, 11]), np.array([2.0, 4, 6, 8, 10, 12])
    fwd, rev = rank_tests.less(a, b), rank_tests.less(b, a)
    power = simulated_power(rank_tests.less, a, b, np.random.default_rng(0), n_sim=200)
    v = decide(fwd, rev, power=power, effect="the observed effect")
    assert v.label == INCONCLUSIVE
    assert 0.0 <= power < 0.5  # a one-rank shift is nearly undetectable at 6 vs 6
    assert v.text().startswith("inconclusive (power ") and "n = 6 vs 6" in v.text()


def test_not_testable_when_the_smallest_p_is_not_below_alpha() -> None:
    # 2 vs 2: the smallest one-sided Mann-Whitney p is 1/C(4, 2) = 0.167 >= 0.05, whatever the data
    v = decide(
        rank_tests.less(np.array([0.0, 1]), np.array([5.0, 6])), rank_tests.less(np.array([5.0, 6]), np.array([0.0, 1]))
    )
    assert v.label == NOT_TESTABLE


def test_wrong_direction_blocks_held() -> None:
    v = decide(rank_tests.less(FAST, SLOW), direction_ok=False)
    assert v.label == INCONCLUSIVE


def test_power_grows_with_n() -> None:
    rng = np.random.default_rng(1)
    a, b = rng.normal(0.0, 1.0, 12), rng.normal(0.8, 1.0, 12)
    p_small = simulated_power(rank_tests.less, a, b, np.random.default_rng(2), n_a=5, n_b=5, n_sim=300)
    p_big = simulated_power(rank_tests.less, a, b, np.random.default_rng(2), n_a=40, n_b=40, n_sim=300)
    assert p_big > p_small


def test_unknown_label_refused_and_finding_prints_the_verdict() -> None:
    with pytest.raises(ValueError):
        Verdict("not reproduced")
    f = Finding("claim", "src", held=False, evidence="", verdict=Verdict(CONTRADICTED))
    assert f.text() == CONTRADICTED
    assert Finding("claim", "src", held=True, evidence="").text() == HELD
