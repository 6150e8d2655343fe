"""Stop (Wicaksono et al. 2011, sec. 3.1): when a light sensor reads the candle very near, the robot halts."""

from __future__ import annotations

from dataclasses import dataclass

from legbots_cli.behaviors.readings import Readings
from legbots_cli.coordination.types import INACTIVE, Response


@dataclass(frozen=True)
class StopSettings:
    """Releaser threshold of the stop behaviour."""

    very_near_level: float = 700.0  # releaser: a light reading at or above this is "very near", raw 0-1024


def stop(r: Readings, s: StopSettings) -> Response:
    """Zero motor vector with activation 1 when either light sensor reads at least very_near_level."""
    if max(r.light_left, r.light_right) >= s.very_near_level:
        return Response(v=0.0, omega=0.0, activation=1.0)
    return INACTIVE
