"""`legbots describe EXPERIMENT`: the task, the grid, every parameter (type, range, default, value) and the units."""

from __future__ import annotations

import json
import re
import textwrap
import typing
from typing import Any

import annotated_types as at
import typer
from pydantic import BaseModel
from pydantic.fields import FieldInfo
from rich import box

from legbots_cli import console
from legbots_cli.commands.common import guarded
from legbots_cli.commands.tables import Col, fitted
from legbots_cli.config.experiment import Experiment, load_experiment
from legbots_cli.registry import load_params, tasks


def type_name(annotation: Any) -> str:
    """A short readable name of a field's type: float, int, str, choice (a Literal), 'list of ActionSpec (name,
    v, omega)' (a sequence of models)."""
    if typing.get_origin(annotation) is typing.Literal:
        return "choice"
    args = typing.get_args(annotation)
    if typing.get_origin(annotation) in (tuple, list) and args and isinstance(args[0], type):
        if issubclass(args[0], BaseModel):
            return f"list of {args[0].__name__} ({', '.join(args[0].model_fields)})"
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
    head = [f"{paper.name}: {paper.title}"] + ([f"source: {source_text(paper.source)}"] if paper.source else [])
    head += [
        f"file: {paper.path}",
        f"task: {paper.task} ({tasks()[paper.task].module}); root seed {paper.seed}",
        f"units: paper {units_text(paper)}",
        f"units: quick {units_text(quick)}",
    ]
    for line in head:
        out.print(_wrapped(line, "", "  "), markup=False, highlight=False)
    about = description_of(paper.path)
    if about:
        out.print(_wrapped(f"description: {about}", "", "  "), markup=False, highlight=False)
    knobs = sorted(set(paper.grid) | set(quick.grid), key=lambda k: (k not in paper.grid, k))
    rows = [[k, _show(paper.grid.get(k, "-")), _show(quick.grid.get(k, "-"))] for k in knobs]
    if rows:
        out.print("grid (its cartesian product is the set of conditions)")
        out.print(fitted(GRID_COLUMNS, rows, min(WIDTH, out.width), box=box.SIMPLE_HEAD)[0])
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
        _print_parameter(paper, quick, name, field)
    if quick.replicates != paper.replicates:
        out.print(f"quick profile: replicates {paper.replicates} -> {quick.replicates}")
    _timeout_line(paper, quick)
    print_assumptions(paper)


def _timeout_line(paper: Experiment, quick: Experiment) -> None:
    """The default unit timeout of each profile (it needs the task's cost estimate: the task module is imported)."""
    from legbots_cli.execution.timeouts import describe_timeout

    line = describe_timeout(paper.task, list(paper.condition_params), list(quick.condition_params))
    console.out.print(_wrapped(line, "", "  "), markup=False, highlight=False)


def _print_parameter(paper: Experiment, quick: Experiment, name: str, field: FieldInfo) -> None:
    """One parameter: `name = value unit (quick: value) · type, range; default`, then its whole description and,
    for a list of actions, one line per action."""
    value, qvalue = _value(paper, name), _value(quick, name)
    current = getattr(paper.condition_params[0], name) if paper.condition_params else None
    items = _items(current)
    if items and name not in paper.grid:
        value = qvalue = f"{len(items)} entries (below)"
    unit = unit_of(name, field.description or "")
    shown = unit_text(unit)
    line = f"{name} = {value}" + (f" {shown}" if shown and not value.startswith("grid") else "")
    if qvalue != value:
        line += f" (quick: {qvalue})"
    rng = range_text(field)
    default = _default(field)
    same = name not in paper.grid and current == default
    facts = (
        f"{type_name(field.annotation)}{', ' + rng if rng else ''}; default {'the same' if same else _show(default)}"
    )
    if unit and value.startswith("grid"):
        facts += f"; unit {unit}"
    out = console.out
    out.print(_wrapped(f"{line} · {facts}", "  ", "      "), markup=False, highlight=False)
    out.print(_wrapped(field.description or "(no description)", "      ", "      "), markup=False)
    for item in items:
        out.print(_wrapped(item, "        ", "          "), markup=False, highlight=False)


