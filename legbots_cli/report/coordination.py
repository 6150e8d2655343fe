"""Reporter of the reach-target task: Table 1, trajectory figures (Figs. 11-12), the Fig. 13 case, findings."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from legbots_cli.config.arena import Arena, load_arena
from legbots_cli.report import rank_tests as rt
from legbots_cli.report.base import Finding, RunData, Section
from legbots_cli.report.figures import draw_arena, save_png, stop_radius_m
from legbots_cli.report.paper import paper_values as _paper_values
from legbots_cli.report.stats import CI_TEXT, fmt_ci
from legbots_cli.report.stats import median_ci as median_interval
from legbots_cli.report.tables import md_table
from legbots_cli.report.verdicts import ALPHA, NOT_TESTABLE, Verdict, combine, two_sample
from legbots_cli.tasks.params.nxt import ReachTargetParams

COORDINATORS = ("subsumption", "motor_schema")
LABELS = {"subsumption": "Subsumption", "motor_schema": "Motor schema"}
HOME_COLOURS = ("tab:blue", "tab:orange", "tab:green", "tab:purple", "tab:brown")


def paper_values() -> dict[str, Any]:
    """The paper's values with provenance (legbots_cli/report/paper/coordination.yaml)."""
    return _paper_values("coordination")


def less_p(a: np.ndarray, b: np.ndarray) -> float:
    """One-sided Mann-Whitney U p-value for 'a tends to be smaller than b' (+inf allowed; NaN if too few)."""
    return rt.less(a, b).p_value


def _fmt(v: float, digits: int = 1) -> str:
    if math.isnan(v):
        return "n/a"
    if math.isinf(v):
        return "not reached"
    return f"{v:.{digits}f}"


def _secs(v: float) -> str:
    return _fmt(v) + ("" if math.isinf(v) or math.isnan(v) else " s")


def _fmt_ci(t: tuple[float, float, float], digits: int = 1) -> str:
    """Median [interval] with +inf as 'not reached' (report/stats.fmt_ci)."""
    return fmt_ci(*t, digits=digits)


def _times(g: pd.DataFrame) -> np.ndarray:
    """Time to target per replicate, +inf where the robot did not reach the candle before the timeout."""
    return np.where(g["success"].astype(bool), g["time_to_target_s"].astype(float), np.inf)


def _shown_replicate(eps: pd.DataFrame) -> int:
    return int(eps["replicate"].min())


def trajectory_figure(
    eps: pd.DataFrame, steps: pd.DataFrame, arena: Arena, path: Path, title: str, stop_radius: float, source: str
) -> int:
    """Top view per coordinator: all replicates faint, the lowest replicate bold; returns that replicate."""
    rep = _shown_replicate(eps)
    coords = [c for c in COORDINATORS if c in set(eps["coordinator"])]
    homes = [h for h in arena.homes if h in set(eps["home"])]
    fig, axes = plt.subplots(1, len(coords), figsize=(5.4 * len(coords), 5.4), squeeze=False)
    for ax, coord in zip(axes[0], coords, strict=False):
        draw_arena(ax, arena, stop_radius=stop_radius, homes=homes)
        for i, home in enumerate(homes):
            colour = HOME_COLOURS[i % len(HOME_COLOURS)]
            sel = eps[(eps["coordinator"] == coord) & (eps["home"] == home)].sort_values("replicate")
            n_ok = int(sel["success"].astype(bool).sum())
            for _, e in sel.iterrows():
                s = steps[steps["unit_id"] == e["unit_id"]].sort_values("time_s")
                bold = int(e["replicate"]) == rep
                ax.plot(
                    s["x_m"],
                    s["y_m"],
                    color=colour,
                    lw=1.8 if bold else 0.6,
                    alpha=1.0 if bold else 0.3,
                    label=(f"{home}: {n_ok}/{len(sel)} reached" + ("" if e["success"] else "; bold timed out"))
                    if bold
                    else None,
                )
                if bold and len(s):
                    ax.plot([s["x_m"].iloc[-1]], [s["y_m"].iloc[-1]], marker="x", color=colour, ms=8, mew=2)
        ax.set_title(f"{LABELS[coord]} (bold: replicate {rep})")
        ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.13), fontsize=7, ncol=2, framealpha=0.8)
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    save_png(fig, path, source=source)
    return rep


