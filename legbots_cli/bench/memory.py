"""Memory: the peak resident set (RSS) of each pool worker over every experiment of every robot (issue 24).

Each experiment runs whole (`run_experiment`, executor pool, fresh temp folder: the gait transition cache starts
empty and is filled and held by the worker that runs the first gait unit, so it is counted) with `workers`
processes side by side, each unit single-process. A worker's peak is the highest VmHWM of its units
(execution/memory.py resets it when a unit starts), so it counts the pages it shares copy-on-write with the
manager it was forked from (manager_rss_mb, the manager's RSS when the pool started): an upper bound of what it
takes on its own. The largest experiment of each robot (its highest worker peak) is marked `largest`; a
`--max-memory` cap should sit above it with room to spare. Measured at the profile given (quick by default: the
paper profile runs the same units longer, so its caches and logs are larger).
"""

from __future__ import annotations

import tempfile
import time
from pathlib import Path
from typing import Any

import pandas as pd

from legbots_cli.config.choices import Profile
from legbots_cli.config.experiment import load_experiment
from legbots_cli.config.paths import data_dir
from legbots_cli.execution.memory import rss_mb
from legbots_cli.execution.runner import Progress, run_experiment
from legbots_cli.registry import plugins


class _Records(Progress):
    """Keeps every unit's status record (with the worker's pid and peak RSS)."""

    def __init__(self) -> None:
        self.records: list[dict[str, Any]] = []

    def unit_done(self, record: dict[str, Any]) -> None:
        self.records.append(record)


def robot_of(task: str) -> str:
    """The plugin (robot) a task belongs to: nxt, hexapod, seastar."""
    for name, plugin in plugins().items():
        if task in plugin.tasks:
            return name
    return "other"


def bench_memory(profile: Profile = "quick", workers: int = 2, experiments: tuple[str, ...] = ()) -> pd.DataFrame:
    """One row per (experiment, worker): units it ran, its peak RSS (MB), the manager's RSS and the wall time."""
    names = list(experiments) or sorted(p.stem for p in data_dir("experiments").glob("*.yaml"))
    rows = []
    for name in names:
        path = data_dir("experiments") / f"{name}.yaml"
        task = load_experiment(path, profile=profile).task
        seen = _Records()
        with tempfile.TemporaryDirectory(prefix="legbots-memory-") as tmp:
            manager = rss_mb()
            t0 = time.perf_counter()
            out = run_experiment(
                path,
                Path(tmp),
                profile=profile,
                workers=workers,
                executor="pool",
                progress=seen,
            )
            wall = time.perf_counter() - t0
        by_pid: dict[int, list[float]] = {}
        for r in seen.records:
            by_pid.setdefault(int(r.get("pid", 0)), []).append(float(r.get("peak_rss_mb") or 0.0))
        for k, (_pid, peaks) in enumerate(sorted(by_pid.items(), key=lambda kv: -max(kv[1])), start=1):
            rows.append(
                {
                    "robot": robot_of(task),
                    "experiment": name,
                    "profile": profile,
                    "status": out.status,
                    "units": out.n_units,
                    "workers": workers,
                    "worker": k,
                    "units_run": len(peaks),
                    "peak_rss_mb": round(max(peaks), 1),
                    "manager_rss_mb": round(manager or 0.0, 1),
                    "wall_s": round(wall, 1),
                }
            )
    df = pd.DataFrame(rows)
    if len(df):  # every row of each robot's experiment with the highest worker peak
        exp_peak = df.groupby("experiment")["peak_rss_mb"].transform("max")
        df["largest"] = exp_peak.eq(df.groupby("robot")["peak_rss_mb"].transform("max"))
    return df
