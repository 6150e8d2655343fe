"""Replicate statistics for reports: median with a 95 % percentile-bootstrap interval, deterministic."""

from __future__ import annotations

import numpy as np
import pandas as pd

BOOTSTRAP_SEED = 20111  # fixed so reports diff cleanly
N_BOOTSTRAP = 2000


def median_ci(values: np.ndarray | pd.Series, level: float = 0.95) -> tuple[float, float, float]:
    """Median and a percentile-bootstrap interval of the median (NaNs dropped; NaN if empty).

    +inf is kept as a value (e.g. "not reached"): bootstrap medians of two equal middle values are taken as is
    and the quantiles use the inverted-CDF rule, so an infinite bound never turns into NaN."""
    x = np.asarray(pd.Series(values, dtype="float64").dropna())
    if x.size == 0:
        return (float("nan"),) * 3
    med = float(np.median(x))
    if x.size == 1:
        return med, med, med
    rng = np.random.default_rng(BOOTSTRAP_SEED)
    boots = np.sort(rng.choice(x, size=(N_BOOTSTRAP, x.size), replace=True), axis=1)
    lo_i, hi_i = (x.size - 1) // 2, x.size // 2
    with np.errstate(invalid="ignore"):
        meds = np.where(boots[:, lo_i] == boots[:, hi_i], boots[:, lo_i], (boots[:, lo_i] + boots[:, hi_i]) / 2)
    lo, hi = np.quantile(meds, [(1 - level) / 2, 1 - (1 - level) / 2], method="inverted_cdf")
    return med, float(lo), float(hi)


def fmt_ci(med: float, lo: float, hi: float, digits: int = 2) -> str:
    """'12.3 [10.1, 14.0]', or 'n/a' when there is no value."""
    if not np.isfinite(med):
        return "n/a"
    return f"{med:.{digits}f} [{lo:.{digits}f}, {hi:.{digits}f}]"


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
