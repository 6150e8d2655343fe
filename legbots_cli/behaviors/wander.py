"""Wandering (Wicaksono et al. 2011, sec. 3.1): drive forward with a random turn that is redrawn periodically.

`wander` is the behaviour as subsumption applies it; `wander_vector` is the same behaviour as a motor-schema
contribution (sec. 3.1: "Compute wandering behavior contribution"; line 119: the behaviour structure is the
subsumption robot's, only the mixing differs): the planar vector that motor schema's `steer` turns into this
wander's own turn command, of length `gain`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from legbots_cli.coordination.motor_schema import SchemaVector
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


def wander_vector(state: WanderState, schema_turn_gain: float, gain: float) -> SchemaVector:
    """Subsumption's wander as a motor-schema vector (robot frame, x forward, y left), length `gain`.

    Its direction phi is the heading error at which motor schema's steering (turn = schema_turn_gain x
    clip(phi / 90 deg, -1, 1), `coordination.motor_schema.steer`) commands the wander's own turn, so wander alone
    turns the motor-schema robot exactly as it turns the subsumption robot; its forward command is the steering's
    cruise x gain x cos(phi)."""
    frac = max(-1.0, min(1.0, state.turn / max(schema_turn_gain, 1e-9)))
    phi = frac * math.pi / 2.0
    return SchemaVector(gain * math.cos(phi), gain * math.sin(phi))
