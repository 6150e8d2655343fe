"""FQL part of `legbots bench seastar`: fuzzy Q-learning iterations per second, and FQL's share of an episode's wall
time on the walking robot (target: under 2 %)."""

from __future__ import annotations

import time

import numpy as np
import pandas as pd

from legbots_cli.behaviors.seastar import OA_ACTIONS, TS_ACTIONS, FQLBehavior, oa_partitions, ts_partitions
from legbots_cli.learning.fuzzy_q import FQLSettings

N_ITERATIONS: int = 20_000  # FQL iterations (propose + update) timed per behaviour
EPISODE_S: float = 30.0  # simulated length of the timed episode, s


def _updates_per_s(b: FQLBehavior, lo: float, hi: float, n: int, rng: np.random.Generator) -> float:
    """propose + commit + observe (one TD update) per second on uniform random sensor readings."""
    d = len(b.system.partitions)
    xs = rng.uniform(lo, hi, size=(n + 1, d))
    t0 = time.perf_counter()
    for i in range(n):
        b.commit(b.propose(xs[i], 1.0, rng))
        b.observe(float(rng.integers(-1, 2)), xs[i + 1])
    return n / (time.perf_counter() - t0)


def fql_rows(n: int = N_ITERATIONS, episode_s: float = EPISODE_S) -> list[dict]:
    """Rows (metric, value, unit): FQL iterations/s of OA-FQL (27 rules x 5) and TS-FQL (9 x 10), and FQL's share of
    one learning episode's wall time (the rows of `legbots bench seastar` that bench/seastar.py's fql_rows returns)."""
    from legbots_cli.contracts import Unit, UnitContext
    from legbots_cli.tasks import seastar_nav as nav

    rng = np.random.default_rng(0)
    rows = []
    oa = FQLBehavior.create("avoid", oa_partitions(), OA_ACTIONS, FQLSettings(0.2, 0.9, 0.1))
    ts = FQLBehavior.create("search", ts_partitions(), TS_ACTIONS, FQLSettings(0.2, 0.9, 0.1))
    for name, b in (("oa", oa), ("ts", ts)):
        rows.append(
            {
                "metric": f"seastar_fql_{name}_iterations_per_s",
                "value": round(_updates_per_s(b, 0.0, 1024.0, n, rng), 1),
                "unit": "1/s",
            }
        )
    acc: dict[str, float] = {}

    def timer(what: str, seconds: float) -> None:
        acc[what] = acc.get(what, 0.0) + seconds

    p = nav.Params(n_episodes=1, timeout_s=episode_s, light="static", coordinator="hybrid")
    unit = Unit("bench_seastar_fql", "bench", 0, 0, 0, {}, p)
    t0 = time.perf_counter()
    out = nav.run(unit, UnitContext(rng=np.random.default_rng(1)), timer=timer)
    wall = time.perf_counter() - t0
    sim = float(out.tables["episodes"]["duration_s"].sum())
    rows.append({"metric": "seastar_learning_episode_simulated_s", "value": round(sim, 1), "unit": "s"})
    rows.append({"metric": "seastar_learning_episode_wall_s", "value": round(wall, 3), "unit": "s"})
    rows.append({"metric": "seastar_learning_episode_real_time_factor", "value": round(sim / wall, 2), "unit": "x"})
    rows.append(
        {
            "metric": "seastar_fql_share_of_episode_wall_time",
            "value": round(100.0 * acc.get("fql", 0.0) / wall, 3),
            "unit": "%",
        }
    )
    return rows


def bench_fql() -> pd.DataFrame:
    """fql_rows as a table (for running this part alone)."""
    return pd.DataFrame(fql_rows())
