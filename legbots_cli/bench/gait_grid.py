"""The hexapod's whole transition grid from an empty cache (issues 23, 32): every feasible (s, a) pair of thesis 5.2
as the paper profile's first gait unit gets it, both ways: from the committed table after its verification sample
is recomputed here (gait/table.py), and simulated pair by pair (`recompute: true`, the current move driving)."""

from __future__ import annotations

import json
import os
import sys
import tempfile
from pathlib import Path
from typing import Any

import pandas as pd

from legbots_cli.bench.scaling import _timed
from legbots_cli.config.paths import data_dir
from legbots_cli.gait.feasible import feasible_count

WAYS: dict[str, tuple[str, str]] = {  # way -> (the row's `what`, the run's extra --set)
    "table": ("committed table, verified by a recomputed sample (one gait_learning unit, precompute: all)", ""),
    "recompute": (
        "whole feasible grid recomputed from an empty cache (one gait_learning unit, precompute: all, recompute)",
        "recompute=true",
    ),
}


def _provenance(runs: Path) -> dict[str, Any]:
    """The one unit's provenance as its run's manifest records it."""
    (manifest,) = runs.glob("*/*/manifest.json")
    (unit,) = json.loads(manifest.read_text(encoding="utf-8"))["units"]
    return dict(unit.get("provenance") or {})


def bench_gait_grid(workers: int = 2, ways: tuple[str, ...] = tuple(WAYS)) -> pd.DataFrame:
    """Wall and CPU time of one `gait_learning` unit that needs the whole feasible set (`precompute: all`) with an
    empty cache and `workers` processes, from the committed table and recomputed (`ways`); the moves simulated
    (the verification sample, or every pair) and the CPU milliseconds per simulated move."""
    rows = []
    for way in ways:
        what, extra = WAYS[way]
        with tempfile.TemporaryDirectory(prefix="legbots-gait-grid-") as tmp:
            sets = ["precompute=all", "iterations=100", "selection=random", "rollout_steps=4", "control_walks=1"]
            sets += [extra] if extra else []
            exp = data_dir("experiments") / "hexapod_gait_learning.yaml"
            cmd = [sys.executable, "-m", "legbots_cli", "run", str(exp), "--replicates", "1"]
            cmd += ["--workers", str(workers), "--out", str(Path(tmp) / "runs"), "-q"]
            for s in sets:
                cmd += ["--set", s]
            wall, cpu = _timed(cmd)
            prov = _provenance(Path(tmp) / "runs")
        check = prov.get("table_check") or {}
        from_table = str(prov.get("transitions", "")).startswith("committed")
        if not from_table:
            check = {}
        moves = int(check["n_pairs"]) if from_table else feasible_count()
        rows.append(
            {
                "what": what,
                "transitions": prov.get("transitions", ""),
                "workers": workers,
                "machine_cpus": os.cpu_count(),
                "pairs": feasible_count(),
                "moves_simulated": moves,
                "sample_identical": check.get("identical"),
                "wall_s": round(wall, 1),
                "cpu_s": round(cpu, 1),
                # the table's: its sample's moves (the check's CPU time, its 50 settlings in it); the recompute's: the unit
                "cpu_ms_per_move": round(
                    1000 * float(check["cpu_s"]) / moves if "cpu_s" in check else 1000 * cpu / moves, 2
                ),
            }
        )
    return pd.DataFrame(rows)
