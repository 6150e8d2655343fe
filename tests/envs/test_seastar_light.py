"""legbots/SeaStarLight-v0: check_env, the task's own start, rgb frames, TimeLimit truncation, arrival, subprocesses."""

from __future__ import annotations

import pickle

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import legbots_cli.envs  # noqa: F401  (registers the ids)
from legbots_cli.behaviors.seastar import OA_ACTIONS, TS_ACTIONS, monolithic_actions
from legbots_cli.config.arena import load_arena
from legbots_cli.contracts import Unit, UnitContext
from legbots_cli.tasks import seastar_nav as nav

ID = "legbots/SeaStarLight-v0"
FAST = {"iteration_s": 0.4, "samples_per_iteration": 2}  # short FQL iterations keep the tests quick


@pytest.mark.parametrize(
    "kwargs",
    [
        {"render_mode": "rgb_array"},
        {"actions": "search", "reward": "search", "observation": "fuzzy"},
        {"actions": "union", "reward": "both", "light": "moving"},
    ],
)
def test_seastar_light_passes_check_env(kwargs: dict) -> None:
    env = gym.make(ID, **FAST, **kwargs)
    check_env(env.unwrapped, skip_render_check="render_mode" not in kwargs)
    env.close()


def test_spaces_registration_and_bad_arguments() -> None:
    assert gym.spec(ID).max_episode_steps is None  # the TimeLimit follows timeout_s (below)
    assert gym.make(ID).spec.max_episode_steps == 100  # 120 s at 1.2 s per FQL iteration
    env = gym.make(ID, actions="union").unwrapped
    assert env.action_space == gym.spaces.Discrete(14) and env.observation_space.shape == (5,)
    union = monolithic_actions(OA_ACTIONS, TS_ACTIONS)
    assert np.array_equal(env.command(13), np.array(union[13].bounded().vector))
    fuzzy = gym.make(ID, observation="fuzzy").unwrapped.observation_space
    assert fuzzy.shape == (5 + 27 + 9,) and fuzzy.high[0] == 1024.0 and fuzzy.high[-1] == 1.0
    assert env._world is None  # nothing built in the constructing process
    pickle.dumps(env)  # so a vector env can ship it to a subprocess
    with pytest.raises(ValueError, match="need a light"):
        gym.make(ID, reward="search", light="none")
    with pytest.raises(ValueError):
        gym.make(ID, actions="gallop")


def test_reset_is_the_tasks_episode_start_and_truncation_is_the_time_limit() -> None:
    """reset(seed=s) draws the jittered home as the task does from default_rng(s); TimeLimit truncates."""
    env = gym.make(ID, **FAST, max_episode_steps=2)
    obs, info = env.reset(seed=5)
    p = nav.Params(home="home2", n_episodes=1, timeout_s=0.4, **FAST)
    out = nav.run(Unit("t", "u0", 0, 0, 5, {}, p), UnitContext(rng=np.random.default_rng(5)))
    ep = out.tables["episodes"].iloc[0]
    start = env.unwrapped._ep.start
    assert (start.x_m, start.y_m, start.yaw_rad) == (ep["start_x_m"], ep["start_y_m"], ep["start_yaw_rad"])
    assert obs.dtype == np.float32 and obs in env.observation_space and info["time_s"] == 0.0
    _, r, term, trunc, info = env.step(np.array([1.0, 0.0, 0.0], dtype=np.float32))
    assert r in (-1.0, 0.0, 1.0) and not term and not trunc and info["time_s"] == pytest.approx(0.4)
    *_, term, trunc, _ = env.step(np.array([1.0, 0.0, 0.0], dtype=np.float32))
    assert trunc and not term
    env.close()


def test_truncation_follows_timeout_s() -> None:
    """timeout_s=0.8 at 0.4 s per iteration: truncated after 2 iterations, at the task's own max_iters."""
    env = gym.make(ID, **FAST, timeout_s=0.8)
    assert env.spec.max_episode_steps == 2 == env.unwrapped.max_episode_steps
    env.reset(seed=5)
    stand = np.zeros(3, dtype=np.float32)
    assert [env.step(stand)[3] for _ in range(2)] == [False, True]
    env.close()


def test_render_rgb_array_frame() -> None:
    env = gym.make(ID, render_mode="rgb_array", **FAST)
    env.reset(seed=0)
    env.step(env.action_space.sample())
    frame = env.render()
    assert frame.shape == (360, 480, 3) and frame.dtype == np.uint8 and frame.std() > 10
    env.close()


def test_arrival_terminates_with_the_tasks_floor_cue() -> None:
    """From 0.36 m before the lamp, facing it, walking forward: terminated once the body is within 0.3 m."""
    env = gym.make(ID, reward="search", pose_jitter_xy_m=0.0, stop_on="floor").unwrapped
    arena = load_arena("cluttered")
    c = arena.candle
    near = arena.homes["home2"].model_copy(update={"x_m": c.x_m - 0.36, "y_m": c.y_m, "heading_rad": 0.0})
    env.arena = arena.model_copy(update={"homes": {**arena.homes, "home2": near}})
    env.reset(seed=3)
    for _ in range(10):
        _, r, term, trunc, info = env.step(np.array([1.0, 0.0, 0.0], dtype=np.float32))
        if term:
            break
    assert term and not trunc and info["finish"] == "target"
    assert np.hypot(info["x_m"] - c.x_m, info["y_m"] - c.y_m) <= 0.3
    env.close()


def _single(seed: int, actions: list[np.ndarray]) -> list:
    env = gym.make(ID, **FAST)
    obs, _ = env.reset(seed=seed)
    seen = [obs.tolist()]
    for a in actions:
        obs, r, term, trunc, _ = env.step(a)
        seen.append((obs.tolist(), r, term, trunc))
    env.close()
    return seen


def test_async_vector_env_equals_single_processes() -> None:
    """AsyncVectorEnv pickles the unbuilt env into each worker; each builds its own World at reset."""
    make = lambda: gym.make("legbots_cli.envs:" + ID, **FAST)  # noqa: E731  (the prefix imports the module)
    actions = [np.array([[1.0, 0.0, 0.3], [0.5, 0.5, -1.0]], dtype=np.float32)] * 3
    vec = gym.vector.AsyncVectorEnv([make, make], context="spawn")
    try:
        obs, _ = vec.reset(seed=[11, 12])
        seen = [obs.tolist()]
        for a in actions:
            obs, r, term, trunc, _ = vec.step(a)
            seen.append((obs.tolist(), r.tolist(), term.tolist(), trunc.tolist()))
    finally:
        vec.close()
    for i, seed in enumerate((11, 12)):
        one = _single(seed, [a[i] for a in actions])
        assert seen[0][i] == one[0]
        for k in range(1, len(one)):
            assert (seen[k][0][i], seen[k][1][i], seen[k][2][i], seen[k][3][i]) == one[k]
    assert seen[1][0] != seen[1][1]  # the two seeds differ
