"""The Ray executor gives the same tables as the in-process one (skipped when Ray is not installed)."""

from pathlib import Path

import pandas as pd
import pytest

from legbots_cli.execution.runner import run_experiment

TOY = Path(__file__).resolve().parents[1] / "fixtures" / "toy.yaml"


def test_ray_matches_in_process(tmp_path: Path) -> None:
    ray = pytest.importorskip("ray")
    try:
        a = run_experiment(TOY, tmp_path / "a", workers=1)
        b = run_experiment(TOY, tmp_path / "b", executor="ray")
    finally:
        ray.shutdown()
    pd.testing.assert_frame_equal(
        pd.read_parquet(a.path / "episodes.parquet"), pd.read_parquet(b.path / "episodes.parquet")
    )
