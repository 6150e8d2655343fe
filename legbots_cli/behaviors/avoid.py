"""Obstacle avoidance (Wicaksono et al. 2011, sec. 3.1): turn away from the side whose ultrasonic range is near."""

from __future__ import annotations

from dataclasses import dataclass

from legbots_cli.behaviors.readings import Readings
from legbots_cli.coordination.types import INACTIVE, Response


@dataclass(frozen=True)
class AvoidSettings:
    """Thresholds and motor vector of the avoid behaviour."""

    near_cm: float = 25.0  # releaser: an ultrasonic range below this is "near the obstacle", cm
    very_near_cm: float = 10.0  # at or below this range the activation is 1 and the robot backs off, cm
    speed: float = 0.2  # forward command while turning away (fraction of max wheel speed)
    turn: float = 0.4  # turn command magnitude (fraction of max wheel speed)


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
