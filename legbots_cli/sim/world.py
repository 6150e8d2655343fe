"""One physics world per unit: a typed wrapper over a DIRECT BulletClient with deterministic settings."""

from __future__ import annotations

import contextlib
import ctypes
import os
import sys
from collections.abc import Iterator
from dataclasses import dataclass
from typing import Any

import numpy as np
import pybullet
import pybullet_data
from pybullet_utils import bullet_client

from legbots_cli.contracts import Connection
from legbots_cli.sim.perturbation import shifted

GRAVITY_M_S2: float = 9.81  # standard gravity, m/s^2

Vec3 = tuple[float, ...]  # x, y, z
Quat = tuple[float, ...]  # x, y, z, w
Pose3 = tuple[Vec3, Quat]
RGBA = tuple[float, float, float, float]


_LIBC = ctypes.CDLL(None)


@contextlib.contextmanager
def _quiet_stdout() -> Iterator[None]:
    """Send file descriptor 1 to /dev/null for the duration (C-level prints included)."""
    sys.stdout.flush()
    saved = os.dup(1)
    devnull = os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(devnull, 1)
        yield
    finally:
        sys.stdout.flush()
        _LIBC.fflush(None)  # C stdio buffers what it prints when stdout is a pipe; flush it away now
        os.dup2(saved, 1)
        os.close(saved)
        os.close(devnull)


class _Client(bullet_client.BulletClient):
    """A BulletClient that builds each bound pybullet function once: the base class's __getattr__ makes a new
    functools.partial on every call (~1.5 us; a Table 1 unit makes ~26 000 calls). Same calls, same results."""

    def __getattr__(self, name: str) -> Any:
        attribute = super().__getattr__(name)
        if name != "disconnect":  # the base class marks the client disconnected when it hands out disconnect
            self.__dict__[name] = attribute
        return attribute


@dataclass(frozen=True)
class WorldSettings:
    """Fixed-step physics settings of a world."""

    dt_s: float = 1.0 / 240.0  # physics time step, s
    solver_iterations: int = 50  # constraint-solver iterations per step
    gravity_m_s2: float = GRAVITY_M_S2


