"""A gait policy walked in PyBullet as one continuous run (no resets between steps): distance, drift, tilt, falls.

Thesis 003 §5.6.3, Fig. 5.17: the greedy policy pi*(s) = argmax_a Q(s, a) (eq. 5.13) executed from s0 on the
dynamic model. Each step drives the servos from the state's to the action's configuration along the same trajectory as
Sim(s, a) (`TransitionSimulator.drive`) and reads the next state from the measured joints (so a faulty leg changes the path, as in learning).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np
import pandas as pd

from legbots_cli.contracts import Connection
from legbots_cli.gait.states import N_LEGS, decode, encode, label
from legbots_cli.gait.transition import SimSettings, TransitionSimulator, classify_legs

TRIPOD_CYCLE: tuple[int, ...] = tuple(encode(c) for c in ([0, 2] * 3, [1, 2] * 3, [2, 0] * 3, [2, 1] * 3))


def tripod_policy() -> Callable[[int], int]:
    """The half-cycle tripod gait in the thesis's 3-state language: tripods A = {1,3,5} and B = {2,4,6} half a cycle
    apart, four moves per cycle 020202 -> 121212 -> 202020 -> 212121 -> 020202 (A lands in front while B stays
    back; A pushes while B lifts; B lands in front while A stays back; B pushes while A lifts), so one tripod is on
    the ground through every move. Every move is feasible (each leg stays or advances one step of the cycle).

    From any other state: if a cycle state matches five legs (one leg off its tripod, e.g. a limp one), the other
    legs go on to its successor; else to the first cycle state one feasible move reaches (cycle order); else every
    leg steps toward its value in the successor of the cycle state that matches the most legs (ties: cycle order).
    So from s0 = 000000 the robot stands up on all six (111111) and enters at 121212, and a leg that cannot follow
    does not stop the other five. A leg that cannot reach its target in one feasible move advances one step."""
    cycle = [decode(c) for c in TRIPOD_CYCLE]

    def reachable(frm: tuple[int, ...], to: tuple[int, ...]) -> bool:
        return frm != to and all(t in (f, (f + 1) % 3) for f, t in zip(frm, to, strict=True))

    def toward(legs: tuple[int, ...], target: tuple[int, ...]) -> int:
        out = [t if t in (f, (f + 1) % 3) else (f + 1) % 3 for f, t in zip(legs, target, strict=True)]
        return encode(out) if tuple(out) != legs else encode([(f + 1) % 3 for f in legs])

    def pi(s: int) -> int:
        legs = decode(s)
        if s in TRIPOD_CYCLE:
            return TRIPOD_CYCLE[(TRIPOD_CYCLE.index(s) + 1) % len(TRIPOD_CYCLE)]
        match = [sum(x == y for x, y in zip(legs, c, strict=True)) for c in cycle]
        best = max(range(len(cycle)), key=lambda i: (match[i], -i))
        if match[best] == N_LEGS - 1:
            return toward(legs, cycle[(best + 1) % len(cycle)])
        for c in cycle:
            if reachable(legs, c):
                return encode(c)
        return toward(legs, cycle[(best + 1) % len(cycle)])

    return pi


FRAME_STEPS: int = 4  # physics steps between two on_step calls inside a move (replay only)


def walk(
    policy: Callable[[int], int],
    steps: int,
    settings: SimSettings,
    faults: tuple[int, ...] = (),
    s0: int = 0,
    on_step: Callable[[Any, dict], None] | None = None,
    episode: int = 1,
    name: str = "gait",
    connection: Connection = "direct",
) -> pd.DataFrame:
    """Execute `policy` for `steps` actions from s0 in one world; one row per step (pose after the step).

    `on_step(world, info)` (replay only) is called every FRAME_STEPS physics steps, pose relative to the start."""
    sim = TransitionSimulator(settings, faults, connection=connection)
    try:
        robot = sim.robot
        robot.place(sim.state_angles[np.arange(N_LEGS), list(decode(s0))])
        sim.world.step(int(round(settings.settle_s / settings.dt_s)))
        pos0, _ = robot.trunk_pose()
        rows = []
        s = s0
        t0 = sim.world.t_s
        for k in range(steps):
            a = policy(s)
            on_frame = None
            if on_step is not None:

                def on_frame(_done: int, k: int = k, s: int = s, a: int = a) -> None:
                    pos_k, quat_k = robot.trunk_pose()
                    on_step(
                        sim.world,
                        {
                            "episode": episode,
                            "t_s": sim.world.t_s - t0,
                            "x_m": pos_k[0] - pos0[0],
                            "y_m": pos_k[1] - pos0[1],
                            "yaw_rad": sim.world.euler_from_quaternion(quat_k)[2],
                            "step": k + 1,
                            "label": f"{name}: move {k + 1}/{steps} {label(s)} -> {label(a)}",
                        },
                    )

            sim.drive(s, a, on_frame, FRAME_STEPS)
            pos, quat = robot.trunk_pose()
            roll, pitch, yaw = sim.world.euler_from_quaternion(quat)
            s_next = encode(classify_legs(robot.joint_angles(), sim.state_angles))
            rows.append(
                {
                    "step": k + 1,
                    "time_s": sim.world.t_s,
                    "state": s,
                    "action": a,
                    "next_state": s_next,
                    "x_m": pos[0] - pos0[0],
                    "y_m": pos[1] - pos0[1],
                    "z_m": pos[2],
                    "roll_rad": roll,
                    "pitch_rad": pitch,
                    "yaw_rad": yaw,
                    "fallen": robot.fallen(),
                    "feet_down": int(robot.foot_contacts().sum()),
                }
            )
            s = s_next
        return pd.DataFrame(rows)
    finally:
        sim.close()


def summarise(steps: pd.DataFrame) -> dict[str, float]:
    """Distance in +x, lateral drift, peak tilt, falls and speed of one walk; the heading also unwrapped (summed
    over the moves, so a walk that turns more than pi shows it), and the period of its state sequence."""
    from legbots_cli.gait.optimal import trailing_cycle

    last = steps.iloc[-1]
    tilt = np.sqrt(steps["roll_rad"] ** 2 + steps["pitch_rad"] ** 2)
    return {
        "distance_x_m": float(last["x_m"]),
        "drift_y_m": float(last["y_m"]),
        "heading_change_rad": float(last["yaw_rad"]),
        "heading_unwrapped_rad": float(np.unwrap(np.r_[0.0, steps["yaw_rad"].to_numpy(float)])[-1]),
        "cycle_length": trailing_cycle(steps["state"].to_numpy()),
        "max_tilt_rad": float(tilt.max()),
        "fallen": bool(steps["fallen"].any()),
        "duration_s": float(last["time_s"]),
        "speed_x_m_s": float(last["x_m"] / last["time_s"]) if last["time_s"] > 0 else 0.0,
        "distinct_states": int(steps["state"].nunique()),
    }


def random_feasible_policy(rng: np.random.Generator) -> Callable[[int], int]:
    """A control policy: for every state one feasible action drawn uniformly (fixed for the walk), so it is
    walked exactly like a learned greedy policy; every feasible action moves legs along the positive cycle."""
    from legbots_cli.gait.feasible import feasible_mask
    from legbots_cli.gait.states import N_STATES

    mask = feasible_mask()
    table = np.array([int(np.flatnonzero(mask[s])[rng.integers(int(mask[s].sum()))]) for s in range(N_STATES)])
    return lambda s: int(table[s])
