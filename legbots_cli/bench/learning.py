"""Benchmark of the learning core: Q-updates and action selections per second (pure numpy, no physics)."""

from __future__ import annotations

import time

import numpy as np
import pandas as pd

from legbots_cli.learning.policies import epsilon_greedy
from legbots_cli.learning.q_learning import QLearner


def _rate(fn, n: int) -> float:
    """Calls per second of fn(i) over n calls (wall clock, perf_counter)."""
    t0 = time.perf_counter()
    for i in range(n):
        fn(i)
    return n / (time.perf_counter() - t0)


def bench_learning(n: int = 50_000, seed: int = 0) -> pd.DataFrame:
    """Rows (metric, value, unit): Q-update and epsilon-greedy rates on a small and on the 729 x 729 gait table."""
    rng = np.random.default_rng(seed)
    rows: list[tuple[str, float, str]] = []

    small = QLearner(4, 3, alpha=0.7, gamma=0.7)  # the NXT behaviours' size: 4 states
    ss, aa, rr = rng.integers(4, size=n).tolist(), rng.integers(3, size=n).tolist(), rng.normal(size=n).tolist()
    rows.append(("q_updates_per_s_4x3", _rate(lambda i: small.update(ss[i], aa[i], rr[i], ss[i - 1]), n), "1/s"))
    rows.append(
        ("egreedy_selections_per_s_3_actions", _rate(lambda i: epsilon_greedy(small.q[ss[i]], rng, 0.1), n), "1/s")
    )

    from legbots_cli.gait.feasible import feasible_mask  # the 729 x 729 feasible set of thesis §5.2

    mask = feasible_mask()
    big = QLearner(729, 729, alpha=0.5, gamma=0.9, mask=mask)
    idx = [np.flatnonzero(r) for r in mask]
    bs = rng.integers(729, size=n).tolist()
    ba = [int(idx[s][rng.integers(idx[s].size)]) for s in bs]
    rows.append(("q_updates_per_s_729x729_feasible", _rate(lambda i: big.update(bs[i], ba[i], rr[i], ba[i]), n), "1/s"))
    rows.append(
        (
            "egreedy_selections_per_s_729_masked",
            _rate(lambda i: epsilon_greedy(big.q[bs[i]], rng, 0.1, mask[bs[i]]), n),
            "1/s",
        )
    )
    return pd.DataFrame(rows, columns=["metric", "value", "unit"])


if __name__ == "__main__":
    print(bench_learning().to_string(index=False))
