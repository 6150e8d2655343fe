"""A seeded family of complete arenas (Wicaksono et al. 2011, sec. 3.2, Fig. 9, an image missing from the text):
layouts drawn from what the text says and nothing else, so that no layout is fitted to Table 1's times.

The text: "Robot's arena contains some obstacles and one candle as the target. It has three different home
positions."  Everything else is our choice, stated here and in the files' headers:
- the floor 2.4 m x 1.8 m, walls 0.3 m high (an NXT-scale arena, the earlier reconstruction's size);
- "some obstacles": 3 to 5 (uniform), each a box (sides uniform 0.10-0.45 m, axis-aligned) or a cylinder (radius
  uniform 0.06-0.12 m), with equal odds, 0.25 m high (above the ultrasonic sensors and the flame, so they are
  seen and they hide the candle); with equal odds it stands against a wall (the wall uniform among the four, its
  place along it uniform) or free-standing (centre uniform over the floor at least the needed width from every
  wall);
- one candle, centre uniform over the floor at least 0.2 m from every solid;
- three homes, uniform over the floor, each at least ROBOT_WIDTH_M / 2 + 0.10 m from every solid, at least 1.0 m
  from the candle and 0.5 m from each other, facing the floor's centre (the text gives no headings);
- accepted only if `nxt_passages.passages` passes for both coordinators' needed widths at the default parameters
  (no gap narrower than the motor-schema robot's ~0.55 m, the candle reachable from every home).  Whether the
  flame is in sight from a home is not a condition: it is recorded in the file.
Layout 0 is `arenas/complete.yaml`; layouts 1..FAMILY_SIZE are `arenas/complete_family_<k>.yaml`.  Written by
`python -m legbots_cli.tasks.nxt_arena_family --write`; draws from SeedSequence([FAMILY_SEED, k]).
"""

from __future__ import annotations

import argparse
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from legbots_cli.config.arena import Arena
from legbots_cli.config.paths import data_dir
from legbots_cli.tasks.nxt_passages import ROBOT_WIDTH_M, needed_width_m, passages, stop_distance_m
from legbots_cli.tasks.params.nxt import ReachTargetParams

FAMILY_SEED: int = 30  # root seed of the family (issue 30), fixed before any layout was drawn
FAMILY_SIZE: int = 5  # layouts besides `complete`
SIZE_X_M, SIZE_Y_M = 2.4, 1.8  # floor, m
OBSTACLE_HEIGHT_M: float = 0.25
MAX_TRIES: int = 20000  # rejection-sampling budget per layout


@dataclass(frozen=True)
class Drawn:
    """One accepted layout: its arena, the number of rejected draws before it and the flame's visibility."""

    arena: Arena
    rejected: int
    visible: dict[str, bool]


def _obstacle(rng: np.random.Generator, k: int, width_m: float) -> dict[str, str | float]:
    """One obstacle (box or cylinder): against a wall (a wall drawn uniformly, a place along it) or free-standing
    at least width_m from every wall, with equal odds."""
    if rng.uniform() < 0.5:
        hx, hy = float(rng.uniform(0.10, 0.45)) / 2, float(rng.uniform(0.10, 0.45)) / 2
        shape: dict[str, str | float] = {"kind": "box", "name": f"box_{k}", "size_x_m": 2 * hx, "size_y_m": 2 * hy}
    else:
        r = float(rng.uniform(0.06, 0.12))
        hx = hy = r
        shape = {"kind": "cylinder", "name": f"cyl_{k}", "radius_m": r}
    if rng.uniform() < 0.5:
        wall = int(rng.integers(4))  # south, north, west, east
        along = float(rng.uniform())
        x = hx + along * (SIZE_X_M - 2 * hx) if wall < 2 else (hx if wall == 2 else SIZE_X_M - hx)
        y = hy + along * (SIZE_Y_M - 2 * hy) if wall >= 2 else (hy if wall == 0 else SIZE_Y_M - hy)
    else:
        x = float(rng.uniform(width_m + hx, SIZE_X_M - width_m - hx))
        y = float(rng.uniform(width_m + hy, SIZE_Y_M - width_m - hy))
    return {**shape, "x_m": x, "y_m": y}


