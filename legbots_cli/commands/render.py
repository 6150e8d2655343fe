"""`legbots render RUN_DIR`: re-simulate one stored unit (same config and seed) and write an MP4 or GIF of it."""

from __future__ import annotations

from enum import StrEnum
from pathlib import Path
from typing import TYPE_CHECKING

import typer

from legbots_cli import console
from legbots_cli.commands.common import guarded
from legbots_cli.config.errors import ConfigError

if TYPE_CHECKING:  # the replay module imports the physics: only when a render runs
    from legbots_cli.render.replay import CameraMode


class Camera(StrEnum):
    """`--camera`: top (the whole arena, or above the robot) or follow."""

    top = "top"
    follow = "follow"


CAMERA: dict[Camera, CameraMode] = {Camera.top: "top", Camera.follow: "follow"}


@guarded
def render(
    run_dir: Path = typer.Argument(..., metavar="RUN_DIR", help="A run directory (runs/<experiment>/<run-id>)."),
    unit: str | None = typer.Option(None, "--unit", help="Unit id or index (default: the first unit)."),
    episode: int = typer.Option(
        1, "--episode", min=1, help="Which trial / walk of the unit (from 1; gait learning: 1 learned, 2 tripod)."
    ),
    out: Path | None = typer.Option(
        None,
        "--out",
        metavar="FILE",
        help="FILE.mp4 or FILE.gif (default: videos/<experiment>-<unit>-ep<N>.mp4, .gif without the video extra).",
    ),
    fps: float = typer.Option(10.0, "--fps", min=1.0, max=60.0, help="Frames per second of simulated time."),
    camera: Camera = typer.Option(
        Camera.top, "--camera", metavar="top|follow", help="top (the whole arena, or above the robot) or follow."
    ),
    width: int = typer.Option(480, "--width", min=64, max=1920, help="Frame width, px."),
    height: int = typer.Option(360, "--height", min=64, max=1080, help="Frame height, px."),
) -> None:
    """Replay a stored unit headless (PyBullet's software renderer) with an overlay of behaviour and time."""
    from legbots_cli.render.replay import Recorder, arena_size, differs_from_stored, load_unit, replay
    from legbots_cli.render.video import frames_in, mp4_available, write_video

    if out is not None and out.suffix.lower() not in (".mp4", ".gif"):
        raise ConfigError("the video must end in .mp4 or .gif", file=str(out), field="--out")
    if out is not None and out.suffix.lower() == ".mp4" and not mp4_available():
        raise ConfigError(
            "MP4 needs the video extra: pip install 'legbots[video]' (or write --out FILE.gif)", field="--out"
        )
    task, u = load_unit(run_dir, unit)
    if out is None:
        out = Path("videos") / f"{u.experiment}-{u.unit_id}-ep{episode}{'.mp4' if mp4_available() else '.gif'}"
    rec = Recorder(
        episode=episode,
        fps=fps,
        camera=CAMERA[camera],
        arena_size_m=arena_size(u.params),
        width=width,
        height=height,
        title=" ".join([u.experiment, u.unit_id, *(f"{k}={v}" for k, v in u.condition.items())]),
    )
    console.note(f"re-simulating unit {u.unit_id} of {run_dir} (task {task}) ...")
    result = replay(run_dir, task, u, rec)
    if not rec.frames:
        seen = sorted(rec.episodes_seen)
        raise ConfigError(
            f"the unit has no episode {episode}; it has {', '.join(map(str, seen)) or 'none'}", field="--episode"
        )
    bad = differs_from_stored(run_dir, u, result)
    if bad:
        console.error(f"the replay differs from the stored tables {', '.join(bad)} (code changed since the run?)")
    write_video(rec.frames, out, fps)
    console.note(f"{frames_in(out, len(rec.frames))} frames in the file, {len(rec.frames) / fps:.1f} s")
    console.out.print(str(out))
