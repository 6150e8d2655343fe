"""The gait MDP as the learner sees it: R(s, a) of a reward kind and s'(s, a) for every feasible pair (thesis 5.2),
read from the memoised transitions Sim(s, a) (gait/cache.py), for value iteration (gait/optimal.py)."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from legbots_cli.fuzzy.rewards import RewardScales, reward_one
from legbots_cli.gait.cache import Transition
from legbots_cli.gait.feasible import feasible_mask
from legbots_cli.gait.optimal import Model
from legbots_cli.gait.states import N_STATES

MOTION: tuple[str, ...] = ("dx_m", "dy_m", "dz_m", "tx_rad", "ty_rad", "tz_rad")


def feasible_table() -> np.ndarray:
    """(729, 63) int64: the feasible actions of each state, in increasing action index."""
    mask = feasible_mask()
    return np.stack([np.flatnonzero(mask[s]) for s in range(N_STATES)]).astype(np.int64)


def motion_arrays(lookup: Callable[[int, int], Transition]) -> tuple[dict[str, np.ndarray], np.ndarray, np.ndarray]:
    """The six trunk-motion inputs of every feasible pair, (729, 63) each, their next states and action table."""
    actions = feasible_table()
    cols: dict[str, np.ndarray] = {c: np.empty(actions.shape) for c in MOTION}
    s_next = np.empty(actions.shape, dtype=np.int64)
    for s in range(N_STATES):
        for j, a in enumerate(actions[s]):
            t = lookup(s, int(a))
            for c in MOTION:
                cols[c][s, j] = getattr(t, c)
            s_next[s, j] = t.s_next
    return cols, s_next, actions


def gait_model(
    motion: dict[str, np.ndarray], s_next: np.ndarray, actions: np.ndarray, kind: str, scales: RewardScales
) -> Model:
    """The model under reward `kind`: R(s, a) exactly as the learning computes it (the same reward_one call on the
    same transition), s'(s, a) as Sim measured it."""
    dx, dy, dz, tx, ty, tz = (motion[c].ravel().tolist() for c in MOTION)
    r = np.array(
        [reward_one(kind, dx[i], dy[i], dz[i], tx[i], ty[i], tz[i], scales) for i in range(len(dx))],
        dtype=np.float64,
    )
    return Model(actions=actions, reward=r.reshape(actions.shape), s_next=s_next)
