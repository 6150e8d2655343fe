"""Search target (Wicaksono et al. 2011, sec. 3.1): when a light sensor sees the candle, steer to the brighter side.

`seek_vector` is Arkin's (1987) move-to-goal schema: a vector of length `gain` towards the candle's bearing.  The
bearing comes from the two light sensors at +/- axis_rad with cosine gain: (L - R) / (L + R) = tan(b) tan(axis)
for a distant source, so b = atan(imbalance / tan(axis)) (the ambient light both sensors add only shrinks b).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from legbots_cli.behaviors.readings import Readings
from legbots_cli.coordination.motor_schema import ZERO, SchemaVector
from legbots_cli.coordination.types import INACTIVE, Response


@dataclass(frozen=True)
class SeekSettings:
    """Releaser threshold and motor vector of the search-target behaviour."""

    near_level: float = 230.0  # releaser: a light reading above this is "near with candle light", raw 0-1024
    speed: float = 0.5  # forward command towards the light (fraction of max wheel speed)
    turn_gain: float = 0.4  # turn command at a full left/right imbalance (fraction of max wheel speed)
    axis_rad: float = math.radians(30.0)  # the light sensors' axes, +/- this from the heading (NXT mounts)


def seek(r: Readings, s: SeekSettings) -> Response:
    """Drive forward, turning by turn_gain x (L - R) / (L + R), i.e. towards the brighter light sensor."""
    if max(r.light_left, r.light_right) <= s.near_level:
        return INACTIVE
    total = max(r.light_left + r.light_right, 1e-9)
    imbalance = (r.light_left - r.light_right) / total
    # the normalised imbalance of two positive readings lies in [-1, 1]; scale it to a usable turn command
    omega = s.turn_gain * max(-1.0, min(1.0, 4.0 * imbalance))
    return Response(v=s.speed, omega=omega, activation=1.0)


def seek_vector(r: Readings, s: SeekSettings, gain: float) -> SchemaVector:
    """Move-to-goal: length `gain` towards the bearing estimated from the light imbalance; zero when not released."""
    if max(r.light_left, r.light_right) <= s.near_level:
        return ZERO
    total = max(r.light_left + r.light_right, 1e-9)
    bearing = math.atan((r.light_left - r.light_right) / total / math.tan(s.axis_rad))
    return SchemaVector(gain * math.cos(bearing), gain * math.sin(bearing))
