"""Power of the pre-registered sea-star learning tests from a pilot run (issue 20): bootstrap the pilot's robots.

    python experiments/preregistration/seastar_power.py runs_pilot/seastar_learning/<run-id> [n ...]

Prints, per claim and n per arm, the share of resamples whose one-sided test reaches the level the report uses for
an inconclusive verdict's power: alpha / (2 m), m = 3 claims (C1, C2, F10), i.e. the Bonferroni bound of Holm."""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

from legbots_cli.report.rank_tests import paired_less
from legbots_cli.report.seastar_learning import N_SIM, POWER_SEED, etc_by_arm, sooner, thirds
from legbots_cli.report.verdicts import ALPHA, simulated_power
from legbots_cli.results.run import RunData

LEVEL = ALPHA / (2 * 3)


def main(run_dir: str, ns: list[int]) -> None:
    eps = RunData(Path(run_dir)).table("episodes")
    n_ep = int(eps["episode"].max())
    etc = etc_by_arm(eps)
    for arm, v in etc.items():
        g = eps[eps["coordinator"] == arm]
        print(
            f"{arm}: {v.size} robots, episodes to criterion {sorted(v.tolist())}, arrivals {int(g['success'].sum())}"
            f"/{len(g)} episodes, per episode {g.groupby('episode')['success'].mean().round(2).tolist()}"
        )
    print(f"one-sided level {LEVEL:.4f}, {N_SIM} resamples")
    for n in ns:
        row = [f"n = {n}"]
        for other in ("competitive", "monolithic"):
            if other in etc:
                p = simulated_power(
                    sooner(n_ep),
                    etc["hybrid"],
                    etc[other],
                    np.random.default_rng(POWER_SEED),
                    n_a=n,
                    n_b=n,
                    n_sim=N_SIM,
                    alpha=LEVEL,
                )
                row.append(f"hybrid vs {other} {p:.0%}")
        first, last = thirds(eps[eps["coordinator"] == "hybrid"])
        rng = np.random.default_rng(POWER_SEED)
        hits = 0
        for _ in range(N_SIM):
            i = rng.integers(0, first.size, n)
            q = paired_less(first[i], last[i]).p_value
            hits += bool(np.isfinite(q) and q < LEVEL)
        row.append(f"F10 {hits / N_SIM:.0%}")
        print(", ".join(row))


if __name__ == "__main__":
    main(sys.argv[1], [int(x) for x in sys.argv[2:]] or [10, 20, 25, 30, 40])
