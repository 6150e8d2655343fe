"""The legs of a legged robot drawn over a rendered frame: its links' simulated positions projected into the
camera image as thick coloured lines, one colour per leg (PyBullet draws the hexapod's and the sea-star's thin
leg plates a few pixels wide from above). Drawing reads the world only; it does not change the simulation."""

from __future__ import annotations

import re
from typing import Any

import numpy as np
from PIL import Image, ImageDraw

from legbots_cli.sim.camera import Camera

MIN_LEG_JOINTS: int = 12  # a body with at least this many joints is a legged robot (the NXT has 3)
LEG_COLOURS: tuple[tuple[int, int, int], ...] = (
    (214, 39, 40),
    (255, 127, 14),
    (44, 160, 44),
    (31, 119, 180),
    (148, 103, 189),
    (140, 86, 75),
)
_LEG_KEY = re.compile(r"_([A-Za-z0-9]+)$")  # coxa_1 -> 1, hip_FC -> FC


def legs_of(world: Any, body: int) -> dict[str, list[int]]:
    """Leg key -> its links in joint order (hip/coxa first, foot last), from the joint names' suffixes."""
    out: dict[str, list[int]] = {}
    for name, j in sorted(world.joint_indices(body).items(), key=lambda kv: kv[1]):
        m = _LEG_KEY.search(name)
        if m:
            out.setdefault(m.group(1), []).append(j)
    return {k: v for k, v in out.items() if len(v) >= 2}


def legged_bodies(world: Any) -> list[int]:
    """The bodies of the world with legs (MIN_LEG_JOINTS joints or more)."""
    return [b for b in world.body_ids() if world.num_joints(b) >= MIN_LEG_JOINTS]


def draw_legs(frame: np.ndarray, world: Any, camera: Camera) -> np.ndarray:
    """The frame with every legged robot's legs drawn from body to foot (a line per segment, a dot per foot)."""
    bodies = legged_bodies(world)
    if not bodies:
        return frame
    img = Image.fromarray(frame)
    draw = ImageDraw.Draw(img)
    px_per_m = camera.height / max(1e-9, _view_height_m(camera))
    width = max(3, round(0.012 * px_per_m))  # a leg drawn 12 mm wide
    for body in bodies:
        base = np.asarray(world.base_pose(body)[0], float)
        for i, (_, links) in enumerate(sorted(legs_of(world, body).items())):
            pts = np.array([base] + [st[4] for st in world.link_states(body, links)], float)
            uv = camera.project(pts)
            colour = LEG_COLOURS[i % len(LEG_COLOURS)]
            seg = [tuple(p) for p in uv[1:] if np.isfinite(p).all()]  # from the hip: the trunk hides the rest
            if len(seg) >= 2:
                draw.line(seg, fill=colour, width=width, joint="curve")
                x, y = seg[-1]
                r = width * 0.9
                draw.ellipse([x - r, y - r, x + r, y + r], fill=colour, outline=(20, 20, 20))
    return np.asarray(img)


def _view_height_m(camera: Camera) -> float:
    """Metres of floor the image's height spans at the target (pinhole, FOV of sim/camera)."""
    import math

    from legbots_cli.sim.camera import FOV_DEG

    d = float(np.linalg.norm(np.asarray(camera.eye, float) - np.asarray(camera.target, float)))
    return 2.0 * d * math.tan(math.radians(FOV_DEG) / 2.0)
