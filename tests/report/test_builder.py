"""Reports: built from run directories only, with provenance, and byte-identical when rebuilt."""

from pathlib import Path

from legbots_cli.contracts import ExitStatus
from legbots_cli.execution.runner import run_experiment
from tests.helpers import cli

TOY = Path(__file__).resolve().parents[1] / "fixtures" / "toy.yaml"


def test_report_traces_to_run_and_rebuilds_identically(tmp_path: Path) -> None:
    run = run_experiment(TOY, tmp_path / "runs").path
    r = cli("report", "--runs", str(tmp_path / "runs"), "--out", str(tmp_path / "rep"))
    assert r.code == ExitStatus.OK, r.err
    text = (tmp_path / "rep" / "toy" / "index.md").read_text()
    assert run.name in text and "root seed: 7" in text
    assert str(tmp_path) not in text
    first = {p.name: p.read_bytes() for p in (tmp_path / "rep").rglob("*") if p.is_file()}
    assert cli("report", str(run), "--out", str(tmp_path / "rep")).code == ExitStatus.OK
    second = {p.name: p.read_bytes() for p in (tmp_path / "rep").rglob("*") if p.is_file()}
    assert first == second
    assert "[toy](toy/index.md)" in (tmp_path / "rep" / "README.md").read_text()


def test_report_without_runs_exits_2(tmp_path: Path) -> None:
    assert cli("report", "--runs", str(tmp_path / "none"), "--out", str(tmp_path / "rep")).code == ExitStatus.BAD_INPUT
