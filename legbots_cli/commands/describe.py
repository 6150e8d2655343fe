"""`legbots describe EXPERIMENT`: the task, the grid, every parameter (type, range, default, value) and the units."""

from __future__ import annotations

import json
import textwrap
import typing
from typing import Any

import annotated_types as at
import typer
from pydantic import BaseModel
from pydantic.fields import FieldInfo
from rich import box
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
    if isinstance(value, float):
        return repr(value) if len(repr(value)) <= 10 else f"{value:.6g}"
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
    head = [f"{paper.name}: {paper.title}"] + ([f"source: {paper.source}"] if paper.source else [])
    head += [
        f"file: {paper.path}",
        f"task: {paper.task} ({tasks()[paper.task].module}); root seed {paper.seed}",
        f"units: paper {units_text(paper)}",
        f"units: quick {units_text(quick)}",
    ]
    for line in head:
        out.print(_wrapped(line, "", "  "), markup=False, highlight=False)
    grid = Table(title="grid (its cartesian product is the set of conditions)", box=box.SIMPLE_HEAD)
    for col in ("knob", "paper values", "quick values"):
        grid.add_column(col, overflow="fold")
    for k in sorted(set(paper.grid) | set(quick.grid), key=lambda k: (k not in paper.grid, k)):
        grid.add_row(k, _show(paper.grid.get(k, "-")), _show(quick.grid.get(k, "-")))
    if paper.grid or quick.grid:
        out.print(grid)
    out.print(
        _wrapped(
            f"parameters of task {paper.task} (--set NAME=VALUE): value in the paper profile and unit, the quick "
            "profile's value where it differs, type and range, default; below, what it is",
            "",
            "",
        ),
        markup=False,
    )
    for name, field in params_model.model_fields.items():
        value, qvalue = _value(paper, name), _value(quick, name)
        unit = unit_of(name, field.description or "")
        line = f"{name} = {value}" + (f" {unit}" if unit and not value.startswith("grid") else "")
        if qvalue != value:
            line += f" (quick: {qvalue})"
        rng = range_text(field)
        facts = f"{type_name(field.annotation)}{', ' + rng if rng else ''}; default {_show(_default(field))}"
        if unit and value.startswith("grid"):
            facts += f"; unit {unit}"
        out.print(_wrapped(f"{line} · {facts}", "  ", "      "), markup=False, highlight=False)
        out.print(_wrapped(field.description or "(no description)", "      ", "      "), markup=False)
    if quick.replicates != paper.replicates:
        out.print(f"quick profile: replicates {paper.replicates} -> {quick.replicates}")
    print_assumptions(paper)


WIDTH: int = 80  # describe fits an 80-column terminal
SUFFIX_UNITS: tuple[tuple[str, str], ...] = (
    ("_m_s", "m/s"),
    ("_rad_s", "rad/s"),
    ("_s", "s"),
    ("_m", "m"),
    ("_rad", "rad"),
    ("_cm", "cm"),
    ("_deg", "deg"),
    ("_hz", "Hz"),
    ("_kg", "kg"),
)
DESCRIPTION_UNITS = ("raw counts", "IR counts", "light counts", "counts", "N*m", "m/s", "rad/s", "s", "m", "rad", "cm")


def unit_of(name: str, description: str) -> str:
    """A parameter's unit: from its name's SI suffix (timeout_s: s), else the trailing ', unit' of its
    description ('..., raw counts'), else '' (a plain number, a name or a choice)."""
    for suffix, unit in SUFFIX_UNITS:
        if name.endswith(suffix):
            return unit
    tail = description.rsplit(", ", 1)[-1].strip().rstrip(".") if ", " in description else ""
    return tail if tail in DESCRIPTION_UNITS else ""


def _wrapped(text: str, first: str, rest: str) -> str:
    return "\n".join(textwrap.wrap(text, WIDTH, initial_indent=first, subsequent_indent=rest)) or first


def print_assumptions(exp: Experiment) -> None:
    """The file's `assumptions:` block (config/assumptions.py): each choice, its alternatives, why, the paper line."""
    if not exp.assumptions:
        return
    console.out.print(
        _wrapped(
            f"assumptions (choices the paper leaves open; `legbots multiverse` varies them): {len(exp.assumptions)}",
            "",
            "",
        ),
        markup=False,
    )
    for a in exp.assumptions:
        names = ", ".join(a.parameters)
        alts = "; ".join(_show(v) for v in a.alternatives)
        console.out.print(_wrapped(f"{a.label} ({names}) = {_show(a.chosen)}", "  ", "      "), markup=False)
        for line in (f"alternatives: {alts}", a.why, *([f"paper: {a.source}"] if a.source else [])):
            console.out.print(_wrapped(line, "      ", "      "), markup=False, highlight=False)
