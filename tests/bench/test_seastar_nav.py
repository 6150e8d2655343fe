"""The navigation part of `legbots bench seastar` runs the task's own episodes: at the task's solver iterations its
episode rows are the task's, seed for seed; its units are seastar_learning's cells at the bench's time step."""

from __future__ import annotations

import numpy as np
import pandas as pd

from legbots_cli.bench.seastar_nav import NAV_COORDINATORS, nav_units, run_nav_unit
from legbots_cli.contracts import UnitContext
from legbots_cli.sim.world import WorldSettings
from legbots_cli.tasks import seastar_nav as nav


def test_the_benchs_episodes_are_the_tasks() -> None:
    units = nav_units(1.0 / 120.0, n_episodes=1, timeout_s=2.4)
    assert [u.params.coordinator for u in units] == list(NAV_COORDINATORS)
    assert all(u.params.dt_s == 1.0 / 120.0 and u.params.learn for u in units)
    unit = units[0]
    rows, cost = run_nav_unit(unit, WorldSettings().solver_iterations)  # the task's World: default iterations
    task = nav.run(unit, UnitContext(rng=np.random.default_rng(unit.seed))).tables["episodes"]
    pd.testing.assert_frame_equal(pd.DataFrame(rows), task, check_exact=True)
    assert cost.sim_s == float(task["duration_s"].sum()) > 0.0 and cost.cpu_s > 0.0
