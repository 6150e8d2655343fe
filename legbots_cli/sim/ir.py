"""IR range finders and occluded light sensors for any robot: batched ray casts from mounts given as arguments.

IR scale (the sea-star paper: "integer value from 0 to 1024; zero means the object is far, 1024 that the robot
has collided"). The paper names no sensor; we model a Sharp GP2-like triangulating ranger, whose output falls
roughly as 1 / (d + d0): counts(d) = 1024 (1/(d + d0) - 1/(D + d0)) / (1/d0 - 1/(D + d0)), clipped to [0, 1024],
so 1024 at contact, 0 at and beyond the maximum range D. With d0 = 0.10 m and D = 0.80 m: 1000 counts at 2 mm,
300 counts (the paper's d_k) at 0.17 m, 100 counts at 0.41 m. Each sensor casts a few rays over a narrow cone and
reads the nearest hit; Gaussian noise (counts) from the unit's generator, rounded to integers.
Light: the NXT model of sim/sensors.py (`light_level`: ambient + I1 cos(theta)^k / d^2), occluded when the ray to
the source hits anything but the source's own body; 0..1024.
Rays ignore bodies whose links are in ROBOT_RAY_GROUP (a robot puts its own links there so it does not see itself).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from legbots_cli.sim.geometry import Mount, Pose2D, mount_in_world
from legbots_cli.sim.sensors import LightModel, light_level
from legbots_cli.sim.world import World

IR_FULL_SCALE: float = 1024.0  # counts at contact (paper's scale)
LIGHT_FULL_SCALE: float = 1024.0  # counts (paper's scale)
ROBOT_RAY_GROUP: int = 1 << 6  # collision-filter group bit of a robot's own links; rays skip it
RAY_MASK: int = 0xFFFF & ~ROBOT_RAY_GROUP  # what sensor rays may hit


@dataclass(frozen=True)
class IRModel:
    """Scale, cone and noise of an IR range finder (see the module docstring for the scale mapping)."""

    max_range_m: float = 0.80  # D: reads 0 at and beyond this distance, m (GP2Y0A21-class: 10-80 cm)
    offset_m: float = 0.10  # d0 of the 1 / (d + d0) law, m
    cone_rad: float = math.radians(8.0)  # full beam width, rad
    n_rays: int = 3  # rays spread evenly over the cone
    noise_counts: float = 8.0  # Gaussian noise standard deviation, counts


def ir_counts(distance_m: np.ndarray | float, model: IRModel | None = None) -> np.ndarray:
    """Noise-free IR reading (counts, 0..1024, float) for a distance to the obstacle (m)."""
    m = model or IRModel()
    d = np.maximum(np.asarray(distance_m, dtype=float), 0.0)
    far = 1.0 / (m.max_range_m + m.offset_m)
    x = (1.0 / (d + m.offset_m) - far) / (1.0 / m.offset_m - far)
    return np.clip(x, 0.0, 1.0) * IR_FULL_SCALE


def ir_distance_m(counts: np.ndarray | float, model: IRModel | None = None) -> np.ndarray:
    """Inverse of ir_counts for 0 < counts <= 1024 (distance in m; inf for 0 counts)."""
    m = model or IRModel()
    c = np.clip(np.asarray(counts, dtype=float), 0.0, IR_FULL_SCALE) / IR_FULL_SCALE
    far = 1.0 / (m.max_range_m + m.offset_m)
    with np.errstate(divide="ignore"):
        return np.where(c > 0.0, 1.0 / (c * (1.0 / m.offset_m - far) + far) - m.offset_m, np.inf)


@lru_cache(maxsize=16)
def _offsets(model: IRModel) -> tuple[float, ...]:
    """Each ray's heading relative to the sensor's axis, rad (computed once per model)."""
    if model.n_rays == 1:
        return (0.0,)
    return tuple(np.linspace(-model.cone_rad / 2, model.cone_rad / 2, model.n_rays).tolist())


def ir_distances(world: World, pose: Pose2D, mounts: Sequence[Mount], model: IRModel) -> np.ndarray:
    """Nearest hit (m, inf when nothing within range) of each IR sensor's cone, one batched ray cast."""
    starts, ends = [], []
    reach, offsets = model.max_range_m, _offsets(model)
    for mount in mounts:
        origin, yaw = mount_in_world(pose, mount)
        start = origin.tolist()
        x, y, z = start
        for off in offsets:
            a = yaw + off
            starts.append(start)
            ends.append([x + reach * math.cos(a), y + reach * math.sin(a), z])
    hits = world.ray_batch(starts, ends, collision_mask=RAY_MASK)
    n = model.n_rays
    out = np.full(len(mounts), np.inf)
    for i in range(len(mounts)):
        fr = [h[2] for h in hits[i * n : (i + 1) * n] if h[0] >= 0]
        if fr:
            out[i] = min(fr) * model.max_range_m
    return out


def read_ir(
    world: World, pose: Pose2D, mounts: Sequence[Mount], model: IRModel | None, rng: np.random.Generator
) -> np.ndarray:
    """IR readings (counts, 0..1024, integers as floats), one per mount; always len(mounts) noise draws."""
    m = model or IRModel()
    clean = ir_counts(ir_distances(world, pose, mounts, m), m)
    noise = rng.normal(0.0, 1.0, len(mounts)) * m.noise_counts
    return np.clip(np.round(clean + noise), 0.0, IR_FULL_SCALE)


def read_light(
    world: World,
    pose: Pose2D,
    mounts: Sequence[Mount],
    source_xyz: Sequence[float],
    light_at_1m: float,
    ambient: float,
    rng: np.random.Generator,
    model: LightModel | None = None,
    source_body: int | None = None,
    baffle_sides: Sequence[int] | None = None,
) -> np.ndarray:
    """Light readings (counts, 0..1024), one per mount: ambient plus the source unless a body blocks the ray to it
    (the source's own body, `source_body`, does not block); always len(mounts) noise draws.  baffle_sides: per
    mount, the side a baffle shades it from (sim.sensors.baffle_gain; None: no baffles)."""
    lm = model or LightModel()
    src = np.asarray(source_xyz, dtype=float)
    origins = [mount_in_world(pose, mount) for mount in mounts]
    hits = world.ray_batch([o.tolist() for o, _ in origins], [src.tolist()] * len(origins), collision_mask=RAY_MASK)
    noise = rng.normal(0.0, 1.0, len(mounts)) * lm.noise
    out = np.empty(len(mounts))
    for i, ((origin, yaw), hit) in enumerate(zip(origins, hits, strict=True)):
        visible = hit[0] < 0 or (source_body is not None and hit[0] == source_body)
        side = 0 if baffle_sides is None else int(baffle_sides[i])
        level = light_level(origin, yaw, src, light_at_1m, ambient, lm.cos_power, visible, side, lm.baffle_cutoff_rad)
        level += noise[i]
        out[i] = min(LIGHT_FULL_SCALE, max(0.0, round(level)))
    return out
