"""Obstacle avoidance (Wicaksono et al. 2011, sec. 3.1): turn away from the side whose ultrasonic range is near.

`avoid` is the competitive (subsumption) behaviour; `avoid_vector` is Arkin's (1987) avoid-obstacle schema for the
motor-schema coordinator: per ultrasonic sensor a vector pointing back along the sensor's axis, of length 0 beyond
the sphere of influence (near_cm), gain x (S - d) / (S - R) between it and the safety margin R (very_near_cm), and
infinite (dominant) inside the safety margin.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from legbots_cli.behaviors.readings import Readings
from legbots_cli.coordination.motor_schema import ZERO, SchemaVector
from legbots_cli.coordination.types import INACTIVE, Response


@dataclass(frozen=True)
class AvoidSettings:
    """Thresholds and motor vector of the avoid behaviour."""

    near_cm: float = 25.0  # releaser: an ultrasonic range below this is "near the obstacle", cm
    very_near_cm: float = 10.0  # at or below this range the activation is 1 and the robot backs off, cm
    speed: float = 0.2  # forward command while turning away (fraction of max wheel speed)
    turn: float = 0.4  # turn command magnitude (fraction of max wheel speed)
    sensor_yaw_rad: float = math.radians(20.0)  # the ultrasonic sensors' axes, +/- this from the heading (NXT mounts)


def avoid(r: Readings, s: AvoidSettings) -> Response:
    """Turn away from the nearer obstacle side; activation rises linearly from near_cm (0) to very_near_cm (1).

    Obstacle near on the left only -> turn right; on the right only -> turn left; on both -> turn towards the
    side with the longer range (left on a tie).  Closer than very_near_cm on the nearer side -> reverse slowly
    while turning.  This is the graded form of Arkin's avoid-obstacle schema (magnitude zero outside the sphere
    of influence, maximal at the safety margin); a competitive coordinator uses only whether it is active.
    """
    left_near = r.us_left_cm < s.near_cm
    right_near = r.us_right_cm < s.near_cm
    if not (left_near or right_near):
        return INACTIVE
    nearest = min(r.us_left_cm, r.us_right_cm)
    span = max(s.near_cm - s.very_near_cm, 1e-9)
    activation = min(1.0, max(0.0, (s.near_cm - nearest) / span))
    activation = max(activation, 1e-3)  # released: strictly positive even exactly at the threshold
    if left_near and not right_near:
        omega = -s.turn
    elif right_near and not left_near:
        omega = s.turn
    else:
        omega = s.turn if r.us_left_cm >= r.us_right_cm else -s.turn
    v = -s.speed if nearest <= s.very_near_cm else s.speed
    return Response(v=v, omega=omega, activation=activation)


def avoid_vector(r: Readings, s: AvoidSettings, gain: float) -> SchemaVector:
    """Arkin's avoid-obstacle vector from the two ranges: away from each sensor's axis; dominant inside very_near_cm."""
    span = max(s.near_cm - s.very_near_cm, 1e-9)
    x = y = 0.0
    dx = dy = 0.0  # directions of the sides inside the safety margin
    for d, yaw in ((r.us_left_cm, s.sensor_yaw_rad), (r.us_right_cm, -s.sensor_yaw_rad)):
        if d >= s.near_cm:
            continue
        ux, uy = -math.cos(yaw), -math.sin(yaw)  # pointing back from the obstacle seen along this axis
        if d <= s.very_near_cm:
            dx, dy = dx + ux, dy + uy
        else:
            mag = gain * (s.near_cm - d) / span
            x, y = x + mag * ux, y + mag * uy
    if dx or dy:
        return SchemaVector(dx, dy, dominant=True)
    if x == 0.0 and y == 0.0:
        return ZERO
    return SchemaVector(x, y)


def balance_range_cm(s: AvoidSettings, gain_avoid: float, pull: float) -> float:
    """The range at which the motor-schema avoid vector (`avoid_vector`, one side) is as long as `pull`, cm.

    Its length is gain_avoid x (near - d) / (near - very_near) between the two ranges, so it equals `pull` at
    d = near - (near - very_near) x pull / gain_avoid; a forward pull no longer than that can carry the robot no
    nearer to a surface straight ahead.  Clipped to [very_near_cm, near_cm] (inside very_near the vector is
    unbounded; a pull of 0 balances at the edge of the sphere of influence)."""
    span = s.near_cm - s.very_near_cm
    d = s.near_cm - span * pull / max(gain_avoid, 1e-9)
    return max(s.very_near_cm, min(s.near_cm, d))
