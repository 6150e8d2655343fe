"""Issue 21 sec. 5: every task parameter has a description; describe and runs fit 80 columns; --help does not cut
command descriptions off; `list robots` describes the robots."""

from __future__ import annotations

from pathlib import Path

import pytest

from legbots_cli.commands.describe import unit_of
from legbots_cli.contracts import ExitStatus, TaskParams, field_comments
from legbots_cli.execution.runner import run_experiment
from legbots_cli.registry import load_params, tasks
from tests.helpers import cli

TOY = Path(__file__).resolve().parents[1] / "fixtures" / "toy.yaml"


@pytest.mark.parametrize("task", sorted(t for t in tasks() if t != "toy"))  # toy: the tests' own fixture
def test_every_parameter_has_a_description(task: str) -> None:
    model = load_params(task)
    missing = [n for n, f in model.model_fields.items() if not (f.description or "").strip()]
    assert not missing, f"{task}: give these a comment or description=: {missing}"


class _Example(TaskParams):
    a_s: float = 1.0  # how long, s
    b: int = 2  # first part
    #   and its continuation
    # the comment above c
    c: str = "x"
    d: int = 0


def test_comments_become_descriptions_and_units_are_read() -> None:
    assert field_comments(_Example) == {
        "a_s": "how long, s",
        "b": "first part and its continuation",
        "c": "the comment above c",
    }
    assert _Example.model_fields["b"].description == "first part and its continuation"
    assert _Example.model_fields["d"].description is None
    assert unit_of("timeout_s", "") == "s" and unit_of("speed_m_s", "") == "m/s"
    assert unit_of("light_stop", "stop releaser, raw counts") == "raw counts" and unit_of("k", "exponent") == ""


def test_describe_gives_description_and_unit_within_80_columns() -> None:
    r = cli("describe", "table1_coordination")
    assert r.code == ExitStatus.OK
    assert "timeout_s = 120.0 s (quick: 60.0)" in r.out and "episode ends unsuccessfully after this" in r.out
    assert max(len(line) for line in r.out.splitlines()) <= 80


def test_runs_fit_80_columns(tmp_path: Path) -> None:
    run_experiment(TOY, tmp_path / "runs")
    r = cli("runs", "--out", str(tmp_path / "runs"))
    assert r.code == ExitStatus.OK and "toy/" in r.out
    assert max(len(line) for line in r.out.splitlines()) <= 80


def test_help_lists_whole_command_descriptions() -> None:
    r = cli("--help")
    commands = r.out[r.out.index("Commands") :]
    assert "..." not in commands and "runs/<experiment>/<run-id>/" in commands


def test_list_robots_describes_the_robots_not_their_files() -> None:
    r = cli("list", "robots")
    assert r.code == ExitStatus.OK
    assert ".urdf" not in r.out and "geometry.yaml" not in r.out
    assert "hexapod" in r.out and "differential-drive" in r.out and "sea-star" in r.out
