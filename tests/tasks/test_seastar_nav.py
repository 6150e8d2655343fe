"""Sea-star navigation task: a seeded short episode on the walking robot, determinism, moving light, wander mode."""

from __future__ import annotations

import io

import numpy as np
import pytest

from legbots_cli.config.arena import load_arena
from legbots_cli.contracts import Unit, UnitContext
from legbots_cli.sim.light_path import light_position
from legbots_cli.tasks import seastar_nav as nav


def _run(**kw: object) -> tuple:
    p = nav.Params(**{"n_episodes": 1, "timeout_s": 4.0, **kw})
    unit = Unit("seastar_test", "u0", 0, 0, 5, {}, p)
    out = nav.run(unit, UnitContext(rng=np.random.default_rng(5)))
    return out.tables["episodes"], out.tables["steps"], out.blobs


def test_short_seeded_episode_walks_learns_and_repeats_bit_for_bit() -> None:
    eps, steps, blobs = _run()
    assert len(eps) == 1 and len(steps) == 4  # 4 s at one FQL iteration per 1 s
    e = eps.iloc[0]
    assert e["finish"] in ("timeout", "target", "fallen")
    assert e["min_feet_on_ground"] >= 3 and not bool(e["success"])
    assert e["path_length_m"] > 0.02  # it walked (by its legs: the robot's own contract)
    assert set(steps["reward_avoid"]) <= {-1.0, 0.0, 1.0} and set(steps["reward_search"]) <= {-1.0, 0.0, 1.0}
    assert int(e["updates_avoid"]) == int(steps["learned_avoid"].sum())
    assert np.allclose(steps[["w_stop", "w_avoid", "w_search", "w_wander"]].sum(axis=1) > 0, True)
    assert {"q_final_avoid.npy", "q_final_search.npy"} <= set(blobs)
    eps2, steps2, blobs2 = _run()
    assert eps.equals(eps2) and steps.equals(steps2)
    assert blobs == blobs2


def test_competitive_gives_one_behaviour_everything() -> None:
    _, steps, _ = _run(coordinator="competitive")
    w = steps[["w_stop", "w_avoid", "w_search", "w_wander"]].to_numpy()
    assert np.all(np.isin(w, [0.0, 1.0])) and np.all(w.sum(axis=1) == 1.0)


def test_monolithic_is_one_learner_over_five_inputs_rewarded_with_both_equations() -> None:
    eps, steps, blobs = _run(coordinator="monolithic", home="home2", wander_when="always")
    assert set(blobs) == {"q_final_fql.npy"}
    q = np.load(io.BytesIO(blobs["q_final_fql.npy"]), allow_pickle=False)
    assert q.shape == (3**5, 14)  # 243 rules x the union of the 5 OA and 10 TS actions (move_forward once)
    assert (steps["w_avoid"] == 0).all() and (steps["w_search"] == 0).all()
    # like-for-like (issue 20): active as far as either behaviour would be, over wander in the same node hierarchy
    act = np.maximum(steps["a_avoid"], steps["a_search"])
    assert np.allclose(steps["w_fql"], act) and (act > 0).any()
    assert np.allclose(steps["w_wander"], 1.0 - act) and set(steps["behavior"]) <= {"fql", "wander", "escape"}
    idle = _run(coordinator="monolithic", home="home2")[1]  # wander_when: idle, only where the learner is inactive
    act = np.maximum(idle["a_avoid"], idle["a_search"])
    assert (act > 0).all() and (idle["w_wander"] == 0.0).all() and np.allclose(idle["w_fql"], 1.0)
    e = eps.iloc[0]
    assert int(e["updates_fql"]) == int(steps["learned_fql"].sum()) > 0
    assert int(e["updates_avoid"]) == 0 and int(e["updates_search"]) == 0
    # the episode's rewards are the same two measures as for the other arms
    assert e["reward"] == steps["reward_avoid"].sum() + steps["reward_search"].sum()
    with pytest.raises(ValueError, match="monolithic needs a light"):
        nav.Params(coordinator="monolithic", light="none")


def test_wander_mode_has_no_search_and_moving_light_moves() -> None:
    eps, steps, blobs = _run(light="none")
    assert "q_final_search.npy" not in blobs and (steps["w_search"] == 0).all()
    assert np.isnan(eps["reward_search"].iloc[0])
    assert eps["reward"].iloc[0] == eps["reward_avoid"].iloc[0] == steps["reward_avoid"].sum()  # eq. (8) only
    _, steps_m, _ = _run(light="moving", timeout_s=3.0)
    arena = load_arena("cluttered")
    assert arena.light_path is not None
    # before start_s the light sits at the candle; the path is scripted, so the positions are known in advance
    assert (steps_m["light_x_m"] == arena.candle.x_m).all()
    x, y = light_position(arena, arena.light_path.start_s + 20.0)
    assert (x, y) != (arena.candle.x_m, arena.candle.y_m)


def test_light_path_known_points() -> None:
    arena = load_arena("cluttered")
    lp = arena.light_path
    assert lp is not None
    c = (arena.candle.x_m, arena.candle.y_m)
    assert light_position(arena, 0.0) == c
    w0 = (lp.waypoints[0].x_m, lp.waypoints[0].y_m)
    d0 = float(np.hypot(w0[0] - c[0], w0[1] - c[1]))
    assert light_position(arena, lp.start_s + d0 / lp.speed_m_s) == pytest.approx(w0)
    half = light_position(arena, lp.start_s + 0.5 * d0 / lp.speed_m_s)
    assert half == pytest.approx(((c[0] + w0[0]) / 2, (c[1] + w0[1]) / 2))


