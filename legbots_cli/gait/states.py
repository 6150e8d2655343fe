"""The 729 leg-configuration states of thesis eq. (5.1) and the 729 actions of eq. (5.3), with their base-3 codec.

Thesis 003 §5.2: each of the six legs is in one of three states, coded (eq. 5.1, digits 0..2):
    0 = lifted (the thesis's "state 1"), 1 = on the ground in front of the rest position ("state 2"),
    2 = on the ground behind the rest position ("state 3").
A robot state is the base-3 number s = sum_i s_i 3^(6-i), leg 1 the most significant digit; 000000_3 is all
legs lifted (the learning's s0). An action (eq. 5.3) is the next leg configuration, so it uses the same code.
The leg-state codes are defined once in robots/legged/states.py, the leg count in robots/hexapod/geometry.py.
"""

from __future__ import annotations

import numpy as np

from legbots_cli.robots.hexapod.geometry import N_LEGS
from legbots_cli.robots.legged.states import BACK, FRONT, LEG_STATE_NAMES, LIFTED, N_LEG_STATES

N_STATES: int = N_LEG_STATES**N_LEGS  # 729
N_ACTIONS: int = N_STATES  # an action is the next configuration (eq. 5.3)

_WEIGHTS = N_LEG_STATES ** np.arange(N_LEGS - 1, -1, -1)  # 243, 81, 27, 9, 3, 1

__all__ = [
    "BACK",
    "FRONT",
    "LEG_STATE_NAMES",
    "LIFTED",
    "N_ACTIONS",
    "N_LEGS",
    "N_LEG_STATES",
    "N_STATES",
    "decode",
    "digits_table",
    "encode",
    "label",
]


def encode(legs: tuple[int, ...] | list[int] | np.ndarray) -> int:
    """Six leg states (leg 1 first) -> state index 0..728."""
    legs = np.asarray(legs, dtype=np.int64)
    if legs.shape != (N_LEGS,) or legs.min() < 0 or legs.max() >= N_LEG_STATES:
        raise ValueError(f"need six leg states in 0..2, got {legs.tolist()}")
    return int(legs @ _WEIGHTS)


def decode(index: int) -> tuple[int, ...]:
    """State index 0..728 -> six leg states (leg 1 first)."""
    if not 0 <= index < N_STATES:
        raise ValueError(f"state index must be in 0..{N_STATES - 1}, got {index}")
    return tuple(int(d) for d in (index // _WEIGHTS) % N_LEG_STATES)


def digits_table() -> np.ndarray:
    """(729, 6) int8 array: row j holds the leg states of state j."""
    idx = np.arange(N_STATES)[:, None]
    return ((idx // _WEIGHTS[None, :]) % N_LEG_STATES).astype(np.int8)


def label(index: int) -> str:
    """The thesis's base-3 string of a state, e.g. '000000'."""
    return "".join(str(d) for d in decode(index))
