"""The contract between the runner and a task: a unit's spec in, tidy tables out."""

from __future__ import annotations

import types
import typing
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Any, Protocol

import numpy as np
import pandas as pd
from pydantic import BaseModel, ConfigDict, ValidationInfo, field_validator


def _scalar_kinds(annotation: Any) -> set[Any]:
    """The types an annotation admits, `None` left out (`int | None` -> {int})."""
    union = typing.get_origin(annotation) in (typing.Union, types.UnionType)
    return {a for a in (typing.get_args(annotation) if union else (annotation,)) if a is not type(None)}


class TaskParams(BaseModel):
    """Base of every task's parameter model: frozen, unknown keys rejected, YAML booleans and numbers kept apart."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    @field_validator("*", mode="before")
    @classmethod
    def _booleans_are_not_numbers(cls, v: Any, info: ValidationInfo) -> Any:
        """`n: true` is not 1 and `flag: 1` is not true (pydantic's lax mode would take both)."""
        kinds = _scalar_kinds(cls.model_fields[info.field_name].annotation) if info.field_name else set()
        if isinstance(v, bool) and kinds and kinds <= {int, float}:
            raise ValueError("expected a number, not true/false")
        if kinds == {bool} and v is not None and not isinstance(v, bool):
            raise ValueError("expected true or false")
        return v


@dataclass(frozen=True)
class Unit:
    """One simulation unit: a grid condition times one replicate, with its own seed."""

    experiment: str
    unit_id: str  # stable hash of the resolved spec
    index: int  # position in the expanded grid x replicates (fixes the seed)
    replicate: int
    seed: int  # entropy for numpy.random.default_rng, spawned from the root seed
    condition: Mapping[str, Any]  # the grid values of this unit, e.g. {"home": "home1"}
    params: TaskParams  # resolved, validated task parameters (condition applied)


@dataclass
class UnitContext:
    """What the runner hands a task besides its unit: the generator and a progress hook."""

    rng: np.random.Generator
    progress: Callable[[int], None] = lambda n: None  # call with episodes just finished
    cache_dir: str | None = None  # shared, content-addressed cache folder (e.g. gait transitions)


@dataclass
class UnitOutput:
    """Tidy tables produced by one unit, keyed by table name (episodes, steps, learning, ...)."""

    tables: dict[str, pd.DataFrame] = field(default_factory=dict)
    blobs: dict[str, bytes] = field(default_factory=dict)  # small binary artefacts (e.g. .npy Q-tables)


def npy_blob(array: np.ndarray) -> bytes:
    """An array as the bytes of a .npy file (for UnitOutput.blobs; read back with numpy.load)."""
    import io

    buf = io.BytesIO()
    np.save(buf, array, allow_pickle=False)
    return buf.getvalue()


class Task(Protocol):
    """A task module: `Params` (a TaskParams subclass), `episodes(params)` and `run(unit, ctx)`."""

    Params: type[TaskParams]

    def episodes(self, params: TaskParams) -> int: ...

    def run(self, unit: Unit, ctx: UnitContext) -> UnitOutput: ...


TASKS: dict[str, str] = {
    "reach_target": "legbots_cli.tasks.reach_target",
    "q_avoid": "legbots_cli.tasks.q_navigation",
    "q_search": "legbots_cli.tasks.q_navigation",
    "q_navigation": "legbots_cli.tasks.q_navigation",
    "hexapod_walk": "legbots_cli.tasks.hexapod_walk",
    "gait_learning": "legbots_cli.tasks.gait_learning",
}


def _plugin_tasks() -> None:
    """Add tasks named in LEGBOTS_TASKS ("name=module,name2=module2"): the hook for your own tasks."""
    import os

    for item in filter(None, os.environ.get("LEGBOTS_TASKS", "").split(",")):
        name, _, module = item.partition("=")
        if name.strip() and module.strip():
            TASKS[name.strip()] = module.strip()


_plugin_tasks()


def load_task(name: str) -> Task:
    """Import the task module registered under `name`; a module that is not there is a ConfigError (exit 2)."""
    import importlib

    from legbots_cli.config.errors import ConfigError

    module = TASKS[name]
    try:
        mod = importlib.import_module(module)
    except ImportError as e:
        if e.name and (module + ".").startswith(e.name + "."):  # the registered module itself is missing
            raise ConfigError(f"task {name!r}: no module {module!r} (check LEGBOTS_TASKS)", field="task") from None
        raise
    missing = [a for a in ("Params", "episodes", "run") if not hasattr(mod, a)]
    if missing:
        raise ConfigError(f"task {name!r}: module {module!r} has no {', '.join(missing)}", field="task")
    return mod  # type: ignore[return-value]
