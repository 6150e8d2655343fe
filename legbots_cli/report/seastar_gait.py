"""Reporter of seastar_walk runs: gait diagrams (stance black, swing white), foot-contact counts, speed and turn rate
against the command, a stability table, the paper's gait count N = (2k-1)! beside the gait used, assumptions."""

from __future__ import annotations

import re
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from legbots_cli.report.base import Finding, RunData, Section
from legbots_cli.report.figures import save_png
from legbots_cli.report.seastar_physics import kept_setting, physics_setting
from legbots_cli.report.stats import fmt_ci, median_ci
from legbots_cli.report.verdicts import CONTRADICTED, HELD, Verdict
from legbots_cli.robots.seastar.gait import (
    duty_factor,
    gait_count,
    max_speed_m_s,
    max_turn_rad_s,
    schedule,
)
from legbots_cli.robots.seastar.geometry import GEOMETRY_PATH, N_LEGS, load_geometry
from legbots_cli.tasks.params.seastar import SeastarWalkParams

SEED: str = "000_c9ea17c6a866ab49.txt"
MIN_FEET: int = 3  # the paper's stability rule: at least 3 feet on the ground at every time step
SPEED_BAR: float = 0.5  # a motion "works" when it reaches at least half the commanded speed or turn rate
ROTATIONS: tuple[str, ...] = ("rotate_left", "rotate_right")


def _md_table(df: pd.DataFrame) -> str:
    cols = [str(c) for c in df.columns]
    out = ["| " + " | ".join(cols) + " |", "|" + "---|" * len(cols)]
    for row in df.itertuples(index=False):
        out.append("| " + " | ".join(str(v) for v in row) + " |")
    return "\n".join(out) + "\n"


def geometry_assumptions(path: Path = GEOMETRY_PATH) -> list[str]:
    """Every `# assumption: ...` of the robot's geometry file, as 'section.key = value: why'."""
    out, section = [], ""
    for line in path.read_text(encoding="utf-8").splitlines():
        m = re.match(r"^(\w+):", line)
        if m:
            section = m.group(1)
        m = re.match(r"^\s+(\w+):\s*([^#]*?)\s*#\s*assumption:\s*(.*)$", line)
        if m:
            out.append(f"`{section}.{m.group(1)} = {m.group(2)}` — {m.group(3)}")
    return out


def _representative(eps: pd.DataFrame, motion: str) -> pd.Series:
    """The first replicate of a motion at its largest magnitude (the motion must be in eps)."""
    g = eps[eps.motion == motion]
    return g.sort_values(["magnitude", "replicate"], ascending=[False, True]).iloc[0]


def gait_diagram(
    steps: pd.DataFrame, eps: pd.DataFrame, names: tuple[str, ...], path: Path, cycles: float = 2.0
) -> list[str]:
    """Measured foot contacts of one unit per motion over its last `cycles` cycles: stance black, swing white."""
    motions = list(dict.fromkeys(eps.motion))
    fig, axes = plt.subplots(len(motions), 1, figsize=(8, 1.5 + 1.1 * len(motions)), squeeze=False)
    shown = []
    for ax, motion in zip(axes[:, 0], motions, strict=True):
        ep = _representative(eps, motion)
        s = steps[steps.unit_id == ep.unit_id]
        t = s.time_s.to_numpy()
        t0 = max(0.0, float(t[-1]) - cycles * float(ep.period_s))
        keep = t >= t0 - 1e-9
        tt = t[keep] - t0
        dt = float(np.median(np.diff(t))) if t.size > 1 else 1 / 60
        for i, name in enumerate(names):
            on = s[f"contact_{name}"].to_numpy(dtype=bool)[keep]
            y = len(names) - 1 - i
            ax.broken_barh([(0.0, float(tt[-1]) + dt)], (y - 0.4, 0.8), facecolor="white", edgecolor="0.5", lw=0.5)
            ax.broken_barh([(float(x), dt) for x in tt[on]], (y - 0.4, 0.8), color="black")
        ax.set_yticks(range(len(names)))
        ax.set_yticklabels(list(reversed(names)), fontsize=7)
        ax.set_xlim(0.0, float(tt[-1]) + dt)
        ax.set_title(f"{motion} (unit {ep.unit_id[:8]}, magnitude {ep.magnitude:g})", fontsize=8)
        shown.append(f"{motion}: unit `{ep.unit_id}`")
    axes[-1, 0].set_xlabel("time in the last two cycles (s)")
    fig.suptitle("Measured foot contacts: black = stance (foot on the ground), white = swing", fontsize=9)
    fig.tight_layout()
    save_png(fig, path)
    return shown


