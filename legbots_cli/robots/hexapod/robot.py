"""The hexapod controller in a World: load, stand and settle, servo joint targets, read pose/contacts, inject faults.

Joint angles everywhere in this API use the thesis convention of Table 5.1 (array (6 legs, 3 joints), leg 1 first):
theta1 = coxa azimuth in the trunk frame, theta2 = femur depression, theta3 = knee bend (see kinematics.py).
Servos are PyBullet POSITION_CONTROL motors limited like the GWS 03T of thesis §2.1 (force = 0.785 N*m stall torque,
maxVelocity = 60 deg / 0.27 s). The trunk pose is that of the frame {O'} (centre of the P_i plane), not the COM.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from legbots_cli.robots.hexapod.geometry import N_LEGS, Geometry, load_geometry
from legbots_cli.robots.hexapod.urdf import URDF_PATH
from legbots_cli.robots.legged.body import LeggedBody
from legbots_cli.sim.world import World

FAULT_MODES: tuple[str, ...] = ("ok", "locked", "limp")
LOCK_TORQUE_N_M: float = 10.0  # a seized gearbox: holds far beyond the 0.785 N*m the servo can drive (assumption)
PLACE_CLEARANCE_M: float = 0.0005  # gap left under the lowest point when placing the robot on the ground
# A foot counts as on the ground when its gap is at most 1 mm (a foot switch's travel; assumption). PyBullet's
# reported contact manifold drops points of lightly loaded feet for a step or two even while they penetrate, so
# contact is judged geometrically (getClosestPoints) instead.
CONTACT_TOL_M: float = 0.001


def wrap(a: np.ndarray) -> np.ndarray:
    """Angles wrapped to [-pi, pi)."""
    return (np.asarray(a) + np.pi) % (2.0 * np.pi) - np.pi


def add_ground(world: World, friction: float = 1.0) -> int:
    """Load the flat ground plane (pybullet_data plane.urdf) and return its body id."""
    pid = world.load_urdf("plane.urdf")
    world.set_friction(pid, -1, friction)
    return pid


class Hexapod(LeggedBody):
    """One SiWaReL hexapod body in a World, driven by 18 position servos (a `robots.base.Robot`).

    `pose3d()` is the frame {O'}; `pose2d()` its floor-plane pose; `joint_positions()`
    the thesis angles, rad, (6, 3).
    """

    def __init__(
        self,
        world: World,
        geometry: Geometry | None = None,
        urdf_path: Path = URDF_PATH,
        base_xyz: tuple[float, float, float] = (0.0, 0.0, 0.3),
        base_yaw_rad: float = 0.0,
    ) -> None:
        self.world = world
        self.geom = geometry or load_geometry()
        w = world
        self.body = w.load_urdf(str(urdf_path), base_xyz, w.quaternion_from_yaw(base_yaw_rad), inertia_from_file=True)
        names = w.joint_indices(self.body)
        self.joint_ids = np.array(
            [[names[f"{k}_{i + 1}"] for k in ("coxa", "femur", "tibia")] for i in range(N_LEGS)], dtype=int
        )
        self.foot_links = np.array([names[f"foot_{i + 1}"] for i in range(N_LEGS)], dtype=int)
        self._foot_index = {int(f): i for i, f in enumerate(self.foot_links)}
        self.mount = self.geom.mount_angles_rad
        self._init_body()  # COM offset in the trunk frame, link masses
        self.faults: dict[int, str] = {i + 1: "ok" for i in range(N_LEGS)}
        self._healthy = np.ones((N_LEGS, 3), dtype=bool)  # joints of the legs whose fault is 'ok'
        self._locked_q: dict[int, np.ndarray] = {}
        self._target = self.joint_positions()
        self.set_joint_targets(self._target)

    # ---- angle conventions -------------------------------------------------------------------------------------
    def to_urdf(self, q: np.ndarray) -> np.ndarray:
        """Thesis angles (6, 3) -> URDF joint positions (6, 3) (coxa relative to the mount angle)."""
        u = np.array(q, dtype=float).reshape(N_LEGS, 3).copy()
        u[:, 0] = wrap(u[:, 0] - self.mount)
        return u

    def from_urdf(self, u: np.ndarray) -> np.ndarray:
        """URDF joint positions (6, 3) -> thesis angles (6, 3)."""
        q = np.array(u, dtype=float).reshape(N_LEGS, 3).copy()
        q[:, 0] = wrap(q[:, 0] + self.mount)
        return q

    # ---- commands ----------------------------------------------------------------------------------------------
    def set_joint_targets(self, q: np.ndarray, only: np.ndarray | None = None) -> None:
        """Servo set-points, thesis angles (6, 3); faulty legs ignore them (locked hold, limp stay free).

        `only` (6, 3) bool: command these joints alone; every other joint keeps the command it was last given
        (a servo command is a set of values, so leaving out a joint whose set-point has not changed since its last
        command changes nothing; the transition simulator leaves out the joints a move does not turn)."""
        q = np.asarray(q, dtype=float)
        if q.shape != (N_LEGS, 3):
            raise ValueError(f"joint targets must have shape (6, 3), got {q.shape}")
        self._target = q.copy()
        u = self.to_urdf(q)
        w, sv = self.world, self.geom.servo
        send = self._healthy if only is None else self._healthy & only
        w.position_servos_capped(  # one command per joint, leg by leg
            self.body,
            self.joint_ids[send].tolist(),
            u[send].tolist(),
            sv.torque_n_m,
            sv.position_gain,
            sv.velocity_gain,
            sv.speed_rad_s,
        )
        for i in range(N_LEGS):
            if self.faults[i + 1] != "locked" or only is not None:  # a locked leg's command never changes
                continue
            for j in range(3):
                w.position_servo(
                    self.body,
                    int(self.joint_ids[i, j]),
                    float(self._locked_q[i + 1][j]),
                    LOCK_TORQUE_N_M,
                    sv.position_gain,
                    sv.velocity_gain,
                )

    def set_fault(self, leg: int, mode: str) -> None:
        """Leg `leg` (1..6): 'locked' = seized at its current angles, 'limp' = zero motor force, 'ok' = healthy."""
        if leg not in self.faults:
            raise ValueError(f"leg must be 1..6, got {leg}")
        if mode not in FAULT_MODES:
            raise ValueError(f"fault mode must be one of {FAULT_MODES}, got {mode!r}")
        self.faults[leg] = mode
        self._healthy[leg - 1] = mode == "ok"
        jids = [int(j) for j in self.joint_ids[leg - 1]]
        if mode == "locked":
            self._locked_q[leg] = np.array(self.world.joint_states(self.body, jids)[0])
        elif mode == "limp":
            for jid in jids:  # zero force disables PyBullet's motor; only URDF damping remains
                self.world.disable_motor(self.body, jid)
        self.set_joint_targets(self._target)

    # ---- state readout -----------------------------------------------------------------------------------------
    def joint_positions(self) -> np.ndarray:
        """Measured joint angles, thesis convention, rad, (6, 3)."""
        q, _ = self.world.joint_states(self.body, [int(j) for j in self.joint_ids.ravel()])
        return self.from_urdf(np.array(q))

    def joint_velocities(self) -> np.ndarray:
        """Measured joint rates, rad/s, (6, 3)."""
        _, dq = self.world.joint_states(self.body, [int(j) for j in self.joint_ids.ravel()])
        return np.array(dq).reshape(N_LEGS, 3)

    def trunk_velocity(self) -> np.ndarray:
        """Linear (m/s) and angular (rad/s) velocity of the trunk's COM in the ground frame, (6,)."""
        v, w = self.world.base_velocity(self.body)
        return np.array(v + w)

    def _others(self) -> list[int]:
        return [b for b in self.world.body_ids() if b != self.body]

    def _nearest(self, link: int) -> tuple[float, tuple[float, ...] | None]:
        """Smallest distance (m) from a link to another body within CONTACT_TOL_M, and the point on that body."""
        best, where = float("inf"), None
        for other in self._others():
            for d, point in self.world.closest_points(self.body, other, CONTACT_TOL_M, link_a=link):
                if d < best:
                    best, where = d, point
        return best, where

    def foot_contact_points(self) -> np.ndarray:
        """Ground point under each foot touching the ground (NaN where not), m, (6, 3)."""
        out = np.full((N_LEGS, 3), np.nan)
        for i, f in enumerate(self.foot_links):
            d, where = self._nearest(int(f))
            if where is not None and d <= CONTACT_TOL_M:
                out[i] = where
        return out

    def foot_contacts(self) -> np.ndarray:
        """Whether each foot touches another body (the ground), (6,) bool: gap <= CONTACT_TOL_M."""
        return np.isfinite(self.foot_contact_points()[:, 0])

    def trunk_contact(self) -> bool:
        """Whether the trunk (belly) touches another body (gap <= CONTACT_TOL_M)."""
        return self._nearest(-1)[0] <= CONTACT_TOL_M

    # ---- placing -----------------------------------------------------------------------------------------------
    def place(self, q: np.ndarray, xy: tuple[float, float] = (0.0, 0.0), yaw_rad: float = 0.0) -> None:
        """Set-up only (never while walking): put the robot level at (x, y, yaw) in configuration q (thesis angles),
        with its lowest point just above the ground, at rest, servos holding q."""
        w = self.world
        u = self.to_urdf(q)
        for i in range(N_LEGS):
            for j in range(3):
                w.reset_joint(self.body, int(self.joint_ids[i, j]), float(u[i, j]), 0.0)
        orn = w.quaternion_from_yaw(yaw_rad)
        r = np.array(w.rotation_matrix(orn)).reshape(3, 3)
        z0 = 0.5  # m, well above the ground while measuring the robot's lowest point
        com = np.array([xy[0], xy[1], z0]) + r @ self._base_inertial
        w.reset_base(self.body, com.tolist(), orn)
        low = w.aabb_min_z(self.body)
        com[2] -= low - PLACE_CLEARANCE_M
        w.reset_base(self.body, com.tolist(), orn)
        w.zero_base_velocity(self.body)
        self.set_joint_targets(np.asarray(q, dtype=float))

    def settle(self, duration_s: float) -> None:
        """Step the world for duration_s with the current set-points held."""
        self.world.step(int(round(duration_s / self.world.settings.dt_s)))

    def stand(
        self, q: np.ndarray, xy: tuple[float, float] = (0.0, 0.0), yaw_rad: float = 0.0, settle_s: float = 0.5
    ) -> np.ndarray:
        """Place the robot in configuration q on the ground and let it settle; returns the trunk pose."""
        self.place(q, xy, yaw_rad)
        self.settle(settle_s)
        return self.pose3d()
