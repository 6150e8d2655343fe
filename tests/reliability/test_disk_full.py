"""A full disk or an unwritable output stops a run in one line, marked failed and resumable, with no temp folders."""

from __future__ import annotations

import errno
import json
import os
import subprocess
import sys
import uuid
from pathlib import Path

import pandas as pd
import pyarrow.parquet as pq
import pytest

from legbots_cli.contracts import ExitStatus
from legbots_cli.execution.runner import run_experiment
from legbots_cli.results import atomic
from tests.helpers import cli

ROOT = Path(__file__).resolve().parents[2]
TOY = ROOT / "tests" / "fixtures" / "toy.yaml"


def _toy(folder: Path, blob_kb: int = 0, replicates: int = 6) -> Path:
    """The toy experiment, 2 x `replicates` units, each with a `blob_kb` blob (to fill a disk)."""
    folder.mkdir(parents=True, exist_ok=True)
    f = folder / "toy.yaml"
    f.write_text(
        TOY.read_text()
        .replace("replicates: 3", f"replicates: {replicates}")
        .replace("n: 4", f"n: 4\n  blob_kb: {blob_kb}")
    )
    return f


def _errors(err: str) -> list[str]:
    return [line for line in err.splitlines() if line.startswith("error:")]


def _no_litter(run: Path) -> None:
    assert not list(run.rglob(".tmp-*")) and not list(run.rglob(".*.tmp")), sorted(run.rglob(".*"))


def _manifest(run: Path) -> dict:
    return json.loads((run / "manifest.json").read_text())


@pytest.fixture
def small_tmpfs(tmp_path: Path):
    """A 600 kB tmpfs (root and a kernel that allows it; else the test is skipped), unmounted after."""
    mnt = tmp_path / "mnt"
    mnt.mkdir()
    r = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=600k", "tmpfs", str(mnt)], capture_output=True, text=True)
    if r.returncode != 0:
        pytest.skip(f"cannot mount a tmpfs here: {r.stderr.strip()}")
    try:
        yield mnt
    finally:
        subprocess.run(["umount", "-l", str(mnt)], check=False)


def test_a_full_tmpfs_stops_the_run_in_one_line_failed_resumable_and_clean(tmp_path: Path, small_tmpfs: Path) -> None:
    exp = _toy(tmp_path / "exp", blob_kb=100)  # 12 units of about 110 kB on 600 kB
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    cmd = [sys.executable, "-m", "legbots_cli", "run", str(exp), "--out", str(small_tmpfs), "--workers", "2", "-q"]
    proc = subprocess.run(cmd, cwd=ROOT, env=env, capture_output=True, text=True, timeout=120)
    assert proc.returncode == ExitStatus.UNIT_FAILED, proc.stderr
    (run,) = (small_tmpfs / "toy").iterdir()
    (line,) = _errors(proc.stderr)  # one line, not a traceback or one per unit
    assert f"no space left on device for {run} (" in line and "kB free" in line
    assert "the rest of the run needs about" in line and f"legbots run --resume {run}" in line
    m = _manifest(run)
    assert m["status"] == "failed" and "no space left" in m["error"]
    done = sum(u["status"] == "complete" for u in m["units"])
    assert 0 < done < 12 and all(u["status"] in ("complete", "pending") for u in m["units"])
    _no_litter(run)

    subprocess.run(["mount", "-o", "remount,size=16m", str(small_tmpfs)], check=True)  # space freed
    r = subprocess.run(
        [sys.executable, "-m", "legbots_cli", "run", "--resume", str(run), "--workers", "2", "-q"],
        cwd=ROOT,
        env=env,
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert r.returncode == 0, r.stderr
    assert _manifest(run)["status"] == "complete" and "error" not in _manifest(run)
    _no_litter(run)
    clean = run_experiment(exp, tmp_path / "clean", workers=1)
    pd.testing.assert_frame_equal(
        pd.read_parquet(run / "episodes.parquet"), pd.read_parquet(clean.path / "episodes.parquet")
    )


def _failing_writes(monkeypatch, after: int, err: int) -> dict:
    """pyarrow's write_table raises OSError(err) from its `after`+1-th call on (a unit's table write)."""
    real = pq.write_table
    state = {"calls": 0, "on": True}

    def write_table(table, where, *args, **kwargs):
        state["calls"] += 1
        if state["on"] and state["calls"] > after:
            raise OSError(err, os.strerror(err), str(where))
        return real(table, where, *args, **kwargs)

    monkeypatch.setattr(pq, "write_table", write_table)
    return state


def test_a_disk_full_on_a_unit_write_injected(tmp_path: Path, monkeypatch) -> None:
    exp = _toy(tmp_path / "exp")
    state = _failing_writes(monkeypatch, after=3, err=errno.ENOSPC)
    r = cli("run", str(exp), "--out", str(tmp_path / "runs"), "-q", "--workers", "1")
    assert r.code == ExitStatus.UNIT_FAILED, r.err
    (run,) = (tmp_path / "runs" / "toy").iterdir()
    (line,) = _errors(r.err)
    assert f"no space left on device for {run}" in line and f"legbots run --resume {run}" in line
    m = _manifest(run)
    assert m["status"] == "failed" and [u["status"] for u in m["units"]].count("complete") == 3
    assert not any(u["status"] == "failed" for u in m["units"])  # the disk failed, not a unit
    _no_litter(run)
    state["on"] = False  # space freed
    r = cli("run", "--resume", str(run), "-q", "--workers", "1")
    assert r.code == 0, r.err
    clean = run_experiment(exp, tmp_path / "clean", workers=1)
    pd.testing.assert_frame_equal(
        pd.read_parquet(run / "episodes.parquet"), pd.read_parquet(clean.path / "episodes.parquet")
    )


def test_an_unwritable_output_injected(tmp_path: Path, monkeypatch) -> None:
    exp = _toy(tmp_path / "exp")
    _failing_writes(monkeypatch, after=0, err=errno.EACCES)
    r = cli("run", str(exp), "--out", str(tmp_path / "runs"), "-q", "--workers", "1")
    assert r.code == ExitStatus.UNIT_FAILED, r.err
    (run,) = (tmp_path / "runs" / "toy").iterdir()
    (line,) = _errors(r.err)
    assert f"cannot write to {run}: Permission denied" in line and f"legbots run --resume {run}" in line
    assert _manifest(run)["status"] == "failed"
    _no_litter(run)


def test_a_disk_full_on_the_manifest_write_uses_the_reserve(tmp_path: Path, monkeypatch) -> None:
    """The manager's own writes: while the run's reserve exists the disk is 'full' for the manifest after two
    units; giving the reserve back is what lets the failed manifest be written."""
    exp = _toy(tmp_path / "exp")
    real = atomic.write_bytes
    calls = {"n": 0}

    def write_bytes(path: Path, data: bytes) -> None:
        if path.name == "manifest.json":
            calls["n"] += 1
            if calls["n"] > 4 and (path.parent / ".reserve").exists():
                raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC), str(path.parent / f".x{uuid.uuid4().hex}"))
        real(path, data)

    monkeypatch.setattr(atomic, "write_bytes", write_bytes)
    r = cli("run", str(exp), "--out", str(tmp_path / "runs"), "-q", "--workers", "1")
    assert r.code == ExitStatus.UNIT_FAILED, r.err
    (run,) = (tmp_path / "runs" / "toy").iterdir()
    (line,) = _errors(r.err)
    assert f"no space left on device for {run}" in line and "could not be updated" not in line
    assert _manifest(run)["status"] == "failed"
    _no_litter(run)
    monkeypatch.setattr(atomic, "write_bytes", real)
    assert run_experiment("", tmp_path / "runs", resume=run).status == "complete"