def _stop_radius(run: RunData, arena: Arena) -> float:
    resolved = run.config.get("resolved_params") or [run.config.get("params", {})]
    return stop_radius_m(arena, float(resolved[0].get("light_stop", 700.0)))


# --- findings: pure functions of the episodes table ---------------------------------------------------------------


def _by(eps: pd.DataFrame, col: str, coord: str, home: str | None = None) -> np.ndarray:
    g = eps[eps["coordinator"] == coord]
    if home is not None:
        g = g[g["home"] == home]
    return _times(g) if col == "time" else g[col].to_numpy(float)


def _paper_time(home: str, coord: str) -> float | None:
    v = paper_values()["table1"]["time_to_target_s"].get(home, {}).get(coord)
    return None if v is None else float(v)


def finding_motor_schema_faster(
    eps: pd.DataFrame, fnd: dict, homes: list[str], paper_arena: bool, paper_homes: bool = True
) -> Finding:
    """Table 1: motor schema reaches the candle sooner than subsumption from every home (MWU per home, both ways;
    power against Table 1's difference at that home, or the observed effect where the homes are not Table 1's)."""
    parts, verdicts, figs = [], [], []
    for h in homes:
        ms, sa = _by(eps, "time", "motor_schema", h), _by(eps, "time", "subsumption", h)
        p_ms = _paper_time(h, "motor_schema") if paper_homes else None
        p_sa = _paper_time(h, "subsumption") if paper_homes else None
        shift = None if p_ms is None or p_sa is None else p_sa - p_ms
        t, v = two_sample(
            rt.less,
            ms,
            sa,
            paper_shift=shift,
            paper_effect=f"Table 1's {shift:g} s at {h}" if shift is not None else "",
        )
        verdicts.append(v)
        m_ms, m_sa = median_interval(ms)[0], median_interval(sa)[0]
        parts.append(f"{h}: motor schema {_secs(m_ms)} vs subsumption {_secs(m_sa)} ({t.text()}; {v.text()})")
        figs.append(f"{h} {_fmt(m_ms, 0)} vs {_fmt(m_sa, 0)} s, p = {rt._p(t.p_value)}")
    for h in homes:  # one checkable sentence where the motor-schema robot mostly fails to arrive (issue 10)
        e = eps[(eps["home"] == h) & (eps["coordinator"] == "motor_schema")]
        cols = {"collisions", "final_distance_m", "path_length_m", "target_seen_frac"}
        if len(e) and e["success"].mean() < 0.5 and cols <= set(e):
            hits = e["collisions"].mean()
            touched = "without touching anything" if hits == 0 else f"with {hits:.1f} collisions on average"
            parts.append(
                f"motor schema from {h} reached the candle in {int(e['success'].sum())}/{len(e)} runs {touched}, "
                f"ending a median {e['final_distance_m'].median():.2f} m from it after "
                f"{e['path_length_m'].median():.1f} m of path, the candle in sight (a light sensor above the search "
                f"threshold) in a median {e['target_seen_frac'].median():.1%} of its control steps: with no goal "
                "vector it moves by its wander vector alone (gain-scaled, slower than the subsumption robot's "
                "wander), which the avoid vectors of the walls and obstacles turn away (see the trajectories)"
            )
    n = len(eps) // max(1, 2 * len(homes))
    return Finding.judged(
        fnd["motor_schema_faster"]["claim"],
        fnd["motor_schema_faster"]["source"],
        combine(verdicts) if paper_arena else Verdict(NOT_TESTABLE),
        "median time to target, held only if motor schema is significantly faster at every home, contradicted if "
        "it is significantly slower at any: " + "; ".join(parts) + ("" if paper_arena else " (not the paper's arena)"),
        figure="motor schema vs subsumption median time: " + "; ".join(figs) + f" (n = {n} vs {n} per home)",
    )


HOME2_DRAWN: str = (
    "not testable on a reconstruction: the text does not say where Table 1's position 2 is (Fig. 9 is missing), "
    "and this arena's home2 is simply the second home its seeded generator drew (tasks/nxt_arena_family.py), so "
    "which home is slowest is a property of the drawn layout, not a test of the claim (the multiverse varies the "
    "layout); the comparisons, for the record: "
)


