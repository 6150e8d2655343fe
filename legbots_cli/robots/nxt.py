"""The LEGO NXT two-wheeler: geometry and motor constants, URDF loading, wheel velocity control, pose readout."""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

from legbots_cli.config.paths import data_dir
from legbots_cli.sim.world import World


def urdf_path() -> Path:
    """robots/nxt/nxt.urdf of the project."""
    return data_dir("robots") / "nxt" / "nxt.urdf"

# --- geometry (must match robots/nxt/nxt.urdf) ---------------------------------------------------------------
WHEEL_RADIUS_M: float = 0.028  # LEGO 56 mm tyre
TRACK_M: float = 0.12  # distance between the wheel contact lines, m
BODY_RADIUS_M: float = 0.12  # radius of a circle around the robot's footprint (axle midpoint centre), m

# --- NXT servo motor (9 V supply) ----------------------------------------------------------------------------
NO_LOAD_RPM: float = 170.0  # NXT motor no-load speed at 9 V, rpm
MAX_WHEEL_RAD_S: float = NO_LOAD_RPM * 2.0 * math.pi / 60.0  # = 17.8 rad/s; a command of 1 maps to this
STALL_TORQUE_NM: float = 0.5  # NXT motor stall torque at 9 V, N*m (reference only)
CONTINUOUS_TORQUE_NM: float = 0.3  # torque limit of the velocity controller: 60 % of stall, a plausible continuous rating
MAX_SPEED_M_S: float = MAX_WHEEL_RAD_S * WHEEL_RADIUS_M  # = 0.50 m/s straight-line top speed

# --- contact properties ---------------------------------------------------------------------------------------
WHEEL_FRICTION: float = 1.0  # rubber tyre
CASTER_FRICTION: float = 0.0  # a ball caster rolls freely; modelled as a frictionless sliding sphere


@dataclass(frozen=True)
class Mount:
    """A sensor's place on the robot: offset from the axle midpoint (robot frame, m) and its heading (rad)."""

    x_m: float
    y_m: float
    z_m: float  # height above the floor, m
    yaw_rad: float  # sensor axis relative to the robot's heading, counter-clockwise positive


# Sec. 3.2: two ultrasonic sensors facing front-left / front-right, two light sensors front-left / front-right.
US_LEFT = Mount(0.05, 0.035, 0.10, math.radians(20.0))  # mounted high on the brick, 20 deg outwards (assumed)
US_RIGHT = Mount(0.05, -0.035, 0.10, math.radians(-20.0))
LIGHT_LEFT = Mount(0.055, 0.03, 0.04, math.radians(30.0))  # low at the front, 30 deg outwards (assumed)
LIGHT_RIGHT = Mount(0.055, -0.03, 0.04, math.radians(-30.0))


@dataclass(frozen=True)
class Pose2D:
    """Planar pose of the axle midpoint: position (m) and heading (rad, 0 = +x)."""

    x_m: float
    y_m: float
    yaw_rad: float


class NxtRobot:
    """An NXT two-wheeler in a World, driven only through its two wheel motors (velocity control)."""

    def __init__(self, world: World, start: Pose2D) -> None:
        self.world = world
        p = world.p
        z = WHEEL_RADIUS_M + 0.001  # drop from 1 mm onto the floor
        quat = p.getQuaternionFromEuler((0.0, 0.0, start.yaw_rad))
        self.body = p.loadURDF(str(urdf_path()), (start.x_m, start.y_m, z), quat,
                               flags=p.URDF_USE_INERTIA_FROM_FILE)
        names = {p.getJointInfo(self.body, j)[1].decode(): j for j in range(p.getNumJoints(self.body))}
        self.left_joint = names["left_wheel_joint"]
        self.right_joint = names["right_wheel_joint"]
        self.caster_link = names["caster_joint"]
        for j in (self.left_joint, self.right_joint):
            p.changeDynamics(self.body, j, lateralFriction=WHEEL_FRICTION)
        p.changeDynamics(self.body, self.caster_link, lateralFriction=CASTER_FRICTION,
                         rollingFriction=0.0, spinningFriction=0.0)
        # pybullet reports the base's inertial frame; keep its inverse offset to read the axle-midpoint frame
        info = p.getDynamicsInfo(self.body, -1)
        self._com_to_link = p.invertTransform(info[3], info[4])
        self.set_wheels(0.0, 0.0)

    def set_wheels(self, left: float, right: float) -> None:
        """Command the wheels with values in [-1, 1] (fractions of the motor's no-load speed), torque-limited."""
        left = max(-1.0, min(1.0, float(left)))
        right = max(-1.0, min(1.0, float(right)))
        self.world.p.setJointMotorControlArray(
            self.body, [self.left_joint, self.right_joint], self.world.p.VELOCITY_CONTROL,
            targetVelocities=[left * MAX_WHEEL_RAD_S, right * MAX_WHEEL_RAD_S],
            forces=[CONTINUOUS_TORQUE_NM, CONTINUOUS_TORQUE_NM])

    def pose(self) -> Pose2D:
        """Ground-truth planar pose of the axle midpoint (the URDF base frame; no odometry)."""
        p = self.world.p
        com_pos, com_quat = p.getBasePositionAndOrientation(self.body)
        pos, quat = p.multiplyTransforms(com_pos, com_quat, *self._com_to_link)
        yaw = p.getEulerFromQuaternion(quat)[2]
        return Pose2D(float(pos[0]), float(pos[1]), float(yaw))

    def yaw_rate(self) -> float:
        """Angular velocity about the vertical axis, rad/s."""
        return float(self.world.p.getBaseVelocity(self.body)[1][2])

    def speed(self) -> float:
        """Horizontal speed of the base, m/s."""
        v = self.world.p.getBaseVelocity(self.body)[0]
        return math.hypot(v[0], v[1])
