"""Verdicts on the Q-learning findings of Wicaksono et al. (2011), secs. 4.4-4.7: pure functions of the tables."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pandas as pd

from legbots_cli.report import rank_tests as rt
from legbots_cli.report.base import Finding
from legbots_cli.report.stats import fmt_ci, median_ci
from legbots_cli.report.tables import md_table
from legbots_cli.report.verdicts import (
    ALPHA,
    CONTRADICTED,
    HELD,
    INCONCLUSIVE,
    NOT_TESTABLE,
    Verdict,
    combine,
    interval,
    paired,
    rates,
    trend,
)

BIN: int = 10  # Fig. 16 averages the reward over every ten iterations
BIG: float = 1e9  # rank stand-in for "not finished" (slower than any finished time)


def ranked(e: pd.DataFrame, col: str = "time_s") -> np.ndarray:
    """A time-like column per row with unfinished trials as BIG (for rank statistics)."""
    return np.where(e["success"].astype(bool), e[col].astype(float), BIG)


def fmt_time(v: float) -> str:
    """One time-like value, BIG shown as 'not finished'."""
    return "n/a" if not np.isfinite(v) else ("not finished" if v >= BIG / 2 else f"{v:.1f}")


def fmt_rank_ci(values: np.ndarray, digits: int = 1) -> str:
    """Median [95 % interval] of values in which BIG means 'not finished'."""
    med, lo, hi = median_ci(values)
    if not np.isfinite(med):
        return "n/a"

    def f(v):
        return "not finished" if v >= BIG / 2 else f"{v:.{digits}f}"

    if np.isnan(lo):
        return f"{f(med)} (n < 6: no interval)"
    return f"{f(med)} [{f(lo)}, {f(hi)}]"


def finished_cell(e: pd.DataFrame, col: str = "time_s") -> str:
    """'5/10 finished, median 15.6 s': how many trials finished and the median over the finished ones (Table 2)."""
    ok = e["success"].astype(bool)
    head = f"{int(ok.sum())}/{len(e)} finished"
    if not ok.any():
        return head
    return f"{head}, median {float(e.loc[ok, col].astype(float).median()):.1f} s"


def search_iterations(eps: pd.DataFrame) -> pd.Series:
    """Fig. 21's count per trial: the search-target behaviour's learning iterations (not all control steps)."""
    col = "iterations_seek" if "iterations_seek" in eps.columns else "iterations"
    return eps[col].astype(float)


def clean(e: pd.DataFrame) -> np.ndarray:
    """Trial finished without a collision."""
    return (e["success"].astype(bool) & (e["collisions"] == 0)).to_numpy()


def late_trials(eps: pd.DataFrame) -> pd.DataFrame:
    """The last third of the trials: 'after learning' for the verdicts."""
    last = int(eps["trial"].max())
    return eps[eps["trial"] > last - max(1, last // 3)]


def units(df: pd.DataFrame) -> list[pd.DataFrame]:
    """One frame per unit, in unit order, rows by iteration."""
    order = "unit_index" if "unit_index" in df.columns else "unit_id"
    return [g for _, g in df.sort_values([order, "iteration"]).groupby(order, sort=True)]


def learner_rows(learning: pd.DataFrame, behavior: str | None = None) -> pd.DataFrame:
    """The iterations in which the learner itself acts (action >= 0; issue 30): the hand-offs (action -1, state 0,
    the lower layers drive) left out, each unit's rows numbered again (`learner_iteration`, from 1) and its reward
    accumulated over them (`learner_cumulative`). A table without an `action` column is all learner rows."""
    lr = learning if behavior is None else learning[learning["behavior"] == behavior]
    if "action" in lr.columns:
        lr = lr[lr["action"] >= 0]
    order = [c for c in ("unit_index", "unit_id") if c in lr.columns]
    lr = lr.sort_values([*order, "iteration"], kind="stable")
    by = lr.groupby("unit_id" if "unit_id" in lr.columns else order[0], sort=False)
    return lr.assign(learner_iteration=by.cumcount() + 1, learner_cumulative=by["reward"].cumsum())


def hand_off_rows(learning: pd.DataFrame, behavior: str) -> pd.DataFrame:
    """The hand-off iterations (action -1: the learner not released, the lower layers drive)."""
    lr = learning[learning["behavior"] == behavior]
    return lr[lr["action"] < 0] if "action" in lr.columns else lr.iloc[0:0]


def tenths(r: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The first and the last tenth of a sequence (at least one element each)."""
    k = max(1, r.size // 10)
    return r[:k], r[-k:]


def negative_shares(learning: pd.DataFrame, behavior: str) -> tuple[np.ndarray, np.ndarray, int]:
    """Per unit, the share of its learner iterations with a negative reward in the first and the last tenth of its
    run (all its trials in order, one Q-table); units with fewer than 2 * BIN learner iterations are left out."""
    first, last = [], []
    for u in units_of(learner_rows(learning, behavior)):
        r = u["reward"].to_numpy(float)
        if r.size >= 2 * BIN:
            a, b = tenths(r)
            first.append(float((a < 0).mean()))
            last.append(float((b < 0).mean()))
    return np.array(first), np.array(last), len(first)


def units_of(lr: pd.DataFrame) -> list[pd.DataFrame]:
    """One frame per unit of learner rows, in unit order, rows in learner order."""
    order = [c for c in ("unit_index", "unit_id") if c in lr.columns]
    key = "learner_iteration" if "learner_iteration" in lr.columns else "iteration"
    return [g for _, g in lr.sort_values([*order, key]).groupby(order, sort=True)]


def _f(fnd: dict[str, Any], key: str, verdict: Verdict, evidence: str, figure: str = "") -> Finding:
    return Finding.judged(fnd[key]["claim"], fnd[key]["source"], verdict, evidence, figure)


def avoid_reward_improves(learning: pd.DataFrame, fnd: dict[str, Any]) -> Finding:
    """Fig. 16 over the learner's own iterations (hand-offs left out): a robot's mean reward in the last tenth of its
    run is higher than in the first tenth (paired Wilcoxon, both ways); the shares of negative rewards in the two
    tenths are shown beside it (sec. 4.4: "In the learning phase robot still receive many negative rewards")."""
    first, last = [], []
    for u in units_of(learner_rows(learning, "avoid")):
        r = u["reward"].to_numpy(float)
        if r.size >= 2 * BIN:
            a, b = tenths(r)
            first.append(a.mean())
            last.append(b.mean())
    f0, f1 = median_ci(np.array(first)), median_ci(np.array(last))
    n0, n1, _ = negative_shares(learning, "avoid")
    s0, s1 = median_ci(n0), median_ci(n1)
    t, v = paired(rt.paired_less, np.array(first), np.array(last), direction_ok=bool(f1[0] > f0[0]))
    return _f(
        fnd,
        "avoid_reward_improves",
        v,
        f"over the learner's own iterations only (hand-offs in state 0 left out): mean reward of the first tenth "
        f"of a robot's run {fmt_ci(*f0)}, of its last tenth {fmt_ci(*f1)} (median over {len(first)} robots with "
        f"at least {2 * BIN} learner iterations); share of negative rewards, first tenth {fmt_ci(*s0)}, last "
        f"tenth {fmt_ci(*s1)}; {t.text()} (and the reverse test)",
        f"learner reward, first -> last tenth {fmt_ci(*f0)} -> {fmt_ci(*f1)}; negative share "
        f"{fmt_ci(*s0, digits=2)} -> {fmt_ci(*s1, digits=2)}; {t.short()}",
    )


def avoid_total_grows(learning: pd.DataFrame, fnd: dict[str, Any]) -> Finding:
    """Fig. 17 over the learner's own iterations: the reward they accumulate by the end of the run is above zero
    (interval of the median above 0)."""
    finals = np.array([u["learner_cumulative"].iloc[-1] for u in units_of(learner_rows(learning, "avoid"))])
    fin = median_ci(finals)
    return _f(
        fnd,
        "avoid_total_grows",
        interval(finals, above=0.0),
        f"reward accumulated over the learner's own iterations (hand-offs left out) at the end of the run "
        f"{fmt_ci(*fin, digits=1)} over {len(finals)} robots (held if the interval of the median lies above 0, "
        "contradicted if it lies at or below 0)",
        f"final accumulated learner reward {fmt_ci(*fin, digits=1)}, n = {len(finals)}",
    )


def learns_avoid(eps: pd.DataFrame, fnd: dict[str, Any]) -> Finding:
    """Sec. 4.5: clean finishes (no collision) are more frequent in the last third of the trials than in trial 1."""
    c_first, c_late = clean(eps[eps["trial"] == 1]), clean(late_trials(eps))
    t, v = rates(c_late, c_first)
    return _f(
        fnd,
        "learns_avoid",
        v,
        f"trials finished without a collision: {c_first.mean():.0%} of {c_first.size} first trials, "
        f"{c_late.mean():.0%} of {c_late.size} trials in the last third (all robots pooled); {t.text()} (and the "
        "reverse test)",
        f"clean finishes {c_first.mean():.0%} -> {c_late.mean():.0%}; {t.short()}",
    )


def robots_differ(eps: pd.DataFrame, fnd: dict[str, Any]) -> Finding:
    """Figs. 14-15: among robots that finished their last trial, some passed left and some right. Both sides seen:
    held; all k on one side: contradicted if that is unlikely for robots choosing either side with probability
    1/2 (2 * 0.5^k < alpha), else inconclusive with the chance 1 - 2 * 0.5^k of seeing both sides."""
    n_last = int(eps["trial"].max())
    last = eps[(eps["trial"] == n_last) & eps["success"].astype(bool)]
    sides = np.sign(last["final_x_m"].to_numpy() - last["start_x_m"].to_numpy())
    n_left, n_right = int((sides < 0).sum()), int((sides > 0).sum())
    k = n_left + n_right
    p_same = 2 * 0.5**k if k else 1.0
    if k < 2:
        v = Verdict(NOT_TESTABLE, n=f"{k}")
    elif n_left and n_right:
        v = Verdict(HELD, n=f"{k}")
    elif p_same < ALPHA:
        v = Verdict(CONTRADICTED, n=f"{k}")
    else:
        v = Verdict(INCONCLUSIVE, power=1 - p_same, effect="robots choosing either side with probability 1/2", n=f"{k}")
    return _f(
        fnd,
        "robots_differ",
        v,
        f"robots that finished their last trial: {n_left} passed the obstacle on the left, {n_right} on the "
        f"right (of {int(eps['unit_id'].nunique())} robots; needs at least 2 finishers; all on one side "
        f"contradicts the claim when 2 * 0.5^k < {ALPHA}: here {p_same:.3f})",
        f"{n_left} left, {n_right} right of {k} finishers",
    )


def _by_unit(g: pd.DataFrame) -> pd.DataFrame:
    return g.sort_values("unit_id")


def table2_after_faster(eps: pd.DataFrame, fnd: dict[str, Any], paper: dict[str, Any] | None = None) -> Finding:
    """Table 2: for every paper alpha, the robots finish their last trial sooner than their first (paired Wilcoxon
    both ways, unfinished ranked last; power against Table 2's before - after). Where Table 2 shows no change
    (alpha 1: 7 -> 7 s) only a significant slow-down counts (contradicted)."""
    last = int(eps["trial"].max())
    table = (paper or {}).get("time_s", {})
    parts, verdicts, figs = [], [], []
    for alpha, g in eps.groupby("alpha", sort=True):
        if float(alpha) not in (0.5, 0.75, 1.0):
            continue
        b, a = _by_unit(g[g["trial"] == 1]), _by_unit(g[g["trial"] == last])
        rb, ra = ranked(b), ranked(a)
        mb, ma = median_ci(rb)[0], median_ci(ra)[0]
        pv = table.get(float(alpha)) or table.get(alpha) or {}
        shift = float(pv["before"] - pv["after"]) if pv else None
        t, v = paired(
            rt.paired_less,
            ra,
            rb,
            paper_shift=shift if shift else None,
            paper_effect=f"Table 2's {pv.get('before')} -> {pv.get('after')} s" if pv else "",
        )
        if shift == 0.0 and v.label != CONTRADICTED:
            note = "Table 2 shows no change: only a significant slow-down would contradict"
            parts.append(f"alpha {alpha}: before {fmt_time(mb)} s, after {fmt_time(ma)} s ({t.text()}; {note})")
        else:
            verdicts.append(v)
            parts.append(f"alpha {alpha}: before {fmt_time(mb)} s, after {fmt_time(ma)} s ({t.text()}; {v.text()})")
        figs.append(f"alpha {alpha} {fmt_time(mb)} -> {fmt_time(ma)} s, p = {rt._p(t.p_value)}")
    return _f(
        fnd,
        "after_faster",
        combine(verdicts),
        "; ".join(parts) + " (medians over the robots, unfinished ranked last; held if the last trial is "
        "significantly faster for every alpha Table 2 shows speeding up, contradicted if any is significantly "
        "slower)",
        "median first -> last trial: " + "; ".join(figs),
    )


def alpha_025_fails(eps: pd.DataFrame, fnd: dict[str, Any]) -> Finding | None:
    """Sec. 4.5: alpha 0.25 does not learn while 0.5, 0.75 and 1 do: the other alphas finish clean more often than
    0.25 in the last third (Fisher both ways) and each of them learns (clean finishes late vs trial 1)."""
    groups = {float(a): g for a, g in eps.groupby("alpha", sort=True)}
    if 0.25 not in groups:
        return None
    others = [a for a in groups if a in (0.5, 0.75, 1.0)]
    parts, verdicts, figs = [], [], []
    for a, g in groups.items():
        c0, c1 = clean(g[g["trial"] == 1]), clean(late_trials(g))
        t, v = rates(c1, c0)
        if a in others:
            verdicts.append(v)
        figs.append(f"alpha {a} {c0.mean():.0%} -> {c1.mean():.0%}")
        parts.append(f"alpha {a}: clean finish {c0.mean():.0%} -> {c1.mean():.0%}, {t.text()}, learns: {v.text()}")
    if others:
        late_others = np.concatenate([clean(late_trials(groups[a])) for a in others])
        t, v = rates(late_others, clean(late_trials(groups[0.25])))
        verdicts.insert(0, v)
        parts.append(f"other alphas vs 0.25 in the last third: {t.text()}, {v.text()}")
    return _f(
        fnd,
        "alpha_025_fails",
        combine(verdicts),
        "; ".join(parts) + " (held if alpha 0.5, 0.75 and 1 each learn and finish clean significantly more often "
        "than 0.25 after learning)",
        "clean finishes, trial 1 -> last third: " + "; ".join(figs),
    )


def higher_alpha_faster(eps: pd.DataFrame, fnd: dict[str, Any]) -> Finding:
    """Table 2: trial-1 time falls with alpha (one-sided Spearman both ways, unfinished ranked last)."""
    b1 = eps[eps["trial"] == 1]
    rho, t, v = trend(b1["alpha"].astype(float).to_numpy(), ranked(b1), -1)
    meds = ", ".join(f"{a}: {fmt_time(median_ci(ranked(g))[0])}" for a, g in b1.groupby("alpha", sort=True))
    return _f(
        fnd,
        "higher_alpha_faster",
        v,
        f"trial-1 time vs alpha: Spearman rho = {rho:.2f}, {t.text()} (and the reverse test); medians {meds}",
        f"trial-1 median time by alpha {meds} s; rho = {rho:.2f}, {t.short()}",
    )


def higher_alpha_more_reward(learning: pd.DataFrame, fnd: dict[str, Any]) -> Finding:
    """Fig. 19: total reward per robot rises with alpha (one-sided Spearman both ways)."""
    lr = learner_rows(learning, "avoid") if "behavior" in learning.columns else learner_rows(learning)
    tot = lr.groupby("unit_id").agg(alpha=("alpha", "first"), total=("learner_cumulative", "last"))
    rho, t, v = trend(tot["alpha"].astype(float).to_numpy(), tot["total"].to_numpy(float), +1)
    return _f(
        fnd,
        "higher_alpha_more_reward",
        v,
        f"total reward over the learner's own iterations per robot vs alpha: Spearman rho = {rho:.2f}, "
        f"{t.text()} (and the reverse test)",
        f"rho = {rho:.2f}, {t.short()}",
    )


def search_negative(learning: pd.DataFrame, fnd: dict[str, Any]) -> Finding:
    """Sec. 4.6: most of the learner's own search-target rewards are negative (per-robot share; interval of the
    median above 1/2)."""
    seek = learner_rows(learning, "seek")
    share = seek.assign(neg=seek["reward"] < 0).groupby("unit_id")["neg"].mean().to_numpy(float)
    m = median_ci(share)
    return _f(
        fnd,
        "search_negative",
        interval(share, above=0.5),
        f"share of a robot's own search-target iterations (hand-offs left out) rewarded negatively: {fmt_ci(*m)} "
        "(median over "
        f"{share.size} robots, {len(seek)} iterations; held if the interval of the median lies above 0.5, "
        "contradicted if at or below it)",
        f"negative share {fmt_ci(*m)}, n = {share.size}",
    )


def search_faster_later(eps: pd.DataFrame, fnd: dict[str, Any]) -> Finding:
    """Fig. 21: iterations to the candle fewer in the last trial than in trial 1 (paired Wilcoxon both ways)."""
    last = int(eps["trial"].max())
    b = eps[eps["trial"] == 1].sort_values("unit_id")
    a = eps[eps["trial"] == last].sort_values("unit_id")
    a, b = a.assign(search_iterations=search_iterations(a)), b.assign(search_iterations=search_iterations(b))
    ra, rb = ranked(a, "search_iterations"), ranked(b, "search_iterations")
    t, v = paired(rt.paired_less, ra, rb)
    return _f(
        fnd,
        "search_faster_later",
        v,
        f"search-target learning iterations to the candle, trial 1 {fmt_rank_ci(rb, 0)}, "
        f"trial {last} {fmt_rank_ci(ra, 0)} (median over {len(a)} robots, unfinished ranked last); "
        f"{t.text()} (and the reverse test)",
        f"iterations {fmt_rank_ci(rb, 0)} -> {fmt_rank_ci(ra, 0)}; {t.short()}",
    )


def navigation_succeeds(eps: pd.DataFrame, fnd: dict[str, Any]) -> Finding | None:
    """Sec. 4.7: learned robots reach the target in their last trial (interval of the median success above 1/2: most
    robots) and collide less than in trial 1 (paired Wilcoxon both ways)."""
    lr = eps[eps["learn"] != "none"]
    if lr.empty:
        return None
    last = int(eps["trial"].max())
    a, b = _by_unit(lr[lr["trial"] == last]), _by_unit(lr[lr["trial"] == 1])
    fx = eps[(eps["learn"] == "none") & (eps["trial"] == last)]
    reach = interval(a["success"].astype(float).to_numpy(), above=0.5)
    t, fewer = paired(rt.paired_less, a["collisions"].to_numpy(float), b["collisions"].to_numpy(float))
    fixed = (
        (f"; fixed robots, last trial: success {fx['success'].mean():.0%}, collisions {fx['collisions'].mean():.1f}")
        if len(fx)
        else ""
    )
    return _f(
        fnd,
        "navigation_succeeds",
        combine([reach, fewer]),
        f"learned robots, last trial: success {a['success'].mean():.0%} of {len(a)} (reach: {reach.text()}; held "
        f"if the interval of the median success lies above 1/2), collisions (mean) {a['collisions'].mean():.1f} vs "
        f"{b['collisions'].mean():.1f} in trial 1 ({t.text()}; fewer: {fewer.text()}){fixed}",
        f"last trial success {a['success'].mean():.0%} of {len(a)}, collisions {b['collisions'].mean():.1f} -> "
        f"{a['collisions'].mean():.1f}; {t.short()}",
    )


FINISH_NAMES: dict[str, str] = {"goal_line": "at the goal line", "candle": "at the candle", "timeout": "timed out"}


def where_ended(eps: pd.DataFrame) -> str:
    """Where the trials ended: counts per finish (goal line, candle, timeout, stalled), in that order."""
    counts = eps["finish"].value_counts()
    order = [k for k in ("goal_line", "candle", "timeout", "stalled") if k in counts] + sorted(
        k for k in counts.index if k not in ("goal_line", "candle", "timeout", "stalled")
    )
    parts = [f"{int(counts[k])} {FINISH_NAMES.get(k, k)}" for k in order]
    return f"Where the {len(eps)} trials ended: " + ", ".join(parts) + "."


def why_unfinished(eps: pd.DataFrame, learning: pd.DataFrame, goal_m: float | None = None) -> str:
    """One checkable sentence on why trials end unfinished: who drove them, and what the sec. 3.1 reward pays;
    with a goal line `goal_m` ahead, how far along their start heading the unfinished trials ended."""
    avoid = learning[learning["behavior"] == "avoid"]
    done = eps["success"].astype(bool)
    n_to, n_st = int((eps["finish"] == "timeout").sum()), int((eps["finish"] == "stalled").sum())
    if n_to + n_st == 0:
        return f"All {len(eps)} trials finished. {where_ended(eps)}\n"
    keys = ["unit_id", "trial"] if "unit_id" in eps.columns and "unit_id" in avoid.columns else ["trial"]
    unfinished = eps.loc[~done, keys].drop_duplicates()
    lr = avoid.merge(unfinished, on=keys) if len(avoid) else avoid
    n = max(len(lr), 1)
    hand = lr[lr["action"] < 0]
    own = lr[lr["action"] >= 0]
    by = {k: len(hand[hand["action_name"] == k]) / n for k in ("wander", "seek")}
    below = f"wander {by['wander']:.0%}" + (f", search target {by['seek']:.0%}" if by["seek"] > 0 else "")
    neg = float((own["reward"] < 0).mean()) if len(own) else math.nan
    reach = ""
    if goal_m is not None and {"start_x_m", "start_y_m", "start_yaw_rad", "final_x_m", "final_y_m"} <= set(eps):
        u = eps.loc[~done]
        prog = (u["final_x_m"] - u["start_x_m"]) * np.cos(u["start_yaw_rad"]) + (
            u["final_y_m"] - u["start_y_m"]
        ) * np.sin(u["start_yaw_rad"])
        reach = (
            f" The unfinished trials ended {fmt_ci(*median_ci(prog.to_numpy(float)), digits=2)} m along their "
            f"start heading (median [95 % interval]; the goal line is {goal_m} m ahead)."
        )
    return (
        f"{where_ended(eps)} Why trials end unfinished: {n_to} of {len(eps)} trials timed out and {n_st} stalled. "
        f"In those trials the lower layers drove {len(hand) / n:.0%} of the learning iterations (state 0, nothing "
        f"near: {below}) and the learned layer {len(own) / n:.0%} (states 1-3, "
        f"punished in {neg:.0%} of them). The learner is released only near an obstacle and the sec. 3.1 reward "
        "pays +2 for every iteration that is not very near, so turning back from the obstacle earns as much as "
        "passing it; between the learner's turns wander, which has no goal, drives (see the trajectories)."
        f"{reach}\n"
    )


def why_navigation(eps: pd.DataFrame, learning: pd.DataFrame) -> str:
    """One checkable sentence on the learned layer's last trial: how often punished, how often it drove forward."""
    av = learning[learning["behavior"] == "avoid"]
    last = av[av["trial"] == av["trial"].max()]
    own = last[last["action"] >= 0]
    neg = float((own["reward"] < 0).mean()) if len(own) else math.nan
    fwd = float((own["action_name"] == "forward").mean()) if len(own) else math.nan
    t_last = eps[eps["trial"] == eps["trial"].max()]
    to = {k: int((g["finish"] == "timeout").sum()) for k, g in t_last.groupby("learn")}
    n = {k: len(g) for k, g in t_last.groupby("learn")}
    return (
        "Why: in the last trial the learned layer was punished in "
        f"{neg:.1%} of its iterations and chose forward in {fwd:.0%} of the near-state iterations it drove: the "
        "sec. 3.1 reward pays +2 for staying clear whether or not the robot makes progress, so it turns away "
        f"from every obstacle and {to.get('avoid', 0)} of {n.get('avoid', 0)} learned last trials timed out "
        f"(fixed: {to.get('none', 0)} of {n.get('none', 0)}).\n"
    )


def _box_gap_m(x: float, y: float, box: dict[str, float]) -> float:
    """Distance from a point to an axis-aligned box footprint (yaw ignored: the arenas' boxes are unrotated), m."""
    dx = max(abs(x - box["x_m"]) - box["size_x_m"] / 2, 0.0)
    dy = max(abs(y - box["y_m"]) - box["size_y_m"] / 2, 0.0)
    return math.hypot(dx, dy)


def why_search_unfinished(
    eps: pd.DataFrame, size_m: tuple[float, float], boxes: list[dict[str, float]], steps: pd.DataFrame | None = None
) -> str:
    """Where the search trials ended and, for the stalled ones, against what (the nearer of a wall or an obstacle box
    to the final axle position) and which behaviour drove their last step."""
    st = eps[eps["finish"] == "stalled"]
    if st.empty:
        return where_ended(eps) + "\n"
    n_box = 0
    for x, y in zip(st["final_x_m"], st["final_y_m"], strict=True):
        wall = min(x, y, size_m[0] - x, size_m[1] - y)
        n_box += int(bool(boxes) and min(_box_gap_m(x, y, b) for b in boxes) < wall)
    drove = ""
    keys = ["unit_id", "trial"]
    if steps is not None and set(keys) <= set(steps.columns) and set(keys) <= set(st.columns):
        last = steps.sort_values("time_s").groupby(keys, sort=False).tail(1).merge(st[keys], on=keys)
        by = last["behavior"].value_counts()
        drove = " Their last step was driven by " + ", ".join(f"{k} in {int(v)}" for k, v in by.items()) + "."
    return (
        f"{where_ended(eps)} Why trials end unfinished: of the {len(st)} stalled trials (in contact, hardly moving), "
        f"{n_box} ended nearer the obstacle box than a wall and {len(st) - n_box} nearer a wall (by the final axle "
        f"position).{drove} No fixed avoid drives in this single-behaviour set-up (lower_layers wander), so the "
        "robot pushes against whatever it meets until the experimenter lifts it.\n"
    )


def _share_cell(values: list[float]) -> str:
    """Median [95 % interval] of per-robot shares or means, 'n/a' for none."""
    return fmt_ci(*median_ci(np.array(values)), digits=2) if values else "n/a"


def early_late_md(learning: pd.DataFrame, behavior: str) -> str:
    """Early vs late learner iterations within one continuous run (Figs. 14-15: one learning run per robot) and
    the hand-offs shown apart: a Markdown section."""
    lr = learner_rows(learning, behavior)
    rows: list[dict[str, str]] = []
    spans = {
        "whole run (all trials in order, one Q-table): first vs last tenth": lambda u: (
            tenths(u["reward"].to_numpy(float)) if len(u) >= 2 * BIN else None
        ),
        "trial 1 alone (one continuous trial): first vs second half": lambda u: _halves(u, trial=1),
    }
    for label, cut in spans.items():
        neg0, neg1, m0, m1 = [], [], [], []
        for u in units_of(lr):
            parts = cut(u)
            if parts is None:
                continue
            a, b = parts
            neg0.append(float((a < 0).mean()))
            neg1.append(float((b < 0).mean()))
            m0.append(float(a.mean()))
            m1.append(float(b.mean()))
        rows.append(
            {
                "span": label,
                "robots": str(len(neg0)),
                "negative share, early": _share_cell(neg0),
                "negative share, late": _share_cell(neg1),
                "mean reward, early": _share_cell(m0),
                "mean reward, late": _share_cell(m1),
            }
        )
    hand = hand_off_rows(learning, behavior)
    n_all = len(lr) + len(hand)
    hand_txt = (
        f"Hand-offs (state 0: the learner is not released and the layers below drive; each still updates Q(0, .)) "
        f"are left out of the figures and findings above: {len(hand)} of {n_all} iterations "
        f"({len(hand) / max(n_all, 1):.0%}), mean reward {hand['reward'].mean():.2f}; the learner's own "
        f"{len(lr)} iterations have mean reward {lr['reward'].mean():.2f}."
        if len(hand)
        else "No hand-off iterations in this run."
    )
    return (
        "## Early vs late learner iterations within one run (Figs. 14-15)\n\n"
        "Per robot, the rewards of the learner's own iterations (action chosen by the Q-table), medians over robots "
        "with a 95 % interval; a robot's run is its trials in order (the Q-table carries over).\n\n"
        + md_table(pd.DataFrame(rows))
        + "\n\n"
        + hand_txt
        + "\n"
    )


def _halves(u: pd.DataFrame, trial: int) -> tuple[np.ndarray, np.ndarray] | None:
    """First and second half of a unit's learner rewards in one trial (None below 2 iterations)."""
    r = u.loc[u["trial"] == trial, "reward"].to_numpy(float) if "trial" in u.columns else np.array([])
    if r.size < 2:
        return None
    return r[: r.size // 2], r[r.size // 2 :]