def finding_home2_slowest(eps: pd.DataFrame, fnd: dict, homes: list[str], drawn_homes: bool = False) -> Finding:
    """Table 1: home 2 is the slowest start for both coordinators (MWU of home 2 against each other home, both ways;
    power against Table 1's differences)."""
    coords = [c for c in COORDINATORS if c in set(eps["coordinator"])]
    med = {(h, c): median_interval(_by(eps, "time", c, h))[0] for h in homes for c in coords}
    slowest = {c: max(homes, key=lambda h: med[(h, c)]) for c in coords}
    verdicts, parts = [], []
    for c in coords:
        t2 = _by(eps, "time", c, "home2")
        for h in homes:
            if h == "home2":
                continue
            p2, ph = _paper_time("home2", c), _paper_time(h, c)
            shift = None if p2 is None or ph is None else p2 - ph
            t, v = two_sample(
                rt.less,
                _by(eps, "time", c, h),
                t2,
                paper_shift=shift,
                paper_effect=f"Table 1's {shift:g} s" if shift is not None else "",
            )
            verdicts.append(v)
            parts.append(f"{LABELS[c]} {h} < home2: {t.text()}, {v.text()}")
    return Finding.judged(
        fnd["home2_slowest"]["claim"],
        fnd["home2_slowest"]["source"],
        Verdict(NOT_TESTABLE) if drawn_homes else combine(verdicts),
        (HOME2_DRAWN if drawn_homes else "")
        + "slowest median start: "
        + ", ".join(f"{LABELS[c]} {h}" for c, h in slowest.items())
        + "; home 2 against each other home (one-sided Mann-Whitney, times of the other home smaller): "
        + "; ".join(parts),
        figure="slowest median start: " + ", ".join(f"{LABELS[c]} {h}" for c, h in slowest.items()),
    )


def finding_lower(eps: pd.DataFrame, fnd: dict, key: str, col: str, what: str, unit: str, digits: int) -> Finding:
    """A claim that motor schema's `col` is lower than subsumption's (one-sided Mann-Whitney over all episodes, both
    ways; the paper gives no number, so power against the observed or a minimal effect)."""
    ms, sa = _by(eps, col, "motor_schema"), _by(eps, col, "subsumption")
    t, v = two_sample(rt.less, ms, sa, direction_ok=bool(np.median(ms) < np.median(sa)))
    return Finding.judged(
        fnd[key]["claim"],
        fnd[key]["source"],
        v,
        f"{what}, median [95 % interval]: motor schema {_fmt_ci(median_interval(ms), digits)} {unit}, "
        f"subsumption {_fmt_ci(median_interval(sa), digits)} {unit}; {t.text()} (and the reverse test)",
        figure=f"{what}: motor schema {_fmt_ci(median_interval(ms), digits)} vs subsumption "
        f"{_fmt_ci(median_interval(sa), digits)} {unit}; {t.short()}",
    )


def finding_leaves_target(eps: pd.DataFrame, fnd: dict) -> Finding:
    """Fig. 13: subsumption loses the candle longer than motor schema and succeeds no more often."""
    ms, sa = _by(eps, "target_lost_s", "motor_schema"), _by(eps, "target_lost_s", "subsumption")
    s_ms = float(eps.loc[eps["coordinator"] == "motor_schema", "success"].astype(bool).mean())
    s_sa = float(eps.loc[eps["coordinator"] == "subsumption", "success"].astype(bool).mean())
    t, v = two_sample(rt.less, ms, sa, direction_ok=s_sa <= s_ms)
    k = "tvo_subsumption_leaves_target"
    return Finding.judged(
        fnd[k]["claim"],
        fnd[k]["source"],
        v,
        f"candle lost after first sight: subsumption {_fmt_ci(median_interval(sa), 2)} s "
        f"({int((sa > 0).sum())}/{sa.size} episodes), motor schema {_fmt_ci(median_interval(ms), 2)} s "
        f"({int((ms > 0).sum())}/{ms.size} episodes), {t.text()} (held if p < {ALPHA} and subsumption "
        f"succeeds no more often, contradicted if the reverse test is significant); success: subsumption "
        f"{s_sa:.0%}, motor schema {s_ms:.0%}",
        figure=f"candle lost: subsumption {_fmt_ci(median_interval(sa), 2)} s vs motor schema "
        f"{_fmt_ci(median_interval(ms), 2)} s; {t.short()}",
    )


