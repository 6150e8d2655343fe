"""Text overlay of a video frame (PIL): what the robot is doing and the time, on a band below the camera image,
wrapped to the frame's width, so it never covers the arena and never runs off the frame."""

from __future__ import annotations

import numpy as np
from PIL import Image, ImageDraw, ImageFont

FONT_PX: int = 13  # overlay text height, px
LINE_PX: int = FONT_PX + 4  # line pitch, px
PAD_PX: int = 6  # margin around the text, px
LABEL_LINES: int = 2  # lines the band keeps for the changing label (behaviour and time)


def _font() -> ImageFont.ImageFont | ImageFont.FreeTypeFont:
    try:
        return ImageFont.load_default(size=FONT_PX)  # Pillow >= 10.1: a scalable built-in font
    except TypeError:
        return ImageFont.load_default()


def wrap(text: str, width_px: int) -> list[str]:
    """`text` broken at spaces (and, for a word wider than the frame, inside the word) into lines that fit
    `width_px` pixels with the band's margins."""
    font, room = _font(), max(1, width_px - 2 * PAD_PX)
    lines: list[str] = []
    cur = ""
    for word in text.split():
        trial = f"{cur} {word}" if cur else word
        if font.getlength(trial) <= room:
            cur = trial
            continue
        if cur:
            lines.append(cur)
        while font.getlength(word) > room:  # a single word wider than the frame: split it
            k = len(word)
            while k > 1 and font.getlength(word[:k]) > room:
                k -= 1
            lines.append(word[:k])
            word = word[k:]
        cur = word
    if cur:
        lines.append(cur)
    return lines


def band_height(title: str, width_px: int) -> int:
    """Height of the band for this title at this width: the title's wrapped lines plus LABEL_LINES."""
    return 2 * PAD_PX + LINE_PX * (len(wrap(title, width_px)) + LABEL_LINES)


def with_band(frame: np.ndarray, title: str, label: str, height_px: int) -> np.ndarray:
    """The camera frame with a dark band of `height_px` below it holding the title and the label (each wrapped to
    the width; the label cut to the band's LABEL_LINES); returns a new (H + height_px, W, 3) uint8 array."""
    h, w = frame.shape[:2]
    img = Image.new("RGB", (w, h + height_px), (24, 24, 24))
    img.paste(Image.fromarray(frame), (0, 0))
    draw = ImageDraw.Draw(img)
    font = _font()
    lines = wrap(title, w) + wrap(label, w)[:LABEL_LINES]
    for i, text in enumerate(lines):
        draw.text((PAD_PX, h + PAD_PX + i * LINE_PX), text, fill=(255, 255, 255), font=font)
    return np.asarray(img)


def overlay(frame: np.ndarray, lines: list[str]) -> np.ndarray:
    """The frame with `lines` written top-left on a dark translucent band (kept for callers that draw over the
    image, e.g. the --gui window's snapshots); every line wrapped to the frame's width."""
    img = Image.fromarray(frame).convert("RGBA")
    band = Image.new("RGBA", img.size, (0, 0, 0, 0))
    draw = ImageDraw.Draw(band)
    font = _font()
    shown = [part for line in lines for part in wrap(line, img.size[0])]
    draw.rectangle([0, 0, img.size[0], 6 + LINE_PX * len(shown)], fill=(0, 0, 0, 150))
    for i, text in enumerate(shown):
        draw.text((PAD_PX, 4 + i * LINE_PX), text, fill=(255, 255, 255, 255), font=font)
    return np.asarray(Image.alpha_composite(img, band).convert("RGB"))
