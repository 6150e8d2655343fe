"""Reporter of the gait-learning task (thesis 003 ch. 5): Q heatmaps (Figs. 5.12-5.16), filling trend (5.15), the
learned gait beside the tripod gait and random feasible controls (Fig. 5.17), the fault experiment, Table 5.2."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from legbots_cli.gait.feasible import feasible_count
from legbots_cli.report import gait_optimal
from legbots_cli.report import rank_tests as rt
from legbots_cli.report.base import Finding, RunData, Section
from legbots_cli.report.figures import save_png
from legbots_cli.report.paper import paper_values as _paper_values
from legbots_cli.report.stats import CI_TEXT, fmt_ci, median_ci
from legbots_cli.report.tables import md_table
from legbots_cli.report.verdicts import combine, exact, share, trend, two_sample
from legbots_cli.tasks.params.hexapod import GaitLearningParams

SEED = "003_0efb416e21d204ad.txt"
SNAPSHOTS = (0, 10, 100, 1000, 10000, 150000)
EPS_SELECTIONS = ("egreedy_0.1", "egreedy_0.2", "egreedy_0.5")
BENCH_NAME = "bench/rewards.csv"  # looked up beside the report folder (reports/bench/rewards.csv)
MARKER_PT2: float = 2.0  # scatter marker area of the 729 x 729 panels, the same at every fill level
# The thesis's claim (sec. 5.6.3, Fig. 5.17): the greedy learned policy walks in +x -- a walk goes *mainly in +x*
# when it ends ahead (distance > 0) with |lateral drift| < distance, without a fall. No number is given.
# OUR criterion, from the goal the thesis states (sec. 5.1, "walking on a straight line while minimizing tilt"),
# per metre or per move so it does not depend on the walk's length (thresholds ours, set before the runs):
MIN_PER_MOVE_M: float = 0.003  # forward progress of at least 3 mm per move (0.18 m over 60 moves)
STRAIGHT_MAX: float = 0.25  # |lateral drift| per metre of +x at most 0.25 m (the path within ~14 deg of +x)
HEADING_PER_M_MAX: float = 0.1  # |heading change| per metre of +x at most 0.1 rad (turning radius >= 10 m)
TILT_MAX_RAD: float = 0.15  # peak trunk tilt over the moves at most 0.15 rad (8.6 deg)
MAINLY_X_TEXT = "a walk goes *mainly in +x* when it ends ahead with |drift| < distance and no fall (the thesis's claim)"
CRITERIA_TEXT = (
    f"a walk *walks straight* (our criterion, from the goal of sec. 5.1) when it makes >= {1000 * MIN_PER_MOVE_M:g} "
    f"mm per move in +x without a fall, with |drift| <= {STRAIGHT_MAX} m and |heading change| <= "
    f"{HEADING_PER_M_MAX} rad per metre of +x, and peak tilt <= {TILT_MAX_RAD} rad"
)


def _drive_text(drive: str) -> str:
    """How the run drove a move (its resolved `drive`; runs before issue 19 have none: the step driving)."""
    if drive == "cosine":
        return (
            "the 18 servo set-points follow a joint-space trajectory from s's to a's Table 5.1 angles every physics "
            "step, q_s + (q_a - q_s)(1 - cos(pi t / T)) / 2 (the thesis's swing profile, eqs. 3.21-3.23: zero speed "
            "at both ends), all joints arriving together at T = (pi / 2) max|q_a - q_s| / servo speed"
        )
    if drive == "linear":
        return (
            "the 18 servo set-points move from s's to a's Table 5.1 angles at a constant rate, all joints arriving "
            "together at the slowest joint's travel time at servo speed"
        )
    return "all 18 servo targets are set to a's configuration at once, for the slowest joint's travel time"


def _tripod_text(drive: str) -> str:
    """The tripod baseline the run walked (runs before issue 19 walked the third-of-a-cycle tripod)."""
    if drive == "step":
        return "legs {1,3,5} and {2,4,6} a third of a cycle apart in the same 3-state language"
    return (
        "the half-cycle tripod in the same 3-state language: 020202 -> 121212 -> 202020 -> 212121, one tripod on "
        "the ground through every move; from s0 it stands up on six (111111) and enters at 121212"
    )


def tripod_lines(eps: pd.DataFrame, moves: int) -> list[str]:
    """The tripod baseline against the walk criteria, per fault condition (its walk is deterministic: one per
    unit, identical across units of a condition)."""
    tri = eps[eps["gait"] == "tripod"]
    out = []
    for flt, g in tri.groupby("fault", sort=True):
        r = g.iloc[0]
        d = float(r["distance_x_m"])
        ratio = abs(float(r["drift_y_m"])) / d if d > 0 else float("inf")
        turn = abs(float(_heading(g).iloc[0])) / d if d > 0 else float("inf")
        out.append(
            f"- tripod baseline, fault {flt}: {d:.3f} m in +x, drift {float(r['drift_y_m']):+.3f} m "
            f"(|drift| / distance {ratio:.3f}, limit {STRAIGHT_MAX}), heading change "
            f"{float(_heading(g).iloc[0]):+.3f} rad ({turn:.3f} rad per m, limit {HEADING_PER_M_MAX}), peak tilt "
            f"{float(r['max_tilt_rad']):.3f} rad (limit {TILT_MAX_RAD}), fell: {bool(r['fallen'])}; mainly in +x: "
            f"{bool(mainly_x(g).iloc[0])}; walks straight (ours) in {int(walks_straight(g, moves).sum())} of "
            f"{len(g)} units"
        )
    return out


def _heading(w: pd.DataFrame) -> pd.Series:
    """The walk's heading change, unwrapped where the run has it (runs before issue 31: the end yaw)."""
    col = "heading_unwrapped_rad" if "heading_unwrapped_rad" in w.columns else "heading_change_rad"
    return w[col].astype(float)


