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


def test_unknown_arena_and_home_name_the_experiment_line(tmp_path: Path) -> None:
    from legbots_cli.config.errors import ConfigError

    src = data_dir("experiments") / "table1_coordination.yaml"
    text = src.read_text()
    bad = tmp_path / "table1_coordination.yaml"
    bad.write_text(text.replace("arena: complete", "arena: nowhere"))
    with pytest.raises(ConfigError) as e:
        load_experiment(bad)
    assert e.value.field == "params.arena" and "unknown arena 'nowhere'" in str(e.value)
    assert e.value.line == 1 + text.splitlines().index("  arena: complete")
    bad.write_text(text.replace("home: [home1, home2, home3]", "home: [home1, home2, home7]"))
    with pytest.raises(ConfigError) as e:
        load_experiment(bad)
    assert e.value.field == "grid.home.2" and "unknown home 'home7'" in str(e.value)
