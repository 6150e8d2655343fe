"""The feasible action set of thesis §5.2: positive leg cycling, and no action that leaves every leg where it is.

Rule (derived from §5.2's text): per leg the walking cycle runs lifted -> front -> back -> lifted
("positive leg cycling"); a lifted leg is never put down behind (lifted -> back "does not make sense") and a
front leg is never lifted back (front -> lifted "does not help the robot walk"), so in one action each leg
either keeps its state or advances one step along the cycle. An action that keeps every leg (a = s) is no
move at all and is omitted too. That leaves 2^6 - 1 = 63 actions per state, 729 * 63 = 45927 of 729^2
pairs (8.64 %), the thesis's count.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from legbots_cli.gait.states import N_LEG_STATES, N_STATES, digits_table

# per-leg successor along the positive cycle: lifted(0) -> front(1) -> back(2) -> lifted(0)
NEXT_IN_CYCLE: tuple[int, ...] = (1, 2, 0)


def leg_move_allowed(frm: np.ndarray | int, to: np.ndarray | int) -> np.ndarray | bool:
    """A leg may stay or advance one step of the positive cycle."""
    frm, to = np.asarray(frm), np.asarray(to)
    return (to == frm) | (to == (frm + 1) % N_LEG_STATES)


@lru_cache(maxsize=1)
def _mask() -> np.ndarray:
    d = digits_table().astype(np.int64)
    per_leg = np.asarray(leg_move_allowed(d[:, None, :], d[None, :, :]))  # (s, a, leg)
    ok = np.asarray(per_leg.all(axis=2))
    ok[np.arange(N_STATES), np.arange(N_STATES)] = False  # a = s: no leg moves
    ok.setflags(write=False)
    return ok


def feasible_mask() -> np.ndarray:
    """(729, 729) read-only bool array: True where action a is feasible in state s."""
    return _mask()


def feasible_count() -> int:
    """Number of feasible state-action pairs (the thesis reports 45927)."""
    return int(_mask().sum())


def feasible_actions(s: int) -> np.ndarray:
    """Indices of the actions feasible in state s."""
    return np.flatnonzero(_mask()[s])