def mainly_x(w: pd.DataFrame) -> pd.Series:
    """Per walk: the thesis's claim -- ends ahead in +x with |drift| < distance, without a fall."""
    d = w["distance_x_m"].astype(float)
    return (d > 0) & (w["drift_y_m"].abs() < d) & ~w["fallen"].astype(bool)


def paper_values() -> dict[str, Any]:
    """The thesis values with provenance (legbots_cli/report/paper/gait_learning.yaml)."""
    return _paper_values("gait_learning")


def walks_straight(w: pd.DataFrame, moves: int) -> pd.Series:
    """Per walk: our straight-line, little-tilt criterion (CRITERIA_TEXT), per metre and per move."""
    d = w["distance_x_m"].astype(float)
    per_m = d.clip(lower=1e-9)
    return (
        (d >= MIN_PER_MOVE_M * moves)
        & ~w["fallen"].astype(bool)
        & (w["drift_y_m"].abs() <= STRAIGHT_MAX * per_m)
        & (_heading(w).abs() <= HEADING_PER_M_MAX * per_m)
        & (w["max_tilt_rad"] <= TILT_MAX_RAD)
    )


def _load(run: RunData, unit_id: str, name: str) -> np.ndarray | None:
    p = run.blob_path(unit_id, name)
    return np.load(p) if p.is_file() else None


def _q_panel(fig: plt.Figure, ax: plt.Axes, q: np.ndarray, title: str) -> None:
    """729 x 729 Q matrix: every updated (non-zero) entry a constant-size square coloured by its value."""
    s_idx, a_idx = np.nonzero(q)
    vals = q[s_idx, a_idx]
    lim = float(np.abs(vals).max()) if vals.size else 1.0
    sc = ax.scatter(
        a_idx,
        s_idx,
        c=vals,
        cmap="RdBu_r",
        vmin=-lim,
        vmax=lim,
        s=MARKER_PT2,
        marker="s",
        linewidths=0,
        rasterized=True,
    )
    ax.set_xlim(0, 729)
    ax.set_ylim(729, 0)
    sub = f"{vals.size} non-zero entries, |Q| <= {lim:.2f}" if vals.size else "all entries 0 (no update yet)"
    ax.set_title(f"{title}\n{sub}", fontsize=8)
    ax.set_xlabel("action a")
    ax.set_ylabel("state s")
    if vals.size:
        fig.colorbar(sc, ax=ax, shrink=0.8, label="Q(s, a)")


def _heatmaps(run: RunData, unit_id: str, title: str, out: Path, name: str, iterations: list[int]) -> str | None:
    """One panel per stored snapshot, in one row (no empty slots)."""
    qs: list[tuple[int, np.ndarray]] = []
    for it in iterations:
        q = _load(run, unit_id, f"q_{it}.npy")
        if q is not None:
            qs.append((it, q))
    if not qs:
        return None
    fig, axes = plt.subplots(1, len(qs), figsize=(3.6 * len(qs), 3.7), squeeze=False)
    for ax, (it, q) in zip(axes[0], qs, strict=False):
        _q_panel(fig, ax, q, f"{it} iterations")
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    return save_png(fig, out / name, source=run.provenance(), dpi=90)


def _final_with_mask(run: RunData, items: list[tuple[str, int, str]], title: str, out: Path, name: str) -> str | None:
    """Per (unit, iterations, label) one row: the final Q and the explored pairs (the faulty run below the healthy)."""
    loaded: list[tuple[str, int, np.ndarray, np.ndarray]] = []
    for uid, it, lab in items:
        q, m = _load(run, uid, f"q_{it}.npy"), _load(run, uid, f"explored_{it}.npy")
        if q is not None and m is not None:
            loaded.append((lab, it, q, m))
    if not loaded:
        return None
    fig, axes = plt.subplots(len(loaded), 2, figsize=(9.0, 4.2 * len(loaded)), squeeze=False)
    for (a1, a2), (lab, it, q, m) in zip(axes, loaded, strict=False):
        _q_panel(fig, a1, q, f"{lab}: Q after {it} iterations")
        s_idx, a_idx = np.nonzero(m)
        a2.scatter(a_idx, s_idx, c="k", s=MARKER_PT2, marker="s", linewidths=0, rasterized=True)
        a2.set_xlim(0, 729)
        a2.set_ylim(729, 0)
        a2.set_title(f"{lab}: explored pairs\n{int(m.sum())} of {feasible_count()} feasible", fontsize=8)
        a2.set_xlabel("action a")
        a2.set_ylabel("state s")
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    return save_png(fig, out / name, source=run.provenance(), dpi=90)


