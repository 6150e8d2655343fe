"""Arkin's noise schema (Arkin 1989, "Motor schema-based mobile robot navigation", IJRR 8(4)): a labelled variant.

NOT the paper's: Wicaksono et al. (2011) never mention noise and do not cite Arkin 1989; their motor-schema robot
sums the subsumption robot's own wander (behaviors.wander.wander_vector).  This schema is used only when an
experiment sets `wander: noise` (no paper experiment does).

Arkin defines noise as a vector of fixed magnitude (its gain) in a random direction, the direction uniform over
all angles, held for a set persistence time before a new one is drawn; it is summed with the other schemas like
any of them, and its job is to push the robot off the stationary points of the summed field (local minima, the
balance of move-to-goal and avoid-obstacle) and to keep a robot that senses nothing moving.

The direction is drawn in the world frame and held there for the persistence window: a direction held in the
robot frame would turn with the robot, so steering towards it would spin the robot round on the spot instead of
moving it one way.  The robot tracks its heading by odometry (the NXT motors have encoders; Arkin's robot
dead-reckoned); the simulation reads the heading from the pose, i.e. odometry without drift.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from legbots_cli.coordination.motor_schema import SchemaVector


@dataclass(frozen=True)
class NoiseSettings:
    """Persistence of the noise schema (its gain is passed with the vector, like every schema's gain)."""

    persistence_s: float = 4.0  # a drawn direction is held this long, then a new one is drawn, s


@dataclass(frozen=True)
class NoiseState:
    """The noise schema's memory: the current world-frame direction and when it was drawn."""

    direction_rad: float = 0.0  # world-frame direction of the noise vector, rad, in [0, 2 pi)
    drawn_at_s: float = -math.inf  # time of the draw, s (-inf: nothing drawn yet)


def noise_update(state: NoiseState, t_s: float, s: NoiseSettings, rng: np.random.Generator) -> NoiseState:
    """Draw a new direction, uniform on [0, 2 pi), from `rng` once persistence_s has passed; otherwise keep it."""
    if t_s - state.drawn_at_s < s.persistence_s:
        return state
    return NoiseState(direction_rad=float(rng.uniform(0.0, 2.0 * math.pi)), drawn_at_s=t_s)


def noise_vector(state: NoiseState, yaw_rad: float, gain: float) -> SchemaVector:
    """The noise vector in the robot frame (x forward, y left): length `gain` along the world-frame direction."""
    rel = state.direction_rad - yaw_rad
    return SchemaVector(gain * math.cos(rel), gain * math.sin(rel))
