"""The sensor readings the behaviours see: two ultrasonic ranges (cm) and two light levels (raw 0-1024)."""

from __future__ import annotations

from dataclasses import dataclass, field, replace

US_NO_ECHO_CM: float = 255.0  # NXT 9846 reading when no echo comes back, cm
TOUCHING_CM: float = 0.0  # range the controller assigns to an obstacle inside the sensor's minimum range, cm


@dataclass(frozen=True)
class Readings:
    """One control step's sensor readings, in the NXT sensors' own scales."""

    us_left_cm: float  # front-left ultrasonic range, cm (0-255, 255 = no echo)
    us_right_cm: float  # front-right ultrasonic range, cm
    light_left: float  # front-left light sensor, raw 0-1024
    light_right: float  # front-right light sensor, raw 0-1024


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
