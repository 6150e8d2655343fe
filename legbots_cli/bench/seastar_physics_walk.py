"""The sea-star physics study's walking part: issue 23's walking-speed criterion, and why the walk changes with dt.

Criterion (issue 23, kept as registered): the seeded walking units of experiments/seastar_gait.yaml (motions
forward, shift_left, rotate_left, arc_left at magnitude 1, 3 replicates, 3 gait cycles) run by `tasks/seastar_walk`
under each setting, each unit paired with the reference's unit of the same seed: every pair's forward / lateral speed
and turn rate within 5 % of the planned speed / turn rate of a command of 1.

Diagnosis (no tolerance, a measurement): a forward walk at magnitude 1 on the plane, sampled at every servo update,
under a setting and a servo update rate: the walked forward speed, the servo tracking error (|measured joint angle -
set-point|, mean over joints and updates, rad) and the foot slip (the horizontal travel of a foot that is on the
ground at both ends of a servo update, summed over the walk's steady cycles, per foot and gait cycle, mm). The robot
updates its servos every `robots.seastar.robot.CONTROL_STEPS` (4) physics steps, so its servo rate is tied to dt:
120 Hz at 1/480 s, 60 Hz at 1/240 s, 30 Hz at 1/120 s. The diagnosis also walks each dt with the servo rate held at
60 Hz (CONTROL_STEPS set for the walk and restored: a measurement of the coupling, not a setting of any task).
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass

import numpy as np
import pandas as pd

from legbots_cli.config.experiment import load_experiment
from legbots_cli.config.paths import data_dir
from legbots_cli.contracts import UnitContext
from legbots_cli.execution.units import expand_units
from legbots_cli.registry import load_task

MOTIONS: tuple[str, ...] = ("forward", "shift_left", "rotate_left", "arc_left")
WALK_REPLICATES: int = 3
WALK_CYCLES: int = 3
SPEED_TOL: float = 0.05  # share of the planned speed / turn rate of a command of 1 (issue 23)
SERVO_HZ: float = 60.0  # the servo rate of today's setting (4 physics steps at 1/240 s), Hz
DIAG_CYCLES: int = 4  # gait cycles walked by the diagnosis (the first, from standing, is not measured)
DIAG_HEADINGS: tuple[float, ...] = (0.0, 0.4, 0.8)  # start headings of the diagnosis's walks, rad


def walks(dt_s: float, iterations: int) -> pd.DataFrame:
    """The episodes table of issue 23's seeded walking units under one setting (column unit_index added)."""
    exp = load_experiment(
        data_dir("experiments") / "seastar_gait.yaml",
        profile="paper",
        overrides=[
            f"motion={list(MOTIONS)}".replace("'", ""),
            "magnitude=[1.0]",
            f"dt_s={dt_s!r}",
            f"solver_iterations={iterations}",
            f"n_cycles={WALK_CYCLES}",
        ],
        replicates=WALK_REPLICATES,
    )
    task = load_task(exp.task)
    frames = []
    for u in expand_units(exp):
        out = task.run(u, UnitContext(rng=np.random.default_rng(u.seed)))
        frames.append(out.tables["episodes"].assign(unit_index=u.index))
    return pd.concat(frames, ignore_index=True)


def speed_errors(eps: pd.DataFrame, ref: pd.DataFrame, v_max: float, w_max: float) -> tuple[float, float]:
    """The largest per-pair speed error (forward or lateral, as a share of v_max) and turn-rate error (share of
    w_max) against the reference's unit of the same seed; a speed that could not be measured agrees with nothing."""
    a, b = eps.set_index("unit_index").sort_index(), ref.set_index("unit_index").sort_index()
    dv = np.maximum(
        (a["forward_speed_m_s"] - b["forward_speed_m_s"]).abs(), (a["lateral_speed_m_s"] - b["lateral_speed_m_s"]).abs()
    ).fillna(np.inf)
    dw = (a["turn_rate_rad_s"] - b["turn_rate_rad_s"]).abs().fillna(np.inf)
    return float(dv.max() / v_max), float(dw.max() / w_max)


@contextmanager
def servo_steps(n: int | None) -> Iterator[None]:
    """For the diagnosis only: the sea-star's physics steps per servo update set to n (None: unchanged), restored."""
    from legbots_cli.robots.seastar import robot

    saved = robot.CONTROL_STEPS
    robot.CONTROL_STEPS = saved if n is None else n
    try:
        yield
    finally:
        robot.CONTROL_STEPS = saved


