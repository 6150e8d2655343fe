"""The gait Q-learning loop of thesis 003 Algorithm 1 over the feasible set, independent of how Sim(s, a) is computed.

Algorithm 1 / §5.5: s <- s0 = 000000 (all legs lifted), Q = 0; repeat: a <- pi(s) over the feasible actions of s
(§5.2); (Delta, s') <- Sim(Gamma(s), Gamma(a)); R <- reward(Delta) (eq. 5.6 or the fuzzy systems of §5.3);
Q(s,a) <- alpha [R + lambda max_a' Q(s',a')] + (1 - alpha) Q(s,a)  (eq. 5.12); s <- s'.
Each (s, a) pair's transition and reward are computed once and memoised (both are pure functions of the pair).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import pandas as pd

from legbots_cli.fuzzy.rewards import RewardScales, reward
from legbots_cli.gait.cache import Transition
from legbots_cli.gait.feasible import feasible_mask
from legbots_cli.gait.states import N_ACTIONS, N_STATES
from legbots_cli.learning import policies
from legbots_cli.learning.q_learning import QLearner

SNAPSHOTS: tuple[int, ...] = (0, 10, 100, 1000, 10000, 150000)  # Figs. 5.12-5.16


@dataclass(frozen=True)
class LoopSettings:
    """Knobs of one learning run."""

    iterations: int
    selection: str  # random | egreedy | softmax | ucb
    reward: str  # functional | fuzzy6 | fuzzy_lambda
    alpha: float
    gamma: float
    epsilon: float = 0.1
    softmax_beta: float = 5.0
    ucb_reward_bound: float = 1.0
    scales: RewardScales = RewardScales()
    s0: int = 0


@dataclass
class LoopResult:
    learner: QLearner
    log: pd.DataFrame  # one row per iteration
    snapshots: dict[int, np.ndarray]  # iteration -> Q (float32) after that many updates
    explored: dict[int, np.ndarray]  # iteration -> bool mask of pairs updated so far
    rewards: np.ndarray  # (729, 729) memoised reward, NaN where never computed


def _select(st: LoopSettings, learner: QLearner, s: int, rng: np.random.Generator, mask_row: np.ndarray) -> int:
    q = learner.q[s]
    if st.selection == "random":
        return policies.random_action(q, rng, mask_row)
    if st.selection == "egreedy":
        return policies.epsilon_greedy(q, rng, st.epsilon, mask_row)
    if st.selection == "softmax":
        return policies.softmax(q, rng, st.softmax_beta, mask_row)
    if st.selection == "ucb":
        counts = learner.visits[s]
        return policies.ucb(q, rng, counts, int(counts.sum()) + 1, st.ucb_reward_bound, mask_row)
    raise ValueError(f"unknown selection {st.selection!r}")


def run_learning(
    st: LoopSettings,
    sim: Callable[[int, int], Transition],
    rng: np.random.Generator,
    on_progress: Callable[[int], None] = lambda n: None,
) -> LoopResult:
    """Run `st.iterations` updates of eq. (5.12) from s0, calling `sim(s, a)` for each new pair."""
    mask = feasible_mask()
    learner = QLearner(N_STATES, N_ACTIONS, alpha=st.alpha, gamma=st.gamma, q_init=0.0, mask=mask)
    r_table = np.full((N_STATES, N_ACTIONS), np.nan)
    next_table = np.full((N_STATES, N_ACTIONS), -1, dtype=np.int64)
    n = st.iterations
    cols = {k: np.empty(n, dtype=np.int64) for k in ("s", "a", "s_next")}
    rew = np.empty(n)
    td = np.empty(n)
    expl = np.empty(n)
    snaps = {0: learner.q.astype(np.float32)}
    explored = {0: learner.visits > 0}
    s = st.s0
    reported = 0
    for i in range(n):
        a = _select(st, learner, s, rng, mask[s])
        if next_table[s, a] < 0:
            t = sim(s, a)
            r_table[s, a] = float(reward(st.reward, t.dx_m, t.dy_m, t.dz_m, t.tx_rad, t.ty_rad, t.tz_rad, st.scales))
            next_table[s, a] = t.s_next
        r, s_next = r_table[s, a], int(next_table[s, a])
        td[i] = learner.update(s, a, r, s_next)
        cols["s"][i], cols["a"][i], cols["s_next"][i], rew[i] = s, a, s_next, r
        expl[i] = learner.explored_fraction()
        s = s_next
        done = i + 1
        if done in SNAPSHOTS or done == n:
            snaps[done] = learner.q.astype(np.float32)
            explored[done] = learner.visits > 0
        if done % 1000 == 0 or done == n:
            on_progress(done - reported)  # iterations finished since the last call
            reported = done
    log = pd.DataFrame(
        {
            "iteration": np.arange(1, n + 1),
            "s": cols["s"],
            "a": cols["a"],
            "reward": rew,
            "s_next": cols["s_next"],
            "td_change": td,
            "explored_fraction": expl,
        }
    )
    return LoopResult(learner, log, snaps, explored, r_table)


def greedy_policy(q: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """pi*(s) = argmax over the feasible actions of Q(s, .) (eq. 5.13), ties broken at random; shape (729,)."""
    mask = feasible_mask()
    return np.array([policies.greedy(q[s], rng, mask[s]) for s in range(N_STATES)], dtype=np.int64)
