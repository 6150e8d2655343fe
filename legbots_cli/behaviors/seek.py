"""Search target (Wicaksono et al. 2011, sec. 3.1): when a light sensor sees the candle, steer to the brighter side."""

from __future__ import annotations

from dataclasses import dataclass

from legbots_cli.behaviors.readings import Readings
from legbots_cli.coordination.types import INACTIVE, Response


@dataclass(frozen=True)
class SeekSettings:
    """Releaser threshold and motor vector of the search-target behaviour."""

    near_level: float = 230.0  # releaser: a light reading above this is "near with candle light", raw 0-1024
    speed: float = 0.5  # forward command towards the light (fraction of max wheel speed)
    turn_gain: float = 0.4  # turn command at a full left/right imbalance (fraction of max wheel speed)


def seek(r: Readings, s: SeekSettings) -> Response:
    """Drive forward, turning by turn_gain x (L - R) / (L + R), i.e. towards the brighter light sensor."""
    if max(r.light_left, r.light_right) <= s.near_level:
        return INACTIVE
    total = max(r.light_left + r.light_right, 1e-9)
    imbalance = (r.light_left - r.light_right) / total
    # the normalised imbalance of two positive readings lies in [-1, 1]; scale it to a usable turn command
    omega = s.turn_gain * max(-1.0, min(1.0, 4.0 * imbalance))
    return Response(v=s.speed, omega=omega, activation=1.0)
