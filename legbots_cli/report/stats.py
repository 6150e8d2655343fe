"""Replicate statistics for reports: median with a distribution-free 95 % interval from order statistics."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

CI_TEXT = (
    "95 % distribution-free interval of the median (order statistics, binomial coverage >= 95 %; none below 6 values)"
)
MIN_N_FOR_INTERVAL: int = 6  # 1 - 2 * 0.5**n >= 0.95 needs n >= 6 (the widest interval is [min, max])


def median_ci(values: np.ndarray | pd.Series, level: float = 0.95) -> tuple[float, float, float]:
    """Median and a distribution-free interval [x_(k), x_(n-k+1)] with coverage >= `level` (NaNs dropped).

    The bounds are NaN when n is too small for any interval to reach the level (n < 6 at 95 %); +inf values
    (e.g. "not reached") are kept and order like any value. Deterministic (no resampling)."""
    x = np.sort(np.asarray(pd.Series(values, dtype="float64").dropna()))
    n = x.size
    if n == 0:
        return (math.nan,) * 3
    med = (
        float(np.median(x))
        if np.isfinite(x).all()
        else float(x[(n - 1) // 2] if n % 2 else _mid(x[n // 2 - 1], x[n // 2]))
    )
    k = interval_rank(n, level)
    if k == 0:
        return med, math.nan, math.nan
    return med, float(x[k - 1]), float(x[n - k])


def _mid(a: float, b: float) -> float:
    return a if a == b else (a + b) / 2


def interval_rank(n: int, level: float = 0.95) -> int:
    """Largest k with P(x_(k) <= median <= x_(n-k+1)) >= level for n continuous values (0: no such k)."""
    from scipy.stats import binom  # here, not at the top: every CLI start would pay ~1 s for scipy.stats

    best = 0
    for k in range(1, n // 2 + 1):
        coverage = 1.0 - 2.0 * float(binom.cdf(k - 1, n, 0.5))
        if coverage >= level:
            best = k
        else:
            break
    return best


def fmt_value(v: float, digits: int = 2, inf_text: str = "not reached") -> str:
    """One value: 'n/a' for NaN, `inf_text` for +inf."""
    if math.isnan(v):
        return "n/a"
    if math.isinf(v):
        return inf_text
    return f"{v:.{digits}f}"


def fmt_ci(med: float, lo: float, hi: float, digits: int = 2, inf_text: str = "not reached") -> str:
    """'12.3 [10.1, 14.0]'; '12.3 (n too small for an interval)' without bounds; 'n/a' without a value."""
    if math.isnan(med):
        return "n/a"
    m = fmt_value(med, digits, inf_text)
    if math.isnan(lo) or math.isnan(hi):
        return f"{m} (n < {MIN_N_FOR_INTERVAL}: no interval)"
    return f"{m} [{fmt_value(lo, digits, inf_text)}, {fmt_value(hi, digits, inf_text)}]"


def summarise(df: pd.DataFrame, keys: list[str], metrics: list[str], digits: int = 2) -> pd.DataFrame:
    """One row per condition: n and 'median [lo, hi]' of each metric."""
    rows = []
    groups = df.groupby(keys, sort=False, dropna=False) if keys else [((), df)]
    for key, g in groups:
        key = key if isinstance(key, tuple) else (key,)
        row = dict(zip(keys, key, strict=False))
        row["n"] = len(g)
        for m in metrics:
            row[m] = fmt_ci(*median_ci(g[m]), digits=digits)
        rows.append(row)
    return pd.DataFrame(rows)
