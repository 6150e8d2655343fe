"""Power of the pre-registered sea-star learning tests from a pilot run (issue 20): bootstrap the pilot's robots.

    python -m legbots_cli.report.seastar_power runs_pilot/seastar_learning/<run-id> [n ...]

Prints, per claim and n per arm, the share of resamples whose one-sided test reaches the level the report uses for
an inconclusive verdict's power: alpha / (2 m), m = 3 claims (C1, C2, F10), i.e. the Bonferroni bound of Holm
(experiments/preregistration/seastar_learning.md). The tests are the report's own (report/seastar_learning.py)."""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pandas as pd

from legbots_cli import console
from legbots_cli.report.rank_tests import paired_less
from legbots_cli.report.seastar_learning import N_SIM, POWER_SEED, etc_by_arm, sooner, thirds
from legbots_cli.report.verdicts import ALPHA, resample_pairs, simulated_power
from legbots_cli.results.run import RunData

LEVEL: float = ALPHA / (2 * 3)  # one-sided level of each of the 3 claims' tests
DEFAULT_NS: tuple[int, ...] = (10, 20, 25, 30, 40)  # robots per arm, when none are given


def arm_lines(eps: pd.DataFrame) -> list[str]:
    """Per arm: robots, episodes to criterion, arrivals, the arrival share per episode."""
    out = []
    for arm, v in etc_by_arm(eps).items():
        g = eps[eps["coordinator"] == arm]
        out.append(
            f"{arm}: {v.size} robots, episodes to criterion {sorted(v.tolist())}, arrivals {int(g['success'].sum())}"
            f"/{len(g)} episodes, per episode {g.groupby('episode')['success'].mean().round(2).tolist()}"
        )
    return out


def power_at(eps: pd.DataFrame, n: int, n_sim: int = N_SIM) -> dict[str, float]:
    """Power at n robots per arm of C1 (hybrid vs competitive), C2 (hybrid vs monolithic) and F10 (hybrid's last
    third vs its first), each against the pilot's effect (its robots resampled), at LEVEL."""
    n_ep = int(eps["episode"].max())
    etc = etc_by_arm(eps)
    out: dict[str, float] = {}
    for other in ("competitive", "monolithic"):
        if "hybrid" in etc and other in etc:
            out[f"hybrid vs {other}"] = simulated_power(
                sooner(n_ep), etc["hybrid"], etc[other], np.random.default_rng(POWER_SEED), n, n, n_sim, LEVEL
            )
    first, last = thirds(eps[eps["coordinator"] == "hybrid"])
    draw = resample_pairs(first, last, n)
    out["F10"] = simulated_power(
        paired_less, first, last, np.random.default_rng(POWER_SEED), None, None, n_sim, LEVEL, draw
    )
    return out


def main(argv: list[str]) -> None:
    """`RUN_DIR [n ...]`: the pilot's arms, then one line of powers per n."""
    if not argv:
        raise SystemExit("usage: python -m legbots_cli.report.seastar_power RUN_DIR [n ...]")
    eps = RunData(Path(argv[0])).table("episodes")
    for line in arm_lines(eps):
        console.out.print(line, markup=False, highlight=False)
    console.out.print(f"one-sided level {LEVEL:.4f}, {N_SIM} resamples", markup=False, highlight=False)
    for n in [int(x) for x in argv[1:]] or list(DEFAULT_NS):
        row = ", ".join(f"{k} {p:.0%}" for k, p in power_at(eps, n).items())
        console.out.print(f"n = {n}, {row}", markup=False, highlight=False)


if __name__ == "__main__":
    main(sys.argv[1:])
