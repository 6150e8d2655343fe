"""Committed reports only from runs that are what they say (issue 29, item 1): a run that is not its experiment's
paper profile as filed is reported into reports/local/<experiment>/<run-id>/, never over the paper reports."""

from __future__ import annotations

import hashlib
import json
import shutil
from pathlib import Path

import pytest

from legbots_cli.commands.report import do_report
from legbots_cli.config.paths import project_root
from legbots_cli.contracts import ExitStatus
from legbots_cli.execution.runner import run_experiment
from legbots_cli.report.filed import departures
from legbots_cli.results.run import RunData
from tests.helpers import cli

TOY = Path(__file__).resolve().parents[1] / "fixtures" / "toy.yaml"


def _snapshot(root: Path) -> dict[str, str]:
    """Every file under `root` but local/, by its SHA-256."""
    return {
        str(p.relative_to(root)): hashlib.sha256(p.read_bytes()).hexdigest()
        for p in sorted(root.rglob("*"))
        if p.is_file() and p.relative_to(root).parts[0] != "local"
    }


def test_a_one_replicate_run_leaves_the_paper_reports_untouched(tmp_path: Path) -> None:
    reports, readme = tmp_path / "reports", tmp_path / "README.md"
    readme.write_text("top\n<!-- results:begin -->\nold\n<!-- results:end -->\n")
    paper = run_experiment(TOY, tmp_path / "runs", workers=1).path
    do_report([paper], tmp_path / "runs", None, reports_root=reports, readme=readme)
    assert json.loads((reports / "toy" / "report.json").read_text())["as_filed"] is True
    before, readme_before = _snapshot(reports), readme.read_text()
    small = run_experiment(TOY, tmp_path / "runs", replicates=1, workers=1).path
    (index,) = do_report([small], tmp_path / "runs", None, reports_root=reports, readme=readme)
    assert index == reports / "local" / "toy" / small.name / "index.md"
    assert _snapshot(reports) == before and readme.read_text() == readme_before
    text = index.read_text()
    assert "Not the paper profile as filed" in text and "--replicates 1 (the file says 3)" in text
    meta = json.loads((index.parent / "report.json").read_text())
    assert meta["as_filed"] is False and meta["departures"] == ["--replicates 1 (the file says 3)"]


def test_the_command_says_where_it_wrote(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    run = run_experiment(TOY, tmp_path / "runs", overrides=["n=2"], workers=1).path
    monkeypatch.chdir(tmp_path)
    r = cli("report", str(run))
    assert r.code == ExitStatus.OK, r.err
    where = Path("reports") / "local" / "toy" / run.name
    err = " ".join(r.err.split())  # the console wraps long lines
    assert f"report {where / 'index.md'} (not the paper profile as filed: --set n=2; reports/ untouched)" in err
    assert r.out.strip().splitlines()[-1] == str(where)
    assert not (tmp_path / "reports" / "toy").exists() and not (tmp_path / "reports" / "README.md").exists()


def test_departures_name_every_override(tmp_path: Path) -> None:
    seeded = RunData(run_experiment(TOY, tmp_path / "runs", seed=8, overrides=["mu=[0.5]"], workers=1).path)
    assert departures(seeded) == ["--set mu=[0.5]", "--seed 8 (the file says 7)"]
    same = RunData(run_experiment(TOY, tmp_path / "runs", seed=7, replicates=3, workers=1).path)
    assert departures(same) == []  # asking for what the file says is the file
    quick = RunData(run_experiment(TOY, tmp_path / "runs", profile="quick", workers=1).path)
    assert departures(quick) == []  # the quick profile as filed (reported into reports/quick/)
    assert departures(same, require_project=True)[-1].startswith("toy is not an experiment of ")


def test_an_edited_copy_of_a_project_experiment_is_not_that_experiment(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    home = tmp_path / "home"
    (home / "experiments").mkdir(parents=True)
    (home / "experiments" / "toy.yaml").write_text(TOY.read_text())
    edited = tmp_path / "toy.yaml"
    edited.write_text(TOY.read_text().replace("n: 4", "n: 5"))
    monkeypatch.setenv("LEGBOTS_HOME", str(home))
    run = RunData(run_experiment(edited, tmp_path / "runs", workers=1).path)
    assert departures(run) == [f"params differ from {home / 'experiments' / 'toy.yaml'}"]
    as_filed = RunData(run_experiment(home / "experiments" / "toy.yaml", tmp_path / "runs", workers=1).path)
    assert departures(as_filed, require_project=True) == []


def test_the_project_reports_refuse_a_run_that_is_not_as_filed(tmp_path: Path) -> None:
    reports = project_root() / "reports"
    before = _snapshot(reports)
    run = run_experiment(TOY, tmp_path / "runs", replicates=1, workers=1).path
    r = cli("report", str(run), "--out", str(reports))
    assert r.code == ExitStatus.BAD_INPUT
    err = " ".join(r.err.split())  # the console wraps long lines
    assert "holds the committed paper reports" in err and "--replicates 1 (the file says 3)" in err
    assert _snapshot(reports) == before


def test_in_the_checkout_a_small_run_and_report_change_no_committed_file(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """The issue's check, as a user runs it: `legbots report RUN` in the checkout, then nothing under reports/
    but the ignored reports/local/ has changed (the folder it made is removed afterwards)."""
    root = project_root()
    before = _snapshot(root / "reports")
    run = run_experiment(TOY, tmp_path / "runs", replicates=1, workers=1).path
    monkeypatch.chdir(root)
    made = root / "reports" / "local" / "toy" / run.name
    try:
        r = cli("report", str(run))
        assert r.code == ExitStatus.OK, r.err
        assert (made / "index.md").is_file()
        assert _snapshot(root / "reports") == before
    finally:
        shutil.rmtree(made, ignore_errors=True)
        for d in (made.parent, made.parent.parent):  # the folders this test made, if now empty
            if d.is_dir() and not any(d.iterdir()):
                d.rmdir()