FIG9_FIG10: str = (
    "The text is inconsistent about the Table 1 arena: sec. 3.2 (001 lines 202-204) places the three home "
    "positions in Fig. 9, the complete arena ('some obstacles and one candle ... It has three different home "
    "positions'), while sec. 4.1 (line 224) says the Table 1 runs started from 'three different home positions "
    "(see Figure 10.)', the simple arena (one obstacle, one candle). Both figures are images missing from the text. "
    "experiments/table1_coordination.yaml takes the first reading (the complete arena, reconstructed from the text "
    "alone: legbots_cli/tasks/nxt_arena_family.py, with five more layouts complete_family_1..5 for the multiverse); "
    "experiments/table1_coordination_simple.yaml the second (the simple arena with its three homes, whose mapping "
    "to Table 1's positions 1-3 the text does not give, so per-home comparisons with the paper's times are not made "
    "there)."
)


def _passage_text(params: ReachTargetParams, arena: Arena) -> str:
    """The arena's passages against both robots' needed widths (tasks.nxt_passages: a grid analysis, no physics)."""
    from legbots_cli.tasks.nxt_passages import needed_width_m, passages, stop_distance_m

    parts = []
    for c in COORDINATORS:
        w = needed_width_m(params, c)
        rep = passages(arena, w, stop_distance_m(arena, params.light_stop))
        narrow = "; ".join(f"{a}-{b} {g:.2f} m" for a, b, g in rep.narrow) or "none"
        parts.append(
            f"{LABELS[c]} needs {w:.2f} m: gaps narrower {narrow}; candle unreachable from "
            f"{', '.join(rep.unreachable) or 'no home'}"
        )
        seen = ", ".join(f"{h} {'yes' if v else 'no'}" for h, v in rep.candle_visible.items())
    return (
        "Passages (tasks/nxt_passages.py, a 1 cm grid; needed width = robot width 0.14 m + twice the range at which "
        "the avoid behaviour stops the robot going on: motor schema where its avoid vector equals the wander gain, "
        "subsumption its reversing range): " + "; ".join(parts) + f". Flame in a straight line of sight from: {seen}."
    )


def _wander_text(p: ReachTargetParams) -> str:
    """The motor-schema wander contribution of this run (issue 30: subsumption's own wander; noise a variant)."""
    if p.wander == "noise":
        return (
            "- a labelled variant, NOT the paper's (it never mentions noise) - Arkin's (1989) noise schema as the "
            f"wander contribution: a vector of gain {p.gain_wander} in a world-frame direction drawn "
            f"uniformly over 0-360 deg and held {p.noise_persistence_s} s before the next draw."
        )
    return (
        "the subsumption robot's own wander as a vector (001 line 88: one set of behaviours for both "
        "architectures; line 119: 'similar with Subsumption Architecture, except the way to mix'; line 129: "
        f"'Compute wandering behavior contribution'): length {p.gain_wander}, direction the heading error at "
        "which the steering above commands the wander's own random turn, so wander alone turns both robots alike "
        f"and the motor-schema robot wanders at cruise x {p.gain_wander} x cos(phi) forward (the same "
        "seeded turn sequence; the gain is ours, the paper gives none; alternative: `wander: noise`, Arkin's noise "
        "schema)."
    )


