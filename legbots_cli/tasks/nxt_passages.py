"""Free-space analysis of an NXT arena (Wicaksono et al. 2011, sec. 3.2: "some obstacles and one candle"): the
passage width each coordinator's robot needs, derived from its avoid field, and a grid check of an arena's passages.

Needed width (issue 30): the robot's width plus, on each side, the range at which its avoid behaviour stops it
going on.  Motor schema: the range where the avoid vector is as long as the weakest forward pull, the wander
vector (`behaviors.avoid.balance_range_cm`: 20.5 cm at the defaults, so 0.55 m in all); subsumption: its avoid
moves forward while turning away and only backs off inside very_near_cm (10 cm, 0.34 m in all).

The grid check (`passages`): the arena's solids (walls, boxes, cylinders) are rasterised at `cell_m`; connected
solids are one component (an obstacle against a wall closes that gap).  Every gap between two components must be
at least the needed width (else it is a passage the robot cannot use but may enter); and from every home the robot
centre must reach the candle's arrival zone (within the stop distance of the flame) through cells whose clearance
(Euclidean distance transform, the candle a solid too) is at least half the needed width, starting from any such
cell within START_SLACK_M of the home.  Resolution: gaps are measured to one cell.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy import ndimage

from legbots_cli.behaviors.avoid import AvoidSettings, balance_range_cm
from legbots_cli.config.arena import Arena
from legbots_cli.robots.nxt import TRACK_M
from legbots_cli.tasks.params.nxt import NxtSceneParams

TYRE_WIDTH_M: float = 0.022  # LEGO 56 mm tyre width (robots/nxt/nxt.urdf), m
ROBOT_WIDTH_M: float = TRACK_M + TYRE_WIDTH_M  # outer tyre edge to outer tyre edge, m (the brick is narrower)
CELL_M: float = 0.01  # grid resolution of the free-space analysis, m
START_SLACK_M: float = 0.10  # a home joins the free space through any clearance-checked cell this near it: the
#   ultrasonic sensors look forward, so a wall behind or beside the start does not hold the robot there, m


def needed_width_m(p: NxtSceneParams, coordinator: str) -> float:
    """The narrowest passage `coordinator`'s robot with parameters `p` can drive through, m (module docstring)."""
    if coordinator == "motor_schema":
        av = AvoidSettings(p.us_near_cm, p.us_very_near_cm)
        side_cm = balance_range_cm(av, p.gain_avoid, p.gain_wander)
    elif coordinator == "subsumption":
        side_cm = p.us_very_near_cm
    else:
        raise ValueError(f"unknown coordinator {coordinator!r}")
    return ROBOT_WIDTH_M + 2.0 * side_cm / 100.0


def stop_distance_m(arena: Arena, light_stop: float) -> float:
    """Distance from the flame at which an on-axis light sensor reads `light_stop` (ambient + I1 / d^2), m."""
    excess = max(light_stop - arena.ambient_light, 1e-9)
    return math.sqrt(arena.candle.light_at_1m / excess)


@dataclass(frozen=True)
class Grid:
    """An arena rasterised: solid cells labelled by component (0 = free), and the cell centres' coordinates."""

    labels: np.ndarray  # int, shape (nx, ny): 0 free, k >= 1 the k-th connected solid component
    xs: np.ndarray  # cell-centre x, m
    ys: np.ndarray  # cell-centre y, m
    cell_m: float

    def index(self, x_m: float, y_m: float) -> tuple[int, int]:
        """The cell containing (x, y)."""
        i = min(max(int(x_m / self.cell_m) + 1, 0), len(self.xs) - 1)
        j = min(max(int(y_m / self.cell_m) + 1, 0), len(self.ys) - 1)
        return i, j


def rasterise(arena: Arena, cell_m: float = CELL_M, candle: bool = False) -> Grid:
    """The arena floor plus a one-cell wall ring, solids marked and labelled (the candle only when `candle`)."""
    nx, ny = int(math.ceil(arena.size_x_m / cell_m)) + 2, int(math.ceil(arena.size_y_m / cell_m)) + 2
    xs = (np.arange(nx) - 0.5) * cell_m
    ys = (np.arange(ny) - 0.5) * cell_m
    gx, gy = np.meshgrid(xs, ys, indexing="ij")
    solid = (gx < 0) | (gy < 0) | (gx > arena.size_x_m) | (gy > arena.size_y_m)
    for b in arena.boxes:
        c, s = math.cos(b.yaw_rad), math.sin(b.yaw_rad)
        u = (gx - b.x_m) * c + (gy - b.y_m) * s
        v = -(gx - b.x_m) * s + (gy - b.y_m) * c
        solid |= (np.abs(u) <= b.size_x_m / 2) & (np.abs(v) <= b.size_y_m / 2)
    for cyl in arena.cylinders:
        solid |= np.hypot(gx - cyl.x_m, gy - cyl.y_m) <= cyl.radius_m
    if candle:
        k = arena.candle
        solid |= np.hypot(gx - k.x_m, gy - k.y_m) <= k.radius_m
    labels, _ = ndimage.label(solid, structure=np.ones((3, 3), dtype=int))
    return Grid(labels, xs, ys, cell_m)


