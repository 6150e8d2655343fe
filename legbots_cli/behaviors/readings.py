"""The sensor readings the behaviours see: two ultrasonic ranges (cm) and two light levels (raw 0-1024)."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Readings:
    """One control step's sensor readings, in the NXT sensors' own scales."""

    us_left_cm: float  # front-left ultrasonic range, cm (0-255, 255 = no echo)
    us_right_cm: float  # front-right ultrasonic range, cm
    light_left: float  # front-left light sensor, raw 0-1024
    light_right: float  # front-right light sensor, raw 0-1024
