"""report/stats.py: known answers of the order-statistic median interval, its +inf handling, formatting, summaries."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

from legbots_cli.report.stats import fmt_ci, interval_rank, median_ci, summarise


def test_empty_and_single_values() -> None:
    assert all(math.isnan(v) for v in median_ci([]))
    assert all(math.isnan(v) for v in median_ci([float("nan")]))
    med, lo, hi = median_ci([4.5])
    assert med == 4.5 and math.isnan(lo) and math.isnan(hi)  # one value: no interval, not [x, x]
    assert median_ci(np.full(9, 2.0)) == (2.0, 2.0, 2.0)


def test_known_ranks() -> None:
    # coverage of [x_(k), x_(n-k+1)] is 1 - 2 P(Bin(n, 1/2) <= k - 1)
    assert [interval_rank(n) for n in (5, 6, 8, 9, 10, 17, 20)] == [0, 1, 1, 2, 2, 5, 6]
    assert median_ci([0.0, 10.0, 20.0, 30.0, 40.0, 50.0]) == (25.0, 0.0, 50.0)


def test_interval_brackets_the_median_and_is_deterministic() -> None:
    x = np.arange(1.0, 22.0)  # median 11
    med, lo, hi = median_ci(x)
    assert med == 11.0 and 1.0 <= lo < 11.0 < hi <= 21.0
    assert median_ci(x) == (med, lo, hi)
    assert median_ci(pd.Series(x)) == (med, lo, hi)
    narrow = median_ci(x, level=0.5)
    assert lo <= narrow[1] <= narrow[2] <= hi


def test_infinity_stays_infinite_never_nan() -> None:
    med, lo, hi = median_ci([1.0, 2.0, 3.0, 4.0, math.inf, math.inf, math.inf])
    assert med == 4.0 and lo == 1.0 and hi == math.inf
    med, lo, hi = median_ci([1.0, 2.0, 3.0, math.inf, math.inf, math.inf])  # middle pair (3, inf): median inf
    assert med == math.inf and lo == 1.0 and hi == math.inf


def test_fmt_ci() -> None:
    assert fmt_ci(12.3, 10.1, 14.0, digits=1) == "12.3 [10.1, 14.0]"
    assert fmt_ci(float("nan"), 0.0, 1.0) == "n/a"
    assert fmt_ci(3.0, math.nan, math.nan, digits=0) == "3 (n < 6: no interval)"


def test_summarise_one_row_per_condition() -> None:
    df = pd.DataFrame({"home": ["a"] * 6 + ["b"], "time_s": [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 5.0]})
    s = summarise(df, ["home"], ["time_s"], digits=1)
    assert s.to_dict("records") == [
        {"home": "a", "n": 6, "time_s": "3.5 [1.0, 6.0]"},
        {"home": "b", "n": 1, "time_s": "5.0 (n < 6: no interval)"},
    ]
    assert summarise(df, [], ["time_s"])["n"].tolist() == [7]
