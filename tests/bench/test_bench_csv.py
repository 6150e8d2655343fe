"""`legbots bench` CSVs: a benchmark per command (reproduce quick / paper) keeps the other commands' rows."""

from __future__ import annotations

from pathlib import Path

import pandas as pd
import pytest

from legbots_cli.commands import bench as bench_cmd
from legbots_cli.contracts import BenchEntry


def test_a_per_command_benchmark_replaces_only_its_own_rows(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """The paper row does not overwrite the quick one; rerunning quick replaces the quick rows only."""

    def fake(profile: str) -> pd.DataFrame:
        cmd = f"legbots reproduce --profile {profile}"
        return pd.DataFrame([{"command": cmd, "experiment": "(all)", "wall_s": len(profile)}])

    monkeypatch.setattr(bench_cmd, "benches", lambda: {"reproduce": BenchEntry("x:y", {"profile": "quick"})})
    monkeypatch.setattr(bench_cmd, "load_object", lambda target: fake)
    bench_cmd.run_bench("reproduce", tmp_path)
    bench_cmd.run_bench("reproduce", tmp_path, profile="paper")
    bench_cmd.run_bench("reproduce", tmp_path)
    table = pd.read_csv(tmp_path / "reproduce.csv")
    assert sorted(table["command"]) == ["legbots reproduce --profile paper", "legbots reproduce --profile quick"]
    assert {"commit", "cpu_model", "date_utc"} <= set(table.columns)
