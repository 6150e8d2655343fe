"""Experiment files: resolution, overrides, the grid, and one-line file:line errors with exit code 2."""

from pathlib import Path

import pytest

from legbots_cli.config.errors import ConfigError
from legbots_cli.config.experiment import load_experiment
from legbots_cli.contracts import ExitStatus
from tests.helpers import cli

TOY = Path(__file__).resolve().parents[1] / "fixtures" / "toy.yaml"


def write(tmp_path: Path, name: str, text: str) -> Path:
    p = tmp_path / f"{name}.yaml"
    p.write_text(text)
    return p


def test_grid_and_profiles() -> None:
    exp = load_experiment(TOY)
    assert [c["mu"] for c in exp.conditions] == [0.0, 1.0]
    assert exp.replicates == 3 and exp.condition_params[1].mu == 1.0
    assert load_experiment(TOY, profile="quick").replicates == 2


def test_set_overrides_scalar_and_grid() -> None:
    exp = load_experiment(TOY, overrides=["n=9", "mu=[1, 2, 3]", "replicates=5"])
    assert exp.replicates == 5
    assert [p.mu for p in exp.condition_params] == [1.0, 2.0, 3.0]
    assert all(p.n == 9 for p in exp.condition_params)
    assert len(load_experiment(TOY, overrides=["mu=2"]).conditions) == 1


@pytest.mark.parametrize(
    "text, line, field, words",
    [
        ("name: bad\ntask: toy\ngrid:\n  mu: [0, 1\n", 4, None, "malformed YAML"),
        ("name: bad\ntask: toy\nreplicates: 0\n", 3, "replicates", "greater than or equal to 1"),
        ("name: bad\ntask: nope\n", 2, "task", "unknown task"),
        ("name: bad\ntask: toy\nwhatever: 1\n", 3, "whatever", "unknown field"),
        ("name: bad\ntask: toy\nparams:\n  n: 4\n  zz: 1\n", 5, "params.zz", "unknown parameter"),
        ("name: bad\ntask: toy\nparams:\n  n: -3\n", 4, "params.n", "greater than or equal to 1"),
        ("name: bad\ntask: toy\ngrid:\n  mu:\n    - 0\n    - 99\n", 6, "grid.mu.1", "less than or equal to 10"),
    ],
)
def test_errors_name_file_line_field(tmp_path: Path, text: str, line: int, field: str | None, words: str) -> None:
    p = write(tmp_path, "bad", text)
    with pytest.raises(ConfigError) as e:
        load_experiment(p)
    assert e.value.line == line
    assert e.value.field == field
    msg = str(e.value)
    assert msg.startswith(f"{p}:{line}: ") and words in msg and "\n" not in msg


def test_cli_validate_bad_file_exits_2_one_line(tmp_path: Path) -> None:
    p = write(tmp_path, "bad", "name: bad\ntask: toy\nparams:\n  n: -3\n")
    r = cli("validate", str(p))
    assert r.code == ExitStatus.BAD_INPUT
    lines = [ln for ln in r.err.splitlines() if ln.strip()]
    assert len(lines) == 1 and f"{p}:4: params.n:" in lines[0]


def test_cli_run_bad_input_creates_no_run_dir(tmp_path: Path) -> None:
    out = tmp_path / "runs"
    assert cli("run", str(TOY), "--out", str(out), "--set", "mu=50").code == ExitStatus.BAD_INPUT
    assert cli("run", str(tmp_path / "missing.yaml"), "--out", str(out)).code == ExitStatus.BAD_INPUT
    assert not out.exists() or not any(out.rglob("manifest.json"))


def test_unwritable_output_folder_exits_2(tmp_path: Path) -> None:
    blocker = tmp_path / "file"
    blocker.write_text("not a folder")
    r = cli("run", str(TOY), "--out", str(blocker / "runs"), "-q")
    assert r.code == ExitStatus.BAD_INPUT and "--out" in r.err
