"""Thin adapter from the gait learner to the hexapod engineer's robot files (URDF, geometry, Table 5.1 leg states).

Reads robots/hexapod/hexapod.urdf and geometry.yaml through legbots_cli.robots.hexapod (not edited here) and
offers what Sim(s, a) needs: place the robot at the start of a move, servo targets under the servo's torque and
speed limits, trunk pose, joint angles (thesis convention), a fall test, and faulty (limp) legs.
Angle mapping (their urdf.py docstring): URDF coxa angle = theta1 - mount angle alpha_i; femur = theta2;
tibia = theta3.
"""

from __future__ import annotations

import numpy as np

from legbots_cli.gait.states import N_LEGS

FALL_UP_Z: float = 0.5  # trunk z-axis component below this (tilt > 60 deg) counts as a fall
PLACE_CLEARANCE_M: float = 0.004  # start a move's placement this far above the lowest contact, m


class RobotAdapter:
    """The hexapod in a World: joint indices, servo control, pose and fault handling."""

    def __init__(self, world, faults: tuple[int, ...] = (), geometry_path: str | None = None) -> None:
        from legbots_cli.robots.hexapod.geometry import load_geometry
        from legbots_cli.robots.hexapod.states import leg_state_angles
        from legbots_cli.robots.hexapod.urdf import URDF_PATH

        self.world = world
        self.geom = load_geometry(geometry_path)
        self.faults = tuple(sorted(int(f) for f in faults))  # 1-based leg numbers
        if any(not 1 <= f <= N_LEGS for f in self.faults):
            raise ValueError(f"faulty legs must be in 1..6, got {self.faults}")
        self.state_angles = leg_state_angles(self.geom)  # (6 legs, 3 states, 3 joints), Table 5.1
        self.servo_speed_rad_s = float(self.geom.servo.speed_rad_s)
        p = world.p
        self.body = p.loadURDF(str(URDF_PATH), [0, 0, 0.2], useFixedBase=False,
                               flags=p.URDF_USE_SELF_COLLISION_EXCLUDE_ALL_PARENTS)
        self.plane = p.loadURDF("plane.urdf")
        names = {p.getJointInfo(self.body, j)[1].decode(): j for j in range(p.getNumJoints(self.body))}
        self.joints = np.array([[names[f"{part}_{i + 1}"] for part in ("coxa", "femur", "tibia")]
                                for i in range(N_LEGS)])
        self.offset = np.zeros((N_LEGS, 3))
        self.offset[:, 0] = self.geom.mount_angles_rad  # URDF coxa = theta1 - alpha_i
        feet = [names[f"foot_{i + 1}"] for i in range(N_LEGS)]
        for f in feet:
            p.changeDynamics(self.body, f, lateralFriction=self.geom.links.foot_friction)
        self.feet = feet
        for j in self.joints.ravel():
            p.changeDynamics(self.body, int(j), jointDamping=self.geom.joints.damping_n_m_s)
        self._go_limp()

    def _go_limp(self) -> None:
        """Faulty legs: motors off (no holding torque), only the gearbox damping remains."""
        p = self.world.p
        for leg in self.faults:
            for j in self.joints[leg - 1]:
                p.setJointMotorControl2(self.body, int(j), p.VELOCITY_CONTROL, targetVelocity=0.0, force=0.0)

    def place(self, q: np.ndarray) -> None:
        """Start of a transition: trunk level at the origin, joints at q (6, 3), just above its lowest contact."""
        p = self.world.p
        g = self.geom
        down = q[:, 1] > -1.0  # femur not raised: the foot reaches below the belly
        z = g.stance_z_m if down.any() else -g.trunk.bottom_z_m
        p.resetBasePositionAndOrientation(self.body, [0.0, 0.0, z + PLACE_CLEARANCE_M], [0, 0, 0, 1])
        p.resetBaseVelocity(self.body, [0, 0, 0], [0, 0, 0])
        for leg in range(N_LEGS):
            for k in range(3):
                p.resetJointState(self.body, int(self.joints[leg, k]), float(q[leg, k] - self.offset[leg, k]), 0.0)
        self.set_joint_targets(q)

    def set_joint_targets(self, q: np.ndarray) -> None:
        """Servo targets (thesis angles, (6, 3)) under the servo's torque and speed limits; faulty legs ignore them."""
        p = self.world.p
        sv = self.geom.servo
        for leg in range(N_LEGS):
            if leg + 1 in self.faults:
                continue
            for k in range(3):
                p.setJointMotorControl2(self.body, int(self.joints[leg, k]), p.POSITION_CONTROL,
                                        targetPosition=float(q[leg, k] - self.offset[leg, k]),
                                        force=sv.torque_n_m, maxVelocity=sv.speed_rad_s,
                                        positionGain=sv.position_gain, velocityGain=sv.velocity_gain)
        self._go_limp()

    def joint_angles(self) -> np.ndarray:
        """Measured joint angles in the thesis convention, (6, 3) rad."""
        p = self.world.p
        states = p.getJointStates(self.body, [int(j) for j in self.joints.ravel()])
        return np.array([s[0] for s in states]).reshape(N_LEGS, 3) + self.offset

    def trunk_pose(self) -> tuple[tuple, tuple]:
        """Trunk position (m) and orientation quaternion (x, y, z, w)."""
        pos, quat = self.world.p.getBasePositionAndOrientation(self.body)
        return tuple(pos), tuple(quat)

    def fallen(self) -> bool:
        """Trunk tipped beyond 60 degrees."""
        _, quat = self.trunk_pose()
        up_z = self.world.p.getMatrixFromQuaternion(quat)[8]
        return bool(up_z < FALL_UP_Z)

    def foot_contacts(self) -> np.ndarray:
        """Which feet touch the ground, (6,) bool."""
        p = self.world.p
        return np.array([len(p.getContactPoints(self.body, self.plane, f, -1)) > 0 for f in self.feet])
