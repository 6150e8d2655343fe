"""The NXT controller: URDF loading, wheel velocity control and pose readout, all through the World wrapper."""

from __future__ import annotations

import math

import numpy as np

from legbots_cli.robots.nxt.geometry import (
    CASTER_FRICTION,
    CONTINUOUS_TORQUE_NM,
    MAX_WHEEL_RAD_S,
    WHEEL_FRICTION,
    WHEEL_RADIUS_M,
    urdf_path,
)
from legbots_cli.sim.geometry import Pose2D
from legbots_cli.sim.world import World


class NxtRobot:
    """An NXT two-wheeler in a World, driven only through its two wheel motors (velocity control); a
    `robots.base.Robot` whose joints are the (left, right) wheels and whose frame is the axle midpoint."""

    def __init__(self, world: World, start: Pose2D) -> None:
        self.world = world
        z = WHEEL_RADIUS_M + 0.001  # drop from 1 mm onto the floor
        quat = world.quaternion_from_yaw(start.yaw_rad)
        self.body = world.load_urdf(str(urdf_path()), (start.x_m, start.y_m, z), quat, inertia_from_file=True)
        names = world.joint_indices(self.body)
        self.left_joint = names["left_wheel_joint"]
        self.right_joint = names["right_wheel_joint"]
        self.caster_link = names["caster_joint"]
        for j in (self.left_joint, self.right_joint):
            world.set_friction(self.body, j, WHEEL_FRICTION)
        world.set_friction(self.body, self.caster_link, CASTER_FRICTION, rolling=0.0, spinning=0.0)
        # pybullet reports the base's inertial frame; keep its inverse offset to read the axle-midpoint frame
        self._com_to_link = world.invert_transform(*world.inertial_frame(self.body, -1))
        self.set_wheels(0.0, 0.0)

    def set_wheels(self, left: float, right: float) -> None:
        """Command the wheels with values in [-1, 1] (fractions of the motor's no-load speed), torque-limited."""
        left = max(-1.0, min(1.0, float(left)))
        right = max(-1.0, min(1.0, float(right)))
        self.world.velocity_control(
            self.body,
            [self.left_joint, self.right_joint],
            [left * MAX_WHEEL_RAD_S, right * MAX_WHEEL_RAD_S],
            [CONTINUOUS_TORQUE_NM, CONTINUOUS_TORQUE_NM],
        )

    def pose2d(self) -> Pose2D:
        """Ground-truth planar pose of the axle midpoint (the URDF base frame; no odometry)."""
        pos, quat = self.world.multiply_transforms(self.world.base_pose(self.body), self._com_to_link)
        yaw = self.world.euler_from_quaternion(quat)[2]
        return Pose2D(float(pos[0]), float(pos[1]), float(yaw))

    def pose3d(self) -> np.ndarray:
        """(x, y, z, roll, pitch, yaw) of the axle-midpoint frame, m and rad."""
        pos, quat = self.world.multiply_transforms(self.world.base_pose(self.body), self._com_to_link)
        return np.concatenate([np.asarray(pos, dtype=float), self.world.euler_from_quaternion(quat)])

    def joint_positions(self) -> np.ndarray:
        """(left, right) wheel angles, rad, (2,)."""
        return np.array(self.world.joint_states(self.body, [self.left_joint, self.right_joint])[0])

    def joint_velocities(self) -> np.ndarray:
        """(left, right) wheel rates, rad/s, (2,)."""
        return np.array(self.world.joint_states(self.body, [self.left_joint, self.right_joint])[1])

    def yaw_rate(self) -> float:
        """Angular velocity about the vertical axis, rad/s."""
        return float(self.world.base_velocity(self.body)[1][2])

    def speed(self) -> float:
        """Horizontal speed of the base, m/s."""
        v = self.world.base_velocity(self.body)[0]
        return math.hypot(v[0], v[1])
