"""Marks drawn over a camera frame (PIL): the robot's path so far as a trail, and the target with its name."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from PIL import Image, ImageDraw

from legbots_cli.render.overlay import _font
from legbots_cli.sim.camera import Camera

TRAIL_RGB: tuple[int, int, int] = (230, 30, 200)  # the path trail, magenta (no leg, wall or floor colour)
TRAIL_PX: int = 2  # trail line width, px
TRAIL_Z_M: float = 0.005  # the trail lies just above the floor, m
TARGET_RGB: tuple[int, int, int] = (255, 235, 60)  # the target's ring and name, yellow
TARGET_RING_PX: int = 9  # ring radius around the target, px


@dataclass(frozen=True)
class Target:
    """What the robot looks for, to be labelled on the frames: its floor position and height, m, and its name."""

    x_m: float
    y_m: float
    height_m: float
    name: str  # "candle", "light", ...


def _pixels(cam: Camera, xyz: np.ndarray) -> list[tuple[float, float]]:
    """The projected points that fall in front of the camera (NaN dropped)."""
    uv = cam.project(xyz)
    return [(float(u), float(v)) for u, v in uv if np.isfinite(u) and np.isfinite(v)]


def draw_trail(frame: np.ndarray, cam: Camera, xy_m: Sequence[tuple[float, float]]) -> np.ndarray:
    """The frame with the path through the floor points `xy_m` (m) drawn as a line; a new array."""
    if len(xy_m) < 2:
        return frame
    pts = np.array([(x, y, TRAIL_Z_M) for x, y in xy_m], dtype=float)
    uv = _pixels(cam, pts)
    if len(uv) < 2:
        return frame
    img = Image.fromarray(frame)
    ImageDraw.Draw(img).line(uv, fill=TRAIL_RGB, width=TRAIL_PX, joint="curve")
    return np.asarray(img)


def draw_target(frame: np.ndarray, cam: Camera, target: Target) -> np.ndarray:
    """The frame with a ring round the target's top and its name beside it; a new array (unchanged when the target
    is behind the camera)."""
    uv = _pixels(cam, np.array([[target.x_m, target.y_m, target.height_m]]))
    if not uv:
        return frame
    (u, v), r = uv[0], TARGET_RING_PX
    img = Image.fromarray(frame)
    draw = ImageDraw.Draw(img)
    draw.ellipse([u - r, v - r, u + r, v + r], outline=TARGET_RGB, width=2)
    font = _font()
    w = font.getlength(target.name)
    left = u + r + 3 if u + r + 3 + w < frame.shape[1] else u - r - 3 - w  # keep the name inside the frame
    top = min(max(v - 7, 0), frame.shape[0] - 14)
    draw.text((left, top), target.name, fill=TARGET_RGB, font=font, stroke_width=2, stroke_fill=(0, 0, 0))
    return np.asarray(img)
