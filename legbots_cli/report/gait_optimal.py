"""Report sections of the gait learning against the exact optimum (issue 31): pi* per reward (value iteration on the
cached model), each selection's agreement with pi* and Bellman residual against iterations, and the per-walk view
of the reset model (summed yaw, cycle lengths) beside the walked heading."""

from __future__ import annotations

from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from matplotlib.ticker import FuncFormatter

from legbots_cli.report.figures import save_png
from legbots_cli.report.stats import fmt_ci, median_ci
from legbots_cli.report.tables import md_table

EPS = ("egreedy_0.1", "egreedy_0.2", "egreedy_0.5")


def optimal_lines(optimal: pd.DataFrame, eps: pd.DataFrame, straight, mainly_x, heading) -> list[str]:
    """pi* of each reward: value iteration, the cycle its model path enters, and its walk on the legs."""
    rows = []
    for r in optimal.drop_duplicates(["fault", "optimal_reward"]).itertuples():
        w = eps[(eps["fault"] == r.fault) & (eps["gait"] == f"optimal_{r.optimal_reward}")].iloc[:1]
        row = {
            "fault": r.fault,
            "reward": r.optimal_reward,
            "sweeps": r.sweeps,
            "V*(s0)": f"{r.v_s0:.3f}",
            "tied states": r.tied_states,
            "model cycle (moves)": r.model_cycle_length,
            "cycle mean R": f"{r.cycle_reward_mean:.3f}",
            "model yaw per cycle (rad)": f"{r.cycle_model_yaw_rad:+.4f}",
        }
        if len(w):
            x = w.iloc[0]
            row |= {
                "walked x (m)": f"{x['distance_x_m']:.3f}",
                "drift (m)": f"{x['drift_y_m']:+.3f}",
                "heading walked (rad)": f"{float(heading(w).iloc[0]):+.3f}",
                "model yaw summed (rad)": f"{x['model_yaw_sum_rad']:+.3f}",
                "peak tilt (rad)": f"{x['max_tilt_rad']:.3f}",
                "mainly +x": bool(mainly_x(w).iloc[0]),
                "straight (ours)": bool(straight(w).iloc[0]),
            }
        rows.append(row)
    cycles = optimal.drop_duplicates(["fault", "optimal_reward"])[["fault", "optimal_reward", "cycle"]]
    return [
        md_table(pd.DataFrame(rows)),
        "",
        "The cycles pi*'s model paths from s0 enter (base-3 leg states, leg 1 first):",
        "",
        *(f"- fault {c.fault}, {c.optimal_reward}: {c.cycle}" for c in cycles.itertuples()),
        "",
    ]


def pi_star_verdict_line(optimal: pd.DataFrame, eps: pd.DataFrame, kind: str, straight) -> str:
    """Whether pi* itself walks straight: if not, the drift comes from the reward and the model, not the learning."""
    w = eps[(eps["fault"] == "none") & (eps["gait"] == f"optimal_{kind}")].iloc[:1]
    if not len(w):
        return ""
    if bool(straight(w).iloc[0]):
        return (
            f"pi* of the {kind} reward walks straight by our criterion: a learned gait that drifts has not reached "
            "the optimum the model and the reward define."
        )
    return (
        f"pi* of the {kind} reward itself does not walk straight by our criterion: the exact optimum of this reward "
        "on this model drifts or turns, so a learned gait's drift is caused by the reward and the reset model, not "
        "by the learning."
    )


def _median_curve(g: pd.DataFrame, col: str) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    q = g.groupby("iteration")[col].quantile([0.25, 0.5, 0.75]).unstack()
    return q.index.to_numpy(), q[0.5].to_numpy(), q[0.25].to_numpy(), q[0.75].to_numpy()


