"""The data dictionary of every result table: column name -> unit, meaning, what a missing value means.

One vocabulary for all tasks (`behavior`, `fault` = `none`/`leg2_limp`, `state`/`action`/`next_state`, `time_s`,
`fallen`, `experiment` in every table, `seed` as uint64). `write_parquet` stores each column's entry in the
Parquet schema metadata; docs/data.md is generated from this module (`python -m legbots_cli.results.schema`)."""

from __future__ import annotations

import re
from dataclasses import dataclass


@dataclass(frozen=True)
class Column:
    """One column: its unit ('' for none), meaning, and what a missing (NaN/empty) value means."""

    unit: str
    meaning: str
    missing: str = "never missing"


NOT_FINISHED = "NaN = not finished before the trial ended (timeout or stuck): read with `success`"

COLUMNS: dict[str, Column] = {
    # identity (every table)
    "experiment": Column("", "experiment name (the YAML file's `name`)"),
    "unit_index": Column("", "position of the unit in the expanded grid x replicates (fixes its seed)"),
    "unit_id": Column("", "stable hash of the unit's resolved spec; names its folder under units/"),
    "seed": Column(
        "uint64",
        "the unit's seed: numpy SeedSequence(root seed) keyed by the SHA-256 of its cell (grid values, canonical JSON) and its replicate, full 64 bits",
    ),
    "replicate": Column("", "replicate number within the condition, from 0"),
    "trial": Column("", "trial number of a Q-learning robot, from 1 (the Q-table is kept between trials)"),
    "iteration": Column("", "learning iteration (one Q update), from 1, counted over the whole unit"),
    "trial_iteration": Column("", "learning iteration within the trial, from 1"),
    "step": Column("", "action number of a walked gait policy, from 1"),
    "walk": Column("", "number of the walk among walks of the same gait in a unit (random controls 1..n; 0 else)"),
    # conditions
    "arena": Column("", "arena name (arenas/<name>.yaml)"),
    "home": Column("", "start pose name in the arena"),
    "coordinator": Column(
        "", "behaviour coordination: subsumption or motor_schema (NXT); hybrid, competitive or monolithic (sea-star)"
    ),
    "alpha": Column("", "Q-learning rate"),
    "gamma": Column("", "Q-learning discount factor"),
    "policy": Column("", "action selection of the NXT Q-learner (greedy, egreedy, ...)"),
    "learn": Column("", "which behaviour learns: avoid, search, or none (fixed Table 1 robot)"),
    "gait": Column("", "hexapod gait: tripod, wave (hexapod_walk); learned, tripod, random (gait_learning)"),
    "step_length_m": Column("m", "foot stroke relative to the trunk, Ls of eq. (1.1)"),
    "period_s": Column("s", "gait cycle time T"),
    "n_cycles": Column("", "gait cycles walked"),
    "duty_factor": Column("", "beta: fraction of the cycle a foot is on the ground"),
    "fault": Column("", "disabled legs: 'none', or 'leg<n>_<limp|locked>' joined by '+', e.g. 'leg2_limp'"),
    "selection": Column("", "gait-learning action selection: random, egreedy_<eps>, softmax, ucb"),
    "reward_kind": Column("", "gait-learning reward: functional (5.6), fuzzy6 or fuzzy_lambda (5.7)"),
    "iterations": Column("", "learning iterations: of the trial (Q-navigation episodes), of the unit (gait learning)"),
    # sea-star navigation (issue 9)
    "k": Column("", "Carreras hybrid-node exponent k (hybrid coordinator only)"),
    "light": Column("", "light source of the sea-star arena: none, static or moving"),
    "episode": Column("", "episode number of a unit, from 1"),
    "reward_search": Column(
        "",
        "sum of the target-search FQL rewards (eq. 9) in the episode",
        "NaN = no light in this condition (no target search)",
    ),
    "updates_avoid": Column("", "fuzzy Q-learning updates of the obstacle-avoidance module in the episode"),
    "updates_search": Column("", "fuzzy Q-learning updates of the target-search module in the episode"),
    "updates_fql": Column("", "fuzzy Q-learning updates of the monolithic learner in the episode (0 for the others)"),
    "coverage": Column("", "fraction of the arena's grid cells the robot visited in the episode"),
    "min_feet_on_ground": Column(
        "",
        "fewest feet on the ground at any step of the episode (sea-star steps: at any physics step of the iteration)",
    ),
    "below3_s": Column("s", "sea-star: time with fewer than 3 feet on the ground (physics steps x dt) in the row"),
    "touching": Column("", "sea-star: a wall or obstacle touches the robot at the end of the iteration"),
    "differs_other": Column(
        "", "sea-star: the other coordinator (hybrid <-> competitive) would have sent a different command"
    ),
    "a_avoid": Column("", "sea-star: activation of obstacle avoidance at the iteration's start, 0..1"),
    "a_search": Column("", "sea-star: activation of target search at the iteration's start, 0..1"),
    "escapes": Column("", "escape manoeuvres (full-turn iterations when stuck) the sea-star robot made in the episode"),
    # reach-target and Q-navigation episodes
    "success": Column("", "the episode reached its goal (candle: stop fired; obstacle task: goal line or stop)"),
    "time_to_target_s": Column(
        "s",
        "time from start until the stop behaviour fired at the candle",
        "NaN = not reached before the timeout (the report ranks it as slower than any time)",
    ),
    "finish": Column("", "how a trial ended: candle, goal_line, timeout or stalled"),
    "time_s": Column(
        "s",
        "simulated time since the start of the episode/trial (steps, learning, rollout); in "
        "Q-learning `episodes`, the time the trial finished",
        NOT_FINISHED + " (episodes only)",
    ),
    "duration_s": Column(
        "s", "simulated length of the episode/trial/walk (learning: of the iteration, the action held)"
    ),
    "path_length_m": Column("m", "length of the robot's axle-midpoint path"),
    "collisions": Column("", "contact onsets with walls or obstacles (the candle excluded)"),
    "min_clearance_m": Column("m", "smallest distance to a wall or obstacle, capped at 0.5 m"),
    "mean_abs_turn_rate_rad_s": Column("rad/s", "mean absolute yaw rate over control steps"),
    "sharp_turns": Column("", "onsets of a yaw rate above the sharp-turn threshold"),
    "mean_speed_m_s": Column("m/s", "path length / duration"),
    "final_distance_m": Column("m", "distance from the robot to the candle at the end"),
    "target_seen_frac": Column("", "fraction of control steps with a light sensor above the search threshold"),
    "target_lost_s": Column("s", "time after the first sighting with no light sensor above the threshold"),
    "start_x_m": Column("m", "start position x after the pose jitter"),
    "start_y_m": Column("m", "start position y after the pose jitter"),
    "start_yaw_rad": Column("rad", "start heading after the pose jitter"),
    "final_x_m": Column("m", "x at the end of the trial"),
    "final_y_m": Column("m", "y at the end of the trial"),
    "total_reward": Column("", "sum of the rewards of the trial's learning iterations"),
    "reward_avoid": Column("", "sum of the avoid behaviour's rewards in the trial"),
    "reward_seek": Column("", "sum of the search-target behaviour's rewards in the trial"),
    "control_steps": Column("", "control periods (sensing steps) of the trial"),
    "iterations_avoid": Column("", "learning iterations of the avoid behaviour in the trial"),
    "iterations_seek": Column("", "learning iterations of the search-target behaviour in the trial (Fig. 21's count)"),
    # NXT steps
    "x_m": Column("m", "position x (world frame; gait rollout: displacement from the start)"),
    "y_m": Column("m", "position y (world frame; gait rollout: displacement from the start)"),
    "z_m": Column("m", "trunk height"),
    "yaw_rad": Column("rad", "heading (yaw)"),
    "roll_rad": Column("rad", "trunk roll"),
    "pitch_rad": Column("rad", "trunk pitch"),
    "us_left_cm": Column("cm", "left ultrasonic reading, whole cm, 255 = no echo"),
    "us_right_cm": Column("cm", "right ultrasonic reading, whole cm, 255 = no echo"),
    "light_left": Column("counts", "left light sensor, NXT raw scale 0-1023"),
    "light_right": Column("counts", "right light sensor, NXT raw scale 0-1023"),
    "behavior": Column("", "the behaviour that drove the wheels (steps) or that learned (learning)"),
    "wheel_left_cmd": Column("", "left wheel command, fraction of the top wheel speed (0.50 m/s)"),
    "wheel_right_cmd": Column("", "right wheel command, fraction of the top wheel speed (0.50 m/s)"),
    "state_avoid": Column("", "sec. 3.1 state (0-3) of the avoid behaviour at that step"),
    "state_search": Column("", "sec. 3.1 state (0-3) of the search behaviour at that step"),
    # learning
    "state": Column("", "state s of the transition (NXT: 0-3 of sec. 3.1; hexapod: 0-728, base-3 leg states)"),
    "action": Column(
        "",
        "action a (NXT: index into the behaviour's action set; hexapod: 0-728)",
        "-1 in NXT steps = a fixed behaviour drove",
    ),
    "next_state": Column("", "state s' after the action"),
    "action_name": Column("", "name of the NXT action"),
    "reward": Column("", "reward of the transition (NXT: sec. 3.1 values; hexapod: eq. 5.6 or the fuzzy rewards)"),
    "cumulative_reward": Column("", "sum of the unit's rewards up to this iteration"),
    "collision": Column("", "a collision onset happened during this iteration"),
    "terminal": Column("", "the transition ended at the candle (no bootstrap)"),
    "q_delta": Column("", "change of Q(s, a) made by this update"),
    "td_change": Column("", "change of Q(s, a) made by this update (eq. 5.12)"),
    "explored_fraction": Column("", "share of the 45927 feasible pairs updated at least once so far"),
    "pairs_simulated": Column("", "feasible pairs whose transition the unit simulated or read from the cache"),
    # hexapod walking
    "forward_speed_m_s": Column("m/s", "displacement along the initial heading / walking time"),
    "forward_m": Column("m", "displacement along the initial heading"),
    "lateral_drift_m": Column("m", "displacement across the initial heading"),
    "yaw_change_rad": Column("rad", "heading change over the walk"),
    "max_tilt_rad": Column("rad", "largest trunk tilt sqrt(roll^2 + pitch^2) over the walk"),
    "mean_tilt_rad": Column("rad", "mean trunk tilt"),
    "mean_height_m": Column("m", "mean trunk height"),
    "support_fraction": Column("", "fraction of time the COM projection is inside the support polygon"),
    "fallen": Column("", "the trunk tilted past the fall limit (or touched the ground) at some point"),
    "predicted_speed_printed_m_s": Column("m/s", "eq. (1.1) as printed, V = Ls / (T beta)"),
    "predicted_speed_text_m_s": Column("m/s", "eq. (1.1) as the text's numbers, V = (Ls/T)(1 - beta)/beta"),
    "planned_max_joint_speed_rad_s": Column("rad/s", "fastest joint rate the IK plan commands"),
    "phase": Column("", "time / T modulo 1"),
    "supported": Column("", "the COM projection is inside the support polygon at this sample"),
    "com_x_m": Column("m", "centre of mass x"),
    "com_y_m": Column("m", "centre of mass y"),
    # gait learning walks
    "distance_x_m": Column("m", "displacement in +x (start heading) after the whole walk"),
    "drift_y_m": Column("m", "displacement across +x after the whole walk"),
    "heading_change_rad": Column("rad", "heading change over the walk"),
    "speed_x_m_s": Column("m/s", "distance_x_m / duration"),
    "distinct_states": Column("", "distinct states visited by the walk"),
    "feet_down": Column("", "feet on the ground after the step"),
}

