"""q_navigation task: tables and columns, Q carried over between trials, determinism given the seed, param checks."""

import io
import random

import numpy as np
import pandas as pd
import pytest
from pydantic import ValidationError

from legbots_cli.config.arena import load_arena
from legbots_cli.contracts import Unit, UnitContext
from legbots_cli.sim.world import World, WorldSettings
from legbots_cli.tasks import q_navigation as qn
from tests.helpers import written

LEARNING_COLUMNS = {
    "unit_id",
    "replicate",
    "alpha",
    "trial",
    "iteration",
    "state",
    "action",
    "reward",
    "cumulative_reward",
    "collision",
    "behavior",
}
EPISODE_COLUMNS = {
    "unit_id",
    "replicate",
    "seed",
    "alpha",
    "trial",
    "time_s",
    "success",
    "collisions",
    "total_reward",
    "iterations",
    "control_steps",
    "finish",
}
STEP_COLUMNS = {"unit_id", "trial", "time_s", "x_m", "y_m", "yaw_rad", "us_left_cm", "behavior", "action"}


def _run(seed: int, **kw):
    p = qn.Params(**kw)
    u = Unit("t", f"u{seed}", 0, 2, seed, {"alpha": p.alpha}, p)
    return written(u, qn.run(u, UnitContext(rng=np.random.default_rng(seed))))


@pytest.fixture(scope="module")
def short_run():
    return _run(3, n_trials=3, timeout_s=6.0, alpha=0.7)


def test_tables_have_the_columns_and_one_episode_per_trial(short_run) -> None:
    ep, lr, st = (short_run.tables[k] for k in ("episodes", "learning", "steps"))
    assert (
        EPISODE_COLUMNS <= set(ep.columns) and LEARNING_COLUMNS <= set(lr.columns) and STEP_COLUMNS <= set(st.columns)
    )
    assert list(ep["trial"]) == [1, 2, 3] and (ep["replicate"] == 2).all() and (ep["alpha"] == 0.7).all()
    assert len(lr) > 0 and set(lr["behavior"]) == {"avoid"}
    assert set(lr["state"]) <= {0, 1, 2, 3} and set(lr["reward"]) <= {2.0, -1.0, -2.0}
    # a Fig. 7 layer (the default, the paper's): its own actions only in states 1-3, state 0 handed off
    assert (lr.loc[lr["action"] >= 0, "state"] != 0).all() and (lr.loc[lr["action"] < 0, "state"] == 0).all()
    assert (lr["duration_s"] <= qn.Params().iteration_s + 1e-9).all() and (lr["duration_s"] > 0).all()
    assert (ep["duration_s"] <= 6.0 + 1e-9).all()
    assert set(ep["finish"]) <= {"candle", "goal_line", "timeout", "stalled"}


def test_q_carries_over_between_trials_and_final_table_is_the_blob(short_run) -> None:
    lr = short_run.tables["learning"]
    # the iteration counter and the accumulated reward run on across trials (one robot, one memory)
    assert lr["iteration"].tolist() == list(range(1, len(lr) + 1))
    assert np.allclose(lr["cumulative_reward"], lr["reward"].cumsum())
    assert lr["trial"].is_monotonic_increasing and lr["trial"].nunique() >= 2
    # replaying the logged transitions through a fresh Q-table reproduces the stored final table
    p = qn.Params(n_trials=3, timeout_s=6.0, alpha=0.7)
    stored = np.load(io.BytesIO(short_run.blobs["q_final.npy"]))
    assert np.allclose(stored, _replay(lr, p, reset_each_trial=False))
    # ... and a robot that forgot its table at each trial would end with a different one
    assert not np.allclose(stored, _replay(lr, p, reset_each_trial=True))


def _replay(lr, p, reset_each_trial: bool) -> np.ndarray:
    q = np.zeros((4, len(p.avoid_actions)))
    trial = None
    for r in lr.itertuples():
        if reset_each_trial and r.trial != trial:
            q[:] = 0.0
        trial = r.trial
        target = r.reward + (0.0 if r.terminal else p.gamma * q[r.next_state].max())
        cols = slice(None) if r.action < 0 else r.action  # a hand-off moves the whole row of its state
        q[r.state, cols] += p.alpha * (target - q[r.state, cols])
    return q


