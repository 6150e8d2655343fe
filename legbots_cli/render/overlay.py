"""Text overlay on a video frame (PIL): what the robot is doing and the time, on a translucent band."""

from __future__ import annotations

import numpy as np
from PIL import Image, ImageDraw, ImageFont

FONT_PX: int = 13  # overlay text height, px


def _font() -> ImageFont.ImageFont | ImageFont.FreeTypeFont:
    try:
        return ImageFont.load_default(size=FONT_PX)  # Pillow >= 10.1: a scalable built-in font
    except TypeError:
        return ImageFont.load_default()


def overlay(frame: np.ndarray, lines: list[str]) -> np.ndarray:
    """The frame with `lines` written top-left on a dark translucent band; returns a new (H, W, 3) uint8 array."""
    img = Image.fromarray(frame).convert("RGBA")
    band = Image.new("RGBA", img.size, (0, 0, 0, 0))
    draw = ImageDraw.Draw(band)
    font = _font()
    line_h = FONT_PX + 4
    draw.rectangle([0, 0, img.size[0], 6 + line_h * len(lines)], fill=(0, 0, 0, 150))
    for i, text in enumerate(lines):
        draw.text((6, 4 + i * line_h), text, fill=(255, 255, 255, 255), font=font)
    return np.asarray(Image.alpha_composite(img, band).convert("RGB"))
