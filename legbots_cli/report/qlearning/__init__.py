"""Reporter of the Q-learning experiments (Wicaksono et al. 2011, secs. 4.4-4.7): Table 2, reward curves (Figs. 16,
17, 19), iterations to the target (Fig. 21), learned vs fixed navigation (Fig. 22), Q-tables, trajectories.

Split by job: `findings` (verdicts, pure functions of the tables), `figures` (matplotlib), `assumptions` (the
values the paper does not give), this module (the Markdown sections and the dispatch on the run's task)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pandas as pd

from legbots_cli.config.arena import load_arena
from legbots_cli.report.base import Finding, RunData, Section
from legbots_cli.report.paper import paper_values as _paper_values
from legbots_cli.report.qlearning import findings as F
from legbots_cli.report.qlearning.assumptions import assumptions, params
from legbots_cli.report.qlearning.figures import (
    per_trial_curve,
    q_tables,
    reward_curves,
    trajectories,
)
from legbots_cli.report.stats import CI_TEXT, fmt_ci, median_ci
from legbots_cli.report.tables import md_table
from legbots_cli.report.verdicts import ALPHA

search_iterations = F.search_iterations  # Fig. 21's count (issue 10), importable from report.qlearning


def paper_values() -> dict[str, Any]:
    """The paper's values with provenance (legbots_cli/report/paper/qlearning.yaml)."""
    return _paper_values("qlearning")


def _keep(*fs: Finding | None) -> list[Finding]:
    return [f for f in fs if f is not None]


def trial_table(eps: pd.DataFrame, group: str | None) -> str:
    """Per condition and trial: finished share, time, collisions, reward and iterations (medians [95 % interval])."""
    keys = ([group] if group else []) + ["trial"]
    rows = []
    for key, g in eps.groupby(keys, sort=True):
        key = key if isinstance(key, tuple) else (key,)
        row = dict(zip(keys, key, strict=False))
        row.update(
            {
                "finished": f"{int(g['success'].sum())}/{len(g)}",
                "time (s)": F.fmt_rank_ci(F.ranked(g)),
                "collisions": fmt_ci(*median_ci(g["collisions"]), digits=1),
                "reward": fmt_ci(*median_ci(g["total_reward"]), digits=0),
                "iterations": fmt_ci(*median_ci(g["iterations"]), digits=0),
            }
        )
        rows.append(row)
    return (
        f"## Trials\n\nMedian over robots per trial with a {CI_TEXT}; time of an unfinished trial counts as "
        "*not finished*; iterations = learning iterations of the trial (an action held until the state changes or "
        "iteration_s).\n\n" + md_table(pd.DataFrame(rows))
    )


def table2(eps: pd.DataFrame, learning: pd.DataFrame, paper: dict) -> tuple[str, list[Finding], pd.DataFrame]:
    """Table 2 beside the paper, its findings, and the table itself (for the README summary)."""
    t2, fnd = paper["table2"], paper["findings"]
    last = int(eps["trial"].max())
    late = F.late_trials(eps)
    rows = []
    for alpha, g in eps.groupby("alpha", sort=True):
        b, a = g[g["trial"] == 1].sort_values("unit_id"), g[g["trial"] == last].sort_values("unit_id")
        pv = t2["time_s"].get(float(alpha)) or t2["time_s"].get(alpha)
        c_first, c_late = F.clean(b), F.clean(late[late["alpha"] == alpha])
        tot = learning[learning["alpha"] == alpha].groupby("unit_id")["cumulative_reward"].last()
        paper_cell = ("does not learn" if float(alpha) in t2["not_learning"] else "n/a") if pv is None else None
        rows.append(
            {
                "alpha": alpha,
                "paper before (s)": paper_cell or f"{pv['before']}",
                "before: trial 1 (s)": F.fmt_rank_ci(F.ranked(b)),
                "finished": f"{int(b['success'].sum())}/{len(b)}",
                "paper after (s)": paper_cell or f"{pv['after']}",
                f"after: trial {last} (s)": F.fmt_rank_ci(F.ranked(a)),
                "finished ": f"{int(a['success'].sum())}/{len(a)}",
                "collisions trial 1 / last (mean)": f"{b['collisions'].mean():.1f} / {a['collisions'].mean():.1f}",
                "clean finish: trial 1 -> last third": f"{c_first.mean():.0%} -> {c_late.mean():.0%}",
                "total reward": fmt_ci(*median_ci(tot.to_numpy()), digits=0),
            }
        )
    table = pd.DataFrame(rows)
    md = [
        "## Table 2 - time to finish the obstacle task before and after learning\n",
        f"Before learning = trial 1, after learning = trial {last} of each robot. Times are medians over robots "
        f"with a {CI_TEXT}; an unfinished trial (timeout or stuck) counts as *not finished* (slower than any "
        "time), so a median of *not finished* means at least half the robots did not finish. 'Clean finish' = "
        "finished without a collision; its change from trial 1 to the last third of the trials is tested with a "
        f"one-sided Fisher exact test (the robot *learns* if p < {ALPHA}). Paper: {t2['source']} ({t2['note']})\n",
        md_table(table),
    ]
    findings = _keep(
        F.table2_after_faster(eps, fnd, t2),
        F.alpha_025_fails(eps, fnd),
        F.higher_alpha_faster(eps, fnd),
        F.higher_alpha_more_reward(learning, fnd),
    )
    return "\n".join(md), findings, table


