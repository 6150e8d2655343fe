"""Verdicts of report findings - held, contradicted, inconclusive (with its power), not testable at this n - and
the helpers that decide them. `compare` and every reporter share this module."""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from legbots_cli.report import rank_tests as rt
from legbots_cli.report.rank_tests import TestResult
from legbots_cli.report.stats import median_ci

ALPHA: float = 0.05  # a directional claim holds when its one-sided test's p-value is below this level
HELD, CONTRADICTED, INCONCLUSIVE, NOT_TESTABLE = "held", "contradicted", "inconclusive", "not testable at this n"
NOT_REPRODUCED = "not reproduced"  # the old two-way label of a failed claim; being replaced by the four verdicts
VERDICTS: tuple[str, ...] = (HELD, CONTRADICTED, INCONCLUSIVE, NOT_TESTABLE)
N_SIM: int = 400  # bootstrap resamples behind a reported power (its standard error is at most 2.5 points)
POWER_SEED: int = 0  # the reports' power resamples start from this seed, so a report is reproducible
MIN_EFFECT_SD: float = 0.5  # the stated minimal effect: a shift of half a pooled standard deviation (Cohen's d)
MIN_EFFECT_RATE: float = 0.3  # the stated minimal effect of a success-rate claim: 30 percentage points
OBSERVED = "the observed effect"
MINIMAL = f"a minimal effect of {MIN_EFFECT_SD:g} pooled standard deviation"
MINIMAL_RATE = f"a minimal effect of {100 * MIN_EFFECT_RATE:.0f} percentage points"
VERDICT_TEXT = (
    f"**held** (significant in the paper's direction: one-sided p < {ALPHA}, or the interval of the median on "
    "the claimed side, or an exact measurement meeting the stated bar), **contradicted** (significant against it, "
    "or the exact measurement misses the bar), **inconclusive** (neither; with the power the test has at this n "
    "against the paper's effect where the paper gives numbers, else against the observed effect or a stated "
    f"minimal effect), or **not testable at this n** (the smallest p the test can reach at these n is >= {ALPHA}, "
    "or too few values for an interval), whatever the data"
)


@dataclass(frozen=True)
class Verdict:
    """One of the four verdicts of a finding; an inconclusive one carries the test's power at this n."""

    label: str  # one of VERDICTS
    power: float | None = None  # P(test reaches p < alpha) at this n against `effect` (inconclusive verdicts)
    effect: str = ""  # what the power is computed against: "the observed effect", "the paper's effect", ...
    n: str = ""  # the sample sizes, as the test printed them
    reason: str = ""  # why a claim is not testable when it is not the n (e.g. a failed learning gate), printed

    def __post_init__(self) -> None:
        if self.label not in VERDICTS:
            raise ValueError(f"unknown verdict {self.label!r}; one of {', '.join(VERDICTS)}")

    def text(self) -> str:
        """The verdict as printed: 'inconclusive (power 46 % at n = 10 vs 10 against the observed effect)', or the
        label with its reason ('not testable at this n (no learning: ...)')."""
        if self.reason:
            return f"{self.label} ({self.reason})"
        if self.label != INCONCLUSIVE or self.power is None or not np.isfinite(self.power):
            return self.label
        against = f" against {self.effect}" if self.effect else ""
        return f"{INCONCLUSIVE} (power {100 * self.power:.0f} % at n = {self.n}{against})"


def decide(
    forward: TestResult,
    reverse: TestResult | None = None,
    *,
    direction_ok: bool = True,
    power: float | None = None,
    effect: str = "",
    alpha: float = ALPHA,
) -> Verdict:
    """Four-way verdict of a directional claim from its one-sided test in the paper's direction (`forward`) and the
    same test the other way (`reverse`): held if forward p < alpha (and the effect points the claimed way),
    contradicted if reverse p < alpha, not testable if neither test can reach alpha at this n, else inconclusive
    with `power` (computed by the caller, e.g. `simulated_power`, against `effect`)."""
    tests = [t for t in (forward, reverse) if t is not None]
    if not any(testable(t, alpha=alpha) for t in tests):
        return Verdict(NOT_TESTABLE, n=forward.n)
    if testable(forward, alpha=alpha) and np.isfinite(forward.p_value) and forward.p_value < alpha and direction_ok:
        return Verdict(HELD, n=forward.n)
    if reverse is not None and testable(reverse, alpha=alpha) and np.isfinite(reverse.p_value):
        if reverse.p_value < alpha:
            return Verdict(CONTRADICTED, n=reverse.n)
    return Verdict(INCONCLUSIVE, power=power, effect=effect, n=forward.n)


