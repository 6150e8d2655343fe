"""Whole-experiment benchmarks: wall time of a paper-profile run with N workers, measured end to end."""

from __future__ import annotations

import os
import tempfile
import time
from pathlib import Path

import pandas as pd

from legbots_cli.execution.runner import run_experiment


def bench_experiment(
    name: str, replicates: int | None = None, workers: int | None = None, overrides: list[str] | None = None
) -> pd.DataFrame:
    """Run experiments/<name>.yaml (paper profile) into a temp folder and report its wall time."""
    workers = workers or os.cpu_count() or 1
    with tempfile.TemporaryDirectory(prefix="legbots-bench-") as tmp:
        t0 = time.perf_counter()
        outcome = run_experiment(
            name, Path(tmp), profile="paper", replicates=replicates, workers=workers, overrides=overrides
        )
        wall = time.perf_counter() - t0
    return pd.DataFrame(
        [
            {"metric": f"{name} wall time", "value": round(wall, 2), "unit": "s"},
            {"metric": f"{name} units", "value": outcome.n_units, "unit": "units"},
            {"metric": f"{name} workers", "value": workers, "unit": "processes"},
            {"metric": f"{name} status", "value": outcome.status, "unit": ""},
        ]
    )
