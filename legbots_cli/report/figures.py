"""Shared figure helpers for reporters: PNG saving with provenance metadata, and the top view of an arena."""

from __future__ import annotations

import math
from pathlib import Path

import matplotlib.pyplot as plt
from matplotlib.patches import Circle, Polygon, Rectangle

from legbots_cli.config.arena import Arena

DPI: int = 110


def save_png(fig: plt.Figure, path: Path, *, source: str = "", description: str = "", dpi: int = DPI) -> str:
    """Save `fig` as PNG with Title/Source/Description text chunks and no software version (diffs cleanly)."""
    meta = {"Software": None, "Title": path.stem}
    if source:
        meta["Source"] = source
    if description:
        meta["Description"] = description
    fig.savefig(path, dpi=dpi, metadata=meta)
    plt.close(fig)
    return path.name


def stop_radius_m(arena: Arena, light_stop: float, sensor_height_m: float = 0.04) -> float:
    """Horizontal distance to the flame at which an on-axis light sensor reads `light_stop` (noise-free model
    ambient + I1 / d^2 of sim/sensors.py); NaN if the candle never gets that bright."""
    excess = light_stop - arena.ambient_light
    if excess <= 0:
        return math.nan
    d = math.sqrt(arena.candle.light_at_1m / excess)
    dz = arena.candle.height_m + arena.candle.flame_above_m - sensor_height_m
    return math.sqrt(max(d * d - dz * dz, 0.0))


def draw_arena(
    ax: plt.Axes,
    arena: Arena,
    *,
    stop_radius: float | None = None,
    finish_line_m: float | None = None,
    homes: list[str] | None = None,
    candle: bool = True,
) -> None:
    """Walls, obstacles, candle (unless `candle` is False: an arena run without its light) and homes; optionally the
    stop radius around the candle (dotted circle) and the goal line `finish_line_m` ahead of each home along its
    heading (dash-dot)."""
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
    if candle:
        ax.add_patch(Circle((k.x_m, k.y_m), max(k.radius_m, 0.03), fc="gold", ec="darkorange", lw=1.5, zorder=5))
        ax.annotate("candle", (k.x_m, k.y_m), xytext=(4, 6), textcoords="offset points", fontsize=8)
    if candle and stop_radius is not None and math.isfinite(stop_radius):
        ax.add_patch(
            Circle(
                (k.x_m, k.y_m),
                stop_radius,
                fill=False,
                ls=":",
                lw=1.2,
                ec="darkorange",
                zorder=4,
                label=f"stop radius {stop_radius:.2f} m",
            )
        )
    shown = [h for h in arena.homes if homes is None or h in homes]
    for name in shown:
        h = arena.homes[name]
        ax.plot([h.x_m], [h.y_m], marker="s", ms=7, mfc="white", mec="black", zorder=6)
        ax.annotate(name, (h.x_m, h.y_m), xytext=(5, -11), textcoords="offset points", fontsize=8)
        if finish_line_m is not None:
            cx = h.x_m + finish_line_m * math.cos(h.heading_rad)
            cy = h.y_m + finish_line_m * math.sin(h.heading_rad)
            nx, ny = -math.sin(h.heading_rad), math.cos(h.heading_rad)
            half = 0.4
            ax.plot(
                [cx - half * nx, cx + half * nx],
                [cy - half * ny, cy + half * ny],
                color="tab:green",
                ls="-.",
                lw=1.4,
                zorder=4,
                label=f"finish line ({finish_line_m:g} m ahead)",
            )
    ax.set_xlim(-0.05, arena.size_x_m + 0.05)
    ax.set_ylim(-0.05, arena.size_y_m + 0.05)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
