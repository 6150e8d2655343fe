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

from legbots_cli.fuzzy.rewards import RewardScales, reward_one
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
    ucb_reward_bound: float | None = None  # R of eq. (5.9); None: the width of the reward's range (see ucb_R)
    scales: RewardScales = RewardScales()
    s0: int = 0


@dataclass
class LoopResult:
    learner: QLearner
    log: pd.DataFrame  # one row per iteration
    snapshots: dict[int, np.ndarray]  # iteration -> Q (float32) after that many updates
    explored: dict[int, np.ndarray]  # iteration -> bool mask of pairs updated so far
    rewards: np.ndarray  # (729, 729) memoised reward, NaN where never computed
    last_change: np.ndarray  # (729,) iteration at which the state's greedy action last changed (0: never)


# at a checkpoint: (iterations done, Q, last_change); the caller measures Q there (it must not keep references)
OnCheckpoint = Callable[[int, np.ndarray, np.ndarray], None]


FUZZY_REWARD_RANGE: tuple[float, float] = (-1.0, 1.0)  # output universe of both fuzzy rewards (very_bad..very_good)


def ucb_R(st: LoopSettings, seen_min: float, seen_max: float) -> float:
    """R of eq. (5.9) matched to the reward's range: the width of the range the reward can take, as UCB1's
    sqrt(2 ln t / n) assumes rewards in [0, 1] - 2.0 for the fuzzy rewards (outputs in [-1, 1]); the functional
    reward (5.6) is unbounded, so its R is the width of the rewards seen so far (1.0 before two differ). A
    configured `ucb_reward_bound` overrides both."""
    if st.ucb_reward_bound is not None:
        return float(st.ucb_reward_bound)
    if st.reward in ("fuzzy6", "fuzzy_lambda"):
        return FUZZY_REWARD_RANGE[1] - FUZZY_REWARD_RANGE[0]
    width = seen_max - seen_min
    return float(width) if np.isfinite(width) and width > 0 else 1.0


def _select(
    st: LoopSettings,
    learner: QLearner,
    s: int,
    rng: np.random.Generator,
    mask_row: np.ndarray,
    t: int,
    r_sum: np.ndarray,
    r_range: tuple[float, float],
) -> int:
    q = learner.q[s]
    if st.selection == "random":
        return policies.random_action(q, rng, mask_row)
    if st.selection == "egreedy":
        return policies.epsilon_greedy(q, rng, st.epsilon, mask_row)
    if st.selection == "softmax":
        return policies.softmax(q, rng, st.softmax_beta, mask_row)
    if st.selection == "ucb":  # eq. (5.9): mean reward of each pair, t = iterations so far (global), R as ucb_R
        counts = learner.visits[s]
        mean_r = np.divide(r_sum[s], counts, out=np.zeros(counts.shape), where=counts > 0)
        return policies.ucb(mean_r, rng, counts, t, ucb_R(st, *r_range), mask_row)
    raise ValueError(f"unknown selection {st.selection!r}")


def run_learning(
    st: LoopSettings,
    sim: Callable[[int, int], Transition],
    rng: np.random.Generator,
    on_progress: Callable[[int], None] = lambda n: None,
    checkpoints: frozenset[int] = frozenset(),
    on_checkpoint: OnCheckpoint | None = None,
) -> LoopResult:
    """Run `st.iterations` updates of eq. (5.12) from s0, calling `sim(s, a)` for each new pair and
    `on_checkpoint` after the iterations in `checkpoints` (and after 0). The greedy action of each state (argmax
    over its feasible actions, ties to the lowest action index) is followed through every update: `last_change`."""
    mask = feasible_mask()
    learner = QLearner(N_STATES, N_ACTIONS, alpha=st.alpha, gamma=st.gamma, q_init=0.0, mask=mask)
    r_table = np.full((N_STATES, N_ACTIONS), np.nan)
    next_table = np.full((N_STATES, N_ACTIONS), -1, dtype=np.int64)
    n = st.iterations
    cols = {k: np.empty(n, dtype=np.int64) for k in ("state", "action", "next_state")}
    r_sum = np.zeros((N_STATES, N_ACTIONS)) if st.selection == "ucb" else np.zeros((1, 1))
    r_lo, r_hi = np.inf, -np.inf
    rew = np.empty(n)
    td = np.empty(n)
    expl = np.empty(n)
    snaps = {0: learner.q.astype(np.float32)}
    explored = {0: learner.visits > 0}
    idx = [np.flatnonzero(row) for row in mask]
    greedy_now = np.array([r[0] for r in idx], dtype=np.int64)  # Q = 0: every action ties
    last_change = np.zeros(N_STATES, dtype=np.int64)
    if on_checkpoint is not None:
        on_checkpoint(0, learner.q, last_change)
    s = st.s0
    reported = 0
    for i in range(n):
        a = _select(st, learner, s, rng, mask[s], i + 1, r_sum, (r_lo, r_hi))
        if next_table[s, a] < 0:
            t = sim(s, a)
            r_table[s, a] = reward_one(st.reward, t.dx_m, t.dy_m, t.dz_m, t.tx_rad, t.ty_rad, t.tz_rad, st.scales)
            next_table[s, a] = t.s_next
        r, s_next = r_table[s, a], int(next_table[s, a])
        if st.selection == "ucb":
            r_sum[s, a] += r
            r_lo, r_hi = min(r_lo, r), max(r_hi, r)
        td[i] = learner.update(s, a, r, s_next)
        row = idx[s]
        g = int(row[int(np.argmax(learner.q[s, row]))])
        if g != greedy_now[s]:
            greedy_now[s], last_change[s] = g, i + 1
        cols["state"][i], cols["action"][i], cols["next_state"][i], rew[i] = s, a, s_next, r
        expl[i] = learner.explored_fraction()
        s = s_next
        done = i + 1
        if done in SNAPSHOTS or done == n:
            snaps[done] = learner.q.astype(np.float32)
            explored[done] = learner.visits > 0
        if on_checkpoint is not None and done in checkpoints:
            on_checkpoint(done, learner.q, last_change)
        if done % 1000 == 0 or done == n:
            on_progress(done - reported)  # iterations finished since the last call
            reported = done
    log = pd.DataFrame(
        {
            "iteration": np.arange(1, n + 1),
            "state": cols["state"],
            "action": cols["action"],
            "reward": rew,
            "next_state": cols["next_state"],
            "td_change": td,
            "explored_fraction": expl,
        }
    )
    return LoopResult(learner, log, snaps, explored, r_table, last_change)


def greedy_policy(q: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """pi*(s) = argmax over the feasible actions of Q(s, .) (eq. 5.13), ties broken at random; shape (729,)."""
    mask = feasible_mask()
    return np.array([policies.greedy(q[s], rng, mask[s]) for s in range(N_STATES)], dtype=np.int64)
