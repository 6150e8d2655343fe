"""Reporter of the sea-star navigation experiments (Prihastono et al. 2012, seed 000): wander, search, learning.

Wandering (Fig. 9), reaching a static and a moving light (Fig. 10), and the learning comparison behind the paper's
claim that hybrid coordination speeds up fuzzy Q-learning (episodes to criterion, one-sided Mann-Whitney), with
curves, trajectories and rule tables."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
from scipy.stats import mannwhitneyu  # noqa: E402

from legbots_cli.behaviors.seastar import oa_partitions, ts_partitions  # noqa: E402
from legbots_cli.config.arena import load_arena  # noqa: E402
from legbots_cli.learning.fuzzy_q import FQLSystem  # noqa: E402
from legbots_cli.report.base import Finding, RunData, Section  # noqa: E402
from legbots_cli.report.figures import draw_arena  # noqa: E402
from legbots_cli.report.stats import fmt_ci, median_ci  # noqa: E402

PNG_META = {"Software": None}  # no version string in the PNGs, so rebuilt reports diff cleanly
ALPHA: float = 0.05  # significance level of the one-sided tests
WINDOW: int = 3  # learning criterion: this many consecutive episodes reaching the target without a collision
CLAIM = "Hybrid coordination (HHCN) speeds up the learning of the fuzzy Q-learning behaviours"
CLAIM_SOURCE = (
    "seed 000_c9ea17c6a866ab49.txt (Prihastono et al. 2012), Conclusion: \"the use of hybrid "
    "coordination node can speed up the learning time of fuzzy q-learning\"; also the Abstract"
)
COLOURS = {
    "hybrid": "tab:blue",
    "competitive": "tab:orange",
    "monolithic": "tab:red",
    "static": "tab:green",
    "moving": "tab:purple",
    "none": "tab:gray",
}


def _save(fig: plt.Figure, path: Path) -> None:
    fig.tight_layout()
    fig.savefig(path, dpi=110, metadata=PNG_META)
    plt.close(fig)


def _params(run: RunData) -> dict[str, Any]:
    resolved = run.config.get("resolved_params") or [run.config.get("params", {})]
    return dict(resolved[0])


def episodes_to_criterion(e: pd.DataFrame, window: int = WINDOW) -> int:
    """First episode that starts `window` consecutive clean successes (target reached, 0 collisions) of one unit;
    n_episodes + 1 when the unit never meets it (censored: slower than any that does)."""
    e = e.sort_values("episode")
    clean = (e["success"].astype(bool) & (e["collisions"] == 0)).to_numpy()
    n = len(clean)
    for i in range(0, n - window + 1):
        if clean[i : i + window].all():
            return int(e["episode"].iloc[i])
    return n + 1


def min_one_sided_p(n1: int, n2: int) -> float:
    """Smallest p-value an exact one-sided Mann-Whitney test can reach with these group sizes: 1 / C(n1+n2, n1)."""
    if n1 < 1 or n2 < 1:
        return 1.0
    return 1.0 / math.comb(n1 + n2, n1)


def mw_less(a: np.ndarray, b: np.ndarray) -> float:
    """One-sided Mann-Whitney p for 'a tends to be smaller than b' (exact without ties, else asymptotic)."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    if a.size == 0 or b.size == 0:
        return math.nan
    if np.all(np.concatenate([a, b]) == a[0]):
        return 1.0
    return float(mannwhitneyu(a, b, alternative="less").pvalue)


CLAIM_MONOLITHIC = (
    "Two FQL behaviours under hybrid coordination learn faster than one monolithic FQL over all five inputs"
)
CLAIM_MONOLITHIC_SOURCE = (
    "seed 000, Introduction (\"Q-learning can not be directly used ... due to the problems of the curse of "
    "dimensionality\"; \"it is necessary to uses more than one learning module\") and Conclusion"
)