PATTERNS: list[tuple[re.Pattern[str], Column]] = [
    (re.compile(r"q([1-6])([1-3])_rad"), Column("rad", "measured angle of leg i joint j (1 coxa, 2 femur, 3 tibia)")),
    (re.compile(r"q([1-6])([1-3])_target_rad"), Column("rad", "IK target angle of leg i joint j")),
    (re.compile(r"contact_([1-6])"), Column("", "foot of leg i on the ground (gap <= 1 mm)")),
    (re.compile(r"w_([a-z_]+)"), Column("", "motor-schema weight (activation) of that behaviour at the step")),
]

RETIRED: dict[str, str] = {
    "behaviour": "behavior",
    "faults": "fault",
    "s": "state",
    "a": "action",
    "s_next": "next_state",
    "t_s": "time_s",
    "fell": "fallen",
}


def describe(name: str) -> Column | None:
    """The dictionary entry of a column (patterns included); None if the column is not documented."""
    if name in COLUMNS:
        return COLUMNS[name]
    for pat, col in PATTERNS:
        if pat.fullmatch(name):
            return col
    return None


def parquet_metadata(columns: list[str]) -> dict[bytes, bytes]:
    """Schema-level key/values for a table: one 'legbots.column.<name>' entry per documented column."""
    out: dict[bytes, bytes] = {b"legbots.dictionary": b"docs/data.md (legbots_cli/results/schema.py)"}
    for c in columns:
        d = describe(c)
        if d is not None:
            out[f"legbots.column.{c}".encode()] = f"unit={d.unit or '-'}; {d.meaning}; missing: {d.missing}".encode()
    return out


