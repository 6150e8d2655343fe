"""Reporter of the reach-target task: Table 1, trajectory figures (Figs. 11-12), the Fig. 13 case, findings."""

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
from matplotlib.patches import Circle, Polygon, Rectangle  # noqa: E402
from scipy.stats import mannwhitneyu  # noqa: E402

from legbots_cli.config.arena import Arena, load_arena  # noqa: E402
from legbots_cli.report.base import Finding, RunData, Section  # noqa: E402
from legbots_cli.report.stats import median_ci as median_interval  # noqa: E402

PAPER_FILE = Path(__file__).resolve().parent / "paper" / "coordination.yaml"
COORDINATORS = ("subsumption", "motor_schema")
LABELS = {"subsumption": "Subsumption", "motor_schema": "Motor schema"}
HOME_COLOURS = ("tab:blue", "tab:orange", "tab:green", "tab:purple", "tab:brown")
PNG_META = {"Software": None}  # no version string in the PNGs, so they diff cleanly
ALPHA: float = 0.05  # a directional claim holds when its one-sided Mann-Whitney p-value is below this


def paper_values() -> dict[str, Any]:
    """The paper's values with provenance (legbots_cli/report/paper/coordination.yaml)."""
    return yaml.safe_load(PAPER_FILE.read_text(encoding="utf-8"))


def less_p(a: np.ndarray, b: np.ndarray) -> float:
    """One-sided Mann-Whitney U p-value for 'a tends to be smaller than b' (+inf allowed; NaN if too few)."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    a, b = a[~np.isnan(a)], b[~np.isnan(b)]
    if a.size == 0 or b.size == 0:
        return math.nan
    both = np.concatenate([a, b])
    if np.all(both == both[0]):
        return 1.0
    big = np.nanmax(np.where(np.isinf(both), np.nan, both)) if np.isfinite(both).any() else 0.0
    a = np.where(np.isinf(a), big + 1.0, a)  # ranks only: "not reached" is slower than any reached time
    b = np.where(np.isinf(b), big + 1.0, b)
    return float(mannwhitneyu(a, b, alternative="less").pvalue)


def _motor_schema_less(eps: pd.DataFrame, col: str, coords: list[str]) -> tuple[dict, float]:
    """Per coordinator median [95 % CI] of `col`, and the one-sided p that motor schema's values are smaller."""
    by = {c: eps.loc[eps["coordinator"] == c, col].to_numpy() for c in ("motor_schema", "subsumption")}
    ci = {c: median_interval(eps.loc[eps["coordinator"] == c, col].to_numpy()) for c in coords}
    return ci, less_p(by["motor_schema"], by["subsumption"])


def _verdict(p: float) -> bool:
    return bool(np.isfinite(p) and p < ALPHA)


def _fmt(v: float, digits: int = 1) -> str:
    if math.isnan(v):
        return "n/a"
    if math.isinf(v):
        return "not reached"
    return f"{v:.{digits}f}"


def _secs(v: float) -> str:
    return _fmt(v) + ("" if math.isinf(v) or math.isnan(v) else " s")


def _fmt_ci(t: tuple[float, float, float], digits: int = 1) -> str:
    med, lo, hi = t
    if math.isnan(med):
        return "n/a"
    return f"{_fmt(med, digits)} [{_fmt(lo, digits)}, {_fmt(hi, digits)}]"


def _times(g: pd.DataFrame) -> np.ndarray:
    """Time to target per replicate, +inf where the robot did not reach the candle before the timeout."""
    return np.where(g["success"].astype(bool), g["time_to_target_s"].astype(float), np.inf)


