"""The cost of each multiverse (issue 34): read from the runs it made, one row per experiment's multiverse.

A multiverse is dozens of ordinary runs (execution/multiverse.py); what it cost is in their manifests: each unit's
wall time in its worker (`units[].wall_s`, one core busy for that long) and each run's start and end. So this
benchmark measures nothing anew: it sums what the runs recorded, and names the commit they were made at. A run that
was resumed counts its units once (a unit's wall_s is that of its completing attempt) and its wall time from first
start to last end, gaps included.
"""

from __future__ import annotations

import json
from datetime import datetime
from pathlib import Path

import pandas as pd


def _seconds(started: str, ended: str) -> float:
    """Seconds between two manifest timestamps (ISO 8601, UTC)."""
    parse = lambda s: datetime.fromisoformat(s.replace("Z", "+00:00"))  # noqa: E731
    return (parse(ended) - parse(started)).total_seconds()


def multiverse_cost(mv_json: Path, runs: Path) -> dict[str, object]:
    """One multiverse's cost: universes, n, units, unit CPU seconds, wall seconds, from its runs' manifests."""
    mv = json.loads(mv_json.read_text(encoding="utf-8"))
    units, unit_s, wall_s, complete = 0, 0.0, 0.0, 0
    commits: set[str] = set()
    workers: set[int] = set()
    for u in mv["universes"]:
        manifest = runs / str(u["run"]) / "manifest.json"
        if not manifest.is_file():
            continue
        m = json.loads(manifest.read_text(encoding="utf-8"))
        done = [x for x in m["units"] if x.get("status") == "complete"]
        units += len(done)
        unit_s += sum(float(x.get("wall_s") or 0.0) for x in done)
        if m.get("ended_utc"):
            wall_s += _seconds(m["started_utc"], m["ended_utc"])
        commits.add(str(m.get("git_commit") or "")[:10])
        workers.update(m.get("workers") or [])
        complete += u.get("status") == "complete"
    return {
        "experiment": mv["experiment"],
        "universes": len(mv["universes"]),
        "complete": complete,
        "n": mv["replicates"],  # per condition, in every universe
        "units": units,
        "unit_cpu [s]": round(unit_s, 1),
        "wall [s]": round(wall_s, 1),
        "runs_commit": ",".join(sorted(commits)),
        "workers": ",".join(str(w) for w in sorted(workers)),
        "profile": mv["profile"],
        "mode": mv["mode"],
    }


def bench_multiverse(runs: str = "runs") -> pd.DataFrame:
    """One row per multiverse found under RUNS/multiverse/ (each experiment's multiverse.json and its runs)."""
    root = Path(runs)
    found = sorted((root / "multiverse").glob("*/multiverse.json"))
    if not found:
        raise FileNotFoundError(f"no multiverse under {root / 'multiverse'} (run `legbots multiverse FILE` first)")
    return pd.DataFrame([multiverse_cost(f, root) for f in found])
