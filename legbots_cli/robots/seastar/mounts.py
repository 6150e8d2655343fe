"""The sea-star's sensor mounts (data in robots/seastar/geometry.yaml `sensors:`): 3 IR on the front half, 2 light."""

from __future__ import annotations

import math

from legbots_cli.robots.seastar.geometry import Geometry, load_geometry
from legbots_cli.sim.geometry import Mount, Pose2D

IR_NAMES: tuple[str, str, str] = ("ir_left", "ir_front", "ir_right")
LIGHT_NAMES: tuple[str, str] = ("light_left", "light_right")


def _rim(geom: Geometry, angle_deg: float, axis_deg: float | None = None) -> Mount:
    """A sensor on the body rim at `angle_deg` from ahead, looking along `axis_deg` (default: radially outward)."""
    a = math.radians(angle_deg)
    s = geom.sensors
    yaw = a if axis_deg is None else math.radians(axis_deg)
    return Mount(s.rim_radius_m * math.cos(a), s.rim_radius_m * math.sin(a), s.height_m, yaw)


def ir_mounts(geom: Geometry | None = None) -> tuple[Mount, ...]:
    """[ir_left, ir_front, ir_right] on the body rim, each facing radially outward."""
    g = geom or load_geometry()
    return tuple(_rim(g, a) for a in g.sensors.ir_angles_deg)


def light_mounts(geom: Geometry | None = None) -> tuple[Mount, ...]:
    """[light_left, light_right] on the body rim on either side, their axes splayed either side of ahead."""
    g = geom or load_geometry()
    return tuple(_rim(g, a, axis) for a, axis in zip(g.sensors.light_angles_deg, g.sensors.light_axes_deg, strict=True))


IR_MOUNTS: tuple[Mount, ...] = ir_mounts()
LIGHT_MOUNTS: tuple[Mount, ...] = light_mounts()

__all__ = ["IR_MOUNTS", "IR_NAMES", "LIGHT_MOUNTS", "LIGHT_NAMES", "Mount", "Pose2D", "ir_mounts", "light_mounts"]
