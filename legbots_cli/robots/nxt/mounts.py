"""Where the NXT carries its sensors (Wicaksono et al. 2011, sec. 3.2); the sensor models take these as arguments."""

from __future__ import annotations

import math

from legbots_cli.sim.geometry import Mount
from legbots_cli.sim.sensors import SensorMounts

# Sec. 3.2: two ultrasonic sensors facing front-left / front-right, two light sensors front-left / front-right.
US_LEFT = Mount(0.05, 0.035, 0.10, math.radians(20.0))  # mounted high on the brick, 20 deg outwards (assumed)
US_RIGHT = Mount(0.05, -0.035, 0.10, math.radians(-20.0))
LIGHT_LEFT = Mount(0.055, 0.03, 0.04, math.radians(30.0))  # low at the front, 30 deg outwards (assumed)
LIGHT_RIGHT = Mount(0.055, -0.03, 0.04, math.radians(-30.0))

NXT_MOUNTS = SensorMounts(us_left=US_LEFT, us_right=US_RIGHT, light_left=LIGHT_LEFT, light_right=LIGHT_RIGHT)
