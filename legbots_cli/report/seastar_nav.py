"""Reporter of the sea-star navigation experiments (Prihastono et al. 2012, seed 000): wander, search, learning.

Wandering (Fig. 9), reaching a static and a moving light (Fig. 10), and the learning comparison behind the paper's
claim that hybrid coordination speeds up fuzzy Q-learning (the pre-registered analysis of report.seastar_learning:
episodes to criterion, one-sided log-rank, Holm over the claims, four verdicts), with curves, trajectories and rule
tables."""

from __future__ import annotations

from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from legbots_cli.behaviors.seastar import oa_partitions, ts_partitions
from legbots_cli.config.arena import load_arena
from legbots_cli.learning.fuzzy_q import FQLSettings, FQLSystem
from legbots_cli.report.base import Finding, RunData, Section
from legbots_cli.report.figures import draw_arena, save_png
from legbots_cli.report.rank_tests import paired_less
from legbots_cli.report.seastar_ladder import (
    NO_LEARNING,
    arrivals_figure,
    gate_text,
    has_ladder,
    ladder_table,
    learning_gates,
    rungs,
)
from legbots_cli.report.seastar_learning import (
    WINDOW,
    Claim,
    comparison_claim,
    decide_family,
    etc_by_arm,
    learning_claim,
)
from legbots_cli.report.seastar_physics import kept_setting, physics_setting
from legbots_cli.report.stats import fmt_ci, median_ci
from legbots_cli.report.verdicts import NOT_TESTABLE, Verdict, decide, resample_pairs, simulated_power
from legbots_cli.tasks.params.seastar import ActionSpec
from legbots_cli.tasks.params.seastar import SeastarNavParams as Params

CLAIM = "Hybrid coordination (HHCN) speeds up the learning of the fuzzy Q-learning behaviours"
CLAIM_SOURCE = (
    "seed 000_c9ea17c6a866ab49.txt (Prihastono et al. 2012), Conclusion: \"the use of hybrid "
    "coordination node can speed up the learning time of fuzzy q-learning\"; also the Abstract"
)
COLOURS = {
    "hybrid": "tab:blue",
    "competitive": "tab:orange",
    "monolithic": "tab:red",
    "hand": "black",
    "static": "tab:green",
    "moving": "tab:purple",
    "none": "tab:gray",
}


def _params(run: RunData) -> Params:
    """The first condition's resolved parameters, typed (the task's Params: its values and defaults)."""
    return run.params(Params)


def _written_stop_on(run: RunData) -> str | None:
    """Stop's cue as the run wrote it: None for a registration 1 run, made before the stop_on knob existed (the
    typed Params would fill in today's default, light; stop_value came in the same commit, so it too is
    registration 2's only where stop_on is written)."""
    resolved = run.config.get("resolved_params") or [run.config.get("params", {})]
    cue = dict(resolved[0]).get("stop_on")
    return None if cue is None else str(cue)


CLAIM_MONOLITHIC = (
    "Two FQL behaviours under hybrid coordination learn faster than one monolithic FQL over all five inputs"
)
CLAIM_MONOLITHIC_SOURCE = (
    "seed 000, Introduction (\"Q-learning can not be directly used ... due to the problems of the curse of "
    "dimensionality\"; \"it is necessary to uses more than one learning module\") and Conclusion"
)
CLAIM_FIG10 = "Under hybrid coordination the robot learns to find the light while avoiding obstacles (Fig. 10)"
CLAIM_FIG10_SOURCE = "seed 000, Results b (Fig. 10) and Conclusion (\"enables the robot to learn the right policy\")"
PREREG = "experiments/preregistration/seastar_learning.md"
PREREG_COMMIT = "bfc9116"  # the commit that added the pre-registration, before the confirmatory run started
PREREG_2 = "experiments/preregistration/seastar_learning_2.md"  # registration 2 (issue 33): the ladder design
PREREG_2_COMMIT = "f2f3470"  # the commit that adds registration 2, before any confirmatory run of it
# registration 2's stated power at its n = 20 robots per arm (its "Power" section), given with a gated verdict
REGISTERED_POWER_2: dict[str, str] = {
    "C1": "83 % against the stated minimal hazard ratio of 4 (99 % at the pilot's own effect)",
    "C2": "83 % against a hazard ratio of 4 (100 % at the pilot's own effect)",
    "F10": "82 % (bootstrap of the pilot's hybrid robots)",
}
GATE_POWER_2 = "98-100 % per arm"  # registration 2's power of the learning gate at n = 20
ASSEMBLED: dict[str, str] = {  # runs assembled from another run's units (pre-registration Amendment 1)
    "20261218-100045-54fde9": (
        " Confirmatory data (pre-registration Amendment 1): units 0-39 (hybrid, competitive) of run "
        "`seastar_learning/20261218-084832-f6ddf7`, computed at commit bfc9116 from 08:48:32 to 09:49:59 UTC "
        "(61.5 min wall with 2 workers on the 2 shared CPUs, load average 7-19; 123 worker-minutes, 47-346 s per "
        "robot), copied unchanged into this 2-arm run; the wall time above is the assembly's, not the computation's."
    )
}
FAMILY_SIZE: int = 3  # C1, C2, F10: Holm keeps this family even when a run cannot test C2 (no monolithic arm)


# --- figures -------------------------------------------------------------------------------------------------------


