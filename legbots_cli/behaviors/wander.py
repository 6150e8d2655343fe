"""Wandering (Wicaksono et al. 2011, sec. 3.1): drive forward with a random turn that is redrawn periodically."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from legbots_cli.coordination.types import Response


@dataclass(frozen=True)
class WanderSettings:
    """Motor vector and randomness of the wander behaviour."""

    speed: float = 0.5  # forward command (fraction of max wheel speed)
    turn_max: float = 0.2  # the random turn command is uniform in [-turn_max, turn_max]
    period_s: float = 1.0  # a new random turn is drawn this often, s


@dataclass(frozen=True)
class WanderState:
    """The wander behaviour's memory: the current random turn and when it was drawn."""

    turn: float = 0.0
    drawn_at_s: float = -np.inf


def wander_update(state: WanderState, t_s: float, s: WanderSettings, rng: np.random.Generator) -> WanderState:
    """Redraw the random turn from `rng` when period_s has elapsed since the last draw; otherwise keep it."""
    if t_s - state.drawn_at_s < s.period_s:
        return state
    return WanderState(turn=float(rng.uniform(-s.turn_max, s.turn_max)), drawn_at_s=t_s)


def wander(state: WanderState, s: WanderSettings) -> Response:
    """Always released: forward at `speed` with the state's current random turn."""
    return Response(v=s.speed, omega=state.turn, activation=1.0)