def schedule_figure(names: tuple[str, ...], path: Path) -> None:
    """The planned phase schedule of one cycle (stance black, swing white) with the planned stance count."""
    geom = load_geometry()
    phase = np.linspace(0.0, 1.0, 1201)[:-1]
    swing, _ = schedule(phase, geom)
    fig, (ax, bx) = plt.subplots(2, 1, figsize=(8, 3.4), sharex=True, gridspec_kw={"height_ratios": [3, 1]})
    d = float(phase[1] - phase[0])
    for i in range(len(names)):
        y = len(names) - 1 - i
        ax.broken_barh([(0.0, 1.0)], (y - 0.4, 0.8), facecolor="white", edgecolor="0.5", lw=0.5)
        ax.broken_barh([(float(x), d) for x in phase[~swing[:, i]]], (y - 0.4, 0.8), color="black")
    ax.set_yticks(range(len(names)))
    ax.set_yticklabels(list(reversed(names)), fontsize=7)
    ax.set_title(
        f"Planned ripple: swing {geom.gait.swing_fraction:.0%} of the cycle, order "
        f"{', '.join(geom.gait.swing_order)} (black = stance, white = swing)",
        fontsize=8,
    )
    bx.step(phase, (~swing).sum(axis=1), where="post", color="k", lw=1)
    bx.axhline(MIN_FEET, color="red", ls="--", lw=0.8)
    bx.set_ylim(2, N_LEGS + 0.5)
    bx.set_ylabel("stance", fontsize=7)
    bx.set_xlabel("phase of the cycle")
    bx.set_xlim(0, 1)
    fig.tight_layout()
    save_png(fig, path)


def contact_count_figure(steps: pd.DataFrame, eps: pd.DataFrame, path: Path) -> None:
    """Feet on the ground over time, one line per motion (representative unit), with the 3-feet rule."""
    fig, ax = plt.subplots(figsize=(8, 3))
    for motion in dict.fromkeys(eps.motion):
        ep = _representative(eps, motion)
        s = steps[steps.unit_id == ep.unit_id]
        ax.step(s.time_s, s.feet_on_ground, where="post", lw=0.9, label=motion)
    ax.axhline(MIN_FEET, color="red", ls="--", lw=1, label="paper: >= 3 feet")
    ax.set_ylim(0, N_LEGS + 0.5)
    ax.set_xlabel("time (s)")
    ax.set_ylabel("feet on the ground")
    ax.legend(fontsize=6, ncol=4, loc="lower right")
    ax.grid(alpha=0.3)
    fig.tight_layout()
    save_png(fig, path)


def command_figure(eps: pd.DataFrame, path: Path) -> None:
    """Measured against commanded: speed along the commanded direction (left), turn rate (right)."""
    fig, (a, b) = plt.subplots(1, 2, figsize=(9, 3.8))
    for motion, g in eps.groupby("motion", sort=True):
        a.plot(g.commanded_speed_m_s, g.speed_m_s, "o", ms=4, label=motion, alpha=0.8)
        b.plot(g.commanded_turn_rate_rad_s, g.turn_rate_rad_s, "o", ms=4, label=motion, alpha=0.8)
    for ax, top in ((a, max_speed_m_s(load_geometry())), (b, max_turn_rad_s(load_geometry()))):
        lim = np.array([-top * 1.1, top * 1.1]) if ax is b else np.array([0.0, top * 1.1])
        ax.plot(lim, lim, "k--", lw=0.8, label="measured = commanded")
        ax.grid(alpha=0.3)
    a.set_xlabel("commanded speed (m/s)")
    a.set_ylabel("measured speed along the command (m/s)")
    b.set_xlabel("commanded turn rate (rad/s)")
    b.set_ylabel("measured turn rate (rad/s)")
    a.legend(fontsize=6)
    fig.suptitle("Speed and turn rate against the command (steady cycles, every unit)", fontsize=9)
    fig.tight_layout()
    save_png(fig, path)