def _items(value: Any) -> list[str]:
    """The entries of a list of models (an action set), one line each: 'name: key value, key value'; the fields
    of one model (e.g. reward_scales), one line each: 'key = value unit'."""
    if isinstance(value, BaseModel):
        fields = type(value).model_fields
        return [
            f"{k} = {_show(v)} {unit_text(unit_of(k, fields[k].description or ''))}".rstrip()
            for k, v in value.model_dump(mode="json").items()
        ]
    if not (isinstance(value, (list, tuple)) and value and all(isinstance(v, BaseModel) for v in value)):
        return []
    lines = []
    for v in value:
        d = v.model_dump(mode="json")
        head = str(d.pop("name")) + ": " if "name" in d else ""
        lines.append(head + ", ".join(f"{k} {_show(x)}" for k, x in d.items()))
    return lines


def source_text(source: str) -> str:
    """An experiment's `source:` with each seed file named by its paper (report/paper/sources.yaml): authors,
    year and title; a parenthesis right after the file that only repeats authors and year is dropped."""
    from legbots_cli.report.paper import SEED_RE, sources

    known = sources()

    def named(m: re.Match[str]) -> str:
        s = known.get(m.group(1) + ".txt")
        if s is None:
            return m.group(0)
        return f'{s["authors"]} {s["year"]}, "{s["title"]}"'

    return re.sub(rf"{SEED_RE.pattern}(?:\s*\((?=[^)]*\b\d{{4}}\))[^)]{{0,40}}\))?", named, source)


def description_of(path: str) -> str:
    """The experiment file's `description:` as one paragraph ('' when it has none)."""
    from legbots_cli.config.yamlio import load_yaml

    data = load_yaml(path).data
    text = data.get("description", "") if isinstance(data, dict) else ""
    return " ".join(str(text).split())


WIDTH: int = 80  # describe fits an 80-column terminal
GRID_COLUMNS: tuple[Col, ...] = (Col("knob", wrap=False), Col("paper values"), Col("quick values"))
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
DESCRIPTION_UNITS = (  # the trailing ", unit" of a parameter's description (tasks/params/*.py)
    *("raw counts", "IR counts", "light counts", "counts", "N*m", "m/s", "rad/s", "s", "m", "rad", "cm"),
    *("fraction of top wheel speed", "fraction of top speed", "fraction of top turn rate", "fraction of full command"),
    *("fraction of a gait cycle", "dimensionless", "probability", "reward units", "1/reward units", "leg numbers"),
    *("rays", "trials", "episodes", "iterations", "FQL iterations", "solver iterations", "samples", "moves"),
    *("walks", "gait cycles"),
)
WORDY_UNITS: tuple[str, ...] = ("fraction", "dimensionless", "probability", "reward units", "1/reward units")


def unit_text(unit: str) -> str:
    """A unit as printed after a value: '120.0 s', '300.0 IR counts', '0.2 (dimensionless)'."""
    return f"({unit})" if unit.startswith(WORDY_UNITS) else unit


def unit_of(name: str, description: str) -> str:
    """A parameter's unit: from its name's SI suffix (timeout_s: s), else the trailing ', unit' of its
    description ('..., raw counts'), else '' (a plain number, a name or a choice)."""
    for suffix, unit in SUFFIX_UNITS:
        if name.endswith(suffix):
            return unit
    tail = description.rsplit(", ", 1)[-1].strip().rstrip(".") if ", " in description else ""
    return tail if tail in DESCRIPTION_UNITS else ""


def _wrapped(text: str, first: str, rest: str) -> str:
    lines = textwrap.wrap(
        text, WIDTH, initial_indent=first, subsequent_indent=rest, break_on_hyphens=False, break_long_words=False
    )
    return "\n".join(lines) or first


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