def _band(ax: plt.Axes, x: np.ndarray, per_unit: np.ndarray, colour: str, label: str) -> bool:
    """Median over units at each episode with its 95 % distribution-free interval where n allows one (n >= 6);
    returns whether any band was drawn."""
    stats = [median_ci(per_unit[:, i]) for i in range(per_unit.shape[1])]
    med, lo, hi = (np.array([s[j] for s in stats]) for j in range(3))
    ax.plot(x, med, color=colour, lw=1.8, label=f"{label} (median, n = {per_unit.shape[0]})")
    ok = np.isfinite(lo) & np.isfinite(hi)
    if ok.any():
        ax.fill_between(x, np.where(ok, lo, med), np.where(ok, hi, med), color=colour, alpha=0.2, lw=0)
    return bool(ok.any())


def _share_band(ax: plt.Axes, g: pd.DataFrame, colour: str, label: str) -> None:
    """Share of robots that arrive at each episode, with a 95 % Wilson band (issue 29 item 7: arrivals, not a
    time that sits at the timeout)."""
    by = g.groupby("episode")["success"].agg(["sum", "count"])
    x, k, n = by.index.to_numpy(int), by["sum"].to_numpy(float), by["count"].to_numpy(float)
    y = k / n
    z = 1.96
    c = (y + z * z / (2 * n)) / (1 + z * z / n)
    h = z * np.sqrt(y * (1 - y) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    ax.plot(x, y, color=colour, lw=1.8, label=f"{label} (share, n = {g['unit_id'].nunique()})")
    ax.fill_between(x, c - h, c + h, color=colour, alpha=0.2, lw=0)


def learning_curves(eps: pd.DataFrame, group: str, timeout: float, out: Path, light: bool = True) -> str:
    """Collisions, arrivals (share of robots per episode; only with a light) and reward per episode."""
    cols = [("collisions", "collisions per episode")]
    if light:
        cols += [
            ("success", f"arrivals (share of robots; {timeout:g} s timeout)"),
            ("reward", "reward per episode, eqs. (8) + (9)"),
        ]
    else:
        cols += [("reward", "reward per episode, eq. (8)")]
    fig, axes = plt.subplots(1, len(cols), figsize=(4.5 * len(cols), 3.8), squeeze=False)
    banded = False
    n_ep = int(eps["episode"].max())
    for ax, (col, lab) in zip(axes[0], cols, strict=True):
        for key, g in eps.groupby(group, sort=True):
            colour = COLOURS.get(str(key), "tab:red")
            if col == "success":
                _share_band(ax, g, colour, f"{group} = {key}")
                ax.set_ylim(-0.02, 1.02)
                continue
            mat = g.pivot_table(index="unit_id", columns="episode", values=col, aggfunc="first").to_numpy(float)
            x = np.arange(1, mat.shape[1] + 1)
            banded = _band(ax, x, mat, colour, f"{group} = {key}") or banded
        ax.set_xlabel("episode")
        ax.set_xticks(range(1, n_ep + 1, max(1, n_ep // 10)))
        ax.set_ylabel(lab)
        ax.legend(fontsize=7)
    title = "Learning curves: median over robots (arrivals: share of robots, 95 % Wilson band)"
    if banded:
        title += "; 95 % distribution-free intervals of the median"
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    save_png(fig, out / "learning_curves.png")
    return "learning_curves.png"


def trajectories(
    eps: pd.DataFrame,
    steps: pd.DataFrame,
    group: str | None,
    arena_name: str,
    out: Path,
    name: str,
    title: str,
    arrive_radius_m: float | None = None,
) -> None:
    """Per condition, the lowest replicate's first (dashed) and last (solid) episode; the light's path if it moved;
    the arrival radius around the lamp when there is a light (none: no lamp drawn)."""
    arena = load_arena(arena_name)
    groups = [("all", eps)] if group is None else [(f"{group} = {k}", g) for k, g in eps.groupby(group, sort=True)]
    fig, axes = plt.subplots(1, len(groups), figsize=(4.6 * len(groups), 4.2), squeeze=False)
    last = int(eps["episode"].max())
    for ax, (lab, g) in zip(axes[0], groups, strict=True):
        draw_arena(ax, arena, stop_radius=arrive_radius_m, candle=arrive_radius_m is not None)
        rep = int(g["replicate"].min())
        sel = g[g["replicate"] == rep]
        for _, e in sel[sel["episode"].isin(sorted({1, last}))].sort_values("episode").iterrows():
            s = steps[(steps["unit_id"] == e["unit_id"]) & (steps["episode"] == e["episode"])].sort_values("step")
            first = int(e["episode"]) == 1 and last > 1
            ax.plot(
                s["x_m"],
                s["y_m"],
                ls="--" if first else "-",
                lw=1.2 if first else 1.8,
                color="tab:red" if first else "tab:blue",
                label=f"episode {int(e['episode'])}: {e['finish']}, {int(e['collisions'])} collisions",
            )
            moved = s[["light_x_m", "light_y_m"]].drop_duplicates()
            if len(moved) > 1:
                ax.plot(
                    moved["light_x_m"],
                    moved["light_y_m"],
                    color="goldenrod",
                    lw=1.0,
                    ls=":",
                    label=f"light path (episode {int(e['episode'])})",
                )
                ax.plot(
                    moved["light_x_m"].iloc[-1:], moved["light_y_m"].iloc[-1:], marker="*", color="goldenrod", ms=10
                )
        ax.set_title(f"{lab}, replicate {rep}", fontsize=8)
        ax.legend(fontsize=6, loc="lower right")
    fig.suptitle(title, fontsize=9)
    fig.tight_layout()
    save_png(fig, out / name)


def rule_heatmaps(run: RunData, eps: pd.DataFrame, group: str | None, p: Params, out: Path) -> list[str]:
    """Median final q-table over robots per condition, for OA-FQL (27 rules) and TS-FQL (9 rules), with the greedy
    conclusion of each rule marked. Readable at print size: row labels 8 pt under an axis title naming the inputs,
    one colour scale for all panels of a behaviour, symmetric about 0 at the largest |q| shown (so no cell
    saturates), its limit stated on the colour bar."""
    names = []
    specs = [
        ("avoid", oa_partitions(), [a.name for a in p.oa_actions]),
        ("search", ts_partitions(), [a.name for a in p.ts_actions]),
    ]
    groups = (
        [("all robots", eps)] if group is None else [(f"{group} = {k}", g) for k, g in eps.groupby(group, sort=True)]
    )
    label_pt, row_in = 8.0, 0.2  # row label size, pt, and row pitch, inches (8 pt text is 0.11 in tall)
    for beh, parts, actions in specs:
        tables = []
        for lab, g in groups:
            qs = [
                np.load(run.blob_path(str(u), f"q_final_{beh}.npy"), allow_pickle=False)
                for u in g["unit_id"].drop_duplicates()
                if run.blob_path(str(u), f"q_final_{beh}.npy").is_file()
            ]
            if qs:
                tables.append((lab, np.median(np.stack(qs), axis=0), len(qs)))
        if not tables:
            continue
        labels = FQLSystem.create(parts, np.zeros((max(1, len(actions)), 3)), FQLSettings(0.5, 0.5)).rule_labels()
        lim = max(float(max(np.abs(q).max() for _, q, _ in tables)), 1e-9)  # the largest |q|: nothing saturates
        n_rows = len(labels)
        fig, axes = plt.subplots(
            1,
            len(tables),
            figsize=(0.6 * len(actions) * len(tables) + 3.6, row_in * n_rows + 2.4),
            squeeze=False,
            layout="constrained",
        )
        im = None
        for k, (ax, (lab, q, n)) in enumerate(zip(axes[0], tables, strict=True)):
            im = ax.imshow(q, cmap="RdBu", vmin=-lim, vmax=lim, aspect="auto")
            best = np.argmax(q, axis=1)
            for i, j in enumerate(best):
                if np.ptp(q[i]) > 0.0:  # a rule whose q's never moved has no learned conclusion
                    ax.text(j, i, "*", ha="center", va="center", fontsize=label_pt)
            ax.set_xticks(range(q.shape[1]), actions[: q.shape[1]], rotation=45, ha="right", fontsize=label_pt)
            ax.set_xlabel("action", fontsize=label_pt + 1)
            if k == 0:
                ax.set_yticks(range(q.shape[0]), labels[: q.shape[0]], fontsize=label_pt)
                ax.set_ylabel(f"rule: fuzzy set of {' / '.join(pt.name for pt in parts)}", fontsize=label_pt + 1)
            else:  # the same rules on every panel: labelled once
                ax.set_yticks(range(q.shape[0]), [""] * q.shape[0])
            ax.set_title(f"{lab} (median of {n})", fontsize=label_pt + 1)
        if im is not None:
            bar = fig.colorbar(im, ax=list(axes[0]), shrink=0.8, pad=0.02)
            bar.set_label(f"q (scale symmetric about 0 at the largest |q| = {lim:.3g})", fontsize=label_pt)
            bar.ax.tick_params(labelsize=label_pt)
        fig.suptitle(
            f"Learned {'OA' if beh == 'avoid' else 'TS'}-FQL rule table "
            "(q; * = greedy conclusion of a rule that learned)",
            fontsize=label_pt + 2,
        )
        name = f"rules_{beh}.png"
        save_png(fig, out / name)
        names.append(name)
    return names


def _fmt_reach(v: float) -> str:
    """A time to target, or 'not reached' (inf)."""
    return "not reached" if not np.isfinite(v) else f"{v:.1f}"


def _episode_table(eps: pd.DataFrame, group: str | None, timeout: float, light: bool = True) -> str:
    keys = ([group] if group else []) + ["episode"]
    last = int(eps["episode"].max())
    shown = sorted({1, min(2, last), (last + 1) // 2, last})
    rows = []
    for key, g in eps[eps["episode"].isin(shown)].groupby(keys, sort=True):
        key = key if isinstance(key, tuple) else (key,)
        row = dict(zip(keys, key, strict=True))
        t = np.where(g["success"].astype(bool), g["time_s"].astype(float), np.inf)
        med, lo, hi = median_ci(t)
        row.update(
            {
                "reached": f"{int(g['success'].sum())}/{len(g)}",
                "time to target (s)": f"{_fmt_reach(med)} [{_fmt_reach(lo)}, {_fmt_reach(hi)}]",
                "collisions": fmt_ci(*median_ci(g["collisions"]), digits=1),
                "reward": fmt_ci(*median_ci(g["reward"]), digits=0),
                "coverage": fmt_ci(*median_ci(g["coverage"]), digits=3),
                "min feet on ground": int(g["min_feet_on_ground"].min()),
            }
        )
        if not light:  # wandering: no target to reach
            row.pop("reached")
            row.pop("time to target (s)")
        rows.append(row)
    return (
        f"Median [95 % distribution-free CI; n/a below 6 robots] over robots; an episode ends at the target (stop "
        f"fired), a fall, or {timeout:g} s.\n\n" + pd.DataFrame(rows).to_markdown(index=False) + "\n"
    )


def _arrival_table(eps: pd.DataFrame, group: str | None, radius: float, cue: str = "floor") -> str:
    """Where stop fired: the body centre's distance to the lamp at arrival."""
    rows = []
    for key, g in eps.groupby(group, sort=True) if group else [("all", eps)]:
        hit = g[g["success"].astype(bool)]
        d = hit["final_distance_m"].to_numpy(float)
        rows.append(
            {
                group or "robots": key,
                "arrivals": f"{len(hit)}/{len(g)} episodes",
                "distance at arrival, median (m)": f"{np.median(d):.3f}" if d.size else "n/a",
                "max (m)": f"{d.max():.3f}" if d.size else "n/a",
            }
        )
    what = (
        "the largest light reading at or above eq. (9)'s upper threshold (stop's light cue, 'very near')"
        if cue == "light"
        else f"the body centre within {radius:g} m of the lamp (stop's floor cue)"
    )
    return f"Arrival = {what}, checked at every sensor sample:\n\n" + pd.DataFrame(rows).to_markdown(index=False) + "\n"


def _share_table(steps: pd.DataFrame, group: str | None) -> str:
    if steps is None or steps.empty:
        return ""
    keys = [group] if group else []
    rows = []
    for key, g in steps.groupby(keys, sort=True) if keys else [((), steps)]:
        key = key if isinstance(key, tuple) else (key,)
        row = dict(zip(keys, key, strict=True))
        mono = "learned_fql" in steps.columns and bool(steps["learned_fql"].any())
        for b in ("stop", "avoid", "search", "wander", "escape") + (("fql",) if mono else ()):
            row[f"{b} leads"] = f"{(g['behavior'] == b).mean():.0%}"
        row["avoid learns"] = f"{g['learned_avoid'].mean():.0%}"
        row["search learns"] = f"{g['learned_search'].mean():.0%}"
        if mono:
            row["fql (monolithic) learns"] = f"{g['learned_fql'].mean():.0%}"
        if "differs_other" in g.columns:
            row["other coordinator differs"] = f"{g['differs_other'].mean():.1%}"
        rows.append(row)
    return (
        "Share of FQL iterations in which each behaviour had the largest contribution, in which each FQL "
        "behaviour contributed (and so learned), and in which the other coordinator (competitive for hybrid, hybrid "
        "for competitive and monolithic) would have sent a different command from the same behaviour responses "
        "(issue 20: where the coordinators differ at all):\n\n" + pd.DataFrame(rows).to_markdown(index=False) + "\n"
    )


def _feet_table(steps: pd.DataFrame, group: str | None) -> str:
    """Fewest feet per iteration (the minimum over its physics steps) and the spells under 3 feet."""
    if steps is None or steps.empty or "below3_s" not in steps.columns:
        return ""
    rows = []
    for key, g in steps.groupby(group, sort=True) if group else [("all", steps)]:
        two = g[g["min_feet_on_ground"] < 3]
        rows.append(
            {
                group or "robots": key,
                "iterations": len(g),
                "with < 3 feet at some physics step": f"{len(two)} ({len(two) / max(1, len(g)):.1%})",
                "of them touching a wall/obstacle": f"{int(two['touching'].sum())}" if len(two) else "0",
                "time under 3 feet, total (s)": f"{g['below3_s'].sum():.2f}",
                "longest in one iteration (s)": f"{g['below3_s'].max():.3f}",
                "fewest feet": int(g["min_feet_on_ground"].min()),
            }
        )
    spells = steps[steps["min_feet_on_ground"] < 3].sort_values("below3_s", ascending=False).head(5)
    cols = [c for c in ([group] if group else []) + ["unit_id", "episode", "time_s", "below3_s", "touching", "d_s_ir"]]
    listing = (
        "\nThe longest spells (time under 3 feet within one iteration; d_s_ir the largest IR reading of the "
        "iteration):\n\n" + spells[cols].to_markdown(index=False) + "\n"
        if len(spells)
        else ""
    )
    return (
        "Feet on the ground, counted at every physics step (issue 20; before, one sample per 1.2 s iteration at the "
        "same gait phase). The gait itself keeps >= 3 feet down on flat ground (seastar_gait); an iteration with "
        "fewer is a spell in which a foot is lifted off the floor, typically by a leg resting on a wall or "
        "obstacle (the `touching` column is the contact state at the iteration's end):\n\n"
        + pd.DataFrame(rows).to_markdown(index=False)
        + "\n"
        + listing
    )


def _stop_assumptions(p: Params, stop_on: str | None, ladder: bool = True) -> list[str]:
    """Stop's cue and value: registration 2's light cue and held stop (issue 33), or registration 1's floor disc;
    `stop_on` the cue as the run wrote it (None: a registration 1 run, which had no such field)."""
    if p.light == "none" and stop_on:
        return ["No light (Fig. 9, wandering): stop and target search take no part."]
    if stop_on != "light":
        return [
            f"Arrival (issue 20): stop fires when the body centre is within {p.arrive_radius_m} m of the lamp. "
            "The light alone cannot mark that (over 0.3-1.5 m the inverse-square lamp spans more than the 0..1024 scale "
            "between eq. (9)'s thresholds), so stop reads a floor cue, an ASSUMPTION: the lamp stands in a painted disc "
            "of that radius and a downward-looking reflectance sensor under the body centre sees it (as the 30 cm candle "
            "circle of the Trinity College fire-fighting robot contest). Checked at every sensor sample; reachable from "
            "the start (tests/tasks/test_seastar_nav.py walks a robot in from 0.36 m).",
        ]
    gamma = p.gamma
    out = [
        f"Stop (issue 33; 000 line 23: \"Stop behavior has highest priority\"; the paper does not say what fires "
        f"it): stop fires when the largest light reading at a sensor sample reaches {p.light_high}, eq. (9)'s "
        "upper threshold, the band in which (9) pays +1 - the light 'very near', as NXT paper 001's pseudo-code has "
        "its stop (\"IF light sensors is very near with candle light THEN robot is stop\"). With this lamp that is "
        "about 0.85 m from the lamp facing it (the arrival table). Every iteration short of arrival then has eq. (9) "
        "<= 0: there is no +1 band to hover in (registration 1's 0.3 m floor disc lay inside the +1 band, and its "
        "robots learned to hover about 0.93 m out).",
        f"Stop's value (issue 33, ours): stop is a behaviour that holds the robot at the light, where eqs. (8)-(9) "
        f"would go on paying what they pay at the stop pose; the simulation ends the episode there, so each learner's "
        f"last transition bootstraps on r_stop / (1 - gamma) (stop_value: {p.stop_value}; gamma {gamma:g}). "
        "Known answer (tests/behaviors/test_seastar_stop.py, behaviors/seastar_stop.arrival_worth): arriving is "
        f"worth {1 + gamma / (1 - gamma):g} to TS-FQL against at most 0 for staying in any band short of it, and "
        f"{2 + 2 * gamma / (1 - gamma):g} to the monolithic learner (reward (8) + (9)) against at most "
        f"{1 / (1 - gamma):g}; with V = 0 at stop the monolithic learner would prefer wandering clear (10 > 2). "
        "OA-FQL is indifferent (10 either way): eq. (8) pays for clearance, not for the light. Alternatives: V = 0 "
        "(stop_value: zero), the floor disc (stop_on: floor).",
    ]
    if not ladder:
        return out
    return out + [
        "Timeout, start (what the issue allows to change, issue 33): the start is `"
        + str(p.home)
        + f"` and the timeout {p.timeout_s} s (registration 2: chosen from the pilot, 2-3 times the hand "
        "controller's arrival times there and shorter than most untrained arrivals there; the ladder shows this "
        "run's).",
        "The ladder (issue 33, ours): the floor is each arm with learn: false - q stays 0, so every firing rule's "
        "greedy choice is a tie broken uniformly at random (learning/policies.greedy): a random action per rule and "
        "iteration through the same coordinator; the ceiling is behaviors/seastar_hand.py (coordinator: hand) below "
        "the same stop, with the OA and TS action sets above; the learning gate and its consequence for the verdicts "
        "are registration 2's.",
    ]


def _activation_assumption(p: Params, stop_on: str | None) -> str:
    """The activation functions: registration 2's graded ramps (issue 33) or registration 1's steps;
    `stop_on` as in _stop_assumptions."""
    if stop_on != "light":
        return (
            f"Activation functions (issue 20): a_stop = 1 on arrival, else 0; a_OA = ramp(max IR; {p.ir_on}, "
            f"{p.ir_full}) (0 at or below {p.ir_on}, 1 at or above {p.ir_full}, linear between: "
            f"\"proportional to the distance\" read as growing with nearness); a_TS = ramp(max light; "
            f"{p.light_on}, {p.light_full}); a_wander = 1, forward {p.wander_speed} with a random "
            f"turn within +/-{p.wander_turn_max} redrawn every {p.wander_period_s} s. TS is fully active "
            "wherever the lamp is in view, so hybrid and competitive differ only where OA is partly active (see the "
            "share table)."
        )
    return (
        f"Activations (issue 33): a_stop = 1 when stop fires, else 0; a_OA = ramp(max IR; {p.ir_on}, "
        f"{p.ir_full}): 0 up to the IR noise floor (3 sd), then linear in the reading to full scale, where "
        "\"1024 ... means that the robot has collided\" (000, after eq. (8): \"The value of activation parameter is "
        "proportional to the distance between the sensors and the obstacle\", read as proportional to the nearness "
        f"the reading measures); a_TS = ramp(max light; {p.light_on}, {p.light_full}): 0 while the "
        "lamp is not seen (ambient + 5 sd), then linear in the reading to full scale (the paper states no TS "
        "activation; graded like OA's, issue 33); a_wander = 1 "
        + (
            "only where neither OA nor TS responds (wander_when: idle: the lowest priority fills in; always active "
            "it took ~80 % of a hybrid command wherever TS was partly active)"
            if p.wander_when == "idle"
            else "at every iteration (wander_when: always)"
        )
        + f", forward {p.wander_speed} with a random turn within +/-{p.wander_turn_max} redrawn every "
        f"{p.wander_period_s} s. Registration 1 had steps (a_OA 300-600, a_TS 160-200 counts). The share "
        "table gives how often the other coordinator would have sent a different command."
    )


def _assumptions(p: Params, arena_desc: str, stop_on: str | None = None, ladder: bool = False) -> list[str]:
    """The report's assumptions; `stop_on` the cue as the run wrote it (None: registration 1, see
    _written_stop_on), for the lines that differ between the two registrations."""

    def acts(specs: tuple[ActionSpec, ...]) -> str:
        return ", ".join(f"{a.name} ({a.forward}, {a.lateral}, {a.turn})" for a in specs)

    return [
        f"Arena `{p.arena}` is a reconstruction (the paper's Figs. 9-10 are images): {arena_desc}. The "
        "moving light follows a scripted path at a constant speed (the paper: \"displaced manually\"); the carried "
        "light collides with nothing.",
        "Light cells (the paper: two, \"on different sides of the robot\", 0..1024; issue 20): both at the front of "
        "the body rim on the fore-aft axis, looking ahead, on either side of a thin vertical baffle; gain cos^4 of "
        "the angle off the axis times the baffle's lit share (1 on the open side, 1 - tan|theta| / tan 30 deg on the "
        "shaded side, 0 beyond 30 deg; robots/seastar/geometry.yaml). The distance to the lamp and the angle off the "
        "axis are then both smallest facing the lamp, so eq. (9)'s larger reading is maximal at heading 0 at every "
        "distance (tests/robots/seastar/test_seastar_sensors.py, 0.3-2 m, headings +-90 deg), as the paper's \"rewarded "
        "when it is faced toward the light source\" requires. Before: cells at +-60 deg on the rim with axes splayed "
        "+-20 deg, whose larger reading peaked 24-26 deg off the lamp. Lamp: 360 counts at 1 m over an ambient 150 "
        "(arenas/cluttered.yaml): facing it from 1.56 m the larger reading is ~320 (eq. 9: 0), turned 25 deg away "
        "below 300 (-1), >= 800 (+1) within ~0.85 m. Start pose: the arena's `" + str(p.home) + "`.",
        *_stop_assumptions(p, stop_on, ladder),
        "Monolithic arm (coordinator: monolithic; like-for-like, issue 20): one FQL over all five inputs (the same "
        "3 + 2 partitions: 243 rules), offered the union of the two action sets (OA's 5 and TS's 10, move_forward "
        "once: 14), between the same stop and wander in the same hybrid node hierarchy, with the same sensors, "
        "iteration, stall rule, alpha, gamma, epsilon, credit rule and episodes. What still differs, by "
        "construction: one learner instead of two; its reward is eq. (8) + eq. (9) of the same iteration; its "
        "activation is max(a_OA, a_TS); the hierarchy has one node fewer (stop > fql > wander).",
        "Actions are bounded to Euclidean length 1 (issue 20): the Carreras node scales an output longer than 1 "
        "back to 1 and the competitive coordinator does not, so the turns of length 1.02-1.04 would have left the "
        "two arms different commands even at a_d = 1. Bounded, both send the same command whenever the dominant "
        "behaviour is fully active.",
        "OA-FQL actions (forward, lateral, turn) before bounding, fifth reconstructed as turn_left by mirror "
        f"symmetry of the printed four: {acts(p.oa_actions)}.",
        "TS-FQL actions before bounding, ten reconstructed from the seven printed (the repeated little turn-right "
        "read as little turn-left; turn-left, move-forward and a second rotate direction added; forward/backward "
        f"plus four mirrored pairs): {acts(p.ts_actions)}.",
        "Fuzzy partitions (the paper gives none): three triangular sets per sensor, centred at the reward "
        f"thresholds: IR 0 / {p.d_k} / {p.d_collide} (far / near / very near; 27 OA rules), light "
        f"150 (the ambient) / {p.light_low} / {p.light_high} (dark / dim / bright; 9 TS rules); "
        "product t-norm.",
        f"Rewards as printed: eq. (8) with d_s = the largest IR reading over the iteration (the text's \"shortest "
        f"distance\" on the 0 = far, 1024 = touching scale), d_k = {p.d_k}, collision = a new contact with a "
        f"wall or obstacle or a reading above {p.d_collide}; eq. (9) with d_s = the largest light reading, "
        f"thresholds {p.light_low} and {p.light_high}.",
        _activation_assumption(p, stop_on),
        f"One FQL iteration = one coordinated command held for {p.iteration_s} s (one gait cycle), sensors "
        f"sampled {p.samples_per_iteration} times during it.",
        f"Credit rule (ours, an ASSUMPTION; credit: {p.credit}): with `share` a behaviour learns from "
        "an iteration at alpha x c, c its coefficient in the executed command (competitive: 1 for the winner, 0 "
        "otherwise; hybrid: its node weight); with `full` at alpha whenever c > 0 (Jouffe's FQL step unchanged). "
        "Neither paper states a rule; experiments/seastar_learning_credit.yaml runs the comparison without it.",
        f"FQL: alpha {p.alpha}, gamma {p.gamma}, per-rule epsilon-greedy {p.epsilon}, q "
        f"initialised to {p.q_init}, eligibility traces lambda {p.trace_lambda} (0 = off); the "
        "q-tables are kept across the episodes of a robot; reaching the target is terminal"
        + (
            ", its bootstrap the held stop's value (see stop above)."
            if stop_on is not None and p.stop_value == "held"  # registration 1 had no held stop (V = 0)
            else " (V = 0 there)."
        ),
        f"Stall rule (ours; the paper does not say its robot gets stuck): when the body moved less than "
        f"{p.stall_min_m} m over {p.stall_iterations} iterations while "
        + ("an IR reading was above d_k" if stop_on is not None else "OA was active")
        + " or the robot "
        f"touched a wall or obstacle, a scripted escape runs for {p.escape_iterations} iterations (forward "
        f"{p.escape_forward}, turn {p.escape_turn} away from the side whose IR reads more); no behaviour "
        "learns from an escape iteration (behavior `escape` in the steps table); episodes count escapes.",
        f"Hybrid coordination: Carreras node hierarchy stop > OA > TS > wander with k = {p.k}; competitive: "
        "the highest-priority behaviour with activation above 0 drives alone.",
    ]


def _learning_findings(
    eps: pd.DataFrame, confirmatory: bool = True, registration: int = 1, not_learned: tuple[str, ...] = ()
) -> tuple[list[Finding], str]:
    """The pre-registered claims C1, C2, F10 (report.seastar_learning), Holm over them; and the Fig. 10 table per
    arm. A run of another experiment (e.g. the credit sensitivity run) gets the same analysis, labelled exploratory.
    `not_learned`: the arms whose learning gate failed (registration 2): then every verdict is not testable: no
    learning, naming them."""
    prereg, commit = (PREREG, PREREG_COMMIT) if registration == 1 else (PREREG_2, PREREG_2_COMMIT)
    status = (
        f"pre-registered: {prereg} at commit {commit}"
        if confirmatory
        else f"exploratory: outside the pre-registered family, analysed as {prereg} states"
    )
    n_ep = int(eps["episode"].max())
    etc = etc_by_arm(eps)
    claims: list[Claim] = []
    info: dict[str, tuple[str, str]] = {}
    if "hybrid" in etc and "competitive" in etc:
        claims.append(comparison_claim("C1", etc["hybrid"], etc["competitive"], n_ep, ("hybrid", "competitive")))
        info["C1"] = (CLAIM, CLAIM_SOURCE)
    if "hybrid" in etc and "monolithic" in etc:
        claims.append(comparison_claim("C2", etc["hybrid"], etc["monolithic"], n_ep, ("hybrid", "monolithic")))
        info["C2"] = (CLAIM_MONOLITHIC, CLAIM_MONOLITHIC_SOURCE)
    if "hybrid" in etc:
        claims.append(learning_claim("F10", eps[eps["coordinator"] == "hybrid"]))
        info["F10"] = (CLAIM_FIG10, CLAIM_FIG10_SOURCE)
    decided = decide_family(claims, family_size=FAMILY_SIZE)
    findings = []
    for c in claims:
        v, q, power = decided[c.key]
        claim, source = info[c.key]
        tail = f"; Holm-adjusted two-sided p = {q:.3f} over the {FAMILY_SIZE} pre-registered claims (C1, C2, F10)"
        if np.isfinite(power):
            tail += f"; power of the forward test at this n against the observed effect {power:.0%}"
        evidence = c.evidence + tail + f" ({status})"
        if not_learned:  # registration 2: no learning to speed up, whatever the tests say
            power_2 = REGISTERED_POWER_2.get(c.key, "not stated")
            arms = ", ".join(not_learned)
            v, evidence = (
                Verdict(NOT_TESTABLE, n=v.n, reason=f"no learning: {arms} not above its untrained floor"),
                f"**{NO_LEARNING}** (the learning gate failed, registered power {GATE_POWER_2}; see the ladder; "
                f"registered power of this claim at n = 20: {power_2}). " + evidence,
            )
        findings.append(Finding(f"{c.key}: {claim}", source, v.label == "held", evidence, verdict=v))
    rows = []
    for key, g in eps.groupby("coordinator", sort=True):
        first = g[g["episode"] <= max(1, n_ep // 3)]
        last = g[g["episode"] > n_ep - max(1, n_ep // 3)]
        rows.append(
            {
                "coordinator": key,
                "robots": g["unit_id"].nunique(),
                "arrivals, first third": f"{int(first['success'].sum())}/{len(first)}",
                "arrivals, last third": f"{int(last['success'].sum())}/{len(last)}",
                "last episode": f"{int(g[g['episode'] == n_ep]['success'].sum())}/{g['unit_id'].nunique()}",
                "met criterion": f"{int((etc[str(key)] <= n_ep).sum())}/{etc[str(key)].size}",
                "episodes to criterion, median": "never"
                if np.median(etc[str(key)]) > n_ep
                else f"{np.median(etc[str(key)]):g}",
            }
        )
    table = (
        f"## Coordinators compared ({status})\n\nCriterion: {WINDOW} consecutive episodes that "
        "reach the light; a robot that never meets it is censored at its last episode (one-sided log-rank). Fig. 10 "
        "per arm (not pooled):\n\n" + pd.DataFrame(rows).to_markdown(index=False) + "\n"
    )
    if "monolithic" not in etc and registration == 1:
        table += (
            "\nC2 (hybrid vs monolithic) is not tested: this run has no monolithic arm (pre-registration, Amendment "
            "1); it enters Holm with p = 1, so the correction is the pre-registered one over 3 claims.\n"
        )
    return findings, table


def _fig10_by_light(eps: pd.DataFrame) -> list[Finding]:
    """seastar_search_target: Fig. 10 per light condition (static, moving), learning tested as in F10, Holm over
    the conditions."""
    claims = [learning_claim(str(k), g) for k, g in eps.groupby("light", sort=True) if k != "none"]
    decided = decide_family(claims)
    out = []
    n_ep = int(eps["episode"].max())
    for c in claims:
        v, q, power = decided[c.key]
        g = eps[(eps["light"] == c.key) & (eps["episode"] == n_ep)]
        ev = (
            f"{int(g['success'].sum())}/{len(g)} robots reached the {c.key} light in their last episode; "
            + c.evidence
            + f"; Holm-adjusted two-sided p = {q:.3f} over {len(claims)} conditions"
            + (f"; power at this n against the observed effect {power:.0%}" if np.isfinite(power) else "")
        )
        out.append(
            Finding(
                f"The robot learns to find the {c.key} light while avoiding obstacles (Fig. 10)",
                "seed 000, Results b (Fig. 10) and Conclusion",
                v.label == "held",
                ev,
                verdict=v,
            )
        )
    return out


def _fig9_finding(eps: pd.DataFrame, p: Params) -> Finding:
    """seastar_wander: OA-FQL learns to avoid obstacles while wandering: fewer collisions in the last episode than in
    the first (paired, one-sided Wilcoxon)."""
    n_ep = int(eps["episode"].max())
    w = eps.pivot_table(index="unit_id", columns="episode", values="collisions", aggfunc="first")
    first, last = w[1].to_numpy(float), w[n_ep].to_numpy(float)
    fwd, rev = paired_less(last, first), paired_less(first, last)
    pre = decide(fwd, rev if n_ep > 1 else None)
    power = None
    if pre.label == "inconclusive":  # resample robots (pairs kept) at this n, against the observed effect
        draw = resample_pairs(last, first)
        power = simulated_power(paired_less, last, first, np.random.default_rng(20), n_sim=2000, alpha=0.05, draw=draw)
    v = decide(fwd, rev if n_ep > 1 else None, power=power, effect="the observed effect")
    cov = median_ci(eps["coverage"])
    return Finding(
        "The robot wanders the cluttered arena, learning to avoid obstacles (Fig. 9)",
        "seed 000, Results a (Fig. 9) and Conclusion (\"to avoid obstacle\")",
        v.label == "held",
        f"collisions in episode 1: mean {first.mean():.1f}, in episode {n_ep}: mean {last.mean():.1f} "
        f"({first.size} robots); {fwd.text()}, reverse p = {rev.p_value:.3f}; coverage "
        f"{fmt_ci(*cov, digits=3)} of the arena's {p.coverage_cell_m} m cells (the paper gives no number)",
        verdict=v,
    )


def _wall_time(run: RunData) -> str:
    """' Wall time: 52.3 min with 2 workers.' from the manifest (empty when the run has no end time)."""
    from datetime import datetime

    m = run.manifest
    try:
        t0 = datetime.fromisoformat(str(m["started_utc"]).replace("Z", "+00:00"))
        t1 = datetime.fromisoformat(str(m["ended_utc"]).replace("Z", "+00:00"))
    except (KeyError, TypeError, ValueError):
        return ""
    workers = m.get("workers") or ["?"]
    host = m.get("host", {})
    return (
        f" Wall time: {(t1 - t0).total_seconds() / 60:.1f} min with {workers[-1]} workers on {host.get('cpus', '?')} "
        "CPUs shared with other sessions."
    )


def build(run: RunData, out: Path) -> Section:
    """Write the figures into `out` and return the Markdown section, findings and assumptions."""
    out.mkdir(parents=True, exist_ok=True)
    title = run.config.get("title") or run.experiment
    if not run.has_table("episodes"):
        return Section(title=title, markdown="_This run wrote no episodes table._\n")
    eps = run.table("episodes")
    steps = run.table("steps") if run.has_table("steps") else pd.DataFrame()
    p = _params(run)
    arena = load_arena(str(eps["arena"].iloc[0]))
    timeout = p.timeout_s
    grid = run.config.get("grid", {}) or {}
    group = (
        "coordinator" if len(grid.get("coordinator", [])) > 1 else ("light" if len(grid.get("light", [])) > 1 else None)
    )
    if group and not steps.empty and group not in steps.columns:  # the run writer adds grid knobs to every table
        steps = steps.merge(eps[["unit_id", "episode", group]], on=["unit_id", "episode"], how="left")
    has_light = p.light != "none" or group == "light"
    radius = p.arrive_radius_m
    stop_on = _written_stop_on(run)
    everything, ladder = eps, group == "coordinator" and has_ladder(eps, p)
    if ladder:  # the tables and claims below are the learners'; the ladder has the floor and the ceiling
        eps = eps[rungs(eps, p) == "learner"]
        steps = steps[steps["unit_id"].isin(set(eps["unit_id"]))] if not steps.empty else steps
    md = [
        f"Reproduced from {run.provenance()}.{_wall_time(run)}{ASSEMBLED.get(run.run_id, '')}\n",
        "## Episodes" + (" (learners)" if ladder else "") + "\n",
        _episode_table(eps, group, timeout, light=has_light),
    ]
    if has_light:
        md.append(_arrival_table(eps, group, radius, stop_on or "floor"))
    md += [_share_table(steps, group), _feet_table(steps, group)]
    findings: list[Finding] = []
    if not steps.empty:
        trajectories(
            eps,
            steps,
            group,
            arena.name,
            out,
            "trajectories.png",
            "Top view: first (dashed) and last (solid) episode of the lowest replicate"
            + (f"; dotted: the {radius:g} m arrival radius" if has_light else ""),
            arrive_radius_m=radius if has_light else None,
        )
        md.append("## Trajectories (Figs. 9-10 style)\n\n![trajectories](trajectories.png)\n")
    if int(eps["episode"].max()) > 1:
        md.append(
            "## Learning curves\n\n!"
            + f"[learning curves]({learning_curves(eps, group or 'light', timeout, out, light=has_light)})\n"
        )
    if group == "coordinator":
        gates = learning_gates(everything, p) if ladder else []
        if ladder:
            md.append(ladder_table(everything, p))
            md.append(f"![arrivals per episode]({arrivals_figure(everything, p, COLOURS, out)})\n")
            md.append(gate_text(gates))
        f, table = _learning_findings(
            eps,
            confirmatory=run.experiment == "seastar_learning",
            registration=2 if stop_on == "light" else 1,
            not_learned=tuple(g.arm for g in gates if not g.passed),
        )
        findings += f
        md.append(table)
    elif has_light:
        findings += _fig10_by_light(eps)
    else:
        findings.append(_fig9_finding(eps, p))
    heat = rule_heatmaps(run, eps, group if group == "coordinator" else None, p, out)
    if heat:
        md.append(
            "## Learned rule tables\n\nMedian final q over robots; rows are rules (the sets of the inputs in "
            "order left, front, right / left, right), columns candidate actions.\n\n"
            + "\n\n".join(f"![{h}]({h})" for h in heat)
            + "\n"
        )
    return Section(
        title=title,
        markdown="\n".join(md),
        assumptions=[
            *_assumptions(p, arena.description, stop_on, ladder),
            physics_setting(p.dt_s, p.solver_iterations, kept_setting()),
        ],
        findings=findings,
    )
