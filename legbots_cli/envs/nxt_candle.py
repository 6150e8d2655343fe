"""`legbots/NxtCandle-v0`: the NXT robot in a candle arena (Wicaksono et al. 2011, sec. 3.1) as a Gymnasium env."""

from __future__ import annotations

import math
from typing import Any, Literal

import gymnasium as gym
import numpy as np

from legbots_cli.behaviors import Readings, StopSettings, stop
from legbots_cli.behaviors.q_behaviors import AvoidDesign, SearchDesign
from legbots_cli.config.arena import load_arena
from legbots_cli.coordination.types import wheel_commands
from legbots_cli.envs.arguments import task_params, time_limited
from legbots_cli.envs.top_view import TopView
from legbots_cli.sim.sensors import LIGHT_MAX, US_MAX_CM
from legbots_cli.tasks.nxt_scene import NxtBody, drive, place_nxt, sense
from legbots_cli.tasks.params.nxt import QNavigationParams as Params

OBS_NAMES: tuple[str, ...] = ("us_left_cm", "us_right_cm", "light_left", "light_right")


class NxtCandleEnv(TopView, gym.Env):
    """The NXT two-wheeler with two ultrasonic and two light sensors, one control period per step.

    ## Description

    The LEGO NXT robot of Wicaksono et al. (2011, sec. 3.1) in a walled arena with a candle: the Q-learning task's
    robot (`legbots_cli.tasks.q_navigation`) with an agent in place of its behaviours. One step is the physical
    half of the task's control step: the wheel command held for one control period (`tasks.nxt_scene.drive`),
    then the sensors read (`sense`), the functions `q_navigation.step` and `reach_target.step` call; the same seed
    gives the task's first readings (tests/envs/test_envs.py).

    ## Action Space

    `actions="avoid"` (default) or `"search"`: `Discrete(5)`, the motor vectors the Q-learning behaviours choose
    from (the paper lists none; assumed sets in `tasks.params.nxt`, `avoid_actions` / `search_actions`, each a
    forward and a turn command as fractions of the top wheel speed). `"continuous"`: `Box(-1, 1, (2,))`, the
    wheel commands `[left, right]` as fractions of the top wheel speed.

    ## Observation Space

    `Box(4,)` float32, the four readings in the sensors' own scales, as the tasks read them (the same sensor
    models and ultrasonic range latch):

    | index | reading | range |
    |---|---|---|
    | 0 | `us_left_cm`: left ultrasonic range, cm | 0 - 255 (255: no echo) |
    | 1 | `us_right_cm`: right ultrasonic range, cm | 0 - 255 |
    | 2 | `light_left`: left light sensor, raw counts | 0 - 1023 |
    | 3 | `light_right`: right light sensor, raw counts | 0 - 1023 |

    ## Rewards

    Sec. 3.1, from the new readings: `reward="avoid"` (default) +2 / -1 / -2 for no / one / both ultrasonic
    ranges below `us_very_near_cm` (15 cm); `"search"` +4 / -1 / -2 for both / one / neither light reading above
    `light_very_near` (330 counts).

    ## Starting State

    The robot at the arena's home `home` (default `home_centre` of arena `simple`), jittered by the normal
    `pose_jitter_xy_m` (position, m) and `pose_jitter_yaw_rad` (heading, rad), drawn from the env's generator in
    the task's order; the first observation is the first sensor sample there.

    ## Episode End

    Terminated when the stop behaviour's releaser fires: a light reading at `light_stop` (700 counts), the candle
    is reached. Truncated by gymnasium's TimeLimit (the env never truncates itself) at the task's own timeout:
    `max_episode_steps` = ceil(`timeout_s` / control period), 200 steps with the defaults (20 s at 0.1 s);
    `gymnasium.make(..., timeout_s=30)` truncates at 30 s (300 steps). `max_episode_steps=` given to
    `gymnasium.make` adds a shorter limit; for a longer one give `timeout_s`.

    ## Arguments

    - `actions`: `"avoid"` | `"search"` | `"continuous"` (above).
    - `reward`: `"avoid"` | `"search"` (above).
    - `render_mode`: `None` or `"rgb_array"` (a top view of the arena, (360, 480, 3) uint8).
    - any knob of the Q-learning task (`tasks.params.nxt.QNavigationParams`: `arena`, `home`, `timeout_s`,
      `control_period_s`, thresholds, sensor noise, ...) as a keyword; an unknown keyword is a TypeError naming
      the nearest valid one, a bad value a ValueError naming the field.

    ```python
    env = gymnasium.make("legbots/NxtCandle-v0", actions="search", reward="search", timeout_s=30)
    ```
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 10}

    def __init__(
        self,
        actions: Literal["avoid", "search", "continuous"] = "avoid",
        reward: Literal["avoid", "search"] = "avoid",
        render_mode: str | None = None,
        **kwargs: Any,
    ) -> None:
        """Validate the task parameters like an experiment file's; the world is built at the first reset."""
        self.params = task_params(NxtCandleEnv, Params, kwargs)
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

    @property
    def max_episode_steps(self) -> int:
        """Control steps to the task's timeout: ceil(timeout_s / control period), the period a whole number of
        physics steps as `tasks.nxt_scene.place_nxt` makes it (the count `q_navigation.Timing.max_steps` uses)."""
        p = self.params
        return int(math.ceil(p.timeout_s / (max(1, round(p.control_period_s / p.dt_s)) * p.dt_s)))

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


def make(**kwargs: Any) -> gym.Env:
    """`gymnasium.make`'s entry point: the env in a TimeLimit at its own timeout (`max_episode_steps`)."""
    env = NxtCandleEnv(**kwargs)
    return time_limited(env, env.max_episode_steps)