def convergence_figure(conv: pd.DataFrame, out: Path, source: str, name: str = "convergence.png") -> str:
    """Agreement with pi* (on pi*'s path from s0, and over all states) and the Bellman residual against iterations:
    median over replicates with the interquartile band, one line per selection (and fault)."""
    fig, axes = plt.subplots(1, 3, figsize=(13.5, 3.9))
    keys = ["selection", "fault"]
    many = conv["fault"].nunique() > 1
    for (sel, flt), g in conv.groupby(keys, sort=True):
        lab = (f"{sel}, {flt}" if many else sel) + f" (n = {g['unit_id'].nunique()})"
        style = {"lw": 2.0 if sel in EPS else 1.0, "ls": "-" if flt == "none" else "--"}
        for ax, col in zip(axes, ("agree_pi_path", "agree_all", "bellman_residual"), strict=True):
            x, med, lo, hi = _median_curve(g, col)
            (line,) = ax.plot(x, med, label=lab, **style)
            ax.fill_between(x, lo, hi, color=line.get_color(), alpha=0.12, lw=0)
    axes[0].set_ylabel("share of states whose greedy actions are all optimal")
    axes[0].set_title("agreement with pi*: states pi* visits from s0", fontsize=9)
    axes[1].set_title("agreement with pi*: all 729 states", fontsize=9)
    axes[2].set_title("Bellman residual max |Q - TQ| (feasible pairs)", fontsize=9)
    axes[2].set_yscale("log")
    for ax in axes:
        ax.set_xlabel("learning iteration")
        ax.xaxis.set_major_formatter(FuncFormatter(lambda v, _pos: f"{v / 1000:g}k" if v else "0"))
    axes[0].set_ylim(-0.02, 1.02)
    axes[1].set_ylim(-0.02, 1.02)
    axes[0].legend(fontsize=7, loc="best")
    fig.tight_layout()
    return save_png(fig, out / name, source=source)


def convergence_table(conv: pd.DataFrame) -> pd.DataFrame:
    """At the last checkpoint, per selection and fault: medians over replicates of the agreement, the residual,
    max |Q - Q*| and the iteration the greedy policy last changed."""
    last = conv.sort_values("iteration").groupby("unit_id").tail(1)
    rows = []
    for (sel, flt), g in last.groupby(["selection", "fault"], sort=True):
        rows.append(
            {
                "selection": sel,
                "fault": flt,
                "runs": len(g),
                "iterations": int(g["iteration"].max()),
                "agree on pi* path": fmt_ci(*median_ci(g["agree_pi_path"]), digits=2),
                "agree, all states": fmt_ci(*median_ci(g["agree_all"]), digits=2),
                "Bellman residual": fmt_ci(*median_ci(g["bellman_residual"]), digits=3),
                "max |Q - Q*|": fmt_ci(*median_ci(g["q_error_max"]), digits=3),
                "greedy last changed (it.)": fmt_ci(*median_ci(g["last_change_all"]), digits=0),
                "on pi* path (it.)": fmt_ci(*median_ci(g["last_change_pi_path"]), digits=0),
            }
        )
    return pd.DataFrame(rows)


def per_walk_table(eps: pd.DataFrame, heading, straight) -> pd.DataFrame:
    """Every learned walk (and one tripod and pi* walk per condition): the reset model's summed yaw of the walked
    moves beside the walked heading, the cycle of the walked states and of the model path, distinct states."""
    keep = eps[eps["gait"] == "learned"]
    once = eps[eps["gait"].str.startswith("optimal_") | (eps["gait"] == "tripod")].drop_duplicates(["fault", "gait"])
    w = pd.concat([keep, once], ignore_index=True)
    ok = straight(w)
    rows = []
    for i, r in w.iterrows():
        rows.append(
            {
                "fault": r["fault"],
                "gait": _walk_name(str(r["gait"]), str(r["selection"])),
                "replicate": r["replicate"] if r["gait"] == "learned" else "",
                "x (m)": f"{r['distance_x_m']:.2f}",
                "drift (m)": f"{r['drift_y_m']:+.2f}",
                "heading walked (rad)": f"{float(heading(w.loc[[i]]).iloc[0]):+.3f}",
                "model yaw summed (rad)": f"{r['model_yaw_sum_rad']:+.3f}",
                "walked cycle": int(r["cycle_length"]),
                "model cycle": int(r["model_cycle_length"]),
                "distinct states": int(r["distinct_states"]),
                "straight (ours)": bool(ok.loc[i]),
            }
        )
    return pd.DataFrame(rows)


def _walk_name(gait: str, selection: str) -> str:
    if gait == "learned":
        return f"learned {selection}"
    return f"pi* ({gait.removeprefix('optimal_')})" if gait.startswith("optimal_") else gait


def yaw_agreement_line(eps: pd.DataFrame, heading) -> str:
    """How well the reset model's summed yaw predicts the walked heading over the learned walks."""
    w = eps[eps["gait"] == "learned"]
    if len(w) < 2:
        return ""
    m, h = w["model_yaw_sum_rad"].to_numpy(float), heading(w).to_numpy(float)
    same = int((np.sign(m) == np.sign(h)).sum())
    rho = float(pd.Series(m).corr(pd.Series(h), method="spearman"))
    err = median_ci(np.abs(m - h))
    return (
        f"Over the {len(w)} learned walks the reset model's summed yaw and the walked heading have the same sign in "
        f"{same}, Spearman rho = {rho:.2f}; median |model - walked| = {fmt_ci(*err, digits=3)} rad (the model "
        "simulates each move from a settled start state; a walk does not settle between moves)."
    )
