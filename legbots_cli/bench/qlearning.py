"""Benchmark of the NXT Q-learning task: wall time of one Table 2 unit and the share of it spent in learning."""

from __future__ import annotations

import contextlib
import time
from collections.abc import Iterator
from typing import cast

import numpy as np
import pandas as pd

from legbots_cli.behaviors.q_behaviors import QBehavior
from legbots_cli.config.experiment import load_experiment
from legbots_cli.contracts import Unit, UnitContext
from legbots_cli.tasks import q_navigation

TIMED = ("observe", "propose", "commit")  # the learning work of a control step: update, action selection, record


@contextlib.contextmanager
def _timed_learning(acc: dict[str, float]) -> Iterator[None]:
    """Wrap QBehavior's learning methods so their wall time and call counts accumulate in `acc`."""
    originals = {name: getattr(QBehavior, name) for name in TIMED}

    def wrap(name: str):
        fn = originals[name]

        def timed(self, *args, **kwargs):
            t0 = time.perf_counter()
            try:
                return fn(self, *args, **kwargs)
            finally:
                acc[name] = acc.get(name, 0.0) + time.perf_counter() - t0
                acc[name + "_n"] = acc.get(name + "_n", 0.0) + 1

        return timed

    try:
        for name in TIMED:
            setattr(QBehavior, name, wrap(name))
        yield
    finally:
        for name, fn in originals.items():
            setattr(QBehavior, name, fn)


def bench_qlearning(condition: int = 1, seed: int = 0) -> pd.DataFrame:
    """Run one unit of experiments/table2_learning_rate.yaml (paper profile; default alpha = 0.5) in-process.

    Rows (metric, value, unit): unit wall time, simulated time, learning share of the wall time
    (action selection + Q update + bookkeeping, target < 5 %), and Q-updates per second.
    """
    exp = load_experiment("table2_learning_rate")
    params = cast(q_navigation.Params, exp.condition_params[condition])
    unit = Unit(exp.name, "bench", condition, 0, seed, exp.conditions[condition], params)
    acc: dict[str, float] = {}
    with _timed_learning(acc):
        t0 = time.perf_counter()
        out = q_navigation.run(unit, UnitContext(rng=np.random.default_rng(seed)))
        wall = time.perf_counter() - t0
    learn_s = sum(acc.get(n, 0.0) for n in TIMED)
    n_updates = int(len(out.tables["learning"]))
    sim_s = float(out.tables["episodes"]["duration_s"].sum())
    return pd.DataFrame(
        [
            ("table2 unit wall time", round(wall, 3), "s"),
            ("table2 unit simulated time", round(sim_s, 1), "s"),
            ("table2 unit trials", int(params.n_trials), "trials"),
            ("learning share of the unit wall time", round(100.0 * learn_s / wall, 3), "%"),
            (
                "learning wall time per control step",
                round(1e6 * learn_s / max(acc.get("propose_n", 1.0), 1.0), 2),
                "us",
            ),
            ("Q-updates in the unit", n_updates, "updates"),
            (
                "Q-updates per second of learning time",
                round(acc.get("observe_n", 0.0) / max(acc.get("observe", 1e-12), 1e-12)),
                "1/s",
            ),
        ],
        columns=["metric", "value", "unit"],
    )


if __name__ == "__main__":
    print(bench_qlearning().to_string(index=False))
