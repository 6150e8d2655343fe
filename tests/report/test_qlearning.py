"""The Q-learning reporter builds from tiny real runs of each experiment kind, beside the paper, reproducibly."""

from pathlib import Path

import pytest

from legbots_cli.execution.runner import run_experiment
from legbots_cli.report import qlearning
from legbots_cli.results.run import RunData
from tests.helpers import assert_four_verdicts


def _tiny(name: str, tmp: Path, *extra: str) -> RunData:
    res = run_experiment(
        name, tmp / "runs", profile="quick", replicates=2, workers=1, overrides=["n_trials=2", "timeout_s=3", *extra]
    )
    assert res.status == "complete"
    return RunData(res.path)


def test_table2_report_prints_paper_values_findings_and_figures(tmp_path: Path) -> None:
    run = _tiny("table2_learning_rate", tmp_path)
    out = tmp_path / "rep"
    section = qlearning.build(run, out)
    md = section.markdown
    assert "## Table 2" in md and "does not learn" in md
    compact = md.replace(" ", "")
    for before, after in (("15", "7"), ("9", "5"), ("7", "7")):
        assert f"|{before}|" in compact and f"|{after}|" in compact
    for png in ("avoid_avg_reward.png", "avoid_total_reward.png", "q_tables.png", "trajectories.png"):
        assert f"]({png})" in md and (out / png).is_file()
    claims = {f.claim for f in section.findings}
    assert any("0.25" in c for c in claims) and any("accumulated" in c for c in claims)
    assert all(f.evidence for f in section.findings)
    assert any("Action sets" in a for a in section.assumptions)
    assert str(tmp_path) not in md
    assert_four_verdicts(section)
    first = (out / "q_tables.png").read_bytes()
    again = qlearning.build(run, out)
    assert again.markdown == md and (out / "q_tables.png").read_bytes() == first


@pytest.mark.parametrize(
    "name,expect", [("qlearning_search_target", "iterations.png"), ("qlearning_navigation", "Learned vs fixed")]
)
def test_search_and_navigation_reports(tmp_path: Path, name: str, expect: str) -> None:
    extra = ("replicates=1",) if name == "qlearning_navigation" else ()
    run = _tiny(name, tmp_path, *extra)
    section = qlearning.build(run, tmp_path / "rep")
    assert expect in section.markdown
    assert section.findings and all(f.evidence for f in section.findings)
    assert_four_verdicts(section)


def test_fig21_counts_search_learning_iterations_not_control_steps() -> None:
    import pandas as pd

    eps = pd.DataFrame(
        {"success": [True, False], "control_steps": [300, 301], "iterations": [61, 70], "iterations_seek": [61, 70]}
    )
    assert qlearning.search_iterations(eps).tolist() == [61.0, 70.0]
