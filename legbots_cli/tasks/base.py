"""The contract between the runner and a task: a unit's spec in, tidy tables out."""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Any, Protocol

import numpy as np
import pandas as pd
from pydantic import BaseModel, ConfigDict


class TaskParams(BaseModel):
    """Base of every task's parameter model: frozen, unknown keys rejected."""

    model_config = ConfigDict(extra="forbid", frozen=True)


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


StepHook = Callable[[Any, Mapping[str, Any]], None]
"""`on_step(world, info)`: called by a task once per control step when a unit is replayed (legbots render, --gui).

`world` is the task's sim.world.World, `info` a mapping with at least `episode` (int: the trial / walk number within
the unit, from 1), `t_s` (time since that episode started, s), `x_m`, `y_m`, `yaw_rad` (the robot's pose, as in
the steps table) and `label` (one line for the video overlay: behaviour, trial, learning iteration, ...).
The hook must not touch the world's state or the unit's generator: a replay is the run, re-simulated."""


@dataclass
class UnitContext:
    """What the runner hands a task besides its unit: the generator, a progress hook, and a replay hook."""

    rng: np.random.Generator
    progress: Callable[[int], None] = lambda n: None  # call with episodes just finished
    cache_dir: str | None = None  # shared, content-addressed cache folder (e.g. gait transitions)
    on_step: StepHook | None = None  # per-control-step frame hook when re-run for rendering (None in a run)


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
    """Import the task module registered under `name`."""
    import importlib

    return importlib.import_module(TASKS[name])  # type: ignore[return-value]
