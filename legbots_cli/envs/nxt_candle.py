"""`legbots/NxtCandle-v0`: the NXT robot in a candle arena (Wicaksono et al. 2011, sec. 3.1) as a Gymnasium env.

Observation: the four sensor readings in their own scales, `[us_left_cm, us_right_cm, light_left, light_right]`
(ultrasonic 0-255 cm, 255 = no echo; light raw 0-1023), from the same sensor models as the tasks.
Actions: `actions="avoid"` or `"search"` - the discrete motor vectors the Q-learning tasks use (the paper lists
none; legbots_cli.tasks.q_navigation documents the assumed sets), or `"continuous"` - wheel commands
`[left, right]` in [-1, 1]. Reward (sec. 3.1): `reward="avoid"` (+2 / -1 / -2 for no / one / both ultrasonic
ranges very near) or `"search"` (+4 / -1 / -2 for both / one / neither light very near). An episode terminates
when the stop behaviour's releaser fires (a light reading at `light_stop`: the candle is reached) and is
truncated after `max_steps` control steps. Every knob of the Q-learning task (`q_navigation.Params`: arena, home,
thresholds, noise, control period, ...) can be passed as a keyword.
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
from legbots_cli.sim.sensors import LIGHT_MAX, US_MAX_CM, LightModel, UltrasonicModel
from legbots_cli.tasks.nxt_scene import ContactCounter, Scene, jittered_start, open_scene
from legbots_cli.tasks.params.nxt import QNavigationParams as Params

OBS_NAMES: tuple[str, ...] = ("us_left_cm", "us_right_cm", "light_left", "light_right")


class NxtCandleEnv(gym.Env):
    """The NXT two-wheeler with two ultrasonic and two light sensors, one control period per step."""

    metadata = {"render_modes": ["rgb_array"], "render_fps": 10}

    def __init__(
        self,
        actions: Literal["avoid", "search", "continuous"] = "avoid",
        reward: Literal["avoid", "search"] = "avoid",
        max_steps: int = 200,
        render_mode: str | None = None,
        **task_params: Any,
    ) -> None:
        self.params = Params(**task_params)  # validated like an experiment file's params
        if actions not in ("avoid", "search", "continuous") or reward not in ("avoid", "search"):
            raise ValueError("actions: avoid | search | continuous; reward: avoid | search")
        if render_mode not in (None, "rgb_array"):
            raise ValueError("render_mode: None or 'rgb_array'")
        self.render_mode = render_mode
        self.max_steps = int(max_steps)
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
        self._n_sub = max(1, round(p.control_period_s / p.dt_s))
        self._world: Any = None  # built at the first reset, in the process that steps the env
        self._scene: Scene | None = None
        self._contacts: ContactCounter | None = None
        self._steps = 0
        self._camera: Any = None

    def _obs(self, r: Readings) -> np.ndarray:
        return np.array([r.us_left_cm, r.us_right_cm, r.light_left, r.light_right], dtype=np.float32)

    def _info(self, r: Readings, collided: int = 0) -> dict[str, Any]:
        pose = self._scene.robot.pose() if self._scene else None
        return {
            **{k: float(v) for k, v in zip(OBS_NAMES, self._obs(r), strict=True)},
            "collisions": collided,
            "x_m": pose.x_m if pose else math.nan,
            "y_m": pose.y_m if pose else math.nan,
            "yaw_rad": pose.yaw_rad if pose else math.nan,
            "time_s": self._steps * self._n_sub * self.params.dt_s,
        }

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[np.ndarray, dict[str, Any]]:
        """Put the robot at its jittered home (draws from the env's generator) and read the sensors."""
        super().reset(seed=seed)
        from legbots_cli.sim.world import World, WorldSettings

        p = self.params
        if self._world is None:
            self._world = World(WorldSettings(dt_s=p.dt_s))
        start = jittered_start(self.arena.homes[p.home], p.pose_jitter_xy_m, p.pose_jitter_yaw_rad, self.np_random)
        self._scene = open_scene(
            self._world,
            self.arena,
            start,
            UltrasonicModel(p.us_cone_rad, p.us_rays, p.us_noise_cm),
            LightModel(p.light_cos_power, p.light_noise),
        )
        self._contacts = ContactCounter(self._scene.built.solid)
        self._steps = 0
        self._readings = self._scene.sensors.read(self._scene.robot.pose(), self.np_random)
        return self._obs(self._readings), self._info(self._readings)

    def wheels(self, action: Any) -> tuple[float, float]:
        """The (left, right) wheel commands of an action."""
        if self.action_kind == "continuous":
            a = np.clip(np.asarray(action, dtype=np.float64), -1.0, 1.0)
            return float(a[0]), float(a[1])
        spec = self.action_specs[int(action)]
        return wheel_commands(spec.v, spec.omega)

    def step(self, action: Any) -> tuple[np.ndarray, float, bool, bool, dict[str, Any]]:
        """Drive the wheels for one control period, then sense; reward from the new readings (sec. 3.1)."""
        if self._scene is None or self._contacts is None:
            raise RuntimeError("call reset() before step()")
        left, right = self.wheels(action)
        self._scene.robot.set_wheels(left, right)
        self._world.step(self._n_sub)
        collided = self._contacts.update(self._world, self._scene.robot.body)
        self._steps += 1
        r = self._scene.sensors.read(self._scene.robot.pose(), self.np_random)
        self._readings = r
        terminated = stop(r, self._stop).active
        truncated = self._steps >= self.max_steps and not terminated
        return self._obs(r), float(self._design.reward(r)), bool(terminated), bool(truncated), self._info(r, collided)

    def render(self) -> np.ndarray | None:
        """An RGB frame (H, W, 3) from PyBullet's software renderer, looking down on the arena."""
        if self.render_mode != "rgb_array" or self._world is None:
            return None
        from legbots_cli.sim.camera import Camera

        if self._camera is None:
            self._camera = Camera.top(self.arena.size_x_m, self.arena.size_y_m)
        return self._camera.frame(self._world)

    def close(self) -> None:
        if self._world is not None:
            self._world.close()
            self._world = None
            self._scene = None
