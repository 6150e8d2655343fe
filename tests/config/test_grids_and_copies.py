"""Issue 21 sec. 4: `--set key=[a, b]` makes a grid knob of any parameter; a copied experiment file validates (the
name defaults to the file's stem, a mismatch is a warning); did-you-mean for top-level keys and experiment names."""

from __future__ import annotations

from pathlib import Path

import pytest

from legbots_cli.config.errors import ConfigError
from legbots_cli.config.experiment import load_experiment
from legbots_cli.contracts import ExitStatus
from tests.helpers import cli

ROOT = Path(__file__).resolve().parents[2]
TABLE1 = ROOT / "experiments" / "table1_coordination.yaml"
TOY = ROOT / "tests" / "fixtures" / "toy.yaml"


def test_a_list_makes_a_grid_knob_of_any_parameter() -> None:
    base = load_experiment(TABLE1)
    exp = load_experiment(TABLE1, overrides=["timeout_s=[30, 60]"])
    assert "timeout_s" not in base.grid and exp.grid["timeout_s"] == [30, 60]
    assert len(exp.conditions) == 2 * len(base.conditions)
    assert sorted({p.timeout_s for p in exp.condition_params}) == [30.0, 60.0]  # type: ignore[attr-defined]
    assert "timeout_s" not in exp.params


def test_params_prefix_keeps_a_list_a_value() -> None:
    with pytest.raises(ConfigError, match="timeout_s"):
        load_experiment(TABLE1, overrides=["params.timeout_s=[30, 60]"])  # a number, not a list


def test_a_list_valued_parameter_takes_the_list_as_its_value() -> None:
    exp = load_experiment(
        "qlearning_fixed_alpha",
        overrides=["avoid_actions=[{name: fwd, v: 0.4, omega: 0.0}, {name: left, v: 0.0, omega: 1.0}]"],
    )
    assert "avoid_actions" not in exp.grid
    assert len(exp.condition_params[0].avoid_actions) == 2  # type: ignore[attr-defined]


def test_a_copied_file_validates_and_a_name_mismatch_warns(tmp_path: Path) -> None:
    copy = tmp_path / "my_table1.yaml"
    copy.write_text(TABLE1.read_text())
    r = cli("validate", str(copy))
    assert r.code == ExitStatus.OK
    assert "warning" in r.err and "differs from the file name 'my_table1'" in r.err
    assert load_experiment(copy).name == "table1_coordination"  # the file's own name is kept
    bare = tmp_path / "no_name.yaml"
    bare.write_text("".join(line for line in TABLE1.read_text().splitlines(True) if not line.startswith("name:")))
    assert load_experiment(bare).name == "no_name"  # name defaults to the file's stem
    err = cli("validate", str(bare)).err
    assert "warning" not in err  # only the quick profile's lines (issue 29): what it changes in the file
    assert " ".join(err.split()).count(" in the file, quick profile uses ") == 2  # replicates, timeout_s


def test_a_copy_with_a_real_error_reports_that_error(tmp_path: Path) -> None:
    copy = tmp_path / "copy.yaml"
    copy.write_text(TOY.read_text().replace("n: 4", "n: -4"))
    r = cli("validate", str(copy))
    assert r.code == ExitStatus.BAD_INPUT and "params.n" in r.err and "must equal" not in r.err


def test_did_you_mean_for_top_level_keys_and_experiment_names(tmp_path: Path) -> None:
    typo = tmp_path / "typo.yaml"
    typo.write_text(TOY.read_text().replace("replicates: 3", "replicats: 3"))
    r = cli("validate", str(typo))
    assert r.code == ExitStatus.BAD_INPUT and "did you mean 'replicates'?" in r.err
    r = cli("run", "tabel1_coordination", "--dry-run")
    assert r.code == ExitStatus.BAD_INPUT and "did you mean 'table1_coordination'?" in r.err
