"""One walking episode: stand the hexapod in the gait's first configuration, inject faults, play the gait's joint
targets open-loop (feed-forward, as the thesis's prototype, §3.3.2) and record pose, joints, contacts and stability.

The robot moves only by its own servos: nothing pushes the trunk and nothing is reset once walking starts.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from legbots_cli.contracts import Connection
from legbots_cli.robots.hexapod.gait import GAITS, GaitPlan, plan_gait
from legbots_cli.robots.hexapod.geometry import N_LEGS, Geometry, load_geometry
from legbots_cli.robots.hexapod.robot import Hexapod, add_ground
from legbots_cli.robots.legged.support import com_in_support, stability_margin, tilt
from legbots_cli.sim.world import World, WorldSettings

CONTROL_STEPS: int = 2  # physics steps per servo update: 1/120 s at the default 240 Hz (thesis: 10 ms samples)
FALL_TILT_RAD: float = np.pi / 4  # a trunk tilted beyond 45 deg has fallen


@dataclass(frozen=True)
class WalkSpec:
    """What to walk: gait, stroke, cycle time, cycles, swing height, faults, initial-pose jitter already drawn."""

    gait: str = "tripod"
    step_length_m: float = 0.08
    period_s: float = 2.0
    n_cycles: int = 3
    swing_height_m: float = 0.03
    faults: tuple[tuple[int, str], ...] = ()  # (leg 1..6, 'locked' | 'limp')
    settle_s: float = 0.5
    xy0_m: tuple[float, float] = (0.0, 0.0)
    yaw0_rad: float = 0.0
    q_jitter_rad: tuple[float, ...] = ()  # 18 offsets added to the standing configuration (empty: none)


@dataclass
class WalkRecord:
    """Samples at every servo update (N) and the episode's summary measures."""

    plan: GaitPlan
    t_s: np.ndarray  # (N,) time since walking started
    trunk_pose: np.ndarray  # (N, 6) measured
    q: np.ndarray  # (N, 6, 3) measured joint angles (thesis convention)
    q_target: np.ndarray  # (N, 6, 3)
    contacts: np.ndarray  # (N, 6) bool
    com: np.ndarray  # (N, 3)
    supported: np.ndarray  # (N,) bool: COM projection inside the support polygon of feet in contact
    margin_m: np.ndarray  # (N,) signed stability margin
    summary: dict[str, float | bool]


def walk(
    spec: WalkSpec,
    geom: Geometry | None = None,
    settings: WorldSettings | None = None,
    on_step: Callable[[World, dict], None] | None = None,
    connection: Connection = "direct",
) -> WalkRecord:
    """Run one walking episode in a fresh World and measure it; `on_step(world, info)` after each servo update."""
    geom = geom or load_geometry()
    gait = GAITS[spec.gait]
    with World(settings, connection=connection) as world:
        dt_ctrl = CONTROL_STEPS * world.settings.dt_s
        duration = spec.n_cycles * spec.period_s
        plan = plan_gait(gait, geom, spec.period_s, spec.step_length_m, spec.swing_height_m, duration, dt_ctrl)
        add_ground(world)
        robot = Hexapod(world, geom)
        q0 = plan.q[0].copy()
        if spec.q_jitter_rad:
            q0 = q0 + np.asarray(spec.q_jitter_rad, dtype=float).reshape(N_LEGS, 3)
        robot.stand(q0, spec.xy0_m, spec.yaw0_rad, settle_s=spec.settle_s)
        robot.set_joint_targets(plan.q[0])
        robot.settle(spec.settle_s)
        for leg, mode in spec.faults:
            robot.set_fault(int(leg), mode)
        n = plan.t_s.size
        pose = np.empty((n, 6))
        q = np.empty((n, N_LEGS, 3))
        contacts = np.empty((n, N_LEGS), dtype=bool)
        com = np.empty((n, 3))
        supported = np.empty(n, dtype=bool)
        margin = np.empty(n)
        for k in range(n):
            if k > 0:
                robot.set_joint_targets(plan.q[k])
                world.step(CONTROL_STEPS)
            pose[k] = robot.pose3d()
            q[k] = robot.joint_positions()
            pts = robot.foot_contact_points()
            contacts[k] = np.isfinite(pts[:, 0])
            com[k] = robot.com()
            supported[k] = com_in_support(com[k, :2], pts[:, :2])
            margin[k] = stability_margin(com[k, :2], pts[:, :2])
            if on_step is not None:
                on_step(
                    world,
                    {
                        "episode": 1,
                        "t_s": float(np.round(plan.t_s[k], 9)),
                        "x_m": float(pose[k, 0]),
                        "y_m": float(pose[k, 1]),
                        "yaw_rad": float(pose[k, 5]),
                        "label": f"{spec.gait} gait, cycle {cycle_number(float(plan.t_s[k]), spec)}/"
                        f"{spec.n_cycles}" + (f", faults {spec.faults}" if spec.faults else ""),
                    },
                )
    summary = summarise(plan, pose, supported)
    return WalkRecord(plan, plan.t_s.copy(), pose, q, plan.q.copy(), contacts, com, supported, margin, summary)


def cycle_number(t_s: float, spec: WalkSpec) -> int:
    """The gait cycle (1..n_cycles) a time of the walk falls in; the walk's last instant, t = n_cycles * T, ends
    the last cycle rather than starting cycle n_cycles + 1."""
    return min(int(t_s // spec.period_s) + 1, spec.n_cycles)


def summarise(plan: GaitPlan, pose: np.ndarray, supported: np.ndarray) -> dict[str, float | bool]:
    """Forward speed along the initial heading, lateral drift, tilt, support fraction, fall flag."""
    yaw0 = pose[0, 5]
    heading = np.array([np.cos(yaw0), np.sin(yaw0)])
    normal = np.array([-heading[1], heading[0]])
    disp = pose[-1, :2] - pose[0, :2]
    duration = float(plan.t_s[-1] - plan.t_s[0])
    tl = tilt(pose[:, 3], pose[:, 4])
    forward = float(disp @ heading)
    return {
        "duration_s": duration,
        "forward_m": forward,
        "forward_speed_m_s": forward / duration if duration > 0 else 0.0,
        "lateral_drift_m": float(disp @ normal),
        "yaw_change_rad": float(np.angle(np.exp(1j * (pose[-1, 5] - yaw0)))),
        "max_tilt_rad": float(tl.max()),
        "mean_tilt_rad": float(tl.mean()),
        "mean_height_m": float(pose[:, 2].mean()),
        "support_fraction": float(supported.mean()),
        "fell": bool(tl.max() > FALL_TILT_RAD),
        "planned_speed_m_s": plan.speed_m_s,
        "planned_max_joint_speed_rad_s": plan.max_joint_speed_rad_s,
    }
