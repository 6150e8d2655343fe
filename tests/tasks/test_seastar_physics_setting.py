"""Every sea-star task takes its physics setting (dt_s, solver_iterations) from its params: the World it builds,
the manifest's resolved params and the unit identity (issue 32)."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest

import legbots_cli.envs  # noqa: F401  (registers the ids)
from legbots_cli.config.experiment import load_experiment
from legbots_cli.config.paths import data_dir
from legbots_cli.contracts import Unit, UnitContext
from legbots_cli.execution.units import expand_units
from legbots_cli.sim.world import WorldSettings
from legbots_cli.tasks import seastar_nav as nav
from legbots_cli.tasks.params.seastar import SeastarNavParams


class _Built(Exception):
    """Raised by the recording World once the task has built it."""


def test_default_is_todays_setting() -> None:
    p = SeastarNavParams()
    assert (
        (p.dt_s, p.solver_iterations) == (1.0 / 240.0, 50) == (WorldSettings().dt_s, WorldSettings().solver_iterations)
    )


def test_the_navigation_task_builds_its_world_with_both_settings(monkeypatch: pytest.MonkeyPatch) -> None:
    seen: list[WorldSettings] = []

    def recording_world(settings: WorldSettings, connection: str = "direct") -> None:
        seen.append(settings)
        raise _Built

    monkeypatch.setattr(nav, "World", recording_world)
    p = nav.Params(n_episodes=1, timeout_s=1.0, dt_s=1.0 / 120.0, solver_iterations=7)
    with pytest.raises(_Built):
        nav.run(Unit("seastar_test", "u0", 0, 0, 5, {}, p), UnitContext(rng=np.random.default_rng(5)))
    assert seen == [WorldSettings(dt_s=1.0 / 120.0, solver_iterations=7)]


def test_the_gym_env_builds_its_world_with_both_settings() -> None:
    env = gym.make("legbots/SeaStarLight-v0", dt_s=1.0 / 120.0, solver_iterations=7, iteration_s=0.4).unwrapped
    try:
        env.reset(seed=1)
        assert env._world is not None
        assert env._world.settings == WorldSettings(dt_s=1.0 / 120.0, solver_iterations=7)
    finally:
        env.close()


def test_solver_iterations_is_in_the_resolved_params_and_the_unit_identity() -> None:
    path = data_dir("experiments") / "seastar_learning.yaml"
    base = load_experiment(path, profile="quick")
    other = load_experiment(path, profile="quick", overrides=["solver_iterations=20"])
    assert {p["solver_iterations"] for p in base.resolved_dict()["resolved_params"]} == {50}
    assert {p["solver_iterations"] for p in other.resolved_dict()["resolved_params"]} == {20}
    a, b = expand_units(base), expand_units(other)
    assert [u.seed for u in a] == [u.seed for u in b]  # not a grid knob: the same seeds (paired)
    assert not {u.unit_id for u in a} & {u.unit_id for u in b}  # but other units (the run's identity, resume)
