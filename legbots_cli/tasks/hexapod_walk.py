"""Hexapod walking task (thesis 003 §3.3): tripod or wave gait on flat ground, optionally with a faulty leg; one
walking episode per unit, measured against the speed of eq. (1.1)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from legbots_cli.contracts import Unit, UnitContext, UnitOutput, table
from legbots_cli.robots.hexapod.gait import GAITS, predicted_speed
from legbots_cli.sim.world import WorldSettings
from legbots_cli.tasks.hexapod_episode import WalkSpec, walk
from legbots_cli.tasks.params.hexapod import HexapodWalkParams as Params
from legbots_cli.tasks.params.hexapod import parse_faults

CONDITION_COLUMNS: dict[str, str] = {"faults": "fault"}  # the grid knob `faults` is the vocabulary's `fault` column
SECONDS_PER_COST: float = 4.0  # s per unit of cost, an upper bound: execution/timeouts.py
# measured: quick up to 3.6 s, paper 1.1 s on average


@dataclass(frozen=True)
class EpisodeRow:
    """One walking episode (the `episodes` table; the run writer adds the unit's identity)."""

    gait: str
    step_length_m: float
    period_s: float
    n_cycles: int
    fault: str  # 'none' or e.g. 'leg2_limp'
    duty_factor: float
    forward_speed_m_s: float
    forward_m: float
    lateral_drift_m: float
    yaw_change_rad: float
    max_tilt_rad: float
    mean_tilt_rad: float
    mean_height_m: float
    support_fraction: float
    fallen: bool
    duration_s: float
    predicted_speed_printed_m_s: float  # eq. (1.1) as printed
    predicted_speed_text_m_s: float  # eq. (1.1) as the text derives it
    planned_max_joint_speed_rad_s: float
    start_x_m: float
    start_y_m: float
    start_yaw_rad: float


def episodes(params: Params) -> int:
    """One episode per unit."""
    return 1


def run(unit: Unit[Params], ctx: UnitContext) -> UnitOutput:
    """Stand, walk n_cycles of the gait open-loop, and return the episodes and (thinned) steps tables."""
    params = unit.params
    rng = ctx.rng
    jx, jy = (float(v) for v in rng.uniform(-params.jitter_xy_m, params.jitter_xy_m, size=2))
    xy = (jx, jy)
    yaw = float(rng.uniform(-params.jitter_yaw_rad, params.jitter_yaw_rad))
    qj = tuple(float(v) for v in rng.uniform(-params.jitter_q_rad, params.jitter_q_rad, size=18))
    spec = WalkSpec(
        gait=params.gait,
        step_length_m=params.step_length_m,
        period_s=params.period_s,
        n_cycles=params.n_cycles,
        swing_height_m=params.swing_height_m,
        faults=parse_faults(params.faults),
        settle_s=params.settle_s,
        xy0_m=xy,
        yaw0_rad=yaw,
        q_jitter_rad=qj,
    )
    rec = walk(spec, settings=WorldSettings(dt_s=params.dt_s), on_step=ctx.on_step, connection=ctx.connection)
    beta = GAITS[params.gait].duty_factor
    s = rec.summary
    episode = EpisodeRow(
        gait=params.gait,
        step_length_m=params.step_length_m,
        period_s=params.period_s,
        n_cycles=params.n_cycles,
        fault=params.faults,
        duty_factor=beta,
        forward_speed_m_s=s["forward_speed_m_s"],
        forward_m=s["forward_m"],
        lateral_drift_m=s["lateral_drift_m"],
        yaw_change_rad=s["yaw_change_rad"],
        max_tilt_rad=s["max_tilt_rad"],
        mean_tilt_rad=s["mean_tilt_rad"],
        mean_height_m=s["mean_height_m"],
        support_fraction=s["support_fraction"],
        fallen=bool(s["fell"]),
        duration_s=s["duration_s"],
        predicted_speed_printed_m_s=predicted_speed(params.step_length_m, params.period_s, beta, "printed"),
        predicted_speed_text_m_s=predicted_speed(params.step_length_m, params.period_s, beta, "text"),
        planned_max_joint_speed_rad_s=s["planned_max_joint_speed_rad_s"],
        start_x_m=xy[0],
        start_y_m=xy[1],
        start_yaw_rad=yaw,
    )
    every = max(1, int(round(params.log_period_s / float(rec.t_s[1] - rec.t_s[0])))) if rec.t_s.size > 1 else 1
    idx = np.arange(0, rec.t_s.size, every)
    steps = {"time_s": np.round(rec.t_s[idx], 9), "phase": np.round(np.mod(rec.t_s[idx] / params.period_s, 1.0), 9)}
    for k, name in enumerate(("x_m", "y_m", "z_m", "roll_rad", "pitch_rad", "yaw_rad")):
        steps[name] = rec.trunk_pose[idx, k]
    for leg in range(6):
        for j in range(3):
            steps[f"q{leg + 1}{j + 1}_rad"] = rec.q[idx, leg, j]
            steps[f"q{leg + 1}{j + 1}_target_rad"] = rec.q_target[idx, leg, j]
    for leg in range(6):
        steps[f"contact_{leg + 1}"] = rec.contacts[idx, leg]
    steps["supported"] = rec.supported[idx]
    steps["com_x_m"], steps["com_y_m"] = rec.com[idx, 0], rec.com[idx, 1]
    steps_df = pd.DataFrame(steps)
    steps_df.insert(0, "gait", episode.gait)
    steps_df.insert(0, "fault", episode.fault)
    ctx.progress(1)
    return UnitOutput(tables={"episodes": table([episode], EpisodeRow), "steps": steps_df})
