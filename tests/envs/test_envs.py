"""The Gymnasium environments: check_env (render included), rgb_array frames, the registered time limit, the NXT
env on the task's step functions, reproducibility under reset(seed), lazy worlds, masks, vector envs, a learner
learns."""

from __future__ import annotations

import pickle

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import legbots_cli.envs  # noqa: F401  (registers the ids)
from legbots_cli.config.arena import load_arena
from legbots_cli.contracts import Unit, UnitContext
from legbots_cli.gait.feasible import feasible_mask
from legbots_cli.learning import policies
from legbots_cli.learning.q_learning import QLearner
from legbots_cli.sim.world import World, WorldSettings
from legbots_cli.tasks import q_navigation as qn
from legbots_cli.tasks.nxt_scene import drive, sense


@pytest.mark.parametrize(
    "kwargs",
    [{"actions": "avoid", "reward": "avoid"}, {"actions": "continuous", "reward": "search", "home": "home_left"}],
)
def test_nxt_candle_passes_check_env(kwargs: dict) -> None:
    env = gym.make("legbots/NxtCandle-v0", **kwargs)
    check_env(env.unwrapped)  # the render check makes an rgb_array env from the spec and renders it
    env.close()


def test_nxt_candle_renders_rgb_frames() -> None:
    env = gym.make("legbots/NxtCandle-v0", render_mode="rgb_array")
    env.reset(seed=0)
    frame = env.render()
    assert frame.shape == (360, 480, 3) and frame.dtype == np.uint8 and frame.std() > 10
    env.close()


def test_hexapod_gait_passes_check_env() -> None:
    env = gym.make("legbots/HexapodGait-v0", max_moves=5)
    check_env(env.unwrapped)  # render check included: rgb_array is a declared render mode
    env.close()


def test_hexapod_gait_renders_rgb_frames_and_a_frame_changes_no_move() -> None:
    """gymnasium.make(..., render_mode="rgb_array") raised a pydantic ValidationError (render_mode went to Params)."""
    env = gym.make("legbots/HexapodGait-v0", render_mode="rgb_array", max_moves=5)
    _, info = env.reset(seed=0)
    frame = env.render()
    assert frame.ndim == 3 and frame.shape[2] == 3 and frame.dtype == np.uint8 and frame.std() > 10
    good = int(np.flatnonzero(info["action_mask"])[5])
    s1, r1, *_ = env.step(good)
    moved = env.render()
    assert moved.shape == frame.shape and not np.array_equal(moved, frame)  # the robot stands in s1 now
    plain = gym.make("legbots/HexapodGait-v0", max_moves=5)
    plain.reset(seed=0)
    assert plain.step(good)[:2] == (s1, r1)  # rendering (settling s0 first) changed no transition
    assert plain.render() is None
    env.close()
    plain.close()


def test_nxt_candle_is_truncated_by_the_time_limit_of_its_timeout() -> None:
    """The TimeLimit follows timeout_s (issue 29: timeout_s=30 still truncated at step 200); the env itself never
    truncates; max_episode_steps= to gymnasium.make adds a shorter limit."""
    assert gym.spec("legbots/NxtCandle-v0").max_episode_steps is None  # nothing fixed at registration
    assert gym.make("legbots/NxtCandle-v0").spec.max_episode_steps == 200  # 20 s at 0.1 s per control step
    env = gym.make("legbots/NxtCandle-v0", actions="continuous", timeout_s=30)
    assert env.spec.max_episode_steps == 300
    env.reset(seed=0)
    n, truncated, terminated, info = 0, False, False, {}
    while not (truncated or terminated):
        _, _, terminated, truncated, info = env.step(np.zeros(2, dtype=np.float32))  # standing still at home
        n += 1
    assert truncated and not terminated and n == 300 and info["time_s"] == pytest.approx(30.0)
    env.close()
    env = gym.make("legbots/NxtCandle-v0", max_episode_steps=3)
    env.reset(seed=0)
    assert [env.step(0)[3] for _ in range(3)] == [False, False, True]
    raw = env.unwrapped
    raw.reset(seed=0)
    assert not any(raw.step(0)[3] for _ in range(4))  # the env itself never truncates
    env.close()


