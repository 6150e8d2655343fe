"""Motor-schema coordinator (Arkin 1987; Wicaksono et al. 2011, secs. 2.1 and 3.1): planar vectors summed.

Each schema outputs a planar velocity vector in the robot frame (x forward, y left; length in units of the
schema's gain).  Arkin (1987, "Motor schema based navigation for a mobile robot", sec. III): move-to-goal is a
vector of fixed magnitude towards the goal; avoid-obstacle is zero outside the obstacle's sphere of influence,
grows linearly towards the safety margin and is *infinite* inside it.  Wander is the subsumption robot's own
wander behaviour as a vector (001 lines 88, 119, 129: both coordinators have the same behaviours and differ only in
how they mix them; legbots_cli.behaviors.wander.wander_vector); Arkin's (1989) noise schema
(legbots_cli.behaviors.noise) is kept as a labelled variant only (`wander: noise`).  The vectors are summed, and the sum is turned into a motor command by steering
towards its direction: forward command = cruise x min(|V|, 1) x cos(phi) (negative: back away), turn command =
turn_gain x clip(phi / 90 deg, -1, 1), phi the sum's direction.  An infinite avoid vector dominates every finite
one, so inside the safety margin the robot moves along the avoid direction only.  The stop schema, once released
("light sensors very near the candle"), brakes the robot.  Wandering is always computed, as in the sec. 3.1
pseudocode.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass

from legbots_cli.coordination.types import Decision, wheel_commands


@dataclass(frozen=True)
class SchemaVector:
    """One schema's planar output in the robot frame (dimensionless, gain units); `dominant` = infinite length.

    A dominant vector (Arkin's avoid-obstacle inside the safety margin) has unbounded magnitude: (x, y) then
    only gives its direction.
    """

    x: float  # forward component
    y: float  # leftward component
    dominant: bool = False

    @property
    def length(self) -> float:
        """Euclidean length (math.inf when dominant)."""
        return math.inf if self.dominant else math.hypot(self.x, self.y)


ZERO = SchemaVector(0.0, 0.0)


@dataclass(frozen=True)
class SchemaDrive:
    """How the summed vector becomes a motor vector (fractions of the top wheel speed)."""

    cruise: float = 0.5  # forward command for a sum of length >= 1 straight ahead
    turn_gain: float = 0.4  # turn command at a heading error of 90 deg or more


def vector_sum(vectors: Mapping[str, SchemaVector]) -> SchemaVector:
    """Arkin's sum: the plain vector sum, unless some vector is infinite, in which case the infinite ones win."""
    dom = [v for v in vectors.values() if v.dominant]
    if dom:
        return SchemaVector(sum(v.x for v in dom), sum(v.y for v in dom), dominant=True)
    return SchemaVector(sum(v.x for v in vectors.values()), sum(v.y for v in vectors.values()))


def steer(total: SchemaVector, drive: SchemaDrive) -> tuple[float, float]:
    """(v, omega) that follows `total`: speed ~ |V| cos(phi), turn ~ phi, phi = direction of `total` (rad)."""
    if total.x == 0.0 and total.y == 0.0:
        return 0.0, 0.0
    phi = math.atan2(total.y, total.x)  # in (-pi, pi]; a vector straight behind turns left (phi = +pi)
    mag = 1.0 if total.dominant else min(1.0, math.hypot(total.x, total.y))
    v = drive.cruise * mag * math.cos(phi)
    omega = drive.turn_gain * max(-1.0, min(1.0, phi / (math.pi / 2)))
    return v, omega


def motor_schema(
    vectors: Mapping[str, SchemaVector], stop_active: bool, drive: SchemaDrive, stop_name: str = "stop"
) -> Decision:
    """Sec. 3.1 motor schema: stop brakes; otherwise sum the schema vectors and steer along the sum."""
    weights = {name: v.length for name, v in vectors.items()}
    weights[stop_name] = 1.0 if stop_active else 0.0
    if stop_active:
        return Decision(left=0.0, right=0.0, behavior=stop_name, weights=weights, stop=True)
    left, right = wheel_commands(*steer(vector_sum(vectors), drive))
    best, best_len = "none", 0.0  # the largest contributor (first one wins a tie; a dominant vector wins)
    for n, vec in vectors.items():
        if vec.length > best_len:
            best, best_len = n, vec.length
    return Decision(left=left, right=right, behavior=best, weights=weights, stop=False)
