"""`legbots/HexapodGait-v0`: the hexapod's 729-state gait space of thesis 003 ch. 5 as a Gymnasium env."""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np

from legbots_cli.envs.arguments import task_params
from legbots_cli.fuzzy.rewards import reward_one as gait_reward
from legbots_cli.gait.cache import Transition, TransitionCache
from legbots_cli.gait.feasible import feasible_mask
from legbots_cli.gait.states import N_ACTIONS, N_STATES
from legbots_cli.tasks.gait_learning import Params, sim_settings, transition_key


class HexapodGaitEnv(gym.Env):
    """Leg-sequencing moves of the hexapod, one Sim(s, a) per step.

    ## Description

    The six-legged robot of thesis 003 (ch. 5) choosing its next leg configuration: the gait-learning task's
    state space (`legbots_cli.tasks.gait_learning`) with an agent in place of its Q-learner. A step runs
    Sim(s, a) in PyBullet (Algorithm 1 line 8), memoised in the same content-addressed transition cache as the
    task (`cache_dir`, e.g. runs/cache, shares the runs' transitions), and pays the chosen reward of the move.

    ## Action Space

    `Discrete(729)`: the next leg configuration (eq. 5.3). `info["action_mask"]` (int8, 729) marks the feasible
    actions of §5.2 (positive leg cycling); pass it to `action_space.sample(mask=...)` or your own policy.

    ## Observation Space

    `Discrete(729)`: the leg configuration (eq. 5.1), six legs of three states each, the one actually reached
    (a faulty leg may not follow the command).

    ## Rewards

    `reward`: `"functional"` (eq. 5.6), `"fuzzy6"` or `"fuzzy_lambda"` (default; the fuzzy rewards of §5.3, in
    [-1, 1]) of the move's body displacement (m) and tilts (rad); an infeasible action leaves the robot where it
    is and pays `infeasible_reward` (default -1).

    ## Starting State

    s0 = 000000 (all legs lifted, as in the thesis), or the configuration `s0`.

    ## Episode End

    Never terminated (the thesis's learning has no terminal state); truncated by the env itself after
    `max_moves` moves (default 100), so `max_episode_steps` is not registered for it.

    ## Arguments

    - `reward`: `"functional"` | `"fuzzy6"` | `"fuzzy_lambda"`.
    - `max_moves`: moves per episode (>= 1).
    - `faults`: limp legs, 1..6 (e.g. `(2,)`).
    - `cache_dir`: folder of the transition cache (None: in memory only).
    - `infeasible_reward`: paid for a masked action.
    - `s0`: the start configuration, 0..728.
    - `render_mode`: `None` or `"rgb_array"` (the robot standing, settled, in the current configuration, seen from
      behind and above).
    - any knob of the gait-learning task (`tasks.params.hexapod`: simulation settings, `reward_scales`, ...) as a
      keyword; an unknown keyword is a TypeError naming the nearest valid one, a bad value a ValueError naming
      the field.

    ```python
    env = gymnasium.make("legbots/HexapodGait-v0", reward="fuzzy_lambda", max_moves=60, cache_dir="runs/cache")
    ```
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 4}

    def __init__(
        self,
        reward: str = "fuzzy_lambda",
        max_moves: int = 100,
        faults: tuple[int, ...] = (),
        cache_dir: str | None = None,
        infeasible_reward: float = -1.0,
        s0: int = 0,
        render_mode: str | None = None,
        **kwargs: Any,
    ) -> None:
        """Validate the task parameters like the task's; the simulator is built at the first cache miss or frame."""
        self.params = task_params(HexapodGaitEnv, Params, {"reward": reward, "faults": list(faults), **kwargs})
        if max_moves < 1 or not 0 <= s0 < N_STATES:
            raise ValueError("max_moves >= 1 and 0 <= s0 < 729")
        if render_mode not in (None, "rgb_array"):
            raise ValueError("render_mode: None or 'rgb_array'")
        self.render_mode = render_mode
        self.max_moves = int(max_moves)
        self.infeasible_reward = float(infeasible_reward)
        self.s0 = int(s0)
        self.observation_space = gym.spaces.Discrete(N_STATES)
        self.action_space = gym.spaces.Discrete(N_ACTIONS)
        self._mask = feasible_mask()
        self._cache = TransitionCache(cache_dir, transition_key(self.params))
        self._sim: Any = None  # the PyBullet transition simulator, built at the first cache miss (in this process)
        self._s = self.s0
        self._moves = 0

    def action_mask(self, s: int | None = None) -> np.ndarray:
        """int8 (729,): 1 where an action is feasible in state s (default: the current state)."""
        return self._mask[self._s if s is None else s].astype(np.int8)

    def _simulator(self) -> Any:
        """The PyBullet transition simulator of this process (built once)."""
        if self._sim is None:
            from legbots_cli.gait.transition import TransitionSimulator

            self._sim = TransitionSimulator(sim_settings(self.params), tuple(self.params.faults))
        return self._sim

    def _simulate(self, s: int, a: int) -> Transition:
        """Sim(s, a) in PyBullet (a cache miss)."""
        return self._simulator()(s, a)

    def transition(self, s: int, a: int) -> Transition:
        """Sim(s, a), from the cache or simulated once."""
        return self._cache.get(s, a, self._simulate)

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None) -> tuple[int, dict[str, Any]]:
        """Back to s0 (the thesis's all-lifted start unless given another)."""
        super().reset(seed=seed)
        self._s = self.s0
        self._moves = 0
        return self._s, {"action_mask": self.action_mask()}

    def step(self, action: Any) -> tuple[int, float, bool, bool, dict[str, Any]]:
        """One move s -> a: Sim(s, a) and its reward (§5.3), or `infeasible_reward` in place for a masked action."""
        a = int(action)
        s = self._s
        self._moves += 1
        truncated = self._moves >= self.max_moves
        if not self._mask[s, a]:
            return s, self.infeasible_reward, False, truncated, {"action_mask": self.action_mask(), "feasible": False}
        t = self.transition(s, a)
        p = self.params
        r = gait_reward(p.reward, t.dx_m, t.dy_m, t.dz_m, t.tx_rad, t.ty_rad, t.tz_rad, p.reward_scales)
        self._s = int(t.s_next)
        info = {
            "action_mask": self.action_mask(),
            "feasible": True,
            "fell": bool(t.fell),
            "dx_m": t.dx_m,
            "dy_m": t.dy_m,
            "yaw_change_rad": t.tz_rad,
        }
        return self._s, r, False, truncated, info

    def render(self) -> np.ndarray | None:
        """An RGB frame (H, W, 3) uint8 of the robot standing in the current configuration (PyBullet's software
        renderer); the simulator settles each state from its clean world, so a frame changes no later move."""
        if self.render_mode != "rgb_array":
            return None
        from legbots_cli.sim.camera import Camera

        sim = self._simulator()
        (x, y, _), quat = sim._start(self._s)  # restore (settling once) the robot standing in state s
        yaw = sim.world.euler_from_quaternion(quat)[2]
        return Camera.follow(x, y, yaw, distance_m=0.6, height_m=0.4).frame(sim.world)

    def close(self) -> None:
        """Write the cache's new transitions and close the simulator."""
        self._cache.flush()
        if self._sim is not None:
            self._sim.close()
            self._sim = None