def _assumptions(run: RunData, arena: Arena) -> list[str]:
    """Every value the paper does not give, as used by this run (from its resolved parameters)."""
    p = run.params(ReachTargetParams)
    return [
        FIG9_FIG10,
        _passage_text(p, arena),
        f"Arena `{arena.name}` is a reconstruction (the paper's figure is an image): {arena.description}; "
        f"{arena.size_x_m} m x {arena.size_y_m} m, walls {arena.wall_height_m} m, "
        f"{len(arena.boxes)} boxes and {len(arena.cylinders)} cylinders, homes "
        + ", ".join(f"{n} ({h.x_m}, {h.y_m}, {h.heading_rad:.2f} rad)" for n, h in arena.homes.items())
        + ".",
        f"Candle: body radius {arena.candle.radius_m} m, height {arena.candle.height_m} m, flame "
        f"{arena.candle.flame_above_m} m above it; {arena.candle.light_at_1m} light counts on axis at 1 m; ambient "
        f"light {arena.ambient_light} counts (NXT raw scale 0-1024). The candle is also an ultrasonic target.",
        "NXT robot (robots/nxt/nxt.urdf): 56 mm wheels, 0.12 m track, rear ball caster modelled as a frictionless "
        "sphere, 0.63 kg total; motor 170 rpm no-load (17.8 rad/s, a wheel command of 1), velocity control "
        "limited to 0.3 N*m (60 % of the 0.5 N*m stall torque).",
        "Sensor mounts: ultrasonic at 0.10 m height, +/-20 deg outwards; light sensors at 0.04 m, +/-30 deg outwards.",
        f"Ultrasonic model: {p.us_rays} horizontal rays over a {math.degrees(p.us_cone_rad):.0f} "
        f"deg cone, nearest echo in whole cm, 255 = no echo, Gaussian noise {p.us_noise_cm} cm; no echo from "
        f"a surface nearer than {p.us_min_range_cm} cm (NXT 9846 minimum range), read by the robot as 0 cm "
        "when the echo was near just before or the front touches a solid.",
        f"Light model: ambient + I1 cos(theta)^{p.light_cos_power} / d^2, zero candle term when a ray to the "
        f"flame is blocked, Gaussian noise {p.light_noise} counts, clipped to 1023.",
        f"Thresholds: obstacle near < {p.us_near_cm} cm (avoid fully active and reversing at "
        f"{p.us_very_near_cm} cm); candle near > {p.light_near} counts (search target); "
        f"candle very near >= {p.light_stop} counts (stop = success, about 0.3 m from the flame).",
        f"Motor vectors (fractions of the top wheel speed 0.50 m/s): cruise {p.cruise_speed} for search "
        f"and wander; avoid forward {p.avoid_speed} and turn {p.avoid_turn}; search turn "
        f"{p.seek_turn_gain} at full left/right imbalance; wander turn uniform in +/-"
        f"{p.wander_turn_max}, redrawn every {p.wander_period_s} s.",
        f"Motor schema (Arkin 1987): planar vectors summed, then steered along (forward = cruise x min(|V|, 1) x "
        f"cos(phi), turn = {p.schema_turn_gain} x phi / 90 deg); gains avoid {p.gain_avoid} (zero "
        "beyond the near range, rising linearly to the very-near range, unbounded and dominant inside it), search "
        f"{p.gain_seek} towards the light bearing, and " + _wander_text(p) + " The released stop schema "
        "brakes the sum.",
        f"Timing: physics step {p.dt_s:.5f} s, control period {p.control_period_s} s, "
        f"timeout {p.timeout_s} s, start-pose jitter {p.pose_jitter_xy_m} m / "
        f"{p.pose_jitter_yaw_rad} rad (std).",
        f"Smoothness: mean absolute yaw rate over control steps; a sharp turn is an onset of a yaw rate above "
        f"{p.sharp_turn_rad_s} rad/s. Clearance is capped at 0.5 m. Collisions are contact onsets with "
        "walls or obstacles (the candle excluded).",
    ]


