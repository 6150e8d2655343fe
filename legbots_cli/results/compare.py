"""Statistical comparison of two run directories: per condition and metric, medians, difference and a rank test."""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from legbots_cli.results.run import RunData

ID_COLUMNS = {"unit_index", "unit_id", "replicate", "seed", "episode", "trial", "iteration", "time_s", "step", "walk"}


@dataclass(frozen=True)
class Tolerance:
    """Verdict rule. With tolerances: |median_a - median_b| <= atol + rtol * |median_b| passes.
    Without (`statistical`): the two samples pass unless a two-sided Mann-Whitney test gives p < alpha."""

    rtol: float = 0.0
    atol: float = 0.0
    statistical: bool = False
    alpha: float = 0.05


def min_p_two_sided(n1: int, n2: int) -> float:
    """Smallest two-sided exact Mann-Whitney p for n1 vs n2 values: 2 / C(n1 + n2, n1) (twice the one-sided
    report/rank_tests.min_p_mann_whitney; NaN without values)."""
    if n1 < 1 or n2 < 1:
        return math.nan
    return min(1.0, 2.0 / math.comb(n1 + n2, n1))


def different_experiments(a: RunData, b: RunData) -> str | None:
    """Why two runs cannot be compared (they are runs of different experiments), or None."""
    ea, eb = a.experiment, b.experiment
    if ea != eb:
        return f"runs of different experiments ({ea} vs {eb}): compare two runs of one experiment"
    return None


def _p_value(a: np.ndarray, b: np.ndarray) -> float:
    if a.size == 0 or b.size == 0:
        return float("nan")
    if np.array_equal(np.sort(a), np.sort(b)):
        return 1.0
    try:
        from scipy.stats import mannwhitneyu  # imported on use: scipy.stats costs every CLI start ~1 s

        return float(mannwhitneyu(a, b, alternative="two-sided").pvalue)
    except ValueError:
        return float("nan")


def compare_runs(a: Path, b: Path, tol: Tolerance, tables: list[str] | None = None) -> pd.DataFrame:
    """One row per (table, condition, metric): n, medians, difference, Mann-Whitney p and the smallest p it can
    reach at these n (`p_min`), pass."""
    ra, rb = RunData(a), RunData(b)
    names = tables or sorted({p.stem for p in a.glob("*.parquet")} & {p.stem for p in b.glob("*.parquet")} - {"steps"})
    keys = list(ra.config.get("grid", {}))
    rows = []
    for name in names:
        if not (ra.has_table(name) and rb.has_table(name)):
            rows.append(
                {
                    "table": name,
                    "condition": "",
                    "metric": "(table)",
                    "n_a": int(ra.has_table(name)),
                    "n_b": int(rb.has_table(name)),
                    "median_a": np.nan,
                    "median_b": np.nan,
                    "diff": np.nan,
                    "p_value": np.nan,
                    "p_min": np.nan,
                    "ok": False,
                }
            )
            continue
        da, db = ra.table(name), rb.table(name)
        k = [c for c in keys if c in da.columns and c in db.columns]
        metrics = [
            c
            for c in da.columns
            if c in db.columns
            and c not in ID_COLUMNS
            and c not in k
            and da[c].dtype.kind in "fiub"
            and db[c].dtype.kind in "fiub"
        ]
        ga = dict(iter(da.groupby(k, sort=True, dropna=False))) if k else {(): da}
        gb = dict(iter(db.groupby(k, sort=True, dropna=False))) if k else {(): db}
        for cond in sorted(set(ga) | set(gb), key=str):
            label = ", ".join(
                f"{kk}={v}" for kk, v in zip(k, cond if isinstance(cond, tuple) else (cond,), strict=False)
            )
            sa, sb = ga.get(cond), gb.get(cond)
            for m in metrics:
                xa = sa[m].astype("float64").to_numpy() if sa is not None else np.array([])
                xb = sb[m].astype("float64").to_numpy() if sb is not None else np.array([])
                na_a, na_b = np.isnan(xa), np.isnan(xb)
                fa, fb = xa[~na_a], xb[~na_b]
                ma = float(np.median(fa)) if fa.size else float("nan")
                mb = float(np.median(fb)) if fb.size else float("nan")
                both_nan = np.isnan(ma) and np.isnan(mb)
                p = _p_value(fa, fb)
                if tol.statistical:
                    ok = len(xa) > 0 and len(xb) > 0 and (both_nan or not p < tol.alpha)
                else:
                    ok = (
                        len(xa) == len(xb)
                        and na_a.sum() == na_b.sum()
                        and (both_nan or (abs(ma - mb) <= tol.atol + tol.rtol * abs(mb)))
                    )
                rows.append(
                    {
                        "table": name,
                        "condition": label,
                        "metric": m,
                        "n_a": len(xa),
                        "n_b": len(xb),
                        "median_a": ma,
                        "median_b": mb,
                        "diff": ma - mb,
                        "p_value": p,
                        "p_min": min_p_two_sided(fa.size, fb.size),
                        "ok": bool(ok),
                    }
                )
    return pd.DataFrame(rows)