def _arena_dict(name: str, obstacles: list[dict[str, str | float]], candle: tuple[float, float], homes: list) -> dict:
    """The arena file's data (rounded to the millimetre)."""

    def r3(v: str | float) -> float:
        return round(float(v), 3)

    boxes = [
        {"name": o["name"], "x_m": r3(o["x_m"]), "y_m": r3(o["y_m"]), "size_x_m": r3(o["size_x_m"]),
         "size_y_m": r3(o["size_y_m"]), "height_m": OBSTACLE_HEIGHT_M}
        for o in obstacles if o["kind"] == "box"
    ]  # fmt: skip
    cylinders = [
        {"name": o["name"], "x_m": r3(o["x_m"]), "y_m": r3(o["y_m"]), "radius_m": r3(o["radius_m"]),
         "height_m": OBSTACLE_HEIGHT_M}
        for o in obstacles if o["kind"] == "cylinder"
    ]  # fmt: skip
    return {
        "name": name,
        "description": "",
        "size_x_m": SIZE_X_M,
        "size_y_m": SIZE_Y_M,
        "wall_height_m": 0.3,
        "wall_thickness_m": 0.02,
        "ambient_light": 200.0,
        "boxes": boxes,
        "cylinders": cylinders,
        "candle": {
            "x_m": r3(candle[0]),
            "y_m": r3(candle[1]),
            "radius_m": 0.025,
            "height_m": 0.12,
            "flame_above_m": 0.02,
            "light_at_1m": 60.0,
        },  # fmt: skip
        "homes": {
            f"home{i + 1}": {"x_m": r3(x), "y_m": r3(y), "heading_rad": r3(h)} for i, (x, y, h) in enumerate(homes)
        },  # fmt: skip
    }


def _homes(rng: np.random.Generator, clear, candle: tuple[float, float]) -> list[tuple[float, float, float]] | None:
    """Three homes by the module's rules (None when a draw fails)."""
    out: list[tuple[float, float, float]] = []
    for _ in range(200):
        x, y = float(rng.uniform(0.0, SIZE_X_M)), float(rng.uniform(0.0, SIZE_Y_M))
        if clear(x, y) < ROBOT_WIDTH_M / 2 + 0.10 or math.hypot(x - candle[0], y - candle[1]) < 1.0:
            continue
        if any(math.hypot(x - a, y - b) < 0.5 for a, b, _ in out):
            continue
        out.append((x, y, math.atan2(SIZE_Y_M / 2 - y, SIZE_X_M / 2 - x)))
        if len(out) == 3:
            return out
    return None


def draw_layout(k: int) -> Drawn:
    """Layout `k` (0 = complete) of the family: rejection-sampled from SeedSequence([FAMILY_SEED, k])."""
    from legbots_cli.tasks.nxt_passages import clearance_m, rasterise

    p = ReachTargetParams()
    widths = [needed_width_m(p, c) for c in ("motor_schema", "subsumption")]
    rng = np.random.default_rng(np.random.SeedSequence([FAMILY_SEED, k]))
    name = "complete" if k == 0 else f"complete_family_{k}"
    for attempt in range(MAX_TRIES):
        n = int(rng.integers(3, 6))
        obstacles = [_obstacle(rng, i + 1, max(widths)) for i in range(n)]
        candle = (float(rng.uniform(0.0, SIZE_X_M)), float(rng.uniform(0.0, SIZE_Y_M)))
        bare = Arena.model_validate(_arena_dict(name, obstacles, candle, [(candle[0], candle[1], 0.0)]))
        grid = rasterise(bare)
        clear_map = clearance_m(grid)

        def clear(x: float, y: float, g=grid, c=clear_map) -> float:
            return float(c[g.index(x, y)])

        if clear(*candle) < 0.2 + bare.candle.radius_m:
            continue
        homes = _homes(rng, clear, candle)
        if homes is None:
            continue
        arena = Arena.model_validate(_arena_dict(name, obstacles, candle, homes))
        arrive = stop_distance_m(arena, p.light_stop)
        reports = [passages(arena, w, arrive) for w in widths]
        if all(r.ok for r in reports):
            return Drawn(arena, attempt, reports[0].candle_visible)
    raise RuntimeError(f"no valid layout {k} in {MAX_TRIES} draws")