def test_bad_params_are_rejected() -> None:
    with pytest.raises(ValueError):
        nav.Params(ir_on=500.0, ir_full=400.0)
    with pytest.raises(ValueError):
        nav.Params(coordinator="motor_schema")
    with pytest.raises(ValueError, match="unknown home"):
        nav.Params(home="home9")
    with pytest.raises(ValueError, match="light_path"):
        nav.Params(arena="complete", home="home1", light="moving")


def test_stall_rule_runs_a_scripted_escape_nobody_learns_from() -> None:
    """Home3 faces box_mid; with a window of one iteration and 1 m as 'little displacement' the robot counts as
    stuck as soon as an IR reads above d_k, backs off at full speed for escape_iterations, and no FQL update follows."""
    kw = {"home": "home3", "timeout_s": 9.6, "stall_iterations": 1, "stall_min_m": 1.0, "d_k": 100.0}
    eps, steps, _ = _run(**kw)
    esc = steps[steps["behavior"] == "escape"]
    n_esc = int(eps.iloc[0]["escapes"])
    assert n_esc >= 1 and n_esc <= len(esc) <= 3 * n_esc  # the last escape may be cut off by the timeout
    assert (esc["forward_cmd"] == -1.0).all() and (esc["turn_cmd"].abs() == 1.0).all()
    assert not esc["learned_avoid"].any() and not esc["learned_search"].any()
    off = _run(**{**kw, "stall_iterations": 0})[1]
    assert "escape" not in set(off["behavior"])  # stall_iterations 0 switches the rule off


def test_arrival_is_the_body_within_the_stated_radius_and_per_step_feet() -> None:
    """Registration 1's floor cue (stop_on: floor): stop fires with the body centre within arrive_radius_m of the
    lamp (checked at every sensor sample); from a home 0.36 m from the lamp, facing it, the robot walks in and stops
    inside 0.3 m; feet are the per-step minimum."""
    arena = load_arena("cluttered")
    c = arena.candle
    near = arena.homes["home2"].model_copy(update={"x_m": c.x_m - 0.36, "y_m": c.y_m, "heading_rad": 0.0})
    arena = arena.model_copy(update={"homes": {**arena.homes, "home2": near}})
    p = nav.Params(
        home="home2",
        n_episodes=1,
        timeout_s=30.0,
        epsilon=0.0,
        pose_jitter_xy_m=0.0,
        stop_on="floor",
        stop_value="zero",
    )
    unit = Unit("seastar_test", "u0", 0, 0, 5, {}, p)
    from legbots_cli.sim.world import World, WorldSettings

    with World(WorldSettings(dt_s=p.dt_s)) as w:
        row, steps = nav.run_episode(unit, 1, p, arena, w, nav.make_behaviors(p), np.random.default_rng(3))
    assert row["success"] and row["finish"] == "target"
    assert row["final_distance_m"] <= 0.3 < 0.36
    s = steps[-1]
    assert s["min_feet_on_ground"] <= s["feet_on_ground"] and row["min_feet_on_ground"] >= 3
    assert all(x["below3_s"] == 0.0 for x in steps)


def test_light_cue_stops_at_the_first_very_near_reading_and_bootstraps_on_the_held_stop() -> None:
    """Stop's light cue (issue 33): the episode ends at the first sample whose largest light reading reaches
    light_high, no earlier iteration read that much, and TS-FQL's last update used r + gamma r_stop / (1 - gamma)."""
    arena = load_arena("cluttered")
    c = arena.candle
    near = arena.homes["home2"].model_copy(update={"x_m": c.x_m - 1.0, "y_m": c.y_m, "heading_rad": 0.0})
    arena = arena.model_copy(update={"homes": {**arena.homes, "home2": near}})
    fwd = [{"name": "move_forward", "forward": 1.0, "lateral": 0.0, "turn": 0.0}]  # one action each: walk ahead
    p = nav.Params(
        home="home2", n_episodes=1, timeout_s=30.0, pose_jitter_xy_m=0.0, alpha=1.0, oa_actions=fwd, ts_actions=fwd
    )
    unit = Unit("seastar_test", "u0", 0, 0, 5, {}, p)
    from legbots_cli.sim.world import World, WorldSettings

    fql = nav.make_behaviors(p)
    with World(WorldSettings(dt_s=p.dt_s)) as w:
        row, steps = nav.run_episode(unit, 1, p, arena, w, fql, np.random.default_rng(3))
    assert row["success"] and row["finish"] == "target"
    assert steps[-1]["d_s_light"] >= p.light_high > max(s["d_s_light"] for s in steps[:-1])
    assert 0.6 < row["final_distance_m"] < 1.0  # 'very near' is about 0.85 m from this lamp, facing it
    last = steps[-1]
    assert last["learned_search"] and last["reward_search"] == 1.0
    # alpha 1, share c: q moved by c phi (r + gamma V_stop - Q), V_stop = 1 / (1 - 0.9) = 10: above 1 only because
    # of the held stop (with stop_value: zero the target would be r + 0 = 1)
    assert fql["search"].system.learner.q.max() > 1.0
