"""The sea-star learning ladder (issue 33): the floor (the same behaviours untrained: q = 0, learn: false), the
learners and the ceiling (the hand-written controller, coordinator: hand), same arena, start, timeout and seeds;
arrivals per episode and arm, the learning gate (learners' last third above the floor) and its figure."""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from legbots_cli.report.figures import save_png
from legbots_cli.report.rank_tests import TestResult, less
from legbots_cli.tasks.params.seastar import SeastarNavParams as Params

HAND: str = "hand"  # tasks.seastar_nav.HAND: the ceiling's coordinator
GATE_ALPHA: float = 0.05  # the learning gate: one-sided, every arm (an intersection-union test: no correction)
NO_LEARNING: str = "not testable: no learning"


def rungs(eps: pd.DataFrame, p: Params) -> pd.Series:
    """Per episode row: 'ceiling' (the hand controller), 'floor' (learn: false) or 'learner'."""
    learn = eps["learn"].astype(bool) if "learn" in eps.columns else pd.Series(p.learn, eps.index)
    hand = eps["coordinator"] == HAND
    return pd.Series(np.where(hand, "ceiling", np.where(learn, "learner", "floor")), index=eps.index)


def has_ladder(eps: pd.DataFrame, p: Params) -> bool:
    """Whether the run holds any rung besides learners."""
    return bool((rungs(eps, p) != "learner").any())