def _rewards_md(names: list[str], figs: str, iteration_s: object = None) -> str:
    return (
        f"## Rewards ({figs})\n\nA learning iteration is one action held until the state changes or "
        f"{iteration_s} s; only the learner's own iterations are counted (the hand-offs, where it is not "
        "released and the layers below drive, are shown apart below). Every robot is a thin line. The thick line is, per iteration (or per block of "
        f"{F.BIN} iterations), the median over the robots still learning at that iteration, with its "
        "interquartile band; the accumulated curve adds up those per-iteration medians (a robot that has "
        "finished its trials drops out instead of holding its last total). The median stops where fewer than "
        f"3 robots are still learning.\n\n![average reward]({names[0]})\n\n![accumulated reward]({names[1]})\n"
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
    baseline: pd.DataFrame | None = None,
) -> str:
    md = []
    shown = q_tables(run, eps, group, actions, blob, out, "q_tables.png", title)
    if shown:
        md.append(
            "## Learned Q-tables\n\nThe final Q-table of one robot per condition - the lowest replicate, "
            f"robot(s) {', '.join(f'`{u[:8]}`' for u in shown)}, the same robot as in the trajectories - "
            "not a median of tables, which would be no robot's policy (rows: the four sec. 3.1 states; "
            "as a Fig. 7 layer the behaviour acts only in states 1-3 and its state-0 row is the value learned "
            "while the lower layers drive there).\n\n"
            "![Q-tables](q_tables.png)\n"
        )
    if steps is not None and len(steps):
        trajectories(
            eps,
            steps,
            group,
            params(run),
            out,
            "trajectories.png",
            "Before (trial 1, dashed) and after learning (last trial, solid)",
            run.provenance(),
            baseline,
        )
        md.append(
            "## Trajectories before and after learning (Figs. 14, 15, 18, 20, 22 style)\n\n"
            "The dotted circle is the stop radius (where the light reading reaches the stop threshold); the "
            "dash-dot line is the finish line of the obstacle task (when the goal is a line); grey is the fixed-"
            "avoidance robot of the same home and replicate, where the run has one.\n\n"
            "![trajectories](trajectories.png)\n"
        )
    return "\n".join(md)


def avoid_section(
    run: RunData, eps: pd.DataFrame, learning: pd.DataFrame, steps: pd.DataFrame | None, out: Path, paper: dict
) -> tuple[str, list[Finding], str]:
    """Secs. 4.4-4.5: obstacle-avoidance learning with one or several learning rates."""
    p = params(run)
    multi = eps["alpha"].nunique() > 1
    group = "alpha" if multi else None
    md, findings, summary = [], [], ""
    if multi:
        t2md, f2, table = table2(eps, learning, paper)
        md.append(t2md)
        findings.extend(f2)
        last = int(eps["trial"].max())
        short = table[["alpha", "paper before (s)", "paper after (s)"]].copy()
        short.insert(2, "trial 1", [F.finished_cell(g[g["trial"] == 1]) for _, g in eps.groupby("alpha", sort=True)])
        short[f"trial {last}"] = [F.finished_cell(g[g["trial"] == last]) for _, g in eps.groupby("alpha", sort=True)]
        summary = (
            f"**Table 2** ({run.manifest.get('replicates')} robots x {last} trials per alpha): time to finish the "
            "obstacle task, how many robots finished and the median over the finished ones.\n\n" + md_table(short)
        )
    else:
        md.append(trial_table(eps, None))
    av = F.learner_rows(learning, "avoid")
    names = reward_curves(av, group, out, "avoid", "Obstacle-avoidance learning", run.provenance())
    md.append(_rewards_md(names, "Figs. 16 and 17" if not multi else "Fig. 16 style and Fig. 19", p.iteration_s))
    md.append(F.early_late_md(learning, "avoid"))
    md.append(F.why_unfinished(eps, learning, p.goal_distance_m if p.goal == "line" else None))
    fnd = paper["findings"]
    findings.extend(
        [
            F.avoid_reward_improves(learning, fnd),
            F.avoid_total_grows(learning, fnd),
            F.learns_avoid(eps, fnd),
            F.robots_differ(eps, fnd),
        ]
    )
    md.append(
        _common_figures(
            run,
            eps,
            steps,
            group,
            [a.name for a in p.avoid_actions],
            "q_final_avoid.npy",
            out,
            "Learned obstacle-avoidance Q-table",
        )
    )
    return "\n".join(md), findings, summary


