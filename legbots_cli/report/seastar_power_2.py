"""Registration 2's sizing (issue 33): log-rank power of C1 / C2 from a pilot run, and the learning gate's power.

    python -m legbots_cli.report.seastar_power_2 <pilot run dir> [n ...]

For each n robots per arm: (a) bootstrap the pilot's robots (their episodes to criterion), one-sided log-rank at the
level the report uses for power, alpha / (2 m) with m = 3 claims (C1, C2, F10); (b) a stated minimal effect: each
robot meets the criterion at episode e with a constant per-episode hazard, h from the pilot's comparison arm, the
hybrid arm's hazard ratio HR_MIN (h_h = 1 - (1 - h) ** HR_MIN), censored after the last episode; Schoenfeld's events
count for the same HR and level.  Also prints the pilot per arm and per rung (floor / learner / ceiling)."""

from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy as np

from legbots_cli.report.seastar_ladder import rungs
from legbots_cli.report.seastar_learning import N_SIM, POWER_SEED, etc_by_arm, sooner
from legbots_cli.report.verdicts import ALPHA, simulated_power
from legbots_cli.results.run import RunData
from legbots_cli.tasks.params.seastar import SeastarNavParams

LEVEL = ALPHA / (2 * 3)
HR_MIN = 2.0  # the stated minimal effect: hybrid meets the criterion at twice the per-episode hazard
Z = {0.80: 0.8416}


def _z(p: float) -> float:
    """Upper normal quantile by bisection (no scipy needed)."""
    lo, hi = -10.0, 10.0
    for _ in range(200):
        mid = (lo + hi) / 2
        if 0.5 * math.erfc(mid / math.sqrt(2)) > p:
            lo = mid
        else:
            hi = mid
    return (lo + hi) / 2


def schoenfeld_events(hr: float, level: float, power: float = 0.80) -> float:
    """Events a 1:1 one-sided log-rank needs: 4 (z_level + z_power)^2 / ln(hr)^2."""
    return 4.0 * (_z(level) + Z[power]) ** 2 / math.log(hr) ** 2


def hazard(etc: np.ndarray, n_ep: int) -> float:
    """Per-episode hazard of meeting the criterion: events / robot-episodes at risk (geometric model)."""
    met = etc <= n_ep
    at_risk = np.minimum(etc, n_ep).sum()
    return float(met.sum() / at_risk) if at_risk else math.nan


def model_power(h_b: float, hr: float, n: int, n_ep: int, rng: np.random.Generator) -> float:
    """Power of the one-sided log-rank at LEVEL with n robots per arm under the geometric model."""
    h_a = 1.0 - (1.0 - h_b) ** hr

    def draw(rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:  # one study: n robots per arm, censored
        a = rng.geometric(h_a, n) if h_a > 0 else np.full(n, n_ep + 1)
        b = rng.geometric(h_b, n) if h_b > 0 else np.full(n, n_ep + 1)
        return np.minimum(a, n_ep + 1), np.minimum(b, n_ep + 1)

    none = np.empty(0)
    return simulated_power(sooner(n_ep), none, none, rng, n_sim=N_SIM, alpha=LEVEL, draw=draw)


def main(run_dir: str, ns: list[int]) -> None:
    run = RunData(Path(run_dir))
    eps = run.table("episodes")
    params = run.params(SeastarNavParams)
    n_ep = int(eps["episode"].max())
    r = rungs(eps, params)
    for (rung, arm), g in eps.assign(rung=r).groupby(["rung", "coordinator"], sort=True):
        per = g.groupby("episode")["success"].mean().round(2).tolist()
        print(f"{rung} {arm}: {g['unit_id'].nunique()} robots, {int(g['success'].sum())}/{len(g)} arrivals; {per}")
    learners = eps[r == "learner"]
    etc = etc_by_arm(learners)
    for arm, v in etc.items():
        print(f"{arm}: episodes to criterion {sorted(v.tolist())}, hazard {hazard(v, n_ep):.3f} per episode")
    print(f"one-sided level {LEVEL:.4f}; Schoenfeld events for HR {HR_MIN:g}: {schoenfeld_events(HR_MIN, LEVEL):.0f}")
    for n in ns:
        row = [f"n = {n}"]
        for other in ("competitive", "monolithic"):
            if "hybrid" in etc and other in etc:
                rng = np.random.default_rng(POWER_SEED)
                boot = simulated_power(
                    sooner(n_ep), etc["hybrid"], etc[other], rng, n_a=n, n_b=n, n_sim=N_SIM, alpha=LEVEL
                )
                h_b = hazard(etc[other], n_ep)
                mod = model_power(h_b, HR_MIN, n, n_ep, np.random.default_rng(POWER_SEED))
                row.append(f"hybrid vs {other}: pilot effect {boot:.0%}, HR {HR_MIN:g} {mod:.0%}")
        print(", ".join(row))


if __name__ == "__main__":
    main(sys.argv[1], [int(x) for x in sys.argv[2:]] or [10, 20, 30, 40, 60])
