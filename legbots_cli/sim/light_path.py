"""The moving light of the sea-star search task (seed 000: "a moving light source, displaced manually"): a scripted
path (config.arena.LightPath) and the placement of the candle's light in a built world between control steps."""

from __future__ import annotations

import dataclasses
import math
from itertools import pairwise

from legbots_cli.config.arena import Arena
from legbots_cli.sim.arena import BuiltArena
from legbots_cli.sim.world import World


def light_position(arena: Arena, t_s: float) -> tuple[float, float]:
    """Floor position (x, y) of the light at time t_s: the candle until start_s, then along the path at speed_m_s."""
    c = arena.candle
    path = arena.light_path
    if path is None or t_s <= path.start_s:
        return c.x_m, c.y_m
    pts = [(c.x_m, c.y_m)] + [(w.x_m, w.y_m) for w in path.waypoints]
    if path.loop:
        pts.append((c.x_m, c.y_m))
    seg = [math.dist(a, b) for a, b in pairwise(pts)]
    total = sum(seg)
    s = path.speed_m_s * (t_s - path.start_s)
    if total <= 0.0:
        return pts[0]
    if path.loop:
        s = math.fmod(s, total)
    elif s >= total:
        return pts[-1]
    for (a, b), d in zip(pairwise(pts), seg, strict=True):
        if s <= d and d > 0.0:
            f = s / d
            return a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1])
        s -= d
    return pts[-1]


def make_light_carried(world: World, built: BuiltArena) -> None:
    """The carried light collides with nothing (a hand-held lamp is lifted over the robot, never pushes it)."""
    world.set_collision_group(built.candle, -1, 0, 0)


def place_light(world: World, built: BuiltArena, arena: Arena, x_m: float, y_m: float) -> BuiltArena:
    """Move the candle body and its flame to (x, y); returns the BuiltArena with the new flame position."""
    k = arena.candle
    world.reset_base(built.candle, (x_m, y_m, k.height_m / 2), (0.0, 0.0, 0.0, 1.0))
    return dataclasses.replace(built, flame_xyz=(x_m, y_m, k.height_m + k.flame_above_m))