def verdict(
    etc: dict[str, np.ndarray], auc: dict[str, np.ndarray], n_episodes: int, other: str = "competitive"
) -> Finding:
    """'held' / 'not reproduced' / 'not testable at this n' for hybrid against `other` (competitive: the paper's
    claim; monolithic: the single-learner comparison its introduction argues).

    Primary outcome: episodes to criterion (hybrid fewer, one-sided Mann-Whitney).  Stated in advance: when no robot
    of either group meets the criterion the primary outcome carries no information, and the test is on the
    secondary outcome, the collisions summed over a robot's episodes (area under its collision curve)."""
    claim, source = (CLAIM, CLAIM_SOURCE) if other == "competitive" else (CLAIM_MONOLITHIC, CLAIM_MONOLITHIC_SOURCE)
    h, c = etc.get("hybrid", np.array([])), etc.get(other, np.array([]))
    if h.size == 0 or c.size == 0:
        return Finding(claim, source, None, f"the run has no hybrid-vs-{other} comparison")
    p_min = min_one_sided_p(h.size, c.size)
    p = mw_less(h, c)
    p_auc = mw_less(auc["hybrid"], auc[other])
    mh, mc = fmt_ci(*median_ci(h), digits=1), fmt_ci(*median_ci(c), digits=1)
    ah, ac = fmt_ci(*median_ci(auc["hybrid"]), digits=1), fmt_ci(*median_ci(auc[other]), digits=1)
    met = int((h <= n_episodes).sum() + (c <= n_episodes).sum())
    primary = met > 0
    text = (
        f"episodes to criterion ({WINDOW} consecutive clean successes; never = {n_episodes + 1}): hybrid {mh}, "
        f"{other} {mc} (median [95 % CI], {h.size} vs {c.size} robots, {met} met it), one-sided "
        f"Mann-Whitney p = {p:.3f}; collisions summed over the {n_episodes} episodes: hybrid {ah}, "
        f"{other} {ac}, p = {p_auc:.3f}"
    )
    if p_min >= ALPHA:
        return Finding(
            claim,
            source,
            None,
            f"**not testable at this n**: the smallest p reachable with "
            f"{h.size} vs {c.size} robots is {p_min:.3f} >= {ALPHA}. " + text,
        )
    used, name = (
        (p, "episodes to criterion")
        if primary
        else (p_auc, "summed collisions (no robot met the criterion, so the stated fallback)")
    )
    held = bool(np.isfinite(used) and used < ALPHA)
    return Finding(claim, source, held, text + f". Tested on {name}: held if p < {ALPHA}")


# --- figures -------------------------------------------------------------------------------------------------------


def _band(ax: plt.Axes, x: np.ndarray, per_unit: np.ndarray, colour: str, label: str) -> None:
    """Median over units at each episode with a 95 % bootstrap band (per_unit: units x episodes)."""
    stats = [median_ci(per_unit[:, i]) for i in range(per_unit.shape[1])]
    med, lo, hi = (np.array([s[j] for s in stats]) for j in range(3))
    ax.plot(x, med, color=colour, lw=1.8, label=f"{label} (median, n = {per_unit.shape[0]})")
    ax.fill_between(x, lo, hi, color=colour, alpha=0.2, lw=0)


def learning_curves(eps: pd.DataFrame, group: str, timeout: float, out: Path) -> str:
    """Collisions, time to target (timeout when not reached) and reward per episode, per condition."""
    cols = [
        ("collisions", "collisions per episode"),
        ("time_plot", "time to target (s; timeout if not reached)"),
        ("reward", "reward per episode, eqs. (8) + (9)"),
    ]
    e = eps.assign(time_plot=np.where(eps["success"].astype(bool), eps["time_s"], timeout))
    fig, axes = plt.subplots(1, 3, figsize=(13.5, 3.8))
    for ax, (col, lab) in zip(axes, cols, strict=True):
        for key, g in e.groupby(group, sort=True):
            mat = g.pivot_table(index="unit_id", columns="episode", values=col, aggfunc="first").to_numpy(float)
            _band(ax, np.arange(1, mat.shape[1] + 1), mat, COLOURS.get(str(key), "tab:red"), f"{group} = {key}")
        ax.set_xlabel("episode")
        ax.set_ylabel(lab)
        ax.legend(fontsize=7)
    fig.suptitle("Learning curves: median over robots with 95 % bootstrap bands", fontsize=10)
    _save(fig, out / "learning_curves.png")
    return "learning_curves.png"


def trajectories(
    eps: pd.DataFrame, steps: pd.DataFrame, group: str | None, arena_name: str, out: Path, name: str, title: str
) -> None:
    """Per condition, the lowest replicate's first (dashed) and last (solid) episode; the light's path if it moved."""
    arena = load_arena(arena_name)
    groups = [("all", eps)] if group is None else [(f"{group} = {k}", g) for k, g in eps.groupby(group, sort=True)]
    fig, axes = plt.subplots(1, len(groups), figsize=(4.6 * len(groups), 4.2), squeeze=False)
    last = int(eps["episode"].max())
    for ax, (lab, g) in zip(axes[0], groups, strict=True):
        draw_arena(ax, arena)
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
    _save(fig, out / name)