def test_a_manifest_that_cannot_be_written_at_all_is_said_in_the_line(tmp_path: Path, monkeypatch) -> None:
    exp = _toy(tmp_path / "exp")
    real = atomic.write_bytes
    calls = {"n": 0}

    def write_bytes(path: Path, data: bytes) -> None:
        if path.name == "manifest.json":
            calls["n"] += 1
            if calls["n"] > 3:  # the disk stays full, reserve or not
                raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC), str(path))
        real(path, data)

    monkeypatch.setattr(atomic, "write_bytes", write_bytes)
    r = cli("run", str(exp), "--out", str(tmp_path / "runs"), "-q", "--workers", "1")
    assert r.code == ExitStatus.UNIT_FAILED, r.err
    (run,) = (tmp_path / "runs" / "toy").iterdir()
    (line,) = _errors(r.err)
    assert "the manifest could not be updated: it still says running; resume works the same" in line
    assert _manifest(run)["status"] == "running"
    _no_litter(run)
    monkeypatch.setattr(atomic, "write_bytes", real)
    assert run_experiment("", tmp_path / "runs", resume=run).status == "complete"


def test_a_full_disk_in_the_reproduce_stream_fails_every_unsealed_run_in_one_line(tmp_path: Path) -> None:
    """runner.run_experiments (`legbots reproduce`): a worker's ENOSPC stops the stream; every run not yet sealed
    is marked failed, no temp folder is left, and each resumes to complete. The disk is 'full' for unit writes
    while a flag file exists (the workers are forked: they see the same file system)."""
    from legbots_cli.execution.faults import RunFailed
    from legbots_cli.execution.pool import WorkerPool
    from legbots_cli.execution.runner import run_experiments

    flag = tmp_path / "full"
    files = []
    for name in ("toy_a", "toy_b"):
        f = tmp_path / "exp" / f"{name}.yaml"
        f.parent.mkdir(exist_ok=True)
        f.write_text(TOY.read_text().replace("name: toy", f"name: {name}").replace("n: 4", "n: 4\n  delay_s: 0.2"))
        files.append(f)
    real = pq.write_table

    def write_table(table, where, *args, **kwargs):
        if flag.exists() and "/units/" in str(where):
            raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC), str(where))
        return real(table, where, *args, **kwargs)

    flag.touch()
    mp = pytest.MonkeyPatch()
    mp.setattr(pq, "write_table", write_table)
    try:
        with pytest.raises(RunFailed) as e, WorkerPool(2, ["toy"]) as pool:
            run_experiments(files, tmp_path / "runs", pool)
    finally:
        mp.undo()
    assert "no space left on device for" in str(e.value) and "legbots run --resume" in str(e.value)
    assert "(and 1 more unsealed runs under" in str(e.value)
    runs = sorted((tmp_path / "runs").glob("toy_*/*"))
    assert len(runs) == 2
    for run in runs:
        assert _manifest(run)["status"] == "failed" and "no space left" in _manifest(run)["error"]
        _no_litter(run)
    flag.unlink()
    for run in runs:
        assert run_experiment("", tmp_path / "runs", resume=run, workers=2).status == "complete"