def _trend(learning: pd.DataFrame, out: Path, source: str) -> str:
    """Explored share per iteration: median over replicates, one line per selection and fault."""
    fig, ax = plt.subplots(figsize=(6.4, 3.8))
    for (sel, flt), g in learning.groupby(["selection", "fault"], sort=True):
        med = g.groupby("iteration")["explored_fraction"].median()
        lab = sel if learning["fault"].nunique() == 1 else f"{sel}, fault {flt}"
        ax.plot(
            med.index,
            100 * med.values,
            label=f"{lab} (n = {g['unit_id'].nunique()})",
            lw=2 if sel in EPS_SELECTIONS else 1,
            ls="-" if flt == "none" else "--",
        )
    ax.set_xlabel("learning iteration")
    ax.set_ylabel("explored feasible pairs (%)")
    ax.set_title("Q filling trend (Fig. 5.15): median over replicates")
    ax.legend(fontsize=7, loc="upper left")
    fig.tight_layout()
    return save_png(fig, out / "q_filling_trend.png", source=source)


def _bench_table(out: Path) -> tuple[pd.DataFrame, str] | None:
    """The reward benchmark beside the report folder (else reports/bench), and its path as printed."""
    for cand, shown in (
        (out.parent / BENCH_NAME, f"{out.parent.name}/{BENCH_NAME}"),
        (Path("reports") / BENCH_NAME, f"reports/{BENCH_NAME}"),
    ):
        if cand.is_file():
            return pd.read_csv(cand), shown
    return None


def _assumptions(run: RunData) -> list[str]:
    p = run.params(GaitLearningParams)
    grid = run.config.get("grid", {}) or {}
    ucb_r = p.ucb_reward_bound
    ucb_txt = (
        f"R = {ucb_r} (set in the experiment)"
        if ucb_r is not None
        else "R = the width of the reward's range (2 for the fuzzy rewards, whose outputs lie in [-1, 1]; the "
        "width of the rewards seen so far for the unbounded functional reward)"
    )
    return [
        "Feasible set (thesis 5.2, rule derived from the text): each leg keeps its state or advances one step of the "
        "positive cycle lifted -> front -> back -> lifted, and at least one leg moves; gives 63 actions per state.",
        "Fuzzy rewards (Figs. 5.4-5.8 missing): dx has backward/zero/forward terms (full 'forward' at 0.03 m); each "
        "undesired input has small/large (full 'large' at 0.02 m or 0.15 rad); Lambda small/large (full at 0.15); "
        "reward terms very_bad..very_good on [-1, 1]; 9 rules (6-input) and 5 rules (Lambda); Mamdani min/max, "
        "centroid, 101-point universes (legbots_cli/fuzzy/rewards.py).",
        "Functional reward (5.6): forward = dx, translation^2 = dy^2 + dz^2, tilt^2 = sum of the three tilt changes "
        "squared, with 1e-3 added in quadrature so a motionless move is finite.",
        "Update (5.12) bootstraps max_a' Q(s', a') over the feasible actions of s' only; Q starts at 0 (thesis).",
        f"This run's learning values (from its resolved configuration; the thesis gives none): alpha = "
        f"{grid.get('alpha') or p.alpha}, gamma (the thesis's lambda) = {grid.get('gamma') or p.gamma}, "
        f"reward {grid.get('reward') or p.reward}, iterations {p.iterations}, softmax beta = "
        f"{p.softmax_beta}, epsilon (plain egreedy) = {p.epsilon}.",
        f"UCB as eq. (5.9): U(s, a) = mean reward of the pair + R sqrt(2 ln t / n(s, a)), t the global iteration "
        f"count, untried feasible actions first; {ucb_txt}.",
        f"Sim(s, a): the robot is placed level in s's Table 5.1 configuration and settled {p.settle_s} s (once "
        "per s, reused with saveState/restoreState), then " + _drive_text(p.drive) + " under the servos' "
        f"torque and speed limits, then held {p.margin_s} s; physics step {p.dt_s} s.",
        "dx, dy are measured in the start heading; tilts are the roll/pitch/yaw of the rotation from start to end "
        "of the move; s' classifies each leg's measured joints to the nearest of its three states.",
        "A faulty leg is limp (motors off, gearbox damping only); `fault` leg2_limp in gait_learning_fault.yaml.",
        "Runs of >= 20000 iterations simulate the whole feasible set once up front (shared between parallel units "
        "through the transition cache); shorter runs simulate only the pairs they visit. Both give identical "
        "transitions (Sim is a pure function of the pair; checked bit for bit).",
        f"Walks: {p.rollout_steps} actions from s0 in one continuous PyBullet run each: the greedy learned "
        f"policy, the tripod baseline ({_tripod_text(p.drive)}) and {p.control_walks} random feasible policies per unit (for every state one feasible "
        "action drawn uniformly from the unit's generator), the control: every feasible action pushes the body "
        "forward, so distance alone shows nothing learned.",
        "The thesis's walk claim (sec. 5.6.3, Fig. 5.17: +x, no number): " + MAINLY_X_TEXT + "; tested on the "
        "epsilon-greedy runs (Algorithm 1 selects epsilon-greedy), the other selections reported beside them.",
        "Our walk criterion (sec. 5.1 states straightness and little tilt as the goal, without numbers; per metre "
        "and per move, so it does not depend on the walk's length; thresholds ours): " + CRITERIA_TEXT + ".",
    ]