def search_section(
    run: RunData, eps: pd.DataFrame, learning: pd.DataFrame, steps: pd.DataFrame | None, out: Path, paper: dict
) -> tuple[str, list[Finding], str]:
    """Sec. 4.6: search-target learning from two homes; iterations to reach the candle per trial (Fig. 21)."""
    fnd, p = paper["findings"], params(run)
    group = "home"
    md = [trial_table(eps, group)]
    n_it = F.search_iterations(eps)
    cap = int(n_it.max()) if len(n_it) else 0
    iters = n_it.where(eps["success"].astype(bool), float(cap))
    per_trial_curve(
        eps.assign(iters=iters),
        group,
        "iters",
        out,
        "iterations.png",
        "search-target learning iterations to the candle",
        "Fig. 21 style: iterations to reach the target",
        run.provenance(),
        ceiling=float(cap),
    )
    md.append(
        "## Iterations to reach the target (Fig. 21)\n\nThe search-target behaviour's learning iterations per "
        "trial: every robot thin, the median per trial thick; an unfinished trial (timeout or stuck) is drawn at "
        f"the largest count of any trial, {cap} iterations (dotted line).\n\n"
        "![iterations](iterations.png)\n"
    )
    seek = F.learner_rows(learning, "seek")
    names = reward_curves(seek, group, out, "search", "Search-target learning", run.provenance())
    md.append(_rewards_md(names, "search-target learning", p.iteration_s))
    md.append(F.early_late_md(learning, "seek"))
    arena = load_arena(p.arena)
    md.append(
        F.why_search_unfinished(eps, (arena.size_x_m, arena.size_y_m), [b.model_dump() for b in arena.boxes], steps)
        if p.lower_layers == "wander"
        else F.where_ended(eps) + "\n"
    )
    findings = [F.search_negative(learning, fnd), F.search_faster_later(eps, fnd)]
    md.append(
        _common_figures(
            run,
            eps,
            steps,
            group,
            [x.name for x in p.search_actions],
            "q_final_seek.npy",
            out,
            "Learned search-target Q-table",
        )
    )
    return "\n".join(md), findings, ""


def navigation_section(
    run: RunData, eps: pd.DataFrame, learning: pd.DataFrame | None, steps: pd.DataFrame | None, out: Path, paper: dict
) -> tuple[str, list[Finding], str]:
    """Sec. 4.7: learned vs fixed obstacle avoidance on the complete arena (Fig. 22)."""
    fnd, p = paper["findings"], params(run)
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
                    "time (s)": F.fmt_rank_ci(F.ranked(e)),
                    "collisions": fmt_ci(*median_ci(e["collisions"]), digits=1),
                }
            )
    md = [
        "## Learned vs fixed obstacle avoidance on the complete arena (Fig. 22)\n",
        f"Trial 1 and trial {last} of each robot; success = the stop behaviour fired at the candle; medians with a "
        f"{CI_TEXT}, unfinished trials ranked last.\n",
        md_table(pd.DataFrame(rows)),
        trial_table(eps, "learn"),
    ]
    lr = eps[eps["learn"] != "none"]
    findings = _keep(F.navigation_succeeds(eps, fnd))
    if learning is not None and len(learning):
        names = reward_curves(
            F.learner_rows(learning, "avoid"),
            "home",
            out,
            "navigation",
            "Learned avoidance on the complete arena",
            run.provenance(),
        )
        md.append(_rewards_md(names, "learned avoid layer", p.iteration_s))
        md.append(F.why_navigation(eps, learning))
    baseline = eps[eps["learn"] == "none"]
    md.append(
        _common_figures(
            run,
            lr if len(lr) else eps,
            steps,
            "home",
            [x.name for x in p.avoid_actions],
            "q_final_avoid.npy",
            out,
            "Learned obstacle-avoidance Q-table (complete arena)",
            baseline if len(lr) else None,
        )
    )
    return "\n".join(md), findings, ""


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
    summary = ""
    if "none" in learn_modes or run.config.get("task") == "q_navigation":
        md, findings, summary = navigation_section(run, eps, learning, steps, out, paper)
    elif learning is None or learning.empty:
        md, findings = trial_table(eps, None), []
    elif learn_modes == {"search"}:
        md, findings, summary = search_section(run, eps, learning, steps, out, paper)
    else:
        md, findings, summary = avoid_section(run, eps, learning, steps, out, paper)
    md = f"Reproduced from {run.provenance()}.\n\n" + md
    return Section(title=title, markdown=md, assumptions=assumptions(run), findings=findings, summary=summary)
