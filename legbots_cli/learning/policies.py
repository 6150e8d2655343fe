"""Action selection over one state's action values: greedy, epsilon-greedy, softmax (eq. 5.8), UCB (eq. 5.9), random.

Thesis 003 §5.4. Every policy draws only from the numpy Generator it is given and accepts an optional
boolean `mask` of allowed actions (None: all allowed). Ties are broken uniformly at random.

- greedy:          a = argmax_a Q(a)                                     (eq. 5.13 at decision time)
- epsilon-greedy:  uniform random allowed action with probability eps, else greedy (§5.4)
- softmax:         pi(a) = exp(beta Q(a)) / sum_b exp(beta Q(b))         (eq. 5.8; beta = 1 / temperature)
- UCB:             U(a) = r(a) + R sqrt(2 ln t / n(a)), untried actions (n = 0) first  (eq. 5.9)
- random:          uniform over the allowed actions
"""

from __future__ import annotations

import math

import numpy as np


def _allowed_indices(n: int, mask: np.ndarray | None) -> np.ndarray:
    """Indices of the allowed actions; raises if none is allowed."""
    idx = np.arange(n) if mask is None else np.flatnonzero(mask)
    if idx.size == 0:
        raise ValueError("no allowed action")
    return idx


def random_action(values: np.ndarray, rng: np.random.Generator, mask: np.ndarray | None = None) -> int:
    """Uniformly random allowed action (values only give the number of actions)."""
    idx = _allowed_indices(len(values), mask)
    return int(idx[rng.integers(idx.size)])


def greedy(values: np.ndarray, rng: np.random.Generator, mask: np.ndarray | None = None) -> int:
    """Allowed action of highest value, ties broken uniformly at random."""
    idx = _allowed_indices(len(values), mask)
    v = np.asarray(values)[idx]
    best = idx[v == v.max()]
    return int(best[0]) if best.size == 1 else int(best[rng.integers(best.size)])


def epsilon_greedy(values: np.ndarray, rng: np.random.Generator, epsilon: float, mask: np.ndarray | None = None) -> int:
    """With probability epsilon a uniformly random allowed action, otherwise the greedy one (§5.4)."""
    if not 0.0 <= epsilon <= 1.0:
        raise ValueError(f"epsilon must be in [0, 1], got {epsilon}")
    if rng.random() < epsilon:
        return random_action(values, rng, mask)
    return greedy(values, rng, mask)


def softmax_probabilities(values: np.ndarray, beta: float, mask: np.ndarray | None = None) -> np.ndarray:
    """Boltzmann distribution of eq. (5.8) over the allowed actions (0 elsewhere), beta > 0."""
    if beta <= 0.0:
        raise ValueError(f"beta must be > 0, got {beta}")
    idx = _allowed_indices(len(values), mask)
    z = beta * np.asarray(values, dtype=np.float64)[idx]
    z = np.exp(z - z.max())  # shift for numerical stability; cancels in the ratio
    p = np.zeros(len(values), dtype=np.float64)
    p[idx] = z / z.sum()
    return p


def softmax(values: np.ndarray, rng: np.random.Generator, beta: float, mask: np.ndarray | None = None) -> int:
    """Draw an action from the Boltzmann distribution of eq. (5.8)."""
    p = softmax_probabilities(values, beta, mask)
    cdf = np.cumsum(p)
    # inverse-CDF draw; side="right" never lands on a zero-probability (masked) action
    return int(np.searchsorted(cdf, rng.random() * cdf[-1], side="right"))


def ucb_scores(values: np.ndarray, counts: np.ndarray, t: int, reward_bound: float) -> np.ndarray:
    """U(a) = r(a) + R sqrt(2 ln t / n(a)) of eq. (5.9); +inf for untried actions (n(a) = 0)."""
    counts = np.asarray(counts, dtype=np.float64)
    bonus = np.full(counts.shape, np.inf)
    tried = counts > 0
    bonus[tried] = reward_bound * np.sqrt(2.0 * math.log(max(t, 1)) / counts[tried])
    return np.asarray(values, dtype=np.float64) + bonus


def ucb(
    values: np.ndarray,
    rng: np.random.Generator,
    counts: np.ndarray,
    t: int,
    reward_bound: float = 1.0,
    mask: np.ndarray | None = None,
) -> int:
    """Allowed action of highest upper confidence bound (eq. 5.9); every untried action comes first."""
    return greedy(ucb_scores(values, counts, t, reward_bound), rng, mask)


POLICIES: tuple[str, ...] = ("greedy", "egreedy", "softmax", "ucb", "random")


def select_action(
    kind: str,
    values: np.ndarray,
    rng: np.random.Generator,
    *,
    mask: np.ndarray | None = None,
    epsilon: float = 0.1,
    beta: float = 1.0,
    counts: np.ndarray | None = None,
    t: int = 1,
    reward_bound: float = 1.0,
) -> int:
    """Dispatch by policy name (one of POLICIES); UCB needs `counts` (tries per action) and `t`."""
    if kind == "greedy":
        return greedy(values, rng, mask)
    if kind == "egreedy":
        return epsilon_greedy(values, rng, epsilon, mask)
    if kind == "softmax":
        return softmax(values, rng, beta, mask)
    if kind == "ucb":
        if counts is None:
            raise ValueError("ucb needs counts")
        return ucb(values, rng, counts, t, reward_bound, mask)
    if kind == "random":
        return random_action(values, rng, mask)
    raise ValueError(f"unknown policy {kind!r}; one of {POLICIES}")
