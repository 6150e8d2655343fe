"""One-sided rank tests for report findings, each with the smallest p-value it can reach at its sample sizes.

A test whose smallest achievable p is not below the level cannot show the claim at this n, whatever the data:
with 3 vs 3 values one-sided Mann-Whitney and Fisher cannot go below 1/C(6, 3) = 0.05, and Wilcoxon on 3 pairs
not below 1/2^3 = 0.125.  Every function returns a `TestResult` carrying both numbers."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

# scipy.stats is imported inside the tests, not here: it costs ~1 s, and every CLI start imports this module


@dataclass(frozen=True)
class TestResult:
    """A one-sided test: its p-value, the smallest p any data could give at these sample sizes, and its name."""

    p_value: float
    p_min: float
    name: str
    n: str  # the sample sizes, as printed

    def text(self) -> str:
        return f"{self.name} p = {_p(self.p_value)} (n = {self.n}; smallest achievable p {_p(self.p_min)})"

    def short(self) -> str:
        """'p = 0.012, n = 10 vs 10': the test's part of a README key figure."""
        return f"p = {_p(self.p_value)}, n = {self.n}"


def _p(v: float) -> str:
    if not np.isfinite(v):
        return "n/a"
    return f"{v:.3f}" if v >= 0.001 else f"{v:.1e}"


def min_p_mann_whitney(n1: int, n2: int) -> float:
    """Smallest one-sided exact Mann-Whitney p for n1 vs n2 values: 1 / C(n1 + n2, n1) (complete separation)."""
    if n1 < 1 or n2 < 1:
        return math.nan
    return 1.0 / math.comb(n1 + n2, n1)


def min_p_fisher(n1: int, n2: int) -> float:
    """Smallest one-sided Fisher exact p for a 2 x 2 table with row totals n1, n2: 1 / C(n1 + n2, n1)."""
    return min_p_mann_whitney(n1, n2)


def min_p_wilcoxon(n: int) -> float:
    """Smallest one-sided exact Wilcoxon signed-rank p on n non-zero differences: 1 / 2^n."""
    return math.nan if n < 1 else 0.5**n


def min_p_spearman(x: np.ndarray) -> float:
    """Smallest one-sided permutation p of Spearman's rho against a fixed x (ties in x): prod(t!) / n!."""
    x = np.asarray(x, float)
    if x.size < 3:
        return math.nan
    _, counts = np.unique(x, return_counts=True)
    return float(math.prod(math.factorial(int(c)) for c in counts) / math.factorial(x.size))


