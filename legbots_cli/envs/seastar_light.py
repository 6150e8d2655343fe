"""`legbots/SeaStarLight-v0`: the five-legged sea-star (Prihastono et al. 2012) walking to a light, as a Gymnasium env."""

from __future__ import annotations

import math
from typing import Any, Literal

import gymnasium as gym
import numpy as np

from legbots_cli.behaviors.seastar import (
    SENSOR_MAX,
    monolithic_actions,
    monolithic_reward,
    oa_partitions,
    ts_partitions,
)
from legbots_cli.config.arena import load_arena
from legbots_cli.envs.arguments import task_params, time_limited
from legbots_cli.envs.top_view import TopView
from legbots_cli.learning.fuzzy_q import firing_strengths
from legbots_cli.tasks import seastar_nav as nav
from legbots_cli.tasks.params.seastar import SeastarNavParams as Params

OBS_NAMES: tuple[str, ...] = ("ir_left", "ir_front", "ir_right", "light_left", "light_right")
N_OA_RULES, N_TS_RULES = 27, 9  # 3^3 and 3^2 rules of OA-FQL and TS-FQL


class SeaStarLightEnv(TopView, gym.Env):
    """The sea-star with three IR rangers and two light sensors in an arena, one FQL iteration per step.

    ## Description

    The five-legged sea-star of Prihastono et al. (2012) walking on its legs towards a light among obstacles. The
    env runs the navigation task's own functions (`tasks/seastar_nav.py`): `reset` (arena built, the robot put
    down at its jittered home, first sensor sample) and `act` (the command held for `iteration_s`,
    `samples_per_iteration` physics advances each followed by a sensor sample, rewards eqs. (8) and (9), arrival
    and fall); only the behaviours and their coordination are replaced by the agent's action. No second loop.

    ## Action Space

    `actions="command"` (default): `Box(-1, 1, (3,))`, the body command `[forward, lateral, turn]` (fractions of
    the robot's top speed and turn rate) that the task's coordinator sends (a hybrid node's output is a continuous
    blend, so no discrete set covers what the task sends). `"avoid"` / `"search"` / `"union"`: `Discrete(5)` /
    `Discrete(10)` / `Discrete(14)`, the reconstructed OA-FQL and TS-FQL action sets (`oa_actions`,
    `ts_actions`) or their union (the monolithic learner's), each bounded to length 1 as the FQL behaviour uses it.

    ## Observation Space

    float32. `observation="readings"` (default): `Box(5,)`, the last sample,
    `[ir_left, ir_front, ir_right, light_left, light_right]`, counts 0 - 1024 (the paper's scale, from the task's
    IR and light models). `"fuzzy"`: `Box(41,)`, the same five, then the normalised firing strengths (each 0 - 1)
    of OA-FQL's 27 rules over the IR and TS-FQL's 9 rules over the light (`behaviors.seastar.oa_partitions` /
    `ts_partitions`), the state the task's FQL behaviours learn over.

    ## Rewards

    `reward="avoid"` (default): eq. (8), -1 on a collision or the largest IR reading over the step above
    `d_collide` (1000 counts), 0 above `d_k` (300), else +1. `"search"`: eq. (9), on the largest light reading:
    -1 below `light_low` (300), 0 below `light_high` (800), else +1. `"both"`: (8) + (9), the monolithic learner's
    (`"search"` and `"both"` need a light).

    ## Starting State

    The task's episode start (`seastar_nav.reset`): the arena (default `cluttered`) rebuilt, the robot put down
    at home `home` (default `home2`, the learning experiments' start) jittered by `pose_jitter_xy_m` (m) and
    `pose_jitter_yaw_rad` (rad) from the env's generator, and a first sensor sample.

    ## Episode End

    Terminated when the task's episode ends: stop fires (`stop_on="light"`, the default: the largest light
    reading at or above `light_high`, 800 counts, eq. (9)'s +1 band, at any sample; `stop_on="floor"`: the body
    centre within `arrive_radius_m`, 0.3 m, of the lamp) or a fall; a collision is punished by eq. (8), it does
    not end the episode (nor does it in the task). Truncated by gymnasium's TimeLimit (the env never truncates itself) at the task's own
    timeout: `max_episode_steps` = ceil(`timeout_s` / `iteration_s`), 100 steps with the defaults (120 s at 1.2 s
    per iteration); `gymnasium.make(..., timeout_s=60)` truncates at 60 s (50 steps). `max_episode_steps=` given
    to `gymnasium.make` adds a shorter limit. The task's stall rule is not used.

    ## Arguments

    - `actions`: `"command"` | `"avoid"` | `"search"` | `"union"` (above).
    - `reward`: `"avoid"` | `"search"` | `"both"` (above).
    - `observation`: `"readings"` | `"fuzzy"` (above).
    - `render_mode`: `None` or `"rgb_array"` (a top view of the arena).
    - any knob of the task (`tasks.params.seastar.SeastarNavParams`: `arena`, `home`, `light` none / static /
      moving, `timeout_s`, `iteration_s`, thresholds, ...) as a keyword; an unknown keyword is a TypeError naming
      the nearest valid one, a bad value a ValueError naming the field.

    ```python
    env = gymnasium.make("legbots/SeaStarLight-v0", actions="avoid", reward="avoid", light="none", timeout_s=60)
    ```
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 1}

    def __init__(
        self,
        actions: Literal["command", "avoid", "search", "union"] = "command",
        reward: Literal["avoid", "search", "both"] = "avoid",
        observation: Literal["readings", "fuzzy"] = "readings",
        render_mode: str | None = None,
        **kwargs: Any,
    ) -> None:
        """Validate the task's knobs like an experiment file's params and build the spaces (no world yet)."""
        self.params = p = task_params(SeaStarLightEnv, Params, {"home": "home2", **kwargs})
        if actions not in ("command", "avoid", "search", "union") or observation not in ("readings", "fuzzy"):
            raise ValueError("actions: command | avoid | search | union; observation: readings | fuzzy")
        if reward not in ("avoid", "search", "both") or (reward != "avoid" and p.light == "none"):
            raise ValueError("reward: avoid | search | both (search and both need a light)")
        if render_mode not in (None, "rgb_array"):
            raise ValueError("render_mode: None or 'rgb_array'")
        self.render_mode, self.reward_kind, self.action_kind, self.observation_kind = (
            render_mode,
            reward,
            actions,
            observation,
        )
        self.metadata = {**self.metadata, "render_fps": 1.0 / p.iteration_s}  # one frame per step
        self.action_table = self._action_table()
        if actions == "command":
            self.action_space: gym.Space = gym.spaces.Box(-1.0, 1.0, shape=(3,), dtype=np.float32)
        else:
            self.action_space = gym.spaces.Discrete(len(self.action_table))
        n_fuzzy = N_OA_RULES + N_TS_RULES if observation == "fuzzy" else 0
        high = np.concatenate([np.full(5, SENSOR_MAX), np.ones(n_fuzzy)]).astype(np.float32)
        self.observation_space = gym.spaces.Box(np.zeros_like(high), high, dtype=np.float32)
        self.arena = load_arena(p.arena)
        self._world: Any = None  # built at the first reset, in the process that steps the env
        self._ep: nav.NavEpisode | None = None
        self._episodes = 0
        self._camera: Any = None

    @property
    def max_episode_steps(self) -> int:
        """FQL iterations to the task's timeout: ceil(timeout_s / iteration_s), `seastar_nav.NavEpisode.max_iters`."""
        return int(math.ceil(self.params.timeout_s / self.params.iteration_s))

    def _action_table(self) -> np.ndarray:
        """(n, 3) body commands of the discrete action set (bounded as the FQL behaviours use them); empty for
        continuous commands."""
        p = self.params
        oa, ts = [a.action() for a in p.oa_actions], [a.action() for a in p.ts_actions]
        acts = {"avoid": oa, "search": ts, "union": list(monolithic_actions(oa, ts)), "command": []}[self.action_kind]
        return np.array([a.bounded().vector for a in acts], dtype=np.float64).reshape(-1, 3)

    def command(self, action: Any) -> np.ndarray:
        """The (forward, lateral, turn) body command of an action."""
        if self.action_kind == "command":
            return np.clip(np.asarray(action, dtype=np.float64).reshape(3), -1.0, 1.0)
        return self.action_table[int(action)]

    def _obs(self, ep: nav.NavEpisode) -> np.ndarray:
        """The last sensor sample (and, for observation="fuzzy", the rules' firing strengths over it)."""
        x = [np.concatenate([ep.ir, ep.light])]
        if self.observation_kind == "fuzzy":
            x.append(firing_strengths([s.memberships(v) for s, v in zip(oa_partitions(), ep.ir, strict=True)]))
            x.append(firing_strengths([s.memberships(v) for s, v in zip(ts_partitions(), ep.light, strict=True)]))
        return np.concatenate(x).astype(np.float32)

    def _info(self, ep: nav.NavEpisode, o: nav.Outcome | None = None) -> dict[str, Any]:
        """Pose, time, the light's place, and (after a step) the iteration's measures and both rewards."""
        info: dict[str, Any] = {
            "x_m": ep.pose.x_m,
            "y_m": ep.pose.y_m,
            "yaw_rad": ep.pose.yaw_rad,
            "time_s": ep.t_s,
            "light_x_m": ep.cur.flame_xyz[0],
            "light_y_m": ep.cur.flame_xyz[1],
        }
        if o is not None:
            info.update(
                d_s_ir=o.max_ir,
                d_s_light=o.max_light,
                collision=o.collided,
                reward_avoid=o.r_oa,
                reward_search=o.r_ts,
                feet_on_ground=o.feet,
                min_feet_on_ground=o.min_feet,
                finish=ep.finish if o.ended else "",
            )
        return info

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[np.ndarray, dict[str, Any]]:
        """The task's episode start (nav.reset): the arena rebuilt, the robot at its jittered home, first sample
        (draws from the env's generator)."""
        super().reset(seed=seed)
        from legbots_cli.sim.world import World

        if self._world is None:
            self._world = World(nav.world_settings(self.params))
        self._episodes += 1
        self._ep = nav.reset(self._episodes, self.params, self.arena, self._world, {}, self.np_random)
        return self._obs(self._ep), self._info(self._ep)

    def step(self, action: Any) -> tuple[np.ndarray, float, bool, bool, dict[str, Any]]:
        """One FQL iteration of the task (nav.act) with the agent's command; reward eq. (8), (9) or their sum."""
        ep = self._ep
        if ep is None:
            raise RuntimeError("call reset() before step()")
        ep.it += 1
        o = nav.act(ep, self.command(action))
        reward = {"avoid": o.r_oa, "search": o.r_ts, "both": monolithic_reward(o.r_oa, o.r_ts)}[self.reward_kind]
        return self._obs(ep), float(reward), bool(o.ended), False, self._info(ep, o)

    def close(self) -> None:
        """Close the world (if one was built)."""
        if self._world is not None:
            self._world.close()
            self._world = None
            self._ep = None


def make(**kwargs: Any) -> gym.Env:
    """`gymnasium.make`'s entry point: the env in a TimeLimit at its own timeout (`max_episode_steps`)."""
    env = SeaStarLightEnv(**kwargs)
    return time_limited(env, env.max_episode_steps)
