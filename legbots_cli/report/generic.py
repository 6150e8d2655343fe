"""Fallback reporter: per-condition medians and 95 % intervals of every numeric episode metric."""

from __future__ import annotations

import importlib
from collections.abc import Callable
from pathlib import Path

from legbots_cli.registry import reporter_module
from legbots_cli.report.base import RunData, Section
from legbots_cli.report.stats import summarise

ID_COLUMNS = {"unit_index", "unit_id", "replicate", "seed", "episode", "trial", "iteration", "step", "walk"}


def build(run: RunData, out: Path) -> Section:
    """Summarise the episodes table by condition."""
    if not run.has_table("episodes"):
        return Section(title=run.experiment, markdown="_This run wrote no episodes table._\n")
    df = run.table("episodes")
    keys = [k for k in run.config.get("grid", {}) if k in df.columns]
    metrics = [c for c in df.columns if c not in ID_COLUMNS and c not in keys and df[c].dtype.kind in "fiub"]
    table = summarise(df, keys, metrics)
    md = "## Results (median [95 % interval] over replicates)\n\n" + table.to_markdown(index=False) + "\n"
    return Section(title=run.config.get("title") or run.experiment, markdown=md)


def reporter_for(task: str) -> Callable[[RunData, Path], Section]:
    """The `build` of a task's registered reporter module; this generic one when the task has none (or its module
    is not installed)."""
    name = reporter_module(task)
    if name:
        try:
            return importlib.import_module(name).build
        except ModuleNotFoundError as e:
            if e.name != name:
                raise
    return build
