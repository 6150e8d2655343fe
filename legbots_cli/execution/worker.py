"""What runs inside a worker: build the unit's generator, run its task, write its folder atomically."""

from __future__ import annotations

import time
import traceback
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

from legbots_cli.contracts import Unit, UnitContext
from legbots_cli.registry import load_task
from legbots_cli.results.rundir import RunDir


def execute_unit(
    task_name: str,
    unit: Unit,
    run_path: str,
    cache_dir: str | None,
    progress: Callable[[int], None] | None = None,
    unit_workers: int = 1,
) -> dict[str, Any]:
    """Run one unit and write its results; returns its status record (never raises for task errors)."""
    t0 = time.perf_counter()
    try:
        task = load_task(task_name)
        ctx = UnitContext(
            rng=np.random.default_rng(unit.seed),
            progress=progress or (lambda n: None),
            cache_dir=cache_dir,
            workers=unit_workers,
        )
        out = task.run(unit, ctx)
        meta = {
            "unit_id": unit.unit_id,
            "index": unit.index,
            "status": "complete",
            "rows": {k: int(len(v)) for k, v in out.tables.items()},
        }
        RunDir(Path(run_path)).write_unit(
            unit,
            out,
            {**meta, "replicate": unit.replicate, "seed": unit.seed, "condition": dict(unit.condition)},
            renames=getattr(task, "CONDITION_COLUMNS", None),
        )
        meta["wall_s"] = round(time.perf_counter() - t0, 3)
        return meta
    except Exception as e:  # a failed unit is recorded, the run goes on
        return {
            "unit_id": unit.unit_id,
            "index": unit.index,
            "status": "failed",
            "error": f"{type(e).__name__}: {e}",
            "traceback": traceback.format_exc(limit=8),
            "wall_s": round(time.perf_counter() - t0, 3),
        }