def third(n_episodes: int) -> int:
    """Episodes in a third (at least one)."""
    return max(1, n_episodes // 3)


def per_robot_rate(eps: pd.DataFrame, first: int = 1, last: int | None = None) -> np.ndarray:
    """Each robot's arrival rate over its episodes first..last (all when last is None)."""
    sel = eps[(eps["episode"] >= first) & (eps["episode"] <= (last if last is not None else eps["episode"].max()))]
    return sel.groupby("unit_id", sort=True)["success"].mean().to_numpy(float)


@dataclass(frozen=True)
class Gate:
    """One arm's learning gate: its learners' last-third arrival rates against its floor robots' rates."""

    arm: str
    test: TestResult
    floor_rate: float
    learner_last: float

    @property
    def passed(self) -> bool:
        return bool(np.isfinite(self.test.p_value) and self.test.p_value < GATE_ALPHA)


def learning_gates(eps: pd.DataFrame, p: Params) -> list[Gate]:
    """Per learning arm: one-sided Mann-Whitney over robots, floor rate (all its episodes: untrained episodes are
    exchangeable) < the learners' last-third rate.  Arms without a floor are not gated."""
    r = rungs(eps, p)
    n_ep = int(eps["episode"].max())
    out = []
    for arm in sorted(set(eps.loc[r == "learner", "coordinator"])):
        fl = eps[(r == "floor") & (eps["coordinator"] == arm)]
        le = eps[(r == "learner") & (eps["coordinator"] == arm)]
        if fl.empty:
            continue
        a, b = per_robot_rate(fl), per_robot_rate(le, n_ep - third(n_ep) + 1)
        out.append(Gate(str(arm), less(a, b), float(fl["success"].mean()), float(b.mean())))
    return out


def _median_time(g: pd.DataFrame) -> str:
    t = g.loc[g["success"].astype(bool), "time_s"].to_numpy(float)
    return f"{np.median(t):.1f}" if t.size else "n/a"


def ladder_table(eps: pd.DataFrame, p: Params) -> str:
    """Arrivals per rung and arm: floor, learners (first and last third), ceiling; median time of the arrivals."""
    r = rungs(eps, p)
    n_ep = int(eps["episode"].max())
    k = third(n_ep)
    rows = []
    for (rung, arm), g in eps.assign(rung=r).groupby(["rung", "coordinator"], sort=True):
        row = {"rung": rung, "arm": arm, "robots": g["unit_id"].nunique()}
        row["arrivals, all episodes"] = f"{int(g['success'].sum())}/{len(g)} ({g['success'].mean():.0%})"
        first, last = g[g["episode"] <= k], g[g["episode"] > n_ep - k]
        row[f"episodes 1-{k}"] = f"{first['success'].mean():.0%}"
        row[f"episodes {n_ep - k + 1}-{n_ep}"] = f"{last['success'].mean():.0%}"
        row["median time of arrivals (s)"] = _median_time(g)
        rows.append(row)
    order = {"floor": 0, "learner": 1, "ceiling": 2}
    rows.sort(key=lambda x: (order[str(x["rung"])], str(x["arm"])))
    return (
        "## The ladder (issue 33)\n\nSame arena, start, timeout and root seed for every rung: the **floor** is each "
        "arm's behaviours untrained (q = 0, no update), the **ceiling** the hand-written controller "
        "(behaviors/seastar_hand.py, the same sensors and action sets: turn away from the nearer side above eq. (8)'s "
        "d_k, else steer to the brighter light cell, else forward), the **learners** each arm as it learns. "
        "Arrival = stop fired (the light very near).\n\n" + pd.DataFrame(rows).to_markdown(index=False) + "\n"
    )


def gate_text(gates: list[Gate]) -> str:
    """The learning gate's lines, and whether the comparisons are testable."""
    if not gates:
        return ""
    lines = [
        f"- {g.arm}: floor {g.floor_rate:.0%} per episode, learners' last third {g.learner_last:.0%}: "
        f"{g.test.text()} -> {'above the floor' if g.passed else 'not significantly above the floor'}"
        for g in gates
    ]
    ok = all(g.passed for g in gates)
    tail = (
        "Every arm learned: the coordinator comparisons below are testable."
        if ok
        else f"Not every arm's learners arrive significantly more often than its floor: the hybrid verdicts are "
        f"**{NO_LEARNING}** (the comparison of learning speeds needs learning in every arm)."
    )
    return (
        f"Learning gate (registration 2: the learners' last-third arrival rate above the floor's, one-sided "
        f"Mann-Whitney over robots, alpha {GATE_ALPHA}, every arm):\n\n" + "\n".join(lines) + "\n\n" + tail + "\n"
    )


def gates_pass(gates: list[Gate]) -> bool:
    """All gated arms learned (no gate: nothing to stop the comparison)."""
    return all(g.passed for g in gates)


def _wilson(k: float, n: int, z: float = 1.96) -> tuple[float, float]:
    if n == 0:
        return math.nan, math.nan
    ph = k / n
    d = 1 + z * z / n
    c = (ph + z * z / (2 * n)) / d
    h = z * math.sqrt(ph * (1 - ph) / n + z * z / (4 * n * n)) / d
    return c - h, c + h


def arrivals_figure(eps: pd.DataFrame, p: Params, colours: dict[str, str], out: Path) -> str:
    """Arrivals per episode (share of robots, 95 % Wilson band): learners solid, floors dashed, ceiling black."""
    r = rungs(eps, p)
    fig, ax = plt.subplots(figsize=(7.0, 4.0))
    for (rung, arm), g in eps.assign(rung=r).groupby(["rung", "coordinator"], sort=True):
        by = g.groupby("episode")["success"].agg(["sum", "count"])
        x = by.index.to_numpy(int)
        y = (by["sum"] / by["count"]).to_numpy(float)
        band = np.array([_wilson(float(s), int(c)) for s, c in zip(by["sum"], by["count"], strict=True)])
        col = "black" if rung == "ceiling" else colours.get(str(arm), "tab:gray")
        ls = {"floor": "--", "learner": "-", "ceiling": ":"}[str(rung)]
        lab = "ceiling (hand)" if rung == "ceiling" else f"{arm} {rung}"
        ax.plot(x, y, ls=ls, color=col, lw=1.8, label=f"{lab} (n = {g['unit_id'].nunique()})")
        if rung == "learner":
            ax.fill_between(x, band[:, 0], band[:, 1], color=col, alpha=0.15, lw=0)
    ax.set_xlabel("episode")
    ax.set_ylabel("share of robots that arrive")
    ax.set_ylim(-0.02, 1.02)
    ax.legend(fontsize=7, ncol=2)
    ax.set_title(
        "Arrivals per episode: floor (dashed), learners (solid, 95 % Wilson band), ceiling (dotted)", fontsize=9
    )
    fig.tight_layout()
    save_png(fig, out / "ladder.png")
    return "ladder.png"
