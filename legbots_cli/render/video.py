"""Write frames as MP4 (imageio + imageio-ffmpeg, the `video` extra) or GIF (Pillow, no extra)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from legbots_cli.config.errors import ConfigError


def mp4_available() -> bool:
    """Whether imageio and its ffmpeg plugin are installed (`pip install 'legbots[video]'`)."""
    try:
        import imageio.v2  # noqa: F401
        import imageio_ffmpeg  # type: ignore[import-untyped]  # noqa: F401
    except ImportError:
        return False
    return True


def frames_in(path: Path, written: int) -> int:
    """How many frames the file at `path` holds: a GIF's own count (its writer merges identical consecutive
    frames into one longer frame), else `written`."""
    if path.suffix.lower() != ".gif":
        return written
    from PIL import Image

    with Image.open(path) as im:
        return int(getattr(im, "n_frames", 1))


def _runs(frames: list[np.ndarray]) -> list[tuple[np.ndarray, int]]:
    """Consecutive identical frames as (frame, count) runs."""
    out: list[tuple[np.ndarray, int]] = []
    for f in frames:
        if out and np.array_equal(out[-1][0], f):
            out[-1] = (out[-1][0], out[-1][1] + 1)
        else:
            out.append((f, 1))
    return out


def write_video(frames: list[np.ndarray], path: Path, fps: float) -> Path:
    """Write the frames to `path` (.mp4 or .gif) atomically (a temp file renamed into place); a GIF holds each
    run of identical frames once, shown for the run's duration (playback time unchanged)."""
    if not frames:
        raise ConfigError("no frames to write", file=str(path), field="--out")
    suffix = path.suffix.lower()
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.stem}.tmp{suffix}")
    if suffix == ".gif":
        from PIL import Image

        runs = _runs(frames)
        images = [Image.fromarray(f) for f, _ in runs]
        durations = [round(1000.0 * n / fps) for _, n in runs]
        images[0].save(tmp, save_all=True, append_images=images[1:], duration=durations, loop=0)
    elif suffix == ".mp4":
        if not mp4_available():
            raise ConfigError(
                "MP4 needs the video extra: pip install 'legbots[video]' (or write --out FILE.gif)", field="--out"
            )
        import imageio.v2 as imageio

        with imageio.get_writer(
            tmp, fps=fps, codec="libx264", quality=7, macro_block_size=8, ffmpeg_log_level="error"
        ) as w:
            for f in frames:
                w.append_data(f)  # type: ignore[attr-defined]
    else:
        raise ConfigError(f"unknown video format {suffix!r}; use .mp4 or .gif", file=str(path), field="--out")
    tmp.replace(path)
    return path