def _table1(
    run: RunData, eps: pd.DataFrame, steps: pd.DataFrame | None, arena: Arena, out: Path
) -> tuple[str, list[Finding], str]:
    paper = paper_values()
    t1 = paper["table1"]
    fnd = paper["findings"]
    is_paper_arena = arena.name == "complete" or arena.name.startswith("complete_") or arena.name == "simple"
    paper_homes = arena.name != "simple"  # line 224's reading (Fig. 10): its homes are not Table 1's positions 1-3
    homes = [h for h in arena.homes if h in set(eps["home"])]
    coords = [c for c in COORDINATORS if c in set(eps["coordinator"])]
    rows: list[dict[str, Any]] = []
    short: dict[str, dict[str, str]] = {}
    for home in homes:
        for coord in coords:
            g = eps[(eps["home"] == home) & (eps["coordinator"] == coord)]
            if g.empty:
                continue
            t = median_interval(_times(g))
            pv = t1["time_to_target_s"].get(home, {}).get(coord) if is_paper_arena and paper_homes else None
            ok = f"{int(g['success'].sum())}/{len(g)}"
            short.setdefault(home, {"home": home})
            short[home][f"paper {LABELS[coord]} (s)"] = "n/a" if pv is None else f"{pv}"
            short[home][f"ours {LABELS[coord]} (s)"] = f"{_fmt_ci(t)} ({ok} reached)"
            rows.append(
                {
                    "home": home,
                    "coordinator": LABELS[coord],
                    "paper time (s)": "n/a" if pv is None else f"{pv}",
                    "time to target (s), median [95 % interval]": _fmt_ci(t),
                    "success": ok,
                    "mean speed (m/s)": _fmt_ci(median_interval(g["mean_speed_m_s"].to_numpy()), 3),
                    "mean abs turn rate (rad/s)": _fmt_ci(median_interval(g["mean_abs_turn_rate_rad_s"].to_numpy()), 2),
                    "sharp turns": _fmt_ci(median_interval(g["sharp_turns"].to_numpy()), 0),
                    "path (m)": _fmt_ci(median_interval(g["path_length_m"].to_numpy()), 2),
                    "candle lost (s)": _fmt_ci(median_interval(g["target_lost_s"].to_numpy()), 1),
                    "collisions (mean)": f"{g['collisions'].mean():.1f}",
                    "min clearance (m)": _fmt_ci(median_interval(g["min_clearance_m"].to_numpy()), 3),
                }
            )
    md = [
        "## Table 1 - time to reach the target\n",
        f"Arena `{arena.name}`; {len(eps)} episodes. Time to target: median over replicates with a {CI_TEXT}; "
        "an episode that timed out counts as *not reached* (+infinity), so a median of *not reached* means at "
        f"least half the replicates failed. Paper values: {t1['source']} ({t1['note']}).\n",
        md_table(pd.DataFrame(rows)),
    ]
    findings: list[Finding] = []
    if len(coords) == 2:
        findings.append(finding_motor_schema_faster(eps, fnd, homes, is_paper_arena, paper_homes))
        if is_paper_arena and paper_homes and "home2" in homes:
            findings.append(finding_home2_slowest(eps, fnd, homes, drawn_homes=arena.name.startswith("complete")))
        findings.append(
            finding_lower(
                eps, fnd, "subsumption_moves_faster", "mean_speed_m_s", "mean speed over all episodes", "m/s", 3
            )
        )
        f = finding_lower(
            eps, fnd, "subsumption_sharper", "mean_abs_turn_rate_rad_s", "mean absolute turn rate", "rad/s", 2
        )
        per_m = {
            c: eps.loc[eps["coordinator"] == c, "sharp_turns"].sum()
            / max(eps.loc[eps["coordinator"] == c, "path_length_m"].sum(), 1e-9)
            for c in coords
        }
        findings.append(
            Finding(
                f.claim,
                f.source,
                f.held,
                f.evidence + "; sharp turns per metre: " + "; ".join(f"{LABELS[c]} {per_m[c]:.1f}" for c in coords),
                f.verdict,
                f.figure,
            )
        )
    summary = (
        f"**Table 1** ({run.manifest.get('replicates')} replicates): time to reach the candle, median "
        f"[95 % interval] (s); paper values from {t1['source']}.\n\n" + md_table(pd.DataFrame(short.values()))
    )
    if steps is not None and len(steps):
        rep = trajectory_figure(
            eps,
            steps,
            arena,
            out / "trajectories.png",
            "Trajectories (Figs. 11-12 style): squares = homes, x = end of the episode, dotted = stop radius",
            _stop_radius(run, arena),
            run.provenance(),
        )
        md.append(
            "## Trajectories (Figs. 11 and 12)\n\n"
            f"One path per home and coordinator in bold (replicate {rep} of each condition); the other "
            "replicates faint; the legend gives each home's reached count over all replicates. The dotted "
            "circle is the stop radius (the light reading reaches the stop threshold there). A path ending "
            "away from the candle timed out.\n\n![trajectories](trajectories.png)\n"
        )
        summary += "\n![Table 1 trajectories](trajectories.png)\n"
    return "\n".join(md), findings, summary


