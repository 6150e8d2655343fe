"""How the behaviours read the sensors: the range latch near the ultrasonic minimum range.

The readings type lives in legbots_cli.signals.readings (the sensor models make it, the behaviours read it); it is
re-exported here for the behaviours' old import path.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

from legbots_cli.signals.readings import TOUCHING_CM, US_NO_ECHO_CM, Readings

__all__ = ["TOUCHING_CM", "US_NO_ECHO_CM", "RangeLatch", "Readings"]


@dataclass
class RangeLatch:
    """How the robot reads its ultrasonic sensors near their minimum range (an obstacle it touches is very near).

    The NXT 9846 gives no echo (255) for a surface closer than its minimum range, e.g. when the robot is pressed
    against it (legbots_cli.sim.sensors).  So a side that read "near" and then loses its echo holds 0 cm (inside
    the minimum range) until a real echo comes back; a side in contact with a solid (a bump) reads 0 cm too.
    """

    near_cm: float  # a reading below this before the echo is lost means the obstacle came inside the blind zone, cm
    last: tuple[float, float] = field(default=(US_NO_ECHO_CM, US_NO_ECHO_CM))

    def apply(self, r: Readings, touch_left: bool = False, touch_right: bool = False) -> Readings:
        """The readings the behaviours use: lost-after-near echoes and touched sides become TOUCHING_CM."""
        out = []
        for raw, prev, touch in ((r.us_left_cm, self.last[0], touch_left), (r.us_right_cm, self.last[1], touch_right)):
            lost = raw >= US_NO_ECHO_CM and prev < self.near_cm
            out.append(TOUCHING_CM if touch or lost else raw)
        self.last = (out[0], out[1])
        if out[0] == r.us_left_cm and out[1] == r.us_right_cm:
            return r
        return replace(r, us_left_cm=out[0], us_right_cm=out[1])