# --- findings: pure functions of the episodes / learning tables ---------------------------------------------------


def finding_feasible(paper: dict) -> Finding:
    n_feas, fp = feasible_count(), paper["feasible_pairs"]
    return Finding.judged(
        "feasible set has 45927 pairs (8.64 %)",
        fp["source"],
        exact(n_feas == fp["value"]),
        f"{n_feas} pairs from the rule (an exact count)",
        f"{n_feas} pairs",
    )


def finding_epsilon_wider(last: pd.DataFrame, paper: dict) -> Finding | None:
    """Bigger epsilon explores more: one-sided Spearman of the final explored share on epsilon over the runs."""
    g = last[last["selection"].isin(EPS_SELECTIONS) & (last["fault"] == "none")]
    if g["selection"].nunique() < 2:
        return None
    eps = g["selection"].str.split("_").str[1].astype(float).to_numpy()
    rho, t, v = trend(eps, g["explored_fraction"].to_numpy(float), +1)
    meds = " / ".join(
        f"{100 * float(v.median()):.1f} %" for _, v in g.groupby("selection", sort=True)["explored_fraction"]
    )
    c = paper["claims"]["epsilon_wider"]
    return Finding.judged(
        c["text"],
        c["source"],
        v,
        f"explored share of the feasible pairs at the end, median per epsilon "
        f"{' / '.join(sorted(g['selection'].unique()))}: {meds}; Spearman rho = {rho:.2f}, {t.text()} (and the "
        "reverse test)",
        f"explored share {meds}; rho = {rho:.2f}, {t.short()}",
    )


def _primary(learned: pd.DataFrame) -> tuple[pd.DataFrame, str]:
    """The learned walks that carry the claim: the epsilon-greedy runs (Algorithm 1, line 5: 'epsilon-greedy
    action selection') when the run has them, else every learned walk; and how that set is named."""
    eps = learned[learned["selection"].isin(EPS_SELECTIONS)]
    if len(eps):
        return eps, "epsilon-greedy (Algorithm 1)"
    return learned, "all selections"


def _per_selection(learned: pd.DataFrame, ok: pd.Series) -> str:
    """'egreedy_0.1 7/10, ...': how many walks of each selection pass."""
    return ", ".join(f"{sel} {int(ok[g.index].sum())}/{len(g)}" for sel, g in learned.groupby("selection", sort=True))


def finding_walks(eps: pd.DataFrame, fault_is_none: bool, claim: dict) -> Finding | None:
    """The thesis's claim on the greedy learned walks (epsilon-greedy, the primary evidence): farther in +x than
    random feasible policies (one-sided Mann-Whitney over the walks of the same fault condition) and more than half
    of the learning runs' walks go mainly in +x without a fall (exact binomial)."""
    sel = (eps["fault"] == "none") if fault_is_none else (eps["fault"] != "none")
    learned_all, control = eps[sel & (eps["gait"] == "learned")], eps[sel & (eps["gait"] == "random")]
    if learned_all.empty:
        return None
    learned, which = _primary(learned_all)
    ok = mainly_x(learned)
    dl, dc = median_ci(learned["distance_x_m"]), median_ci(control["distance_x_m"])
    t, farther = two_sample(
        rt.less,
        control["distance_x_m"].to_numpy(float),
        learned["distance_x_m"].to_numpy(float),
        direction_ok=bool(dl[0] > dc[0]),
    )
    st, mostly = share(int(ok.sum()), len(ok), 0.5)  # the learned walks are a sample of learning runs
    verdict = combine([farther, mostly])
    ratio = [
        f"{abs(y) / x:.2f}" if x > 0 else "(not ahead)"
        for y, x in zip(learned["drift_y_m"], learned["distance_x_m"], strict=True)
    ]
    return Finding.judged(
        claim["text"],
        claim["source"],
        verdict,
        f"{which} learned walks: distance in +x {fmt_ci(*dl, digits=3)} m over {len(learned)} walks, random "
        f"feasible control {fmt_ci(*dc, digits=3)} m over {len(control)} walks ({t.text()}, learned farther: "
        f"{farther.text()}); {int(ok.sum())} of {len(ok)} go mainly in +x without a fall ({_per_selection(learned, ok)};"
        f" |drift| / distance {', '.join(ratio)}; falls {int(learned['fallen'].sum())}) "
        f"({st.text()}: {mostly.text()}); held if both hold",
        f"{which}: learned {fmt_ci(*dl, digits=2)} m vs random {fmt_ci(*dc, digits=2)} m, {t.short()}; "
        f"{int(ok.sum())}/{len(ok)} mainly +x, no fall",
    )


