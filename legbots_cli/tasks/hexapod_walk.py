"""Hexapod walking task (thesis 003 §3.3): tripod or wave gait on flat ground, optionally with a faulty leg; one
walking episode per unit, measured against the speed of eq. (1.1)."""

from __future__ import annotations

import re
from typing import Literal

import numpy as np
import pandas as pd
from pydantic import Field, field_validator

from legbots_cli.robots.hexapod.gait import GAITS, predicted_speed
from legbots_cli.robots.hexapod.walk import WalkSpec, walk
from legbots_cli.sim.world import WorldSettings
from legbots_cli.tasks.base import TaskParams, Unit, UnitContext, UnitOutput

_FAULT = re.compile(r"^leg([1-6])_(locked|limp)$")


def parse_faults(text: str) -> tuple[tuple[int, str], ...]:
    """'none' -> (); 'leg2_limp' or 'leg2_limp+leg5_locked' -> ((2, 'limp'), (5, 'locked'))."""
    if text.strip() in ("", "none"):
        return ()
    out = []
    for part in text.split("+"):
        m = _FAULT.match(part.strip())
        if not m:
            raise ValueError(f"fault {part!r} is not 'none' or leg<1-6>_<locked|limp>")
        out.append((int(m.group(1)), m.group(2)))
    legs = [leg for leg, _ in out]
    if len(set(legs)) != len(legs):
        raise ValueError(f"a leg is named twice in faults {text!r}")
    return tuple(sorted(out))


class Params(TaskParams):
    """Knobs of one walking episode; defaults are plausible values where the thesis is silent (see the report)."""

    gait: Literal["tripod", "wave"] = "tripod"
    step_length_m: float = Field(default=0.08, gt=0.0, le=0.12)  # foot stroke relative to the trunk (Table 5.1: 0.08)
    period_s: float = Field(default=2.0, gt=0.1, le=60.0)  # gait cycle time T, s
    n_cycles: int = Field(default=3, ge=1, le=100)
    swing_height_m: float = Field(default=0.03, ge=0.0, le=0.06)  # h of eq. (3.23); thesis silent
    faults: str = "none"  # 'none' or e.g. 'leg2_limp', 'leg1_locked', 'leg2_limp+leg5_locked'
    settle_s: float = Field(default=0.5, ge=0.0, le=10.0)  # standing time before walking, s
    jitter_xy_m: float = Field(default=0.005, ge=0.0, le=0.1)  # uniform +- start position jitter, m
    jitter_yaw_rad: float = Field(default=0.035, ge=0.0, le=0.5)  # uniform +- start heading jitter, rad
    jitter_q_rad: float = Field(default=0.01, ge=0.0, le=0.1)  # uniform +- jitter of the standing joint angles, rad
    dt_s: float = Field(default=1.0 / 240.0, gt=0.0, le=0.01)  # physics time step, s
    log_period_s: float = Field(default=0.05, gt=0.0, le=10.0)  # thinning of the steps table, s

    @field_validator("faults")
    @classmethod
    def _faults(cls, v: str) -> str:
        parse_faults(v)
        return v


def episodes(params: Params) -> int:
    """One episode per unit."""
    return 1


def run(unit: Unit, ctx: UnitContext) -> UnitOutput:
    """Stand, walk n_cycles of the gait open-loop, and return the episodes and (thinned) steps tables."""
    params: Params = unit.params  # type: ignore[assignment]
    rng = ctx.rng
    xy = tuple(float(v) for v in rng.uniform(-params.jitter_xy_m, params.jitter_xy_m, size=2))
    yaw = float(rng.uniform(-params.jitter_yaw_rad, params.jitter_yaw_rad))
    qj = tuple(float(v) for v in rng.uniform(-params.jitter_q_rad, params.jitter_q_rad, size=18))
    spec = WalkSpec(gait=params.gait, step_length_m=params.step_length_m, period_s=params.period_s,
                    n_cycles=params.n_cycles, swing_height_m=params.swing_height_m,
                    faults=parse_faults(params.faults), settle_s=params.settle_s, xy0_m=xy, yaw0_rad=yaw,
                    q_jitter_rad=qj)
    rec = walk(spec, settings=WorldSettings(dt_s=params.dt_s), on_step=ctx.on_step)
    beta = GAITS[params.gait].duty_factor
    base = {"experiment": unit.experiment, "unit_id": unit.unit_id, "replicate": unit.replicate, "seed": unit.seed}
    for key, value in unit.condition.items():
        base[str(key)] = value if np.isscalar(value) else str(value)
    s = rec.summary
    episode = dict(base)
    episode.update({
        "gait": params.gait, "step_length_m": params.step_length_m, "period_s": params.period_s,
        "n_cycles": params.n_cycles, "fault": params.faults, "duty_factor": beta,
        "forward_speed_m_s": s["forward_speed_m_s"], "forward_m": s["forward_m"],
        "lateral_drift_m": s["lateral_drift_m"], "yaw_change_rad": s["yaw_change_rad"],
        "max_tilt_rad": s["max_tilt_rad"], "mean_tilt_rad": s["mean_tilt_rad"], "mean_height_m": s["mean_height_m"],
        "support_fraction": s["support_fraction"], "fell": s["fell"], "duration_s": s["duration_s"],
        "predicted_speed_printed_m_s": predicted_speed(params.step_length_m, params.period_s, beta, "printed"),
        "predicted_speed_text_m_s": predicted_speed(params.step_length_m, params.period_s, beta, "text"),
        "planned_max_joint_speed_rad_s": s["planned_max_joint_speed_rad_s"],
        "start_x_m": xy[0], "start_y_m": xy[1], "start_yaw_rad": yaw,
    })
    every = max(1, int(round(params.log_period_s / float(rec.t_s[1] - rec.t_s[0])))) if rec.t_s.size > 1 else 1
    idx = np.arange(0, rec.t_s.size, every)
    steps = {"unit_id": np.full(idx.size, unit.unit_id), "t_s": np.round(rec.t_s[idx], 9),
             "phase": np.round(np.mod(rec.t_s[idx] / params.period_s, 1.0), 9)}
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
    for key in ("gait", "fault"):
        steps_df.insert(1, key, episode[key])
    ctx.progress(1)
    return UnitOutput(tables={"episodes": pd.DataFrame([episode]), "steps": steps_df})