def draw_arena(ax: plt.Axes, arena: Arena) -> None:
    ax.add_patch(Rectangle((0, 0), arena.size_x_m, arena.size_y_m, fill=False, lw=2.0, ec="black"))
    for b in arena.boxes:
        c, s = math.cos(b.yaw_rad), math.sin(b.yaw_rad)
        hx, hy = b.size_x_m / 2, b.size_y_m / 2
        corners = [
            (b.x_m + c * dx - s * dy, b.y_m + s * dx + c * dy)
            for dx, dy in ((-hx, -hy), (hx, -hy), (hx, hy), (-hx, hy))
        ]
        ax.add_patch(Polygon(corners, closed=True, fc="0.55", ec="0.3"))
    for cyl in arena.cylinders:
        ax.add_patch(Circle((cyl.x_m, cyl.y_m), cyl.radius_m, fc="0.55", ec="0.3"))
    k = arena.candle
    ax.add_patch(Circle((k.x_m, k.y_m), max(k.radius_m, 0.03), fc="gold", ec="darkorange", lw=1.5, zorder=5))
    ax.annotate("candle", (k.x_m, k.y_m), xytext=(4, 6), textcoords="offset points", fontsize=8)
    for name, h in arena.homes.items():
        ax.plot([h.x_m], [h.y_m], marker="s", ms=7, mfc="white", mec="black", zorder=6)
        ax.annotate(name, (h.x_m, h.y_m), xytext=(5, -11), textcoords="offset points", fontsize=8)
    ax.set_xlim(-0.05, arena.size_x_m + 0.05)
    ax.set_ylim(-0.05, arena.size_y_m + 0.05)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")


def _shown_replicate(eps: pd.DataFrame) -> int:
    return int(eps["replicate"].min())


def trajectory_figure(eps: pd.DataFrame, steps: pd.DataFrame, arena: Arena, path: Path, title: str) -> int:
    """Top view per coordinator: all replicates faint, the lowest replicate bold; returns that replicate."""
    rep = _shown_replicate(eps)
    coords = [c for c in COORDINATORS if c in set(eps["coordinator"])]
    homes = [h for h in arena.homes if h in set(eps["home"])]
    fig, axes = plt.subplots(1, len(coords), figsize=(5.2 * len(coords), 4.6), squeeze=False)
    for ax, coord in zip(axes[0], coords, strict=False):
        draw_arena(ax, arena)
        for i, home in enumerate(homes):
            colour = HOME_COLOURS[i % len(HOME_COLOURS)]
            sel = eps[(eps["coordinator"] == coord) & (eps["home"] == home)].sort_values("replicate")
            for _, e in sel.iterrows():
                s = steps[steps["unit_id"] == e["unit_id"]].sort_values("t_s")
                bold = int(e["replicate"]) == rep
                ax.plot(
                    s["x_m"],
                    s["y_m"],
                    color=colour,
                    lw=1.8 if bold else 0.6,
                    alpha=1.0 if bold else 0.25,
                    label=(f"{home}" + ("" if e["success"] else " (timeout)")) if bold else None,
                )
                if bold and len(s):
                    ax.plot([s["x_m"].iloc[-1]], [s["y_m"].iloc[-1]], marker="x", color=colour, ms=8, mew=2)
        ax.set_title(f"{LABELS[coord]} (bold: replicate {rep})")
        ax.legend(loc="lower center", fontsize=8, ncol=max(1, len(homes)), framealpha=0.8)
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110, metadata=PNG_META)
    plt.close(fig)
    return rep