def clearance_m(grid: Grid) -> np.ndarray:
    """Distance from each cell centre to the nearest solid cell, m (Euclidean distance transform; solids 0)."""
    return np.asarray(ndimage.distance_transform_edt(grid.labels == 0)) * grid.cell_m


def gaps_m(grid: Grid) -> dict[tuple[int, int], float]:
    """Gap between every pair of solid components (nearest cell centres, minus one cell), m."""
    n = int(grid.labels.max())
    out: dict[tuple[int, int], float] = {}
    for a in range(1, n + 1):
        dist = np.asarray(ndimage.distance_transform_edt(grid.labels != a)) * grid.cell_m
        for b in range(a + 1, n + 1):
            out[(a, b)] = max(float(dist[grid.labels == b].min()) - grid.cell_m, 0.0)
    return out


def component_names(arena: Arena, grid: Grid) -> dict[int, str]:
    """Component label -> the solids in it ('walls' for the wall ring), for messages."""
    names: dict[int, list[str]] = {int(grid.labels[0, 0]): ["walls"]}
    placed = [(b.name, b.x_m, b.y_m) for b in arena.boxes] + [(c.name, c.x_m, c.y_m) for c in arena.cylinders]
    for name, x, y in placed:
        names.setdefault(int(grid.labels[grid.index(x, y)]), []).append(name)
    return {k: "+".join(v) for k, v in names.items()}


@dataclass(frozen=True)
class PassageReport:
    """The outcome of the passage check of one arena for one needed width."""

    width_m: float  # the needed passage width checked against
    narrow: tuple[tuple[str, str, float], ...]  # gaps narrower than width_m: (solid, solid, gap m)
    unreachable: tuple[str, ...]  # homes with no route of clearance >= width_m / 2 to the candle
    candle_visible: dict[str, bool]  # home -> flame in a straight line of sight (every obstacle is taller)

    @property
    def ok(self) -> bool:
        """No narrow gap and the candle reachable from every home."""
        return not self.narrow and not self.unreachable


def line_of_sight(grid: Grid, x0: float, y0: float, x1: float, y1: float) -> bool:
    """True when the segment between the two points crosses no solid cell (sampled every half cell)."""
    n = max(2, int(math.hypot(x1 - x0, y1 - y0) / (grid.cell_m / 2)))
    for t in np.linspace(0.0, 1.0, n):
        if grid.labels[grid.index(x0 + t * (x1 - x0), y0 + t * (y1 - y0))]:
            return False
    return True


def passages(arena: Arena, width_m: float, arrive_m: float, cell_m: float = CELL_M) -> PassageReport:
    """Check every gap of `arena` against `width_m` and every home's route to within `arrive_m` of the candle."""
    grid = rasterise(arena, cell_m)
    names = component_names(arena, grid)
    narrow = tuple(
        (names.get(a, str(a)), names.get(b, str(b)), round(g, 3)) for (a, b), g in gaps_m(grid).items() if g < width_m
    )
    with_candle = rasterise(arena, cell_m, candle=True)
    free = clearance_m(with_candle) >= width_m / 2
    reach, _ = ndimage.label(free)
    gx, gy = np.meshgrid(grid.xs, grid.ys, indexing="ij")
    k = arena.candle
    goal = free & (np.hypot(gx - k.x_m, gy - k.y_m) <= arrive_m)
    goal_labels = set(np.unique(reach[goal]).tolist()) - {0}
    unreachable = tuple(
        n for n, h in arena.homes.items() if not _start_labels(reach, gx, gy, h.x_m, h.y_m) & goal_labels
    )
    visible = {n: line_of_sight(grid, h.x_m, h.y_m, k.x_m, k.y_m) for n, h in arena.homes.items()}
    return PassageReport(width_m, narrow, unreachable, visible)


def _start_labels(reach: np.ndarray, gx: np.ndarray, gy: np.ndarray, x_m: float, y_m: float) -> set[int]:
    """Free-space components (labels of `reach`) within START_SLACK_M of a home."""
    near = np.hypot(gx - x_m, gy - y_m) <= START_SLACK_M
    return set(np.unique(reach[near]).tolist()) - {0}
