"""Benchmark of the hexapod: physics steps per second while walking, and vectorised IK leg solutions per second."""

from __future__ import annotations

import time

import numpy as np
import pandas as pd

from legbots_cli.robots.hexapod.gait import TRIPOD, plan_gait
from legbots_cli.robots.hexapod.geometry import load_geometry
from legbots_cli.robots.hexapod.kinematics import leg_ik, world_ik
from legbots_cli.robots.hexapod.robot import Hexapod, add_ground
from legbots_cli.robots.hexapod.states import rest_leg_vectors
from legbots_cli.sim.world import World, WorldSettings

CONTROL_STEPS: int = 2  # physics steps per servo update, as in tasks/hexapod_episode.py


def _physics_rate(n_steps: int) -> tuple[float, float]:
    """(physics steps/s with servo updates every CONTROL_STEPS, steps/s of bare stepSimulation) for a tripod walk."""
    geom = load_geometry()
    with World() as world:
        dt = world.settings.dt_s
        plan = plan_gait(TRIPOD, geom, 2.0, 0.08, 0.03, n_steps * dt, CONTROL_STEPS * dt)
        add_ground(world)
        robot = Hexapod(world, geom)
        robot.stand(plan.q[0], settle_s=0.2)
        t0 = time.perf_counter()
        for k in range(1, plan.t_s.size):
            robot.set_joint_targets(plan.q[k])
            world.step(CONTROL_STEPS)
        walking = CONTROL_STEPS * (plan.t_s.size - 1) / (time.perf_counter() - t0)
        t0 = time.perf_counter()
        world.step(n_steps)
        bare = n_steps / (time.perf_counter() - t0)
    return walking, bare


def _ik_rate(n_poses: int, repeats: int, seed: int) -> tuple[float, float]:
    """(leg IK solutions/s of eqs. 3.14-3.20, with the trunk transform 3.1-3.8 included) on random reachable feet."""
    geom = load_geometry()
    rng = np.random.default_rng(seed)
    rest = rest_leg_vectors(geom)
    legs = rest[None] + rng.uniform(-0.02, 0.02, size=(n_poses, 6, 3))
    best_leg = best_world = 0.0
    pose = np.zeros((n_poses, 6))
    pose[:, 2] = geom.stance_z_m
    pose[:, 3:] = rng.uniform(-0.05, 0.05, size=(n_poses, 3))
    tips = legs + geom.hips + pose[:, None, :3]
    for _ in range(repeats):
        t0 = time.perf_counter()
        leg_ik(legs, geom)
        best_leg = max(best_leg, 6 * n_poses / (time.perf_counter() - t0))
        t0 = time.perf_counter()
        world_ik(tips, pose, geom, check=False)
        best_world = max(best_world, 6 * n_poses / (time.perf_counter() - t0))
    return best_leg, best_world


def bench_hexapod(n_steps: int = 4800, n_poses: int = 200_000, repeats: int = 3, seed: int = 0) -> pd.DataFrame:
    """Rows (metric, value, unit)."""
    walking, bare = _physics_rate(n_steps)
    leg, whole = _ik_rate(n_poses, repeats, seed)
    return pd.DataFrame(
        [
            {"metric": "hexapod_physics_steps_per_s_walking", "value": round(walking, 1), "unit": "1/s"},
            {"metric": "hexapod_physics_steps_per_s_bare", "value": round(bare, 1), "unit": "1/s"},
            {
                "metric": "hexapod_real_time_factor_walking",
                "value": round(walking * WorldSettings().dt_s, 2),
                "unit": "x",
            },
            {"metric": "ik_leg_solutions_per_s", "value": round(leg, 0), "unit": "1/s"},
            {"metric": "ik_leg_solutions_per_s_with_trunk_transform", "value": round(whole, 0), "unit": "1/s"},
        ]
    )
