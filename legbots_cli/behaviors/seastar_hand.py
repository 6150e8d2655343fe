"""The ceiling of the sea-star learning ladder (issue 33): a hand-written controller with the learners' sensors and
actions (Prihastono et al. 2012, seed 000: three IR rangers, two light cells, the reconstructed OA and TS sets).

Turn away from the nearer side when an IR reading is above eq. (8)'s d_k (OA's turn_right / turn_left); otherwise,
with the light in view, steer toward the brighter light cell (TS's little_turn_left / little_turn_right) or walk
ahead when the two cells agree within `margin`; otherwise walk ahead (move_forward).  Stop still has the highest
priority (the task's).  Pure; no pybullet.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from legbots_cli.signals.seastar import SeaAction


@dataclass(frozen=True)
class HandSettings:
    """Thresholds of the hand controller (counts)."""

    d_k: float = 300.0  # eq. (8): an IR reading above this is near: turn away
    light_seen: float = 160.0  # the light is in view above this (ambient 150 + 5 noise sd)
    margin: float = 10.0  # the cells agree when their readings differ by at most this (5 light noise sd)


def _named(actions: Sequence[SeaAction], name: str) -> SeaAction:
    for a in actions:
        if a.name == name:
            return a.bounded()
    raise ValueError(f"the hand controller needs an action named {name!r}; have {', '.join(a.name for a in actions)}")


def hand_action(
    ir: np.ndarray, light: np.ndarray, oa: Sequence[SeaAction], ts: Sequence[SeaAction], s: HandSettings
) -> SeaAction:
    """The hand controller's action for one iteration from the last IR [left, front, right] and light [left, right]
    readings, taken from the OA set (turns) and the TS set (little turns, move_forward)."""
    if float(np.max(ir)) > s.d_k:  # the nearer side reads more: turn the other way
        return _named(oa, "turn_right" if ir[0] >= ir[2] else "turn_left")
    if float(np.max(light)) > s.light_seen:
        diff = float(light[0] - light[1])
        if diff > s.margin:
            return _named(ts, "little_turn_left")
        if diff < -s.margin:
            return _named(ts, "little_turn_right")
    return _named(ts, "move_forward")
