"""The Gymnasium environments: check_env, reproducibility under reset(seed), lazy worlds, masks, a learner learns."""

from __future__ import annotations

import pickle

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import legbots_cli.envs  # noqa: F401  (registers the ids)
from legbots_cli.gait.feasible import feasible_mask
from legbots_cli.learning import policies
from legbots_cli.learning.q_learning import QLearner


@pytest.mark.parametrize(
    "kwargs",
    [{"actions": "avoid", "reward": "avoid"}, {"actions": "continuous", "reward": "search", "home": "home_left"}],
)
def test_nxt_candle_passes_check_env(kwargs: dict) -> None:
    env = gym.make("legbots/NxtCandle-v0", **kwargs)
    check_env(env.unwrapped, skip_render_check=True)
    env.close()


def test_nxt_candle_renders_rgb_frames() -> None:
    env = gym.make("legbots/NxtCandle-v0", render_mode="rgb_array")
    env.reset(seed=0)
    frame = env.render()
    assert frame.shape == (360, 480, 3) and frame.dtype == np.uint8 and frame.std() > 10
    env.close()


def test_hexapod_gait_passes_check_env() -> None:
    env = gym.make("legbots/HexapodGait-v0", max_moves=5)
    check_env(env.unwrapped)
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
        seen = [obs.tolist()]
        for a in actions:
            obs, *_ = vec.step(a)
            seen.append(obs.tolist())
    finally:
        vec.close()
    for i, seed in enumerate((11, 12)):
        env = gym.make("legbots/NxtCandle-v0")
        o, _ = env.reset(seed=seed)
        mine = [o.tolist()]
        for a in actions:
            o, *_ = env.step(int(a[i]))
            mine.append(o.tolist())
        env.close()
        assert mine == [row[i] for row in seen]
