"""`legbots describe EXPERIMENT`: the task, the grid, every parameter (type, range, default, value) and the units."""

from __future__ import annotations

import json
import typing
from typing import Any

import annotated_types as at
import typer
from pydantic import BaseModel
from pydantic.fields import FieldInfo
from rich.table import Table

from legbots_cli import console
from legbots_cli.commands.common import guarded
from legbots_cli.config.experiment import Experiment, load_experiment
from legbots_cli.registry import load_params, tasks


def type_name(annotation: Any) -> str:
    """A short readable name of a field's type: float, int, str, tuple[ActionSpec, ...], a|b (a Literal)."""
    if typing.get_origin(annotation) is typing.Literal:
        return "choice"
    if isinstance(annotation, type) and typing.get_origin(annotation) is None:
        return annotation.__name__
    return str(annotation).replace("typing.", "").replace("legbots_cli.", "")


def range_text(field: FieldInfo) -> str:
    """The allowed values of a field from its pydantic constraints: '> 0, <= 0.02', 'a | b', 'length 1..16'."""
    if typing.get_origin(field.annotation) is typing.Literal:
        return " | ".join(str(v) for v in typing.get_args(field.annotation))
    parts = []
    for m in field.metadata:
        for cls, attr, sym in ((at.Gt, "gt", ">"), (at.Ge, "ge", ">="), (at.Lt, "lt", "<"), (at.Le, "le", "<=")):
            if isinstance(m, cls):
                parts.append(f"{sym} {getattr(m, attr)}")
        if isinstance(m, at.MinLen):
            parts.append(f"length >= {m.min_length}")
        if isinstance(m, at.MaxLen):
            parts.append(f"length <= {m.max_length}")
    return ", ".join(parts)


def _show(value: Any) -> str:
    if isinstance(value, BaseModel):
        value = value.model_dump(mode="json")
    elif isinstance(value, (list, tuple)) and value and isinstance(value[0], BaseModel):
        value = [v.model_dump(mode="json") for v in value]
    text = value if isinstance(value, str) else json.dumps(value, default=str)
    return text if len(text) <= 60 else text[:57] + "..."


def _default(field: FieldInfo) -> Any:
    return field.get_default(call_default_factory=True)


def _value(exp: Experiment, name: str) -> str:
    if name in exp.grid:
        return "grid " + _show(exp.grid[name])
    return _show(getattr(exp.condition_params[0], name)) if exp.condition_params else ""


def units_text(exp: Experiment) -> str:
    return f"{len(exp.conditions)} conditions x {exp.replicates} replicates = {len(exp.conditions) * exp.replicates}"


@guarded
def describe(
    experiment: str = typer.Argument(..., help="Experiment name (under experiments/) or YAML file."),
    sets: list[str] = typer.Option([], "--set", help="Apply overrides first: key=value (as for run)."),
) -> None:
    """Print an experiment's task, grid, parameters (type, range, default, value, quick) and unit count."""
    paper = load_experiment(experiment, profile="paper", overrides=sets)
    quick = load_experiment(experiment, profile="quick", overrides=sets)
    params_model = load_params(paper.task)  # the model alone: no physics imported
    out = console.out
    out.print(f"[bold]{paper.name}[/bold]: {paper.title}")
    if paper.source:
        out.print(f"source: {paper.source}")
    out.print(f"file: {paper.path}")
    out.print(f"task: {paper.task} ({tasks()[paper.task].module}); root seed {paper.seed}")
    out.print(f"units: paper {units_text(paper)}; quick {units_text(quick)}")
    grid = Table(title="grid (the cartesian product of these knobs is the set of conditions)")
    for col in ("knob", "paper values", "quick values"):
        grid.add_column(col)
    for k in sorted(set(paper.grid) | set(quick.grid), key=lambda k: (k not in paper.grid, k)):
        grid.add_row(k, _show(paper.grid.get(k, "-")), _show(quick.grid.get(k, "-")))
    if paper.grid or quick.grid:
        out.print(grid)
    table = Table(title=f"parameters of task {paper.task} (--set NAME=VALUE)")
    for col in ("name", "type", "range", "default", "value (paper)", "quick changes to"):
        table.add_column(col, overflow="fold")
    for name, field in params_model.model_fields.items():
        value, qvalue = _value(paper, name), _value(quick, name)
        table.add_row(
            name,
            type_name(field.annotation),
            range_text(field),
            _show(_default(field)),
            value,
            qvalue if qvalue != value else "",
        )
    out.print(table)
    if quick.replicates != paper.replicates:
        out.print(f"quick profile: replicates {paper.replicates} -> {quick.replicates}")
