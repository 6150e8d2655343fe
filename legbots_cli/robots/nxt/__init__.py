"""The LEGO NXT two-wheeler: geometry and motor constants, its sensor mounts, the wheel-velocity controller."""

from legbots_cli.robots.nxt.geometry import (
    BODY_RADIUS_M,
    CASTER_FRICTION,
    CONTINUOUS_TORQUE_NM,
    MAX_SPEED_M_S,
    MAX_WHEEL_RAD_S,
    NO_LOAD_RPM,
    STALL_TORQUE_NM,
    TRACK_M,
    WHEEL_FRICTION,
    WHEEL_RADIUS_M,
    urdf_path,
)
from legbots_cli.robots.nxt.mounts import LIGHT_LEFT, LIGHT_RIGHT, NXT_MOUNTS, US_LEFT, US_RIGHT
from legbots_cli.robots.nxt.robot import NxtRobot
from legbots_cli.sim.geometry import Mount, Pose2D

__all__ = [
    "BODY_RADIUS_M",
    "CASTER_FRICTION",
    "CONTINUOUS_TORQUE_NM",
    "LIGHT_LEFT",
    "LIGHT_RIGHT",
    "MAX_SPEED_M_S",
    "MAX_WHEEL_RAD_S",
    "NO_LOAD_RPM",
    "NXT_MOUNTS",
    "STALL_TORQUE_NM",
    "TRACK_M",
    "US_LEFT",
    "US_RIGHT",
    "WHEEL_FRICTION",
    "WHEEL_RADIUS_M",
    "Mount",
    "NxtRobot",
    "Pose2D",
    "urdf_path",
]
