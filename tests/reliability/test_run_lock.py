"""Run ids are unique under concurrency; a run being written by a live process cannot be resumed by another."""

from __future__ import annotations

import json
import multiprocessing as mp
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import pytest

from legbots_cli.config.errors import ConfigError
from legbots_cli.execution import runner
from legbots_cli.results.lock import RunLock
from legbots_cli.results.rundir import RunDir
from tests.helpers import cli

ROOT = Path(__file__).resolve().parents[2]
TOY = ROOT / "tests" / "fixtures" / "toy.yaml"


def _wait_for(predicate, what: str, limit_s: float = 120.0) -> None:
    """Poll until `predicate()` holds (a generous limit only so that a broken test cannot hang forever)."""
    end = time.monotonic() + limit_s
    while not predicate():
        if time.monotonic() > end:
            raise AssertionError(f"timed out waiting for {what}")
        time.sleep(0.05)


def _allocate_many(parent: str, n: int, q) -> None:  # a worker of the concurrency test
    q.put([RunDir.allocate(Path(parent), "20261213-000000-abcdef").name for _ in range(n)])


def test_allocate_is_unique_under_concurrency(tmp_path: Path) -> None:
    ctx = mp.get_context("fork")
    q = ctx.Queue()
    procs = [ctx.Process(target=_allocate_many, args=(str(tmp_path), 25, q)) for _ in range(4)]
    for p in procs:
        p.start()
    names = [n for _ in procs for n in q.get(timeout=120)]
    for p in procs:
        p.join()
    assert len(names) == 100 and len(set(names)) == 100
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted(names)


def test_identical_runs_in_the_same_second_get_distinct_ids(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(runner, "new_run_id", lambda h: "20261213-000000-" + h[:6])  # the same second, always
    a = runner.run_experiment(TOY, tmp_path, workers=1)
    b = runner.run_experiment(TOY, tmp_path, workers=1)
    assert a.status == b.status == "complete"
    assert a.path != b.path and b.path.name == a.path.name + "-2"
    pd.testing.assert_frame_equal(
        pd.read_parquet(a.path / "episodes.parquet"), pd.read_parquet(b.path / "episodes.parquet")
    )


def test_second_lock_is_refused_and_names_the_holder(tmp_path: Path) -> None:
    with RunLock(tmp_path):
        with pytest.raises(ConfigError, match=f"process {os.getpid()}"):
            RunLock(tmp_path).acquire()
    RunLock(tmp_path).acquire().release()  # free again once released


def _interrupted_run(tmp_path: Path) -> Path:
    """A toy run stopped after its first units (SIGTERM), so that a resume has work to do."""
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    p = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "legbots_cli",
            "run",
            str(TOY),
            "--out",
            str(tmp_path / "runs"),
            "--workers",
            "1",
            "--quiet",
            "--set",
            "delay_s=0.3",
        ],
        env=env,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
    )
    units = tmp_path / "runs" / "toy"
    _wait_for(lambda: any(units.glob("*/units/*/unit.json")), "a first unit")
    p.send_signal(signal.SIGTERM)
    assert p.wait(timeout=120) == 130
    (run,) = units.iterdir()
    assert json.loads((run / "manifest.json").read_text())["status"] == "interrupted"
    return run


def test_resume_is_refused_while_the_writer_lives_and_allowed_after_it_dies(tmp_path: Path) -> None:
    run = _interrupted_run(tmp_path)
    holder = subprocess.Popen(
        [
            sys.executable,
            "-c",
            (
                "import sys, time; from pathlib import Path; from legbots_cli.results.lock import RunLock; "
                "RunLock(Path(sys.argv[1])).acquire(); print('locked', flush=True); time.sleep(600)"
            ),
            str(run),
        ],
        env={**os.environ, "PYTHONPATH": str(ROOT)},
        stdout=subprocess.PIPE,
        text=True,
    )
    try:
        assert holder.stdout is not None and holder.stdout.readline().strip() == "locked"
        manifest = (run / "manifest.json").read_bytes()
        r = cli("run", "--resume", str(run), "--quiet")
        assert r.code == 2, r.out + r.err
        assert f"being written by process {holder.pid}" in r.err and len(r.err.strip().splitlines()) <= 2
        assert (run / "manifest.json").read_bytes() == manifest  # refused before the manifest was touched
    finally:
        holder.kill()  # kill -9: the kernel drops its lock; the stale .lock file stays behind
        holder.wait()
    assert (run / ".lock").is_file()
    r = cli("run", "--resume", str(run), "--quiet")
    assert r.code == 0, r.err
    assert json.loads((run / "manifest.json").read_text())["status"] == "complete"


def test_two_live_resumes_race_and_one_is_refused(tmp_path: Path) -> None:
    """A real `legbots run --resume` in another process is writing; a second one here is refused, then allowed."""
    run = _interrupted_run(tmp_path)
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    first = subprocess.Popen(
        [sys.executable, "-m", "legbots_cli", "run", "--resume", str(run), "--quiet"],
        env=env,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        start_new_session=True,  # its own process group, so its pool workers die with it
    )
    try:
        _wait_for(lambda: json.loads((run / "manifest.json").read_text()).get("resumed_utc"), "the first resume")
        r = cli("run", "--resume", str(run), "--quiet")
        alive = first.poll() is None
    finally:
        os.killpg(first.pid, signal.SIGKILL)  # kill -9 of the run and its workers: no orphan outlives the test
        first.wait()
    if alive:  # the first was still writing when the second asked (the usual case: ~10 units of 0.3 s remain)
        assert r.code == 2 and "being written by process" in r.err, r.out + r.err
    r = cli("run", "--resume", str(run), "--quiet")  # the first is dead: its stale lock is taken over
    assert r.code == 0, r.err
    assert json.loads((run / "manifest.json").read_text())["status"] == "complete"


def test_bare_run_id_resolves_under_runs(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(tmp_path)
    r = cli("run", str(TOY), "--workers", "1", "--quiet")
    assert r.code == 0, r.err
    run = Path(r.out.strip().splitlines()[-1])
    r = cli("run", "--resume", run.name, "--quiet")
    assert r.code == 0, r.err
    assert Path(r.out.strip().splitlines()[-1]).resolve() == run.resolve()


def _fork_child_holds_nothing(run: str, q) -> None:  # a forked "worker": it must not keep its parent's lock
    q.put("forked")
    import time as _t

    _t.sleep(600)


def test_a_forked_worker_does_not_keep_the_lock(tmp_path: Path) -> None:
    """Pool workers forked while a run is locked must not hold its lock after the run lets go of it."""
    ctx = mp.get_context("fork")
    q = ctx.Queue()
    lock = RunLock(tmp_path).acquire()
    child = ctx.Process(target=_fork_child_holds_nothing, args=(str(tmp_path), q))
    child.start()
    try:
        assert q.get(timeout=120) == "forked"
        with pytest.raises(ConfigError):  # still ours while we hold it
            RunLock(tmp_path).acquire()
        lock.release()
        RunLock(tmp_path).acquire().release()  # the live child does not hold it
    finally:
        child.kill()
        child.join()
