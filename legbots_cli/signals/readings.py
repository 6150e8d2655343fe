"""The sensor readings the behaviours see: two ultrasonic ranges (cm) and two light levels (raw 0-1024).

Made by the NXT's sensor models (legbots_cli.sim.sensors), read by the behaviours (legbots_cli.behaviors).
"""

from __future__ import annotations

from dataclasses import dataclass

US_NO_ECHO_CM: float = 255.0  # NXT 9846 reading when no echo comes back, cm
TOUCHING_CM: float = 0.0  # range the controller assigns to an obstacle inside the sensor's minimum range, cm


@dataclass(frozen=True)
class Readings:
    """One control step's sensor readings, in the NXT sensors' own scales."""

    us_left_cm: float  # front-left ultrasonic range, cm (0-255, 255 = no echo)
    us_right_cm: float  # front-right ultrasonic range, cm
    light_left: float  # front-left light sensor, raw 0-1024
    light_right: float  # front-right light sensor, raw 0-1024