class World:
    """A private PyBullet world that owns its client (DIRECT, or GUI when asked); nothing else passes client ids."""

    def __init__(self, settings: WorldSettings | None = None, connection: Connection = "direct") -> None:
        self.settings = settings or WorldSettings()
        mode = pybullet.GUI if connection == "gui" else pybullet.DIRECT  # a task gets `connection` from its context
        with _quiet_stdout():  # the C library prints "argv[0]=" on stdout, which is for results
            self.client = _Client(connection_mode=mode)
        self.reset()

    def reset(self) -> None:
        """Empty the world and apply the deterministic fixed-step settings."""
        p = self.client
        p.resetSimulation()
        p.setPhysicsEngineParameter(
            fixedTimeStep=self.settings.dt_s,
            numSolverIterations=self.settings.solver_iterations,
            deterministicOverlappingPairs=1,
        )
        p.setGravity(0.0, 0.0, -self.settings.gravity_m_s2)
        p.setRealTimeSimulation(0)
        p.setAdditionalSearchPath(pybullet_data.getDataPath())
        self.t_s = 0.0
        self.steps = 0

    @property
    def p(self) -> Any:
        """The underlying BulletClient, for the world's own use and debugging; code outside sim/world.py calls the
        typed methods below instead (kept true by tests/test_architecture.py)."""
        return self.client

    def step(self, n: int = 1) -> None:
        """Advance the world by n fixed time steps."""
        for _ in range(n):
            self.client.stepSimulation()
        self.steps += n
        self.t_s = self.steps * self.settings.dt_s

    def step_link_heights(self, body: int, links: list[int], n: int) -> list[list[float]]:
        """Advance the world by n fixed time steps; after each, the height (z, m) of each of `links`' frame origins
        (pybullet's worldLinkFramePosition): `step(1)` and `link_states` n times, in one call."""
        p = self.client
        out = []
        for _ in range(n):
            p.stepSimulation()
            out.append([s[4][2] for s in p.getLinkStates(body, links)])
        self.steps += n
        self.t_s = self.steps * self.settings.dt_s
        return out

    # ---- bodies -------------------------------------------------------------------------------------------------
    def load_urdf(
        self,
        path: str,
        position: Vec3 = (0.0, 0.0, 0.0),
        orientation: Quat = (0.0, 0.0, 0.0, 1.0),
        *,
        inertia_from_file: bool = False,
    ) -> int:
        """Load a URDF (a path, or a pybullet_data name such as plane.urdf) at a pose; returns its body id."""
        position = shifted(position)  # the test-only last-digit perturbation (sim/perturbation.py); none by default
        if inertia_from_file:
            return int(self.client.loadURDF(path, position, orientation, flags=self.client.URDF_USE_INERTIA_FROM_FILE))
        return int(self.client.loadURDF(path, position, orientation))

    def static_box(self, half_extents: Vec3, position: Vec3, yaw_rad: float, rgba: RGBA) -> int:
        """A fixed (mass 0) box with collision and visual shapes; returns its body id."""
        p = self.client
        col = p.createCollisionShape(p.GEOM_BOX, halfExtents=half_extents)
        vis = p.createVisualShape(p.GEOM_BOX, halfExtents=half_extents, rgbaColor=rgba)
        return int(p.createMultiBody(0.0, col, vis, position, self.quaternion_from_yaw(yaw_rad)))

    def static_cylinder(self, radius_m: float, height_m: float, position: Vec3, rgba: RGBA) -> int:
        """A fixed (mass 0) upright cylinder; returns its body id."""
        p = self.client
        col = p.createCollisionShape(p.GEOM_CYLINDER, radius=radius_m, height=height_m)
        vis = p.createVisualShape(p.GEOM_CYLINDER, radius=radius_m, length=height_m, rgbaColor=rgba)
        return int(p.createMultiBody(0.0, col, vis, position))

    def static_plane(self) -> int:
        """A fixed collision plane through the origin (no visual shape); returns its body id."""
        p = self.client
        return int(p.createMultiBody(0.0, p.createCollisionShape(p.GEOM_PLANE), -1, (0.0, 0.0, 0.0)))

    def body_ids(self) -> list[int]:
        """Every body in the world, in creation order."""
        p = self.client
        return [int(p.getBodyUniqueId(k)) for k in range(p.getNumBodies())]

    def joint_indices(self, body: int) -> dict[str, int]:
        """Joint name -> joint (= child link) index of a body."""
        p = self.client
        return {p.getJointInfo(body, j)[1].decode(): j for j in range(p.getNumJoints(body))}

    def num_joints(self, body: int) -> int:
        """Number of joints (= links besides the base) of a body."""
        return int(self.client.getNumJoints(body))

    def set_friction(
        self, body: int, link: int, lateral: float, rolling: float | None = None, spinning: float | None = None
    ) -> None:
        """Contact friction coefficients of one link (-1: the base)."""
        kw: dict[str, float] = {"lateralFriction": lateral}
        if rolling is not None:
            kw["rollingFriction"] = rolling
        if spinning is not None:
            kw["spinningFriction"] = spinning
        self.client.changeDynamics(body, link, **kw)

    def mass(self, body: int, link: int) -> float:
        """Mass of one link (-1: the base), kg."""
        return float(self.client.getDynamicsInfo(body, link)[0])

    def inertial_frame(self, body: int, link: int) -> Pose3:
        """Pose of a link's inertial frame in its link frame (position, quaternion)."""
        info = self.client.getDynamicsInfo(body, link)
        return tuple(info[3]), tuple(info[4])

    def aabb_min_z(self, body: int) -> float:
        """Lowest point of a body's axis-aligned bounding boxes over all its links, m."""
        p = self.client
        return float(min(p.getAABB(body, j)[0][2] for j in range(-1, p.getNumJoints(body))))

    # ---- state --------------------------------------------------------------------------------------------------
    def base_pose(self, body: int) -> Pose3:
        """Position (m) and orientation quaternion (x, y, z, w) of a body's base inertial frame."""
        pos, quat = self.client.getBasePositionAndOrientation(body)
        return tuple(pos), tuple(quat)

    def base_velocity(self, body: int) -> tuple[Vec3, Vec3]:
        """Linear (m/s) and angular (rad/s) velocity of a body's base, world frame."""
        v, w = self.client.getBaseVelocity(body)
        return tuple(v), tuple(w)

    def link_states(self, body: int, links: list[int]) -> list[tuple[Any, ...]]:
        """pybullet link states (index 0: COM position, 4: link-frame position, ...) of the given links."""
        return list(self.client.getLinkStates(body, links))

    def joint_states(self, body: int, joints: list[int]) -> tuple[list[float], list[float]]:
        """Positions (rad) and velocities (rad/s) of the given joints."""
        st = self.client.getJointStates(body, joints)
        return [s[0] for s in st], [s[1] for s in st]

    def reset_joint(self, body: int, joint: int, position: float, velocity: float = 0.0) -> None:
        """Set-up only: put a joint at a position and velocity (no dynamics)."""
        self.client.resetJointState(body, joint, position, velocity)

    def reset_base(self, body: int, position: Vec3, orientation: Quat) -> None:
        """Set-up only: put a body's base at a pose (no dynamics)."""
        self.client.resetBasePositionAndOrientation(body, shifted(position), orientation)

    def zero_base_velocity(self, body: int) -> None:
        """Set-up only: bring a just-placed body's base to rest (a walking body is never given a velocity)."""
        self.client.resetBaseVelocity(body, [0.0, 0.0, 0.0], [0.0, 0.0, 0.0])

    def save_state(self) -> int:
        """Snapshot the whole world in memory; returns the state id for restore_state."""
        return int(self.client.saveState())

    def restore_state(self, state_id: int) -> None:
        """Return the world to a snapshot taken by save_state."""
        self.client.restoreState(stateId=state_id)

    # ---- actuation ----------------------------------------------------------------------------------------------
    def velocity_control(self, body: int, joints: list[int], velocities: list[float], forces: list[float]) -> None:
        """Velocity motors on several joints: target velocities (rad/s) with torque limits (N*m)."""
        self.client.setJointMotorControlArray(
            body, joints, self.client.VELOCITY_CONTROL, targetVelocities=velocities, forces=forces
        )

    def disable_motor(self, body: int, joint: int) -> None:
        """Switch a joint's default motor off (zero-force velocity control): the joint goes limp."""
        self.client.setJointMotorControl2(body, joint, self.client.VELOCITY_CONTROL, targetVelocity=0.0, force=0.0)

    def position_servo(
        self,
        body: int,
        joint: int,
        target_rad: float,
        force_n_m: float,
        position_gain: float,
        velocity_gain: float,
        max_velocity_rad_s: float | None = None,
    ) -> None:
        """A joint's position servo: target (rad), torque limit (N*m), PD gains and an optional speed limit."""
        kw: dict[str, float] = {
            "targetPosition": target_rad,
            "force": force_n_m,
            "positionGain": position_gain,
            "velocityGain": velocity_gain,
        }
        if max_velocity_rad_s is not None:
            kw["maxVelocity"] = max_velocity_rad_s
        self.client.setJointMotorControl2(body, joint, self.client.POSITION_CONTROL, **kw)

    def position_servos(
        self,
        body: int,
        joints: list[int],
        targets_rad: list[float],
        forces_n_m: list[float],
        position_gains: list[float],
        velocity_gains: list[float],
    ) -> None:
        """Position servos on several joints at once: targets (rad), torque limits (N*m), PD gains."""
        self.client.setJointMotorControlArray(
            body,
            joints,
            self.client.POSITION_CONTROL,
            targetPositions=targets_rad,
            forces=forces_n_m,
            positionGains=position_gains,
            velocityGains=velocity_gains,
        )

    def position_servos_capped(
        self,
        body: int,
        joints: list[int],
        targets_rad: list[float],
        force_n_m: float,
        position_gain: float,
        velocity_gain: float,
        max_velocity_rad_s: float,
    ) -> None:
        """Position servos on several joints with one torque limit (N*m), PD gains and speed limit (rad/s): the same
        command as `position_servo` per joint (setJointMotorControlArray has no speed limit), in one Python loop."""
        control, mode = self.client.setJointMotorControl2, self.client.POSITION_CONTROL
        for joint, target in zip(joints, targets_rad, strict=True):
            control(
                body,
                joint,
                mode,
                targetPosition=target,
                force=force_n_m,
                positionGain=position_gain,
                velocityGain=velocity_gain,
                maxVelocity=max_velocity_rad_s,
            )

    def joint_torques(self, body: int, joints: list[int]) -> list[float]:
        """Motor torque (N*m) each of the given joints applied in the last step."""
        return [float(s[3]) for s in self.client.getJointStates(body, joints)]

    def set_collision_group(self, body: int, link: int, group: int, mask: int) -> None:
        """A link's collision-filter group and mask bits (who it collides with; what masked rays see)."""
        self.client.setCollisionFilterGroupMask(body, link, group, mask)

    # ---- queries ------------------------------------------------------------------------------------------------
    def ray_batch(
        self, starts: list[list[float]], ends: list[list[float]], collision_mask: int | None = None
    ) -> list[tuple[Any, ...]]:
        """One batched ray cast: per ray (hit body id or -1, link, hit fraction, position, normal); with
        collision_mask, rays only hit links whose collision-filter group shares a bit with it."""
        if collision_mask is None:
            return list(self.client.rayTestBatch(starts, ends))
        return list(self.client.rayTestBatch(starts, ends, collisionFilterMask=collision_mask))

    def contact_bodies(self, body: int) -> list[int]:
        """Ids of the bodies in contact with `body` after the last step (one entry per contact point)."""
        return [int(c[2]) for c in self.client.getContactPoints(bodyA=body)]

    def contact_points(self, body: int) -> list[tuple[int, Vec3]]:
        """(other body id, world position on `body`) of each contact point after the last step."""
        return [
            (int(c[2]), (float(c[5][0]), float(c[5][1]), float(c[5][2])))
            for c in self.client.getContactPoints(bodyA=body)
        ]

    def closest_points(
        self, body_a: int, body_b: int, max_distance_m: float, link_a: int | None = None
    ) -> list[tuple[float, Vec3]]:
        """(distance m, point on body_b) of each closest-point pair within max_distance_m."""
        p = self.client
        pts = (
            p.getClosestPoints(body_a, body_b, max_distance_m)
            if link_a is None
            else p.getClosestPoints(body_a, body_b, max_distance_m, linkIndexA=link_a)
        )
        return [(float(c[8]), tuple(c[6])) for c in pts]

    # ---- camera -------------------------------------------------------------------------------------------------
    def camera_image(
        self, eye: Vec3, target: Vec3, up: Vec3, fov_deg: float, width: int, height: int, near_m: float, far_m: float
    ) -> np.ndarray:
        """An (height, width, 3) uint8 RGB image from PyBullet's software renderer (ER_TINY_RENDERER: works in
        DIRECT mode, headless). Rendering reads the scene only; it does not change the simulation."""
        p = self.client
        view = p.computeViewMatrix(eye, target, up)
        proj = p.computeProjectionMatrixFOV(fov_deg, width / height, near_m, far_m)
        _, _, rgba, _, _ = p.getCameraImage(width, height, view, proj, renderer=pybullet.ER_TINY_RENDERER)
        return np.asarray(rgba, dtype=np.uint8).reshape(height, width, 4)[:, :, :3].copy()

    # ---- transforms (pure functions of the client's math) ------------------------------------------------------
    def quaternion_from_yaw(self, yaw_rad: float) -> Quat:
        """The quaternion of a rotation by yaw_rad about +z."""
        return tuple(self.client.getQuaternionFromEuler((0.0, 0.0, yaw_rad)))

    def euler_from_quaternion(self, quat: Quat) -> Vec3:
        """Roll, pitch, yaw (rad) of a quaternion."""
        return tuple(self.client.getEulerFromQuaternion(quat))

    def rotation_matrix(self, quat: Quat) -> tuple[float, ...]:
        """The 3x3 rotation matrix of a quaternion, row-major, 9 values."""
        return tuple(self.client.getMatrixFromQuaternion(quat))

    def invert_transform(self, position: Vec3, orientation: Quat) -> Pose3:
        """The inverse of a rigid transform."""
        pos, quat = self.client.invertTransform(position, orientation)
        return tuple(pos), tuple(quat)

    def multiply_transforms(self, a: Pose3, b: Pose3) -> Pose3:
        """The rigid transform a * b."""
        pos, quat = self.client.multiplyTransforms(a[0], a[1], b[0], b[1])
        return tuple(pos), tuple(quat)

    def close(self) -> None:
        """Disconnect the client."""
        try:
            self.client.disconnect()
        except Exception:  # already disconnected
            pass

    def __enter__(self) -> World:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