def _assumptions(run: RunData, arena: Arena) -> list[str]:
    """Every value the paper does not give, as used by this run (from its resolved parameters)."""
    resolved = run.config.get("resolved_params") or [run.config.get("params", {})]
    p = resolved[0]

    def g(key: str, default: Any = "default") -> Any:
        return p.get(key, default)

    return [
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
        f"Ultrasonic model: {g('us_rays', 7)} horizontal rays over a {math.degrees(g('us_cone_rad', math.radians(30))):.0f} "
        f"deg cone, nearest echo in whole cm, 255 = no echo, Gaussian noise {g('us_noise_cm', 1.0)} cm; no echo from "
        f"a surface nearer than {g('us_min_range_cm', 6.0)} cm (NXT 9846 minimum range), read by the robot as 0 cm "
        "when the echo was near just before or the front touches a solid.",
        f"Light model: ambient + I1 cos(theta)^{g('light_cos_power', 1.0)} / d^2, zero candle term when a ray to the "
        f"flame is blocked, Gaussian noise {g('light_noise', 2.0)} counts, clipped to 1023.",
        f"Thresholds: obstacle near < {g('us_near_cm', 25.0)} cm (avoid fully active and reversing at "
        f"{g('us_very_near_cm', 10.0)} cm); candle near > {g('light_near', 230.0)} counts (search target); "
        f"candle very near >= {g('light_stop', 700.0)} counts (stop = success, about 0.3 m from the flame).",
        f"Motor vectors (fractions of the top wheel speed 0.50 m/s): cruise {g('cruise_speed', 0.5)} for search "
        f"and wander; avoid forward {g('avoid_speed', 0.2)} and turn {g('avoid_turn', 0.4)}; search turn "
        f"{g('seek_turn_gain', 0.4)} at full left/right imbalance; wander turn uniform in +/-"
        f"{g('wander_turn_max', 0.2)}, redrawn every {g('wander_period_s', 1.0)} s.",
        f"Motor schema (Arkin 1987): planar vectors summed, then steered along (forward = cruise x min(|V|, 1) x "
        f"cos(phi), turn = {g('schema_turn_gain', 0.4)} x phi / 90 deg); gains avoid {g('gain_avoid', 1.0)} (zero "
        "beyond the near range, rising linearly to the very-near range, unbounded and dominant inside it), search "
        f"{g('gain_seek', 0.7)} towards the light bearing, wander {g('gain_wander', 0.3)} along its random turn "
        "(search + wander = 1 so free-space cruise equals subsumption's); the released stop schema brakes the sum.",
        f"Timing: physics step {g('dt_s', 1 / 240):.5f} s, control period {g('control_period_s', 0.05)} s, "
        f"timeout {g('timeout_s', 120.0)} s, start-pose jitter {g('pose_jitter_xy_m', 0.01)} m / "
        f"{g('pose_jitter_yaw_rad', 0.035)} rad (std).",
        f"Smoothness: mean absolute yaw rate over control steps; a sharp turn is an onset of a yaw rate above "
        f"{g('sharp_turn_rad_s', 2.0)} rad/s. Clearance is capped at 0.5 m. Collisions are contact onsets with "
        "walls or obstacles (the candle excluded).",
    ]