def _target_vs_obstacle(
    run: RunData, eps: pd.DataFrame, steps: pd.DataFrame | None, arena: Arena, out: Path
) -> tuple[str, list[Finding], str]:
    fnd = paper_values()["findings"]
    coords = [c for c in COORDINATORS if c in set(eps["coordinator"])]
    rows = []
    for c in coords:
        g = eps[eps["coordinator"] == c]
        rows.append(
            {
                "coordinator": LABELS[c],
                "success": f"{int(g['success'].sum())}/{len(g)}",
                "time to target (s)": _fmt_ci(median_interval(_times(g))),
                "candle in sight (fraction of steps)": _fmt_ci(median_interval(g["target_seen_frac"]), 2),
                "candle lost after first sight (s)": _fmt_ci(median_interval(g["target_lost_s"]), 2),
                "episodes that lost it": f"{int((g['target_lost_s'] > 0).sum())}/{len(g)}",
                "mean speed (m/s)": _fmt_ci(median_interval(g["mean_speed_m_s"]), 3),
                "collisions (mean)": f"{g['collisions'].mean():.1f}",
                "min clearance (m)": _fmt_ci(median_interval(g["min_clearance_m"]), 3),
            }
        )
    md = [
        "## Target versus obstacle (Fig. 13)\n",
        f"Arena `{arena.name}`; {len(eps)} episodes; timeout {_timeout(run)} s. "
        "'Candle in sight' is the fraction of control steps in which a light sensor read above the "
        "search-target threshold; 'candle lost' is the time, after the first sighting, with no light sensor "
        f"above it. Medians with a {CI_TEXT}.\n",
        md_table(pd.DataFrame(rows)),
    ]
    findings: list[Finding] = []
    if len(coords) == 2:
        findings.append(finding_leaves_target(eps, fnd))
        findings.append(finding_lower(eps, fnd, "tvo_motor_schema_slower", "mean_speed_m_s", "mean speed", "m/s", 3))
    if steps is not None and len(steps):
        rep = trajectory_figure(
            eps,
            steps,
            arena,
            out / "target_vs_obstacle.png",
            "Target versus obstacle (Fig. 13 style): x = end of the episode, dotted = stop radius",
            _stop_radius(run, arena),
            run.provenance(),
        )
        md.append(
            "## Trajectories (Fig. 13)\n\n"
            f"Bold: replicate {rep} of each coordinator; faint: the other replicates.\n\n"
            "![target versus obstacle](target_vs_obstacle.png)\n"
        )
    return "\n".join(md), findings, ""


def _timeout(run: RunData) -> str:
    resolved = run.config.get("resolved_params") or [run.config.get("params", {})]
    t = resolved[0].get("timeout_s")
    return "n/a" if t is None else f"{float(t):g}"


def build(run: RunData, out: Path) -> Section:
    """Write the figures into `out` and return the Markdown section, findings and assumptions."""
    out.mkdir(parents=True, exist_ok=True)
    params = run.config.get("params", {}) or {}
    grid = run.config.get("grid", {}) or {}
    arena_name = grid["arena"][0] if "arena" in grid else params.get("arena", "complete")
    arena = load_arena(arena_name)
    title = run.config.get("title") or run.experiment
    if not run.has_table("episodes"):
        return Section(title=title, markdown="_This run wrote no episodes table._\n")
    eps = run.table("episodes")
    steps = run.table("steps") if run.has_table("steps") else None
    if arena.name == "target_vs_obstacle":
        md, findings, summary = _target_vs_obstacle(run, eps, steps, arena, out)
    else:
        md, findings, summary = _table1(run, eps, steps, arena, out)
    md = f"Reproduced from {run.provenance()}.\n\n" + md
    return Section(title=title, markdown=md, assumptions=_assumptions(run, arena), findings=findings, summary=summary)
