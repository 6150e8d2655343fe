"""Reporter of the Q-learning experiments (Wicaksono et al. 2011, secs. 4.4-4.7): Table 2, reward curves (Figs. 16, 17,
19), iterations to the target (Fig. 21), the learned-vs-fixed navigation comparison (Fig. 22), Q-table heatmaps,
before/after trajectories and a verdict on each paper finding; dispatches on the run's task and grid."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
import yaml  # noqa: E402
from scipy.stats import fisher_exact, spearmanr, wilcoxon  # noqa: E402

from legbots_cli.behaviors.q_behaviors import STATE_NAMES  # noqa: E402
from legbots_cli.config.arena import load_arena  # noqa: E402
from legbots_cli.report.base import Finding, RunData, Section  # noqa: E402
from legbots_cli.report.coordination import draw_arena  # noqa: E402
from legbots_cli.report.stats import fmt_ci, median_ci  # noqa: E402

PAPER_FILE = Path(__file__).resolve().parent / "paper" / "qlearning.yaml"
PNG_META = {"Software": None}  # no version string in the PNGs, so rebuilt reports diff cleanly
P_LEVEL: float = 0.05  # a directional claim holds when its one-sided test's p-value is below this
BIN: int = 10  # Fig. 16 averages the reward over every ten iterations
MIN_SHARE: float = 0.5  # curves stop where fewer than this share of a condition's robots are still learning
BIG: float = 1e9  # rank stand-in for "not finished" (slower than any finished time)
COLOURS = ("tab:blue", "tab:orange", "tab:green", "tab:red", "tab:purple", "tab:brown")


def paper_values() -> dict[str, Any]:
    """The paper's values with provenance (legbots_cli/report/paper/qlearning.yaml)."""
    return yaml.safe_load(PAPER_FILE.read_text(encoding="utf-8"))


def _params(run: RunData) -> dict[str, Any]:
    resolved = run.config.get("resolved_params") or [run.config.get("params", {})]
    return dict(resolved[0])


def _ranked(e: pd.DataFrame, col: str = "time_s") -> np.ndarray:
    """A time-like column per row with unfinished trials as BIG (for rank statistics)."""
    return np.where(e["success"].astype(bool), e[col].astype(float), BIG)


def search_iterations(eps: pd.DataFrame) -> pd.Series:
    """Fig. 21's count per trial: the search-target behaviour's learning iterations (not all control steps)."""
    col = "iterations_seek" if "iterations_seek" in eps.columns else "iterations"
    return eps[col].astype(float)


def _fmt_rank_ci(values: np.ndarray, digits: int = 1) -> str:
    """Median [95 % CI] of values in which BIG means 'not finished'."""
    med, lo, hi = median_ci(values)
    if not np.isfinite(med):
        return "n/a"

    def f(v: float) -> str:
        return "not finished" if v >= BIG / 2 else f"{v:.{digits}f}"

    return f"{f(med)} [{f(lo)}, {f(hi)}]"


def _fmt_time(v: float) -> str:
    """One time-like value, BIG shown as 'not finished'."""
    return "n/a" if not np.isfinite(v) else ("not finished" if v >= BIG / 2 else f"{v:.1f}")


def _one_sided_less(a: np.ndarray, b: np.ndarray) -> float:
    """Paired one-sided Wilcoxon p for 'a < b' (NaN when it cannot be computed)."""
    d = np.asarray(a, float) - np.asarray(b, float)
    if d.size == 0 or np.all(d == 0):
        return 1.0 if d.size else math.nan
    try:
        return float(wilcoxon(d, alternative="less").pvalue)
    except ValueError:
        return math.nan