def _table1(
    run: RunData, eps: pd.DataFrame, steps: pd.DataFrame | None, arena: Arena, out: Path
) -> tuple[str, list[Finding]]:
    paper = paper_values()
    t1 = paper["table1"]
    fnd = paper["findings"]
    is_paper_arena = arena.name == "complete"
    homes = [h for h in arena.homes if h in set(eps["home"])]
    coords = [c for c in COORDINATORS if c in set(eps["coordinator"])]
    rows, med = [], {}
    for home in homes:
        for coord in coords:
            g = eps[(eps["home"] == home) & (eps["coordinator"] == coord)]
            if g.empty:
                continue
            t = median_interval(_times(g))
            med[(home, coord)] = t[0]
            pv = t1["time_to_target_s"].get(home, {}).get(coord) if is_paper_arena else None
            rows.append(
                {
                    "home": home,
                    "coordinator": LABELS[coord],
                    "paper time (s)": "n/a" if pv is None else f"{pv}",
                    "time to target (s), median [95 % CI]": _fmt_ci(t),
                    "success": f"{int(g['success'].sum())}/{len(g)}",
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
        f"Arena `{arena.name}`; {len(eps)} episodes. Time to target: median over replicates with a 95 % "
        "percentile-bootstrap interval of the median; an episode that timed out counts as *not reached* "
        "(+infinity), so a median of *not reached* means at least half the replicates failed. "
        f"Paper values: {t1['source']} ({t1['note']}).\n",
        pd.DataFrame(rows).to_markdown(index=False) + "\n",
    ]

    findings: list[Finding] = []
    if len(coords) == 2:
        per_home = []
        for h in homes:
            ms_t = _times(eps[(eps["home"] == h) & (eps["coordinator"] == "motor_schema")])
            sa_t = _times(eps[(eps["home"] == h) & (eps["coordinator"] == "subsumption")])
            per_home.append(
                (h, med.get((h, "motor_schema"), math.nan), med.get((h, "subsumption"), math.nan), less_p(ms_t, sa_t))
            )
        ok = all(_verdict(p) for *_, p in per_home)
        ev = "; ".join(
            f"{h}: motor schema {_secs(m)} vs subsumption {_secs(s)} (p = {p:.3f})" for h, m, s, p in per_home
        )
        for h in homes:  # one checkable sentence where the motor-schema robot mostly fails to arrive
            e = eps[(eps["home"] == h) & (eps["coordinator"] == "motor_schema")]
            if len(e) and e["success"].mean() < 0.5:
                ev += (
                    f". Motor schema from {h} reached the candle in {int(e['success'].sum())}/{len(e)} runs without "
                    f"touching anything ({e['collisions'].mean():.1f} collisions), ending a median "
                    f"{e['final_distance_m'].median():.2f} m from it after {e['path_length_m'].median():.1f} m of path: "
                    "it circles near its home (see the trajectories), where the avoid vectors of the walls and boxes around it "
                    "cancel the wander vector"
                )
        findings.append(
            Finding(
                fnd["motor_schema_faster"]["claim"],
                fnd["motor_schema_faster"]["source"],
                ok if is_paper_arena else None,
                f"median time to target (held only if motor schema is faster at every home "
                f"with one-sided Mann-Whitney p < {ALPHA}): " + ev,
            )
        )
        if is_paper_arena and "home2" in homes:
            slowest = {c: max(homes, key=lambda h: med.get((h, c), -math.inf)) for c in coords}
            findings.append(
                Finding(
                    fnd["home2_slowest"]["claim"],
                    fnd["home2_slowest"]["source"],
                    all(v == "home2" for v in slowest.values()),
                    "slowest median start (medians only): " + ", ".join(f"{LABELS[c]} {h}" for c, h in slowest.items()),
                )
            )
        sp, p_sp = _motor_schema_less(eps, "mean_speed_m_s", coords)
        findings.append(
            Finding(
                fnd["subsumption_moves_faster"]["claim"],
                fnd["subsumption_moves_faster"]["source"],
                _verdict(p_sp),
                "mean speed over all episodes, median [95 % CI]: "
                + "; ".join(f"{LABELS[c]} {_fmt_ci(sp[c], 3)} m/s" for c in coords)
                + f"; one-sided Mann-Whitney p = {p_sp:.3f}",
            )
        )
        tr, p_tr = _motor_schema_less(eps, "mean_abs_turn_rate_rad_s", coords)
        per_m = {
            c: eps.loc[eps["coordinator"] == c, "sharp_turns"].sum()
            / max(eps.loc[eps["coordinator"] == c, "path_length_m"].sum(), 1e-9)
            for c in coords
        }
        findings.append(
            Finding(
                fnd["subsumption_sharper"]["claim"],
                fnd["subsumption_sharper"]["source"],
                _verdict(p_tr),
                "mean absolute turn rate, median [95 % CI]: "
                + "; ".join(f"{LABELS[c]} {_fmt_ci(tr[c], 2)} rad/s" for c in coords)
                + f" (one-sided Mann-Whitney p = {p_tr:.3f}); sharp turns per metre: "
                + "; ".join(f"{LABELS[c]} {per_m[c]:.1f}" for c in coords),
            )
        )
    if steps is not None and len(steps):
        rep = trajectory_figure(
            eps,
            steps,
            arena,
            out / "trajectories.png",
            "Trajectories (Figs. 11-12 style): squares = homes, x = end of the episode",
        )
        md.append(
            "## Trajectories (Figs. 11 and 12)\n\n"
            f"One path per home and coordinator in bold (replicate {rep} of each condition); the other "
            "replicates faint. A path ending away from the candle timed out.\n\n"
            "![trajectories](trajectories.png)\n"
        )
    return "\n".join(md), findings


def _target_vs_obstacle(
    run: RunData, eps: pd.DataFrame, steps: pd.DataFrame | None, arena: Arena, out: Path
) -> tuple[str, list[Finding]]:
    fnd = paper_values()["findings"]
    coords = [c for c in COORDINATORS if c in set(eps["coordinator"])]
    stats: dict[str, dict[str, Any]] = {}
    rows = []
    for c in coords:
        g = eps[eps["coordinator"] == c]
        st = {
            "success": g["success"].astype(bool).mean(),
            "n": len(g),
            "time": median_interval(_times(g)),
            "seen": median_interval(g["target_seen_frac"].to_numpy()),
            "lost": median_interval(g["target_lost_s"].to_numpy()),
            "n_lost": int((g["target_lost_s"] > 0).sum()),
            "speed": median_interval(g["mean_speed_m_s"].to_numpy()),
            "coll": g["collisions"].mean(),
            "clear": median_interval(g["min_clearance_m"].to_numpy()),
        }
        stats[c] = st
        rows.append(
            {
                "coordinator": LABELS[c],
                "success": f"{int(g['success'].sum())}/{len(g)}",
                "time to target (s)": _fmt_ci(st["time"]),
                "candle in sight (fraction of steps)": _fmt_ci(st["seen"], 2),
                "candle lost after first sight (s)": _fmt_ci(st["lost"], 2),
                "episodes that lost it": f"{st['n_lost']}/{len(g)}",
                "mean speed (m/s)": _fmt_ci(st["speed"], 3),
                "collisions (mean)": f"{st['coll']:.1f}",
                "min clearance (m)": _fmt_ci(st["clear"], 3),
            }
        )
    md = [
        "## Target versus obstacle (Fig. 13)\n",
        f"Arena `{arena.name}`; {len(eps)} episodes; timeout {_timeout(run)} s. "
        "'Candle in sight' is the fraction of control steps in which a light sensor read above the "
        "search-target threshold; 'candle lost' is the time, after the first sighting, with no light sensor "
        "above it. Medians with 95 % bootstrap intervals.\n",
        pd.DataFrame(rows).to_markdown(index=False) + "\n",
    ]
    findings: list[Finding] = []
    if len(coords) == 2:
        sa, ms = stats["subsumption"], stats["motor_schema"]
        p_lost = less_p(
            eps.loc[eps["coordinator"] == "motor_schema", "target_lost_s"].to_numpy(),
            eps.loc[eps["coordinator"] == "subsumption", "target_lost_s"].to_numpy(),
        )
        held = bool(_verdict(p_lost) and sa["success"] <= ms["success"])
        findings.append(
            Finding(
                fnd["tvo_subsumption_leaves_target"]["claim"],
                fnd["tvo_subsumption_leaves_target"]["source"],
                held,
                f"candle lost after first sight: subsumption {_fmt_ci(sa['lost'], 2)} s "
                f"({sa['n_lost']}/{sa['n']} episodes), motor schema {_fmt_ci(ms['lost'], 2)} s "
                f"({ms['n_lost']}/{ms['n']} episodes), one-sided Mann-Whitney p = {p_lost:.3f} "
                f"(held if p < {ALPHA} and subsumption succeeds no more often); success: subsumption {sa['success']:.0%}, motor schema "
                f"{ms['success']:.0%}; collisions (mean): subsumption {sa['coll']:.1f}, motor "
                f"schema {ms['coll']:.1f}",
            )
        )
        p_v = less_p(
            eps.loc[eps["coordinator"] == "motor_schema", "mean_speed_m_s"].to_numpy(),
            eps.loc[eps["coordinator"] == "subsumption", "mean_speed_m_s"].to_numpy(),
        )
        findings.append(
            Finding(
                fnd["tvo_motor_schema_slower"]["claim"],
                fnd["tvo_motor_schema_slower"]["source"],
                _verdict(p_v),
                f"mean speed: motor schema {_fmt_ci(ms['speed'], 3)} m/s, subsumption "
                f"{_fmt_ci(sa['speed'], 3)} m/s (one-sided Mann-Whitney p = {p_v:.3f})",
            )
        )
    if steps is not None and len(steps):
        rep = trajectory_figure(
            eps,
            steps,
            arena,
            out / "target_vs_obstacle.png",
            "Target versus obstacle (Fig. 13 style): x = end of the episode",
        )
        md.append(
            "## Trajectories (Fig. 13)\n\n"
            f"Bold: replicate {rep} of each coordinator; faint: the other replicates.\n\n"
            "![target versus obstacle](target_vs_obstacle.png)\n"
        )
    return "\n".join(md), findings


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
        md, findings = _target_vs_obstacle(run, eps, steps, arena, out)
    else:
        md, findings = _table1(run, eps, steps, arena, out)
    md = f"Reproduced from {run.provenance()}.\n\n" + md
    return Section(title=title, markdown=md, assumptions=_assumptions(run, arena), findings=findings)
