"""Time-to-event tests for report findings: the one-sided log-rank test on censored, tied event times, and Holm's
step-down adjustment over a family of claims.

Log-rank (Mantel 1966; Peto & Peto 1972): at each distinct event time t with n_a, n_b at risk and d_a, d_b events,
E_a = d n_a / n, V = d (n_a n_b / n^2) (n - d) / (n - 1); Z = sum (d_a - E_a) / sqrt(sum V), normal reference.
Ties are handled by the hypergeometric variance; a censored value counts as at risk at its own time.
Holm (1979): sort the m p-values, p_(i) adjusted = max_{j <= i} min(1, (m - j + 1) p_(j))."""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from legbots_cli.report.rank_tests import TestResult


def _z_to_p_upper(z: float) -> float:
    """P(N(0, 1) >= z)."""
    return 0.5 * math.erfc(z / math.sqrt(2.0))


def logrank_z(t_a: np.ndarray, e_a: np.ndarray, t_b: np.ndarray, e_b: np.ndarray) -> float:
    """Log-rank Z of group a against b: > 0 when a has its events earlier (more events than expected)."""
    t = np.concatenate([np.asarray(t_a, float), np.asarray(t_b, float)])
    e = np.concatenate([np.asarray(e_a, bool), np.asarray(e_b, bool)])
    g = np.concatenate([np.ones(len(t_a), bool), np.zeros(len(t_b), bool)])
    o_minus_e, var = 0.0, 0.0
    for time in np.unique(t[e]):
        at_risk = t >= time
        n, n_a = int(at_risk.sum()), int((at_risk & g).sum())
        hit = e & (t == time)
        d, d_a = int(hit.sum()), int((hit & g).sum())
        o_minus_e += d_a - d * n_a / n
        if n > 1:
            var += d * (n_a / n) * (1.0 - n_a / n) * (n - d) / (n - 1)
    if var <= 0.0:
        return 0.0
    return o_minus_e / math.sqrt(var)


def logrank_min_p(n_a: int, n_b: int) -> float:
    """Smallest one-sided log-rank p at these sizes: every a event at the first time, every b censored after it
    (Z = sqrt(n_a + n_b - 1))."""
    if n_a < 1 or n_b < 1:
        return math.nan
    return _z_to_p_upper(math.sqrt(n_a + n_b - 1))


def logrank_sooner(t_a: np.ndarray, e_a: np.ndarray, t_b: np.ndarray, e_b: np.ndarray) -> TestResult:
    """One-sided log-rank test of 'a reaches the event sooner than b' (times, event flags; False = censored)."""
    n = f"{len(t_a)} vs {len(t_b)}"
    p_min = logrank_min_p(len(t_a), len(t_b))
    if len(t_a) == 0 or len(t_b) == 0:
        return TestResult(math.nan, p_min, "one-sided log-rank", n)
    if not (np.any(e_a) or np.any(e_b)):
        return TestResult(1.0, p_min, "one-sided log-rank", n)
    return TestResult(_z_to_p_upper(logrank_z(t_a, e_a, t_b, e_b)), p_min, "one-sided log-rank", n)


def holm(p_values: Sequence[float]) -> list[float]:
    """Holm step-down adjusted p-values (NaN stays NaN and is not counted in the family)."""
    p = np.asarray(p_values, float)
    ok = np.flatnonzero(np.isfinite(p))
    out = np.full(p.size, math.nan)
    m = ok.size
    running = 0.0
    for rank, i in enumerate(ok[np.argsort(p[ok], kind="stable")]):
        running = max(running, min(1.0, (m - rank) * p[i]))
        out[i] = running
    return [float(x) for x in out]
