"""Benchmark of the sea-star walking by its legs: physics steps/s and real-time factor (wall clock and CPU time), and
of its navigation episodes per physics setting (bench/seastar_nav.py)."""

from __future__ import annotations

import math
import time

import pandas as pd

from legbots_cli.bench.seastar_nav import NAV_EPISODES, nav_rows
from legbots_cli.robots.seastar.mounts import Pose2D
from legbots_cli.robots.seastar.robot import CONTROL_STEPS, SeaStar, SeaStarCommand
from legbots_cli.sim.world import World, WorldSettings

WALK_COMMANDS: tuple[tuple[str, SeaStarCommand], ...] = (
    ("forward", SeaStarCommand(1.0, 0.0, 0.0)),
    ("rotate", SeaStarCommand(0.0, 0.0, 1.0)),
)


def _without_leg_shapes(world: World, robot: SeaStar) -> None:
    """Take the coxa, femur and tibia collision shapes out of the simulation (feet and body kept): what the leg
    links' collision shapes cost, for the bench only (a real leg would then pass through obstacles)."""
    feet = set(robot.foot_links)
    for link in range(world.num_joints(robot.body)):
        if link not in feet:
            world.set_collision_group(robot.body, link, 0, 0)


def _walk_rate(cmd: SeaStarCommand, sim_s: float, settings: WorldSettings) -> dict[str, float]:
    """Physics steps/s walking (gait + IK + servo updates + contact and fall checks every update) and bare
    stepSimulation, by wall clock and by this process's CPU time (what one core costs, whatever else runs on the
    machine), and the measured speed or turn rate, over sim_s s of walking after a one-cycle warm-up."""
    with World(settings) as world:
        world.load_urdf("plane.urdf")
        robot = SeaStar(world, Pose2D(0.0, 0.0, 0.0))
        robot.command(cmd)
        robot.advance(robot.geom.gait.period_s)  # warm-up cycle from standing
        p0 = robot.pose2d()
        moved, n_updates, wall, cpu = 0.0, 0, 0.0, 0.0
        prev = p0
        for _ in range(max(1, round(sim_s))):  # 1 s chunks, so the heading is unwrapped
            t0, c0 = time.perf_counter(), time.process_time()
            stats = robot.advance(1.0)
            wall += time.perf_counter() - t0
            cpu += time.process_time() - c0
            n_updates += stats.n_updates
            now = robot.pose2d()
            moved += math.remainder(now.yaw_rad - prev.yaw_rad, math.tau) if cmd.turn else now.x_m - prev.x_m
            prev = now
        n_steps = n_updates * CONTROL_STEPS
        t0, c0 = time.perf_counter(), time.process_time()
        world.step(n_steps)
        bare_wall, bare_cpu = time.perf_counter() - t0, time.process_time() - c0
        _without_leg_shapes(world, robot)
        c0 = time.process_time()
        world.step(n_steps)
        feet_only_cpu = time.process_time() - c0
    sim = n_updates * robot.control_dt_s
    return {
        "walking": n_steps / wall,
        "walking_cpu": n_steps / cpu,
        "bare": n_steps / bare_wall,
        "bare_cpu": n_steps / bare_cpu,
        "feet_only_cpu": n_steps / feet_only_cpu,
        "rate": moved / sim,
    }


def walking_rows(sim_s: float = 12.0) -> list[dict]:
    """Rows (metric, value, unit) for walking: steps/s, real-time factor, the measured speed of a command of 1."""
    settings = WorldSettings()
    rows = []
    for name, cmd in WALK_COMMANDS:
        r = _walk_rate(cmd, sim_s, settings)
        rate = r["rate"]
        rows += [
            {"metric": f"seastar_physics_steps_per_s_walking_{name}", "value": round(r["walking"], 1), "unit": "1/s"},
            {
                "metric": f"seastar_real_time_factor_walking_{name}",
                "value": round(r["walking"] * settings.dt_s, 2),
                "unit": "x",
            },
            {
                "metric": f"seastar_real_time_factor_walking_{name}_cpu_time",
                "value": round(r["walking_cpu"] * settings.dt_s, 2),
                "unit": "x",
            },
            {"metric": f"seastar_physics_steps_per_s_bare_{name}", "value": round(r["bare"], 1), "unit": "1/s"},
            {
                "metric": f"seastar_physics_steps_per_s_bare_{name}_cpu_time",
                "value": round(r["bare_cpu"], 1),
                "unit": "1/s",
            },
            {  # the ceiling of the walking rate at these settings: what the physics alone runs at
                "metric": f"seastar_real_time_factor_bare_{name}_cpu_time",
                "value": round(r["bare_cpu"] * settings.dt_s, 2),
                "unit": "x",
            },
            {
                "metric": f"seastar_physics_share_of_walking_{name}",
                "value": round(r["walking_cpu"] / r["bare_cpu"], 3),
                "unit": "1",
            },
            {
                "metric": f"seastar_physics_steps_per_s_bare_{name}_feet_only_collision_cpu_time",
                "value": round(r["feet_only_cpu"], 1),
                "unit": "1/s",
            },
        ]
        if cmd.turn:
            rows.append({"metric": "seastar_max_turn_rate_measured", "value": round(rate, 4), "unit": "rad/s"})
        else:
            rows.append({"metric": "seastar_max_speed_measured", "value": round(rate, 4), "unit": "m/s"})
    return rows


def bench_seastar(sim_s: float = 12.0, nav_episodes: int = NAV_EPISODES) -> pd.DataFrame:
    """Rows (metric, value, unit) of walking physics and of navigation episodes per physics setting (FQL
    updates/s: `legbots bench seastar_fql`)."""
    return pd.DataFrame(walking_rows(sim_s) + nav_rows(nav_episodes))
