"""The coordination reporter: Table 1 beside the paper's values, findings, figures, byte-identical rebuilds."""

from pathlib import Path

import numpy as np

from legbots_cli.execution.runner import run_experiment
from legbots_cli.report import coordination
from legbots_cli.results.run import RunData
from tests.helpers import assert_four_verdicts


def test_median_interval_keeps_not_reached_and_p_value_direction() -> None:
    med, lo, hi = coordination.median_interval(np.array([10.0, 12.0, 13.0, 14.0, 15.0, np.inf, np.inf]))
    assert med == 14.0 and lo == 10.0 and hi == np.inf
    assert coordination.less_p(np.array([1.0, 2, 3, 4]), np.array([5.0, 6, 7, np.inf])) < 0.05
    assert coordination.less_p(np.array([5.0, 6, 7, 8]), np.array([1.0, 2, 3, 4])) > 0.5


def test_table1_report_from_a_real_short_run(tmp_path: Path) -> None:
    res = run_experiment(
        "table1_coordination", tmp_path / "runs", profile="quick", replicates=1, workers=1, overrides=["timeout_s=15"]
    )
    run = RunData(res.path)
    out = tmp_path / "rep"
    section = coordination.build(run, out)
    md = section.markdown
    for paper_value in ("| 25 |", "| 20 |", "| 47 |", "| 45 |", "| 23 |", "| 14 |"):
        assert paper_value.replace("| ", "|").replace(" |", "|") in md.replace(" ", "")
    assert "![trajectories](trajectories.png)" in md and (out / "trajectories.png").is_file()
    claims = {f.claim for f in section.findings}
    assert any("every home" in c for c in claims) and any("sharp" in c for c in claims)
    assert all(f.evidence for f in section.findings)
    assert all(f.held is None for f in section.findings if "Mann-Whitney" in f.evidence)  # 1 vs 1: untestable
    assert any("reconstruction" in a for a in section.assumptions)
    assert str(tmp_path) not in md
    assert_four_verdicts(section)
    first = (out / "trajectories.png").read_bytes()
    coordination.build(run, out)
    assert (out / "trajectories.png").read_bytes() == first
