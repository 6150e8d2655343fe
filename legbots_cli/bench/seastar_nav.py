"""Navigation part of `legbots bench seastar`: CPU seconds per simulated second and real-time factor of sea-star
navigation episodes (experiments/seastar_learning.yaml's cells, run by the task's own episode code) per physics
setting: today's 1/240 s with 50 solver iterations and the candidates of the issue-32 study.

Each unit's world is opened here with the setting's time step and solver iterations (the unit's `dt_s`; the
iterations given by the bench), and its episodes are `tasks.seastar_nav.run_episode`, the function the task's `run`
loops over: the same episodes, seeds and tables as `legbots run` at that setting. Costs are this process's CPU time
(what one core pays, whatever else runs on the machine) and wall time of the episodes: each episode's arena, robot
and settling, the walk, the sensing and the learning. The simulated time is the episodes' `duration_s` (the settling
before each episode is not counted as simulated time, its cost is). Opening the unit's world (a PyBullet client,
once per unit of 15 episodes in seastar_learning) is reported on its own row."""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Any

import numpy as np

from legbots_cli.config.arena import load_arena
from legbots_cli.config.experiment import load_experiment
from legbots_cli.config.paths import data_dir
from legbots_cli.contracts import Unit
from legbots_cli.execution.units import expand_units
from legbots_cli.sim.world import World, WorldSettings
from legbots_cli.tasks import seastar_nav as nav

# (tag, dt_s, solver iterations): today's setting, then the candidates the convergence study weighs (issue 32), and
# its reference (1/480 s, 100 iterations), the only setting that passed every outcome criterion (seastar_physics.csv)
NAV_SETTINGS: tuple[tuple[str, float, int], ...] = (
    ("dt480_it100", 1.0 / 480.0, 100),
    ("dt240_it50", 1.0 / 240.0, 50),
    ("dt120_it50", 1.0 / 120.0, 50),
    ("dt120_it20", 1.0 / 120.0, 20),
)
NAV_COORDINATORS: tuple[str, ...] = ("hybrid", "monolithic", "hand")  # learn: true; hand is the ladder's ceiling
NAV_EPISODES: int = 2  # episodes per unit (one robot per cell, its q-tables kept)
NAV_TIMEOUT_S: float = 40.0  # the registered timeout of seastar_learning, s


@dataclass(frozen=True)
class NavCost:
    """What one unit's episodes cost: CPU and wall seconds, the simulated seconds they covered, and the CPU seconds
    of opening the unit's world (once per unit, whatever its episodes: not an episode's cost)."""

    cpu_s: float
    wall_s: float
    sim_s: float
    open_cpu_s: float = 0.0


def nav_units(dt_s: float, n_episodes: int = NAV_EPISODES, timeout_s: float = NAV_TIMEOUT_S) -> list[Unit]:
    """One unit per coordinator of seastar_learning (learn: true) at time step dt_s, seeded as the file seeds them."""
    exp = load_experiment(
        data_dir("experiments") / "seastar_learning.yaml",
        profile="paper",
        overrides=[
            f"coordinator=[{', '.join(NAV_COORDINATORS)}]",
            "learn=[true]",
            f"n_episodes={n_episodes}",
            f"timeout_s={timeout_s!r}",
            f"dt_s={dt_s!r}",
        ],
        replicates=1,
    )
    return expand_units(exp)


def run_nav_unit(unit: Unit[nav.Params], solver_iterations: int) -> tuple[list[dict[str, Any]], NavCost]:
    """Run a navigation unit's episodes in a world of its dt_s and `solver_iterations`: their rows of the episodes
    table and what they cost."""
    p = unit.params
    arena, fql, rng = load_arena(p.arena), nav.make_behaviors(p), np.random.default_rng(unit.seed)
    c0 = time.process_time()
    world = World(WorldSettings(dt_s=p.dt_s, solver_iterations=solver_iterations))
    opened = time.process_time() - c0
    try:
        c0, t0 = time.process_time(), time.perf_counter()
        rows = [nav.run_episode(unit, e, p, arena, world, fql, rng)[0] for e in range(1, p.n_episodes + 1)]
        cpu, wall = time.process_time() - c0, time.perf_counter() - t0
    finally:
        world.close()
    return rows, NavCost(cpu, wall, float(sum(r["duration_s"] for r in rows)), opened)


def _rows(name: str, costs: list[NavCost]) -> list[dict]:
    """Rows (metric, value, unit) of one setting (and coordinator): CPU-s per simulated s, real-time factors."""
    cpu, wall, sim = (sum(getattr(c, f) for c in costs) for f in ("cpu_s", "wall_s", "sim_s"))
    return [
        {"metric": f"seastar_nav_simulated_s_{name}", "value": round(sim, 1), "unit": "s"},
        {"metric": f"seastar_nav_cpu_s_per_sim_s_{name}", "value": round(cpu / sim, 4), "unit": "s/s"},
        {"metric": f"seastar_nav_real_time_factor_{name}_cpu_time", "value": round(sim / cpu, 1), "unit": "x"},
        {"metric": f"seastar_nav_real_time_factor_{name}", "value": round(sim / wall, 1), "unit": "x"},
    ]


def nav_rows(n_episodes: int = NAV_EPISODES, timeout_s: float = NAV_TIMEOUT_S) -> list[dict]:
    """Rows (metric, value, unit) per setting: all coordinators pooled, then each coordinator alone."""
    nav._robot_api()  # the robot's modules imported before any timing (a worker imports them once)
    rows: list[dict] = []
    for tag, dt_s, iterations in NAV_SETTINGS:
        units = nav_units(dt_s, n_episodes, timeout_s)
        costs = [run_nav_unit(u, iterations)[1] for u in units]
        rows += _rows(tag, costs)
        opened = sum(c.open_cpu_s for c in costs) / len(costs)
        rows.append({"metric": f"seastar_nav_world_open_cpu_s_{tag}", "value": round(opened, 4), "unit": "s"})
        for u, c in zip(units, costs, strict=True):
            rows += _rows(f"{tag}_{u.params.coordinator}", [c])
    return rows