FORWARD_ONLY = [{"name": "forward", "v": 0.4, "omega": 0.0}]


@pytest.fixture(scope="module")
def into_the_box():
    """A robot whose only action is forward, from home_centre straight at the simple arena's box (scope alone, not
    the paper's, so that it drives straight in state 0 too instead of wandering: this checks the reward chain)."""
    return _run(5, n_trials=1, timeout_s=6.0, alpha=1.0, avoid_actions=FORWARD_ONLY, scope="alone")


def test_a_bump_yields_a_negative_reward(into_the_box) -> None:
    lr, ep = into_the_box.tables["learning"], into_the_box.tables["episodes"]
    assert int(ep["collisions"].iloc[0]) >= 1 and lr["collision"].any()
    assert (lr.loc[lr["collision"], "reward"] < 0).all()  # the iteration with the bump is punished
    last = lr.iloc[-1]  # pressed against the box until the trial stalls: very near on both sides, never +2
    assert ep["finish"].iloc[0] == "stalled" and last["reward"] == -2.0 and last["next_state"] == 3


def test_penalty_reaches_the_action_that_caused_it_within_two_iterations(into_the_box) -> None:
    """Iteration = action held until the state changes or iteration_s: very near is 1-2 iterations from near, so
    the -2 lands at most one iteration after the first forward taken in "near", and Q(near, forward) turns negative."""
    lr = into_the_box.tables["learning"].reset_index(drop=True)
    first_near = int(np.flatnonzero(lr["state"].to_numpy() != 0)[0])
    first_penalty = int(np.flatnonzero(lr["reward"].to_numpy() < 0)[0])
    assert 0 <= first_penalty - first_near <= 1
    q = np.load(io.BytesIO(into_the_box.blobs["q_final.npy"]))
    assert q[int(lr["state"].iloc[first_near]), 0] < 0.0


def test_as_a_fig7_layer_state_0_is_learned_from_the_lower_layers() -> None:
    out = _run(6, n_trials=1, timeout_s=6.0)
    lr = out.tables["learning"]
    hand = lr[lr["action"] < 0]
    assert len(hand) > 0 and (hand["state"] == 0).all() and set(hand["action_name"]) <= {"wander", "seek", "stop"}
    assert (lr.loc[lr["action"] >= 0, "state"] != 0).all()  # the learner itself acts only in states 1-3
    q = np.load(io.BytesIO(out.blobs["q_final.npy"]))
    assert np.all(q[0] == q[0, 0]) and q[0, 0] > 0.0  # V(0) learned from the +2 iterations, not a frozen 0
    p = qn.Params(n_trials=1, timeout_s=6.0)
    assert np.allclose(q, _replay(lr, p, reset_each_trial=False))


def test_same_seed_same_tables_other_seed_differs() -> None:
    a = _run(8, n_trials=2, timeout_s=3.0)
    b = _run(8, n_trials=2, timeout_s=3.0)
    c = _run(9, n_trials=2, timeout_s=3.0)
    for name in ("episodes", "learning", "steps"):
        assert a.tables[name].equals(b.tables[name])
    assert a.blobs["q_final.npy"] == b.blobs["q_final.npy"]
    assert not a.tables["steps"][["x_m", "y_m"]].equals(c.tables["steps"][["x_m", "y_m"]])


def test_baseline_has_no_learning_and_search_learns_the_seek_layer() -> None:
    base = _run(4, learn="none", n_trials=1, timeout_s=2.0)
    assert "learning" not in base.tables and not base.blobs
    s = _run(4, learn="search", arena="simple", home="home_left", goal="candle", n_trials=1, timeout_s=4.0)
    lr = s.tables["learning"]
    assert set(lr["behavior"]) <= {"seek"} and set(lr["reward"]) <= {4.0, -1.0, -2.0}
    assert "q_final_seek.npy" in s.blobs and np.load(io.BytesIO(s.blobs["q_final.npy"])).shape == (4, 5)


