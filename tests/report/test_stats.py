"""report/stats.py: known answers of the bootstrap median interval, its +inf handling, formatting and summaries."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

from legbots_cli.report.stats import fmt_ci, median_ci, summarise


def test_empty_and_single_values() -> None:
    assert all(math.isnan(v) for v in median_ci([]))
    assert all(math.isnan(v) for v in median_ci([float("nan")]))
    assert median_ci([4.5]) == (4.5, 4.5, 4.5)
    assert median_ci(np.full(9, 2.0)) == (2.0, 2.0, 2.0)


def test_two_values_known_interval() -> None:
    # bootstrap medians of [0, 10]: 0 (p = 1/4), 5 (1/2), 10 (1/4): the 2.5 % and 97.5 % quantiles are 0 and 10
    assert median_ci([0.0, 10.0]) == (5.0, 0.0, 10.0)


def test_interval_brackets_the_median_and_is_deterministic() -> None:
    x = np.arange(1.0, 22.0)  # median 11
    med, lo, hi = median_ci(x)
    assert med == 11.0 and 1.0 <= lo < 11.0 < hi <= 21.0
    assert median_ci(x) == (med, lo, hi)
    assert median_ci(pd.Series(x)) == (med, lo, hi)
    narrow = median_ci(x, level=0.5)
    assert lo <= narrow[1] <= narrow[2] <= hi


def test_infinity_stays_infinite_never_nan() -> None:
    med, lo, hi = median_ci([1.0, math.inf, math.inf])
    assert med == math.inf and hi == math.inf and not math.isnan(lo)
    med, lo, hi = median_ci([1.0, 2.0, math.inf, math.inf])  # middle pair (2, inf): median inf
    assert med == math.inf and not any(math.isnan(v) for v in (lo, hi))


def test_fmt_ci() -> None:
    assert fmt_ci(12.3, 10.1, 14.0, digits=1) == "12.3 [10.1, 14.0]"
    assert fmt_ci(float("nan"), 0.0, 1.0) == "n/a"


def test_summarise_one_row_per_condition() -> None:
    df = pd.DataFrame({"home": ["a", "a", "b"], "t_s": [1.0, 3.0, 5.0]})
    s = summarise(df, ["home"], ["t_s"], digits=1)
    assert s.to_dict("records") == [
        {"home": "a", "n": 2, "t_s": "2.0 [1.0, 3.0]"},
        {"home": "b", "n": 1, "t_s": "5.0 [5.0, 5.0]"},
    ]
    assert summarise(df, [], ["t_s"])["n"].tolist() == [3]
