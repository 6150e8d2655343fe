"""The sea-star in a World: load and stand, walk a body command by its 15 position servos, read pose, feet, sensors.

Nothing ever pushes, drives or places the body once it stands: the gait (gait.py) turns the command into foot
targets, the IK (kinematics.py) into joint targets, and PyBullet POSITION_CONTROL motors limited like the HS-422
(0.324 N*m stall torque at 4.8 V) follow them; each servo's set-point moves at most 60 deg per 0.21 s (the HS-422's
no-load speed), so a set-point the servo cannot follow lags as it would. Servo set-points are updated every
CONTROL_STEPS physics steps (60 Hz at 240 Hz physics; hobby servos take a 50 Hz PWM frame).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from legbots_cli.robots.legged.body import LeggedBody
from legbots_cli.robots.legged.support import com_in_support
from legbots_cli.robots.seastar.gait import (
    RippleGait,
    Twist,
    command_twist,
    max_speed_m_s,
    max_turn_rad_s,
)
from legbots_cli.robots.seastar.geometry import N_LEGS, Geometry, load_geometry
from legbots_cli.robots.seastar.kinematics import body_ik, leg_frames, rest_angles
from legbots_cli.robots.seastar.mounts import IR_MOUNTS, LIGHT_MOUNTS
from legbots_cli.robots.seastar.urdf import URDF_PATH
from legbots_cli.sim.geometry import Mount, Pose2D
from legbots_cli.sim.ir import ROBOT_RAY_GROUP, IRModel, read_ir, read_light
from legbots_cli.sim.sensors import LightModel
from legbots_cli.sim.world import World

CONTROL_STEPS: int = 4  # physics steps per servo update (1/60 s at 240 Hz)
PLACE_CLEARANCE_M: float = 0.001  # gap under the feet when the robot is put down before settling, m
FOOT_CONTACT_TOL_M: float = 0.001  # a foot is on the ground when its sphere is within 1 mm of the floor (z = 0), m
FALL_TILT_RAD: float = math.pi / 4  # a body tilted beyond 45 deg has fallen
BELLY_TOL_M: float = 0.002  # a belly this close to the floor means the legs collapsed: counted as fallen, m
SETTLE_S: float = 0.5  # standing time after loading, s
ORIGIN: Pose2D = Pose2D(0.0, 0.0, 0.0)
LIGHT_MODEL: LightModel = LightModel(
    cos_power=load_geometry().sensors.light_cos_power,
    baffle_cutoff_rad=math.radians(load_geometry().sensors.light_baffle_cutoff_deg),
)  # geometry.yaml's gain and baffle
LIGHT_BAFFLE_SIDES: tuple[int, int] = (
    1,
    -1,
)  # light_left is open to the left (baffle on its right), light_right mirrored


@dataclass(frozen=True)
class SeaStarCommand:
    """Normalised body command, each in [-1, 1]: forward (+ ahead), lateral (+ left, "shift"), turn (+ counter-
    clockwise, "rotate"). 1 means the gait's largest stride (robot.max_speed_m_s, robot.max_turn_rad_s)."""

    forward: float = 0.0
    lateral: float = 0.0
    turn: float = 0.0


@dataclass(frozen=True)
class AdvanceStats:
    """What one advance() saw: fewest feet on the ground at any physics step, how many physics steps had fewer than
    3, whether the robot fell (checked at its servo updates; None when the caller did not ask), and the servo
    updates run."""

    min_feet_on_ground: int
    fallen: bool | None
    n_updates: int
    steps_below_3: int = 0  # physics steps (dt_s each) with fewer than 3 feet on the ground


