"""Reporter of hexapod_walk runs: Table 5.1 reproduced with the fitted geometry, gait joint plots (Figs. 3.8-3.9),
gait diagrams from simulated foot contacts, eq. (1.1) speed table, measured speeds against the formula."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from legbots_cli.report import rank_tests as rt
from legbots_cli.report.base import Finding, RunData, Section
from legbots_cli.report.figures import save_png
from legbots_cli.report.paper import paper_values as _paper_values
from legbots_cli.report.stats import fmt_ci, median_ci
from legbots_cli.report.tables import md_table
from legbots_cli.report.verdicts import combine, exact, interval, two_sample
from legbots_cli.robots.hexapod.fit_table51 import FIT_FILE, load_fit, residual_table
from legbots_cli.robots.hexapod.geometry import load_geometry
from legbots_cli.robots.hexapod.kinematics import leg_fk, leg_to_world
from legbots_cli.tasks.params.hexapod import HexapodWalkParams

SEED: str = "003_0efb416e21d204ad.txt"
TABLE51_TOL_RAD: float = 1e-3  # the bar for "reproduced"
SPEED_TOL: float = 0.15  # measured speed within 15 % of eq. (1.1) counts as agreeing
JOINT_NAMES: tuple[str, str, str] = ("coxa θi1", "femur θi2", "tibia θi3")


def paper_values() -> dict[str, Any]:
    """The thesis values of this topic (report/paper/hexapod.yaml)."""
    return _paper_values("hexapod")


_md_table = md_table


# ---- Table 5.1 ----------------------------------------------------------------------------------------------------
def table51_section() -> tuple[str, Finding, list[str]]:
    """Markdown of the fitted geometry and Table 5.1 beside the thesis, and its finding."""
    geom = load_geometry()
    res = load_fit()  # stored by `python -m legbots_cli.robots.hexapod.fit_table51 --write`; no fit here
    committed = {**geom.legs.model_dump(), **geom.stance.model_dump()}
    dims = pd.DataFrame(
        [
            {"dimension": k, "fitted (m)": f"{v:.5f}", "robot geometry.yaml (m)": f"{committed[k]:.4f}"}
            for k, v in res.values.items()
        ]
        + [
            {
                "dimension": "height_m (stance height, scale)",
                "fitted (m)": "fixed",
                "robot geometry.yaml (m)": f"{geom.stance.height_m:.4f}",
            }
        ]
    )
    df = residual_table(geom)
    wide = []
    for joint, g in df.groupby("joint", sort=False):
        row = {"joint": joint}
        for _, r in g.iterrows():
            row[f"{r.state}: thesis"] = f"{r.paper_rad:.4f}"
            row[f"{r.state}: ours"] = f"{r.reproduced_rad:.4f}"
            row[f"{r.state}: residual"] = f"{r.residual_rad:+.1e}"
        wide.append(row)
    worst = float(df.residual_rad.abs().max())
    md = [
        "## Table 5.1: leg-state joint angles from the thesis's IK with one fitted geometry\n",
        f"The thesis's IK (eqs. 3.14-3.20) was fitted (stored fit `{FIT_FILE.name}`; scipy least squares, "
        f"{res.n_starts} seeded starts) to all 54 entries; angles fix only ratios, so the stance height sets the "
        f"scale. Fit: max abs residual {res.max_abs_residual_rad:.1e} rad, rms {res.rms_residual_rad:.1e} rad; "
        f"{res.n_converged} of the {res.n_starts} starts reach < 1e-4 rad and all of them agree within "
        f"{res.converged_spread_m * 1000:.3f} mm (no second geometry was found). "
        "The robot uses the fit rounded to 0.1 mm:\n",
        _md_table(dims),
        f"\nWith the robot's geometry, max abs residual over the 54 entries is **{worst:.1e} rad** "
        "(the table prints 4 decimals, i.e. +-5e-5 rad). States: lifted = thesis 'state 1', front = 'state 2', "
        "back = 'state 3'; the extraction's second 'θ63' row is θ62.\n",
        _md_table(pd.DataFrame(wide)),
    ]
    finding = Finding.judged(
        claim="One leg geometry makes the thesis's IK give all 54 joint values of Table 5.1 (issue bar: < 1e-3 rad)",
        source=f"{SEED}, §5.2, Table 5.1",
        verdict=exact(worst < TABLE51_TOL_RAD),
        evidence=f"max abs residual {worst:.1e} rad with l0/l1/l2 = {geom.legs.coxa_m:.4f}/{geom.legs.femur_m:.4f}/"
        f"{geom.legs.tibia_m:.4f} m, step {geom.stance.step_length_m:.3f} m",
        figure=f"max abs residual {worst:.1e} rad over 54 entries",
    )
    assumptions = [
        f"Table 5.1 fixes only length ratios; the scale is set by a stance height of "
        f"{geom.stance.height_m:.3f} m (links then come out 2.5 / 7.4 / 11.4 cm)."
    ]
    return "\n".join(md), finding, assumptions


# ---- eq. (1.1) ------------------------------------------------------------------------------------------------------
def speed_formula_section(paper: dict[str, Any]) -> str:
    """Eq. (1.1) for n = 4, 6, 8 legs (beta = 3/n): printed formula, the text's reading, the thesis's numbers."""
    text_vals = paper["speed_eq_1_1"]["text_values_ls_per_t"]
    rows = []
    for n in (4, 6, 8):
        beta = 3.0 / n
        rows.append(
            {
                "legs n": n,
                "β = 3/n": f"{beta:.3f}",
                "printed V = Ls/(Tβ) [Ls/T]": f"{1 / beta:.2f}",
                "V = (Ls/T)(1-β)/β [Ls/T]": f"{(1 - beta) / beta:.2f}",
                "thesis text [Ls/T]": f"{text_vals[n]:.2f}",
            }
        )
    return (
        "## Speed of eq. (1.1)\n\n"
        "The printed formula and the printed numbers disagree: the numbers (0.33, 1, 1.6) follow "
        "V = (Ls/T)(1-β)/β, the formula gives 1.33, 2, 2.67 (and 1.6 for n = 8 is 1.67 rounded down).\n\n"
        + _md_table(pd.DataFrame(rows))
    )


# ---- figures ---------------------------------------------------------------------------------------------------------
def _representative(eps: pd.DataFrame, gait: str) -> pd.Series | None:
    """Healthy unit of a gait with the longest stroke and cycle (first replicate)."""
    g = eps[(eps.gait == gait) & (eps.fault == "none")]
    if g.empty:
        g = eps[eps.gait == gait]
    if g.empty:
        return None
    g = g.sort_values(["step_length_m", "period_s", "replicate"], ascending=[False, False, True])
    return g.iloc[0]


def joint_figure(steps: pd.DataFrame, ep: pd.Series, path: Path) -> None:
    """Figs. 3.8/3.9 analogue: per joint type, the IK targets of the six legs over one gait cycle (left) and the
    tracking error measured - target (right), the servo lag the plot is about."""
    T = float(ep.period_s)
    s = steps[(steps.unit_id == ep.unit_id) & (steps.time_s >= T - 1e-9) & (steps.time_s <= 2 * T + 1e-9)]
    if s.empty:
        s = steps[(steps.unit_id == ep.unit_id) & (steps.time_s <= T + 1e-9)]
    t = s.time_s.to_numpy() - float(s.time_s.iloc[0])
    fig, axes = plt.subplots(3, 2, figsize=(11, 7), sharex=True)
    colors = plt.cm.tab10(np.arange(6))
    for j in range(3):
        ax, ax_e = axes[j]
        worst = 0.0
        for leg in range(6):
            target = s[f"q{leg + 1}{j + 1}_target_rad"].to_numpy()
            meas = s[f"q{leg + 1}{j + 1}_rad"].to_numpy()
            ax.plot(t, target, color=colors[leg], lw=1.2, label=f"leg {leg + 1}")
            ax.plot(t, meas, color=colors[leg], lw=0.8, ls="--")
            err = meas - target
            worst = max(worst, float(np.abs(err).max()) if err.size else 0.0)
            ax_e.plot(t, err, color=colors[leg], lw=1.0)
        ax.set_ylabel(f"{JOINT_NAMES[j]} (rad)")
        ax_e.set_ylabel("measured - target (rad)")
        ax_e.axhline(0.0, color="0.5", lw=0.6)
        ax_e.set_title(f"{JOINT_NAMES[j]} tracking error, max |e| = {worst:.3f} rad", fontsize=8)
        ax.grid(alpha=0.3)
        ax_e.grid(alpha=0.3)
    axes[0][0].legend(ncol=6, fontsize=7, loc="upper center", bbox_to_anchor=(1.05, 1.35))
    for ax in axes[-1]:
        ax.set_xlabel("time in the cycle (s)")
    fig.suptitle(
        f"{ep.gait} gait, Ls = {ep.step_length_m:.2f} m, T = {T:g} s: IK targets (solid), measured "
        "(dashed); right: tracking error",
        fontsize=9,
        y=0.995,
    )
    fig.tight_layout()
    save_png(fig, path, source=f"unit {ep.unit_id}")


def gait_diagram(steps: pd.DataFrame, ep: pd.Series, path: Path) -> None:
    """Gait diagram from simulated contacts (the field's convention: black = stance, foot on the ground)."""
    s = steps[steps.unit_id == ep.unit_id]
    t = s.time_s.to_numpy()
    dt = float(np.median(np.diff(t))) if t.size > 1 else 0.05
    fig, ax = plt.subplots(figsize=(8, 2.6))
    for leg in range(6):
        on = s[f"contact_{leg + 1}"].to_numpy(dtype=bool)
        ax.broken_barh([(float(tt), dt) for tt in t[on]], (5 - leg - 0.4, 0.8), color="black")
    ax.set_yticks(range(6))
    ax.set_yticklabels([f"leg {6 - k}" for k in range(6)])
    ax.set_xlim(0, float(t[-1]) if t.size else 1)
    ax.set_xlabel("time (s)")
    ax.set_title(
        f"{ep.gait}: simulated foot contacts (black = stance / on the ground, white = swing), fault {ep.fault}",
        fontsize=9,
    )
    fig.tight_layout()
    save_png(fig, path, source=f"unit {ep.unit_id}")


def footprint_figure(steps: pd.DataFrame, ep: pd.Series, path: Path, n_snapshots: int = 6) -> None:
    """Figs. 3.8/3.9 (right) analogue: top view of one cycle, feet from the measured joints (FK), support polygons
    of the feet on the ground at evenly spaced instants."""
    geom = load_geometry()
    T = float(ep.period_s)
    s = steps[(steps.unit_id == ep.unit_id) & (steps.time_s >= T - 1e-9) & (steps.time_s <= 2 * T + 1e-9)]
    q = np.stack(
        [np.stack([s[f"q{leg + 1}{j + 1}_rad"].to_numpy() for j in range(3)], axis=-1) for leg in range(6)], axis=1
    )  # (N, 6, 3)
    pose = s[["x_m", "y_m", "z_m", "roll_rad", "pitch_rad", "yaw_rad"]].to_numpy()
    tips = leg_to_world(leg_fk(q, geom), pose, geom)
    contact = np.stack([s[f"contact_{leg + 1}"].to_numpy(dtype=bool) for leg in range(6)], axis=1)
    fig, ax = plt.subplots(figsize=(7, 4.5))
    colors = plt.cm.viridis(np.linspace(0, 0.9, n_snapshots))
    for c, k in zip(colors, np.linspace(0, len(s) - 1, n_snapshots).round().astype(int), strict=False):
        on = contact[k]
        pts = tips[k, on, :2]
        if len(pts) >= 3:
            ang = np.arctan2(pts[:, 1] - pts[:, 1].mean(), pts[:, 0] - pts[:, 0].mean())
            poly = pts[np.argsort(ang)]
            ax.fill(poly[:, 0], poly[:, 1], color=c, alpha=0.15)
            ax.plot(np.r_[poly[:, 0], poly[0, 0]], np.r_[poly[:, 1], poly[0, 1]], color=c, lw=1)
        ax.plot(tips[k, on, 0], tips[k, on, 1], "^", color=c, ms=6)
        ax.plot(tips[k, ~on, 0], tips[k, ~on, 1], "o", mfc="none", color=c, ms=5)
        ax.plot(s.com_x_m.iloc[k], s.com_y_m.iloc[k], "x", color=c, ms=7)
    ax.plot(s.x_m, s.y_m, "k-", lw=1, label="trunk path")
    for leg in range(6):
        ax.plot(tips[:, leg, 0], tips[:, leg, 1], "-", color="0.6", lw=0.6)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(
        f"{ep.gait}: one cycle from above; ▲ foot on the ground, ○ swinging, × COM, shaded = support polygon",
        fontsize=8,
    )
    ax.legend(fontsize=7, loc="lower right")
    fig.tight_layout()
    save_png(fig, path, source=f"unit {ep.unit_id}")


# ---- measured speeds -----------------------------------------------------------------------------------------------
def speed_table(eps: pd.DataFrame) -> pd.DataFrame:
    """Per condition: median [95 % CI] of the measures, beside the speed of eq. (1.1)."""
    rows = []
    for key, g in eps.groupby(["gait", "fault", "step_length_m", "period_s"], sort=True):
        gait, fault, L, T = key
        ratio = g.forward_speed_m_s / g.predicted_speed_printed_m_s
        rows.append(
            {
                "gait": gait,
                "fault": fault,
                "Ls (m)": f"{L:.2f}",
                "T (s)": f"{T:g}",
                "n": len(g),
                "V printed Ls/(Tβ) (m/s)": f"{g.predicted_speed_printed_m_s.iloc[0]:.4f}",
                "V text (Ls/T)(1-β)/β (m/s)": f"{g.predicted_speed_text_m_s.iloc[0]:.4f}",
                "measured V (m/s)": fmt_ci(*median_ci(g.forward_speed_m_s), digits=4),
                "measured / printed": fmt_ci(*median_ci(ratio), digits=2),
                "lateral drift (m)": fmt_ci(*median_ci(g.lateral_drift_m), digits=3),
                "max tilt (rad)": fmt_ci(*median_ci(g.max_tilt_rad), digits=3),
                "COM in support": fmt_ci(*median_ci(g.support_fraction), digits=3),
                "fell": int(g.fallen.sum()),
                "planned max joint rate (rad/s)": f"{g.planned_max_joint_speed_rad_s.iloc[0]:.2f}",
            }
        )
    return pd.DataFrame(rows)


def gait_findings(eps: pd.DataFrame, servo_speed: float) -> list[Finding]:
    """Tripod faster than wave; static stability; speeds against eq. (1.1) in both forms."""
    out: list[Finding] = []
    ok = eps[eps.fault == "none"]
    pairs, verdicts, n_pairs = [], [], []
    for (L, T), g in ok.groupby(["step_length_m", "period_s"], sort=True):
        tri, wav = g[g.gait == "tripod"], g[g.gait == "wave"]
        tv, wv = tri.forward_speed_m_s.to_numpy(float), wav.forward_speed_m_s.to_numpy(float)
        if len(tv) and len(wv):
            shift = float(tri.predicted_speed_printed_m_s.iloc[0] - wav.predicted_speed_printed_m_s.iloc[0])
            t, v = two_sample(
                rt.less,
                wv,
                tv,
                direction_ok=bool(np.median(tv) > np.median(wv)),
                paper_shift=shift,
                paper_effect=f"eq. (1.1)'s {shift:.3f} m/s",
            )
            verdicts.append(v)
            n_pairs.append(t.n)
            pairs.append(f"Ls {L:.2f}/T {T:g}: {np.median(tv):.3f} vs {np.median(wv):.3f} m/s ({t.text()}; {v.text()})")
    n_held = sum(v.label == "held" for v in verdicts)
    out.append(
        Finding.judged(
            claim="Tripod (β = 1/2) is faster than the wave gait, which moves one leg at a time",
            source=f"{SEED}, §1.3.3 and §3.3.1",
            verdict=combine(verdicts),
            evidence=(
                "tripod vs wave median speed, healthy, held if tripod is significantly faster in every (Ls, T), "
                "contradicted if significantly slower in any: " + "; ".join(pairs)
            )
            if pairs
            else "no healthy pairs",
            figure=f"tripod faster in {n_held} of {len(verdicts)} (Ls, T) at p < 0.05 (n = "
            + ", ".join(sorted(set(n_pairs)))
            + " each)",
        )
    )
    if len(ok):
        lo = float(ok.support_fraction.min())
        med = float(ok.support_fraction.median())
        out.append(
            Finding.judged(
                claim="Both gaits are statically stable: the CoM stays inside the support polygon",
                source=f"{SEED}, §1.3.1, §1.3.3",
                verdict=exact(lo >= 0.95),
                evidence=f"fraction of time the COM projection is inside the polygon of feet on the ground "
                f"(gap <= 1 mm), healthy units: median {med:.3f}, min {lo:.3f} (bar: every unit >= 0.95, a "
                "measurement of each unit; contradicted if any unit is below)",
                figure=f"COM inside the support polygon: min {lo:.3f} of the time over {len(ok)} units",
            )
        )
        r = ok.forward_speed_m_s / ok.predicted_speed_printed_m_s
        m, a, b = median_ci(r)
        per_gait = "; ".join(
            f"{g}: {np.median(v.forward_speed_m_s / v.predicted_speed_printed_m_s):.2f}"
            for g, v in ok.groupby("gait", sort=True)
        )
        lagging = int((ok.planned_max_joint_speed_rad_s > servo_speed).sum())
        out.append(
            Finding.judged(
                claim="Eq. (1.1) printed form V = Ls/(Tβ) predicts the walking speed",
                source=f"{SEED}, §1.3.2, eq. (1.1)",
                verdict=interval(r.to_numpy(float), within=(1.0 - SPEED_TOL, 1.0 + SPEED_TOL)),
                evidence=f"measured / predicted over {len(ok)} healthy units: median {m:.2f} [{a:.2f}, {b:.2f}] "
                f"(per gait {per_gait}; bar: the interval of the median within {SPEED_TOL:.0%} of 1, contradicted "
                f"if wholly outside); {lagging} of them plan joint rates above the servo's {servo_speed:.2f} rad/s",
                figure=f"measured / predicted {m:.2f} [{a:.2f}, {b:.2f}], n = {len(ok)}",
            )
        )
        r2 = ok.forward_speed_m_s / ok.predicted_speed_text_m_s
        m2, a2, b2 = median_ci(r2)
        out.append(
            Finding.judged(
                claim="The text's numbers V = (Ls/T)(1-β)/β (0.33 / 1 / 1.6 Ls/T) predict the walking speed",
                source=f"{SEED}, §1.3.2 (text after eq. 1.1)",
                verdict=interval(r2.to_numpy(float), within=(1.0 - SPEED_TOL, 1.0 + SPEED_TOL)),
                evidence=f"measured / predicted median {m2:.2f} [{a2:.2f}, {b2:.2f}]; with Ls the stroke relative to "
                "the trunk the stance-phase kinematics give Ls/(Tβ)",
                figure=f"measured / predicted {m2:.2f} [{a2:.2f}, {b2:.2f}], n = {len(ok)}",
            )
        )
    return out


def faulty_walk_md(eps: pd.DataFrame) -> str:
    """Walking with a faulty leg: measured, not a finding (the thesis treats a faulty leg only in learning, §5.5)."""
    bad = eps[eps.fault != "none"]
    if bad.empty:
        return ""
    parts = [
        f"- {g} / {f}: {np.median(v.forward_speed_m_s):.3f} m/s, drift {np.median(v.lateral_drift_m):+.3f} m, "
        f"yaw {np.median(v.yaw_change_rad):+.2f} rad, fell {int(v.fallen.sum())}/{len(v)} (medians)"
        for (g, f), v in bad.groupby(["gait", "fault"], sort=True)
    ]
    return (
        "### Walking with a faulty leg (measured; the thesis makes no gait-level claim, §5.5)\n\n"
        + "\n".join(parts)
        + "\n"
    )


def _assumptions(run: RunData) -> list[str]:
    g = load_geometry()
    p = run.params(HexapodWalkParams)
    return [
        f"Trunk corner radius {g.trunk.corner_radius_m:.3f} m, belly {abs(g.trunk.bottom_z_m):.3f} m below the "
        "coxa plane, masses: trunk "
        f"{g.trunk.mass_kg:.2f} kg, coxa/femur/tibia {g.links.coxa_mass_kg:.3f}/{g.links.femur_mass_kg:.3f}/"
        f"{g.links.tibia_mass_kg:.3f} kg (6 mm plexiglass + one 46 g servo per link); total {g.total_mass_kg:.2f} kg.",
        f"Servo = GWS 03T of §2.1: POSITION_CONTROL force {g.servo.torque_n_m} N·m, maxVelocity "
        f"{g.servo.speed_rad_s:.3f} rad/s; PyBullet position gain {g.servo.position_gain} (thesis silent).",
        "Joint limits: coxa ±90° about its mount, femur [-2.0, 1.1] rad, tibia [0, 3.1] rad (180° servos placed "
        "so that Table 5.1's lifted state fits).",
        f"Foot: rubber sphere r = {g.links.foot_radius_m * 1000:.0f} mm, friction {g.links.foot_friction} "
        "(x 1.0 of the plane); a foot is 'on the ground' when its gap is <= 1 mm.",
        "Swing (3.21)-(3.23): printed amplitudes end at 4 P'δt and 2h; used x = S(1 - cos πs)/2 (foot lands one "
        "stride S = V T ahead, zero velocity at both ends) and z = h(1 - cos 2πs)/2.",
        f"Swing height h = {p.swing_height_m} m; cycle times and step lengths as in the grid (thesis "
        "gives none); the robot plays the IK joint arrays open-loop (feed-forward, as §3.3.2) every 1/120 s.",
        "Trunk transform: the exact rigid transform L' = R^T (L - OO') - P_i with R = Rz Ry Rx (3.1); the printed "
        "expansion (3.6)-(3.8) rotates by (Rx Ry Rz)^T and subtracts OO' after rotating (same for a level trunk).",
        "FK z = -(l1 s2 + l2 s23) as DH table 3.1 gives; (3.13) prints +l2 s23, inconsistent with the IK.",
        "Wave order 4, 5, 6, 3, 2, 1 (Fig. 3.11), β = 5/6; tripod groups {1, 3, 5} / {2, 4, 6}, β = 1/2.",
        f"Replicates differ by a uniform start jitter of ±{p.jitter_xy_m} m, "
        f"±{p.jitter_yaw_rad} rad yaw and ±{p.jitter_q_rad} rad per joint; speed is "
        "measured along the initial heading over the whole walk.",
        "Faults: 'limp' = motor force 0 (only gearbox damping 0.005 N·m·s/rad); 'locked' = held at its angles at "
        "walk start with 10 N·m (a seized gearbox); which leg fails is not given by the thesis (leg 2 used).",
    ]


def build(run: RunData, out: Path) -> Section:
    """The hexapod report section (figures written into `out`)."""
    paper = paper_values()
    md: list[str] = [f"Data: {run.provenance()}.\n"]
    t51_md, t51_finding, t51_assume = table51_section()
    md.append(t51_md)
    md.append(speed_formula_section(paper))
    findings = [t51_finding]
    eps = run.table("episodes") if run.has_table("episodes") else pd.DataFrame()
    steps = run.table("steps") if run.has_table("steps") else None
    if len(eps):
        md.append("## Gaits in PyBullet\n")
        if steps is not None:
            for gait, fig_no in (("tripod", "3.8"), ("wave", "3.9")):
                ep = _representative(eps, gait)
                if ep is None:
                    continue
                jp, gp, fp = f"joints_{gait}.png", f"gait_diagram_{gait}.png", f"footprints_{gait}.png"
                joint_figure(steps, ep, out / jp)
                gait_diagram(steps, ep, out / gp)
                footprint_figure(steps, ep, out / fp)
                md.append(
                    f"### {gait.capitalize()} gait (cf. Fig. {fig_no})\n\n"
                    f"Unit `{ep.unit_id}` (Ls = {ep.step_length_m:.2f} m, T = {ep.period_s:g} s, replicate "
                    f"{ep.replicate}), second cycle.\n\n![{gait} joints]({jp})\n\n![{gait} footprints]({fp})\n\n"
                    f"![{gait} gait diagram]({gp})\n"
                )
        md.append(
            "### Measured speed, drift, tilt and stability (median [95 % interval] over replicates)\n\n"
            "V printed = Ls/(Tβ) is the trunk speed the IK plan commands (Ls = stroke of a foot relative "
            "to the trunk); rows whose planned joint rate exceeds the servo's "
            f"{load_geometry().servo.speed_rad_s:.2f} rad/s lag their plan.\n\n" + _md_table(speed_table(eps))
        )
        findings += gait_findings(eps, load_geometry().servo.speed_rad_s)
        md.append(faulty_walk_md(eps))
    summary = f"Table 5.1: {t51_finding.evidence}."
    if len(eps):
        st = speed_table(eps)
        summary += (
            "\n\nMeasured walking speed beside eq. (1.1) (median [95 % interval] over replicates):\n\n"
            + md_table(
                st[
                    [
                        "gait",
                        "fault",
                        "Ls (m)",
                        "T (s)",
                        "n",
                        "V printed Ls/(Tβ) (m/s)",
                        "measured V (m/s)",
                        "COM in support",
                        "fell",
                    ]
                ]
            )
        )
    return Section(
        title="SiWaReL hexapod: Table 5.1, tripod and wave gaits, eq. (1.1)",
        markdown="\n".join(md),
        assumptions=t51_assume + _assumptions(run),
        findings=findings,
        summary=summary,
    )
