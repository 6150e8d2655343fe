"""Determinism with real physics: the same file and seed give identical tables with 1 or 2 workers."""

from pathlib import Path

import pandas as pd

from legbots_cli.execution.runner import run_experiment

GOLDEN_T1 = Path(__file__).resolve().parents[1] / "golden" / "table1_small" / "experiment.yaml"


def test_reach_target_tables_identical_for_one_and_two_workers(tmp_path: Path) -> None:
    sets = ["timeout_s=8", "home=[home1, home3]", "replicates=1"]
    one = run_experiment(GOLDEN_T1, tmp_path / "w1", overrides=sets, workers=1)
    two = run_experiment(GOLDEN_T1, tmp_path / "w2", overrides=sets, workers=2)
    assert one.status == two.status == "complete" and one.n_units == 4
    for table in ("episodes", "steps"):
        a = pd.read_parquet(one.path / f"{table}.parquet")
        b = pd.read_parquet(two.path / f"{table}.parquet")
        assert len(a) > 0
        pd.testing.assert_frame_equal(a, b, check_exact=True)
