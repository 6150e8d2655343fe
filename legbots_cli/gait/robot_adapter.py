"""Thin adapter from the gait learner to the hexapod engineer's controller (legbots_cli.robots.hexapod.robot.Hexapod).

Offers what Sim(s, a) needs and nothing else: the Table 5.1 leg-state angles, placing the robot at the start of a
move (their `place`, set-up only), servo targets under the GWS 03T limits (their `set_joint_targets`), the trunk
pose as (position of the trunk frame, orientation quaternion), joint angles, a fall test and limp legs (their
`set_fault(leg, "limp")`). Angles use the thesis convention of Table 5.1 throughout.
"""

from __future__ import annotations

import numpy as np

from legbots_cli.gait.states import N_LEGS

FALL_UP_Z: float = 0.5  # trunk z-axis component below this (tilt > 60 deg) counts as a fall


class RobotAdapter:
    """The hexapod on flat ground in a World, with the given legs limp."""

    def __init__(self, world, faults: tuple[int, ...] = (), geometry_path: str | None = None) -> None:
        from legbots_cli.robots.hexapod.geometry import load_geometry
        from legbots_cli.robots.hexapod.robot import Hexapod, add_ground
        from legbots_cli.robots.hexapod.states import leg_state_angles

        self.world = world
        self.geom = load_geometry(geometry_path)
        self.faults = tuple(sorted(int(f) for f in faults))  # 1-based leg numbers
        if any(not 1 <= f <= N_LEGS for f in self.faults):
            raise ValueError(f"faulty legs must be in 1..6, got {self.faults}")
        self.state_angles = leg_state_angles(self.geom)  # (6 legs, 3 states, 3 joints), Table 5.1
        self.servo_speed_rad_s = float(self.geom.servo.speed_rad_s)
        self.ground = add_ground(world)
        self.robot = Hexapod(world, self.geom)
        for leg in self.faults:
            self.robot.set_fault(leg, "limp")

    def place(self, q: np.ndarray) -> None:
        """Start of a transition (set-up only): level at the origin in configuration q (6, 3), at rest."""
        self.robot.place(q)

    def set_joint_targets(self, q: np.ndarray, only: np.ndarray | None = None) -> None:
        """Servo targets, thesis angles (6, 3); limp legs ignore them; `only` (6, 3) bool: these joints alone
        (the others keep their last command)."""
        self.robot.set_joint_targets(q, only)

    def joint_angles(self) -> np.ndarray:
        """Measured joint angles in the thesis convention, (6, 3) rad."""
        return self.robot.joint_positions()

    def trunk_pose(self) -> tuple[tuple, tuple]:
        """Trunk-frame origin (m) and orientation quaternion (x, y, z, w)."""
        pose = self.robot.pose3d()
        _, quat = self.world.base_pose(self.robot.body)
        return tuple(float(v) for v in pose[:3]), tuple(quat)

    def fallen(self) -> bool:
        """Trunk tipped beyond 60 degrees."""
        _, quat = self.trunk_pose()
        return bool(self.world.rotation_matrix(quat)[8] < FALL_UP_Z)

    def foot_contacts(self) -> np.ndarray:
        """Which feet touch the ground, (6,) bool (their geometric test)."""
        return self.robot.foot_contacts()
