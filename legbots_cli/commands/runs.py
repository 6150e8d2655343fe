"""`legbots runs`: the run directories under runs/ with status, units done / failed, profile, seed, commit and age."""

from __future__ import annotations

import datetime as dt
import json
from pathlib import Path
from typing import Any

import typer

from legbots_cli import console
from legbots_cli.commands.common import guarded
from legbots_cli.commands.tables import Col, fitted, left_out_line, wrap
from legbots_cli.results.rundir import UNIT_DONE, find_runs


def age_text(started_utc: str | None, now: dt.datetime | None = None) -> str:
    """'3 min', '5 h', '2 d' since an ISO UTC time stamp ('?' when missing)."""
    if not started_utc:
        return "?"
    t = dt.datetime.strptime(started_utc, "%Y-%m-%dT%H:%M:%SZ").replace(tzinfo=dt.UTC)
    s = ((now or dt.datetime.now(dt.UTC)) - t).total_seconds()
    for unit, size in (("d", 86400), ("h", 3600), ("min", 60)):
        if s >= size:
            return f"{int(s // size)} {unit}"
    return f"{int(max(s, 0))} s"


def run_summary(run_dir: Path) -> dict[str, Any]:
    """One row of `legbots runs`: read the manifest, count finished unit folders (a killed run's manifest lags)."""
    m = json.loads((run_dir / "manifest.json").read_text())
    units = m.get("units", [])
    done = sum((run_dir / "units" / u["unit_id"] / UNIT_DONE).is_file() for u in units)
    failed = sum(u.get("status") == "failed" for u in units)
    commit = (m.get("git_commit") or "?")[:7] + ("*" if m.get("git_dirty") else "")
    return {
        "run": str(run_dir),
        "experiment": m.get("experiment", run_dir.parent.name),
        "status": m.get("status", "?"),
        "done": done,
        "failed": failed,
        "n_units": len(units),
        "profile": m.get("profile", "?"),
        "seed": m.get("root_seed", "?"),
        "commit": commit,
        "age": age_text(m.get("started_utc")),
    }


def _short(run_dir: Path, out: Path) -> str:
    """experiment/run-id: the run directory relative to the runs folder (the folder is said once, above)."""
    try:
        return str(run_dir.relative_to(out))
    except ValueError:
        return str(run_dir)


COLUMNS: tuple[Col, ...] = (  # at a narrow terminal: age left out first, then seed, profile, commit
    Col("run", breaks="/"),  # experiment/run-id: may break after the slash, never inside the id
    Col("status", wrap=False),
    Col("units", justify="right"),
    Col("profile", wrap=False, drop=2),
    Col("seed", justify="right", wrap=False, drop=3),
    Col("commit", wrap=False, drop=1),
    Col("age", justify="right", wrap=False, drop=4),
)


def _cells(r: dict[str, Any], out: Path) -> list[str]:
    """The row of one run summary, in COLUMNS' order."""
    units = f"{r['done']}/{r['n_units']}" + (f" ({r['failed']} failed)" if r["failed"] else "")
    return [_short(Path(r["run"]), out), r["status"], units, r["profile"], str(r["seed"]), r["commit"], r["age"]]


@guarded
def runs(
    experiment: str = typer.Argument("", help="Only this experiment's runs."),
    out: Path = typer.Option(Path("runs"), "--out", help="Folder of run directories."),
    incomplete: bool = typer.Option(False, "--incomplete", help="Only runs that --resume could finish."),
) -> None:
    """List run directories, oldest first; with --incomplete, the ones `legbots run --resume` can finish."""
    rows = []
    for d in find_runs(out, experiment or None, complete_only=False):
        try:
            rows.append(run_summary(d))
        except (OSError, ValueError, KeyError):
            console.note(f"skipped {d}: unreadable manifest")
    if incomplete:
        rows = [r for r in rows if r["status"] != "complete"]
    if not rows:
        console.note(f"no {'incomplete ' if incomplete else ''}runs under {out}")
        return
    table, left_out = fitted(COLUMNS, [_cells(r, out) for r in rows], console.out.width)
    console.out.print(wrap(f"runs under {out}/", console.out.width, breaks="/"), markup=False, highlight=False)
    console.out.print("units: finished / all; commit *: with uncommitted changes")
    console.out.print(table)
    if left_out:
        console.out.print(left_out_line(left_out, console.out.width))
    if incomplete:
        console.note(f"finish one with: legbots run --resume {out}/<run>")
