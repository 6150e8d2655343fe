"""Gymnasium environments of the legbots robots, registered on import: `gymnasium.make("legbots/NxtCandle-v0")`.

    import gymnasium as gym, legbots_cli.envs  # noqa: F401  (registers the ids below)
    env = gym.make("legbots/NxtCandle-v0", actions="search", reward="search", timeout_s=30)

Each env's class docstring is in Gymnasium's form (description, spaces, rewards, start, end, arguments); examples of
all three: docs/envs.md.

In a subprocess (gymnasium.vector.AsyncVectorEnv) use "legbots_cli.envs:legbots/NxtCandle-v0": the prefix makes
gymnasium import this module there first. Each environment builds its PyBullet world lazily, at the first `reset`, inside the process that steps it (so a
vector env's subprocesses each own one world), and is reproducible under `reset(seed=...)`.
"""

from __future__ import annotations

import gymnasium

ENV_IDS: dict[str, str] = {  # id -> entry point (NxtCandle, SeaStarLight: the env in a TimeLimit at its timeout_s)
    "legbots/NxtCandle-v0": "legbots_cli.envs.nxt_candle:make",
    "legbots/HexapodGait-v0": "legbots_cli.envs.hexapod_gait:HexapodGaitEnv",
    "legbots/SeaStarLight-v0": "legbots_cli.envs.seastar_light:make",
}
# No registered max_episode_steps: an arena env's limit follows its own timeout_s (the entry point wraps the env in
# gymnasium's TimeLimit at ceil(timeout_s / step length); no env truncates itself), the gait env's is max_moves.

for _id, _entry in ENV_IDS.items():
    if _id not in gymnasium.registry:
        gymnasium.register(id=_id, entry_point=_entry)