def motion_table(eps: pd.DataFrame) -> pd.DataFrame:
    """Per motion and magnitude: command, measured median [95 % CI], ratio, feet and stability, falls."""
    rows = []
    for (motion, mag), g in eps.groupby(["motion", "magnitude"], sort=True):
        rows.append(
            {
                "motion": motion,
                "magnitude": f"{mag:g}",
                "n": len(g),
                "commanded speed (m/s)": f"{g.commanded_speed_m_s.iloc[0]:.4f}",
                "measured speed (m/s)": fmt_ci(*median_ci(g.speed_m_s), digits=4),
                "speed ratio": fmt_ci(*median_ci(g.speed_ratio), digits=2) if g.speed_ratio.notna().all() else "-",
                "commanded turn (rad/s)": f"{g.commanded_turn_rate_rad_s.iloc[0]:.3f}",
                "measured turn (rad/s)": fmt_ci(*median_ci(g.turn_rate_rad_s), digits=3),
                "turn ratio": fmt_ci(*median_ci(g.turn_ratio), digits=2) if g.turn_ratio.notna().all() else "-",
                "min feet on ground": int(g.min_feet_on_ground.min()),
                "COM-in-support share": f"{g.com_in_support_share.min():.3f} (min)",
                "falls": f"{int(g.fallen.sum())}/{len(g)}",
                "servo-updates saturated": f"{g.servo_saturated_share.median():.3f}",
                "max tracking error (deg)": f"{np.rad2deg(g.max_tracking_error_rad.max()):.1f}",
            }
        )
    return pd.DataFrame(rows)


def _measured(held: bool) -> Verdict:
    """Verdict of a claim measured against a fixed bar on every walk (no sampling test): a walk below the bar
    contradicts it."""
    return Verdict(HELD if held else CONTRADICTED)


def findings(eps: pd.DataFrame) -> list[Finding]:
    """The paper's stability rule, static stability, and each motion done by the legs."""
    out = []
    fewest = int(eps.min_feet_on_ground.min())
    out.append(
        Finding(
            claim="At least 3 feet are on the ground at every time step (the paper's stability rule)",
            source=f"{SEED}, Introduction and 'Mechanical Design'",
            held=fewest >= MIN_FEET,
            evidence=f"fewest feet on the ground at any servo update of {len(eps)} walks: {fewest} (mean "
            f"{eps.mean_feet_on_ground.mean():.2f}); planned gait: {int(eps.planned_min_stance_feet.min())}",
            verdict=_measured(fewest >= MIN_FEET),
        )
    )
    share = float(eps.com_in_support_share.min())
    out.append(
        Finding(
            claim="With 3 contact points the robot is stable: the centre of mass stays inside the support polygon",
            source=f"{SEED}, 'Mechanical Design'",
            held=share >= 0.99 and not bool(eps.fallen.any()),
            evidence=f"lowest per-walk share of servo updates with the COM inside the polygon of the feet on the ground: "
            f"{share:.3f} (bar >= 0.99); falls {int(eps.fallen.sum())}/{len(eps)}",
            verdict=_measured(share >= 0.99 and not bool(eps.fallen.any())),
        )
    )
    parts, ok = [], True
    for motion, g in eps.groupby("motion", sort=True):
        ratio = g.turn_ratio if motion in ROTATIONS else g.speed_ratio
        med = float(np.median(ratio))
        ok = ok and med >= SPEED_BAR and not bool(g.fallen.any())
        parts.append(f"{motion} {med:.2f}")
    out.append(
        Finding(
            claim="The legs alone move the robot forward, backward, sideways ('shift') and round on the spot ('rotate')",
            source=f"{SEED}, 'Searching target' action list (rotate, shift-right, shift-left, backward)",
            held=ok,
            evidence="median measured / commanded speed (turn rate for rotations): "
            + "; ".join(parts)
            + f" (bar >= {SPEED_BAR}); no force, velocity or pose is ever applied to the body",
            verdict=_measured(ok),
        )
    )
    return out


def gait_count_table(swing_fraction: float, beta: float, order: tuple[str, ...]) -> pd.DataFrame:
    """The paper's gait count beside the gait used."""
    return pd.DataFrame(
        [
            {
                "legs k": 5,
                "paper: possible gaits N = (2k-1)!": gait_count(5),
                "gaits used here": 1,
                "gait": "five-leg ripple",
                "swing order": ", ".join(order),
                "swing share": f"{swing_fraction:.2f}",
                "duty factor β": f"{beta:.2f}",
                "legs in the air": "1-2, never neighbours",
                "planned feet down": "3-4",
            }
        ]
    )


