"""Golden result sets: rerun each tests/golden/<case>/experiment.yaml and compare it with its committed tables."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

from legbots_cli.execution.runner import run_experiment
from legbots_cli.results.compare import Tolerance, compare_runs

HERE = Path(__file__).resolve().parent
CASES = sorted(p.name for p in HERE.iterdir() if (p / "experiment.yaml").is_file() and (p / "expected").is_dir())


@pytest.mark.parametrize("case", CASES)
def test_golden(case: str, tmp_path: Path) -> None:
    """Same code and seed -> medians within the case's stated tolerance (tolerance.yaml) of the golden set."""
    spec = yaml.safe_load((HERE / case / "tolerance.yaml").read_text())
    out = run_experiment(HERE / case / "experiment.yaml", tmp_path, workers=2)
    assert out.status == "complete"
    df = compare_runs(
        out.path,
        HERE / case / "expected",
        Tolerance(rtol=float(spec["rtol"]), atol=float(spec["atol"])),
        spec.get("tables"),
    )
    bad = df[~df["ok"]]
    assert len(df) > 0
    assert bad.empty, bad.to_string()
