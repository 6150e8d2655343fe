"""Where a camera looks from: top views of an arena or a robot, a chase view; the image comes from World.camera_image."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from legbots_cli.sim.world import World

FOV_DEG: float = 50.0  # vertical field of view of the camera, degrees
NEAR_M, FAR_M = 0.02, 50.0  # clipping planes, m


@dataclass
class Camera:
    """A pinhole camera: eye and target points (m) and the image size (px)."""

    eye: tuple[float, float, float]
    target: tuple[float, float, float]
    up: tuple[float, float, float] = (0.0, 0.0, 1.0)
    width: int = 480
    height: int = 360

    @classmethod
    def top(cls, size_x_m: float, size_y_m: float, width: int = 480, height: int = 360) -> Camera:
        """Straight down on a [0, size_x] x [0, size_y] floor, high enough to see all of it."""
        aspect = width / height
        half_fov = math.radians(FOV_DEG) / 2.0
        h = max(size_y_m / 2.0, size_x_m / (2.0 * aspect)) / math.tan(half_fov) * 1.1
        c = (size_x_m / 2.0, size_y_m / 2.0)
        return cls(eye=(c[0], c[1], h), target=(c[0], c[1], 0.0), up=(0.0, 1.0, 0.0), width=width, height=height)

    @classmethod
    def around(cls, x_m: float, y_m: float, span_m: float, width: int = 480, height: int = 360) -> Camera:
        """Straight down on a square of side `span_m` centred at (x, y) (a floor without walls)."""
        return cls.top(span_m, span_m, width, height).moved_to(x_m, y_m)

    def moved_to(self, x_m: float, y_m: float) -> Camera:
        """The same view with its target shifted to (x, y) on the floor."""
        dx, dy = x_m - self.target[0], y_m - self.target[1]
        return Camera(
            (self.eye[0] + dx, self.eye[1] + dy, self.eye[2]),
            (x_m, y_m, self.target[2]),
            self.up,
            self.width,
            self.height,
        )

    @staticmethod
    def follow(
        x_m: float,
        y_m: float,
        yaw_rad: float,
        distance_m: float = 0.8,
        height_m: float = 0.5,
        width: int = 480,
        height: int = 360,
    ) -> Camera:
        """Behind and above a robot at (x, y) heading yaw, looking at it."""
        eye = (x_m - distance_m * math.cos(yaw_rad), y_m - distance_m * math.sin(yaw_rad), height_m)
        return Camera(eye=eye, target=(x_m, y_m, 0.05), width=width, height=height)

    def project(self, points: np.ndarray) -> np.ndarray:
        """Pixel coordinates (u right, v down; NaN behind the camera) of world points (N, 3) in this camera's
        image: the pinhole model of `frame` (vertical field of view FOV_DEG, square pixels)."""
        eye, tgt, up = (np.asarray(v, float) for v in (self.eye, self.target, self.up))
        f = (tgt - eye) / np.linalg.norm(tgt - eye)
        s = np.cross(f, up)
        s = s / np.linalg.norm(s)
        u = np.cross(s, f)
        d = np.asarray(points, float).reshape(-1, 3) - eye
        xc, yc, zc = d @ s, d @ u, d @ f
        focal = (self.height / 2.0) / math.tan(math.radians(FOV_DEG) / 2.0)
        with np.errstate(divide="ignore", invalid="ignore"):
            px = np.where(zc > NEAR_M, self.width / 2.0 + focal * xc / zc, np.nan)
            py = np.where(zc > NEAR_M, self.height / 2.0 - focal * yc / zc, np.nan)
        return np.stack([px, py], axis=1)

    def frame(self, world: World) -> np.ndarray:
        """Render the world to an (H, W, 3) uint8 RGB array (software renderer, headless)."""
        return world.camera_image(self.eye, self.target, self.up, FOV_DEG, self.width, self.height, NEAR_M, FAR_M)