def finding_straight(eps: pd.DataFrame, claim: dict, moves: int) -> Finding | None:
    """OUR criterion on the healthy robot's learned walks (epsilon-greedy first): more than half walk straight with
    little tilt (exact binomial); the evidence says whether pi* of the same reward does."""
    learned_all = eps[(eps["fault"] == "none") & (eps["gait"] == "learned")]
    if learned_all.empty:
        return None
    learned, which = _primary(learned_all)
    ok = walks_straight(learned, moves)
    st, verdict = share(int(ok.sum()), len(ok), 0.5)
    kind = str(learned["reward_kind"].iloc[0]) if "reward_kind" in learned.columns else ""
    opt = eps[(eps["fault"] == "none") & (eps["gait"] == f"optimal_{kind}")]
    pi_txt = ""
    if len(opt):
        o = opt.iloc[:1]
        pi_txt = (
            f"; pi* of the {kind} reward (value iteration on the model) walks straight: "
            f"{bool(walks_straight(o, moves).iloc[0])} (drift {float(o['drift_y_m'].iloc[0]):+.2f} m, heading "
            f"{float(_heading(o).iloc[0]):+.2f} rad over {float(o['distance_x_m'].iloc[0]):.2f} m)"
        )
    d = learned["distance_x_m"].astype(float)
    turn = [f"{abs(h) / x:.2f}" if x > 0 else "(not ahead)" for h, x in zip(_heading(learned), d, strict=True)]
    pi_ok = bool(walks_straight(opt.iloc[:1], moves).iloc[0]) if len(opt) else None
    return Finding.judged(
        claim["text"],
        claim["source"],
        verdict,
        f"{which} learned walks: {int(ok.sum())} of {len(ok)} walk straight ({_per_selection(learned, ok)}; "
        f"heading change per metre {', '.join(turn)} rad; peak tilt "
        f"{', '.join(f'{v:.2f}' for v in learned['max_tilt_rad'])} rad) ({st.text()}){pi_txt}",
        f"{which}: {int(ok.sum())}/{len(ok)} straight"
        + (f"; pi* ({kind}) straight: {pi_ok}" if pi_ok is not None else ""),
    )


def finding_lambda_faster(bench: pd.DataFrame, paper: dict) -> Finding | None:
    sk = bench[bench["implementation"] == "skfuzzy_ControlSystemSimulation"].set_index("reward")["ms_per_eval"]
    if not {"fuzzy6", "fuzzy_lambda"} <= set(sk.index):
        return None
    c = paper["claims"]["lambda_faster"]
    return Finding.judged(
        c["text"],
        c["source"],
        exact(bool(sk["fuzzy_lambda"] < 0.5 * sk["fuzzy6"])),
        f"scikit-fuzzy: Lambda {sk['fuzzy_lambda']:.3f} ms vs 6-input {sk['fuzzy6']:.3f} ms per "
        "evaluation (a benchmark measurement; held if less than half, contradicted otherwise)",
        f"{sk['fuzzy_lambda']:.3f} vs {sk['fuzzy6']:.3f} ms per evaluation",
    )


def _gait_name(gait: str) -> str:
    if gait.startswith("optimal_"):
        return f"pi* ({gait.removeprefix('optimal_')})"
    return {"random": "random feasible (control)"}.get(gait, gait)


def walk_table(eps: pd.DataFrame, moves: int) -> pd.DataFrame:
    """Per selection, fault and gait: medians of the walk measures, and how many walks go mainly in +x (the
    thesis's claim) and walk straight (our criterion)."""
    metrics = ["distance_x_m", "drift_y_m", "heading_change_rad", "max_tilt_rad", "speed_x_m_s"]
    e = eps.assign(heading_change_rad=_heading(eps))
    tri = e[e["gait"] != "learned"].assign(selection="(any)")
    tri = tri.drop_duplicates(["fault", "gait", "replicate", "walk", "distance_x_m"])
    table = pd.concat([e[e["gait"] == "learned"], tri], ignore_index=True)
    rows = []
    order = {"learned": 0, "tripod": 2, "random": 3}
    for (flt, sel, gait), g in sorted(
        table.groupby(["fault", "selection", "gait"], sort=True),
        key=lambda kv: (kv[0][0] != "none", kv[0][0], order.get(kv[0][2], 1), kv[0][2], kv[0][1]),
    ):
        r = {"fault": flt, "gait": _gait_name(gait), "selection": sel, "walks": len(g)}
        for m in metrics:
            r[m] = fmt_ci(*median_ci(g[m]), digits=3)
        r["falls"] = int(g["fallen"].astype(bool).sum())
        r["mainly +x"] = f"{int(mainly_x(g).sum())}/{len(g)}"
        r["straight (ours)"] = f"{int(walks_straight(g, moves).sum())}/{len(g)}"
        rows.append(r)
    return pd.DataFrame(rows)