@pytest.mark.parametrize(
    "env_id,bad,near",
    [
        ("legbots/NxtCandle-v0", "timout_s", "timeout_s"),
        ("legbots/HexapodGait-v0", "max_move", "max_moves"),
        ("legbots/SeaStarLight-v0", "iteraton_s", "iteration_s"),
    ],
)
def test_a_bad_keyword_names_the_nearest_valid_one(env_id: str, bad: str, near: str) -> None:
    from pydantic import ValidationError

    with pytest.raises(TypeError, match=f"unknown keyword '{bad}'; did you mean '{near}'\\?") as err:
        gym.make(env_id, **{bad: 1})
    assert "valid: " in str(err.value) and "render_mode" in str(err.value)
    with pytest.raises(ValueError, match="timeout_s: Input should be greater than 0|reward: Input should be") as bad_v:
        gym.make(env_id, **({"reward": "nonsense"} if "Hexapod" in env_id else {"timeout_s": -1.0}))
    assert not isinstance(bad_v.value, ValidationError)  # a plain ValueError naming the field


def test_nxt_candle_steps_are_the_tasks_sense_and_drive() -> None:
    """Same seed, same actions: the env's observations and rewards are the task's readings and sec. 3.1 rewards
    (q_navigation's placement, `sense` and `drive`; the avoid design's reward)."""
    p = qn.Params()
    env = gym.make("legbots/NxtCandle-v0", actions="avoid", reward="avoid").unwrapped
    obs, info = env.reset(seed=21)
    world = World(WorldSettings(dt_s=p.dt_s))
    try:
        rng = np.random.default_rng(21)
        st = qn.reset_trial(world, 1, p, load_arena(p.arena), qn.make_learners(p), qn.Tally(("avoid",)), rng)
        r = sense(st.body, rng)
        assert obs.tolist() == env._obs(r).tolist() and (info["x_m"], info["y_m"]) == (
            st.body.pose.x_m,
            st.body.pose.y_m,
        )
        for a in [0, 1, 2, 2, 0, 1, 1, 0]:
            obs, reward, *_, info = env.step(a)
            drive(st.body, *env.wheels(a))
            r = sense(st.body, rng)
            assert obs.tolist() == env._obs(r).tolist()
            assert reward == st.dz.avoid.reward(r)
            assert info["time_s"] == st.body.t_s() and info["x_m"] == st.body.pose.x_m
    finally:
        world.close()
        env.close()


def test_nxt_candle_first_observation_is_the_tasks_first_reading() -> None:
    """A q_navigation unit and the env with the same seed start alike: the steps table's first row (its readings
    and pose) is the env's first observation."""
    p = qn.Params(n_trials=1, timeout_s=0.2)
    u = Unit("t", "u", 0, 0, 33, {}, p)
    first = qn.run(u, UnitContext(rng=np.random.default_rng(33))).tables["steps"].iloc[0]
    env = gym.make("legbots/NxtCandle-v0").unwrapped
    obs, info = env.reset(seed=33)
    assert obs.tolist() == [
        float(np.float32(first[k])) for k in ("us_left_cm", "us_right_cm", "light_left", "light_right")
    ]
    assert (info["x_m"], info["y_m"], info["yaw_rad"]) == (first["x_m"], first["y_m"], first["yaw_rad"])
    env.close()


def _rollout(env: gym.Env, seed: int, n: int) -> list:
    obs, info = env.reset(seed=seed)
    env.action_space.seed(seed)
    out = [np.asarray(obs).tolist()]
    for _ in range(n):
        mask = info.get("action_mask")
        a = env.action_space.sample(mask=mask) if mask is not None else env.action_space.sample()
        obs, r, term, trunc, info = env.step(a)
        out.append((np.asarray(obs).tolist(), r, term, trunc))
    return out


def test_nxt_candle_reproducible_under_reset_seed_and_world_built_lazily() -> None:
    env = gym.make("legbots/NxtCandle-v0")
    assert env.unwrapped._world is None  # nothing built in the constructing process
    pickle.dumps(env.unwrapped)  # so a vector env can ship it to a subprocess
    a = _rollout(env, 5, 15)
    assert env.unwrapped._world is not None
    other = gym.make("legbots/NxtCandle-v0")
    assert _rollout(other, 5, 15) == a
    assert _rollout(env, 5, 15) == a  # the same env, reset again with the same seed
    _, info6 = env.reset(seed=6)
    _, info5 = env.reset(seed=5)
    assert (info6["x_m"], info6["y_m"]) != (info5["x_m"], info5["y_m"])  # the seed drives the start jitter
    env.close()
    other.close()


