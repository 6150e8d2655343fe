"""Robot-independent planar geometry: a robot's pose on the floor and where a sensor sits on a robot."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Pose2D:
    """Planar pose of a robot's reference point: position (m) and heading (rad, 0 = +x)."""

    x_m: float
    y_m: float
    yaw_rad: float


@dataclass(frozen=True)
class Mount:
    """A sensor's place on the robot: offset from the robot's reference point (robot frame, m) and its heading (rad)."""

    x_m: float
    y_m: float
    z_m: float  # height above the floor, m
    yaw_rad: float  # sensor axis relative to the robot's heading, counter-clockwise positive


def mount_in_world(pose: Pose2D, mount: Mount) -> tuple[np.ndarray, float]:
    """World position (m) and axis heading (rad) of a sensor mounted at `mount` on a robot at `pose`."""
    c, s = math.cos(pose.yaw_rad), math.sin(pose.yaw_rad)
    x = pose.x_m + c * mount.x_m - s * mount.y_m
    y = pose.y_m + s * mount.x_m + c * mount.y_m
    return np.array([x, y, mount.z_m]), pose.yaw_rad + mount.yaw_rad
