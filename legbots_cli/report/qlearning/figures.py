"""Figures of the Q-learning reports: reward curves (Figs. 16, 17, 19), per-trial curves (Fig. 21), Q-tables and
before/after trajectories (Figs. 14, 15, 18, 20, 22 style)."""

from __future__ import annotations

from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from legbots_cli.behaviors.q_behaviors import STATE_NAMES
from legbots_cli.config.arena import load_arena
from legbots_cli.report.base import RunData
from legbots_cli.report.figures import draw_arena, save_png, stop_radius_m
from legbots_cli.report.qlearning.findings import BIN, units
from legbots_cli.tasks.params.nxt import QNavigationParams

COLOURS = ("tab:blue", "tab:orange", "tab:green", "tab:red", "tab:purple", "tab:brown")
MIN_RUNNING: int = 3  # the median line stops where fewer robots than this are still learning


def median_band(per_unit: list[np.ndarray]) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Per index i: the median, 25th and 75th percentile over the units still running at i, and how many are.

    Units are ragged (a robot that finishes its trials stops learning): index i pools only the units with an
    i-th value, so the band never mixes in the last value of a robot that has stopped."""
    n = max((len(u) for u in per_unit), default=0)
    med, lo, hi, count = (np.full(n, np.nan) for _ in range(4))
    for i in range(n):
        vals = np.array([u[i] for u in per_unit if i < len(u)], dtype=float)
        count[i] = vals.size
        med[i], lo[i], hi[i] = np.median(vals), np.percentile(vals, 25), np.percentile(vals, 75)
    return med, lo, hi, count


def reward_curves(
    learning: pd.DataFrame, group: str | None, out: Path, stem: str, title: str, source: str
) -> list[str]:
    """Fig. 16 (average reward per 10 iterations) and Figs. 17/19 (accumulated reward): every robot as a thin
    line, and per condition the per-iteration median reward over the robots still running (with its
    interquartile band), accumulated for the second figure."""
    groups = [(None, learning)] if group is None else list(learning.groupby(group, sort=True))
    fig1, ax1 = plt.subplots(figsize=(6.6, 3.9))
    fig2, ax2 = plt.subplots(figsize=(6.6, 3.9))
    for i, (key, g) in enumerate(groups):
        colour = COLOURS[i % len(COLOURS)]
        label = "all robots" if key is None else f"{group} = {key}"
        us = units(g)
        rewards = [u["reward"].to_numpy(float) for u in us]
        binned = [r[: r.size // BIN * BIN].reshape(-1, BIN).mean(axis=1) for r in rewards]
        for b, r in zip(binned, rewards, strict=False):
            ax1.plot((np.arange(b.size) + 1) * BIN, b, color=colour, lw=0.5, alpha=0.3)
            ax2.plot(np.arange(1, r.size + 1), np.cumsum(r), color=colour, lw=0.5, alpha=0.3)
        med, lo, hi, count = median_band(binned)
        keep = count >= min(MIN_RUNNING, len(us))
        x = (np.arange(med.size) + 1) * BIN
        ax1.plot(x[keep], med[keep], color=colour, lw=2.0, label=f"{label}: median over running robots (n = {len(us)})")
        ax1.fill_between(x[keep], lo[keep], hi[keep], color=colour, alpha=0.2, lw=0)
        med_r, _, _, count_r = median_band(rewards)
        keep_r = count_r >= min(MIN_RUNNING, len(us))
        ax2.plot(
            np.arange(1, med_r.size + 1)[keep_r],
            np.cumsum(med_r)[keep_r],
            color=colour,
            lw=2.0,
            label=f"{label}: accumulated per-iteration median",
        )
    for ax, ylab in ((ax1, f"average reward over {BIN} iterations"), (ax2, "accumulated reward")):
        ax.axhline(0.0, color="0.5", lw=0.8)
        ax.set_xlabel("learner iteration (hand-offs left out)")
        ax.set_ylabel(ylab)
        ax.legend(fontsize=7)
    ax1.set_title(f"{title}: reward per {BIN} iterations (thin: each robot; band: 25-75 %)", fontsize=9)
    ax2.set_title(f"{title}: accumulated reward (thin: each robot)", fontsize=9)
    fig1.tight_layout()
    fig2.tight_layout()
    return [
        save_png(fig1, out / f"{stem}_avg_reward.png", source=source),
        save_png(fig2, out / f"{stem}_total_reward.png", source=source),
    ]


def per_trial_curve(
    eps: pd.DataFrame,
    group: str,
    column: str,
    out: Path,
    name: str,
    ylab: str,
    title: str,
    source: str,
    ceiling: float | None = None,
) -> str:
    """Every robot's `column` per trial (thin) and the median over robots per trial, one colour per `group`."""
    fig, ax = plt.subplots(figsize=(6.4, 3.8))
    for i, (key, g) in enumerate(eps.groupby(group, sort=True)):
        colour = COLOURS[i % len(COLOURS)]
        for _, u in g.groupby("unit_id", sort=True):
            u = u.sort_values("trial")
            ax.plot(u["trial"], u[column], color=colour, lw=0.5, alpha=0.3)
        med = g.groupby("trial")[column].median()
        ax.plot(
            med.index,
            med.values,
            color=colour,
            lw=2.0,
            marker="o",
            ms=3,
            label=f"{group} = {key}: median (n = {g['unit_id'].nunique()})",
        )
    if ceiling is not None:
        ax.axhline(ceiling, color="0.4", ls=":", lw=1.0, label="unfinished (timeout)")
        ax.set_ylim(0.0, ceiling * 1.08)
    ax.set_xlabel("trial")
    ax.set_ylabel(ylab)
    ax.set_title(title, fontsize=10)
    ax.legend(fontsize=7)
    fig.tight_layout()
    return save_png(fig, out / name, source=source)


