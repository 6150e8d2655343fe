"""Censored times for notebooks: a time where the goal was reached, +inf where it was not, and medians that say
"not reached" (the reports' convention: report/coordination.py `_times`, report/stats.median_ci)."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

NOT_REACHED = "not reached"


def reached_times(df: pd.DataFrame, time: str = "time_to_target_s", reached: str = "success") -> pd.Series:
    """Each row's time where it reached the goal (`reached` true), +inf where it did not (a NaN time counts as
    not reached too). A plain `.median()` of the raw column skips the NaNs and so averages over the others only."""
    t = df[time].astype(float)
    ok = df[reached].astype(bool) if reached in df.columns else t.notna()
    return t.where(ok & t.notna(), math.inf)


def median_time(times: pd.Series | np.ndarray) -> float:
    """The median of censored times (+inf when at least half did not reach the goal)."""
    x = np.sort(np.asarray(times, dtype=float))
    if x.size == 0:
        return math.nan
    n = x.size
    lo, hi = x[(n - 1) // 2], x[n // 2]
    return float(lo if lo == hi else (lo + hi) / 2)


def time_text(v: float, digits: int = 1) -> str:
    """'24.4', 'not reached', or 'n/a' (no values)."""
    if math.isnan(v):
        return "n/a"
    return NOT_REACHED if math.isinf(v) else f"{v:.{digits}f}"


def median_reached(
    df: pd.DataFrame, by: list[str], time: str = "time_to_target_s", reached: str = "success", digits: int = 1
) -> pd.DataFrame:
    """One row per condition (`by`, first-seen order): n, how many reached, the median of the censored times
    (`median_s`, +inf = not reached) and the same as text (`median`: 'not reached' stated, never the mean of the
    others)."""
    d = df.assign(_t=reached_times(df, time, reached))
    rows = []
    for key, g in d.groupby(by, sort=False):
        key = key if isinstance(key, tuple) else (key,)
        med = median_time(g["_t"])
        n_ok = int(np.isfinite(g["_t"]).sum())
        rows.append(
            {
                **dict(zip(by, key, strict=True)),
                "n": len(g),
                "reached": n_ok,
                "median_s": med,
                "median": time_text(med, digits),
            }
        )
    return pd.DataFrame(rows)
