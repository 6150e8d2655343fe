"""Former home of the task contract: re-exports `legbots_cli.contracts` and the registry's loader."""

from __future__ import annotations

from legbots_cli.contracts import Task, TaskParams, Unit, UnitContext, UnitOutput, npy_blob
from legbots_cli.registry import load_task

__all__ = ["Task", "TaskParams", "Unit", "UnitContext", "UnitOutput", "load_task", "npy_blob"]
