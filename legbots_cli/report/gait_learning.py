"""Reporter of the gait-learning task: Q heatmaps (Figs. 5.12-5.16), filling trend (5.15), learned gait, Table 5.2."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
import yaml  # noqa: E402

from legbots_cli.gait.feasible import feasible_count  # noqa: E402
from legbots_cli.report.base import Finding, RunData, Section  # noqa: E402
from legbots_cli.report.stats import fmt_ci, median_ci  # noqa: E402

PAPER_FILE = Path(__file__).resolve().parent / "paper" / "gait_learning.yaml"
PNG_META = {"Software": None}  # no version string in the PNGs, so they diff cleanly
SNAPSHOTS = (0, 10, 100, 1000, 10000, 150000)
EPS_SELECTIONS = ("egreedy_0.1", "egreedy_0.2", "egreedy_0.5")
BENCH_NAMES = ("bench/rewards.csv",)  # looked up beside the report folder (reports/bench/rewards.csv)
WALK_MIN_M: float = 0.2  # "walks in +x": at least 0.2 m (about one body length, 18 cm plate) over the walk

ASSUMPTIONS = [
    "Feasible set (thesis 5.2, rule derived from the text): each leg keeps its state or advances one step of the "
    "positive cycle lifted -> front -> back -> lifted, and at least one leg moves; gives 63 actions per state.",
    "Fuzzy rewards (Figs. 5.4-5.8 missing): dx has backward/zero/forward terms (full 'forward' at 0.03 m); each "
    "undesired input has small/large (full 'large' at 0.02 m or 0.15 rad); Lambda small/large (full at 0.15); "
    "reward terms very_bad..very_good on [-1, 1]; 9 rules (6-input) and 5 rules (Lambda); Mamdani min/max, "
    "centroid, 101-point universes (legbots_cli/fuzzy/rewards.py).",
    "Functional reward (5.6): forward = dx, translation^2 = dy^2 + dz^2, tilt^2 = sum of the three tilt changes "
    "squared, with 1e-3 added in quadrature so a motionless move is finite.",
    "Update (5.12) bootstraps max_a' Q(s', a') over the feasible actions of s' only; Q starts at 0 (thesis).",
    "alpha = 0.5, gamma (the thesis's lambda) = 0.8, softmax beta = 5, UCB R = 1 with n, t the visits of the "
    "current state's actions: the thesis gives none of these values.",
    "Sim(s, a): the robot is placed level in s's Table 5.1 configuration and settled 1 s (once per s, reused "
    "with saveState/restoreState), then its servos are driven to a's configuration under their torque (0.785 "
    "N m) and speed (3.88 rad/s) limits for the slowest joint's travel time plus 0.15 s; 120 Hz physics.",
    "dx, dy are measured in the start heading; tilts are the roll/pitch/yaw of the rotation from start to end "
    "of the move; s' classifies each leg's measured joints to the nearest of its three states.",
    "A faulty leg is limp (motors off, gearbox damping only); leg 2 in gait_learning_fault.yaml.",
    "Runs of >= 20000 iterations simulate the whole feasible set once up front (shared between parallel units "
    "through the transition cache); shorter runs simulate only the pairs they visit. Both give identical "
    "transitions (Sim is a pure function of the pair; checked bit for bit).",
    "Tripod baseline: legs {1,3,5} and {2,4,6} cycling a third of a cycle apart in the same 3-state language, "
    "walked with the same move timing.",
]


def paper_values() -> dict[str, Any]:
    """The thesis values with provenance (legbots_cli/report/paper/gait_learning.yaml)."""
    return yaml.safe_load(PAPER_FILE.read_text(encoding="utf-8"))


def _save(fig: plt.Figure, out: Path, name: str) -> str:
    fig.savefig(out / name, dpi=90, metadata=PNG_META)
    plt.close(fig)
    return name


def _load(run: RunData, unit_id: str, name: str) -> np.ndarray | None:
    p = run.blob_path(unit_id, name)
    return np.load(p) if p.is_file() else None


def _q_panel(ax: plt.Axes, q: np.ndarray, title: str) -> None:
    """729 x 729 Q matrix: every updated (non-zero) entry drawn as a dot coloured by its value, so that the
    few entries of the early snapshots stay visible at print size."""
    s_idx, a_idx = np.nonzero(q)
    vals = q[s_idx, a_idx]
    lim = float(np.abs(vals).max()) if vals.size else 1.0
    ax.scatter(
        a_idx,
        s_idx,
        c=vals,
        cmap="RdBu_r",
        vmin=-lim,
        vmax=lim,
        s=2 if vals.size < 2000 else 0.3,
        marker="s",
        linewidths=0,
        rasterized=True,
    )
    ax.set_xlim(0, 729)
    ax.set_ylim(729, 0)
    ax.set_title(f"{title}\n{vals.size} non-zero, |Q| <= {lim:.2f}", fontsize=8)
    ax.set_xlabel("action a")
    ax.set_ylabel("state s")


def _heatmaps(run: RunData, unit_id: str, title: str, out: Path, name: str, iterations: list[int]) -> str | None:
    loaded = [(it, _load(run, unit_id, f"q_{it}.npy")) for it in iterations]
    qs = [(it, q) for it, q in loaded if q is not None]
    if not qs:
        return None
    ncol = min(3, len(qs))
    nrow = int(np.ceil(len(qs) / ncol))
    fig, axes = plt.subplots(nrow, ncol, figsize=(3.6 * ncol, 3.6 * nrow), squeeze=False)
    for ax in axes.ravel()[len(qs) :]:
        ax.axis("off")
    for ax, (it, q) in zip(axes.ravel(), qs, strict=False):
        _q_panel(ax, q, f"{it} iterations")
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    return _save(fig, out, name)


def _final_with_mask(run: RunData, unit_id: str, it: int, label: str, out: Path, name: str) -> str | None:
    q, m = _load(run, unit_id, f"q_{it}.npy"), _load(run, unit_id, f"explored_{it}.npy")
    if q is None or m is None:
        return None
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(7.4, 3.8))
    _q_panel(a1, q, f"Q after {it} iterations")
    s_idx, a_idx = np.nonzero(m)
    a2.scatter(a_idx, s_idx, c="k", s=0.3, marker="s", linewidths=0, rasterized=True)
    a2.set_xlim(0, 729)
    a2.set_ylim(729, 0)
    a2.set_title(f"explored pairs\n{int(m.sum())} of {feasible_count()} feasible", fontsize=8)
    a2.set_xlabel("action a")
    a2.set_ylabel("state s")
    fig.suptitle(label, fontsize=10)
    fig.tight_layout()
    return _save(fig, out, name)


def _trend(learning: pd.DataFrame, out: Path) -> str:
    fig, ax = plt.subplots(figsize=(6, 3.6))
    for sel, g in learning.groupby("selection", sort=True):
        med = g.groupby("iteration")["explored_fraction"].median()
        ax.plot(
            med.index,
            100 * med.values,
            label=sel,
            lw=2 if sel in EPS_SELECTIONS else 1,
            ls="-" if sel in EPS_SELECTIONS else "--",
        )
    ax.set_xlabel("learning iteration")
    ax.set_ylabel("explored feasible pairs (%)")
    ax.set_title("Q filling trend (Fig. 5.15)")
    ax.legend(fontsize=8, loc="upper left")
    fig.tight_layout()
    return _save(fig, out, "q_filling_trend.png")


def _bench_table(run: RunData, out: Path) -> pd.DataFrame | None:
    for cand in [out.parent / n for n in BENCH_NAMES] + [Path("reports") / n for n in BENCH_NAMES]:
        if cand.is_file():
            return pd.read_csv(cand)
    return None


def _md_table(df: pd.DataFrame) -> str:
    cols = list(df.columns)
    lines = ["| " + " | ".join(cols) + " |", "|" + "---|" * len(cols)]
    for _, r in df.iterrows():
        lines.append("| " + " | ".join(str(r[c]) for c in cols) + " |")
    return "\n".join(lines)


def build(run: RunData, out: Path) -> Section:
    out.mkdir(parents=True, exist_ok=True)
    paper = paper_values()
    md: list[str] = [run.provenance(), ""]
    findings: list[Finding] = []

    n_feas = feasible_count()
    fp = paper["feasible_pairs"]
    md += [
        "### Feasible state-action set (thesis 5.2)",
        "",
        f"Derived from the positive-cycling rule: **{n_feas}** of 729² = {729**2} pairs "
        f"({100 * n_feas / 729**2:.2f} %); thesis: {fp['value']} ({fp['percent']} %).",
        "",
    ]
    findings.append(
        Finding(
            "feasible set has 45927 pairs (8.64 %)",
            fp["source"],
            n_feas == fp["value"],
            f"{n_feas} pairs from the rule",
        )
    )

    eps = run.table("episodes") if run.has_table("episodes") else pd.DataFrame()
    learning = run.table("learning") if run.has_table("learning") else pd.DataFrame()
    units = (
        eps.drop_duplicates("unit_id")[["unit_id", "selection", "faults", "iterations", "replicate"]]
        if len(eps)
        else pd.DataFrame()
    )

    # Figs. 5.12-5.14: random selection, snapshots
    rnd = units[(units["selection"] == "random") & (units["faults"] == "")] if len(units) else units
    if len(rnd):
        u = rnd.iloc[0]
        its = [it for it in SNAPSHOTS if it <= int(u["iterations"])]
        name = _heatmaps(
            run, u["unit_id"], "Q matrix, random action selection (Figs. 5.12-5.14)", out, "q_random_snapshots.png", its
        )
        if name:
            md += ["### Q matrix with random action selection (Figs. 5.12-5.14)", "", f"![]({name})", ""]
    # Fig. 5.16: each epsilon, final Q and explored mask
    for sel in EPS_SELECTIONS:
        rows = units[(units["selection"] == sel) & (units["faults"] == "")] if len(units) else units
        if len(rows):
            u = rows.iloc[0]
            name = _final_with_mask(run, u["unit_id"], int(u["iterations"]), f"{sel} (Fig. 5.16)", out, f"q_{sel}.png")
            if name:
                md += [f"### Q after learning, {sel} (Fig. 5.16)", "", f"![]({name})", ""]

    if len(learning):
        md += ["### Q filling trend (Fig. 5.15)", "", f"![]({_trend(learning, out)})", ""]
        last = learning.sort_values("iteration").groupby("unit_id").tail(1)
        fill = {sel: median_ci(g["explored_fraction"] * 100) for sel, g in last.groupby("selection")}
        md += ["| selection | explored feasible pairs at the end (%) median [95 % CI] |", "|---|---|"]
        md += [f"| {k} | {fmt_ci(*v)} |" for k, v in sorted(fill.items())] + [""]
        if all(s in fill for s in EPS_SELECTIONS):
            vals = [fill[s][0] for s in EPS_SELECTIONS]
            findings.append(
                Finding(
                    paper["claims"]["epsilon_wider"]["text"],
                    paper["claims"]["epsilon_wider"]["source"],
                    bool(vals[0] < vals[1] < vals[2]),
                    "explored % at the end, eps 0.1/0.2/0.5: " + " / ".join(f"{v:.2f}" for v in vals),
                )
            )
        if "random" in fill and len(rnd):
            g = learning[learning["unit_id"] == rnd.iloc[0]["unit_id"]].set_index("iteration")["explored_fraction"]
            pts = [it for it in (10, 100, 1000, 10000) if it in g.index]
            vals = [float(g[it]) for it in pts]
            findings.append(
                Finding(
                    paper["claims"]["random_fills_q"]["text"],
                    paper["claims"]["random_fills_q"]["source"],
                    bool(len(vals) >= 2 and all(b > a for a, b in zip(vals, vals[1:], strict=False))),
                    ", ".join(f"{100 * v:.2f} % at {it}" for it, v in zip(pts, vals, strict=False)),
                )
            )

    if len(eps):
        md += ["### The learned gait walked on the dynamic model (Fig. 5.17) beside the tripod gait", ""]
        metrics = ["distance_x_m", "drift_y_m", "heading_change_rad", "max_tilt_rad", "speed_x_m_s"]
        rows = []
        tri = eps[eps["gait"] == "tripod"].drop_duplicates(["faults", "replicate"]).assign(selection="(any)")
        table = pd.concat([eps[eps["gait"] == "learned"], tri], ignore_index=True)
        for (sel, flt, gait), g in table.groupby(["selection", "faults", "gait"], sort=True):
            r = {"selection": sel, "faults": flt or "none", "gait": gait, "n": len(g)}
            for m in metrics:
                r[m] = fmt_ci(*median_ci(g[m]), digits=3)
            r["falls"] = int(g["fell"].sum())
            rows.append(r)
        md += [
            _md_table(pd.DataFrame(rows)),
            "",
            "Values: median [95 % bootstrap interval] over replicates; distance and drift after "
            "the whole walk (no resets).",
            "",
        ]
        healthy = eps[(eps["gait"] == "learned") & (eps["faults"] == "")]
        if len(healthy):
            d = healthy["distance_x_m"]
            ok = (d > WALK_MIN_M) & ~healthy["fell"].astype(bool)
            findings.append(
                Finding(
                    paper["claims"]["learned_walks_x"]["text"],
                    paper["claims"]["learned_walks_x"]["source"],
                    bool(ok.mean() >= 0.5),
                    f"{int(ok.sum())} of {len(ok)} learned gaits walked > {WALK_MIN_M} m in +x without a "
                    f"fall; distances {', '.join(f'{v:.3f}' for v in d)} m",
                )
            )
        faulty = eps[(eps["gait"] == "learned") & (eps["faults"] != "")]
        if len(faulty):
            ok = (faulty["distance_x_m"] > WALK_MIN_M) & ~faulty["fell"].astype(bool)
            findings.append(
                Finding(
                    paper["claims"]["fault_tolerant"]["text"],
                    paper["claims"]["fault_tolerant"]["source"],
                    bool(ok.mean() >= 0.5),
                    "; ".join(
                        f"leg(s) {r.faults}: {r.distance_x_m:.3f} m, fell {bool(r.fell)}" for r in faulty.itertuples()
                    ),
                )
            )

    bench = _bench_table(run, out)
    t52 = paper["table_5_2"]
    md += ["### Table 5.2 - time per reward evaluation", ""]
    if bench is None:
        md += ["No benchmark table found (run `legbots bench rewards`, which writes reports/bench/rewards.csv).", ""]
    else:
        rows = []
        for r in bench.itertuples():
            p = t52[r.reward]
            rows.append(
                {
                    "reward": r.reward,
                    "implementation": r.implementation,
                    "ms per evaluation (here)": f"{r.ms_per_eval:.5f}",
                    "thesis ms (per-1000 column)": p["s_per_1000"],
                    "thesis ms (single column)": p["ms_single"],
                    "speed-up vs scikit-fuzzy": ""
                    if pd.isna(getattr(r, "speedup_vs_skfuzzy", np.nan))
                    else f"{r.speedup_vs_skfuzzy:.0f}x",
                }
            )
        md += [_md_table(pd.DataFrame(rows)), ""]
        sk = bench[bench["implementation"] == "skfuzzy_ControlSystemSimulation"].set_index("reward")["ms_per_eval"]
        if {"fuzzy6", "fuzzy_lambda"} <= set(sk.index):
            findings.append(
                Finding(
                    paper["claims"]["lambda_faster"]["text"],
                    paper["claims"]["lambda_faster"]["source"],
                    bool(sk["fuzzy_lambda"] < 0.5 * sk["fuzzy6"]),
                    f"scikit-fuzzy: Lambda {sk['fuzzy_lambda']:.3f} ms vs 6-input {sk['fuzzy6']:.3f} ms",
                )
            )
    md += ["### Findings", "", "| claim | held | evidence |", "|---|---|---|"]
    md += [
        f"| {f.claim} | {'held' if f.held else ('not held' if f.held is False else 'not testable')} | {f.evidence} |"
        for f in findings
    ]
    return Section(
        title=run.config.get("title", "Hexapod gait learning"),
        markdown="\n".join(md) + "\n",
        assumptions=list(ASSUMPTIONS),
        findings=findings,
    )