@dataclass
class _Page:
    """The report page as it is built, section after section."""

    md: list[str]
    findings: list[Finding]
    summary: list[str] = field(default_factory=list)


def _units(eps: pd.DataFrame) -> pd.DataFrame:
    """One row per learning unit (selection, fault, iterations, replicate), in report order."""
    if not len(eps):
        return pd.DataFrame()
    cols = ["unit_id", "selection", "fault", "iterations", "replicate"]
    return eps.drop_duplicates("unit_id")[cols].sort_values(["fault", "selection", "replicate"])


def _feasible_section(page: _Page, paper: dict) -> None:
    """The feasible state-action set (thesis 5.2) against the thesis's count."""
    n_feas, fp = feasible_count(), paper["feasible_pairs"]
    page.md += [
        "## Feasible state-action set (thesis 5.2)",
        "",
        f"Derived from the positive-cycling rule: **{n_feas}** of 729² = {729**2} pairs "
        f"({100 * n_feas / 729**2:.2f} %); thesis: {fp['value']} ({fp['percent']} %).",
        "",
    ]


def _random_snapshots_section(page: _Page, run: RunData, units: pd.DataFrame, out: Path) -> None:
    """Q-matrix snapshots of one random-selection run (Figs. 5.12-5.14)."""
    rnd = units[(units["selection"] == "random") & (units["fault"] == "none")] if len(units) else units
    if not len(rnd):
        return
    u = rnd.iloc[0]
    its = [it for it in SNAPSHOTS if it <= int(u["iterations"])]
    title = f"Q matrix, random action selection (Figs. 5.12-5.14), unit {u['unit_id'][:8]} (replicate {u['replicate']})"
    name = _heatmaps(run, u["unit_id"], title, out, "q_random_snapshots.png", its)
    if name:
        page.md += [
            "## Q matrix with random action selection (Figs. 5.12-5.14)",
            "",
            "Snapshots of one run (the lowest replicate). Not a finding: the number of updated pairs can only "
            "grow with the iterations, so 'random selection fills Q progressively' holds by construction.",
            "",
            f"![]({name})",
            "",
        ]


def _final_q_sections(page: _Page, run: RunData, units: pd.DataFrame, faults: list[str], out: Path) -> None:
    """Q after learning per selection, one run per fault condition (Fig. 5.16)."""
    sels = [*EPS_SELECTIONS, *sorted(set(units["selection"]) - set(EPS_SELECTIONS) - {"random"})] if len(units) else []
    for sel in sels:
        items = []
        for flt in faults:
            rows = units[(units["selection"] == sel) & (units["fault"] == flt)]
            if len(rows):
                u = rows.iloc[0]
                label = f"fault {flt}, unit {u['unit_id'][:8]} (replicate {u['replicate']})"
                items.append((u["unit_id"], int(u["iterations"]), label))
        name = _final_with_mask(run, items, f"{sel} (Fig. 5.16)", out, f"q_{sel}.png") if items else None
        if name:
            page.md += [
                f"## Q after learning, {sel} (Fig. 5.16)",
                "",
                "One run per fault condition (the lowest replicate)"
                + ("; the faulty robot's run is below the healthy one's." if len(items) > 1 else "."),
                "",
                f"![]({name})",
                "",
            ]


def _trend_section(page: _Page, run: RunData, learning: pd.DataFrame, paper: dict, out: Path) -> None:
    """The Q filling trend (Fig. 5.15) and the explored share at the end of learning."""
    if not len(learning):
        return
    page.md += ["## Q filling trend (Fig. 5.15)", "", f"![]({_trend(learning, out, run.provenance())})", ""]
    last = learning.sort_values("iteration").groupby("unit_id").tail(1)
    rows = [
        {
            "selection": sel,
            "fault": flt,
            "runs": len(g),
            "explored feasible pairs at the end (%)": fmt_ci(*median_ci(g["explored_fraction"] * 100)),
        }
        for (sel, flt), g in last.groupby(["selection", "fault"], sort=True)
    ]
    page.md += [f"Median over runs with a {CI_TEXT}.", "", md_table(pd.DataFrame(rows))]
    page.summary.append("Explored feasible pairs at the end of learning (%):\n\n" + md_table(pd.DataFrame(rows)))
    f = finding_epsilon_wider(last, paper)
    if f is not None:
        page.findings.append(f)


def _moves(run: RunData) -> int:
    return run.params(GaitLearningParams).rollout_steps