def rule_heatmaps(run: RunData, eps: pd.DataFrame, group: str | None, p: dict[str, Any], out: Path) -> list[str]:
    """Median final q-table over robots per condition, for OA-FQL (27 rules) and TS-FQL (9 rules), with the greedy
    conclusion of each rule marked."""
    names = []
    specs = [
        ("avoid", oa_partitions(), [a["name"] for a in p.get("oa_actions", [])]),
        ("search", ts_partitions(), [a["name"] for a in p.get("ts_actions", [])]),
    ]
    groups = (
        [("all robots", eps)] if group is None else [(f"{group} = {k}", g) for k, g in eps.groupby(group, sort=True)]
    )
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
        labels = FQLSystem.create(parts, np.zeros((max(1, len(actions)), 3)), 0.5, 0.5).rule_labels()
        lim = max(float(max(np.abs(q).max() for _, q, _ in tables)), 1e-9)
        fig, axes = plt.subplots(
            1, len(tables), figsize=(0.55 * len(actions) * len(tables) + 2.6, 0.22 * len(labels) + 1.6), squeeze=False
        )
        for ax, (lab, q, n) in zip(axes[0], tables, strict=True):
            ax.imshow(q, cmap="RdBu", vmin=-lim, vmax=lim, aspect="auto")
            best = np.argmax(q, axis=1)
            for i, j in enumerate(best):
                if np.ptp(q[i]) > 0.0:  # a rule whose q's never moved has no learned conclusion
                    ax.text(j, i, "*", ha="center", va="center", fontsize=8)
            ax.set_xticks(range(q.shape[1]), actions[: q.shape[1]], rotation=45, ha="right", fontsize=6)
            ax.set_yticks(range(q.shape[0]), labels[: q.shape[0]], fontsize=5 if len(labels) > 12 else 7)
            ax.set_title(f"{lab} (median of {n})", fontsize=8)
        fig.suptitle(
            f"Learned {'OA' if beh == 'avoid' else 'TS'}-FQL rule table "
            "(q; * = greedy conclusion of a rule that learned)",
            fontsize=9,
        )
        name = f"rules_{beh}.png"
        _save(fig, out / name)
        names.append(name)
    return names


def _fmt_reach(v: float) -> str:
    """A time to target, or 'not reached' (inf)."""
    return "not reached" if not np.isfinite(v) else f"{v:.1f}"


def _episode_table(eps: pd.DataFrame, group: str | None, timeout: float) -> str:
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
        rows.append(row)
    return (
        f"Median [95 % bootstrap CI] over robots; an episode ends at the target (stop fired), a fall, or "
        f"{timeout:g} s.\n\n" + pd.DataFrame(rows).to_markdown(index=False) + "\n"
    )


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
        rows.append(row)
    return (
        "Share of FQL iterations in which each behaviour had the largest contribution, and in which each FQL "
        "behaviour contributed (and so learned):\n\n" + pd.DataFrame(rows).to_markdown(index=False) + "\n"
    )