def test_params_are_checked() -> None:
    with pytest.raises(ValidationError):
        qn.Params(alpha=0.0)
    with pytest.raises(ValidationError):
        qn.Params(policy="psychic")
    with pytest.raises(ValidationError):
        qn.Params(light_very_near=800.0)  # above the stop threshold
    with pytest.raises(ValidationError):
        qn.Params(avoid_actions=[{"name": "a", "v": 0.1, "omega": 0.0}, {"name": "a", "v": 0.2, "omega": 0.0}])
    with pytest.raises(ValidationError):
        qn.Params(coordinator="motor_schema")
    with pytest.raises(ValidationError):
        qn.Params(learn="both", scope="alone")
    with pytest.raises(ValidationError):
        qn.Params(iteration_s=0.05, control_period_s=0.1)
    assert qn.episodes(qn.Params(n_trials=7)) == 7
    assert qn.Params().scope == "layer"  # the paper's Fig. 7 release is the default; alone is not the paper's


def test_a_trial_is_reset_then_one_step_per_control_step_as_run_does() -> None:
    """reset_trial, `step` until it says done, finish_trial: one call per control step, the rows `run` writes for
    the same seed, and no draw from numpy's or Python's global generators."""
    p = qn.Params(n_trials=1, timeout_s=3.0)
    rng = np.random.default_rng(12)
    global_np, global_py = np.random.get_state()[1].copy(), random.getstate()
    world = World(WorldSettings(dt_s=p.dt_s))
    learners = qn.make_learners(p)
    try:
        st = qn.reset_trial(world, 1, p, load_arena(p.arena), learners, qn.Tally(tuple(learners)), rng)
        n = 1
        while not qn.step(st, rng):
            assert st.k == n and not st.done
            n += 1
        ep, steps, learning = qn.finish_trial(st)
    finally:
        world.close()
    assert st.done and qn.step(st, rng) and ep["control_steps"] == n == st.k + 1 == len(st.trace)
    assert np.array_equal(np.random.get_state()[1], global_np) and random.getstate() == global_py
    out = qn.run(Unit("t", "u", 0, 0, 12, {}, p), UnitContext(rng=np.random.default_rng(12)))
    assert out.tables["episodes"].equals(pd.DataFrame([ep]))
    assert out.tables["steps"].equals(pd.DataFrame(steps)) and out.tables["learning"].equals(pd.DataFrame(learning))


def test_trial_start_is_drawn_in_front_of_the_home_from_the_generator() -> None:
    """start_ahead_m: each trial's start is ahead of the home within the stated bounds (3 draws); None: no draw."""
    arena = load_arena("simple")
    home = arena.homes["home_centre"]  # faces +y
    p = qn.Params(start_ahead_m=(0.10, 0.22), start_lateral_m=0.10, start_yaw_rad=0.26)
    rng = np.random.default_rng(4)
    starts = [qn.trial_start(arena, p, rng).homes["home_centre"] for _ in range(200)]
    ahead = np.array([s.y_m - home.y_m for s in starts])
    side = np.array([s.x_m - home.x_m for s in starts])
    turn = np.array([s.heading_rad - home.heading_rad for s in starts])
    assert ahead.min() >= 0.10 and ahead.max() <= 0.22 and ahead.max() - ahead.min() > 0.1
    assert np.abs(side).max() <= 0.10 + 1e-12 and np.abs(turn).max() <= 0.26 and turn.std() > 0.1
    assert arena.homes["home_centre"] == home  # the shared arena is not changed
    rng2 = np.random.default_rng(4)
    state = rng2.bit_generator.state
    assert qn.trial_start(arena, qn.Params(), rng2) is arena and rng2.bit_generator.state == state


def test_front_starts_reach_very_near_with_first_tie_break() -> None:
    """Issue 30: started in front of the obstacle with the NXC tie-break, trial 1's first learner actions bump."""
    out = _run(
        5,
        n_trials=1,
        timeout_s=6.0,
        lower_layers="wander",
        start_ahead_m=(0.10, 0.22),
        start_lateral_m=0.10,
        start_yaw_rad=0.26,
        tie_break="first",
    )
    lr = out.tables["learning"]
    own = lr[lr["action"] >= 0]
    assert own["action"].iloc[0] == 0  # forward: the first action of the list, all Q equal
    assert (own["reward"].head(5) < 0).any()  # its first actions reach very near
