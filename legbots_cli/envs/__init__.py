"""Gymnasium environments of the legbots robots, registered on import: `gymnasium.make("legbots/NxtCandle-v0")`.

    import gymnasium as gym, legbots_cli.envs  # noqa: F401  (registers the ids below)
    env = gym.make("legbots/HexapodGait-v0", reward="fuzzy_lambda", max_moves=50)

In a subprocess (gymnasium.vector.AsyncVectorEnv) use "legbots_cli.envs:legbots/NxtCandle-v0": the prefix makes
gymnasium import this module there first. Each environment builds its PyBullet world lazily, at the first `reset`, inside the process that steps it (so a
vector env's subprocesses each own one world), and is reproducible under `reset(seed=...)`.
"""

from __future__ import annotations

import gymnasium

ENV_IDS: dict[str, str] = {
    "legbots/NxtCandle-v0": "legbots_cli.envs.nxt_candle:NxtCandleEnv",
    "legbots/HexapodGait-v0": "legbots_cli.envs.hexapod_gait:HexapodGaitEnv",
    "legbots/SeaStarLight-v0": "legbots_cli.envs.seastar_light:SeaStarLightEnv",
}
MAX_EPISODE_STEPS: dict[str, int] = {  # control steps; gymnasium's TimeLimit truncates there, no env truncates itself
    "legbots/NxtCandle-v0": 200,  # 10 s at 0.05 s per control step
    "legbots/SeaStarLight-v0": 100,  # 120 s at 1.2 s per FQL iteration (the task's timeout)
}

for _id, _entry in ENV_IDS.items():
    if _id not in gymnasium.registry:
        gymnasium.register(id=_id, entry_point=_entry, max_episode_steps=MAX_EPISODE_STEPS.get(_id))