@dataclass(frozen=True)
class GaitDiagnosis:
    """What one forward walk did: speed, servo tracking and foot slip (module docstring)."""

    servo_hz: float
    forward_speed_m_s: float
    tracking_error_rad: float  # mean |measured - set-point| over joints and servo updates, rad
    slip_mm_per_foot_cycle: float  # horizontal travel of grounded feet, per foot and gait cycle, mm
    slip_ahead_mm_per_foot_cycle: float  # its component along the heading (< 0: the feet slid back), mm
    mean_feet_on_ground: float


def diagnose(dt_s: float, iterations: int, steps_per_update: int | None, yaw_rad: float = 0.0) -> GaitDiagnosis:
    """A forward walk (magnitude 1) from the origin, heading yaw_rad, under (dt_s, iterations) with
    `steps_per_update` physics steps per servo update (None: the robot's own); the steady cycles measured at every
    servo update."""
    from legbots_cli.robots.seastar.robot import SeaStar, SeaStarCommand
    from legbots_cli.sim.geometry import Pose2D
    from legbots_cli.sim.world import World, WorldSettings

    with servo_steps(steps_per_update), World(WorldSettings(dt_s=dt_s, solver_iterations=iterations)) as world:
        world.load_urdf("plane.urdf")
        robot = SeaStar(world, start=Pose2D(0.0, 0.0, yaw_rad))
        ahead = np.array([math.cos(yaw_rad), math.sin(yaw_rad)])
        robot.command(SeaStarCommand(1.0, 0.0, 0.0))
        period = robot.geom.gait.period_s
        per_cycle = round(period / robot.control_dt_s)
        robot.advance(per_cycle * robot.control_dt_s)  # the first cycle starts from standing
        x0, slip, slip_ahead, err, feet = robot.pose2d(), 0.0, 0.0, [], []
        prev, on_prev = robot.foot_positions(), robot.foot_contacts()
        for _ in range((DIAG_CYCLES - 1) * per_cycle):
            robot.advance(robot.control_dt_s)
            pos, on = robot.foot_positions(), robot.foot_contacts()
            both = on & on_prev
            moved = pos[both, :2] - prev[both, :2]
            slip += float(np.hypot(moved[:, 0], moved[:, 1]).sum())
            slip_ahead += float((moved @ ahead).sum())
            err.append(float(np.abs(robot.tracking_error_rad()).mean()))
            feet.append(int(on.sum()))
            prev, on_prev = pos, on
        walked_s, foot_cycles = (DIAG_CYCLES - 1) * per_cycle * robot.control_dt_s, 5 * (DIAG_CYCLES - 1)
        end = robot.pose2d()
        return GaitDiagnosis(
            servo_hz=round(1.0 / robot.control_dt_s, 3),
            forward_speed_m_s=float(np.dot([end.x_m - x0.x_m, end.y_m - x0.y_m], ahead)) / walked_s,
            tracking_error_rad=float(np.mean(err)),
            slip_mm_per_foot_cycle=1000.0 * slip / foot_cycles,
            slip_ahead_mm_per_foot_cycle=1000.0 * slip_ahead / foot_cycles,
            mean_feet_on_ground=float(np.mean(feet)),
        )


def steps_at(dt_s: float, hz: float) -> int:
    """Physics steps per servo update that give the servo rate hz at dt_s (at least 1)."""
    return max(1, round(1.0 / (hz * dt_s)))


def diagnosis_rows(settings: tuple[tuple[float, int], ...]) -> list[dict[str, object]]:
    """The diagnosis of each (dt_s, iterations) at the robot's own servo rate and at 60 Hz (module docstring): the
    mean over DIAG_HEADINGS walks."""
    rows: list[dict[str, object]] = []
    for dt_s, iterations in settings:
        for label, n in (("own", None), ("60 Hz", steps_at(dt_s, SERVO_HZ))):
            ds = [diagnose(dt_s, iterations, n, yaw).__dict__ for yaw in DIAG_HEADINGS]
            mean = {k: float(np.mean([d[k] for d in ds])) for k in ds[0]}
            rows.append({"dt_s": dt_s, "solver_iterations": iterations, "servo": label, **mean})
    return rows


__all__ = ["GaitDiagnosis", "diagnose", "diagnosis_rows", "speed_errors", "walks"]
