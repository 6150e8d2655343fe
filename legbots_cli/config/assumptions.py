"""An experiment's `assumptions:` block (the choices the papers leave open), its checks, and the universes it spans.

Each entry names one task parameter (or several that move together, e.g. the near / very-near pair), the value the
experiment chose, the alternatives a reader could defend, why, and the paper's line where it constrains the choice.
A universe is the experiment with some assumptions set to an alternative, as `--set params.NAME=VALUE` overrides:
only non-grid parameters, so every universe keeps the experiment's cells and with them its unit seeds
(`execution.units.unit_seed`: common random numbers across universes). Multiverse analysis: Steegen et al. (2016),
"Increasing transparency through a multiverse analysis"; specification curve: Simonsohn et al. (2020).
"""

from __future__ import annotations

import itertools
import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from pydantic import BaseModel, ConfigDict, Field, ValidationError, model_validator

from legbots_cli.config.errors import ConfigError
from legbots_cli.config.yamlio import Located

MAX_FULL_UNIVERSES: int = 64  # `--full` refuses a factorial larger than this many universes


class Assumption(BaseModel):
    """One choice the paper leaves open: parameter(s), the chosen value, the defensible alternatives, why."""

    model_config = ConfigDict(extra="forbid", frozen=True)
    name: str = Field(default="", pattern=r"^[A-Za-z0-9_\-]*$", max_length=40)  # default: the parameter(s)
    parameter: str | list[str]  # a task parameter, or several that move together (then values are lists)
    chosen: Any  # the experiment's value (checked against it)
    alternatives: list[Any] = Field(min_length=1, max_length=20)
    why: str = Field(min_length=1)  # why the chosen value and these alternatives (and not others)
    source: str = ""  # the paper line that constrains it ("001 lines 212-214"), or what the paper is silent on

    @model_validator(mode="after")
    def _shapes(self) -> Assumption:
        if isinstance(self.parameter, list):
            n = len(self.parameter)
            if n < 2 or len(set(self.parameter)) != n:
                raise ValueError("parameter: a list needs at least two distinct names (else give one name)")
            for what, v in (("chosen", self.chosen), *(("alternatives", a) for a in self.alternatives)):
                if not isinstance(v, list) or len(v) != n:
                    raise ValueError(f"{what}: with {n} parameters each value is a list of {n} values")
        values = [_canon(self.chosen)] + [_canon(a) for a in self.alternatives]
        if len(set(values)) != len(values):
            raise ValueError("alternatives must differ from each other and from the chosen value")
        return self

    @property
    def label(self) -> str:
        """The name shown in 'depends on: ...'."""
        return self.name or "+".join(self.parameters)

    @property
    def parameters(self) -> tuple[str, ...]:
        return tuple(self.parameter) if isinstance(self.parameter, list) else (self.parameter,)

    def assign(self, value: Any) -> dict[str, Any]:
        """The parameter values of one of its values (chosen or an alternative)."""
        if isinstance(self.parameter, list):
            return dict(zip(self.parameter, value, strict=True))
        return {self.parameter: value}


def _canon(value: Any) -> str:
    return json.dumps(value, sort_keys=True, default=str)


def check_assumptions(
    entries: list[Assumption],
    doc: Located,
    path: Path,
    params_model: type[BaseModel],
    base: dict[str, Any],
    grid: dict[str, list[Any]],
    overridden: set[str],
    shortened: frozenset[str] | set[str] = frozenset(),
) -> list[ConfigError]:
    """Every problem of the block: unknown or grid parameters, a chosen value that is not the experiment's, an
    alternative the task's Params refuses in some condition. `base`, `grid`: the file's parameters and grid as the
    profile and `--set` resolve them; `overridden`: the parameters `--set` named. When `--set` changed an assumed
    parameter (a universe of the multiverse, or a hand-made one) the values are not checked again: they were checked
    against the file as written, and one assumption's alternative need not suit another's. `shortened`: the
    parameters the profile sets (the quick profile's): their chosen value is the paper profile's, not checked here."""
    out: list[ConfigError] = []
    universe = bool(overridden & {p for a in entries for p in a.parameters})
    labels = [a.label for a in entries]
    fields = params_model.model_fields
    cells = [dict(zip(grid, c, strict=True)) for c in itertools.product(*grid.values())] or [{}]
    for i, a in enumerate(entries):
        where = ("assumptions", i)

        def err(msg: str, loc: tuple = (), _w: tuple = where) -> ConfigError:
            at = _w + loc
            return ConfigError(msg, file=str(path), line=doc.line_of(at), field=".".join(str(x) for x in at))

        if labels.count(a.label) > 1:
            out.append(err(f"two assumptions are named {a.label!r}", ("name",)))
        bad = [p for p in a.parameters if p not in fields]
        if bad:
            out.append(err(f"{bad[0]!r} is not a parameter of this task", ("parameter",)))
            continue
        knobs = [p for p in a.parameters if p in grid]
        if knobs:
            out.append(err(f"{knobs[0]!r} is a grid knob: a universe changes non-grid parameters", ("parameter",)))
            continue
        for j, value in enumerate([] if universe else [a.chosen, *a.alternatives]):
            loc = ("chosen",) if j == 0 else ("alternatives", j - 1)
            problem = _refusal(params_model, base, cells, a.assign(value), path)
            if problem:
                out.append(err(problem, loc))
            elif j == 0 and not set(a.parameters) & shortened:
                mismatch = _chosen_mismatch(params_model, base, cells[0], a, path)
                if mismatch:
                    out.append(err(mismatch, loc))
    return out


