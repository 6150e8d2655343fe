"""NXT two-wheeler geometry, motor and contact constants (they must match robots/nxt/nxt.urdf)."""

from __future__ import annotations

import math
from pathlib import Path

from legbots_cli.config.paths import data_dir


def urdf_path() -> Path:
    """robots/nxt/nxt.urdf of the project."""
    return data_dir("robots") / "nxt" / "nxt.urdf"


# --- geometry (must match robots/nxt/nxt.urdf) ---------------------------------------------------------------
WHEEL_RADIUS_M: float = 0.028  # LEGO 56 mm tyre
TRACK_M: float = 0.12  # distance between the wheel contact lines, m
BODY_RADIUS_M: float = 0.12  # radius of a circle around the robot's footprint (axle midpoint centre), m

# --- NXT servo motor (9 V supply) ----------------------------------------------------------------------------
NO_LOAD_RPM: float = 170.0  # NXT motor no-load speed at 9 V, rpm
MAX_WHEEL_RAD_S: float = NO_LOAD_RPM * 2.0 * math.pi / 60.0  # = 17.8 rad/s; a command of 1 maps to this
STALL_TORQUE_NM: float = 0.5  # NXT motor stall torque at 9 V, N*m (reference only)
CONTINUOUS_TORQUE_NM: float = (
    0.3  # torque limit of the velocity controller: 60 % of stall, a plausible continuous rating
)
MAX_SPEED_M_S: float = MAX_WHEEL_RAD_S * WHEEL_RADIUS_M  # = 0.50 m/s straight-line top speed

# --- contact properties ---------------------------------------------------------------------------------------
WHEEL_FRICTION: float = 1.0  # rubber tyre
CASTER_FRICTION: float = 0.0  # a ball caster rolls freely; modelled as a frictionless sliding sphere
