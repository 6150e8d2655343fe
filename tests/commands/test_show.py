"""`legbots show RUN [--csv]` (issue 29, item 9): a run's main table in the terminal, or as CSV."""

from __future__ import annotations

import io
from pathlib import Path

import pandas as pd
import pytest

from legbots_cli.commands.show import blocks
from legbots_cli.contracts import ExitStatus
from legbots_cli.execution.runner import run_experiment
from legbots_cli.results.run import RunData
from tests.helpers import cli

TOY = Path(__file__).resolve().parents[1] / "fixtures" / "toy.yaml"


@pytest.fixture(scope="module")
def run(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return run_experiment(TOY, tmp_path_factory.mktemp("show") / "runs", workers=1).path


def test_csv_on_stdout_is_the_episodes_table(run: Path) -> None:
    r = cli("show", str(run), "--csv")
    assert r.code == ExitStatus.OK, r.err
    got = pd.read_csv(io.StringIO(r.out))
    want = RunData(run).table("episodes")
    assert list(got.columns) == list(want.columns) and len(got) == len(want) == 24
    assert got["value"].tolist() == want["value"].tolist()  # every digit: CSV keeps the full float


def test_csv_into_a_file(run: Path, tmp_path: Path) -> None:
    out = tmp_path / "episodes.csv"
    r = cli("show", str(run), "--csv", "--out", str(out), "--columns", "mu,replicate,value")
    assert r.code == ExitStatus.OK and r.out.strip() == str(out)
    got = pd.read_csv(out)
    assert list(got.columns) == ["mu", "replicate", "value"] and len(got) == 24


def test_the_terminal_table_keeps_the_condition_columns_and_every_cell_whole(run: Path) -> None:
    r = cli("show", str(run), "--rows", "5")
    assert r.code == ExitStatus.OK, r.err
    lines = r.out.splitlines()
    assert lines[0] == f"toy/{run.name}: episodes, 24 rows"
    assert lines[1].split() == ["replicate", "mu", "episode", "value"]  # ids left out, the condition first
    assert len(lines) == 7  # header, column names, 5 rows
    assert "19 more rows" in " ".join(r.err.split())
    assert "unit_id" not in r.out and "…" not in r.out


def test_wide_tables_are_split_into_blocks_led_by_the_conditions() -> None:
    df = pd.DataFrame({"mu": [0.0], "a_long_column": ["x" * 30], "b": [1], "c_long_column": ["y" * 30]})
    assert blocks(df, ["mu"], 60) == [["mu", "a_long_column", "b"], ["mu", "c_long_column"]]
    assert blocks(df, ["mu"], 200) == [["mu", "a_long_column", "b", "c_long_column"]]


def test_bad_input_is_one_line_and_exit_2(run: Path, tmp_path: Path) -> None:
    assert cli("show", str(tmp_path / "nothing")).code == ExitStatus.BAD_INPUT
    bad = cli("show", str(run), "--table", "steps")
    assert bad.code == ExitStatus.BAD_INPUT and "no table 'steps'; the run has episodes" in bad.err
    col = cli("show", str(run), "--columns", "nope")
    assert col.code == ExitStatus.BAD_INPUT and "no column 'nope'" in col.err
    assert cli("show", str(run), "--out", str(tmp_path / "x.csv")).code == ExitStatus.BAD_INPUT
    assert not (tmp_path / "x.csv").exists()
    by_id = cli("show", run.name, "--runs", str(run.parent.parent), "--csv")
    assert by_id.code == ExitStatus.OK and by_id.out.startswith("unit_index,")
