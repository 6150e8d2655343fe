"""The CLI helps a newcomer: --version, describe, --dry-run, runs, unknown keys with a nearest match, all errors."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

from tests.helpers import cli

ROOT = Path(__file__).resolve().parents[2]
TOY = ROOT / "tests" / "fixtures" / "toy.yaml"


@pytest.fixture(autouse=True)
def wide_terminal(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("COLUMNS", "250")  # rich tables fold long cells on a narrow terminal


def test_version_prints_and_exits_0() -> None:
    r = cli("--version")
    assert r.code == 0 and re.fullmatch(r"legbots \d+\.\d+\.\d+\S*\n", r.out)


def test_describe_lists_parameters_with_type_range_default_and_units() -> None:
    r = cli("describe", "table1_coordination")
    assert r.code == 0, r.err
    assert "task: reach_target" in r.out
    assert "units: paper 6 conditions x 10 replicates = 60" in r.out
    assert "units: quick 6 conditions x 2 replicates = 12" in r.out
    row = next(line for line in r.out.splitlines() if " timeout_s " in line)
    assert "float" in row and "> 0.0, <= 3600.0" in row and "120.0" in row and "60.0" in row  # quick's value
    assert "subsumption | motor_schema" in " ".join(r.out.split())  # a Literal's choices (wrapped at 80 columns)


def test_describe_unknown_experiment_is_exit_2() -> None:
    r = cli("describe", "no_such_experiment")
    assert r.code == 2 and "unknown experiment" in r.err


def test_dry_run_prints_units_and_writes_nothing(tmp_path: Path) -> None:
    out = tmp_path / "runs"
    r = cli("run", str(TOY), "--out", str(out), "--dry-run", "--profile", "quick")
    assert r.code == 0, r.err
    assert "4 units would run" in r.err
    assert len(re.findall(r"\b[0-9a-f]{12}\b", r.out)) == 4  # one unit id per line
    assert not out.exists()


def test_unknown_set_key_names_valid_keys_and_nearest_match(tmp_path: Path) -> None:
    r = cli("run", str(TOY), "--out", str(tmp_path), "--set", "shfit=1")
    assert r.code == 2
    assert "did you mean 'shift'?" in r.err and "valid: seed, replicates, title, mu, shift, n" in r.err
    assert not any(tmp_path.iterdir())


def test_a_file_with_several_errors_reports_each_on_its_line(tmp_path: Path) -> None:
    f = tmp_path / "bad.yaml"
    f.write_text("name: bad\ntask: toy\nreplicates: 0\ngrid:\n  mu: [0.0, 99.0]\nparams:\n  n: 0\n  nn: 3\n")
    r = cli("validate", str(f))
    assert r.code == 2
    lines = [x for x in r.err.splitlines() if x.strip()]
    assert len(lines) == 4, r.err
    expected = [(3, "replicates"), (5, "grid.mu.1"), (7, "params.n"), (8, "params.nn")]
    for line, (ln, field) in zip(sorted(lines), expected, strict=True):
        assert line.startswith(f"error: {f}:{ln}: {field}: "), line
    assert "did you mean 'n'?" in r.err


def test_runs_lists_status_units_profile_seed_and_incomplete(tmp_path: Path) -> None:
    assert cli("run", str(TOY), "--out", str(tmp_path), "-q", "--profile", "quick").code == 0
    r = cli("run", str(TOY), "--out", str(tmp_path), "-q", "--set", "fail_replicate=1")
    assert r.code == 3
    listing = cli("runs", "--out", str(tmp_path))
    assert listing.code == 0, listing.err
    words = listing.out.split()  # the table's layout follows the terminal's width: read its words, not its rows
    for word in ("complete", "4/4", "quick", "7", "failed", "4/6", "(2", "failed)", "paper"):
        assert word in words, (word, listing.out)
    manifests = {m.parent: json.loads(m.read_text())["status"] for m in tmp_path.glob("toy/*/manifest.json")}
    (failed_dir,) = [d for d, status in manifests.items() if status == "failed"]
    (complete_dir,) = [d for d, status in manifests.items() if status == "complete"]
    assert failed_dir.name in listing.out and complete_dir.name in listing.out
    incomplete = cli("runs", "toy", "--out", str(tmp_path), "--incomplete")
    assert incomplete.code == 0
    assert failed_dir.name in incomplete.out and complete_dir.name not in incomplete.out


def test_help_texts_have_no_type_noise_and_workers_reads_one_per_core() -> None:
    for cmd in (
        [],
        ["run"],
        ["validate"],
        ["report"],
        ["compare"],
        ["list"],
        ["bench"],
        ["reproduce"],
        ["describe"],
        ["runs"],
    ):
        r = cli(*cmd, "--help")
        assert r.code == 0
        assert "<bool>" not in r.out and "<list[" not in r.out and "<str>" not in r.out, (cmd, r.out)
    assert "one per core" in " ".join(cli("run", "--help").out.split())  # however the help wraps
    assert "--install-completion" in cli("--help").out
