"""The World-backed readouts both legged bodies share: body frame (base pose minus the COM offset), feet, whole COM.

Imports the World (pybullet) at import: robot controllers import it, the pure core modules do not.
"""

from __future__ import annotations

import math

import numpy as np

from legbots_cli.robots.legged.support import mass_weighted_com
from legbots_cli.sim.geometry import Pose2D
from legbots_cli.sim.world import World


class LeggedBody:
    """A loaded multi-link body whose frame is the URDF base frame (not the COM); set the fields in __init__."""

    world: World
    body: int
    foot_links: list[int] | np.ndarray  # link index of each foot, leg order
    _base_inertial: np.ndarray  # COM offset of the base link in its own frame, m, (3,)
    _masses: np.ndarray  # mass of the base and each link, kg, (1 + n_links,)
    _links: list[int]  # every link index 0..n_links-1

    def _init_body(self) -> None:
        """Read the COM offset and the link masses once (after the URDF is loaded)."""
        w = self.world
        n_links = w.num_joints(self.body)
        self._base_inertial = np.array(w.inertial_frame(self.body, -1)[0])
        self._masses = np.array([w.mass(self.body, j) for j in range(-1, n_links)])
        self._links = list(range(n_links))

    def _frame(self) -> tuple[np.ndarray, np.ndarray]:
        """Origin (3,) of the body frame in the world, m, and its rotation matrix (3, 3)."""
        pos, orn = self.world.base_pose(self.body)
        r = np.array(self.world.rotation_matrix(orn)).reshape(3, 3)
        return np.array(pos) - r @ self._base_inertial, r

    def pose3d(self) -> np.ndarray:
        """(x, y, z, roll, pitch, yaw) of the body frame in the ground frame, m and rad."""
        origin, _ = self._frame()
        orn = self.world.base_pose(self.body)[1]
        return np.concatenate([origin, self.world.euler_from_quaternion(orn)])

    def pose2d(self) -> Pose2D:
        """Body pose on the floor plane: the frame's origin (x, y) and the heading of its x axis, m and rad."""
        origin, r = self._frame()
        return Pose2D(float(origin[0]), float(origin[1]), float(math.atan2(r[1, 0], r[0, 0])))

    def foot_positions(self) -> np.ndarray:
        """Foot-sphere centres (the kinematic leg tips) in the ground frame, m, (n_legs, 3)."""
        st = self.world.link_states(self.body, [int(f) for f in self.foot_links])
        return np.array([s[4] for s in st])

    def com(self) -> np.ndarray:
        """Whole-robot centre of mass in the ground frame, m, (3,)."""
        base = np.array(self.world.base_pose(self.body)[0])
        links = np.array([s[0] for s in self.world.link_states(self.body, self._links)])
        return mass_weighted_com(self._masses, np.vstack([base, links]))
