"""The Robot protocol every robot controller follows (NXT, hexapod, sea-star): poses and joint state, radians.

Importing this module loads no physics (Pose2D is named for the type checker only).
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Protocol, runtime_checkable

import numpy as np

if TYPE_CHECKING:
    from legbots_cli.sim.geometry import Pose2D


@runtime_checkable
class Robot(Protocol):
    """A robot in a World. Lengths in m, angles in rad, rates in rad/s.

    - `pose2d()`: the pose on the floor plane (x, y, heading) of the robot's reference frame;
    - `pose3d()`: (x, y, z, roll, pitch, yaw) of the same frame, shape (6,);
    - `joint_positions()` / `joint_velocities()`: the actuated joints (the NXT's two wheels, a legged robot's
      (n_legs, 3) hip/femur/knee), in the robot's own joint convention, documented by its class.
    """

    def pose2d(self) -> Pose2D: ...

    def pose3d(self) -> np.ndarray: ...

    def joint_positions(self) -> np.ndarray: ...

    def joint_velocities(self) -> np.ndarray: ...


__all__ = ["Robot"]
