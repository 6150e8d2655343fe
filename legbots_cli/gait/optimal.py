"""The exact optimal policy of a deterministic tabular MDP (the gait model R(s, a), s'(s, a)) by value iteration.

Thesis 003 eqs. (5.11)-(5.15): Q(s, a) = R(s, a) + lambda max_a' Q(s', a') is the fixed point Q-learning (5.12)
approaches, and pi*(s) = argmax_a Q(s, a) (5.13) the policy of highest total payoff (5.15). With the simulator's
transitions memoised for every feasible pair, the model is known exactly, so Q* is computed by iterating the Bellman
operator (TQ)(s, a) = R(s, a) + gamma max_{a' in F(s')} Q(s', a') to its fixed point (a gamma-contraction in the max
norm; Bellman 1957, Sutton & Barto 2018 sec. 4.4). Pure numpy, no simulation: a `Model` holds, per state, its
feasible actions (a rectangular table: the gait has 63 per state), their rewards and their next states.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

OPTIMAL_TOL: float = 1e-9  # actions within this of max_a Q*(s, a) count as optimal (ties), reward units
VI_TOL: float = 1e-12  # value iteration stops when max |Q_{k+1} - Q_k| is below this, reward units


@dataclass(frozen=True)
class Model:
    """A deterministic MDP over states 0..n-1: in state s, action actions[s, j] gives reward[s, j] and leads to
    s_next[s, j] (all arrays (n_states, n_feasible))."""

    actions: np.ndarray  # int64: action index (column of a full Q matrix) of each feasible slot
    reward: np.ndarray  # float64
    s_next: np.ndarray  # int64

    def __post_init__(self) -> None:
        if not (self.actions.shape == self.reward.shape == self.s_next.shape) or self.actions.ndim != 2:
            raise ValueError("actions, reward and s_next must be 2-d arrays of one shape")
        n = self.actions.shape[0]
        if self.s_next.size and (self.s_next.min() < 0 or self.s_next.max() >= n):
            raise ValueError("s_next must name states 0..n_states-1")
        if not np.isfinite(self.reward).all():
            raise ValueError("every feasible pair needs a finite reward")

    @property
    def n_states(self) -> int:
        return int(self.actions.shape[0])


@dataclass(frozen=True)
class Optimum:
    """Q* over the feasible slots, its value-iteration sweeps, and the set of optimal slots per state."""

    q: np.ndarray  # (n_states, n_feasible) Q*
    sweeps: int  # Bellman sweeps until max |Q_{k+1} - Q_k| < VI_TOL
    optimal: np.ndarray  # bool (n_states, n_feasible): Q* within OPTIMAL_TOL of the state's best

    def policy(self, model: Model) -> np.ndarray:
        """pi*(s): the optimal action of lowest action index (a deterministic tie-break), shape (n_states,)."""
        masked = np.where(self.optimal, model.actions, np.iinfo(np.int64).max)
        return masked.min(axis=1).astype(np.int64)

    def tied_states(self) -> int:
        """Number of states with more than one optimal action (where the tie-break matters)."""
        return int((self.optimal.sum(axis=1) > 1).sum())


def bellman(q: np.ndarray, model: Model, gamma: float) -> np.ndarray:
    """(TQ)(s, a) = R(s, a) + gamma max_{a' in F(s')} Q(s', a') over the feasible slots."""
    v = q.max(axis=1)
    return model.reward + gamma * v[model.s_next]


def value_iteration(model: Model, gamma: float, tol: float = VI_TOL, max_sweeps: int = 100_000) -> Optimum:
    """Q* as the fixed point of `bellman`, from Q = 0 (the thesis's initial Q)."""
    if not 0.0 <= gamma < 1.0:
        raise ValueError(f"gamma must be in [0, 1), got {gamma}")
    q = np.zeros(model.reward.shape)
    sweeps = 0
    while True:
        q_new = bellman(q, model, gamma)
        delta = float(np.abs(q_new - q).max()) if q.size else 0.0
        q, sweeps = q_new, sweeps + 1
        if delta < tol:
            break
        if sweeps >= max_sweeps:
            raise RuntimeError(f"value iteration did not converge in {max_sweeps} sweeps")
    best = q.max(axis=1, keepdims=True)
    return Optimum(q=q, sweeps=sweeps, optimal=q >= best - OPTIMAL_TOL)


def slots(q_full: np.ndarray, model: Model) -> np.ndarray:
    """A full (n_states, n_actions) Q matrix gathered onto the model's feasible slots."""
    return np.take_along_axis(q_full, model.actions, axis=1)


def bellman_residual(q_full: np.ndarray, model: Model, gamma: float) -> float:
    """max over the feasible pairs of |Q - TQ| (0 exactly at Q*)."""
    q = slots(q_full, model)
    return float(np.abs(q - bellman(q, model, gamma)).max())


def greedy_is_optimal(q_full: np.ndarray, model: Model, opt: Optimum) -> np.ndarray:
    """Per state: whether every greedy action of Q (its exact argmax set over the feasible actions, as eq. 5.13
    breaks ties at random) is optimal under Q*; bool (n_states,)."""
    q = slots(q_full, model)
    greedy = q == q.max(axis=1, keepdims=True)
    return ~(greedy & ~opt.optimal).any(axis=1)


def path(model: Model, policy: np.ndarray, s0: int) -> tuple[list[int], int]:
    """The states a deterministic policy visits from s0 in the model until one repeats, and the length of the cycle
    it enters (the path is the transient followed by one turn of the cycle)."""
    seen: dict[int, int] = {}
    states: list[int] = []
    s = int(s0)
    while s not in seen:
        seen[s] = len(states)
        states.append(s)
        hits = np.flatnonzero(model.actions[s] == policy[s])
        if hits.size == 0:
            raise ValueError(f"policy action {int(policy[s])} is not feasible in state {s}")
        j = int(hits[0])
        s = int(model.s_next[s, j])
    return states, len(states) - seen[s]


def trailing_cycle(states: list[int] | np.ndarray) -> int:
    """The period of a walked state sequence: the smallest p such that its second half repeats every p steps with
    at least two full turns there; 0 when it has none."""
    x = np.asarray(states)
    n = len(x)
    half = x[n // 2 :]
    for p in range(1, len(half) // 2 + 1):
        if np.array_equal(half[p:], half[:-p]):
            return p
    return 0
