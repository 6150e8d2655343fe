"""Builds an Arena (config/arena.py) in a World: floor, four walls, box and cylinder obstacles, the candle."""

from __future__ import annotations

from dataclasses import dataclass

from legbots_cli.config.arena import Arena
from legbots_cli.sim.world import World

FLOOR_FRICTION: float = 0.8  # painted hardboard / lino floor
WALL_RGBA = (0.8, 0.8, 0.75, 1.0)
OBSTACLE_RGBA = (0.4, 0.45, 0.7, 1.0)
CANDLE_RGBA = (0.95, 0.95, 0.85, 1.0)


@dataclass(frozen=True)
class BuiltArena:
    """Body ids of a built arena and the candle's light source."""

    floor: int
    walls: tuple[int, ...]
    obstacles: dict[str, int]  # obstacle name -> body id
    candle: int
    flame_xyz: tuple[float, float, float]  # point light source, m
    light_at_1m: float  # candle counts on axis at 1 m, raw 0-1024
    ambient_light: float  # counts with no candle

    @property
    def solid(self) -> tuple[int, ...]:
        """Walls and obstacles: what a collision or clearance counts (not the floor, not the candle)."""
        return self.walls + tuple(self.obstacles.values())


def _static_box(
    world: World,
    half: tuple[float, float, float],
    pos: tuple[float, float, float],
    yaw: float,
    rgba: tuple[float, float, float, float],
) -> int:
    return world.static_box(half, pos, yaw, rgba)


def _static_cylinder(
    world: World, radius: float, height: float, pos: tuple[float, float, float], rgba: tuple[float, float, float, float]
) -> int:
    return world.static_cylinder(radius, height, pos, rgba)


def build_arena(world: World, arena: Arena) -> BuiltArena:
    """Create every static body of `arena` in `world` (in file order, so body ids are deterministic)."""
    floor = world.static_plane()
    world.set_friction(floor, -1, FLOOR_FRICTION)

    sx, sy, h, t = arena.size_x_m, arena.size_y_m, arena.wall_height_m, arena.wall_thickness_m
    walls = (
        _static_box(world, (sx / 2 + t, t / 2, h / 2), (sx / 2, -t / 2, h / 2), 0.0, WALL_RGBA),  # south
        _static_box(world, (sx / 2 + t, t / 2, h / 2), (sx / 2, sy + t / 2, h / 2), 0.0, WALL_RGBA),  # north
        _static_box(world, (t / 2, sy / 2, h / 2), (-t / 2, sy / 2, h / 2), 0.0, WALL_RGBA),  # west
        _static_box(world, (t / 2, sy / 2, h / 2), (sx + t / 2, sy / 2, h / 2), 0.0, WALL_RGBA),  # east
    )
    obstacles: dict[str, int] = {}
    for b in arena.boxes:
        obstacles[b.name] = _static_box(
            world,
            (b.size_x_m / 2, b.size_y_m / 2, b.height_m / 2),
            (b.x_m, b.y_m, b.height_m / 2),
            b.yaw_rad,
            OBSTACLE_RGBA,
        )
    for c in arena.cylinders:
        obstacles[c.name] = _static_cylinder(
            world, c.radius_m, c.height_m, (c.x_m, c.y_m, c.height_m / 2), OBSTACLE_RGBA
        )
    k = arena.candle
    candle = _static_cylinder(world, k.radius_m, k.height_m, (k.x_m, k.y_m, k.height_m / 2), CANDLE_RGBA)
    flame = (k.x_m, k.y_m, k.height_m + k.flame_above_m)
    return BuiltArena(
        floor=floor,
        walls=walls,
        obstacles=obstacles,
        candle=candle,
        flame_xyz=flame,
        light_at_1m=k.light_at_1m,
        ambient_light=arena.ambient_light,
    )
