"""Time-to-event test for report findings: the one-sided log-rank test on censored, tied event times.

Log-rank (Mantel 1966; Peto & Peto 1972), computed by `scipy.stats.logrank`: at each distinct event time t with
n_a, n_b at risk and d_a, d_b events, E_a = d n_a / n, V = d (n_a n_b / n^2) (n - d) / (n - 1);
Z = sum (d_a - E_a) / sqrt(sum V), asymptotic normal reference (not an exact permutation p). Ties are handled by the
hypergeometric variance; a censored value counts as at risk at its own time. One-sided: "a reaches the event
sooner" is scipy's `alternative="greater"` (a's hazard greater). Holm's adjustment: `results.multiplicity.holm`."""

from __future__ import annotations

import math

import numpy as np
from scipy.stats import CensoredData, logrank

from legbots_cli.report.rank_tests import TestResult

NAME: str = "one-sided log-rank"


def _z_to_p_upper(z: float) -> float:
    """P(N(0, 1) >= z)."""
    return 0.5 * math.erfc(z / math.sqrt(2.0))


def logrank_min_p(n_a: int, n_b: int) -> float:
    """Smallest one-sided log-rank p at these sizes: every a event at the first time, every b censored after it
    (Z = sqrt(n_a + n_b - 1))."""
    if n_a < 1 or n_b < 1:
        return math.nan
    return _z_to_p_upper(math.sqrt(n_a + n_b - 1))


def _censored(t: np.ndarray, e: np.ndarray) -> CensoredData:
    t, e = np.asarray(t, float), np.asarray(e, bool)
    return CensoredData(uncensored=t[e], right=t[~e])


def logrank_sooner(t_a: np.ndarray, e_a: np.ndarray, t_b: np.ndarray, e_b: np.ndarray) -> TestResult:
    """One-sided log-rank test of 'a reaches the event sooner than b' (times, event flags; False = censored).
    No event at all: p = 1; no variance (every subject at risk has its event at once, or one group alone is at
    risk at every event time): Z = 0, p = 0.5."""
    n = f"{len(t_a)} vs {len(t_b)}"
    p_min = logrank_min_p(len(t_a), len(t_b))
    if len(t_a) == 0 or len(t_b) == 0:
        return TestResult(math.nan, p_min, NAME, n)
    if not (np.any(e_a) or np.any(e_b)):
        return TestResult(1.0, p_min, NAME, n)
    with np.errstate(invalid="ignore", divide="ignore"):
        res = logrank(_censored(t_a, e_a), _censored(t_b, e_b), alternative="greater")
    p = float(res.pvalue)
    return TestResult(p if math.isfinite(p) else 0.5, p_min, NAME, n)
