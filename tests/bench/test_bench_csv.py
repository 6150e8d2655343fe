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


def test_a_part_of_the_reproduction_runs_those_experiments_alone() -> None:
    """`--only` times the named experiments without the reward benchmark; without it, the whole reproduction."""
    from legbots_cli.bench.scaling import reproduce_args

    assert reproduce_args("paper") == ["reproduce", "--profile", "paper"]
    assert reproduce_args("paper", ("seastar_learning", "seastar_gait")) == [
        "reproduce",
        "--profile",
        "paper",
        "--no-bench",
        "--only",
        "seastar_learning",
        "--only",
        "seastar_gait",
    ]


def test_bench_only_names_an_unknown_experiment_in_one_line(tmp_path: Path) -> None:
    """A misspelt --only stops before anything runs: exit 2, the field named, no CSV written."""
    from typer.testing import CliRunner

    from legbots_cli.main import app

    r = CliRunner().invoke(
        app, ["bench", "reproduce", "--profile", "paper", "--only", "seastar_lerning", "--out", str(tmp_path)]
    )
    assert r.exit_code == 2
    assert "--only" in r.output and "seastar_lerning" in r.output
    assert not list(tmp_path.iterdir())


def test_bench_keep_refuses_a_folder_that_exists(tmp_path: Path) -> None:
    """--keep starts the reproduction from nothing: an existing folder is refused in one line, exit 2."""
    from typer.testing import CliRunner

    from legbots_cli.main import app

    r = CliRunner().invoke(app, ["bench", "reproduce", "--keep", str(tmp_path), "--out", str(tmp_path / "bench")])
    assert r.exit_code == 2
    assert "--keep" in r.output and "exists" in r.output
    assert not (tmp_path / "bench").exists()
