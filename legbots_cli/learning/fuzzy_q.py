"""Fuzzy Q-learning (Glorennec & Jouffe 1997; Jouffe 1998, IEEE TSMC-C 28(3)), as the sea-star paper (seed 000) cites.

A zero-order Takagi-Sugeno system whose rule conclusions are *learned choices* among J candidate discrete actions.
The inputs are covered by fuzzy partitions; rule i is one cell of their cartesian product, with a q-value q[i, j] per
candidate action j.  For an input vector x (Jouffe 1998, sec. III; Glorennec & Jouffe 1997, sec. 3):

    alpha_i(x) = prod_k mu_{k, i_k}(x_k)                      product t-norm (truth value of rule i)
    phi_i(x)   = alpha_i(x) / sum_l alpha_l(x)                normalised firing strength
    j_i        = epsilon-greedy over q[i, .], drawn per rule   local exploration / exploitation
    A(x)       = sum_i phi_i(x) a[j_i]                        inferred (continuous) action
    Q(x, A)    = sum_i phi_i(x) q[i, j_i]                     its quality
    V(x)       = sum_i phi_i(x) max_j q[i, j]                 value of the state (greedy conclusions)
    dQ         = r + gamma V(x') - Q(x, A)                    TD error (V(x') = 0, or a given value, at a terminal)
    q[i, j_i] += alpha dQ phi_i(x)                            each chosen q moves in proportion to its rule's strength

With eligibility traces (Jouffe 1998, eq. 13; off by default, lambda = 0 gives the update above):
    e[i, j] <- gamma lambda e[i, j] + (phi_i(x) if j = j_i else 0);   q += alpha dQ e.

With crisp one-hot memberships exactly one rule fires with phi = 1, and the update is Watkins' tabular Q-learning
(legbots_cli/learning/q_learning.py); tests/learning/test_fuzzy_q.py checks that step for step.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Protocol

import numpy as np

from legbots_cli.learning.policies import epsilon_greedy


def triangular_memberships(x: float, centres: np.ndarray) -> np.ndarray:
    """Memberships of x in a strong triangular partition with the given increasing centres (shoulders at both ends).

    Set j is the triangle (c_{j-1}, c_j, c_{j+1}); the first and last sets stay at 1 beyond their centre, so the
    memberships always sum to 1 (a Ruspini partition).  Equal to scikit-fuzzy's trapmf/trimf on the same corners
    (tested); written with numpy because it runs once per input per control step."""
    c = centres
    m = np.zeros(c.size, dtype=np.float64)
    if x <= c[0]:
        m[0] = 1.0
        return m
    if x >= c[-1]:
        m[-1] = 1.0
        return m
    j = int(np.searchsorted(c, x, side="right")) - 1  # c[j] <= x < c[j+1]
    w = (x - c[j]) / (c[j + 1] - c[j])
    m[j] = 1.0 - w
    m[j + 1] = w
    return m


@dataclass(frozen=True)
class Partition:
    """A strong triangular fuzzy partition of one input, by its set centres (in the input's own scale)."""

    name: str  # the input's name (e.g. ir_left)
    centres: tuple[float, ...]  # increasing set centres, input units
    labels: tuple[str, ...] = ()  # linguistic labels of the sets (e.g. far, near, very_near)

    def __post_init__(self) -> None:
        c = np.asarray(self.centres, dtype=np.float64)
        if c.size < 1 or np.any(np.diff(c) <= 0):
            raise ValueError(f"partition {self.name!r}: centres must be strictly increasing, got {self.centres}")
        if self.labels and len(self.labels) != c.size:
            raise ValueError(f"partition {self.name!r}: {len(self.labels)} labels for {c.size} sets")

    def memberships(self, x: float) -> np.ndarray:
        """Membership of x in each set (sums to 1)."""
        return triangular_memberships(float(x), np.asarray(self.centres, dtype=np.float64))


def firing_strengths(memberships: Sequence[np.ndarray]) -> np.ndarray:
    """Normalised firing strengths phi of every rule (C order over the inputs) from per-input memberships.

    Product t-norm over the inputs; normalised by the sum (a no-op for strong partitions, kept for general
    memberships).  All zero when no rule fires."""
    alpha = np.ones(1, dtype=np.float64)
    for m in memberships:
        alpha = np.multiply.outer(alpha, np.asarray(m, dtype=np.float64)).ravel()
    total = alpha.sum()
    return alpha / total if total > 0.0 else alpha


class LearningValues(Protocol):
    """What carries the five values (a task's Params)."""

    @property
    def alpha(self) -> float: ...
    @property
    def gamma(self) -> float: ...
    @property
    def epsilon(self) -> float: ...
    @property
    def q_init(self) -> float: ...
    @property
    def trace_lambda(self) -> float: ...


@dataclass(frozen=True)
class FQLSettings:
    """The five values of a fuzzy Q-learner, one object from the task's Params to its q-table: the one default of
    each and the one range check in the code (an experiment file's values are checked, line by line, by its Params)."""

    alpha: float  # learning rate, 0 < alpha <= 1
    gamma: float  # discount factor, 0 <= gamma < 1
    epsilon: float = 0.1  # per-rule exploration probability of epsilon-greedy, 0 <= epsilon <= 1
    q_init: float = 0.0  # initial q-values
    trace_lambda: float = 0.0  # eligibility-trace decay (Jouffe 1998), 0 <= lambda <= 1; 0 = no traces

    def __post_init__(self) -> None:
        if not 0.0 < self.alpha <= 1.0:
            raise ValueError(f"alpha must be in (0, 1], got {self.alpha}")
        if not 0.0 <= self.gamma < 1.0:
            raise ValueError(f"gamma must be in [0, 1), got {self.gamma}")
        for name in ("epsilon", "trace_lambda"):
            if not 0.0 <= getattr(self, name) <= 1.0:
                raise ValueError(f"{name} must be in [0, 1], got {getattr(self, name)}")

    @classmethod
    def of(cls, p: LearningValues) -> FQLSettings:
        """The values a task's Params carry (alpha, gamma, epsilon, q_init, trace_lambda)."""
        return cls(p.alpha, p.gamma, p.epsilon, p.q_init, p.trace_lambda)


@dataclass
class FuzzyQ:
    """The q-table of an FQL system: n_rules x n_actions, with optional eligibility traces."""

    n_rules: int
    n_actions: int
    settings: FQLSettings
    q: np.ndarray = field(init=False)
    traces: np.ndarray = field(init=False)
    updates: int = field(init=False, default=0)  # TD updates applied

    def __post_init__(self) -> None:
        self.q = np.full((self.n_rules, self.n_actions), float(self.settings.q_init), dtype=np.float64)
        self.traces = np.zeros_like(self.q)

    @property
    def alpha(self) -> float:
        return self.settings.alpha

    @property
    def gamma(self) -> float:
        return self.settings.gamma

    @property
    def epsilon(self) -> float:
        return self.settings.epsilon

    @property
    def trace_lambda(self) -> float:
        return self.settings.trace_lambda

    def select(self, phi: np.ndarray, rng: np.random.Generator, epsilon: float | None = None) -> np.ndarray:
        """Per-rule epsilon-greedy choice j_i for every firing rule (phi_i > 0); -1 for the rules that do not fire.

        Rules are visited in index order and each draws from `rng` as learning.policies.epsilon_greedy does."""
        eps = self.epsilon if epsilon is None else epsilon
        chosen = np.full(self.n_rules, -1, dtype=np.int64)
        for i in np.flatnonzero(phi > 0.0):
            chosen[i] = epsilon_greedy(self.q[i], rng, eps)
        return chosen

    def q_value(self, phi: np.ndarray, chosen: np.ndarray) -> float:
        """Q(x, A) = sum_i phi_i q[i, j_i] over the firing rules."""
        idx = np.flatnonzero(chosen >= 0)
        return float(np.dot(phi[idx], self.q[idx, chosen[idx]]))

    def value(self, phi: np.ndarray) -> float:
        """V(x) = sum_i phi_i max_j q[i, j]."""
        idx = np.flatnonzero(phi > 0.0)
        return float(np.dot(phi[idx], self.q[idx].max(axis=1)))

    def greedy(self) -> np.ndarray:
        """The greedy conclusion of every rule (argmax_j q[i, j], first on ties): the learned rule table."""
        return np.argmax(self.q, axis=1)

    def update(
        self,
        phi: np.ndarray,
        chosen: np.ndarray,
        reward: float,
        phi_next: np.ndarray | None,
        terminal: bool = False,
        weight: float = 1.0,
        terminal_value: float = 0.0,
    ) -> float:
        """One TD update of the q's chosen at x (firing phi) after reward r and next firing phi_next; returns dQ.

        `weight` in [0, 1] scales the step (alpha * weight): the share of the executed command that this system's
        action made up when a coordinator blended it with others (1: it acted alone).  At a terminal state the
        bootstrap is `terminal_value` (0 by default; the sea-star's held stop, behaviors.seastar_stop)."""
        if terminal:
            bootstrap = float(terminal_value)
        else:
            bootstrap = 0.0 if phi_next is None else self.value(phi_next)
        td = float(reward) + self.gamma * bootstrap - self.q_value(phi, chosen)
        idx = np.flatnonzero(chosen >= 0)
        step = self.alpha * float(weight)
        if self.trace_lambda > 0.0:
            self.traces *= self.gamma * self.trace_lambda
            self.traces[idx, chosen[idx]] += phi[idx]
            self.q += step * td * self.traces
            if terminal:
                self.traces[:] = 0.0
        else:
            self.q[idx, chosen[idx]] += step * td * phi[idx]
        self.updates += 1
        return td

    def reset_traces(self) -> None:
        """Clear the eligibility traces (at an episode boundary)."""
        self.traces[:] = 0.0


@dataclass
class FQLSystem:
    """Partitions of the inputs, the candidate actions (rows of control vectors) and their FuzzyQ learner."""

    partitions: tuple[Partition, ...]
    actions: np.ndarray  # (n_actions, d): each candidate action's control vector
    learner: FuzzyQ

    @classmethod
    def create(
        cls,
        partitions: Sequence[Partition],
        actions: np.ndarray,
        settings: FQLSettings,
    ) -> FQLSystem:
        """A fresh system: one rule per cell of the partitions' product, every q at settings.q_init."""
        acts = np.atleast_2d(np.asarray(actions, dtype=np.float64))
        n_rules = int(np.prod([len(p.centres) for p in partitions]))
        return cls(tuple(partitions), acts, FuzzyQ(n_rules, acts.shape[0], settings))

    @property
    def shape(self) -> tuple[int, ...]:
        """Sets per input (the rules are the C-ordered cells of this grid)."""
        return tuple(len(p.centres) for p in self.partitions)

    def firing(self, x: Sequence[float] | np.ndarray) -> np.ndarray:
        """Normalised firing strengths phi(x) of every rule."""
        if len(x) != len(self.partitions):
            raise ValueError(f"expected {len(self.partitions)} inputs, got {len(x)}")
        return firing_strengths([p.memberships(v) for p, v in zip(self.partitions, x, strict=True)])

    def inferred_action(self, phi: np.ndarray, chosen: np.ndarray) -> np.ndarray:
        """A(x) = sum_i phi_i a[j_i]: the continuous control vector."""
        idx = np.flatnonzero(chosen >= 0)
        return phi[idx] @ self.actions[chosen[idx]]

    def greedy_action(self, x: Sequence[float] | np.ndarray) -> np.ndarray:
        """The exploitation policy's inferred action at x (every rule at its greedy conclusion)."""
        phi = self.firing(x)
        chosen = np.where(phi > 0.0, self.learner.greedy(), -1)
        return self.inferred_action(phi, chosen)

    def rule_labels(self) -> list[str]:
        """One label per rule, e.g. 'far/near/far' (set labels, or indices when unlabelled)."""
        names = [p.labels or tuple(str(i) for i in range(len(p.centres))) for p in self.partitions]
        return ["/".join(names[k][i] for k, i in enumerate(cell)) for cell in np.ndindex(*self.shape)]
