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
        overrides=["iterations=60", "rollout_steps=4", "control_walks=2", "selection=[random,egreedy_0.1]"],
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
    (line,) = R.tripod_lines(eps, 60)
    assert "drift -0.300 m (|drift| / distance 0.300, limit 0.25)" in line and "in 0 of 1 units" in line
    assert "mainly in +x: True" in line


def test_report_of_a_whole_model_run(tmp_path: Path, monkeypatch) -> None:
    """A run with the whole feasible set cached (a synthetic Sim, in-process) reports pi* per reward, the learning
    against pi* (figure and table), the per-walk model view, the thesis's claim and our criterion apart."""
    from legbots_cli.tasks import gait_learning as G
    from tests.gait.test_against_optimal import fake

    monkeypatch.setattr(G, "_simulator", lambda settings, faults: fake)
    run_experiment(
        ROOT / "experiments" / "hexapod_gait_learning.yaml",
        tmp_path / "runs",
        replicates=1,
        workers=1,
        overrides=[
            "iterations=1500",
            "rollout_steps=3",
            "control_walks=2",
            "precompute=all",
            "selection=[egreedy_0.1,softmax]",
            "checkpoint_every=500",
        ],
    )
    run_dir = next((tmp_path / "runs" / "hexapod_gait_learning").iterdir())
    out = tmp_path / "reports" / "hexapod_gait_learning"
    sec = R.build(RunData(run_dir), out)
    assert (out / "convergence.png").is_file()
    assert "## The optimal policy pi*, exactly" in sec.markdown and "pi* (fuzzy_lambda)" in sec.markdown
    assert "model yaw summed (rad)" in sec.markdown and "agree on pi* path" in sec.markdown
    claims = {f.claim for f in sec.findings}
    paper = R.paper_values()
    assert paper["claims"]["learned_walks_x"]["text"] in claims
    assert paper["ours"]["straight_little_tilt"]["text"] in claims
    assert all(c.startswith("Ours") for c in (v["text"] for v in paper["ours"].values()))
    walks = next(f for f in sec.findings if f.claim == paper["claims"]["learned_walks_x"]["text"])
    assert walks.evidence.startswith("epsilon-greedy (Algorithm 1) learned walks")  # softmax is not pooled in
    assert_four_verdicts(sec)


def test_criteria_text_matches_the_constants() -> None:
    text = R.paper_values()["ours"]["straight_little_tilt"]["text"]
    assert f"{R.STRAIGHT_MAX} m drift per m" in text and f"<= {R.HEADING_PER_M_MAX} rad per m" in text
    assert f"peak tilt <= {R.TILT_MAX_RAD} rad" in text and f">= {1000 * R.MIN_PER_MOVE_M:g} mm per move" in text


def test_straight_is_per_metre_and_mainly_x_is_the_thesis_claim() -> None:
    w = pd.DataFrame(
        {
            "distance_x_m": [1.0, 2.0, 1.0, 0.5],
            "drift_y_m": [0.2, 0.4, 0.9, 0.6],
            "heading_unwrapped_rad": [0.09, 0.18, 0.0, 0.0],
            "max_tilt_rad": [0.01, 0.01, 0.01, 0.01],
            "fallen": [False, False, False, False],
        }
    )
    # the second walk is the first one twice as long: the same verdict
    assert R.walks_straight(w, 60).tolist() == [True, True, False, False]
    assert R.mainly_x(w).tolist() == [True, True, True, False]
