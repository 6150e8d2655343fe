"""The multiverse's cost (bench/multiverse.py): summed from its runs' manifests, known answers on a synthetic one."""

from __future__ import annotations

import json
from pathlib import Path

from legbots_cli.bench.multiverse import bench_multiverse
from legbots_cli.commands.tables import Col, fitted


def _write(path: Path, data: dict) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(data))


def test_cost_sums_the_completed_units_and_run_walls(tmp_path: Path) -> None:
    runs = tmp_path / "runs"
    universes = [
        {"id": "u00", "run": "multiverse/toy/r0", "status": "complete"},
        {"id": "u01", "run": "multiverse/toy/r1", "status": "partial"},
        {"id": "u02", "run": "multiverse/toy/missing", "status": "new"},
    ]
    _write(runs / "multiverse" / "toy" / "multiverse.json",
           {"experiment": "toy", "profile": "paper", "mode": "one-at-a-time", "replicates": 3, "universes": universes})  # fmt: skip
    unit = lambda s, st="complete": {"wall_s": s, "status": st}  # noqa: E731
    _write(runs / "multiverse/toy/r0/manifest.json", {"units": [unit(1.5), unit(2.5)], "workers": [2],
           "started_utc": "2026-12-22T10:00:00Z", "ended_utc": "2026-12-22T10:00:03Z", "git_commit": "abcdef0123456"})  # fmt: skip
    _write(runs / "multiverse/toy/r1/manifest.json", {"units": [unit(4.0), unit(9.0, "failed")], "workers": [1],
           "started_utc": "2026-12-22T11:00:00Z", "ended_utc": None, "git_commit": "abcdef0123456"})  # fmt: skip
    row = bench_multiverse(str(runs)).iloc[0]
    assert (row["universes"], row["complete"], row["n"], row["units"]) == (3, 1, 3, 3)  # the failed unit not counted
    assert row["unit_cpu [s]"] == 8.0 and row["wall [s]"] == 3.0  # an unfinished run has no wall time yet
    assert row["runs_commit"] == "abcdef0123" and row["workers"] == "1,2"


def test_table_cells_are_text_not_markup() -> None:
    from rich.console import Console

    table, _ = fitted([Col("wall [s]"), Col("note")], [["3", "[bold]x[/bold] [s]"]], 60)
    console = Console(width=60, record=True)
    console.print(table)
    text = console.export_text()
    assert "wall [s]" in text and "[bold]x[/bold] [s]" in text  # a unit in brackets is printed, not swallowed
