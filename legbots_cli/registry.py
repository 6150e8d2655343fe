"""The one registry: tasks, their reporters and benchmarks from the `legbots.plugins` entry points (+ env hooks).

Each entry point of the group `legbots.plugins` (pyproject.toml) names a `contracts.Plugin`. Two environment
hooks add to it without packaging: `LEGBOTS_TASKS="name=module,..."` registers task modules (their `Params`
is `module:Params`), `LEGBOTS_REPORTERS="name=module,..."` registers (or replaces) the reporter of a task.
Nothing here imports a task: modules are named, and imported only when asked for.
"""

from __future__ import annotations

import importlib
import os
from functools import lru_cache
from importlib.metadata import entry_points
from typing import Any, cast

from legbots_cli.contracts import BenchEntry, Plugin, TaskEntry, TaskParams, TaskSpec

GROUP = "legbots.plugins"


@lru_cache(maxsize=1)
def plugins() -> dict[str, Plugin]:
    """Installed plugins by entry-point name (the built-in ones when the install predates the entry points)."""
    found: dict[str, Plugin] = {}
    for ep in sorted(entry_points(group=GROUP), key=lambda e: e.name):
        plugin = ep.load()
        if not isinstance(plugin, Plugin):
            raise TypeError(f"entry point {GROUP}:{ep.name} = {ep.value} is not a legbots_cli.contracts.Plugin")
        found[ep.name] = plugin
    if not found:  # an editable install made before the entry points existed: `pip install -e .` refreshes it
        from legbots_cli.plugins import BUILTIN

        found = dict(BUILTIN)
    return found


def _env_pairs(var: str) -> list[tuple[str, str]]:
    """`name=module,name2=module2` from an environment variable, blanks skipped."""
    out = []
    for item in filter(None, os.environ.get(var, "").split(",")):
        name, _, module = item.partition("=")
        if name.strip() and module.strip():
            out.append((name.strip(), module.strip()))
    return out


def tasks() -> dict[str, TaskEntry]:
    """Every registered task by name: plugins in entry-point order, then LEGBOTS_TASKS, then LEGBOTS_REPORTERS."""
    out: dict[str, TaskEntry] = {}
    for plugin in plugins().values():
        out.update(plugin.tasks)
    for name, module in _env_pairs("LEGBOTS_TASKS"):
        old = out.get(name)
        out[name] = TaskEntry(module, f"{module}:Params", old.reporter if old else None)
    for name, module in _env_pairs("LEGBOTS_REPORTERS"):
        if name in out:
            e = out[name]
            out[name] = TaskEntry(e.module, e.params, module)
    return out


def benches() -> dict[str, BenchEntry]:
    """Every registered benchmark by name."""
    out: dict[str, BenchEntry] = {}
    for plugin in plugins().values():
        out.update(plugin.benches)
    return out


def load_object(target: str) -> Any:
    """Import `module:attribute`."""
    module, _, attr = target.partition(":")
    return getattr(importlib.import_module(module), attr)


def load_task(name: str) -> TaskSpec[Any]:
    """The task registered under `name`, its module imported (this imports its physics) and read into a `TaskSpec`."""
    return TaskSpec.from_module(importlib.import_module(tasks()[name].module))


def load_params(name: str) -> type[TaskParams]:
    """The Params model of task `name`, imported without the task's physics."""
    return cast(type[TaskParams], load_object(tasks()[name].params))


def reporter_module(name: str) -> str | None:
    """The reporter module of task `name`, if it has one."""
    entry = tasks().get(name)
    return entry.reporter if entry else None
