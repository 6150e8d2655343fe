"""The sea-star reports' physics sentence (report/seastar_physics.py): known answers, the study's kept setting."""

from __future__ import annotations

from pathlib import Path

import pandas as pd

from legbots_cli.report.seastar_physics import CONTROL_STEPS, Kept, fmt_dt, kept_setting, physics_setting


def test_the_servo_rate_it_states_is_the_robots() -> None:
    from legbots_cli.robots.seastar import robot

    assert robot.CONTROL_STEPS == CONTROL_STEPS


def test_time_steps_read_as_fractions_of_a_second() -> None:
    assert fmt_dt(1.0 / 240.0) == "1/240 s" and fmt_dt(1.0 / 120.0) == "1/120 s" and fmt_dt(0.003) == "3 ms"


def _csv(tmp_path: Path, rows: list[dict]) -> Path:
    path = tmp_path / "seastar_physics.csv"
    pd.DataFrame(rows).to_csv(path, index=False)
    return path


def test_kept_setting_is_read_from_the_study_table(tmp_path: Path) -> None:
    rows = [
        {"role": "current", "dt_s": 1 / 240, "solver_iterations": 50, "criterion": "hand_time", "kept": False},
        {"role": "candidate", "dt_s": 1 / 120, "solver_iterations": 20, "criterion": "hand_time", "kept": True},
        {"role": "candidate", "dt_s": 1 / 120, "solver_iterations": 20, "criterion": "falls", "kept": True},
        {"role": "diagnosis", "dt_s": 1 / 120, "solver_iterations": 10, "criterion": "walk", "kept": None},
    ]
    assert kept_setting(_csv(tmp_path, rows)) == Kept(1 / 120, 20, "candidate")
    criteria_only = [{k: v for k, v in r.items() if k != "kept"} for r in rows]  # committed before the study ran
    assert kept_setting(_csv(tmp_path, criteria_only)) is None
    assert kept_setting(tmp_path / "absent.csv") is None


def test_the_sentence_states_the_runs_setting_and_the_studys() -> None:
    same = physics_setting(1 / 240, 50, Kept(1 / 240, 50, "current"))
    assert same.startswith("Physics: PyBullet time step 1/240 s, 50 constraint-solver iterations per step")
    assert "every 4 steps (60 Hz)" in same and "reports/bench/seastar_physics.csv" in same
    assert same.endswith("which kept 1/240 s and 50 iterations (this run's setting).")
    other = physics_setting(1 / 240, 50, Kept(1 / 120, 20, "candidate"))
    assert other.endswith("which kept 1/120 s and 20 iterations (not this run's setting).")
    assert "every 4 steps (30 Hz)" in physics_setting(1 / 120, 20, None)
    assert physics_setting(1 / 240, 50, None).endswith("its table has no kept setting here.")
    ref = physics_setting(1 / 240, 50, Kept(1 / 480, 100, "reference"))
    assert ref.endswith(
        "no coarser setting passed all its criteria, so it kept its reference, 1/480 s and 100 "
        "iterations (not this run's setting)."
    )
