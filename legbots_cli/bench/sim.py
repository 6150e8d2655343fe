"""Physics benchmark: steps per second and real-time factor of the NXT driving in the complete arena."""

from __future__ import annotations

import time

import numpy as np
import pandas as pd

from legbots_cli.config.arena import load_arena
from legbots_cli.robots.nxt import NXT_MOUNTS, NxtRobot, Pose2D
from legbots_cli.sim.arena import build_arena
from legbots_cli.sim.sensors import SensorSuite
from legbots_cli.sim.world import World, WorldSettings

DT_S: float = 1.0 / 240.0  # the reach_target default physics step, s
CONTROL_PERIOD_S: float = 0.05  # the reach_target default control period, s


def bench_nxt(seconds: float = 20.0) -> pd.DataFrame:
    """Drive the NXT in a slow circle from home1 of `complete` for `seconds` of simulated time, reading all
    sensors each control period; report bare physics and sense-act throughput (rows: metric, value, unit)."""
    arena = load_arena("complete")
    home = arena.homes["home1"]
    rng = np.random.default_rng(0)
    n_sub = round(CONTROL_PERIOD_S / DT_S)
    n_ctrl = max(1, int(round(seconds / CONTROL_PERIOD_S)))
    with World(WorldSettings(dt_s=DT_S)) as world:
        built = build_arena(world, arena)
        robot = NxtRobot(world, Pose2D(home.x_m, home.y_m, home.heading_rad))
        sensors = SensorSuite(world, robot.body, built, mounts=NXT_MOUNTS)
        robot.set_wheels(0.3, 0.5)
        t0 = time.perf_counter()
        world.step(n_ctrl * n_sub)
        physics_wall = time.perf_counter() - t0

        t0 = time.perf_counter()
        for _ in range(n_ctrl):
            sensors.read(robot.pose2d(), rng)
            robot.set_wheels(0.3, 0.5)
            world.step(n_sub)
        loop_wall = time.perf_counter() - t0
    steps = n_ctrl * n_sub
    sim_s = steps * DT_S
    return pd.DataFrame(
        [
            {
                "metric": "physics steps per second (bare stepping)",
                "value": round(steps / physics_wall, 1),
                "unit": "steps/s",
            },
            {"metric": "real-time factor (bare stepping)", "value": round(sim_s / physics_wall, 1), "unit": "x"},
            {
                "metric": "physics steps per second (with sensing at 20 Hz)",
                "value": round(steps / loop_wall, 1),
                "unit": "steps/s",
            },
            {"metric": "real-time factor (with sensing at 20 Hz)", "value": round(sim_s / loop_wall, 1), "unit": "x"},
            {"metric": "simulated time per measurement", "value": round(sim_s, 2), "unit": "s"},
            {"metric": "physics time step", "value": round(DT_S, 6), "unit": "s"},
        ]
    )
