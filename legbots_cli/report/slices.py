"""Reports keep every condition: a run split by the grid knobs its experiment file does not have (`--set k=[a, b]`,
a quick-profile grid), the reporter's section built once per slice and merged, the knobs as condition columns."""

from __future__ import annotations

import itertools
import json
import re
from collections.abc import Callable
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path
from typing import Any

import pandas as pd
import yaml

from legbots_cli.report.base import Finding, Section
from legbots_cli.results.run import RunData

Build = Callable[[RunData, Path], Section]


def file_grid_keys(run: RunData) -> list[str]:
    """The grid knobs of the run's saved experiment file (experiment.yaml), as filed."""
    saved = run.path / "experiment.yaml"
    if not saved.is_file():
        return list(run.config.get("grid") or {})
    doc = yaml.safe_load(saved.read_text(encoding="utf-8")) or {}
    grid = doc.get("grid") if isinstance(doc, dict) else None
    return [str(k) for k in grid] if isinstance(grid, dict) else []


def added_knobs(run: RunData) -> list[str]:
    """The run's grid knobs that its file's grid does not have, in grid order."""
    own = set(file_grid_keys(run))
    return [k for k in (run.config.get("grid") or {}) if k not in own]


def _text(v: Any) -> str:
    return v if isinstance(v, str) else json.dumps(v)


@dataclass(frozen=True)
class Slice:
    """One combination of the added knobs' values."""

    values: dict[str, Any]

    def label(self) -> str:
        """'timeout_s = 30, light_stop = 700'."""
        return ", ".join(f"{k} = {_text(v)}" for k, v in self.values.items())

    def folder(self) -> str:
        """A folder name for the slice's figures: 'timeout_s-30_light_stop-700'."""
        raw = "_".join(f"{k}-{_text(v)}" for k, v in self.values.items())
        return re.sub(r"[^A-Za-z0-9_.\-]+", "-", raw).strip("-") or "slice"


def slices_of(run: RunData, knobs: list[str]) -> list[Slice]:
    """Every combination of the knobs' grid values, grid order."""
    grid = run.config.get("grid") or {}
    return [Slice(dict(zip(knobs, combo, strict=True))) for combo in itertools.product(*(grid[k] for k in knobs))]


def _matches(cond: dict[str, Any], values: dict[str, Any]) -> bool:
    return all(_text(cond.get(k)) == _text(v) for k, v in values.items())


@dataclass
class SliceRun(RunData):
    """A run seen through one slice: its units, tables, grid and resolved parameters restricted to the slice."""

    parent: RunData = field(kw_only=True)  # required, by keyword (RunData.path comes first)
    values: dict[str, Any] = field(default_factory=dict)

    @cached_property
    def manifest(self) -> dict[str, Any]:
        m = dict(self.parent.manifest)
        m["units"] = [u for u in m.get("units", []) if _matches(u.get("condition", {}), self.values)]
        m["n_units"] = len(m["units"])
        return m

    @cached_property
    def config(self) -> dict[str, Any]:
        c = dict(self.parent.config)
        grid = dict(c.get("grid") or {})
        keys = list(grid)
        conds = [dict(zip(keys, combo, strict=True)) for combo in itertools.product(*grid.values())]
        resolved = c.get("resolved_params")
        if isinstance(resolved, list) and len(resolved) == len(conds):
            c["resolved_params"] = [p for p, cond in zip(resolved, conds, strict=True) if _matches(cond, self.values)]
        c["grid"] = {k: ([self.values[k]] if k in self.values else v) for k, v in grid.items()}
        return c

    @cached_property
    def _unit_ids(self) -> set[str]:
        return {str(u["unit_id"]) for u in self.manifest["units"]}

    def table(self, name: str) -> pd.DataFrame:
        df = self.parent.table(name)
        if "unit_id" not in df.columns:
            return df
        return df[df["unit_id"].astype(str).isin(self._unit_ids)].reset_index(drop=True)


def slice_run(run: RunData, s: Slice) -> SliceRun:
    return SliceRun(path=run.path, parent=run, values=s.values)


_IMG = re.compile(r"(!\[[^\]]*\]\()([^)/:]+\.(?:png|gif|svg))\)")
_LINK = re.compile(r"(\]\()([^)/:#]+\.(?:png|gif|svg|csv|md))\)")


