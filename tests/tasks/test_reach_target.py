"""Reach-target task: tables and columns, determinism given the seed, success near the candle, param checks."""

import math

import numpy as np
import pytest
from pydantic import ValidationError

from legbots_cli.config.arena import load_arena
from legbots_cli.contracts import Unit, UnitContext, table
from legbots_cli.sim.world import World, WorldSettings
from legbots_cli.tasks import reach_target as rt
from tests.helpers import written

EPISODE_COLUMNS = {
    "experiment",
    "unit_id",
    "replicate",
    "seed",
    "home",
    "coordinator",
    "success",
    "time_to_target_s",
    "path_length_m",
    "collisions",
    "min_clearance_m",
    "mean_abs_turn_rate_rad_s",
    "mean_speed_m_s",
    "final_distance_m",
}
STEP_COLUMNS = {
    "unit_id",
    "time_s",
    "x_m",
    "y_m",
    "yaw_rad",
    "us_left_cm",
    "us_right_cm",
    "light_left",
    "light_right",
    "behavior",
    "wheel_left_cmd",
    "wheel_right_cmd",
    "w_avoid",
    "w_seek",
}


def _run(seed: int, **kw):
    p = rt.Params(**kw)
    u = Unit("t", f"u{seed}", 0, 0, seed, {"coordinator": p.coordinator}, p)
    return written(u, rt.run(u, UnitContext(rng=np.random.default_rng(seed))))


@pytest.mark.parametrize("coordinator", ["subsumption", "motor_schema"])
def test_near_candle_episode_succeeds_with_complete_tables(coordinator: str) -> None:
    out = _run(3, arena="target_vs_obstacle", coordinator=coordinator, timeout_s=15.0)
    ep, steps = out.tables["episodes"], out.tables["steps"]
    assert EPISODE_COLUMNS <= set(ep.columns) and STEP_COLUMNS <= set(steps.columns)
    e = ep.iloc[0]
    assert bool(e["success"]) and 0 < e["time_to_target_s"] <= 15.0
    candle = load_arena("target_vs_obstacle").candle
    assert e["final_distance_m"] == pytest.approx(
        math.hypot(steps["x_m"].iloc[-1] - candle.x_m, steps["y_m"].iloc[-1] - candle.y_m), abs=0.02
    )
    assert e["final_distance_m"] < 0.45  # "very near" the candle
    assert steps["behavior"].iloc[-1] == "stop"
    assert e["path_length_m"] > 0.2 and steps["time_s"].is_monotonic_increasing


def test_same_seed_same_tables_and_other_seed_differs() -> None:
    a = _run(5, arena="simple", home="home_left", timeout_s=4.0)
    b = _run(5, arena="simple", home="home_left", timeout_s=4.0)
    c = _run(6, arena="simple", home="home_left", timeout_s=4.0)
    for name in ("episodes", "steps"):
        assert a.tables[name].equals(b.tables[name])
    assert not a.tables["steps"][["x_m", "y_m"]].equals(c.tables["steps"][["x_m", "y_m"]])


def test_timeout_gives_nan_time_and_no_success() -> None:
    e = _run(1, arena="complete", home="home2", timeout_s=1.0).tables["episodes"].iloc[0]
    assert not e["success"] and math.isnan(e["time_to_target_s"]) and e["duration_s"] == pytest.approx(1.0)


def test_params_reject_unknown_home_and_inconsistent_thresholds() -> None:
    with pytest.raises(ValidationError, match="unknown home"):
        rt.Params(arena="complete", home="home9")
    with pytest.raises(ValidationError):
        rt.Params(us_near_cm=10.0, us_very_near_cm=20.0)
    with pytest.raises(ValidationError):
        rt.Params(not_a_knob=1)


@pytest.mark.parametrize("seed", [0, 1, 2, 3])
def test_motor_schema_keeps_off_the_box_between_robot_and_candle(seed: int) -> None:
    """Fig. 13 scene: a box ahead (front-right) and the candle visible beyond it.  Arkin's unbounded avoid vector
    inside the safety margin dominates the pull of the candle: whenever a sensor reads the box inside it, avoid
    drives, and the robot reaches the candle.  (Issue 30: with subsumption's wander as the wander vector, seed 2's
    robot brushes the box corner with its left flank while passing it, outside both ultrasonic cones, so "never
    touches" is not what the sensors can promise; a head-on approach stays off the box.)"""
    p = rt.Params()
    out = _run(seed, arena="target_vs_obstacle", coordinator="motor_schema", timeout_s=20.0)
    e, steps = out.tables["episodes"].iloc[0], out.tables["steps"]
    assert steps["light_right"].iloc[0] > p.light_near  # the candle is in sight from the start
    nearest = steps[["us_left_cm", "us_right_cm"]].min(axis=1)
    inside = steps[(nearest > 0) & (nearest <= p.us_very_near_cm) & (steps["behavior"] != "stop")]
    assert (inside["behavior"] == "avoid").all() and (inside["w_avoid"] == np.inf).all()
    assert bool(e["success"])


@pytest.mark.parametrize("coordinator", ["subsumption", "motor_schema"])
def test_an_episode_is_reset_then_one_step_per_control_step_as_run_does(coordinator: str) -> None:
    """reset, `step` until it says done, finish: one call per control step and the rows `run` writes for the seed."""
    p = rt.Params(coordinator=coordinator, timeout_s=4.0)
    rng = np.random.default_rng(5)
    world = World(WorldSettings(dt_s=p.dt_s))
    try:
        st = rt.reset(world, p, load_arena(p.arena), rng)
        n = 1
        while not rt.step(st, rng):
            assert st.k == n and not st.done
            n += 1
        episode = rt.finish(st)
    finally:
        world.close()
    assert st.done and rt.step(st, rng) and st.k + 1 == n and round(episode.target_seen_frac * n) == st.seen
    out = rt.run(Unit("t", "u", 0, 0, 5, {}, p), UnitContext(rng=np.random.default_rng(5)))
    assert out.tables["episodes"].equals(table([episode], rt.EpisodeRow))
    assert out.tables["steps"].equals(table(st.rows, rt.StepRow))


def test_no_paper_experiment_uses_the_noise_schema_and_the_variant_still_runs() -> None:
    """Issue 30: motor schema's wander is subsumption's wander in every paper file; `wander: noise` is a labelled
    variant that still runs (and draws its own directions, so it moves differently)."""
    import yaml

    from legbots_cli.config.paths import data_dir

    for f in sorted(data_dir("experiments").glob("*.yaml")):
        doc = yaml.safe_load(f.read_text())
        values = [(doc.get("params") or {}).get("wander")] + list((doc.get("grid") or {}).get("wander") or [])
        assert "noise" not in values, f"{f.name} uses the noise schema"
    a = _run(3, arena="simple", home="home_left", coordinator="motor_schema", timeout_s=3.0)
    b = _run(3, arena="simple", home="home_left", coordinator="motor_schema", timeout_s=3.0, wander="noise")
    assert not a.tables["steps"][["x_m", "y_m"]].equals(b.tables["steps"][["x_m", "y_m"]])
