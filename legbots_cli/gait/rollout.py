"""A gait policy walked in PyBullet as one continuous run (no resets between steps): distance, drift, tilt, falls.

Thesis 003 §5.6.3, Fig. 5.17: the greedy policy pi*(s) = argmax_a Q(s, a) (eq. 5.13) executed from s0 on the
dynamic model. Each step drives the servos to the action's configuration for the same move time as Sim(s, a)
and reads the next state from the measured joints (so a faulty leg changes the path, as in learning).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np
import pandas as pd

from legbots_cli.gait.states import N_LEGS, decode, encode, label
from legbots_cli.gait.transition import SimSettings, TransitionSimulator, classify_legs


def tripod_policy() -> Callable[[int], int]:
    """The tripod gait in the thesis's 3-state language: legs {1,3,5} and {2,4,6} cycle a third of a cycle apart.

    (A, B) = (lifted, front) -> (front, back) -> (back, lifted) -> (lifted, front) ..., every leg advancing one
    step of the positive cycle per action (a feasible action in every state); from any other state all legs step
    toward the nearest tripod state."""

    def pi(s: int) -> int:
        legs = decode(s)
        a_state, b_state = legs[0], legs[1]
        nxt_a, nxt_b = (a_state + 1) % 3, (b_state + 1) % 3
        if any(legs[i] != (a_state if i % 2 == 0 else b_state) for i in range(N_LEGS)) or a_state == b_state:
            a_state, b_state = 0, 1  # re-synchronise: aim at (lifted, front) via a feasible step per leg
            target = [a_state if i % 2 == 0 else b_state for i in range(N_LEGS)]
            out = [t if t in (legs[i], (legs[i] + 1) % 3) else (legs[i] + 1) % 3 for i, t in enumerate(target)]
            a = encode(out)
            return a if a != s else encode([(x + 1) % 3 for x in legs])
        return encode([nxt_a if i % 2 == 0 else nxt_b for i in range(N_LEGS)])

    return pi


FRAME_STEPS: int = 4  # physics steps between two on_step calls inside a move (replay only)


def _advance(world: Any, n: int, on_frame: Callable[[], None] | None) -> None:
    """Step the world n times; with a frame hook, in chunks of FRAME_STEPS (the same physics: World.step loops)."""
    if on_frame is None:
        world.step(n)
        return
    while n > 0:
        k = min(FRAME_STEPS, n)
        world.step(k)
        n -= k
        on_frame()


def walk(
    policy: Callable[[int], int],
    steps: int,
    settings: SimSettings,
    faults: tuple[int, ...] = (),
    s0: int = 0,
    on_step: Callable[[Any, dict], None] | None = None,
    episode: int = 1,
    name: str = "gait",
) -> pd.DataFrame:
    """Execute `policy` for `steps` actions from s0 in one world; one row per step (pose after the step).

    `on_step(world, info)` (replay only) is called every FRAME_STEPS physics steps, pose relative to the start."""
    sim = TransitionSimulator(settings, faults)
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
            robot.set_joint_targets(sim.state_angles[np.arange(N_LEGS), list(decode(a))])
            on_frame = None
            if on_step is not None:

                def on_frame(k: int = k, s: int = s, a: int = a) -> None:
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

            _advance(sim.world, sim.move_steps(s, a), on_frame)
            pos, quat = robot.trunk_pose()
            roll, pitch, yaw = sim.world.euler_from_quaternion(quat)
            s_next = encode(classify_legs(robot.joint_angles(), sim.state_angles))
            rows.append(
                {
                    "step": k + 1,
                    "time_s": sim.world.t_s,
                    "s": s,
                    "a": a,
                    "s_next": s_next,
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
    """Distance in +x, lateral drift, peak tilt, falls and speed of one walk."""
    last = steps.iloc[-1]
    tilt = np.sqrt(steps["roll_rad"] ** 2 + steps["pitch_rad"] ** 2)
    return {
        "distance_x_m": float(last["x_m"]),
        "drift_y_m": float(last["y_m"]),
        "heading_change_rad": float(last["yaw_rad"]),
        "max_tilt_rad": float(tilt.max()),
        "fell": bool(steps["fallen"].any()),
        "duration_s": float(last["time_s"]),
        "speed_x_m_s": float(last["x_m"] / last["time_s"]) if last["time_s"] > 0 else 0.0,
        "distinct_states": int(steps["s"].nunique()),
    }
