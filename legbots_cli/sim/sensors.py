"""Ultrasonic and light sensors (NXT models) at mounts the robot gives: one batched ray cast per step reads all four.

Ultrasonic (NXT 9846): a horizontal fan of rays over the sensor's ~30 deg cone; the nearest echo in cm,
rounded to 1 cm, 0-255, 255 = no echo; additive Gaussian noise (cm) on echoes.  Minimum range: the sensor's
transducer is still ringing from its own ping when an echo from a surface closer than about 5-7 cm comes back,
so such a surface is not measured and the sensor reports no echo (255) - e.g. when the robot is pressed against a
box (a ray starting inside the box finds no echo either).  The robot's controller reads that as "inside the
minimum range" when the echo was near just before (legbots_cli.behaviors.readings.RangeLatch).
Light (NXT 9844, floodlight off): ambient + I1 * g(theta) / d^2 in raw counts (0-1024 scale, like NXT's raw
reading), where I1 is the candle's on-axis count at 1 m, d the distance to the flame, g = max(0, cos theta)^k a
directional gain about the sensor axis, and the candle term is dropped when a ray to the flame is blocked.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from legbots_cli.signals.readings import Readings
from legbots_cli.sim.arena import BuiltArena
from legbots_cli.sim.geometry import Mount, Pose2D, mount_in_world
from legbots_cli.sim.world import World

US_MAX_CM: float = 255.0  # NXT ultrasonic full scale; also the "no echo" value, cm
LIGHT_MAX: float = 1023.0  # NXT raw light reading full scale (10-bit ADC)
US_RAY_SETBACK_M: float = 0.05  # rays start this far behind the transducer (above the brick, where no solid can
#   be), so a surface touching or overlapping the sensor face is found, and read as inside the minimum range, m
MIN_LIGHT_DISTANCE_M: float = 0.03  # the inverse-square law is capped closer than this (sensor aperture), m


@dataclass(frozen=True)
class UltrasonicModel:
    """Cone, ray count and noise of the ultrasonic sensor model."""

    cone_rad: float = math.radians(30.0)  # full cone width, rad
    n_rays: int = 7  # rays spread evenly over the cone
    noise_cm: float = 1.0  # Gaussian noise standard deviation on an echo, cm
    min_range_cm: float = 6.0  # nearer echoes are lost in the transducer's ring-down (NXT 9846: ~5-7 cm), cm


@dataclass(frozen=True)
class LightModel:
    """Directional gain and noise of the light sensor model."""

    cos_power: float = 1.0  # exponent k of the cosine gain
    noise: float = 2.0  # Gaussian noise standard deviation, raw counts
    baffle_cutoff_rad: float = 0.0  # > 0: a baffle beside each cell shades it from one side (see baffle_gain), rad


def baffle_gain(theta: float, side: int, cutoff_rad: float) -> float:
    """Share of a cell's aperture a baffle leaves lit for a source theta off its axis (> 0: left of the axis).

    side +1: the baffle stands on the cell's right (the cell is open to the left), -1 the mirror, 0 no baffle.
    On the open side and on the axis 1; on the shaded side 1 - tan|theta| / tan(cutoff) down to 0 at the cutoff
    (a straight baffle's shadow over a flat aperture grows as tan theta)."""
    if side == 0 or cutoff_rad <= 0.0 or theta * side >= 0.0:
        return 1.0
    return max(0.0, 1.0 - math.tan(min(abs(theta), math.pi / 2 - 1e-9)) / math.tan(cutoff_rad))


def _ray_offsets(m: UltrasonicModel) -> np.ndarray:
    if m.n_rays == 1:
        return np.zeros(1)
    return np.linspace(-m.cone_rad / 2, m.cone_rad / 2, m.n_rays)


@dataclass(frozen=True)
class SensorMounts:
    """Where a robot carries the suite's sensors (each robot exports its own, e.g. robots.nxt.NXT_MOUNTS)."""

    us_left: Mount
    us_right: Mount
    light_left: Mount
    light_right: Mount


def light_level(
    sensor_xyz: np.ndarray,
    axis_yaw: float,
    flame_xyz: np.ndarray,
    light_at_1m: float,
    ambient: float,
    cos_power: float,
    visible: bool,
    baffle_side: int = 0,
    baffle_cutoff_rad: float = 0.0,
) -> float:
    """Noise-free light reading: ambient + I1 * max(0, cos theta)^k * b(theta) / d^2, clipped to full scale
    (b: baffle_gain, 1 without a baffle)."""
    d_vec = flame_xyz - sensor_xyz
    d = float(np.linalg.norm(d_vec))
    level = ambient
    if visible and d > 0.0:
        axis = np.array([math.cos(axis_yaw), math.sin(axis_yaw), 0.0])
        cos_t = float(np.dot(axis, d_vec) / d)
        if cos_t > 0.0:
            theta = math.atan2(axis[0] * d_vec[1] - axis[1] * d_vec[0], float(np.dot(axis, d_vec)))
            gain = cos_t**cos_power * baffle_gain(theta, baffle_side, baffle_cutoff_rad)
            level += light_at_1m * gain / max(d, MIN_LIGHT_DISTANCE_M) ** 2
    return min(level, LIGHT_MAX)


class SensorSuite:
    """The robot's two ultrasonic and two light sensors, read with a single rayTestBatch per call."""

    def __init__(
        self,
        world: World,
        robot_body: int,
        arena: BuiltArena,
        us: UltrasonicModel | None = None,
        light: LightModel | None = None,
        *,
        mounts: SensorMounts,
    ) -> None:
        self.world = world
        self.mounts = mounts
        self.robot_body = robot_body
        self.arena = arena
        self.us = us or UltrasonicModel()
        self.light = light or LightModel()
        self.flame = np.array(arena.flame_xyz)
        self._offsets = _ray_offsets(self.us)
        self._range_m = US_MAX_CM / 100.0

    def read(self, pose: Pose2D, rng: np.random.Generator) -> Readings:
        """All four readings at `pose`; noise is drawn from `rng` (always 2 + 2 draws, hit or miss)."""
        starts: list[list[float]] = []
        ends: list[list[float]] = []
        us_mounts = (self.mounts.us_left, self.mounts.us_right)
        light_mounts = (self.mounts.light_left, self.mounts.light_right)
        for mount in us_mounts:
            origin, yaw = mount_in_world(pose, mount)
            for off in self._offsets:
                a = yaw + off
                c, s = math.cos(a), math.sin(a)
                starts.append([origin[0] - US_RAY_SETBACK_M * c, origin[1] - US_RAY_SETBACK_M * s, origin[2]])
                ends.append([origin[0] + self._range_m * c, origin[1] + self._range_m * s, origin[2]])
        light_origins = []
        for mount in light_mounts:
            origin, yaw = mount_in_world(pose, mount)
            light_origins.append((origin, yaw))
            starts.append(origin.tolist())
            ends.append(self.flame.tolist())
        hits = self.world.ray_batch(starts, ends)

        n = len(self._offsets)
        us_noise = rng.normal(0.0, 1.0, 2) * self.us.noise_cm
        light_noise = rng.normal(0.0, 1.0, 2) * self.light.noise
        us_cm = []
        for i in range(2):
            fractions = [h[2] for h in hits[i * n : (i + 1) * n] if h[0] >= 0]
            if not fractions:
                us_cm.append(US_MAX_CM)
                continue
            true_cm = min(fractions) * (US_MAX_CM + 100.0 * US_RAY_SETBACK_M) - 100.0 * US_RAY_SETBACK_M
            if true_cm < self.us.min_range_cm:  # inside the minimum range (or touching the face): no echo
                us_cm.append(US_MAX_CM)
                continue
            cm = true_cm + us_noise[i]
            us_cm.append(float(min(US_MAX_CM, max(0.0, round(cm)))))
        lights = []
        for i, (origin, yaw) in enumerate(light_origins):
            hit = hits[2 * n + i]
            visible = hit[0] < 0 or hit[0] == self.arena.candle
            level = (
                light_level(
                    origin,
                    yaw,
                    self.flame,
                    self.arena.light_at_1m,
                    self.arena.ambient_light,
                    self.light.cos_power,
                    visible,
                )
                + light_noise[i]
            )
            lights.append(float(min(LIGHT_MAX, max(0.0, round(level)))))
        return Readings(us_left_cm=us_cm[0], us_right_cm=us_cm[1], light_left=lights[0], light_right=lights[1])
