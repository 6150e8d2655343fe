"""Every shipped experiment file validates on both profiles, and its quick profile is no larger than its paper one."""

from pathlib import Path

import pytest

from legbots_cli.config.experiment import load_experiment
from legbots_cli.config.paths import data_dir

FILES = sorted(data_dir("experiments").glob("*.yaml"))


@pytest.mark.parametrize("path", FILES, ids=[p.stem for p in FILES])
def test_experiment_validates(path: Path) -> None:
    paper = load_experiment(path, profile="paper")
    quick = load_experiment(path, profile="quick")
    assert paper.name == path.stem
    assert len(quick.conditions) * quick.replicates <= len(paper.conditions) * paper.replicates


def test_there_are_experiments() -> None:
    assert len(FILES) >= 3