def build(run: RunData, out: Path) -> Section:
    """The sea-star gait report section (figures written into `out`)."""
    geom = load_geometry()
    names = tuple(geom.legs.names)
    eps = run.table("episodes") if run.has_table("episodes") else pd.DataFrame()
    md = [f"Data: {run.provenance()}.\n"]
    beta = duty_factor(geom)
    md.append(
        "## The gait\n\n"
        f"The paper counts the possible gaits of a k-legged walker as N = (2k-1)!: for k = 5, "
        f"**N = 9! = {gait_count(5)}**. It names none; this reproduction uses **one**, a five-leg ripple: "
        f"each leg swings {geom.gait.swing_fraction:.0%} of a {geom.gait.period_s:g} s cycle (duty factor "
        f"β = {beta:.2f}), swings start 1/5 cycle apart in the order {', '.join(geom.gait.swing_order)}, so at "
        "most two legs are in the air and never two neighbours. Forward, backward, shift and rotate are the "
        "same phase schedule with different foot placements (the gait generator maps a body command "
        "(forward, lateral, turn) to foot trajectories; the IK to joint targets of 15 position servos). "
        f"A command of 1 is {max_speed_m_s(geom):.4f} m/s or {max_turn_rad_s(geom):.3f} rad/s planned.\n\n"
        "![planned gait schedule](gait_schedule.png)\n"
    )
    md.append(_md_table(gait_count_table(geom.gait.swing_fraction, beta, tuple(geom.gait.swing_order))))
    schedule_figure(names, out / "gait_schedule.png")
    findings_list: list[Finding] = []
    if len(eps):
        steps = run.table("steps") if run.has_table("steps") else None
        if steps is not None:
            shown = gait_diagram(steps, eps, names, out / "gait_diagram.png")
            contact_count_figure(steps, eps, out / "feet_on_ground.png")
            md.append(
                "## Gait diagram and foot contacts (measured in PyBullet)\n\n"
                "A foot is on the ground when its sphere is within 1 mm of the floor. Representative units: "
                + "; ".join(shown)
                + ".\n\n![gait diagram](gait_diagram.png)\n\n"
                "![feet on the ground](feet_on_ground.png)\n"
            )
        command_figure(eps, out / "speed_vs_command.png")
        md.append(
            "## Speed and turn rate against the command\n\n"
            "Measured over the steady cycles (the first cycle starts from standing), in the start frame; "
            "median [95 % bootstrap interval] over replicates. 'Saturated' is the median share of servo "
            "updates x joints at >= 99 % of the HS-422's 0.324 N·m stall torque; the tracking error is the "
            "largest gap between a joint and its set-point.\n\n![speed vs command](speed_vs_command.png)\n\n"
            + _md_table(motion_table(eps))
        )
        findings_list = findings(eps)
    p = run.params(SeastarWalkParams)
    assumptions = geometry_assumptions() + [
        (
            "Gait: the paper names none (only N = (2k-1)!); the ripple above, with the cosine swing of thesis 003 "
            "(3.21)-(3.23) and stance feet carried by the exact SE(2) flow of the commanded twist."
        ),
        (
            "Servos: PyBullet POSITION_CONTROL, force = HS-422 stall torque at 4.8 V, set-points slewed at the no-load "
            "speed, updated every 4 physics steps (60 Hz at 1/240 s; hobby-servo PWM is 50 Hz)."
        ),
        (
            f"Replicates differ by a start jitter of ±{p.jitter_xy_m} m and ±{p.jitter_yaw_rad} "
            "rad heading; flat floor, friction 0.9 x 1.0 (plane)."
        ),
        "A walk 'fell' when the body tilted beyond 45° or its belly came within 2 mm of the floor.",
        physics_setting(p.dt_s, p.solver_iterations, kept_setting()),
    ]
    return Section(
        title="Sea-star walking: ripple gait, >= 3 feet on the ground, speed vs command",
        markdown="\n".join(md),
        assumptions=assumptions,
        findings=findings_list,
    )