def to_yaml(d: Drawn, k: int) -> str:
    """The arena file of a drawn layout, with a header saying where it comes from."""
    a = d.arena
    seen = ", ".join(f"{h} {'yes' if v else 'no'}" for h, v in d.visible.items())
    lines = [
        f"# Complete arena of Wicaksono et al. (2011), Fig. 9 (an image missing from the text), layout {k} of a",
        "# seeded family drawn from the text alone (\"some obstacles and one candle ... three different home",
        "# positions\"): legbots_cli/tasks/nxt_arena_family.py, which states every rule. NOT fitted to Table 1.",
        f"# Written by `python -m legbots_cli.tasks.nxt_arena_family --write` (SeedSequence([{FAMILY_SEED}, {k}]), "
        f"{d.rejected} draws rejected).",
        "# Every gap between solids is closed or >= the motor-schema robot's needed width (~0.55 m), the candle",
        f"# is reachable from every home (tests/tasks/test_nxt_passages.py). Flame in sight from: {seen}.",
        f"name: {a.name}",
        f'description: "Fig. 9 reconstruction drawn from the text (layout {k}): {SIZE_X_M} x {SIZE_Y_M} m, '
        f'{len(a.boxes) + len(a.cylinders)} obstacles, one candle, three homes"',
        f"size_x_m: {a.size_x_m}",
        f"size_y_m: {a.size_y_m}",
        f"wall_height_m: {a.wall_height_m}",
        f"wall_thickness_m: {a.wall_thickness_m}",
        f"ambient_light: {a.ambient_light}        # NXT light sensor raw reading with no candle, 0-1024 scale",
        "boxes:" + ("" if a.boxes else " []"),
    ]
    for b in a.boxes:
        lines.append(
            f"  - {{name: {b.name}, x_m: {b.x_m}, y_m: {b.y_m}, size_x_m: {b.size_x_m}, size_y_m: {b.size_y_m}, "
            f"height_m: {b.height_m}}}"
        )
    lines.append("cylinders:" + ("" if a.cylinders else " []"))
    for c in a.cylinders:
        lines.append(
            f"  - {{name: {c.name}, x_m: {c.x_m}, y_m: {c.y_m}, radius_m: {c.radius_m}, height_m: {c.height_m}}}"
        )
    k_ = a.candle
    lines += [
        "candle:",
        f"  x_m: {k_.x_m}",
        f"  y_m: {k_.y_m}",
        f"  radius_m: {k_.radius_m}           # a household candle, m",
        f"  height_m: {k_.height_m}",
        f"  flame_above_m: {k_.flame_above_m}",
        f"  light_at_1m: {k_.light_at_1m}         # candle counts on axis at 1 m (fades as 1/d^2)",
        "homes:                    # headings face the floor's centre (the text gives none)",
    ]
    for n, h in a.homes.items():
        lines.append(f"  {n}: {{x_m: {h.x_m}, y_m: {h.y_m}, heading_rad: {h.heading_rad}}}")
    return "\n".join(lines) + "\n"


def family_files() -> dict[str, str]:
    """File name -> text of `complete` and every family layout."""
    out = {}
    for k in range(FAMILY_SIZE + 1):
        d = draw_layout(k)
        out[f"{d.arena.name}.yaml"] = to_yaml(d, k)
    return out


def main() -> None:
    """Print or (--write) write the layouts into arenas/."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--write", action="store_true", help="write arenas/complete*.yaml")
    args = ap.parse_args()
    for fname, text in family_files().items():
        if args.write:
            Path(data_dir("arenas") / fname).write_text(text, encoding="utf-8")
        print(f"# --- {fname}\n{text}")


if __name__ == "__main__":
    main()
