"""Every sea-star report's physics setting: the run's time step and solver iterations, and the study that chose them.

One sentence, built from the run's own params (`dt_s`, `solver_iterations`; a run made before the knob existed
has the World's 50) and the kept setting of the convergence study (reports/bench/seastar_physics.csv, written by
`legbots bench seastar-physics`, bench/seastar_physics.py): both sea-star reporters (seastar_gait, seastar_nav)
put it among their assumptions.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import pandas as pd

from legbots_cli.config.paths import project_root

STUDY_CSV: str = "reports/bench/seastar_physics.csv"  # the study's table, relative to the project root
STUDY_COMMAND: str = "legbots bench seastar-physics"
CONTROL_STEPS: int = 4  # physics steps per servo update (robots/seastar/robot.py CONTROL_STEPS; a test keeps both)


def fmt_dt(dt_s: float) -> str:
    """A time step as '1/240 s' when 1/dt is a whole number, else in ms."""
    inv = 1.0 / dt_s
    if abs(inv - round(inv)) < 1e-6:
        return f"1/{round(inv)} s"
    return f"{1000.0 * dt_s:.3g} ms"


@dataclass(frozen=True)
class Kept:
    """The study's kept setting and its role there (reference: no candidate passed every criterion)."""

    dt_s: float
    solver_iterations: int
    role: str


def kept_setting(csv: Path | None = None) -> Kept | None:
    """The study's kept setting, or None when the table is missing or has no kept setting (e.g. the criteria
    committed before the study ran)."""
    path = csv if csv is not None else project_root() / STUDY_CSV
    if not path.is_file():
        return None
    df = pd.read_csv(path)
    if "kept" not in df.columns:
        return None
    kept = df[df["kept"].astype(str) == "True"]
    if kept.empty:
        return None
    first = kept.iloc[0]
    return Kept(float(first["dt_s"]), int(first["solver_iterations"]), str(first["role"]))


def physics_setting(dt_s: float, solver_iterations: int, kept: Kept | None) -> str:
    """The report's sentence: the run's physics setting, its servo rate, and the study's kept setting."""
    servo_hz = 1.0 / (CONTROL_STEPS * dt_s)
    ran = (
        f"Physics: PyBullet time step {fmt_dt(dt_s)}, {solver_iterations} constraint-solver iterations per step, "
        f"servo set-points every {CONTROL_STEPS} steps ({servo_hz:.3g} Hz)."
    )
    study = f"The setting is judged by the convergence study {STUDY_CSV} (`{STUDY_COMMAND}`)"
    if kept is None:
        return f"{ran} {study}; its table has no kept setting here."
    same = math.isclose(kept.dt_s, dt_s, rel_tol=1e-9) and kept.solver_iterations == solver_iterations
    which = "this run's setting" if same else "not this run's setting"
    setting = f"{fmt_dt(kept.dt_s)} and {kept.solver_iterations} iterations"
    if kept.role == "reference":
        return (
            f"{ran} {study}: no coarser setting passed all its criteria, so it kept its reference, {setting} ({which})."
        )
    return f"{ran} {study}, which kept {setting} ({which})."
