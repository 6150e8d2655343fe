"""A reporter reads a run's resolved parameters typed: RunData.params validates them into the task's Params."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

from legbots_cli.config.errors import ConfigError
from legbots_cli.execution.runner import run_experiment
from legbots_cli.results.run import RunData
from tests.fixtures.toytask import Params

TOY = Path(__file__).resolve().parents[1] / "fixtures" / "toy.yaml"


def test_params_are_the_conditions_own_typed_with_defaults(tmp_path: Path) -> None:
    out = run_experiment(TOY, tmp_path, profile="quick", overrides=["n=3"])
    run = RunData(out.path)
    first, second = run.params(Params), run.params(Params, condition=1)
    assert isinstance(first, Params) and (first.mu, second.mu) == (0.0, 1.0)  # the grid's two conditions
    assert (
        first.n == 3 and first.delay_s == 0.0
    )  # the file's value, and the model's default (no string, no restated default)
    cfg = yaml.safe_load((out.path / "config.yaml").read_text())
    cfg["resolved_params"][0]["n"] = "many"
    (out.path / "config.yaml").write_text(yaml.safe_dump(cfg))
    with pytest.raises(ConfigError, match="n: ") as e:
        RunData(out.path).params(Params)
    assert e.value.file == str(out.path / "config.yaml")
