"""Convergence study of the sea-star's physics settings (issue 23): time step x solver iterations against a fine
reference, on what the walking results depend on, with the cost of each setting.

Method (as `bench/gait_physics.py` for the hexapod): the same seeded walking units (experiments/seastar_gait.yaml's
motions, magnitude 1, start jitter from the unit's seed) are run by the task itself (`tasks/seastar_walk`) under each
setting; each unit is paired with the reference's unit of the same seed. Per setting:
- agreement: |forward, lateral speed - reference| (m/s) and |turn rate - reference| (rad/s) per pair, as a share of the
  planned speed or turn rate of a command of 1; feet on the ground (the minimum must stay >= 3 where the reference's
  does, the mean within 0.25 feet); the same falls; peak tilt within 0.02 rad;
- cost: CPU seconds per simulated second of walking (this process's CPU time: what one core costs, whatever else
  runs on the machine) and the real-time factor it gives.

The IR and light readings are a deterministic function of the pose (ray casts against fixed bodies, the sensor
models of `sim/ir.py`), so they agree where the walked poses do; a navigation episode's outcome in the cluttered
arena is chaotic in the last digits (as a learned gait is) and needs a distribution over seeds, not a pairing: it is
not part of this study. The criterion is stated before any setting is run: every pair within 5 % of the planned
speed and turn rate, minimum feet >= 3 kept, no new fall, tilt within 0.02 rad.
"""

from __future__ import annotations

import time

import numpy as np
import pandas as pd

from legbots_cli.config.experiment import load_experiment
from legbots_cli.config.paths import data_dir
from legbots_cli.contracts import UnitContext
from legbots_cli.execution.units import expand_units
from legbots_cli.registry import load_task
from legbots_cli.robots.seastar.gait import max_speed_m_s, max_turn_rad_s
from legbots_cli.robots.seastar.geometry import load_geometry

# (role, dt_s, solver iterations): the reference, today's setting, then coarser ones
SETTINGS: tuple[tuple[str, float, int], ...] = (
    ("reference", 1.0 / 480.0, 100),
    ("current", 1.0 / 240.0, 50),
    ("candidate", 1.0 / 240.0, 20),
    ("candidate", 1.0 / 160.0, 50),
    ("candidate", 1.0 / 160.0, 20),
    ("candidate", 1.0 / 120.0, 50),
    ("candidate", 1.0 / 120.0, 20),
    ("candidate", 1.0 / 120.0, 10),
)
MOTIONS: tuple[str, ...] = ("forward", "shift_left", "rotate_left", "arc_left")
SPEED_TOL: float = 0.05  # share of the planned speed / turn rate of a command of 1
MEAN_FEET_TOL: float = 0.25  # feet
TILT_TOL_RAD: float = 0.02
CRITERION = "speed and turn within 5 % of planned max, min feet >= 3 kept, no new fall, tilt within 0.02 rad"


def _walks(dt_s: float, iterations: int, replicates: int, n_cycles: int) -> tuple[pd.DataFrame, float, float]:
    """The episodes table of the seeded walking units under one setting, its CPU seconds and simulated seconds."""
    exp = load_experiment(
        data_dir("experiments") / "seastar_gait.yaml",
        profile="paper",
        overrides=[
            f"motion={list(MOTIONS)}".replace("'", ""),
            "magnitude=[1.0]",
            f"dt_s={dt_s!r}",
            f"solver_iterations={iterations}",
            f"n_cycles={n_cycles}",
        ],
        replicates=replicates,
    )
    task = load_task(exp.task)
    frames, cpu = [], 0.0
    for u in expand_units(exp):
        c0 = time.process_time()
        out = task.run(u, UnitContext(rng=np.random.default_rng(u.seed)))
        cpu += time.process_time() - c0
        frames.append(out.tables["episodes"].assign(unit_index=u.index))
    eps = pd.concat(frames, ignore_index=True)
    return eps, cpu, float(eps["duration_s"].sum())


def _agreement(eps: pd.DataFrame, ref: pd.DataFrame, v_max: float, w_max: float) -> dict[str, float | bool]:
    """Per-pair errors against the reference's unit of the same seed, and whether the criterion holds."""
    a, b = eps.set_index("unit_index").sort_index(), ref.set_index("unit_index").sort_index()
    dv = np.maximum(
        (a["forward_speed_m_s"] - b["forward_speed_m_s"]).abs(), (a["lateral_speed_m_s"] - b["lateral_speed_m_s"]).abs()
    )
    dw = (a["turn_rate_rad_s"] - b["turn_rate_rad_s"]).abs()
    dv, dw = dv.fillna(np.inf), dw.fillna(np.inf)  # a speed that could not be measured agrees with nothing
    feet_kept = ~((b["min_feet_on_ground"] >= 3) & (a["min_feet_on_ground"] < 3))
    mean_feet = (a["mean_feet_on_ground"] - b["mean_feet_on_ground"]).abs()
    new_fall = a["fallen"].astype(bool) & ~b["fallen"].astype(bool)
    tilt = (a["max_tilt_rad"] - b["max_tilt_rad"]).abs()
    row: dict[str, float | bool] = {
        "speed_err_max_share": float(dv.max() / v_max),
        "speed_err_median_share": float(dv.median() / v_max),
        "turn_err_max_share": float(dw.max() / w_max),
        "min_feet_kept": bool(feet_kept.all()),
        "mean_feet_err_max": float(mean_feet.max()),
        "new_falls": int(new_fall.sum()),
        "tilt_err_max_rad": float(tilt.max()),
    }
    row["passes"] = bool(
        row["speed_err_max_share"] <= SPEED_TOL
        and row["turn_err_max_share"] <= SPEED_TOL
        and row["min_feet_kept"]
        and row["mean_feet_err_max"] <= MEAN_FEET_TOL
        and row["new_falls"] == 0
        and row["tilt_err_max_rad"] <= TILT_TOL_RAD
    )
    return row


def bench_seastar_physics(replicates: int = 3, n_cycles: int = 3) -> pd.DataFrame:
    """One row per setting: its agreement with the reference walking units and its cost (real-time factor)."""
    geom = load_geometry()
    v_max, w_max = max_speed_m_s(geom), max_turn_rad_s(geom)
    ref: pd.DataFrame | None = None
    rows = []
    for role, dt_s, iterations in SETTINGS:
        eps, cpu, sim = _walks(dt_s, iterations, replicates, n_cycles)
        ref = eps if ref is None else ref
        rows.append(
            {
                "role": role,
                "dt_s": dt_s,
                "solver_iterations": iterations,
                "n_units": len(eps),
                **_agreement(eps, ref, v_max, w_max),
                "cpu_s_per_sim_s": round(cpu / sim, 4),
                "real_time_factor_cpu": round(sim / cpu, 1),
                "criterion": CRITERION,
            }
        )
    return pd.DataFrame(rows)