def _spearman(x: np.ndarray, y: np.ndarray) -> tuple[float, float]:
    """Spearman rho and two-sided p; NaN when either input is constant (no ranking to correlate)."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    if x.size < 3 or np.all(x == x[0]) or np.all(y == y[0]):
        return math.nan, math.nan
    res = spearmanr(x, y)
    return float(res.statistic), float(res.pvalue)


def _save(fig: plt.Figure, path: Path) -> None:
    fig.tight_layout()
    fig.savefig(path, dpi=110, metadata=PNG_META)
    plt.close(fig)


# --- curves -------------------------------------------------------------------------------------------------------


def _band(ax: plt.Axes, x: np.ndarray, per_unit: list[np.ndarray], colour: str, label: str) -> None:
    """Median line and 95 % bootstrap band over units at each x (units shorter than x drop out)."""
    n_units = len(per_unit)
    xs, med, lo, hi = [], [], [], []
    for i, xv in enumerate(x):
        vals = np.array([u[i] for u in per_unit if i < len(u)])
        if vals.size < max(1, math.ceil(MIN_SHARE * n_units)):
            break
        m, a, b = median_ci(vals)
        xs.append(xv)
        med.append(m)
        lo.append(a)
        hi.append(b)
    if not xs:
        return
    ax.plot(xs, med, color=colour, lw=1.8, label=f"{label} (median, n = {n_units})")
    ax.fill_between(xs, lo, hi, color=colour, alpha=0.2, lw=0)


def _units(df: pd.DataFrame) -> list[pd.DataFrame]:
    order = "unit_index" if "unit_index" in df.columns else "unit_id"
    return [g for _, g in df.sort_values([order, "iteration"]).groupby(order, sort=True)]


def reward_curves(learning: pd.DataFrame, group: str | None, out: Path, stem: str, title: str) -> list[str]:
    """Fig. 16 (average reward per 10 iterations) and Fig. 17/19 (accumulated reward) per condition."""
    groups = [(None, learning)] if group is None else list(learning.groupby(group, sort=True))
    fig1, ax1 = plt.subplots(figsize=(6.4, 3.8))
    fig2, ax2 = plt.subplots(figsize=(6.4, 3.8))
    for i, (key, g) in enumerate(groups):
        colour = COLOURS[i % len(COLOURS)]
        label = "all robots" if key is None else f"{group} = {key}"
        units = _units(g)
        binned = [u.groupby((u["iteration"].to_numpy() - 1) // BIN)["reward"].mean().to_numpy() for u in units]
        n_bins = max((len(b) for b in binned), default=0)
        _band(ax1, (np.arange(n_bins) + 1) * BIN, binned, colour, label)
        cums = [u["cumulative_reward"].to_numpy() for u in units]
        n_it = max((len(c) for c in cums), default=0)
        _band(ax2, np.arange(1, n_it + 1), cums, colour, label)
    for ax, ylab in ((ax1, f"average reward over {BIN} iterations"), (ax2, "accumulated reward")):
        ax.axhline(0.0, color="0.5", lw=0.8)
        ax.set_xlabel("learning iteration")
        ax.set_ylabel(ylab)
        ax.legend(fontsize=8)
    ax1.set_title(f"{title}: average reward every {BIN} iterations", fontsize=10)
    ax2.set_title(f"{title}: accumulated reward", fontsize=10)
    names = [f"{stem}_avg_reward.png", f"{stem}_total_reward.png"]
    _save(fig1, out / names[0])
    _save(fig2, out / names[1])
    return names


def per_trial_curve(
    eps: pd.DataFrame,
    group: str,
    column: str,
    out: Path,
    name: str,
    ylab: str,
    title: str,
    ceiling: float | None = None,
) -> None:
    """Median over robots of `column` per trial, one line per `group` value, with 95 % bands."""
    fig, ax = plt.subplots(figsize=(6.4, 3.8))
    for i, (key, g) in enumerate(eps.groupby(group, sort=True)):
        trials = np.sort(g["trial"].unique())
        per_unit = [u.sort_values("trial")[column].to_numpy(float) for _, u in g.groupby("unit_id", sort=True)]
        _band(ax, trials, per_unit, COLOURS[i % len(COLOURS)], f"{group} = {key}")
    if ceiling is not None:
        ax.axhline(ceiling, color="0.4", ls=":", lw=1.0, label="unfinished (timeout)")
        ax.set_ylim(0.0, ceiling * 1.08)
    ax.set_xlabel("trial")
    ax.set_ylabel(ylab)
    ax.set_title(title, fontsize=10)
    ax.legend(fontsize=8)
    _save(fig, out / name)


# --- Q-tables and trajectories --------------------------------------------------------------------------------


def _q_tables(run: RunData, eps: pd.DataFrame, blob: str) -> dict[str, np.ndarray]:
    out: dict[str, np.ndarray] = {}
    for uid in eps["unit_id"].drop_duplicates():
        path = run.blob_path(str(uid), blob)
        if path.is_file():
            out[str(uid)] = np.load(path, allow_pickle=False)
    return out


def q_heatmaps(
    run: RunData, eps: pd.DataFrame, group: str | None, actions: list[str], blob: str, out: Path, name: str, title: str
) -> bool:
    """Median final Q-table over robots per condition, as annotated 4 x n_actions heatmaps."""
    groups = (
        [("all robots", eps)] if group is None else [(f"{group} = {k}", g) for k, g in eps.groupby(group, sort=True)]
    )
    tables = [(lab, list(_q_tables(run, g, blob).values())) for lab, g in groups]
    tables = [(lab, t) for lab, t in tables if t]
    if not tables:
        return False
    fig, axes = plt.subplots(1, len(tables), figsize=(3.3 * len(tables) + 0.6, 3.0), squeeze=False)
    allq = np.concatenate([np.stack(t).ravel() for _, t in tables])
    lim = max(float(np.abs(allq).max()), 1e-9)
    for ax, (lab, t) in zip(axes[0], tables, strict=False):
        q = np.median(np.stack(t), axis=0)
        ax.imshow(q, cmap="RdBu", vmin=-lim, vmax=lim, aspect="auto")
        for s in range(q.shape[0]):
            for a in range(q.shape[1]):
                ax.text(a, s, f"{q[s, a]:.2f}", ha="center", va="center", fontsize=7)
        ax.set_xticks(range(q.shape[1]), actions[: q.shape[1]], rotation=35, ha="right", fontsize=7)
        ax.set_yticks(range(q.shape[0]), [f"{i}: {n}" for i, n in enumerate(STATE_NAMES)], fontsize=7)
        ax.set_title(f"{lab} (median of {len(t)})", fontsize=8)
    fig.suptitle(title, fontsize=9)
    _save(fig, out / name)
    return True


def trajectories(
    eps: pd.DataFrame, steps: pd.DataFrame, group: str | None, arena_name: str, out: Path, name: str, title: str
) -> None:
    """Per condition, the lowest replicate's first trial (dashed) and last trial (solid) on the arena."""
    arena = load_arena(arena_name)
    groups = (
        [("all robots", eps)] if group is None else [(f"{group} = {k}", g) for k, g in eps.groupby(group, sort=True)]
    )
    fig, axes = plt.subplots(1, len(groups), figsize=(4.3 * len(groups), 4.2), squeeze=False)
    last = int(eps["trial"].max())
    for ax, (lab, g) in zip(axes[0], groups, strict=False):
        draw_arena(ax, arena)
        rep = int(g["replicate"].min())
        sel = g[g["replicate"] == rep]
        for _, e in sel[sel["trial"].isin([1, last])].sort_values("trial").iterrows():
            s = steps[(steps["unit_id"] == e["unit_id"]) & (steps["trial"] == e["trial"])].sort_values("t_s")
            first = int(e["trial"]) == 1
            ax.plot(
                s["x_m"],
                s["y_m"],
                ls="--" if first else "-",
                lw=1.2 if first else 1.8,
                color="tab:red" if first else "tab:blue",
                label=f"trial {int(e['trial'])} ({'before' if first else 'after'} learning): {e['finish']}",
            )
        ax.set_title(f"{lab}, replicate {rep}", fontsize=8)
        ax.legend(fontsize=7, loc="lower center")
    fig.suptitle(title, fontsize=9)
    _save(fig, out / name)


