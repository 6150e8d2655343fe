"""The thesis's Sim(Theta1, Theta2) in PyBullet: settle the hexapod in state s, drive it to action a, measure the move.

Thesis 003 §5.5 / Algorithm 1 line 8. For a pair (s, a):
1. the robot stands on flat ground in s's joint configuration (Table 5.1 angles from the hexapod engineer's
   `leg_state_angles`), settled under gravity; each start state is settled once and kept with saveState, so
   every move from s starts from the identical physical state (restoreState);
2. the move is driven along a smooth joint-space trajectory from s's to a's Table 5.1 configuration (`drive`, part
   of SimSettings and so of the cache key): every physics step the 18 servo set-points follow
   q(t) = q_s + (q_a - q_s) (1 - cos(pi t / T)) / 2, the thesis's swing profile (3.21)-(3.23) (zero speed at both
   ends, "a smooth actuation signal"), all joints arriving together at T = (pi / 2) max|q_a - q_s| / servo speed
   (the shortest such move whose peak joint rate the GWS 03T can follow); then the set-points hold a for the
   margin (after the first step only the joints that turn are commanded again: the others' set-points do not
   change). It is joint space because §5 assigns "the joint angles of the state and action ... from table 5.1"
   (a table look-up "instead of solving inverse kinematic"); the 120 Hz set-points are finer than the thesis's
   10 ms joint samples (ch. 3.3.2). `drive="step"` is the earlier model (all targets set at once, each servo
   slewing at its own speed), kept for comparison only; `linear` is the constant-rate interpolation;
3. out come the trunk's dx, dy (in s's start heading), dz and the roll/pitch/yaw change (relative rotation), and
   s' = the leg states actually reached (each leg classified to the nearest of its three joint configurations;
   a faulty leg does not follow its target, so s' differs from a there).
The robot is the hexapod engineer's `Hexapod` controller; `robot_adapter.RobotAdapter` is the thin layer over it.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from legbots_cli.contracts import Connection
from legbots_cli.gait.cache import Transition
from legbots_cli.gait.states import N_LEGS, decode, encode
from legbots_cli.sim.world import World, WorldSettings


@dataclass(frozen=True)
class SimSettings:
    """Physics settings of the transition simulator (part of the cache key)."""

    dt_s: float = 1.0 / 120.0  # physics step; 120 Hz keeps the 8 mm feet in contact (checked by tests)
    solver_iterations: int = 30
    settle_s: float = 1.0  # settling time of a start state, s
    margin_s: float = 0.15  # extra time after the slowest joint reaches its target, s
    drive: str = "cosine"  # how a move is commanded: cosine | linear | step (see DRIVES, move_fraction)

    def __post_init__(self) -> None:
        if self.drive not in DRIVES:
            raise ValueError(f"drive must be one of {DRIVES}, got {self.drive!r}")


DRIVES: tuple[str, ...] = ("cosine", "linear", "step")


def move_fraction(u: float, drive: str) -> float:
    """Share of the way from q_s to q_a commanded at normalised time u in [0, 1] (eq. 3.23's 1 - cos shape)."""
    u = min(max(u, 0.0), 1.0)
    if drive == "cosine":
        return 0.5 * (1.0 - float(np.cos(np.pi * u)))
    if drive == "linear":
        return u
    if drive == "step":
        return 1.0
    raise ValueError(f"drive must be one of {DRIVES}, got {drive!r}")


def move_time_s(q0: np.ndarray, q1: np.ndarray, speed_rad_s: float, drive: str) -> float:
    """Duration of the commanded trajectory, s: the slowest joint's travel at servo speed; a cosine profile peaks
    at pi/2 times its mean rate, so it takes pi/2 times longer to stay within the servo's speed."""
    t = float(np.abs(np.asarray(q1) - np.asarray(q0)).max()) / speed_rad_s
    return t * np.pi / 2.0 if drive == "cosine" else t


def _rel_rpy(world: World, q0: tuple, q1: tuple) -> np.ndarray:
    """Roll, pitch, yaw of the rotation from orientation q0 to q1 (expressed in q0's frame), rad."""
    inv = world.invert_transform((0, 0, 0), q0)[1]
    rel = world.multiply_transforms(((0, 0, 0), inv), ((0, 0, 0), q1))[1]
    return np.asarray(world.euler_from_quaternion(rel))


def classify_legs(q: np.ndarray, state_angles: np.ndarray) -> tuple[int, ...]:
    """Nearest leg state (in joint space) of each leg; q (6, 3), state_angles (6 legs, 3 states, 3 joints)."""
    diff = (state_angles - q[:, None, :] + np.pi) % (2.0 * np.pi) - np.pi  # wrapped, rad
    d = np.linalg.norm(diff, axis=2)  # (6, 3)
    return tuple(int(i) for i in d.argmin(axis=1))


class TransitionSimulator:
    """Sim(s, a) for one geometry, settings and fault set; owns one PyBullet world for its lifetime."""

    def __init__(
        self,
        settings: SimSettings = SimSettings(),
        faults: tuple[int, ...] = (),
        geometry_path: str | None = None,
        connection: Connection = "direct",
    ) -> None:
        from legbots_cli.gait.robot_adapter import RobotAdapter

        self.settings = settings
        self.faults = tuple(sorted(faults))
        self.world = World(
            WorldSettings(dt_s=settings.dt_s, solver_iterations=settings.solver_iterations), connection=connection
        )
        self.robot = RobotAdapter(self.world, faults=self.faults, geometry_path=geometry_path)
        self.state_angles = self.robot.state_angles  # (6, 3 states, 3 joints)
        self._settled: dict[int, tuple[int, tuple, tuple]] = {}  # s -> (bullet state id, pos, quat)
        self._clean = self.world.save_state()  # the freshly loaded world: every settling starts from it

    def close(self) -> None:
        self.world.close()

    def _start(self, s: int) -> tuple[tuple, tuple]:
        """Restore (settling once) the robot standing in state s; returns its trunk pose."""
        if s not in self._settled:
            self.world.restore_state(self._clean)  # settling does not depend on earlier moves
            self.robot.place(self.state_angles[np.arange(N_LEGS), list(decode(s))])
            self.world.step(int(round(self.settings.settle_s / self.settings.dt_s)))
            pos, quat = self.robot.trunk_pose()
            self._settled[s] = (self.world.save_state(), pos, quat)
        sid, pos, quat = self._settled[s]
        self.world.restore_state(sid)
        return pos, quat

    def _config(self, s: int) -> np.ndarray:
        """Table 5.1 joint angles (6, 3) of state s."""
        return self.state_angles[np.arange(N_LEGS), list(decode(s))]

    def move_steps(self, s: int, a: int) -> tuple[int, int]:
        """Physics steps of a move: (steps along the trajectory, total steps including the margin)."""
        dt = self.settings.dt_s
        t = move_time_s(self._config(s), self._config(a), self.robot.servo_speed_rad_s, self.settings.drive)
        total = int(np.ceil((t + self.settings.margin_s) / dt))
        return (min(total, max(1, int(np.ceil(t / dt)))), total)

    def drive(self, s: int, a: int, on_steps: Callable[[int], None] | None = None, chunk: int = 1) -> None:
        """Drive the robot from s's to a's configuration along the settings' trajectory, then hold a for the
        margin; `on_steps(k)` (replay only) after every `chunk` physics steps (k = steps done so far)."""
        q0, q1 = self._config(s), self._config(a)
        n_move, total = self.move_steps(s, a)
        step_drive = self.settings.drive == "step"
        if step_drive:
            self.robot.set_joint_targets(q1)
        # after the first set-points, only the joints the move turns get new ones: a joint with q_a = q_s has the
        # set-point q_s + f * 0 = q_s at every step, so its command would be the same (bit for bit) again
        turning = q1 != q0
        k = 0
        while k < total:
            if not step_drive and k < n_move:
                q = q0 + move_fraction((k + 1) / n_move, self.settings.drive) * (q1 - q0)
                self.robot.set_joint_targets(q, None if k == 0 else turning)
                n = 1
            else:
                n = total - k
            if on_steps is not None:
                n = min(n, chunk - k % chunk)
            self.world.step(n)
            k += n
            if on_steps is not None and (k % chunk == 0 or k == total):
                on_steps(k)

    def __call__(self, s: int, a: int) -> Transition:
        pos0, quat0 = self._start(s)
        self.drive(s, a)
        pos1, quat1 = self.robot.trunk_pose()
        yaw0 = self.world.euler_from_quaternion(quat0)[2]
        d = np.subtract(pos1, pos0)
        c, sn = np.cos(yaw0), np.sin(yaw0)
        dx, dy = c * d[0] + sn * d[1], -sn * d[0] + c * d[1]  # in the start heading
        rpy = _rel_rpy(self.world, quat0, quat1)
        s_next = encode(classify_legs(self.robot.joint_angles(), self.state_angles))
        return Transition(
            float(dx),
            float(dy),
            float(d[2]),
            float(rpy[0]),
            float(rpy[1]),
            float(rpy[2]),
            int(s_next),
            bool(self.robot.fallen()),
        )
