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


def write_video(frames: list[np.ndarray], path: Path, fps: float) -> Path:
    """Write the frames to `path` (.mp4 or .gif) atomically (a temp file renamed into place)."""
    if not frames:
        raise ConfigError("no frames to write", file=str(path), field="--out")
    suffix = path.suffix.lower()
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.stem}.tmp{suffix}")
    if suffix == ".gif":
        from PIL import Image

        images = [Image.fromarray(f) for f in frames]
        images[0].save(tmp, save_all=True, append_images=images[1:], duration=round(1000.0 / fps), loop=0)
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