def _assumptions(p: dict[str, Any], arena_desc: str) -> list[str]:
    def acts(key: str) -> str:
        return ", ".join(f"{a['name']} ({a['forward']}, {a['lateral']}, {a['turn']})" for a in p.get(key, []))

    return [
        f"Arena `{p.get('arena')}` is a reconstruction (the paper's Figs. 9-10 are images): {arena_desc}. The "
        "moving light follows a scripted path at a constant speed (the paper: \"displaced manually\"); the carried "
        "light collides with nothing.",
        "Light sensors (the paper: two, \"on different sides of the robot\", 0..1024): on the body rim 60 deg either "
        "side of ahead, their optical axes splayed 20 deg either side of ahead, gain cos^4 of the angle off the axis "
        "(robots/seastar/geometry.yaml), so eq. (9)'s largest reading peaks when the robot faces the light, as the "
        "text says the reward does (\"rewarded when it is faced toward the light source\"). The lamp "
        "(arenas/cluttered.yaml: 450 counts at 1 m over an ambient 150) is chosen so eq. (9) tells facing from turning "
        "away where the robot starts: facing it reads >= 300 (0) out to 1.5 m, with the lamp 60 deg to one side < 300 "
        "(-1) beyond 1.0 m, and >= 800 (+1) within 0.73 m. Start pose: the arena's `" + str(p.get("home")) + "`.",
        "Monolithic arm (coordinator: monolithic, the issue's optional third arm): one FQL over all five inputs "
        "(the same 3 + 2 partitions: 243 rules), offered the union of the two action sets (OA's 5 and TS's 10, "
        "move_forward once: 14), rewarded with eq. (8) + eq. (9) of the same iteration, always fully active under "
        "stop; same sensors, iteration, stall rule, alpha, gamma, epsilon and episodes as the two other arms.",
        "OA-FQL actions (forward, lateral, turn), fifth reconstructed as turn_left by mirror symmetry of the printed "
        f"four: {acts('oa_actions')}.",
        "TS-FQL actions, ten reconstructed from the seven printed (the repeated little turn-right read as little "
        "turn-left; turn-left, move-forward and a second rotate direction added; forward/backward plus four mirrored "
        f"pairs): {acts('ts_actions')}.",
        "Fuzzy partitions (the paper gives none): three triangular sets per sensor, centred at the reward "
        f"thresholds: IR 0 / {p.get('d_k')} / {p.get('d_collide')} (far / near / very near; 27 OA rules), light "
        f"150 (the ambient) / {p.get('light_low')} / {p.get('light_high')} (dark / dim / bright; 9 TS rules); product t-norm.",
        f"Rewards as printed: eq. (8) with d_s = the largest IR reading over the iteration (the text's \"shortest "
        f"distance\" on the 0 = far, 1024 = touching scale), d_k = {p.get('d_k')}, collision = a new contact with a "
        f"wall or obstacle or a reading above {p.get('d_collide')}; eq. (9) with d_s = the largest light reading, "
        f"thresholds {p.get('light_low')} and {p.get('light_high')}.",
        f"Activations: OA rises linearly from 0 at IR {p.get('ir_on')} to 1 at {p.get('ir_full')} (\"proportional "
        f"to the distance\" read as growing with nearness); TS from 0 at light {p.get('light_on')} to 1 at "
        f"{p.get('light_full')}; stop is 1 when the brighter light reading reaches {p.get('light_stop')} (the target "
        "is reached: with the lamp's ambient + I1 cos(theta) / d^2 model that reading needs the sensor within "
        "sqrt(I1 g / (light_stop - ambient)) of the lamp, g the sensor's directional gain: 0.64-0.73 m in the cluttered arena) else 0; wander always 1, forward {p.get('wander_speed')} with a random turn within "
        f"+/-{p.get('wander_turn_max')} redrawn every {p.get('wander_period_s')} s.",
        f"One FQL iteration = one coordinated command held for {p.get('iteration_s')} s (one gait cycle), sensors "
        f"sampled {p.get('samples_per_iteration')} times during it. A behaviour learns from an iteration in proportion "
        "to its contribution to the executed command (learning rate alpha x c, c its coefficient in the coordinated "
        "command: competitive 1 for the winner, 0 otherwise; hybrid its node weight), the same rule for both.",
        f"FQL: alpha {p.get('alpha')}, gamma {p.get('gamma')}, per-rule epsilon-greedy {p.get('epsilon')}, q "
        f"initialised to {p.get('q_init')}, eligibility traces lambda {p.get('trace_lambda')} (0 = off); the "
        "q-tables are kept across the episodes of a robot; reaching the target is terminal.",
        f"Stall rule (ours; the paper does not say its robot gets stuck): when the body moved less than "
        f"{p.get('stall_min_m')} m over {p.get('stall_iterations')} iterations while OA was active or the robot "
        f"touched a wall or obstacle, a scripted escape runs for {p.get('escape_iterations')} iterations (forward "
        f"{p.get('escape_forward')}, turn {p.get('escape_turn')} away from the side whose IR reads more); no behaviour "
        "learns from an escape iteration (behavior `escape` in the steps table); episodes count escapes.",
        f"Hybrid coordination: Carreras node hierarchy stop > OA > TS > wander with k = {p.get('k')}; competitive: "
        "the highest-priority behaviour with activation above 0 drives alone.",
        f"Learning criterion: the first episode starting {WINDOW} consecutive episodes that reach the target "
        "without a collision (never: n_episodes + 1). Verdict by a one-sided Mann-Whitney test (hybrid fewer "
        f"episodes) at alpha = {ALPHA}; if no robot meets the criterion, on the collisions summed over the episodes "
        "instead (fixed before the runs); 'not testable' when the smallest reachable p at this n is not below "
        "alpha.",
    ]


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
    timeout = float(p.get("timeout_s", 120.0))
    grid = run.config.get("grid", {}) or {}
    group = (
        "coordinator" if len(grid.get("coordinator", [])) > 1 else ("light" if len(grid.get("light", [])) > 1 else None)
    )
    if group and not steps.empty and group not in steps.columns:  # the run writer adds grid knobs to every table
        steps = steps.merge(eps[["unit_id", "episode", group]], on=["unit_id", "episode"], how="left")
    md = [
        f"Reproduced from {run.provenance()}.\n",
        "## Episodes\n",
        _episode_table(eps, group, timeout),
        _share_table(steps, group),
    ]
    findings: list[Finding] = []
    if not steps.empty:
        trajectories(
            eps,
            steps,
            group,
            arena.name,
            out,
            "trajectories.png",
            "Top view: first (dashed) and last (solid) episode of the lowest replicate",
        )
        md.append("## Trajectories (Figs. 9-10 style)\n\n![trajectories](trajectories.png)\n")
    if int(eps["episode"].max()) > 1:
        md.append(
            "## Learning curves\n\n![learning curves](" + learning_curves(eps, group or "light", timeout, out) + ")\n"
        )
    if group == "coordinator":
        etc = {
            str(k): np.array([episodes_to_criterion(u) for _, u in g.groupby("unit_id", sort=True)])
            for k, g in eps.groupby("coordinator", sort=True)
        }
        auc = {
            str(k): g.groupby("unit_id", sort=True)["collisions"].sum().to_numpy(float)
            for k, g in eps.groupby("coordinator", sort=True)
        }
        rows = [
            {
                "coordinator": k,
                "robots": v.size,
                "episodes to criterion": fmt_ci(*median_ci(v), digits=1),
                "met criterion": f"{int((v <= eps['episode'].max()).sum())}/{v.size}",
                "collisions, all episodes": fmt_ci(*median_ci(auc[k]), digits=1),
            }
            for k, v in etc.items()
        ]
        md.append(
            f"## Coordinators compared: episodes to criterion\n\nCriterion: {WINDOW} consecutive episodes "
            "that reach the target without a collision; a robot that never meets it counts as "
            "n_episodes + 1.\n\n" + pd.DataFrame(rows).to_markdown(index=False) + "\n"
        )
        findings.append(verdict(etc, auc, int(eps["episode"].max())))
        if "monolithic" in etc:
            findings.append(verdict(etc, auc, int(eps["episode"].max()), other="monolithic"))
    if p.get("light") != "none" or group == "light":
        last = eps[eps["episode"] == eps["episode"].max()]
        for key, g in last.groupby("light", sort=True):
            if key == "none":
                continue
            share = float(g["success"].mean())
            findings.append(
                Finding(
                    f"The robot finds the {key} light while avoiding obstacles (Fig. 10)",
                    "seed 000, Results (Fig. 10) and Conclusion",
                    bool(share >= 0.5),
                    f"{int(g['success'].sum())}/{len(g)} robots reached the {key} light in their last "
                    f"episode (episode {int(g['episode'].iloc[0])}); held if at least half",
                )
            )
    else:
        cov = median_ci(eps["coverage"])
        findings.append(
            Finding(
                "The robot wanders the cluttered arena avoiding obstacles (Fig. 9)",
                "seed 000, Results (Fig. 9)",
                None,
                f"coverage {fmt_ci(*cov, digits=3)} of the arena's {p.get('coverage_cell_m')} m cells, "
                f"collisions per episode {fmt_ci(*median_ci(eps['collisions']), digits=1)}; the paper "
                "gives no number to test against",
            )
        )
    heat = rule_heatmaps(run, eps, group if group == "coordinator" else None, p, out)
    if heat:
        md.append(
            "## Learned rule tables\n\nMedian final q over robots; rows are rules (the sets of the inputs in "
            "order left, front, right / left, right), columns candidate actions.\n\n"
            + "\n\n".join(f"![{h}]({h})" for h in heat)
            + "\n"
        )
    return Section(
        title=title, markdown="\n".join(md), assumptions=_assumptions(p, arena.description), findings=findings
    )