# --- sections -------------------------------------------------------------------------------------------------


def _avoid_learning_findings(eps: pd.DataFrame, learning: pd.DataFrame, fnd: dict) -> list[Finding]:
    """Figs. 16-17 and 14-15: reward per 10 iterations improves, accumulated reward grows, robots differ."""
    av = learning[learning["behaviour"] == "avoid"]
    first_bin, last_bin, finals = [], [], []
    for u in _units(av):
        r = u["reward"].to_numpy(float)
        if r.size >= 2 * BIN:
            first_bin.append(r[:BIN].mean())
            last_bin.append(r[-BIN:].mean())
        finals.append(u["cumulative_reward"].iloc[-1])
    p = _one_sided_less(np.array(first_bin), np.array(last_bin))
    f0, f1 = median_ci(np.array(first_bin)), median_ci(np.array(last_bin))
    held = bool(np.isfinite(p) and p < P_LEVEL and f1[0] > f0[0])
    out = [
        Finding(
            fnd["avoid_reward_improves"]["claim"],
            fnd["avoid_reward_improves"]["source"],
            held,
            f"mean reward of a robot's first {BIN} learning iterations {fmt_ci(*f0)}, of its last {BIN} "
            f"{fmt_ci(*f1)} (median [95 % CI] over {len(first_bin)} robots; one-sided Wilcoxon p = {p:.3f}; "
            f"held if p < {P_LEVEL})",
        )
    ]
    fin = median_ci(np.array(finals))
    out.append(
        Finding(
            fnd["avoid_total_grows"]["claim"],
            fnd["avoid_total_grows"]["source"],
            bool(fin[1] > 0),
            f"accumulated reward at the end of the run {fmt_ci(*fin, digits=1)} over {len(finals)} robots "
            "(held if the lower end of the interval is above 0)",
        )
    )
    n_last = int(eps["trial"].max())
    late = eps[eps["trial"] > n_last - max(1, n_last // 3)]
    c_first, c_late = _clean(eps[eps["trial"] == 1]), _clean(late)
    _, p_l = fisher_exact([[c_late.sum(), (~c_late).sum()], [c_first.sum(), (~c_first).sum()]], alternative="greater")
    out.append(
        Finding(
            fnd["learns_avoid"]["claim"],
            fnd["learns_avoid"]["source"],
            bool(p_l < P_LEVEL),
            f"trials finished without a collision: {c_first.mean():.0%} of {c_first.size} first trials, "
            f"{c_late.mean():.0%} of {c_late.size} trials in the last third (all robots pooled; one-sided "
            f"Fisher exact p = {p_l:.3f}, held if p < {P_LEVEL})",
        )
    )
    last = eps[(eps["trial"] == n_last) & eps["success"].astype(bool)]
    sides = np.sign(last["final_x_m"].to_numpy() - last["start_x_m"].to_numpy())
    n_left, n_right = int((sides < 0).sum()), int((sides > 0).sum())
    out.append(
        Finding(
            fnd["robots_differ"]["claim"],
            fnd["robots_differ"]["source"],
            bool(n_left and n_right),
            f"robots that finished their last trial: {n_left} passed the obstacle on the left, {n_right} "
            f"on the right (of {int(eps['unit_id'].nunique())} robots)",
        )
    )
    return out


def _clean(e: pd.DataFrame) -> np.ndarray:
    """Trial finished without a collision."""
    return (e["success"].astype(bool) & (e["collisions"] == 0)).to_numpy()


def _table2(eps: pd.DataFrame, learning: pd.DataFrame, paper: dict) -> tuple[str, list[Finding]]:
    t2, fnd = paper["table2"], paper["findings"]
    last = int(eps["trial"].max())
    late = eps["trial"] > last - max(1, last // 3)  # the last third of the trials: "after learning" for the verdict
    rows: list[dict] = []
    learned: dict = {}
    med_before: dict = {}
    med_after: dict = {}
    units: list = []
    for alpha, g in eps.groupby("alpha", sort=True):
        b, a = g[g["trial"] == 1].sort_values("unit_id"), g[g["trial"] == last].sort_values("unit_id")
        pv = t2["time_s"].get(float(alpha)) or t2["time_s"].get(alpha)
        rb, ra = _ranked(b), _ranked(a)
        med_before[alpha], med_after[alpha] = median_ci(rb)[0], median_ci(ra)[0]
        c_first, c_late = _clean(b), _clean(g[late[g.index]])
        _, p = fisher_exact([[c_late.sum(), (~c_late).sum()], [c_first.sum(), (~c_first).sum()]], alternative="greater")
        learned[alpha] = (float(p), c_first.mean(), c_late.mean())
        tot = learning[learning["alpha"] == alpha].groupby("unit_id")["cumulative_reward"].last()
        units.extend((float(alpha), float(v)) for v in tot.to_numpy())
        paper_cell = ("does not learn" if float(alpha) in t2["not_learning"] else "n/a") if pv is None else None
        rows.append(
            {
                "alpha": alpha,
                "paper before (s)": paper_cell or f"{pv['before']}",
                "before: trial 1 (s)": _fmt_rank_ci(rb),
                "finished": f"{int(b['success'].sum())}/{len(b)}",
                "paper after (s)": paper_cell or f"{pv['after']}",
                f"after: trial {last} (s)": _fmt_rank_ci(ra),
                "finished ": f"{int(a['success'].sum())}/{len(a)}",
                "collisions trial 1 / last (mean)": f"{b['collisions'].mean():.1f} / {a['collisions'].mean():.1f}",
                "clean finish: trial 1 -> last third": f"{c_first.mean():.0%} -> {c_late.mean():.0%} (p = {p:.3f})",
                "total reward": fmt_ci(*median_ci(tot.to_numpy()), digits=0),
            }
        )
    md = [
        "## Table 2 - time to finish the obstacle task before and after learning\n",
        f"Before learning = trial 1, after learning = trial {last} of each robot. Times are medians over robots "
        "with a 95 % bootstrap interval of the median; an unfinished trial (timeout or stuck) counts as *not "
        "finished* (slower than any time), so a median of *not finished* means at least half the robots did not "
        f"finish. 'Clean finish' = finished without a collision; its change from trial 1 to the last third of the "
        f"trials is tested with a one-sided Fisher exact test (the robot *learns* if p < {P_LEVEL}). Paper: "
        f"{t2['source']} ({t2['note']})\n",
        pd.DataFrame(rows).to_markdown(index=False) + "\n",
    ]
    findings: list[Finding] = []
    paper_alphas = [a for a in learned if float(a) in (0.5, 0.75, 1.0)]
    after_ok = [med_after[a] < BIG / 2 and med_after[a] <= med_before[a] for a in paper_alphas]
    findings.append(
        Finding(
            fnd["after_faster"]["claim"],
            fnd["after_faster"]["source"],
            bool(paper_alphas) and all(after_ok),
            "; ".join(
                f"alpha {a}: before {_fmt_time(med_before[a])} s, after {_fmt_time(med_after[a])} s"
                for a in paper_alphas
            )
            + " (medians; held if, for every paper alpha, the median robot finishes after learning and is no "
            "slower than before)",
        )
    )
    if 0.25 in learned:
        held = learned[0.25][0] >= P_LEVEL and all(learned[a][0] < P_LEVEL for a in paper_alphas)
        findings.append(
            Finding(
                fnd["alpha_025_fails"]["claim"],
                fnd["alpha_025_fails"]["source"],
                bool(held),
                "; ".join(
                    f"alpha {a}: clean finish {learned[a][1]:.0%} -> {learned[a][2]:.0%}, p = {learned[a][0]:.3f}"
                    for a in learned
                )
                + f" (held if alpha 0.25 does not learn, p >= {P_LEVEL}, while 0.5, 0.75 and 1 do)",
            )
        )
    b1 = eps[eps["trial"] == 1]
    rho, p_rho = _spearman(b1["alpha"].astype(float).to_numpy(), _ranked(b1))
    findings.append(
        Finding(
            fnd["higher_alpha_faster"]["claim"],
            fnd["higher_alpha_faster"]["source"],
            bool(rho < 0 and p_rho / 2 < P_LEVEL) if np.isfinite(p_rho) else None,
            f"trial-1 time (unfinished ranked last) vs alpha: Spearman rho = {rho:.2f}, one-sided "
            f"p = {p_rho / 2:.3f} over {len(b1)} robots; medians "
            + ", ".join(f"{a}: {_fmt_time(med_before[a])}" for a in med_before),
        )
    )
    ua = np.array(units)
    if len(ua) > 2:
        rho2, p2 = _spearman(ua[:, 0], ua[:, 1])
        findings.append(
            Finding(
                fnd["higher_alpha_more_reward"]["claim"],
                fnd["higher_alpha_more_reward"]["source"],
                bool(rho2 > 0 and p2 / 2 < P_LEVEL) if np.isfinite(p2) else None,
                f"total reward per robot vs alpha: Spearman rho = {rho2:.2f}, one-sided p = "
                f"{p2 / 2:.3f} over {len(ua)} robots",
            )
        )
    return "\n".join(md), findings


def _avoid_section(
    run: RunData, eps: pd.DataFrame, learning: pd.DataFrame, steps: pd.DataFrame | None, out: Path, paper: dict
) -> tuple[str, list[Finding]]:
    """Secs. 4.4-4.5: obstacle-avoidance learning with one or several learning rates."""
    p = _params(run)
    multi = eps["alpha"].nunique() > 1
    group = "alpha" if multi else None
    md, findings = [], []
    if multi:
        t2md, f2 = _table2(eps, learning, paper)
        md.append(t2md)
        findings.extend(f2)
    else:
        md.append(_trial_table(eps, None))
    names = reward_curves(
        learning[learning["behaviour"] == "avoid"], group, out, "avoid", "Obstacle-avoidance learning"
    )
    fig_a, fig_b = ("Fig. 16", "Fig. 17") if not multi else ("Fig. 16 style", "Fig. 19")
    md.append(
        f"## Rewards ({fig_a} and {fig_b})\n\nMedian over robots with a 95 % bootstrap band; the reward "
        f"average is over consecutive blocks of {BIN} learning iterations (a learning iteration = one action "
        f"held until the state changes or {p.get('iteration_s')} s). A curve stops where fewer than half of its "
        f"robots are still learning.\n\n![average reward]({names[0]})\n\n![accumulated reward]({names[1]})\n"
    )
    md.append(_why_unfinished(eps, learning))
    findings.extend(_avoid_learning_findings(eps, learning, paper["findings"]))
    md.append(
        _common_figures(
            run,
            eps,
            steps,
            group,
            [a["name"] for a in p.get("avoid_actions", [])],
            "q_final_avoid.npy",
            out,
            "Learned obstacle-avoidance Q-table",
        )
    )
    return "\n".join(md), findings


def _why_unfinished(eps: pd.DataFrame, learning: pd.DataFrame) -> str:
    """One checkable sentence on why trials end unfinished: the sec. 3.1 reward does not pay for passing."""
    avoid = learning[learning["behaviour"] == "avoid"]
    last = avoid[avoid["trial"] == avoid["trial"].max()] if len(avoid) else avoid
    neg = float((last["reward"] < 0).mean()) if len(last) else math.nan
    zero = float((last["state"] == 0).mean()) if len(last) else math.nan
    n_to = int((eps["finish"] == "timeout").sum())
    return (
        "Why trials end unfinished: the sec. 3.1 reward pays +2 for every iteration that is not very near, "
        "whether the robot passes the obstacle or stays clear of it, so in the last trial "
        f"{neg:.1%} of the learning iterations were punished and {zero:.0%} were spent in state 0 (far on both "
        f"sides), while {n_to} of {len(eps)} trials ended at the timeout (see the trajectories and the state-0 "
        "row of the Q-tables).\n"
    )


def _why_navigation(eps: pd.DataFrame, learning: pd.DataFrame) -> str:
    """One checkable sentence on the learned layer's last trial: how often punished, how often it drove forward."""
    av = learning[learning["behaviour"] == "avoid"]
    last = av[av["trial"] == av["trial"].max()]
    own = last[last["action"] >= 0]
    neg = float((last["reward"] < 0).mean()) if len(last) else math.nan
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


def _trial_table(eps: pd.DataFrame, group: str | None) -> str:
    """Per condition and trial: finished share, time, collisions, reward and iterations (medians [95 % CI])."""
    keys = ([group] if group else []) + ["trial"]
    rows = []
    for key, g in eps.groupby(keys, sort=True):
        key = key if isinstance(key, tuple) else (key,)
        row = dict(zip(keys, key, strict=False))
        row.update(
            {
                "finished": f"{int(g['success'].sum())}/{len(g)}",
                "time (s)": _fmt_rank_ci(_ranked(g)),
                "collisions": fmt_ci(*median_ci(g["collisions"]), digits=1),
                "reward": fmt_ci(*median_ci(g["total_reward"]), digits=0),
                "iterations": fmt_ci(*median_ci(g["iterations"]), digits=0),
            }
        )
        rows.append(row)
    return (
        "## Trials\n\nMedian [95 % CI] over robots per trial; time of an unfinished trial counts as *not "
        "finished*; iterations = learning iterations of the trial (an action held until the state changes or "
        "iteration_s).\n\n" + pd.DataFrame(rows).to_markdown(index=False) + "\n"
    )


def _common_figures(
    run: RunData,
    eps: pd.DataFrame,
    steps: pd.DataFrame | None,
    group: str | None,
    actions: list[str],
    blob: str,
    out: Path,
    title: str,
) -> str:
    md = []
    if q_heatmaps(run, eps, group, actions, blob, out, "q_tables.png", title):
        md.append(
            "## Learned Q-tables\n\nFinal Q-table of each robot, median over robots per condition "
            "(rows: the four sec. 3.1 states; alone the behaviour acts in state 0 too; as a Fig. 7 layer its "
            "state-0 row is the value learned while the lower layers drive).\n\n![Q-tables](q_tables.png)\n"
        )
    if steps is not None and len(steps):
        arena = str(eps["arena"].iloc[0])
        trajectories(
            eps,
            steps,
            group,
            arena,
            out,
            "trajectories.png",
            "Before (trial 1, dashed) and after learning (last trial, solid)",
        )
        md.append(
            "## Trajectories before and after learning (Figs. 14, 15, 18, 20, 22 style)\n\n"
            "![trajectories](trajectories.png)\n"
        )
    return "\n".join(md)


def _search_section(
    run: RunData, eps: pd.DataFrame, learning: pd.DataFrame, steps: pd.DataFrame | None, out: Path, paper: dict
) -> tuple[str, list[Finding]]:
    """Sec. 4.6: search-target learning from two homes; iterations to reach the candle per trial (Fig. 21)."""
    fnd, p = paper["findings"], _params(run)
    group = "home"
    md = [_trial_table(eps, group)]
    n_it = search_iterations(eps)
    cap = int(n_it.max()) if len(n_it) else 0
    iters = np.where(eps["success"].astype(bool), n_it, float(cap))
    per_trial_curve(
        eps.assign(iters=iters),
        group,
        "iters",
        out,
        "iterations.png",
        "search-target learning iterations to the candle",
        "Fig. 21 style: iterations to reach the target",
        ceiling=float(cap),
    )
    md.append(
        "## Iterations to reach the target (Fig. 21)\n\nMedian over robots with a 95 % bootstrap band of the "
        "search-target behaviour's learning iterations per trial; an unfinished trial (timeout or stuck) is "
        f"drawn at the largest count of any trial, {cap} iterations (dotted line).\n\n"
        "![iterations](iterations.png)\n"
    )
    seek = learning[learning["behaviour"] == "seek"]
    names = reward_curves(seek, group, out, "search", "Search-target learning")
    md.append(
        f"## Rewards of search-target learning\n\n![average reward]({names[0]})\n\n![accumulated reward]({names[1]})\n"
    )
    neg = float((seek["reward"] < 0).mean()) if len(seek) else math.nan
    findings = [
        Finding(
            fnd["search_negative"]["claim"],
            fnd["search_negative"]["source"],
            bool(np.isfinite(neg) and neg > 0.5),
            f"{neg:.0%} of {len(seek)} search-target learning iterations were rewarded negatively "
            "(held if more than half)",
        )
    ]
    last = int(eps["trial"].max())
    b = eps[eps["trial"] == 1].sort_values("unit_id")
    a = eps[eps["trial"] == last].sort_values("unit_id")
    a, b = a.assign(search_iterations=search_iterations(a)), b.assign(search_iterations=search_iterations(b))
    pw = _one_sided_less(_ranked(a, "search_iterations"), _ranked(b, "search_iterations"))
    mb, ma = _fmt_rank_ci(_ranked(b, "search_iterations"), 0), _fmt_rank_ci(_ranked(a, "search_iterations"), 0)
    findings.append(
        Finding(
            fnd["search_faster_later"]["claim"],
            fnd["search_faster_later"]["source"],
            bool(np.isfinite(pw) and pw < P_LEVEL),
            f"iterations to the candle, trial 1 {mb}, trial {last} {ma} (median [95 % CI] over "
            f"{len(a)} robots, unfinished ranked last; paired one-sided Wilcoxon p = {pw:.3f})",
        )
    )
    md.append(
        _common_figures(
            run,
            eps,
            steps,
            group,
            [x["name"] for x in p.get("search_actions", [])],
            "q_final_seek.npy",
            out,
            "Learned search-target Q-table",
        )
    )
    return "\n".join(md), findings


def _navigation_section(
    run: RunData, eps: pd.DataFrame, learning: pd.DataFrame | None, steps: pd.DataFrame | None, out: Path, paper: dict
) -> tuple[str, list[Finding]]:
    """Sec. 4.7: learned vs fixed obstacle avoidance on the complete arena (Fig. 22)."""
    fnd, p = paper["findings"], _params(run)
    last = int(eps["trial"].max())
    rows = []
    for (learn, home), g in eps.groupby(["learn", "home"], sort=True):
        for tr in (1, last):
            e = g[g["trial"] == tr]
            rows.append(
                {
                    "avoid layer": "learned" if learn != "none" else "fixed (Table 1 robot)",
                    "home": home,
                    "trial": tr,
                    "success": f"{int(e['success'].sum())}/{len(e)}",
                    "time (s)": _fmt_rank_ci(_ranked(e)),
                    "collisions": fmt_ci(*median_ci(e["collisions"]), digits=1),
                }
            )
    md = [
        "## Learned vs fixed obstacle avoidance on the complete arena (Fig. 22)\n",
        f"Trial 1 and trial {last} of each robot; success = the stop behaviour fired at the candle; medians with "
        "95 % bootstrap intervals, unfinished trials ranked last.\n",
        pd.DataFrame(rows).to_markdown(index=False) + "\n",
        _trial_table(eps, "learn"),
    ]
    lr = eps[eps["learn"] != "none"]
    findings = []
    if len(lr):
        a, b = lr[lr["trial"] == last], lr[lr["trial"] == 1]
        ok = a["success"].mean() >= 0.5 and a["collisions"].mean() <= b["collisions"].mean()
        fx = eps[(eps["learn"] == "none") & (eps["trial"] == last)]
        findings.append(
            Finding(
                fnd["navigation_succeeds"]["claim"],
                fnd["navigation_succeeds"]["source"],
                bool(ok),
                f"learned robots, last trial: success {a['success'].mean():.0%}, collisions (mean) "
                f"{a['collisions'].mean():.1f} vs {b['collisions'].mean():.1f} in trial 1; fixed "
                f"robots, last trial: success {fx['success'].mean():.0%}, collisions "
                f"{fx['collisions'].mean():.1f} (held if at least half the learned robots succeed "
                "and collide no more than in trial 1)",
            )
        )
    if learning is not None and len(learning):
        names = reward_curves(
            learning[learning["behaviour"] == "avoid"],
            "home",
            out,
            "navigation",
            "Learned avoidance on the complete arena",
        )
        md.append(
            f"## Rewards of the learned avoid layer\n\n![average reward]({names[0]})\n\n"
            f"![accumulated reward]({names[1]})\n"
        )
        md.append(_why_navigation(eps, learning))
    md.append(
        _common_figures(
            run,
            lr if len(lr) else eps,
            steps,
            "home",
            [x["name"] for x in p.get("avoid_actions", [])],
            "q_final_avoid.npy",
            out,
            "Learned obstacle-avoidance Q-table (complete arena)",
        )
    )
    return "\n".join(md), findings


def _assumptions(run: RunData) -> list[str]:
    p = _params(run)

    def acts(key: str) -> str:
        return ", ".join(f"{a['name']} (v {a['v']}, omega {a['omega']})" for a in p.get(key, []))

    arena = load_arena(p.get("arena", "simple"))
    return [
        f"Arena `{arena.name}` is a reconstruction (the paper's figure is an image): {arena.description}.",
        "States (sec. 3.1): near/far on the left and right sensor. Obstacle: ultrasonic range below "
        f"{p.get('us_near_cm')} cm is near; below {p.get('us_very_near_cm')} cm is very near (reward). Candle: light "
        f"reading above {p.get('light_near')} counts is near, above {p.get('light_very_near')} very near (reward); "
        f"stop (success) at {p.get('light_stop')} counts. The paper gives no thresholds.",
        "Rewards from 002 sec. 3.1 (with the minus signs): avoid +2 / -1 / -2 for no / one / both sensors very near; "
        "search +4 / -1 / -2 for both / one / neither very near.",
        f"Action sets (the paper lists none): avoid = {acts('avoid_actions')}; search = {acts('search_actions')} "
        "(fractions of the 0.50 m/s top wheel speed). The avoid set backs off only while turning: with the sec. 3.1 "
        "reward any step that is not very near earns +2, and in trial runs a straight reverse was learned as an "
        "endless retreat (the robot never passed the obstacle), while a set with no backing action left robots "
        "dithering in front of an obstacle that sat in the blind gap between the two ultrasonic cones.",
        f"Learning: Watkins Q-learning, alpha "
        f"{run.config.get('grid', {}).get('alpha') or p.get('alpha')}, gamma {p.get('gamma')}, "
        f"policy {p.get('policy')} with random tie-break, Q initialised to {p.get('q_init')}; one update per learning "
        f"iteration, an action held until the state changes or {p.get('iteration_s')} s (sensing every "
        f"{p.get('control_period_s')} s, the NXC loop pinging both ultrasonic sensors in turn); scope "
        f"{p.get('scope')}: alone = the learned behaviour acts in all four states (secs. 4.4-4.6), layer = released "
        "in states 1-3, with Q(0, .) learned from the iterations the lower layers drive in state 0 (sec. 4.7); a "
        "transition ending at the candle (stop) is terminal.",
        f"Trials: {p.get('n_trials')} per robot, the Q-table kept between them; the robot is put back at its home "
        f"pose (jitter {p.get('pose_jitter_xy_m')} m / {p.get('pose_jitter_yaw_rad')} rad std) for each trial. "
        + (
            "Finishing the obstacle task = the axle crosses a goal line "
            f"{p.get('goal_distance_m')} m ahead of home along the home heading, or the stop behaviour fires. "
            if p.get("goal") == "line"
            else "A trial succeeds when the stop behaviour fires at the candle. "
        )
        + f"A trial ends unfinished at {p.get('timeout_s')} s, or when the robot is stuck against a wall or obstacle "
        f"(in contact for {p.get('stall_s')} s while its axle moved less than {p.get('stall_m')} m and it turned less "
        "than 0.3 rad: the experimenter lifts it).",
        "Collisions are contact onsets with walls or obstacles, checked once per control step. The ultrasonic "
        "model has the NXT 9846's minimum range (no echo from a surface nearer than 6 cm, e.g. when pressed "
        "against it); the robot reads an echo lost right after a near reading, or a side in contact ahead of the "
        "axle, as 0 cm, so a bump is very near and punished (-1 / -2).",
        f"Fixed behaviours (search target, stop, wander, and avoid for the baseline) as in the Table 1 robot: cruise "
        f"{p.get('cruise_speed')}, avoid speed {p.get('avoid_speed')} / turn {p.get('avoid_turn')}, search turn gain "
        f"{p.get('seek_turn_gain')}, wander turn +/-{p.get('wander_turn_max')} every {p.get('wander_period_s')} s.",
    ]


def build(run: RunData, out: Path) -> Section:
    """Write the figures into `out` and return the Markdown section, findings and assumptions."""
    out.mkdir(parents=True, exist_ok=True)
    title = run.config.get("title") or run.experiment
    if not run.has_table("episodes"):
        return Section(title=title, markdown="_This run wrote no episodes table._\n")
    paper = paper_values()
    eps = run.table("episodes")
    learning = run.table("learning") if run.has_table("learning") else None
    steps = run.table("steps") if run.has_table("steps") else None
    learn_modes = set(eps["learn"])
    if "none" in learn_modes or run.config.get("task") == "q_navigation":
        md, findings = _navigation_section(run, eps, learning, steps, out, paper)
    elif learning is None or learning.empty:
        md, findings = _trial_table(eps, None), []
    elif learn_modes == {"search"}:
        md, findings = _search_section(run, eps, learning, steps, out, paper)
    else:
        md, findings = _avoid_section(run, eps, learning, steps, out, paper)
    md = f"Reproduced from {run.provenance()}.\n\n" + md
    return Section(title=title, markdown=md, assumptions=_assumptions(run), findings=findings)
