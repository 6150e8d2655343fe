"""What runs inside a worker: build the unit's generator, run its task, write its folder atomically."""

from __future__ import annotations

import time
import traceback
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

from legbots_cli.contracts import Unit, UnitContext
from legbots_cli.execution.faults import DISK_FULL, UNWRITABLE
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
        if out.provenance:
            meta["provenance"] = out.provenance
        try:
            RunDir(Path(run_path)).write_unit(
                unit,
                out,
                {**meta, "replicate": unit.replicate, "seed": unit.seed, "condition": dict(unit.condition)},
                renames=task.condition_columns,
            )
        except OSError as e:
            return failed_record(unit, e, t0, writing=True)
        meta["wall_s"] = round(time.perf_counter() - t0, 3)
        return meta
    except Exception as e:  # a failed unit is recorded, the run goes on
        return failed_record(unit, e, t0)


def failed_record(unit: Unit, e: BaseException, t0: float, writing: bool = False) -> dict[str, Any]:
    """The status record of a unit that raised `e`. An output error is marked `kind: output` with its errno and
    file, so the runner stops the run instead of failing unit after unit: a full disk (or quota) wherever it
    happened, an unwritable folder (`writing`: while the unit's folder was written)."""
    rec: dict[str, Any] = {
        "unit_id": unit.unit_id,
        "index": unit.index,
        "status": "failed",
        "error": f"{type(e).__name__}: {e}",
        "traceback": traceback.format_exc(limit=8),
        "wall_s": round(time.perf_counter() - t0, 3),
    }
    if isinstance(e, OSError) and (e.errno in DISK_FULL or (writing and e.errno in UNWRITABLE)):
        rec.update(kind="output", errno=e.errno, strerror=e.strerror, filename=str(e.filename or ""))
    return rec