def data_dictionary_md() -> str:
    """docs/data.md."""
    lines = [
        "# Data dictionary",
        "",
        "Generated from `legbots_cli/results/schema.py` by `python -m legbots_cli.results.schema > docs/data.md`"
        " (a test checks it is current). Every Parquet table of a run directory carries the same entries in "
        "its schema metadata (`legbots.column.<name>`).",
        "",
        "Tables: `episodes` (one row per episode / trial / walk), `steps` (sampled time series), `learning` "
        "(one row per learning iteration), `gait_rollout` (one row per walked gait action). Every table has "
        "`experiment`, `unit_index`, `unit_id`; `seed` is stored as uint64 (never float).",
        "",
        "| column | unit | meaning | missing value |",
        "|---|---|---|---|",
    ]
    for name, c in COLUMNS.items():
        lines.append(f"| `{name}` | {c.unit or '-'} | {c.meaning} | {c.missing} |")
    for pat, c in PATTERNS:
        lines.append(f"| `{pat.pattern}` (pattern) | {c.unit or '-'} | {c.meaning} | {c.missing} |")
    lines += [
        "",
        "Retired names (not used in any table): " + ", ".join(f"`{k}` -> `{v}`" for k, v in RETIRED.items()) + ".",
        "",
    ]
    return "\n".join(lines)


if __name__ == "__main__":
    print(data_dictionary_md(), end="")