def _refusal(
    model: type[BaseModel], base: dict[str, Any], cells: list[dict[str, Any]], values: dict[str, Any], path: Path
) -> str:
    """The first problem the task's Params finds with `values` in any condition ('' if none)."""
    for cell in cells:
        try:
            model.model_validate({**base, **cell, **values}, context={"experiment_file": str(path)})
        except ValidationError as e:
            one = e.errors()[0]
            name = ".".join(str(x) for x in one["loc"]) or "value"
            msg = one["msg"].removeprefix("Value error, ")
            return f"not a valid value: {name}: {msg}" + (f" (in condition {cell})" if cell else "")
        except ConfigError as e:
            return f"not a valid value: {e.message}"
    return ""


def _chosen_mismatch(
    model: type[BaseModel], base: dict[str, Any], cell: dict[str, Any], a: Assumption, path: Path
) -> str:
    """'' when `chosen` is what the experiment runs with, else what it runs with instead."""
    ctx = {"experiment_file": str(path)}
    ran = model.model_validate({**base, **cell}, context=ctx).model_dump(mode="json")
    said = model.model_validate({**base, **cell, **a.assign(a.chosen)}, context=ctx).model_dump(mode="json")
    differ = [p for p in a.parameters if ran[p] != said[p]]
    if not differ:
        return ""
    return f"chosen {a.chosen!r} is not the experiment's value ({', '.join(f'{p} = {ran[p]!r}' for p in differ)})"


@dataclass(frozen=True)
class Universe:
    """One universe: which assumptions take which alternative (none: the chosen point), as `--set` overrides."""

    id: str  # u00 is the chosen point
    changes: dict[str, Any] = field(default_factory=dict)  # assumption label -> its value here (changed ones only)
    overrides: tuple[str, ...] = ()  # `--set params.NAME=VALUE` items

    def label(self) -> str:
        """'chosen' or 'arena=complete_b, us_thresholds=[30, 15]'."""
        if not self.changes:
            return "chosen"
        return ", ".join(f"{k}={_short(v)}" for k, v in self.changes.items())


def _short(value: Any) -> str:
    text = value if isinstance(value, str) else json.dumps(value, default=str)
    return text if len(text) <= 40 else text[:37] + "..."


def _universe(index: int, picks: list[tuple[Assumption, Any]]) -> Universe:
    overrides: list[str] = []
    for a, value in picks:
        for p, v in a.assign(value).items():
            overrides.append(f"params.{p}={json.dumps(v)}")
    return Universe(f"u{index:02d}", {a.label: v for a, v in picks}, tuple(overrides))


def universes(entries: list[Assumption] | tuple[Assumption, ...], full: bool = False) -> list[Universe]:
    """The chosen point first, then one assumption changed at a time (each alternative in turn), or with `full`
    every combination (refused above MAX_FULL_UNIVERSES)."""
    if not full:
        singles = [[(a, alt)] for a in entries for alt in a.alternatives]
        return [_universe(0, [])] + [_universe(i + 1, p) for i, p in enumerate(singles)]
    size = 1
    for a in entries:
        size *= 1 + len(a.alternatives)
    if size > MAX_FULL_UNIVERSES:
        raise ConfigError(
            f"the full factorial has {size} universes, above the limit of {MAX_FULL_UNIVERSES}; "
            "run one assumption at a time (without --full)",
            field="--full",
        )
    out: list[Universe] = []
    for combo in itertools.product(*([None, *range(len(a.alternatives))] for a in entries)):
        picks = [(a, a.alternatives[k]) for a, k in zip(entries, combo, strict=True) if k is not None]
        out.append(_universe(len(out), picks))
    return out