def with_columns(md: str, s: Slice) -> str:
    """Every Markdown table of `md` with the slice's knobs as its first columns."""
    head = " | ".join(s.values)
    cells = " | ".join(_text(v).replace("|", "/") for v in s.values.values())
    out: list[str] = []
    row = 0  # the line's place in its table: 0 header, 1 separator, then the rows
    for ln in md.splitlines():
        if not ln.startswith("|"):
            row = 0
            out.append(ln)
            continue
        out.append(
            f"| {head} {ln}" if row == 0 else "|" + "---|" * len(s.values) + ln[1:] if row == 1 else f"| {cells} {ln}"
        )
        row += 1
    return "\n".join(out) + ("\n" if md.endswith("\n") else "")


def _repoint(md: str, folder: str) -> str:
    return _LINK.sub(f"\\1{folder}/\\2)", _IMG.sub(f"\\1{folder}/\\2)", md))


def merge_tables(texts: list[str]) -> str:
    """Per-slice texts whose tables line up (same headers, same text between them) as one text with one table
    each, rows slice after slice; otherwise the texts one after another."""
    blocks = [_split(t) for t in texts]
    shape = [kind for kind, _ in blocks[0]]
    headers = [b[0] for kind, b in blocks[0] if kind == "table"]
    same = all([kind for kind, _ in b] == shape for b in blocks) and all(
        [x[0] for kind, x in b if kind == "table"] == headers for b in blocks
    )
    if not same:
        return "\n".join(texts)
    out: list[str] = []
    for j, (kind, first) in enumerate(blocks[0]):
        if kind == "table":
            out += first[:2] + [row for b in blocks for row in b[j][1][2:]]
        else:
            out += first
    return "\n".join(out) + "\n"


def _split(text: str) -> list[tuple[str, list[str]]]:
    """The text's lines as runs of ('table', lines) and ('text', lines)."""
    out: list[tuple[str, list[str]]] = []
    for ln in text.rstrip("\n").splitlines():
        kind = "table" if ln.startswith("|") else "text"
        if out and out[-1][0] == kind:
            out[-1][1].append(ln)
        else:
            out.append((kind, [ln]))
    return out


def varying_values(run: RunData) -> list[str]:
    """One line naming every parameter whose resolved value differs across the run's conditions, with each value
    (the reporters' own assumptions may quote the first condition's); [] when every condition has the same."""
    resolved = run.config.get("resolved_params") or []
    if len(resolved) < 2:
        return []
    keys = list(dict.fromkeys(k for cond in resolved for k in cond))
    parts = []
    for k in keys:
        values = list(dict.fromkeys(_text(cond.get(k)) for cond in resolved))
        if len(values) > 1:
            parts.append(f"`{k}` {', '.join(values)}")
    return [f"Parameters that differ across this run's conditions: {'; '.join(parts)}."] if parts else []


def _finding(f: Finding, s: Slice) -> Finding:
    return Finding(f"{f.claim} [{s.label()}]", f.source, f.held, f.evidence, f.verdict, f.figure)


def _assumptions(parts: list[tuple[Slice, Section]]) -> list[str]:
    """Each assumption once when every slice states it; otherwise each slice's own, labelled by its values."""
    common = set.intersection(*(set(sec.assumptions) for _, sec in parts))
    out = [a for a in parts[0][1].assumptions if a in common]
    for s, sec in parts:
        out += [f"{s.label()}: {a}" for a in sec.assumptions if a not in common]
    return out


def _demoted(md: str) -> str:
    """The reporter's headings one level down, under the slice's own heading."""
    return re.sub(r"^(#{1,5}) ", r"#\1 ", md, flags=re.M)


def build_sliced(run: RunData, out: Path, build: Build, knobs: list[str]) -> Section:
    """The reporter's section once per slice of the added knobs (figures in out/<slice>/), merged: one heading per
    slice, the knobs as condition columns in every table, findings and differing assumptions labelled."""
    parts: list[tuple[Slice, Section]] = []
    for s in slices_of(run, knobs):
        sub = out / s.folder()
        sub.mkdir(parents=True, exist_ok=True)
        parts.append((s, build(slice_run(run, s), sub)))
    intro = (
        f"This run adds grid knob(s) its experiment file does not have ({', '.join(f'`{k}`' for k in knobs)}): "
        f"the report is built once per value, and each table has the knob(s) as condition column(s).\n"
    )
    md = [intro] + [
        f"## {s.label()}\n\n" + _demoted(with_columns(_repoint(sec.markdown, s.folder()), s)).rstrip() + "\n"
        for s, sec in parts
    ]
    summaries = [with_columns(_repoint(sec.summary, s.folder()), s) for s, sec in parts if sec.summary]
    return Section(
        title=parts[0][1].title,
        markdown="\n".join(md),
        assumptions=_assumptions(parts),
        findings=[_finding(f, s) for s, sec in parts for f in sec.findings],
        summary=merge_tables(summaries) if summaries else "",
    )