def summary_table(eps: pd.DataFrame, moves: int) -> pd.DataFrame:
    """The README's short table: per fault condition the primary learned walks and pi* of the run's reward; with
    one condition also the tripod and the random control."""
    faults = sorted(set(eps["fault"]), key=lambda f: (f != "none", f))
    rows = []
    for flt in faults:
        e = eps[eps["fault"] == flt]
        learned, which = _primary(e[e["gait"] == "learned"])
        kind = str(learned["reward_kind"].iloc[0]) if len(learned) and "reward_kind" in learned else ""
        parts = [(f"learned, {which}", learned), (f"pi* ({kind})", e[e["gait"] == f"optimal_{kind}"].iloc[:1])]
        if len(faults) == 1:
            tri = e[e["gait"] == "tripod"].iloc[:1]
            parts += [("tripod", tri), ("random feasible (control)", e[e["gait"] == "random"])]
        for name, g in parts:
            if not len(g):
                continue
            rows.append(
                {
                    "fault": flt,
                    "gait": name,
                    "walks": len(g),
                    "distance_x_m": fmt_ci(*median_ci(g["distance_x_m"]), digits=2),
                    "mainly +x, no fall": f"{int(mainly_x(g).sum())}/{len(g)}",
                    "straight (ours)": f"{int(walks_straight(g, moves).sum())}/{len(g)}",
                }
            )
    return pd.DataFrame(rows)


def _walks_section(page: _Page, eps: pd.DataFrame, faults: list[str], paper: dict, moves: int) -> None:
    """The learned gaits walked (Fig. 5.17) beside pi*, the tripod baseline and random feasible controls."""
    if not len(eps):
        return
    wt = walk_table(eps, moves)
    page.md += [
        "## The learned gait walked on the dynamic model (Fig. 5.17), beside pi*, the tripod gait and random "
        "feasible controls",
        "",
        "Each walk is one continuous PyBullet run from s0 (no resets); distance and drift after the whole walk, "
        f"heading change unwrapped (summed over the moves). Medians over walks with a {CI_TEXT}. The control is "
        "a uniformly random feasible policy walked the same way; pi* is the exact optimal policy of the model "
        f"(below), walked once per condition. {MAINLY_X_TEXT[0].upper() + MAINLY_X_TEXT[1:]}; "
        f"{CRITERIA_TEXT}."
        + (" The faulty robot's rows (fault leg2_limp) are beside the healthy one's." if len(faults) > 1 else ""),
        "",
        md_table(wt),
        "",
        "The 3-state tripod baseline against the same criteria:",
        "",
        *tripod_lines(eps, moves),
        "",
    ]
    page.summary.append(
        "Learned gaits (the primary evidence: epsilon-greedy, Algorithm 1) beside pi* and the controls:\n\n"
        + md_table(summary_table(eps, moves))
    )
    f = finding_walks(eps, True, paper["claims"]["learned_walks_x"])
    if f is not None:
        page.findings.append(f)
    f = finding_straight(eps, paper["ours"]["straight_little_tilt"], moves)
    if f is not None:
        page.findings.append(f)
    f = finding_walks(eps, False, paper["ours"]["fault_tolerant"])
    if f is not None:
        page.findings.append(f)


def _optimal_section(page: _Page, run: RunData, eps: pd.DataFrame, out: Path, moves: int) -> None:
    """pi* per reward (value iteration on the cached model), the learning against it, the reset model per walk."""
    if not run.has_table("optimal") or not len(eps):
        return
    optimal, straight = run.table("optimal"), (lambda w: walks_straight(w, moves))
    p = run.params(GaitLearningParams)
    kind = str(p.reward)
    page.md += [
        "## The optimal policy pi*, exactly (value iteration on the cached model)",
        "",
        "Every feasible pair being simulated, the model the learner samples is known: R(s, a) and s'(s, a) of all "
        f"{feasible_count()} pairs. Iterating (TQ)(s, a) = R(s, a) + gamma max_a' Q(s', a') from Q = 0 to "
        f"max |Q_k+1 - Q_k| < 1e-12 at the run's gamma = {p.gamma} gives Q*, the fixed point eq. (5.12) "
        "learns toward, and pi*(s) = argmax Q*(s, .) (eq. 5.13; actions within 1e-9 of the best tie, pi* takes the "
        "lowest action index). Per reward of sec. 5.3 (the run learns with "
        f"{kind}); pi* is walked on the legs like the learned gaits.",
        "",
        *gait_optimal.optimal_lines(optimal, eps, straight, mainly_x, _heading),
        gait_optimal.pi_star_verdict_line(optimal, eps, kind, straight),
        "",
    ]
    if run.has_table("convergence"):
        conv = run.table("convergence")
        name = gait_optimal.convergence_figure(conv, out, run.provenance())
        page.md += [
            "## The learning against pi* (the convergence the stop rule |Q| < q_max stands for)",
            "",
            f"At checkpoints (every {p.checkpoint_every} iterations, and 10, 100, 1000): the share of states "
            "whose greedy actions (the argmax set of the learned Q, over which eq. 5.13 breaks ties at random) are "
            f"all optimal under Q* of the run's reward ({kind}), on the states pi*'s model path from s0 visits and "
            "over all 729; the Bellman residual max |Q - TQ| over the feasible pairs (0 at Q*); max |Q - Q*|; and "
            "the last iteration at which a state's greedy action (ties to the lowest index) changed, followed "
            "through every update. The residual is a maximum over all feasible pairs: it falls only when every "
            "pair has been updated often enough; a pair never or rarely updated while the values of the states it "
            "leads to grow keeps |Q - TQ| near R + gamma V(s'), so the maximum can rise while learning fills Q.",
            "",
            f"![]({name})",
            "",
            "At the end of learning (medians over replicates, 95 % intervals from n >= 6):",
            "",
            md_table(gait_optimal.convergence_table(conv)),
            "",
        ]
    page.md += [
        "## Per walk: the reset model's yaw beside the walked heading, cycle lengths, distinct states",
        "",
        "Model yaw summed: Sim(s, a)'s yaw change of each walked move (as the learner was rewarded for it), summed. "
        "Walked cycle: the period of the walked state sequence's second half (0: none). Model cycle: the cycle "
        "the policy's path from s0 enters in the model.",
        "",
        gait_optimal.yaw_agreement_line(eps, _heading),
        "",
        md_table(gait_optimal.per_walk_table(eps, _heading, straight)),
        "",
    ]


