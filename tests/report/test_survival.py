"""Log-rank and Holm: hand-computed known answers, scipy's log-rank against the formula by hand on tied and censored
data (the hand-written log-rank it replaced), the smallest reachable p."""

from __future__ import annotations

import math

import numpy as np
import pytest

from legbots_cli.report.survival import logrank_min_p, logrank_sooner
from legbots_cli.results.multiplicity import holm


def _z_by_hand(t_a: np.ndarray, e_a: np.ndarray, t_b: np.ndarray, e_b: np.ndarray) -> float:
    """Mantel's log-rank Z by its formula (a censored value at risk at its own time; 0 without variance)."""
    t = np.concatenate([t_a, t_b]).astype(float)
    e = np.concatenate([e_a, e_b]).astype(bool)
    g = np.concatenate([np.ones(len(t_a), bool), np.zeros(len(t_b), bool)])
    o_minus_e = var = 0.0
    for time in np.unique(t[e]):
        risk = t >= time
        n, n_a = int(risk.sum()), int((risk & g).sum())
        hit = e & (t == time)
        d, d_a = int(hit.sum()), int((hit & g).sum())
        o_minus_e += d_a - d * n_a / n
        if n > 1:
            var += d * (n_a / n) * (1.0 - n_a / n) * (n - d) / (n - 1)
    return o_minus_e / math.sqrt(var) if var > 0 else 0.0


def test_logrank_known_answer_with_ties_and_censoring() -> None:
    """a: events at 1, 2, censored at 3; b: event at 2, censored at 4, 4.  By hand: t=1 O-E 0.5, V 0.25; t=2 (a tie
    across groups) O-E 0.2, V 0.36; Z = 0.7 / sqrt(0.61)."""
    ta, ea = np.array([1, 2, 3]), np.array([1, 1, 0], bool)
    tb, eb = np.array([2, 4, 4]), np.array([1, 0, 0], bool)
    z = 0.7 / math.sqrt(0.61)
    r = logrank_sooner(ta, ea, tb, eb)
    assert r.p_value == pytest.approx(0.5 * math.erfc(z / math.sqrt(2)), rel=1e-12)
    assert logrank_sooner(tb, eb, ta, ea).p_value == pytest.approx(1.0 - r.p_value)  # the reverse direction
    assert r.name == "one-sided log-rank" and r.n == "3 vs 3"


@pytest.mark.parametrize("seed", range(4))
def test_scipy_logrank_equals_the_formula_on_tied_censored_data(seed: int) -> None:
    """Episodes to criterion as the sea-star report tests them: integer times, many ties, censored at the last
    episode (tied with events there). scipy's one-sided p equals the formula's to 1e-12 (the committed reports'
    p-values are unchanged), and a is 'sooner' when its Z is positive."""
    rng = np.random.default_rng(seed)
    for _ in range(200):
        n_a, n_b, last = *rng.integers(1, 25, 2), int(rng.integers(2, 8))
        ta, tb = rng.integers(1, last + 2, n_a), rng.integers(1, last + 2, n_b)
        ea, eb = ta <= last, tb <= last
        ta, tb = np.minimum(ta, last), np.minimum(tb, last)
        if not (ea.any() or eb.any()):
            continue
        z = _z_by_hand(ta, ea, tb, eb)
        assert logrank_sooner(ta, ea, tb, eb).p_value == pytest.approx(0.5 * math.erfc(z / math.sqrt(2)), abs=1e-12)


def test_logrank_extremes() -> None:
    ev, none = np.ones(5, bool), np.zeros(5, bool)
    best = logrank_sooner(np.ones(5), ev, np.full(5, 11), none)
    assert best.p_value == pytest.approx(logrank_min_p(5, 5)) and best.p_min == pytest.approx(
        0.5 * math.erfc(3 / 2**0.5)
    )
    assert logrank_sooner(np.full(5, 11), none, np.full(5, 11), none).p_value == 1.0  # no event at all
    assert logrank_sooner(np.ones(3), np.ones(3, bool), np.ones(2), np.ones(2, bool)).p_value == 0.5  # no variance
    assert math.isnan(logrank_sooner(np.ones(0), np.ones(0, bool), np.ones(2), ev[:2]).p_value)


def test_holm_known_answer() -> None:
    assert holm([0.01, 0.04, 0.03]) == pytest.approx([0.03, 0.06, 0.06])
    assert holm([0.2, math.nan])[0] == pytest.approx(0.2) and math.isnan(holm([0.2, math.nan])[1])
    assert holm([0.5, 0.6]) == pytest.approx([1.0, 1.0])
