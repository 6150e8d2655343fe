"""The hexapod's whole transition grid from an empty cache (issue 23): every feasible (s, a) pair of thesis 5.2
simulated once with the current move driving (`SimSettings.drive`), as the paper profile's first gait unit pays it."""

from __future__ import annotations

import os
import sys
import tempfile
from pathlib import Path

import pandas as pd

from legbots_cli.bench.scaling import _timed
from legbots_cli.config.paths import data_dir
from legbots_cli.gait.feasible import feasible_count


def bench_gait_grid(workers: int = 2) -> pd.DataFrame:
    """Wall and CPU time of one `gait_learning` unit that fills the whole feasible set (`precompute: all`) into an
    empty cache with `workers` processes, and the CPU milliseconds per simulated move."""
    with tempfile.TemporaryDirectory(prefix="legbots-gait-grid-") as tmp:
        sets = ["precompute=all", "iterations=100", "selection=random", "rollout_steps=4", "control_walks=1"]
        cmd = [sys.executable, "-m", "legbots_cli", "run", str(data_dir("experiments") / "hexapod_gait_learning.yaml")]
        cmd += ["--replicates", "1", "--workers", str(workers), "--out", str(Path(tmp) / "runs"), "-q"]
        for s in sets:
            cmd += ["--set", s]
        wall, cpu = _timed(cmd)
    pairs = feasible_count()
    return pd.DataFrame(
        [
            {
                "what": "whole feasible grid from an empty cache (one gait_learning unit, precompute: all)",
                "workers": workers,
                "machine_cpus": os.cpu_count(),
                "pairs": pairs,
                "wall_s": round(wall, 1),
                "cpu_s": round(cpu, 1),
                "cpu_ms_per_move": round(1000 * cpu / pairs, 2),
            }
        ]
    )
