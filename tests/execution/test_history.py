"""Rerun scheduling: unit wall times read from earlier runs' manifests order the units longest first."""

from __future__ import annotations

import json
from pathlib import Path

from legbots_cli.config.experiment import load_experiment
from legbots_cli.execution.pool import longest_first
from legbots_cli.execution.runner import expand_units, unit_history

ROOT = Path(__file__).resolve().parents[2]


def _manifest(path: Path, units: list[dict[str, object]]) -> None:
    path.mkdir(parents=True)
    (path / "manifest.json").write_text(json.dumps({"units": units}), encoding="utf-8")


def test_unit_history_newest_complete_time_wins(tmp_path: Path) -> None:
    _manifest(tmp_path / "20260101-000000-aaaaaa", [{"unit_id": "a", "status": "complete", "wall_s": 1.0}])
    _manifest(
        tmp_path / "20260102-000000-bbbbbb",
        [
            {"unit_id": "a", "status": "complete", "wall_s": 3.0},
            {"unit_id": "b", "status": "failed", "wall_s": 9.0},  # a failed unit's time says nothing
            {"unit_id": "c", "status": "complete"},  # no time recorded
        ],
    )
    (tmp_path / "20260103-000000-cccccc").mkdir()
    (tmp_path / "20260103-000000-cccccc" / "manifest.json").write_text("{not json", encoding="utf-8")
    assert unit_history(tmp_path) == {"a": 3.0}
    assert unit_history(tmp_path, exclude="20260102-000000-bbbbbb") == {"a": 1.0}
    assert unit_history(tmp_path / "missing") == {}


def test_longest_first_uses_measured_times_only_when_all_are_known() -> None:
    exp = load_experiment(ROOT / "experiments" / "table1_coordination.yaml", profile="quick")
    units = expand_units(exp)
    grid = [u.unit_id for u in units]
    assert [u.unit_id for u in longest_first(exp.task, units)] == grid  # equal costs: grid order kept
    times = {uid: float(i) for i, uid in enumerate(grid)}  # later units took longer
    assert [u.unit_id for u in longest_first(exp.task, units, times)] == grid[::-1]
    partial = dict(list(times.items())[:-1])  # one unit unknown: fall back to the task's cost
    assert [u.unit_id for u in longest_first(exp.task, units, partial)] == grid
