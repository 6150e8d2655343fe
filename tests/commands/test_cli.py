"""The CLI's own behaviour: exit statuses, results on stdout and messages on stderr, the run directory last."""

from __future__ import annotations

from pathlib import Path

from legbots_cli.contracts import ExitStatus
from tests.helpers import cli

TOY = Path(__file__).resolve().parents[1] / "fixtures" / "toy.yaml"


def test_exit_statuses_are_the_documented_codes() -> None:
    assert [int(s) for s in ExitStatus] == [0, 1, 2, 3, 130]


def test_run_prints_only_the_run_directory_on_stdout(tmp_path: Path) -> None:
    r = cli("run", str(TOY), "--out", str(tmp_path), "-q")
    assert r.code == ExitStatus.OK, r.err
    lines = r.out.strip().splitlines()
    assert len(lines) == 1 and Path(lines[-1]).is_dir() and (Path(lines[-1]) / "manifest.json").is_file()
    assert Path(lines[-1]).parent == tmp_path / "toy"
    assert "units" in r.err  # the summary is a message: stderr


def test_bad_input_is_one_line_on_stderr_exit_2_nothing_written(tmp_path: Path) -> None:
    out = tmp_path / "runs"
    r = cli("run", str(TOY), "--out", str(out), "--set", "mu=50")
    assert r.code == ExitStatus.BAD_INPUT
    assert r.out == ""
    err = r.err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("error: ") and "mu" in err[0]
    assert not out.exists() or not any(out.iterdir())


def test_unknown_command_argument_is_bad_input(tmp_path: Path) -> None:
    assert cli("bench", "no_such_bench").code == ExitStatus.BAD_INPUT
    assert cli("list", "gadgets").code == ExitStatus.BAD_INPUT
    assert cli("run", str(TOY), "--out", str(tmp_path), "--profile", "fast").code == ExitStatus.BAD_INPUT


def test_failed_unit_exit_3_still_prints_the_run_directory_last(tmp_path: Path) -> None:
    r = cli("run", str(TOY), "--out", str(tmp_path), "-q", "--set", "fail_replicate=0")
    assert r.code == ExitStatus.UNIT_FAILED
    run_dir = Path(r.out.strip().splitlines()[-1])
    assert (run_dir / "manifest.json").is_file()
    assert "--resume" in r.err


def test_compare_difference_is_exit_1(tmp_path: Path) -> None:
    a = Path(cli("run", str(TOY), "--out", str(tmp_path / "a"), "-q").out.strip().splitlines()[-1])
    b = Path(cli("run", str(TOY), "--out", str(tmp_path / "b"), "-q", "--set", "shift=3").out.strip().splitlines()[-1])
    assert cli("compare", str(a), str(a)).code == ExitStatus.OK
    assert cli("compare", str(a), str(b), "--atol", "0.01").code == ExitStatus.DIFFERENCE


def test_list_reads_the_one_registry() -> None:
    r = cli("list", "tasks")
    assert r.code == ExitStatus.OK
    for name in ("reach_target", "q_navigation", "hexapod_walk", "gait_learning", "toy"):
        assert name in r.out
    r = cli("list", "benchmarks")
    assert r.code == ExitStatus.OK and "sim" in r.out and "table1" in r.out
