"""The seastar_walk task: a seeded short walk by the legs, its tables, determinism, and the gait report."""

from pathlib import Path

import numpy as np
import pytest
from pydantic import ValidationError

from legbots_cli.contracts import Unit, UnitContext
from legbots_cli.execution.runner import run_experiment
from legbots_cli.registry import load_task, tasks
from legbots_cli.report.seastar_gait import build, geometry_assumptions
from legbots_cli.results.run import RunData
from legbots_cli.tasks import seastar_walk as sw

ROOT = Path(__file__).resolve().parents[2]


def _unit(params: sw.Params, seed: int = 21) -> Unit:
    return Unit("seastar_gait", "u-test", 0, 0, seed, {"motion": params.motion}, params)


def test_registered_and_params_validate():
    assert load_task("seastar_walk").run is sw.run
    assert tasks()["seastar_walk"].reporter == "legbots_cli.report.seastar_gait"
    for bad in ({"motion": "gallop"}, {"magnitude": 0.0}, {"magnitude": 1.5}, {"n_cycles": 0}, {"colour": 1}):
        with pytest.raises(ValidationError):
            sw.Params(**bad)
    assert sw.episodes(sw.Params()) == 1


def test_seeded_short_walk_moves_forward_on_three_feet_and_is_deterministic():
    p = sw.Params(motion="forward", n_cycles=3, settle_s=0.3)
    out = sw.run(_unit(p), UnitContext(rng=np.random.default_rng(21)))
    eps, steps = out.tables["episodes"], out.tables["steps"]
    e = eps.iloc[0]
    assert e.speed_m_s > 0.7 * e.commanded_speed_m_s  # moves > 70 % of the planned distance per cycle
    assert e.distance_m > 0.5 * e.commanded_speed_m_s * e.duration_s
    assert e.min_feet_on_ground >= 3 and steps.feet_on_ground.min() >= 3
    assert not e.fallen and e.com_in_support_share > 0.99
    assert e.gait_count_formula == 362880
    for col in (
        "episode",
        "step",
        "time_s",
        "x_m",
        "y_m",
        "yaw_rad",
        "feet_on_ground",
        "com_in_support",
        "fallen",
        "contact_FC",
        "contact_FL",
    ):
        assert col in steps.columns, col
    again = sw.run(_unit(p), UnitContext(rng=np.random.default_rng(21)))
    assert eps.equals(again.tables["episodes"]) and steps.equals(again.tables["steps"])
    other = sw.run(_unit(p, 22), UnitContext(rng=np.random.default_rng(22)))
    assert other.tables["episodes"].start_yaw_rad.iloc[0] != e.start_yaw_rad  # start jitter from the seed


def test_gait_report_from_a_tiny_run(tmp_path: Path):
    outcome = run_experiment(
        ROOT / "experiments" / "seastar_gait.yaml",
        tmp_path / "runs",
        profile="quick",
        replicates=1,
        overrides=["motion=[forward,rotate_left]", "n_cycles=2"],
    )
    run = RunData(outcome.path)
    steps = run.table("steps")
    assert {"experiment", "unit_id", "seed", "replicate", "motion", "feet_on_ground"} <= set(steps.columns)
    out = tmp_path / "rep"
    out.mkdir()
    sec = build(run, out)
    for png in ("gait_schedule.png", "gait_diagram.png", "feet_on_ground.png", "speed_vs_command.png"):
        assert (out / png).is_file() and f"]({png})" in sec.markdown
    assert "362880" in sec.markdown and "min feet on ground" in sec.markdown
    assert sec.findings[0].held is True  # >= 3 feet on the ground at every servo update
    assert all(f.held is not None for f in sec.findings)
    assert len(geometry_assumptions()) >= 20 and set(geometry_assumptions()) <= set(sec.assumptions)
    physics = [a for a in sec.assumptions if a.startswith("Physics: PyBullet time step 1/240 s, 50 ")]
    assert len(physics) == 1 and "reports/bench/seastar_physics.csv" in physics[0]  # issue 32