Draw = Callable[[np.random.Generator], tuple[np.ndarray, np.ndarray]]  # one simulated study's two samples


def resample_pairs(a: np.ndarray, b: np.ndarray, n: int | None = None) -> Draw:
    """A study drawn by resampling the pairs (a_i, b_i) together, `n` of them (default: as many as there are)."""

    def draw(rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
        i = rng.integers(0, a.size, n or a.size)
        return a[i], b[i]

    return draw


def simulated_power(
    test: Callable[[np.ndarray, np.ndarray], TestResult],
    a: np.ndarray,
    b: np.ndarray,
    rng: np.random.Generator,
    n_a: int | None = None,
    n_b: int | None = None,
    n_sim: int = 1000,
    alpha: float = ALPHA,
    draw: Draw | None = None,
) -> float:
    """Power of `test` at n_a vs n_b values (default: the observed sizes) against the effect in the samples a, b:
    the share of `n_sim` simulated studies with p < alpha. A study's samples are bootstrap resamples (with
    replacement, each group from its own sample), or `draw(rng)` when given (pairs resampled together:
    `resample_pairs`; binomial draws at stated rates). Every power in the reports is this function."""
    if draw is None:
        a, b = np.asarray(a, float), np.asarray(b, float)
        if a.size == 0 or b.size == 0:
            return float("nan")
        sizes = (n_a or a.size, n_b or b.size)

        def draw(rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
            return rng.choice(a, sizes[0], replace=True), rng.choice(b, sizes[1], replace=True)

    hits = 0
    for _ in range(n_sim):
        r = test(*draw(rng))
        hits += bool(np.isfinite(r.p_value) and r.p_value < alpha)
    return hits / n_sim


def label(held: bool | None) -> str:
    """The verdict text of a finding's `held` value (None: the data cannot decide the claim at this n).
    Kept for findings not yet given a `Verdict`; every built-in reporter but the sea-star's gives one."""
    return {True: HELD, False: NOT_REPRODUCED, None: NOT_TESTABLE}[held]


def held_of(v: Verdict) -> bool | None:
    """The old two-way `held` of a verdict (True: held, None: not testable, False: contradicted or inconclusive)."""
    return True if v.label == HELD else (None if v.label == NOT_TESTABLE else False)


def exact(ok: bool) -> Verdict:
    """A claim checked by an exact measurement (a count, a fit residual, a timing): no sampling, so a missed bar
    contradicts it."""
    return Verdict(HELD if ok else CONTRADICTED)


def share(k: int, n: int, bar: float = 0.5) -> tuple[TestResult, Verdict]:
    """A claim that at least a share `bar` of sampled units succeed (e.g. 'the learned gaits walk straight', over
    learning runs): held if the exact binomial test puts the share above `bar`, contradicted if below, not testable
    when neither direction can reach ALPHA at this n; an inconclusive verdict has its exact power against the
    observed share."""
    from scipy.stats import binom

    forward, reverse = rt.share_beyond(k, n, bar), rt.share_beyond(k, n, bar, above=False)
    observed = k / n if n else math.nan
    power = None
    if n and np.isfinite(observed):  # P(the forward test reaches p < ALPHA) when the true share is the observed one
        crit = next((j for j in range(n + 1) if rt.share_beyond(j, n, bar).p_value < ALPHA), None)
        power = float(binom.sf(crit - 1, n, observed)) if crit is not None else 0.0
    return forward, decide(forward, reverse, direction_ok=observed > bar, power=power, effect=OBSERVED)


def combine(parts: Sequence[Verdict]) -> Verdict:
    """A claim over several parts, each of which must hold: contradicted if any part is; else not testable if any
    part is (the claim cannot hold at this n, whatever the data); else held if all parts are; else inconclusive
    (power: the product of the open parts' powers, the chance all of them pass)."""
    if not parts:
        return Verdict(NOT_TESTABLE)
    labels = [p.label for p in parts]
    for lab in (CONTRADICTED, NOT_TESTABLE):
        if lab in labels:
            return Verdict(lab, n=next(p.n for p in parts if p.label == lab))
    if all(lab == HELD for lab in labels):
        return Verdict(HELD, n=parts[0].n)
    open_ = [p for p in parts if p.label == INCONCLUSIVE]
    powers = [p.power for p in open_]
    ok = all(q is not None and np.isfinite(q) for q in powers)
    power = float(np.prod([q for q in powers if q is not None])) if ok else None
    effects = sorted({p.effect for p in open_ if p.effect})
    n = "; ".join(dict.fromkeys(p.n for p in open_ if p.n))
    return Verdict(INCONCLUSIVE, power=power, effect=" / ".join(effects), n=n)


def _rng() -> np.random.Generator:
    return np.random.default_rng(POWER_SEED)


def _finite_sd(*xs: np.ndarray) -> float:
    v = np.concatenate([np.asarray(x, float) for x in xs])
    v = v[np.isfinite(v)]
    return float(v.std(ddof=1)) if v.size > 1 else 0.0


def _centred(x: np.ndarray) -> np.ndarray | None:
    """x minus its median, None if the median is not finite (too many 'not reached')."""
    m = float(np.median(x)) if x.size else np.nan
    return x - m if np.isfinite(m) else None


def power_two_sample(
    test: Callable[[np.ndarray, np.ndarray], TestResult],
    a: np.ndarray,
    b: np.ndarray,
    *,
    shift: float | None = None,
    rng: np.random.Generator | None = None,
    n_sim: int = N_SIM,
) -> float:
    """Power of test(a, b) at the observed sizes; with `shift`, against samples of the observed shapes whose medians
    differ by median(b) - median(a) = shift (the effect the claim needs the test to see)."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    rng = rng or _rng()
    if shift is not None:
        ca, cb = _centred(a), _centred(b)
        if ca is not None and cb is not None:
            a, b = ca, cb + shift
    return simulated_power(test, a, b, rng, n_sim=n_sim)


def two_sample(
    test: Callable[[np.ndarray, np.ndarray], TestResult],
    a: np.ndarray,
    b: np.ndarray,
    *,
    direction_ok: bool = True,
    paper_shift: float | None = None,
    paper_effect: str = "",
    n_sim: int = N_SIM,
) -> tuple[TestResult, Verdict]:
    """Four-way verdict of the claim 'test(a, b) is significant' (e.g. `less`: a tends to be smaller than b): the
    forward test, its reverse test(b, a), and when inconclusive the power at this n, against `paper_shift`
    (median(b) - median(a) the paper reports, described by `paper_effect`) when given, else against the observed
    effect when it points the claimed way, else against a minimal effect of MIN_EFFECT_SD pooled SDs."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    fwd, rev = test(a, b), test(b, a)
    v = decide(fwd, rev, direction_ok=direction_ok)
    if v.label != INCONCLUSIVE:
        return fwd, v
    if paper_shift is not None and _centred(a) is not None and _centred(b) is not None:
        power, effect = (
            power_two_sample(test, a, b, shift=paper_shift, n_sim=n_sim),
            paper_effect or "the paper's effect",
        )
    elif direction_ok and np.isfinite(fwd.p_value) and np.isfinite(rev.p_value) and fwd.p_value <= rev.p_value:
        power, effect = power_two_sample(test, a, b, n_sim=n_sim), OBSERVED
    else:
        power, effect = power_two_sample(test, a, b, shift=MIN_EFFECT_SD * _finite_sd(a, b), n_sim=n_sim), MINIMAL
    return fwd, Verdict(INCONCLUSIVE, power=power, effect=effect, n=fwd.n)


def rates(
    hits_a: np.ndarray, hits_b: np.ndarray, *, paper_rates: tuple[float, float] | None = None, n_sim: int = N_SIM
) -> tuple[TestResult, Verdict]:
    """Four-way verdict of 'a succeeds more often than b' (one-sided Fisher both ways); power by binomial draws at
    the observed sizes with the paper's rates, else the observed ones when a's is higher, else b's rate and b's rate
    plus MIN_EFFECT_RATE."""
    from legbots_cli.report.rank_tests import more_often

    a, b = np.asarray(hits_a, bool), np.asarray(hits_b, bool)
    fwd, rev = more_often(a, b), more_often(b, a)
    v = decide(fwd, rev)
    if v.label != INCONCLUSIVE:
        return fwd, v
    if paper_rates is not None:
        (ra, rb), effect = paper_rates, "the paper's rates"
    elif a.mean() > b.mean():
        (ra, rb), effect = (float(a.mean()), float(b.mean())), OBSERVED
    else:
        rb = float(b.mean())
        (ra, rb), effect = (min(1.0, rb + MIN_EFFECT_RATE), rb), MINIMAL_RATE

    def binomial(rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
        return rng.random(a.size) < ra, rng.random(b.size) < rb

    power = simulated_power(more_often, a, b, _rng(), n_sim=n_sim, draw=binomial)
    return fwd, Verdict(INCONCLUSIVE, power=power, effect=effect, n=fwd.n)


def paired(
    test: Callable[[np.ndarray, np.ndarray], TestResult],
    a: np.ndarray,
    b: np.ndarray,
    *,
    direction_ok: bool = True,
    paper_shift: float | None = None,
    paper_effect: str = "",
    n_sim: int = N_SIM,
) -> tuple[TestResult, Verdict]:
    """Four-way verdict of a paired claim 'test(a, b)' (e.g. `paired_less`: a < b pair by pair); power by resampling
    pairs, against pairs whose median difference b - a is `paper_shift` when given, else the observed pairs when
    they point the claimed way, else a minimal shift of MIN_EFFECT_SD standard deviations of the differences."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    fwd, rev = test(a, b), test(b, a)
    v = decide(fwd, rev, direction_ok=direction_ok)
    if v.label != INCONCLUSIVE:
        return fwd, v
    d = b - a
    fin = np.isfinite(d)
    if paper_shift is not None and fin.any():
        a2, effect = a - (paper_shift - float(np.median(d[fin]))), paper_effect or "the paper's effect"
    elif direction_ok and np.isfinite(fwd.p_value) and np.isfinite(rev.p_value) and fwd.p_value <= rev.p_value:
        a2, effect = a, OBSERVED
    else:
        sd = float(d[fin].std(ddof=1)) if fin.sum() > 1 else 0.0
        a2, effect = a - (MIN_EFFECT_SD * sd - (float(np.median(d[fin])) if fin.any() else 0.0)), MINIMAL
    power = simulated_power(test, a2, b, _rng(), n_sim=n_sim, draw=resample_pairs(a2, b))
    return fwd, Verdict(INCONCLUSIVE, power=power, effect=effect, n=fwd.n)


def trend(x: np.ndarray, y: np.ndarray, direction: int, *, n_sim: int = N_SIM) -> tuple[float, TestResult, Verdict]:
    """Four-way verdict of 'y rises (direction +1) or falls (-1) with x' (one-sided Spearman both ways); power by
    resampling (x, y) pairs, against the observed trend when it points the claimed way, else against a minimal
    trend of MIN_EFFECT_SD standard deviations of y per standard deviation of x."""
    from legbots_cli.report.rank_tests import trend as spearman

    x, y = np.asarray(x, float), np.asarray(y, float)
    rho, fwd = spearman(x, y, direction)
    _, rev = spearman(x, y, -direction)
    v = decide(fwd, rev, direction_ok=bool(np.isfinite(rho) and np.sign(rho) == direction))
    if v.label != INCONCLUSIVE:
        return rho, fwd, v
    if np.isfinite(rho) and np.sign(rho) == direction:
        y2, effect = y, OBSERVED
    else:
        sx = float(x.std()) or 1.0
        y2, effect = y + direction * MIN_EFFECT_SD * _finite_sd(y) * (x - x.mean()) / sx, MINIMAL

    def test(xs: np.ndarray, ys: np.ndarray) -> TestResult:
        return spearman(xs, ys, direction)[1]

    power = simulated_power(test, x, y2, _rng(), n_sim=n_sim, draw=resample_pairs(x, y2))
    return rho, fwd, Verdict(INCONCLUSIVE, power=power, effect=effect, n=fwd.n)


def interval(
    values: np.ndarray,
    *,
    above: float | None = None,
    below: float | None = None,
    within: tuple[float, float] | None = None,
    n_sim: int = N_SIM,
) -> Verdict:
    """Four-way verdict of a claim on the median of `values`: held if its 95 % interval lies above `above` (below
    `below`, inside `within`), contradicted if it lies wholly on the other side (outside), not testable without an
    interval (n < 6), else inconclusive with the share of bootstrap resamples whose interval would decide it held
    (against the observed effect when the median is on the claimed side, else a median moved to the bar plus
    MIN_EFFECT_SD standard deviations; for `within`, a median at the middle of the band)."""
    x = np.asarray(values, float)
    x = x[~np.isnan(x)]
    med, lo, hi = median_ci(x)
    n = f"{x.size}"
    if np.isnan(lo) or np.isnan(hi):
        return Verdict(NOT_TESTABLE, n=n)

    def passes(l_: float, h_: float) -> bool:
        if above is not None:
            return l_ > above
        if below is not None:
            return h_ < below
        assert within is not None
        return within[0] <= l_ and h_ <= within[1]

    if passes(lo, hi):
        return Verdict(HELD, n=n)
    if (
        (above is not None and hi <= above)
        or (below is not None and lo >= below)
        or (within is not None and (lo > within[1] or hi < within[0]))
    ):
        return Verdict(CONTRADICTED, n=n)
    if above is None and below is None and within is None:
        raise ValueError("interval needs above, below or within")
    sd = _finite_sd(x)
    if within is not None:
        mid = (within[0] + within[1]) / 2
        ok_side = within[0] <= med <= within[1]
        x2 = x if ok_side else x - med + mid
    else:
        bar, sign = (above, 1.0) if above is not None else (below, -1.0)
        assert bar is not None
        ok_side = sign * (med - bar) > 0
        x2 = x if ok_side else x - med + bar + sign * MIN_EFFECT_SD * sd
    effect = OBSERVED if ok_side else ("a median at the middle of the band" if within is not None else MINIMAL)

    def decides(sample: np.ndarray, _same: np.ndarray) -> TestResult:  # p 0 if its interval decides the claim, else 1
        _, l_, h_ = median_ci(sample)
        return TestResult(0.0 if np.isfinite(l_) and np.isfinite(h_) and passes(l_, h_) else 1.0, 0.0, "interval", n)

    def resample(rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
        return rng.choice(x2, x2.size, replace=True), x2

    power = simulated_power(decides, x2, x2, _rng(), n_sim=n_sim, draw=resample)
    return Verdict(INCONCLUSIVE, power=power, effect=effect, n=n)


def finding_text(held: bool | None, verdict: Verdict | None) -> str:
    """What a finding prints: its four-way verdict when it has one, else the label of its `held` value."""
    return verdict.text() if verdict is not None else label(held)


def testable(*tests: TestResult, alpha: float = ALPHA) -> bool:
    """Every test can reach p < alpha at its sample sizes."""
    return all(np.isfinite(t.p_min) and t.p_min < alpha for t in tests)


def by_test(test: TestResult, direction_ok: bool = True, alpha: float = ALPHA) -> bool | None:
    """Held if p < alpha (and the effect points the claimed way); None if no data at this n could pass."""
    if not testable(test, alpha=alpha):
        return None
    return bool(np.isfinite(test.p_value) and test.p_value < alpha and direction_ok)


def all_of(verdicts: list[bool | None]) -> bool | None:
    """A claim over several parts: not reproduced if any part fails, untestable if any part cannot be tested."""
    if not verdicts:
        return None
    if any(v is False for v in verdicts):
        return False
    if any(v is None for v in verdicts):
        return None
    return True


def by_interval(lo: float, hi: float, above: float | None = None, below: float | None = None) -> bool | None:
    """Held if the interval lies above `above` (or below `below`); None when n gave no interval."""
    if np.isnan(lo) or np.isnan(hi):
        return None
    if above is not None:
        return bool(lo > above)
    if below is not None:
        return bool(hi < below)
    raise ValueError("by_interval needs above or below")
