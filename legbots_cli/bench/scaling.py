"""Parallel scaling: wall and CPU time of whole `legbots run` commands at 1, 2 and N workers (issue 14).

Each measurement runs the command as a child process (`python -m legbots_cli run ... -q`) into a fresh folder (so
the gait grid starts from an empty transition cache) and takes its wall time and the CPU time (user + system) of
the child and everything it waited for (resource.RUSAGE_CHILDREN). Speed-up = wall(1 worker) / wall(k workers);
CPU overhead = CPU(k workers) / CPU(1 worker). The best of `repeats` runs is kept (the least disturbed by other
load on a shared machine). `bench_reproduce` times `legbots reproduce --profile quick` the same way.
"""

from __future__ import annotations

import contextlib
import json
import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import pandas as pd

from legbots_cli.config.paths import data_dir

# name -> (experiment, extra arguments)
CASES: dict[str, tuple[str, list[str]]] = {
    "table1_quick": ("table1_coordination", ["--profile", "quick"]),
    # a small gait-learning grid: the six selection settings, 1000 iterations, short walks, empty cache
    "gait_small_grid": (
        "hexapod_gait_learning",
        ["--profile", "quick", "--set", "iterations=1000", "--set", "rollout_steps=6"],
    ),
}


def _timed(cmd: list[str]) -> tuple[float, float]:
    """Wall and CPU seconds of a child command (which must succeed)."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    proc = subprocess.run(cmd, capture_output=True, text=True, check=False)
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if proc.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} exited {proc.returncode}: {proc.stderr.strip()[-400:]}")
    return wall, (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def worker_counts() -> list[int]:
    """1, 2 and the machine's core count (when larger)."""
    n = os.cpu_count() or 1
    return sorted({1, 2, n})


def bench_scaling(repeats: int = 2, cases: tuple[str, ...] = tuple(CASES)) -> pd.DataFrame:
    """One row per (case, workers): wall s, CPU s, speed-up and CPU overhead against 1 worker."""
    rows = []
    for case in cases:
        name, extra = CASES[case]
        path = str(data_dir("experiments") / f"{name}.yaml")
        base: tuple[float, float] | None = None
        for k in worker_counts():
            best_wall, best_cpu = float("inf"), float("inf")
            for _ in range(repeats):
                with tempfile.TemporaryDirectory(prefix="legbots-scaling-") as tmp:
                    wall, cpu = _timed(
                        [
                            sys.executable,
                            "-m",
                            "legbots_cli",
                            "run",
                            path,
                            "--workers",
                            str(k),
                            "--out",
                            str(Path(tmp) / "runs"),
                            "-q",
                            *extra,
                        ]
                    )
                best_wall, best_cpu = min(best_wall, wall), min(best_cpu, cpu)
            if base is None:
                base = (best_wall, best_cpu)
            rows.append(
                {
                    "case": case,
                    "command": f"legbots run {name} {' '.join(extra)} --workers {k}",
                    "workers": k,
                    "wall_s": round(best_wall, 2),
                    "cpu_s": round(best_cpu, 2),
                    "speedup": round(base[0] / best_wall, 3),
                    "cpu_overhead": round(best_cpu / base[1], 3),
                    "repeats": repeats,
                }
            )
    return pd.DataFrame(rows)


def reproduce_args(profile: str, only: tuple[str, ...] = ()) -> list[str]:
    """The `legbots reproduce` arguments a benchmark runs: the whole reproduction, or (with `only`) those
    experiments alone, without the reward benchmark, so the parts of a reproduction too long to time in one sitting
    can be timed one sitting each."""
    args = ["reproduce", "--profile", profile]
    if only:
        args += ["--no-bench"] + [a for name in only for a in ("--only", name)]
    return args


def _folder(keep: str | None) -> contextlib.AbstractContextManager[str]:
    """A temporary folder, or `keep` (a new folder the runs and reports stay in, to compare with other runs)."""
    if keep is None:
        return tempfile.TemporaryDirectory(prefix="legbots-reproduce-")
    Path(keep).mkdir(parents=True, exist_ok=False)
    return contextlib.nullcontext(keep)


def bench_reproduce(profile: str = "quick", only: tuple[str, ...] = (), keep: str | None = None) -> pd.DataFrame:
    """Wall and CPU time of `legbots reproduce --profile PROFILE [--no-bench --only ...]` (report included) from
    scratch, and what each experiment cost: its units' summed wall time (unit-seconds: CPU-seconds of the units, as
    each runs single-process). Rows are keyed by the command, so a part's rows replace only that part's. With
    `keep`, the run directories stay in KEEP/runs and the reports in KEEP/reports."""
    with _folder(keep) as tmp:
        args = reproduce_args(profile, tuple(only))
        command = "legbots " + " ".join(args)
        wall, cpu = _timed(
            [sys.executable, "-m", "legbots_cli", *args]
            + ["--out", str(Path(tmp) / "runs"), "--reports", str(Path(tmp) / "reports")]
        )
        rows = [{"command": command, "experiment": "(all)", "workers": os.cpu_count(), "wall_s": round(wall, 1)}]
        rows[0]["cpu_s"] = round(cpu, 1)
        for manifest in sorted((Path(tmp) / "runs").glob("*/*/manifest.json")):
            m = json.loads(manifest.read_text(encoding="utf-8"))
            unit_s = sum(float(u.get("wall_s") or 0.0) for u in m["units"])
            rows.append(
                {
                    "command": command,
                    "experiment": m["experiment"],
                    "units": len(m["units"]),
                    "unit_s": round(unit_s, 1),
                }
            )
    return pd.DataFrame(rows)