class SeaStar(LeggedBody):
    """One five-legged sea-star in a World, walking by its legs (a `robots.base.Robot`).

    `pose3d()` is the body frame (hip-plane centre); `pose2d()` its floor-plane pose, heading the FC
    leg's direction; `joint_positions()` hip yaw, femur, knee, rad, (5, 3).
    """

    def __init__(
        self,
        world: World,
        start: Pose2D = ORIGIN,
        geometry: Geometry | None = None,
        urdf_path: Path = URDF_PATH,
        settle_s: float = SETTLE_S,
        phase: float = 0.0,
    ) -> None:
        self.world = world
        self.geom = g = geometry or load_geometry()
        orn = world.quaternion_from_yaw(start.yaw_rad)
        self.body = world.load_urdf(str(urdf_path), (start.x_m, start.y_m, 0.5), orn, inertia_from_file=True)
        names = world.joint_indices(self.body)
        self.joint_ids = [names[f"{k}_{n}"] for n in g.legs.names for k in ("hip", "femur", "knee")]
        self.foot_links: list[int] = [names[f"foot_{n}"] for n in g.legs.names]
        n_links = world.num_joints(self.body)
        for link in range(-1, n_links):  # sensor rays skip the robot's own links
            world.set_collision_group(self.body, link, ROBOT_RAY_GROUP, 0xFFFF)
        self._init_body()
        self.gait = RippleGait(g, phase)
        self.twist = Twist()
        self.cmd = SeaStarCommand()
        self._forces = [g.servo.torque_n_m] * len(self.joint_ids)
        self._kp = [g.servo.position_gain] * len(self.joint_ids)
        self._kd = [g.servo.velocity_gain] * len(self.joint_ids)
        self._lim = g.limits_rad
        self._frames = leg_frames(g)  # the IK's leg frames, fixed by the geometry
        self.control_dt_s = CONTROL_STEPS * world.settings.dt_s
        self.max_speed_m_s = max_speed_m_s(g)  # planned; the bench measures what the physics walk gives
        self.max_turn_rad_s = max_turn_rad_s(g)
        self._place(rest_angles(g), start)
        world.step(round(settle_s / world.settings.dt_s))

    # ---- set-up -------------------------------------------------------------------------------------------------
    def _place(self, q: np.ndarray, start: Pose2D) -> None:
        """Set-up only (before walking): level at start, joints at q, feet just above the floor, servos holding q."""
        w = self.world
        flat = np.asarray(q, dtype=float).reshape(-1)
        for jid, v in zip(self.joint_ids, flat, strict=True):
            w.reset_joint(self.body, jid, float(v), 0.0)
        orn = w.quaternion_from_yaw(start.yaw_rad)
        r = np.array(w.rotation_matrix(orn)).reshape(3, 3)
        z = self.geom.stance_z_m + PLACE_CLEARANCE_M
        com = np.array([start.x_m, start.y_m, z]) + r @ self._base_inertial
        w.reset_base(self.body, (float(com[0]), float(com[1]), float(com[2])), orn)
        w.zero_base_velocity(self.body)
        self._q_set = flat.copy()
        self._send(self._q_set)

    def _send(self, q: np.ndarray) -> None:
        self.world.position_servos(self.body, self.joint_ids, q.tolist(), self._forces, self._kp, self._kd)

    # ---- walking ------------------------------------------------------------------------------------------------
    def command(self, cmd: SeaStarCommand) -> None:
        """Set the body command (kept until the next call); takes effect at the next servo update."""
        self.cmd = cmd
        self.twist = command_twist(cmd.forward, cmd.lateral, cmd.turn, self.geom)

    def _setpoints(self, n: int) -> list[list[float]]:
        """The servo set-points of the next n updates under the current command, one list of 15 per update: the gait
        (gait.RippleGait.steps) and the IK for all n at once, clipped to the joint limits, then each servo's
        set-point moved towards its target by at most its slew per update, update by update."""
        if n == 0:
            return []
        feet, _ = self.gait.steps(self.control_dt_s, self.twist, n)
        q = body_ik(feet, self.geom, check=False, frames=self._frames)
        q = np.clip(q, self._lim[:, 0], self._lim[:, 1]).reshape(n, -1)
        step = self.geom.servo.speed_rad_s * self.control_dt_s  # the servo's slew per update
        lo, out, q_set = -step, [], self._q_set.tolist()
        for target in q.tolist():  # set-point + np.clip(target - set-point, -step, step), in floats
            moves = [b - a for a, b in zip(q_set, target, strict=True)]
            q_set = [a + (lo if m < lo else step if m > step else m) for a, m in zip(q_set, moves, strict=True)]
            out.append(q_set)
        self._q_set = np.array(q_set)
        return out

    def advance(self, duration_s: float, watch_fall: bool = True) -> AdvanceStats:
        """Walk the current command for duration_s (rounded to whole servo updates of control_dt_s); watch_fall:
        check `fallen()` at every servo update (a caller that reads falls itself, e.g. seastar_nav at the end of each
        iteration, passes False: AdvanceStats.fallen is then None)."""
        n = max(0, round(duration_s / self.control_dt_s))
        fewest, below = N_LEGS, 0
        fell = False if watch_fall else None
        w, body, joints, feet = self.world, self.body, self.joint_ids, self.foot_links
        r = self.geom.links.foot_radius_m
        for q in self._setpoints(n):
            w.position_servos(body, joints, q, self._forces, self._kp, self._kd)
            # feet counted at every physics step (issue 20), not once per update: feet_on_ground's test
            for heights in w.step_link_heights(body, feet, CONTROL_STEPS):
                down = 0
                for z in heights:
                    if z - r <= FOOT_CONTACT_TOL_M:
                        down += 1
                fewest = min(fewest, down)
                below += down < 3
            if watch_fall:
                fell = fell or self.fallen()
        return AdvanceStats(fewest, fell, n, below)

    # ---- state ----------------------------------------------------------------------------------------------------

    def tilt_rad(self) -> float:
        """Angle between the body's z axis and the vertical, rad."""
        _, r = self._frame()
        return float(math.acos(max(-1.0, min(1.0, r[2, 2]))))

    def foot_contacts(self) -> np.ndarray:
        """Which feet are on the floor (sphere within FOOT_CONTACT_TOL_M of z = 0; the arenas' floors are flat at
        z = 0), (5,) bool. Judged geometrically: PyBullet's contact manifold drops lightly loaded feet."""
        z = self.foot_positions()[:, 2] - self.geom.links.foot_radius_m
        return z <= FOOT_CONTACT_TOL_M

    def feet_on_ground(self) -> int:
        """Number of feet on the floor now (foot_contacts' test in plain floats: it runs at every physics step)."""
        r, n = self.geom.links.foot_radius_m, 0
        for s in self.world.link_states(self.body, self.foot_links):
            if s[4][2] - r <= FOOT_CONTACT_TOL_M:
                n += 1
        return n

    def com_in_support(self) -> bool:
        """Whether the COM's floor projection lies inside the support polygon of the feet on the ground."""
        feet = self.foot_positions()
        on = self.foot_contacts()
        return com_in_support(self.com()[:2], feet[on, :2])

    def belly_height_m(self) -> float:
        """Height of the body's lowest plate above the floor, m."""
        return self._belly(*self._frame())

    def _belly(self, origin: np.ndarray, r: np.ndarray) -> float:
        """belly_height_m from the body frame (origin, rotation)."""
        return float(
            origin[2]
            + r[2, 2] * self.geom.body.bottom_z_m
            - abs(r[2, 0]) * self.geom.body.radius_m
            - abs(r[2, 1]) * self.geom.body.radius_m
        )

    def fallen(self) -> bool:
        """Tilted beyond 45 deg, or the belly on the floor (legs collapsed): tilt_rad and belly_height_m from one
        read of the body frame (it runs at every servo update)."""
        origin, r = self._frame()
        if math.acos(max(-1.0, min(1.0, r[2, 2]))) > FALL_TILT_RAD:
            return True
        return self._belly(origin, r) < BELLY_TOL_M

    def joint_positions(self) -> np.ndarray:
        """Measured joint angles (5 legs, 3 joints: hip yaw, femur, knee), rad."""
        return np.array(self.world.joint_states(self.body, self.joint_ids)[0]).reshape(N_LEGS, 3)

    def joint_velocities(self) -> np.ndarray:
        """Measured joint rates (5 legs, 3 joints), rad/s."""
        return np.array(self.world.joint_states(self.body, self.joint_ids)[1]).reshape(N_LEGS, 3)

    def joint_torques(self) -> np.ndarray:
        """Torque each servo applied in the last physics step (5 legs, 3 joints), N*m."""
        return np.array(self.world.joint_torques(self.body, self.joint_ids)).reshape(N_LEGS, 3)

    def tracking_error_rad(self) -> np.ndarray:
        """Measured joint angle minus the servo set-point (5, 3), rad."""
        return self.joint_positions() - self._q_set.reshape(N_LEGS, 3)

    def touching(self, bodies: tuple[int, ...] | list[int]) -> bool:
        """Whether any part of the robot touches one of `bodies` (e.g. an arena's walls and obstacles)."""
        wanted = {int(b) for b in bodies}
        return any(b in wanted for b in self.world.contact_bodies(self.body))

    # ---- sensors ------------------------------------------------------------------------------------------------
    def ir_readings(
        self, arena: Any, rng: np.random.Generator, mounts: tuple[Mount, ...] = IR_MOUNTS, model: IRModel | None = None
    ) -> np.ndarray:
        """[ir_left, ir_front, ir_right], counts 0..1024 (0 far, 1024 touching); `arena` unused (rays see all)."""
        return read_ir(self.world, self.pose2d(), mounts, model, rng)

    def light_readings(
        self,
        arena: Any,
        rng: np.random.Generator,
        mounts: tuple[Mount, ...] = LIGHT_MOUNTS,
        model: LightModel | None = None,
        source_xyz: tuple[float, float, float] | None = None,
    ) -> np.ndarray:
        """[light_left, light_right], counts 0..1024: the arena's ambient light plus its light source (the candle,
        or `source_xyz` for a moving light) unless an obstacle blocks the line of sight."""
        src = arena.flame_xyz if source_xyz is None else source_xyz
        return read_light(
            self.world,
            self.pose2d(),
            mounts,
            src,
            arena.light_at_1m,
            arena.ambient_light,
            rng,
            model or LIGHT_MODEL,
            source_body=getattr(arena, "candle", None),
            baffle_sides=LIGHT_BAFFLE_SIDES,
        )


__all__ = ["AdvanceStats", "Pose2D", "SeaStar", "SeaStarCommand"]
