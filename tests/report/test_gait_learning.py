"""The gait-learning reporter builds heatmaps, the trend, the gait table and findings from a tiny real run."""

from pathlib import Path

import pandas as pd

from legbots_cli.execution.runner import run_experiment
from legbots_cli.report import gait_learning as R
from legbots_cli.results.run import RunData
from tests.helpers import assert_four_verdicts

ROOT = Path(__file__).resolve().parents[2]


def test_report_from_tiny_run(tmp_path: Path) -> None:
    run_experiment(
        ROOT / "experiments" / "hexapod_gait_learning.yaml",
        tmp_path / "runs",
        replicates=1,
        overrides=["iterations=120", "rollout_steps=4", "control_walks=2", "selection=[random,egreedy_0.1]"],
    )
    run_dir = next((tmp_path / "runs" / "hexapod_gait_learning").iterdir())
    bench = tmp_path / "reports" / "bench"
    bench.mkdir(parents=True)
    pd.DataFrame(
        [
            {"reward": "fuzzy6", "implementation": "skfuzzy_ControlSystemSimulation", "ms_per_eval": 2.0},
            {"reward": "fuzzy_lambda", "implementation": "skfuzzy_ControlSystemSimulation", "ms_per_eval": 0.8},
        ]
    ).to_csv(bench / "rewards.csv", index=False)
    out = tmp_path / "reports" / "hexapod_gait_learning"
    sec = R.build(RunData(run_dir), out)
    assert "45927" in sec.markdown
    assert (out / "q_random_snapshots.png").is_file() and (out / "q_egreedy_0.1.png").is_file()
    assert (out / "q_filling_trend.png").is_file()
    assert "Table 5.2" in sec.markdown and "learned" in sec.markdown and "random feasible (control)" in sec.markdown
    assert "commit `not recorded`" in sec.markdown  # the bench file of this test has no provenance columns
    claims = {f.claim: f.held for f in sec.findings}
    assert claims["feasible set has 45927 pairs (8.64 %)"] is True
    assert claims[R.paper_values()["claims"]["lambda_faster"]["text"]] is True
    assert str(tmp_path) not in sec.markdown
    assert_four_verdicts(sec)
    assert sec.assumptions
    assert "- tripod baseline, fault none: " in sec.markdown and "|drift| / distance" in sec.markdown
    assert any("1 - cos(pi t / T)" in a for a in sec.assumptions)  # the run's drive (cosine) is described
    assert any("020202 -> 121212 -> 202020 -> 212121" in a for a in sec.assumptions)


def test_tripod_lines_state_the_criterion() -> None:
    eps = pd.DataFrame(
        [
            {
                "gait": "tripod",
                "fault": "none",
                "distance_x_m": 1.0,
                "drift_y_m": -0.3,
                "heading_change_rad": 0.1,
                "max_tilt_rad": 0.01,
                "fallen": False,
            },
            {
                "gait": "learned",
                "fault": "none",
                "distance_x_m": 2.0,
                "drift_y_m": 0.0,
                "heading_change_rad": 0.0,
                "max_tilt_rad": 0.01,
                "fallen": False,
            },
        ]
    )
    (line,) = R.tripod_lines(eps)
    assert "drift -0.300 m (|drift| / distance 0.300, limit 0.25)" in line and "in 0 of 1 units" in line
