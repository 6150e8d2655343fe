"""Tabular Q-learning: Watkins' one-step update, optionally restricted to a feasible action set.

Update (Watkins 1989; Sutton & Barto eq. 6.8), written as in thesis 003 eq. (5.12)
("Design ... of a hexapod robot using reinforcement learning", §5.5):

    Q(s,a) <- alpha * [r + gamma * max_{a' in F(s')} Q(s',a')] + (1 - alpha) * Q(s,a)
            = Q(s,a) + alpha * [r + gamma * max_{a' in F(s')} Q(s',a') - Q(s,a)]

The two forms are algebraically identical; (5.12) differs from the textbook only in that the thesis
learns over a feasible set F(s) (its §5.2), so the bootstrap max runs over the feasible actions of s'
only (infeasible entries keep their initial value and must not leak into the target). With no mask,
F(s) is every action. A state with no feasible action (terminal) bootstraps 0.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np


@dataclass
class QLearner:
    """A Q-table with visit counts and an optional boolean feasibility mask of shape (n_states, n_actions)."""

    n_states: int
    n_actions: int
    alpha: float  # learning rate, 0 < alpha <= 1
    gamma: float  # discount factor (the thesis's lambda), 0 <= gamma < 1
    q_init: float = 0.0  # initial value of every Q entry
    mask: np.ndarray | None = None  # bool (n_states, n_actions): True where the action is allowed
    q: np.ndarray = field(init=False)
    visits: np.ndarray = field(init=False)  # int64 (n_states, n_actions): updates applied per pair
    n_explored: int = field(init=False, default=0)  # pairs updated at least once (kept incrementally)
    n_allowed: int = field(init=False, default=0)  # allowed state-action pairs
    _idx: list[np.ndarray] | None = field(init=False, default=None, repr=False)

    def __post_init__(self) -> None:
        if not 0.0 < self.alpha <= 1.0:
            raise ValueError(f"alpha must be in (0, 1], got {self.alpha}")
        if not 0.0 <= self.gamma < 1.0:
            raise ValueError(f"gamma must be in [0, 1), got {self.gamma}")
        self.q = np.full((self.n_states, self.n_actions), float(self.q_init), dtype=np.float64)
        self.visits = np.zeros((self.n_states, self.n_actions), dtype=np.int64)
        if self.mask is not None:
            self.mask = np.asarray(self.mask, dtype=bool)
            if self.mask.shape != (self.n_states, self.n_actions):
                raise ValueError(f"mask shape {self.mask.shape} != {(self.n_states, self.n_actions)}")
        self.n_allowed = int(self.mask.sum()) if self.mask is not None else self.n_states * self.n_actions
        # allowed action indices per state: the bootstrap max gathers only these (faster than a bool mask)
        self._idx = None if self.mask is None else [np.flatnonzero(row) for row in self.mask]

    def allowed(self, s: int) -> np.ndarray | None:
        """Boolean row of allowed actions in state s (None: all allowed)."""
        return None if self.mask is None else self.mask[s]

    def max_q(self, s: int) -> float:
        """max over the allowed actions of Q(s, .); 0 when none is allowed (terminal)."""
        row = self.q[s]
        if self._idx is None:
            return float(row.max())
        idx = self._idx[s]
        return float(row[idx].max()) if idx.size else 0.0

    def update(self, s: int, a: int, r: float, s_next: int, terminal: bool = False) -> float:
        """Apply one Watkins / eq. (5.12) update to Q(s,a); returns the TD change Q_new - Q_old."""
        if self.mask is not None and not self.mask[s, a]:
            raise ValueError(f"action {a} is not feasible in state {s}")
        bootstrap = 0.0 if terminal else self.max_q(s_next)
        target = r + self.gamma * bootstrap
        old = self.q[s, a]
        new = old + self.alpha * (target - old)
        self.q[s, a] = new
        if self.visits[s, a] == 0:
            self.n_explored += 1
        self.visits[s, a] += 1
        return float(new - old)

    def greedy_action_values(self, s: int) -> np.ndarray:
        """Q(s, .) with disallowed actions set to -inf (for argmax-style decisions, eq. 5.13)."""
        row = self.q[s].copy()
        if self.mask is not None:
            row[~self.mask[s]] = -np.inf
        return row

    def explored_fraction(self) -> float:
        """Share of allowed state-action pairs updated at least once."""
        return self.n_explored / self.n_allowed if self.n_allowed else 0.0