def test_hexapod_gait_mask_infeasible_action_and_truncation() -> None:
    env = gym.make("legbots/HexapodGait-v0", max_moves=3).unwrapped
    s, info = env.reset(seed=0)
    assert s == 0 and np.array_equal(info["action_mask"], feasible_mask()[0].astype(np.int8))
    assert info["action_mask"].dtype == np.int8 and info["action_mask"].sum() == 63
    bad = int(np.flatnonzero(feasible_mask()[0] == 0)[0])
    s1, r, term, trunc, info = env.step(bad)
    assert (s1, r, term, trunc, info["feasible"]) == (0, -1.0, False, False, False)
    good = int(np.flatnonzero(feasible_mask()[0])[0])
    s2, r2, *_ = env.step(good)
    assert 0 <= s2 < 729 and np.isfinite(r2)
    *_, trunc3, _ = env.step(good)
    assert trunc3  # the third move
    env.close()


def test_tabular_q_learner_through_the_gait_env_raises_the_return() -> None:
    """Epsilon-greedy Watkins Q-learning (the project's QLearner) over 200 5-move episodes from s0 = 000000."""
    env = gym.make("legbots/HexapodGait-v0", max_moves=5, reward="fuzzy_lambda")
    rng = np.random.default_rng(1)
    learner = QLearner(729, 729, alpha=0.5, gamma=0.8, mask=feasible_mask())

    def episode(epsilon: float, learn: bool) -> float:
        s, info = env.reset(seed=0)
        total, done = 0.0, False
        while not done:
            a = policies.epsilon_greedy(learner.q[s], rng, epsilon, info["action_mask"].astype(bool))
            s_next, r, term, trunc, info = env.step(a)
            if learn:
                learner.update(s, a, r, s_next, terminal=term)
            total, s, done = total + r, s_next, term or trunc
        return total

    random_return = float(np.mean([episode(1.0, learn=False) for _ in range(5)]))
    training = [episode(0.3, learn=True) for _ in range(200)]
    greedy_return = episode(0.0, learn=False)
    assert learner.n_explored > 50
    assert greedy_return > random_return + 0.3
    assert greedy_return > float(np.mean(training[:10])) + 0.3
    env.close()


def test_nxt_candle_in_subprocesses_builds_its_world_there_and_matches_one_process() -> None:
    """AsyncVectorEnv pickles the unbuilt env into each worker; each builds its own World at reset."""
    make = lambda: gym.make("legbots_cli.envs:legbots/NxtCandle-v0")  # noqa: E731  (the prefix imports the module)
    vec = gym.vector.AsyncVectorEnv([make, make], context="spawn")
    try:
        obs, _ = vec.reset(seed=[11, 12])
        actions = [np.array([0, 1]), np.array([2, 2]), np.array([1, 0])]
        seen = [(obs.tolist(),)]
        for a in actions:
            obs, rew, term, trunc, _ = vec.step(a)
            seen.append((obs.tolist(), rew.tolist(), term.tolist(), trunc.tolist()))
    finally:
        vec.close()
    for i, seed in enumerate((11, 12)):
        env = gym.make("legbots/NxtCandle-v0")
        o, _ = env.reset(seed=seed)
        mine = [(o.tolist(),)]
        for a in actions:
            o, r, te, tr, _ = env.step(int(a[i]))
            mine.append((o.tolist(), r, te, tr))
        env.close()
        assert mine == [tuple(col[i] for col in row) for row in seen]


def test_hexapod_gait_async_vector_env_matches_single_envs() -> None:
    """Two HexapodGait envs in subprocesses (each its own simulator) give the single-process moves and rewards."""
    make = lambda: gym.make("legbots_cli.envs:legbots/HexapodGait-v0", max_moves=3)  # noqa: E731
    mask0 = np.flatnonzero(feasible_mask()[0])
    actions = [np.array([mask0[3], mask0[10]]), np.array([0, 0])]  # a feasible first move each, then action 0
    vec = gym.vector.AsyncVectorEnv([make, make], context="spawn")
    try:
        vec.reset(seed=[1, 2])
        seen = []
        for a in actions:
            obs, rew, term, trunc, _ = vec.step(a)
            seen.append((obs.tolist(), rew.tolist(), term.tolist(), trunc.tolist()))
    finally:
        vec.close()
    for i, seed in enumerate((1, 2)):
        env = gym.make("legbots/HexapodGait-v0", max_moves=3)
        env.reset(seed=seed)
        mine = [env.step(int(a[i]))[:4] for a in actions]
        env.close()
        assert mine == [tuple(col[i] for col in row) for row in seen]
