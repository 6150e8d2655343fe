"""FQL part of `legbots bench seastar`: fuzzy Q-learning iterations per second, and FQL's share of an episode's wall
time on the walking robot (target: under 2 %)."""

from __future__ import annotations

import time

import numpy as np
import pandas as pd

from legbots_cli.behaviors.seastar import OA_ACTIONS, TS_ACTIONS, FQLBehavior, oa_partitions, ts_partitions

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


def bench_fql(n: int = N_ITERATIONS, episode_s: float = EPISODE_S) -> pd.DataFrame:
    """Rows: FQL iterations/s for OA-FQL (27 rules x 5) and TS-FQL (9 x 10); FQL share of one learning episode."""
    from legbots_cli.tasks import seastar_nav as nav
    from legbots_cli.tasks.base import Unit, UnitContext

    rng = np.random.default_rng(0)
    rows = []
    oa = FQLBehavior.create("avoid", oa_partitions(), OA_ACTIONS, 0.2, 0.9, 0.1)
    ts = FQLBehavior.create("search", ts_partitions(), TS_ACTIONS, 0.2, 0.9, 0.1)
    for name, b in (("OA-FQL 27 rules x 5 actions", oa), ("TS-FQL 9 rules x 10 actions", ts)):
        rows.append({"measure": f"{name}: iterations/s (propose + TD update)", "value": _updates_per_s(b, 0.0, 1024.0,
                                                                                                       n, rng)})
    acc: dict[str, float] = {}

    def timer(what: str, seconds: float) -> None:
        acc[what] = acc.get(what, 0.0) + seconds

    p = nav.Params(n_episodes=1, timeout_s=episode_s, light="static", coordinator="hybrid")
    unit = Unit("bench_seastar_fql", "bench", 0, 0, 0, {}, p)
    t0 = time.perf_counter()
    out = nav.run(unit, UnitContext(rng=np.random.default_rng(1)), timer=timer)
    wall = time.perf_counter() - t0
    sim = float(out.tables["episodes"]["duration_s"].sum())
    rows.append({"measure": f"learning episode ({sim:.0f} s simulated): wall time, s", "value": wall})
    rows.append({"measure": "learning episode: real-time factor", "value": sim / wall})
    rows.append({"measure": "learning episode: FQL (behaviours, coordination, updates) share of wall time, %",
                 "value": 100.0 * acc.get("fql", 0.0) / wall})
    return pd.DataFrame(rows)