def _finite_ranks(a: np.ndarray, b: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """+inf ("not reached") replaced by a value above every finite one, so it ranks last among ties of itself."""
    both = np.concatenate([a, b])
    fin = both[np.isfinite(both)]
    big = (float(fin.max()) if fin.size else 0.0) + 1.0
    return np.where(np.isinf(a), big, a), np.where(np.isinf(b), big, b)


def less(a: np.ndarray, b: np.ndarray) -> TestResult:
    """One-sided Mann-Whitney U test of 'a tends to be smaller than b' (+inf allowed, NaNs dropped)."""
    from scipy.stats import mannwhitneyu

    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    a, b = a[~np.isnan(a)], b[~np.isnan(b)]
    p_min = min_p_mann_whitney(a.size, b.size)
    n = f"{a.size} vs {b.size}"
    if a.size == 0 or b.size == 0:
        return TestResult(math.nan, p_min, "one-sided Mann-Whitney", n)
    if np.all(np.concatenate([a, b]) == a[0]):
        return TestResult(1.0, p_min, "one-sided Mann-Whitney", n)
    ra, rb = _finite_ranks(a, b)
    return TestResult(float(mannwhitneyu(ra, rb, alternative="less").pvalue), p_min, "one-sided Mann-Whitney", n)


EXACT_TIED_MAX_N = 13  # scipy.stats.wilcoxon enumerates every sign flip of tied differences up to this n


def signed_rank_less_tied(d: np.ndarray) -> float:
    """Exact one-sided p of Wilcoxon's signed-rank statistic R+ (sum of the midranks of |d| where d > 0) being this
    small, over all 2^n sign flips of n non-zero differences with ties: the p `scipy.stats.wilcoxon(d,
    alternative="less")` gives for n <= 13 with ties (its permutation test enumerates the same 2^n flips), without
    its per-flip Python loop (seconds a call at n = 12; a power estimate calls it thousands of times). The midranks
    are halves of integers and n <= 13, so every R+ is exact in floating point and the count is the same."""
    from scipy.stats import rankdata

    d = np.asarray(d, float)
    n = d.size
    if n == 0 or n > EXACT_TIED_MAX_N or np.any(d == 0):
        raise ValueError(f"signed_rank_less_tied: needs 1..{EXACT_TIED_MAX_N} non-zero differences, got {d}")
    r = rankdata(np.abs(d))  # midranks
    observed = float(r[d > 0].sum())
    flips = (np.arange(2**n)[:, None] >> np.arange(n)) & 1  # every sign assignment, 1 = positive
    null = flips @ r
    return float(np.count_nonzero(null <= observed) / 2**n)


def paired_less(a: np.ndarray, b: np.ndarray) -> TestResult:
    """Paired one-sided Wilcoxon signed-rank test of 'a < b' (zero differences dropped, +inf allowed); tied
    differences at n <= 13 by `signed_rank_less_tied`, the same p as scipy's permutation test, faster."""
    from scipy.stats import wilcoxon

    a, b = np.asarray(a, float), np.asarray(b, float)
    ra, rb = _finite_ranks(a, b)
    d = ra - rb
    d = d[np.isfinite(d)]
    nz = int(np.count_nonzero(d))
    p_min = min_p_wilcoxon(nz) if nz else math.nan
    name, n = "paired one-sided Wilcoxon", f"{nz} non-zero pairs of {d.size}"
    if d.size == 0:
        return TestResult(math.nan, p_min, name, n)
    if nz == 0:
        return TestResult(1.0, min_p_wilcoxon(d.size), name, n)
    d = d[d != 0]
    if d.size <= EXACT_TIED_MAX_N and np.unique(np.abs(d)).size < d.size:
        return TestResult(signed_rank_less_tied(d), p_min, name, n)
    return TestResult(float(wilcoxon(d, alternative="less").pvalue), p_min, name, n)


def more_often(hits_a: np.ndarray, hits_b: np.ndarray) -> TestResult:
    """One-sided Fisher exact test of 'a succeeds more often than b' (boolean arrays)."""
    from scipy.stats import fisher_exact

    a, b = np.asarray(hits_a, bool), np.asarray(hits_b, bool)
    p_min = min_p_fisher(a.size, b.size)
    n = f"{a.size} vs {b.size}"
    if a.size == 0 or b.size == 0:
        return TestResult(math.nan, p_min, "one-sided Fisher exact", n)
    _, p = fisher_exact([[int(a.sum()), int((~a).sum())], [int(b.sum()), int((~b).sum())]], alternative="greater")
    return TestResult(float(p), p_min, "one-sided Fisher exact", n)


def share_beyond(k: int, n: int, bar: float, above: bool = True) -> TestResult:
    """One-sided exact binomial test of 'the share of successes is above `bar`' (`above=False`: below it), from k
    successes in n trials; its smallest reachable p is bar^n (all succeed), or (1 - bar)^n the other way."""
    from scipy.stats import binomtest

    name, size = "one-sided exact binomial", f"{k} of {n}"
    p_min = (bar if above else 1.0 - bar) ** n if n > 0 else math.nan
    if n == 0:
        return TestResult(math.nan, p_min, name, size)
    p = binomtest(int(k), int(n), bar, alternative="greater" if above else "less").pvalue
    return TestResult(float(p), p_min, name, size)


def trend(x: np.ndarray, y: np.ndarray, direction: int) -> tuple[float, TestResult]:
    """Spearman rho of y on x and the one-sided p for its sign being `direction` (+1 or -1)."""
    from scipy.stats import spearmanr

    x, y = np.asarray(x, float), np.asarray(y, float)
    ry = _finite_ranks(y, np.array([]))[0]
    p_min = min_p_spearman(x)
    name, n = "one-sided Spearman", f"{x.size}"
    if x.size < 3 or np.all(x == x[0]) or np.all(ry == ry[0]):
        return math.nan, TestResult(math.nan, p_min, name, n)
    rho = float(spearmanr(x, ry).statistic)
    p2 = float(spearmanr(x, ry).pvalue)
    p = p2 / 2 if np.sign(rho) == direction else 1 - p2 / 2
    return rho, TestResult(p, p_min, name, n)
