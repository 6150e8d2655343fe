"""`legbots/NxtCandle-v0`: the NXT robot in a candle arena (Wicaksono et al. 2011, sec. 3.1) as a Gymnasium env.

Observation: the four sensor readings in their own scales, `[us_left_cm, us_right_cm, light_left, light_right]`
(ultrasonic 0-255 cm, 255 = no echo; light raw 0-1023), read as the tasks read them (the same sensor models and
ultrasonic range latch). Actions: `actions="avoid"` or `"search"` - the discrete motor vectors the Q-learning tasks
use (the paper lists none; legbots_cli.tasks.q_navigation documents the assumed sets), or `"continuous"` - wheel
commands `[left, right]` in [-1, 1]. Reward (sec. 3.1): `reward="avoid"` (+2 / -1 / -2 for no / one / both
ultrasonic ranges very near) or `"search"` (+4 / -1 / -2 for both / one / neither light very near). An episode
terminates when the stop behaviour's releaser fires (a light reading at `light_stop`: the candle is reached); it
is truncated by gymnasium's TimeLimit after the registered `max_episode_steps` (200 control steps, `envs.MAX_EPISODE_STEPS`; pass
`max_episode_steps=` to `gymnasium.make` for another limit). Every knob of the Q-learning task
(`q_navigation.Params`: arena, home, thresholds, noise, control period, ...) can be passed as a keyword.

One env step is the physical half of the task's control step (`tasks.nxt_scene.drive` then `sense`, the functions
`q_navigation.step` and `reach_target.step` call) with the agent in place of the behaviours: the same seed gives
the task's first readings (tests/envs/test_envs.py).
"""

from __future__ import annotations

import math
from typing import Any, Literal

import gymnasium as gym
import numpy as np

from legbots_cli.behaviors import Readings, StopSettings, stop
from legbots_cli.behaviors.q_behaviors import AvoidDesign, SearchDesign
from legbots_cli.config.arena import load_arena
from legbots_cli.coordination.types import wheel_commands
from legbots_cli.envs.top_view import TopView
from legbots_cli.sim.sensors import LIGHT_MAX, US_MAX_CM
from legbots_cli.tasks.nxt_scene import NxtBody, drive, place_nxt, sense
from legbots_cli.tasks.params.nxt import QNavigationParams as Params

OBS_NAMES: tuple[str, ...] = ("us_left_cm", "us_right_cm", "light_left", "light_right")


class NxtCandleEnv(TopView, gym.Env):
    """The NXT two-wheeler with two ultrasonic and two light sensors, one control period per step."""

    metadata = {"render_modes": ["rgb_array"], "render_fps": 10}

    def __init__(
        self,
        actions: Literal["avoid", "search", "continuous"] = "avoid",
        reward: Literal["avoid", "search"] = "avoid",
        render_mode: str | None = None,
        **task_params: Any,
    ) -> None:
        """Validate the task parameters like an experiment file's; the world is built at the first reset."""
        self.params = Params(**task_params)
        if actions not in ("avoid", "search", "continuous") or reward not in ("avoid", "search"):
            raise ValueError("actions: avoid | search | continuous; reward: avoid | search")
        if render_mode not in (None, "rgb_array"):
            raise ValueError("render_mode: None or 'rgb_array'")
        self.render_mode = render_mode
        self.reward_kind = reward
        self.action_kind = actions
        p = self.params
        self.action_specs = {"avoid": p.avoid_actions, "search": p.search_actions}.get(actions, ())
        if actions == "continuous":
            self.action_space: gym.Space = gym.spaces.Box(-1.0, 1.0, shape=(2,), dtype=np.float32)
        else:
            self.action_space = gym.spaces.Discrete(len(self.action_specs))
        self.observation_space = gym.spaces.Box(
            low=np.zeros(4, dtype=np.float32),
            high=np.array([US_MAX_CM, US_MAX_CM, LIGHT_MAX, LIGHT_MAX], dtype=np.float32),
            dtype=np.float32,
        )
        self.arena = load_arena(p.arena)
        self._design: AvoidDesign | SearchDesign = (
            AvoidDesign(p.us_near_cm, p.us_very_near_cm)
            if reward == "avoid"
            else SearchDesign(p.light_near, p.light_very_near)
        )
        self._stop = StopSettings(p.light_stop)
        self._world: Any = None  # built at the first reset, in the process that steps the env
        self._body: NxtBody | None = None
        self._camera: Any = None

    @staticmethod
    def _obs(r: Readings) -> np.ndarray:
        """The observation vector of a reading."""
        return np.array([r.us_left_cm, r.us_right_cm, r.light_left, r.light_right], dtype=np.float32)

    def _info(self, r: Readings, collided: int = 0) -> dict[str, Any]:
        """The readings by name, the collision onsets of the step, the axle pose and the episode clock."""
        body = self._body
        return {
            **{k: float(v) for k, v in zip(OBS_NAMES, self._obs(r), strict=True)},
            "collisions": collided,
            "x_m": body.pose.x_m if body else math.nan,
            "y_m": body.pose.y_m if body else math.nan,
            "yaw_rad": body.pose.yaw_rad if body else math.nan,
            "time_s": body.t_s() if body else math.nan,
        }

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[np.ndarray, dict[str, Any]]:
        """Put the robot at its jittered home and read the sensors, as a task's trial starts (draws from the
        env's generator in the task's order)."""
        super().reset(seed=seed)
        from legbots_cli.sim.world import World, WorldSettings

        if self._world is None:
            self._world = World(WorldSettings(dt_s=self.params.dt_s))
        self._body = place_nxt(self._world, self.arena, self.params, self.np_random)
        r = sense(self._body, self.np_random)
        return self._obs(r), self._info(r)

    def wheels(self, action: Any) -> tuple[float, float]:
        """The (left, right) wheel commands of an action."""
        if self.action_kind == "continuous":
            a = np.clip(np.asarray(action, dtype=np.float64), -1.0, 1.0)
            return float(a[0]), float(a[1])
        spec = self.action_specs[int(action)]
        return wheel_commands(spec.v, spec.omega)

    def step(self, action: Any) -> tuple[np.ndarray, float, bool, bool, dict[str, Any]]:
        """Drive the wheels for one control period, then sense; reward from the new readings (sec. 3.1)."""
        if self._body is None:
            raise RuntimeError("call reset() before step()")
        collided = drive(self._body, *self.wheels(action))
        r = sense(self._body, self.np_random)
        terminated = stop(r, self._stop).active
        return self._obs(r), float(self._design.reward(r)), bool(terminated), False, self._info(r, collided)

    def close(self) -> None:
        """Close the world (a second close does nothing)."""
        if self._world is not None:
            self._world.close()
            self._world = None
            self._body = None
