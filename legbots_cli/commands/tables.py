"""Rich tables that fit the terminal: lines break between whole words, the least needed columns left out and named."""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any, Literal

from rich.box import Box
from rich.markup import escape
from rich.table import Table

GAP: int = 2  # spaces between two columns (rich's padding (0, 1) without edges), characters


@dataclass(frozen=True)
class Col:
    """One column: its header, how its cells may break, and how readily it is left out."""

    name: str
    justify: Literal["left", "right"] = "left"
    wrap: bool = True  # cells may break at spaces (and after `breaks`); False: a cell is one unbreakable word
    breaks: str = ""  # characters a line may also break after, kept at the line's end ("/" for paths)
    drop: int = 0  # 0: always shown; otherwise left out when too narrow, the highest number first
    short: str = ""  # header shown when the column is narrower than `name`


def tokens(text: str, breaks: str = "") -> list[str]:
    """The unbreakable pieces of `text`: its words, each also cut after every character of `breaks`."""
    words = text.split()
    if not breaks:
        return words
    pattern = re.compile(f"[^{re.escape(breaks)}]*[{re.escape(breaks)}]|[^{re.escape(breaks)}]+")
    return [piece for w in words for piece in pattern.findall(w)]


def wrap(text: str, width: int, breaks: str = "") -> str:
    """`text` as lines of at most `width` characters, broken between words; a word longer than the line is broken
    after its `breaks` characters only (a piece longer than `width` keeps its own line: rich elides it, never
    splits it); existing line breaks are kept."""
    out: list[str] = []
    for para in text.split("\n"):
        line = ""
        for w in para.split():
            if line and len(line) + 1 + len(w) <= width:
                line += " " + w
                continue
            if line:
                out.append(line)
            line = ""
            for piece in tokens(w, breaks) if len(w) > width else [w]:
                if line and len(line) + len(piece) > width:
                    out.append(line)
                    line = ""
                line += piece
        out.append(line)
    return "\n".join(out)


def _header(col: Col, width: int) -> str:
    return col.short if col.short and width < len(col.name) else col.name


def _min_width(col: Col, cells: Sequence[str]) -> int:
    """The narrowest the column can be with every word (every whole cell, for a no-wrap column) and one header
    word (the short header, if any) on a line."""
    head = max((len(t) for t in tokens(col.short or col.name)), default=1)
    if not col.wrap:
        return max([head, *(len(c) for c in cells)])
    return max([head, *(len(t) for c in cells for t in tokens(c, col.breaks))])


def _natural_width(col: Col, cells: Sequence[str]) -> int:
    return max([len(col.name), *(len(line) for c in cells for line in c.split("\n"))])


def layout(cols: Sequence[Col], rows: Sequence[Sequence[str]], width: int, gap: int = GAP) -> dict[int, int]:
    """The columns shown (by index) and their widths in `width` characters: every column at its natural width
    when that fits; else each at its minimum (short headers), then the whole header names where they fit, then one
    character at a time to the column furthest from its natural width; the droppable columns are left out (the
    highest `drop` first) while the minima do not fit."""
    cells = [[str(r[i]) for r in rows] for i in range(len(cols))]
    lo = [_min_width(c, cells[i]) for i, c in enumerate(cols)]
    hi = [max(_natural_width(c, cells[i]), lo[i]) for i, c in enumerate(cols)]
    kept = list(range(len(cols)))

    def need(ws: list[int]) -> int:
        return sum(ws[i] for i in kept) + gap * max(len(kept) - 1, 0)

    while need(lo) > width and any(cols[i].drop for i in kept):
        kept.remove(max((i for i in kept if cols[i].drop), key=lambda i: (cols[i].drop, i)))
    if need(hi) <= width:
        return {i: hi[i] for i in kept}
    widths = {i: lo[i] for i in kept}
    room = width - need(lo)
    for i in kept:  # first the whole names of abbreviated headers
        grow = min(max(len(cols[i].name) - widths[i], 0), room) if cols[i].short else 0
        if grow == max(len(cols[i].name) - widths[i], 0):
            widths[i] += grow
            room -= grow
    while room > 0:  # one character at a time to the column furthest from its natural width
        short = max(kept, key=lambda i: (hi[i] - widths[i], -i))
        if hi[short] <= widths[short]:
            break
        widths[short] += 1
        room -= 1
    return widths


def fitted(
    cols: Sequence[Col], rows: Sequence[Sequence[str]], width: int, box: Box | None = None, **table_kwargs: Any
) -> tuple[Table, list[str]]:
    """A rich Table of `rows` laid out for `width` characters, and the names of the columns left out. Lines are
    broken here, between whole words; every column is no-wrap with an ellipsis, so rich never splits a word.
    `box` (e.g. rich.box.SIMPLE_HEAD, a rule under the header) is drawn without edges, its divider in the gap."""
    widths = layout(cols, rows, width)
    pad = (0, 1, 0, 0) if box else (0, 1)  # a box's divider is one character of the gap
    table = Table(box=box, show_edge=False, pad_edge=False, padding=pad, show_header=True, **table_kwargs)
    for i, w in widths.items():
        c = cols[i]
        header = escape(wrap(_header(c, w), w))
        table.add_column(header, justify=c.justify, width=w, no_wrap=True, overflow="ellipsis")
    for r in rows:  # text, not markup: a unit such as "[s]" is printed as it is
        table.add_row(
            *(escape(wrap(str(r[i]), w, cols[i].breaks) if cols[i].wrap else str(r[i])) for i, w in widths.items())
        )
    return table, [c.name for i, c in enumerate(cols) if i not in widths]


def left_out_line(names: list[str], width: int = 80) -> str:
    """The note under a table whose columns did not all fit, wrapped to `width` ('' when all did)."""
    text = f"not shown at this width: {', '.join(names)} (a wider terminal shows them)"
    return escape(wrap(text, width)) if names else ""