def _bench_rows(bench: pd.DataFrame, t52: dict) -> list[dict]:
    """The reward benchmark's rows beside the thesis's Table 5.2 columns."""
    rows = []
    for r in bench.itertuples():
        pv = t52[r.reward]
        speedup = getattr(r, "speedup_vs_skfuzzy", np.nan)
        rows.append(
            {
                "reward": r.reward,
                "implementation": r.implementation,
                "ms per evaluation (here)": f"{r.ms_per_eval:.5f}",
                "thesis ms (per-1000 column)": pv["s_per_1000"],
                "thesis ms (single column)": pv["ms_single"],
                "speed-up vs scikit-fuzzy": "" if pd.isna(speedup) else f"{speedup:.0f}x",
            }
        )
    return rows


def _table52_section(page: _Page, paper: dict, out: Path) -> None:
    """Table 5.2: time per reward evaluation, from the reward benchmark's CSV (with its commit and date)."""
    t52 = paper["table_5_2"]
    page.md += ["## Table 5.2 - time per reward evaluation", ""]
    found = _bench_table(out)
    if found is None:
        page.md += [
            "No benchmark table found (run `legbots bench rewards`, which writes reports/bench/rewards.csv).",
            "",
        ]
        return
    bench, path = found
    commit = str(bench["commit"].iloc[0]) if "commit" in bench.columns else "not recorded"
    date = str(bench["date_utc"].iloc[0]) if "date_utc" in bench.columns else "date not recorded"
    dirty = " (uncommitted changes)" if "dirty" in bench.columns and bool(bench["dirty"].iloc[0]) else ""
    page.md += [
        f"From the benchmark run `legbots bench rewards` at commit `{commit}`{dirty}, {date} (file "
        f"`{path}`, {bench['cpus'].iloc[0] if 'cpus' in bench.columns else '?'} CPUs); not "
        f"from this learning run. Thesis: {t52['source']} ({t52['note']}).",
        "",
        md_table(pd.DataFrame(_bench_rows(bench, t52))),
    ]
    f = finding_lambda_faster(bench, paper)
    if f is not None:
        page.findings.append(f)


def build(run: RunData, out: Path) -> Section:
    """The hexapod gait-learning report: feasible set, Q matrices, filling trend, walks, Table 5.2."""
    out.mkdir(parents=True, exist_ok=True)
    paper = paper_values()
    page = _Page(md=[f"Reproduced from {run.provenance()}.", ""], findings=[finding_feasible(paper)])
    _feasible_section(page, paper)
    eps = run.table("episodes") if run.has_table("episodes") else pd.DataFrame()
    learning = run.table("learning") if run.has_table("learning") else pd.DataFrame()
    units = _units(eps)
    faults = sorted(set(units["fault"]), key=lambda f: (f != "none", f)) if len(units) else []
    if any(f != "none" for f in faults):
        page.md += [
            "**This fault study is ours, not the thesis's.** The thesis asserts that the learning tolerates a "
            "malfunctioning leg (sec. 5.5: 'Even if a failure has been caused in one or two legs, it can learn how "
            "to walk with the other healthy legs'; sec. 5.7) but shows no fault experiment; the faulty robot's "
            "measurements and the claims marked *Ours* below are our own.",
            "",
        ]
    _random_snapshots_section(page, run, units, out)
    _final_q_sections(page, run, units, faults, out)
    _trend_section(page, run, learning, paper, out)
    _walks_section(page, eps, faults, paper, _moves(run))
    _optimal_section(page, run, eps, out, _moves(run))
    _table52_section(page, paper, out)
    return Section(
        title=run.config.get("title", "Hexapod gait learning"),
        markdown="\n".join(page.md) + "\n",
        assumptions=_assumptions(run),
        findings=page.findings,
        summary="\n".join(page.summary),
    )
