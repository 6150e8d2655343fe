"""Log-rank and Holm: hand-computed known answers, scipy's log-rank as a cross-check, the smallest reachable p."""

from __future__ import annotations

import math

import numpy as np
import pytest

from legbots_cli.report.survival import holm, logrank_min_p, logrank_sooner, logrank_z


def test_logrank_known_answer_with_ties_and_censoring() -> None:
    """a: events at 1, 2, censored at 3; b: event at 2, censored at 4, 4.  By hand: t=1 O-E 0.5, V 0.25; t=2 (a tie
    across groups) O-E 0.2, V 0.36; Z = 0.7 / sqrt(0.61)."""
    z = logrank_z(np.array([1, 2, 3]), np.array([1, 1, 0], bool), np.array([2, 4, 4]), np.array([1, 0, 0], bool))
    assert z == pytest.approx(0.7 / math.sqrt(0.61))
    r = logrank_sooner(np.array([1, 2, 3]), np.array([1, 1, 0], bool), np.array([2, 4, 4]), np.array([1, 0, 0], bool))
    assert r.p_value == pytest.approx(0.5 * math.erfc(z / math.sqrt(2)))
    rev = logrank_sooner(np.array([2, 4, 4]), np.array([1, 0, 0], bool), np.array([1, 2, 3]), np.array([1, 1, 0], bool))
    assert rev.p_value == pytest.approx(1.0 - r.p_value)


def test_logrank_matches_scipy_two_sided() -> None:
    from scipy.stats import CensoredData, logrank

    rng = np.random.default_rng(4)
    ta, tb = rng.integers(1, 12, 25), rng.integers(3, 14, 25)
    ea, eb = ta <= 10, tb <= 10
    ta, tb = np.minimum(ta, 11), np.minimum(tb, 11)
    z = logrank_z(ta, ea, tb, eb)
    ref = logrank(CensoredData(uncensored=ta[ea], right=ta[~ea]), CensoredData(uncensored=tb[eb], right=tb[~eb]))
    assert abs(z) == pytest.approx(abs(float(ref.statistic)))
    assert z > 0  # a's events come earlier


def test_logrank_extremes() -> None:
    ev, none = np.ones(5, bool), np.zeros(5, bool)
    best = logrank_sooner(np.ones(5), ev, np.full(5, 11), none)
    assert best.p_value == pytest.approx(logrank_min_p(5, 5)) and best.p_min == pytest.approx(
        0.5 * math.erfc(3 / 2**0.5)
    )
    assert logrank_sooner(np.full(5, 11), none, np.full(5, 11), none).p_value == 1.0


def test_holm_known_answer() -> None:
    assert holm([0.01, 0.04, 0.03]) == pytest.approx([0.03, 0.06, 0.06])
    assert holm([0.2, math.nan])[0] == pytest.approx(0.2) and math.isnan(holm([0.2, math.nan])[1])
    assert holm([0.5, 0.6]) == pytest.approx([1.0, 1.0])
