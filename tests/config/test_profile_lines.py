"""Profiles say what they change (issue 29, item 3): one line per file value the quick profile overrides, and
`pin:` keeps a value for every profile."""

from __future__ import annotations

from pathlib import Path

import pytest

from legbots_cli.config.errors import ConfigError
from legbots_cli.config.experiment import load_experiment
from legbots_cli.contracts import ExitStatus
from tests.helpers import cli

FILE = """\
task: toy
seed: 7
replicates: 3
grid:
  mu: [0.0, 1.0]
params:
  n: 4
  shift: 0.5
quick:
  replicates: 2
  params: {n: 2, delay_s: 0.0}
"""


def _file(tmp_path: Path, extra: str = "") -> Path:
    p = tmp_path / "exp.yaml"
    p.write_text(FILE + extra)
    return p


def test_the_quick_profile_names_each_file_value_it_changes(tmp_path: Path) -> None:
    p = _file(tmp_path)
    quick = load_experiment(p, profile="quick")
    assert quick.profile_changes == (
        f"{p}:3: replicates: 3 in the file, quick profile uses 2",
        f"{p}:7: params.n: 4 in the file, quick profile uses 2",
    )  # delay_s is not in the file's params: the profile sets it, it changes nothing the file says
    assert load_experiment(p, profile="paper").profile_changes == ()


def test_a_pinned_value_is_kept_by_every_profile(tmp_path: Path) -> None:
    p = _file(tmp_path, "pin: [n]\n")
    quick = load_experiment(p, profile="quick")
    assert quick.params["n"] == 4 and quick.replicates == 2  # n pinned, replicates not
    assert f"{p}:7: params.n: 4 in the file, pinned (the quick profile would use 2)" in quick.profile_changes
    assert load_experiment(_file(tmp_path), profile="quick").params["n"] == 2


def test_a_pin_of_something_the_file_does_not_set_is_bad_input(tmp_path: Path) -> None:
    p = _file(tmp_path, "pin: [shift, nn]\n")
    with pytest.raises(ConfigError) as e:
        load_experiment(p, profile="paper")
    assert str(e.value) == (
        f"{p}:12: pin.1: 'nn' is not a value this file sets (replicates, params or grid); did you mean 'n'?"
    )


def test_validate_and_run_print_the_lines(tmp_path: Path) -> None:
    p = _file(tmp_path)
    r = cli("validate", str(p))
    assert r.code == ExitStatus.OK and "params.n: 4 in the file, quick profile uses 2" in " ".join(r.err.split())
    dry = cli("run", str(p), "--profile", "quick", "--dry-run")
    assert dry.code == ExitStatus.OK and "params.n: 4 in the file, quick profile uses 2" in " ".join(dry.err.split())
    paper = cli("run", str(p), "--dry-run")
    assert "in the file" not in paper.err
    bad = cli("validate", str(_file(tmp_path, "pin: [nn]\n")))
    assert bad.code == ExitStatus.BAD_INPUT and "pin.0" in bad.err
