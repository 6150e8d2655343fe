"""A report shows, beside each verdict, the verdict of its perturbed twin; a perturbed run never lands in reports/."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from legbots_cli.commands.report import do_report
from legbots_cli.execution.runner import run_experiment
from legbots_cli.report.stability import Twin
from legbots_cli.results.rundir import latest_runs
from legbots_cli.sim.perturbation import ENV_VAR

CASE = Path(__file__).resolve().parents[1] / "golden" / "qlearning_small" / "experiment.yaml"


def test_twin_note_known_answers() -> None:
    twin = Twin(run=None, perturbation_m=1e-9, verdicts={"a": "held", "b": "inconclusive"})  # type: ignore[arg-type]
    assert twin.note("a", "held") == "same"
    assert twin.note("b", "held") == "flips to inconclusive"
    assert twin.note("c", "held") == "n/a"


def test_report_shows_the_perturbed_twin_and_keeps_it_out_of_the_reports(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    runs = tmp_path / "runs"
    plain = run_experiment(CASE, runs, workers=1).path
    monkeypatch.setenv(ENV_VAR, "1e-9")
    perturbed = run_experiment(CASE, runs, workers=1).path
    monkeypatch.delenv(ENV_VAR)
    assert latest_runs(runs) == [plain]  # a perturbed run is nobody's latest run
    reports = tmp_path / "reports"
    (index,) = do_report([plain], runs, None, reports_root=reports, readme=tmp_path / "README.md")
    meta = json.loads((index.parent / "report.json").read_text())
    assert meta["perturbed_twin"].endswith(perturbed.name)
    assert all(v["perturbed"] == "same" or v["perturbed"].startswith("flips to ") for v in meta["verdicts"])
    assert "under a last-digit perturbation" in index.read_text()
    (p_index,) = do_report([perturbed], runs, None, reports_root=reports, readme=tmp_path / "README.md")
    assert p_index.parent.parent == reports / "perturbed"