def representative(g: pd.DataFrame) -> str:
    """The unit shown for a condition: its lowest replicate (the same robot in the Q-table and trajectory figures)."""
    rep = int(g["replicate"].min())
    return str(g.loc[g["replicate"] == rep, "unit_id"].iloc[0])


def q_tables(
    run: RunData, eps: pd.DataFrame, group: str | None, actions: list[str], blob: str, out: Path, name: str, title: str
) -> list[str] | None:
    """The final Q-table of one representative robot per condition (lowest replicate), annotated, with a colour
    bar; returns the unit ids shown, or None when the run stored no Q-table."""
    groups = (
        [("all robots", eps)] if group is None else [(f"{group} = {k}", g) for k, g in eps.groupby(group, sort=True)]
    )
    shown = []
    for lab, g in groups:
        uid = representative(g)
        path = run.blob_path(uid, blob)
        if path.is_file():
            shown.append(
                (lab, uid, int(g.loc[g["unit_id"] == uid, "replicate"].iloc[0]), np.load(path, allow_pickle=False))
            )
    if not shown:
        return None
    lim = max(max(float(np.abs(q).max()) for *_, q in shown), 1e-9)
    fig, axes = plt.subplots(1, len(shown), figsize=(3.6 * len(shown) + 1.6, 3.6), squeeze=False, layout="constrained")
    im = None
    for ax, (lab, uid, rep, q) in zip(axes[0], shown, strict=False):
        im = ax.imshow(q, cmap="RdBu", vmin=-lim, vmax=lim, aspect="auto")
        for s in range(q.shape[0]):
            for a in range(q.shape[1]):
                ax.text(a, s, f"{q[s, a]:.2f}", ha="center", va="center", fontsize=7)
        ax.set_xticks(range(q.shape[1]), actions[: q.shape[1]], rotation=35, ha="right", fontsize=7)
        ax.set_yticks(range(q.shape[0]), [f"{i}: {n}" for i, n in enumerate(STATE_NAMES)], fontsize=7)
        ax.set_title(f"{lab}\nrobot {uid[:8]} (replicate {rep})", fontsize=8)
    if im is not None:
        fig.colorbar(im, ax=list(axes[0]), shrink=0.85, label="Q(s, a)")
    fig.suptitle(title, fontsize=9)
    save_png(fig, out / name, source=run.provenance())
    return [uid for _, uid, _, _ in shown]


def trajectories(
    eps: pd.DataFrame,
    steps: pd.DataFrame,
    group: str | None,
    params: QNavigationParams,
    out: Path,
    name: str,
    title: str,
    source: str,
    baseline: pd.DataFrame | None = None,
) -> str:
    """Per condition, the representative robot's first trial (dashed) and last trial (solid) on the arena, with
    the stop radius, the finish line (goal: line) and, where the run has it, the fixed-avoidance robot of the same
    home and replicate (grey)."""
    arena = load_arena(str(eps["arena"].iloc[0]))
    groups = (
        [("all robots", eps)] if group is None else [(f"{group} = {k}", g) for k, g in eps.groupby(group, sort=True)]
    )
    fig, axes = plt.subplots(1, len(groups), figsize=(4.4 * len(groups), 5.2), squeeze=False)
    last = int(eps["trial"].max())
    radius = stop_radius_m(arena, params.light_stop)
    finish = params.goal_distance_m if params.goal == "line" else None

    def path(uid: str, trial: int) -> pd.DataFrame:
        return steps[(steps["unit_id"] == uid) & (steps["trial"] == trial)].sort_values("time_s")

    for ax, (lab, g) in zip(axes[0], groups, strict=False):
        draw_arena(ax, arena, stop_radius=radius, finish_line_m=finish, homes=sorted(set(g["home"])))
        uid = representative(g)
        e_u = g[g["unit_id"] == uid]
        for _, e in e_u[e_u["trial"].isin([1, last])].sort_values("trial").iterrows():
            s = path(uid, int(e["trial"]))
            first = int(e["trial"]) == 1
            ax.plot(
                s["x_m"],
                s["y_m"],
                ls="--" if first else "-",
                lw=1.2 if first else 1.8,
                color="tab:red" if first else "tab:blue",
                label=f"trial {int(e['trial'])} ({'before' if first else 'after'} learning): {e['finish']}",
            )
        if baseline is not None and len(baseline):
            rep, home = int(e_u["replicate"].iloc[0]), str(e_u["home"].iloc[0])
            b = baseline[(baseline["home"] == home) & (baseline["replicate"] == rep) & (baseline["trial"] == last)]
            if len(b):
                s = path(str(b["unit_id"].iloc[0]), last)
                ax.plot(
                    s["x_m"],
                    s["y_m"],
                    color="0.35",
                    lw=1.2,
                    ls="-",
                    label=f"fixed avoidance, trial {last}: {b['finish'].iloc[0]}",
                )
        ax.set_title(f"{lab}, robot {uid[:8]} (replicate {int(e_u['replicate'].iloc[0])})", fontsize=8)
        ax.legend(fontsize=6, loc="upper center", bbox_to_anchor=(0.5, -0.16), ncol=1)
    fig.suptitle(title, fontsize=9)
    fig.tight_layout()
    return save_png(fig, out / name, source=source)
