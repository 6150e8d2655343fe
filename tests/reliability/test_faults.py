"""Faults inside a run: a killed worker costs a retry of its unit, not the run; what happens twice fails that unit."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import pandas as pd

from legbots_cli.contracts import ExitStatus
from legbots_cli.execution.pool import WorkerPool
from legbots_cli.execution.runner import run_experiment, run_experiments

ROOT = Path(__file__).resolve().parents[2]
TOY = ROOT / "tests" / "fixtures" / "toy.yaml"


def _toy(tmp_path: Path, name: str, marks: Path, delay_s: float = 0.4, replicates: int = 4) -> Path:
    """A small toy experiment file whose units mark the worker running them (<marks>/<unit_id>.<pid>)."""
    marks.mkdir(parents=True, exist_ok=True)
    f = tmp_path / f"{name}.yaml"
    f.write_text(
        TOY.read_text()
        .replace("name: toy", f"name: {name}")
        .replace("replicates: 3", f"replicates: {replicates}")
        .replace("n: 4", f"n: 4\n  delay_s: {delay_s}\n  mark_dir: {marks}")
    )
    return f


def _marks(marks: Path) -> list[tuple[str, int]]:
    """(unit id, worker pid) of every unit started so far, oldest first."""
    files = sorted(marks.iterdir(), key=lambda p: p.stat().st_mtime_ns)
    return [(p.stem, int(p.suffix[1:])) for p in files]


def _wait(pred, timeout: float = 60.0):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        got = pred()
        if got:
            return got
        time.sleep(0.02)
    raise AssertionError("timed out")


def _start(exp: Path, out: Path, *extra: str) -> subprocess.Popen:
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    cmd = [sys.executable, "-m", "legbots_cli", "run", str(exp), "--out", str(out), "--workers", "2", *extra]
    return subprocess.Popen(
        cmd, cwd=ROOT, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, start_new_session=True
    )


def _episodes(run: Path) -> pd.DataFrame:
    return pd.read_parquet(run / "episodes.parquet")


def _no_temp(run: Path) -> None:
    assert not list(run.rglob(".tmp-*")) and not list(run.rglob(".*.tmp")), sorted(run.rglob(".*"))


def test_a_killed_worker_costs_a_retry_of_its_unit_and_the_tables_do_not_change(tmp_path: Path) -> None:
    exp = _toy(tmp_path, "toy", tmp_path / "marks")
    proc = _start(exp, tmp_path / "runs", "-q")
    uid, pid = _wait(lambda: _marks(tmp_path / "marks"))[0]
    assert pid != proc.pid
    os.kill(pid, signal.SIGKILL)  # as the OOM killer or a segfault would
    out, err = proc.communicate(timeout=120)
    assert proc.returncode == 0, err
    assert f"worker {pid} died (SIGKILL) running unit {uid}" in err
    run = Path(out.split()[-1])
    m = json.loads((run / "manifest.json").read_text())
    assert m["status"] == "complete"
    by_id = {u["unit_id"]: u for u in m["units"]}
    assert by_id[uid]["worker_deaths"] == ["SIGKILL"] and by_id[uid]["status"] == "complete"
    assert sum("worker_deaths" in u for u in m["units"]) == 1  # the other units went on untouched
    assert [p for u, p in _marks(tmp_path / "marks") if u == uid][-1] != pid  # a new worker ran it
    _no_temp(run)
    clean = run_experiment(exp, tmp_path / "clean", workers=1)  # no fault, one process
    pd.testing.assert_frame_equal(_episodes(run), _episodes(clean.path))
    for q in (clean.path / "units").glob("*/q.npy"):
        assert (run / "units" / q.parent.name / "q.npy").read_bytes() == q.read_bytes()


def test_a_unit_whose_retry_dies_too_fails_alone_naming_the_signal_then_resume_completes(tmp_path: Path) -> None:
    exp = _toy(tmp_path, "toy", tmp_path / "marks")
    proc = _start(exp, tmp_path / "runs")  # with the progress bar: its thread makes the new worker a spawned one
    uid, pid = _wait(lambda: _marks(tmp_path / "marks"))[0]
    os.kill(pid, signal.SIGKILL)
    retry = _wait(lambda: [p for u, p in _marks(tmp_path / "marks") if u == uid and p != pid])[0]
    os.kill(retry, signal.SIGKILL)
    out, err = proc.communicate(timeout=120)
    assert proc.returncode == ExitStatus.UNIT_FAILED, err
    run = Path(out.split()[-1])
    last = err.strip().splitlines()[-1]
    assert f"unit {uid} failed" in last and "SIGKILL then SIGKILL" in last
    assert f"legbots run --resume {run}" in last
    m = json.loads((run / "manifest.json").read_text())
    assert m["status"] == "failed"
    states = {u["unit_id"]: u["status"] for u in m["units"]}
    assert states.pop(uid) == "failed" and set(states.values()) == {"complete"}  # every other unit finished
    _no_temp(run)
    resumed = run_experiment("", tmp_path / "runs", resume=run)
    assert resumed.status == "complete" and resumed.n_run == 1
    clean = run_experiment(exp, tmp_path / "clean", workers=1)
    pd.testing.assert_frame_equal(_episodes(run), _episodes(clean.path))


def test_reproduce_stream_survives_a_killed_worker(tmp_path: Path) -> None:
    """`legbots reproduce` streams every experiment through one pool (runner.run_experiments): a worker killed
    there costs a retry too, and every run directory equals the one a separate, fault-free run writes."""
    marks = tmp_path / "marks"
    files = [_toy(tmp_path, n, marks, delay_s=0.3, replicates=2) for n in ("toy_a", "toy_b")]
    killed: list[tuple[str, int]] = []

    def killer() -> None:
        uid, pid = _wait(lambda: _marks(marks))[0]
        killed.append((uid, pid))
        os.kill(pid, signal.SIGKILL)

    t = threading.Thread(target=killer)
    notes: list[str] = []

    from legbots_cli.execution.runner import Progress

    class Notes(Progress):
        def note(self, message: str) -> None:
            notes.append(message)

    with WorkerPool(2, ["toy"]) as pool:
        t.start()  # a live thread in this process: the replacement worker is spawned, not forked
        outs = run_experiments(files, tmp_path / "s", pool, progress=Notes())
    t.join()
    assert [o.status for o in outs] == ["complete", "complete"]
    ((uid, pid),) = killed
    assert any(f"worker {pid} died (SIGKILL) running unit {uid}" in n for n in notes)
    deaths = [
        u for o in outs for u in json.loads((o.path / "manifest.json").read_text())["units"] if "worker_deaths" in u
    ]
    assert [u["unit_id"] for u in deaths] == [uid]
    for f, o in zip(files, outs, strict=True):
        one = run_experiment(f, tmp_path / "one", workers=1)
        pd.testing.assert_frame_equal(_episodes(o.path), _episodes(one.path))
        _no_temp(o.path)


def test_a_stopped_worker_is_killed_past_the_unit_timeout_and_its_unit_retried(tmp_path: Path) -> None:
    """A worker that hangs without dying (SIGSTOP: a PyBullet call that never returns) is killed once its unit
    runs past --unit-timeout; the unit is retried once with the same seed and the tables equal a fault-free run."""
    exp = _toy(tmp_path, "toy", tmp_path / "marks")
    proc = _start(exp, tmp_path / "runs", "-q", "--unit-timeout", "8")
    uid, pid = _wait(lambda: _marks(tmp_path / "marks"))[0]
    os.kill(pid, signal.SIGSTOP)
    out, err = proc.communicate(timeout=180)
    assert proc.returncode == 0, err
    assert f"worker {pid} died (timeout 8 s) running unit {uid}; a new worker runs it again (same seed)" in err
    run = Path(out.split()[-1])
    m = json.loads((run / "manifest.json").read_text())
    assert m["status"] == "complete"
    by_id = {u["unit_id"]: u for u in m["units"]}
    assert by_id[uid]["worker_deaths"] == ["timeout 8 s"] and by_id[uid]["status"] == "complete"
    assert sum("worker_deaths" in u for u in m["units"]) == 1
    assert [p for u, p in _marks(tmp_path / "marks") if u == uid][-1] != pid  # a new worker ran it
    _no_temp(run)
    clean = run_experiment(exp, tmp_path / "clean", workers=1)
    pd.testing.assert_frame_equal(_episodes(run), _episodes(clean.path))
    for q in (clean.path / "units").glob("*/q.npy"):
        assert (run / "units" / q.parent.name / "q.npy").read_bytes() == q.read_bytes()


def test_a_unit_past_its_timeout_twice_fails_alone_in_one_line(tmp_path: Path) -> None:
    exp = _toy(tmp_path, "toy", tmp_path / "marks")
    proc = _start(exp, tmp_path / "runs", "--unit-timeout", "4")
    uid, pid = _wait(lambda: _marks(tmp_path / "marks"))[0]
    os.kill(pid, signal.SIGSTOP)
    retry = _wait(lambda: [p for u, p in _marks(tmp_path / "marks") if u == uid and p != pid], timeout=120)[0]
    os.kill(retry, signal.SIGSTOP)
    out, err = proc.communicate(timeout=180)
    assert proc.returncode == ExitStatus.UNIT_FAILED, err
    run = Path(out.split()[-1])
    last = err.strip().splitlines()[-1]
    assert f"unit {uid} failed: its worker died twice (timeout 4 s then timeout 4 s)" in last
    assert "--unit-timeout" in last and f"legbots run --resume {run}" in last
    m = json.loads((run / "manifest.json").read_text())
    states = {u["unit_id"]: u["status"] for u in m["units"]}
    assert states.pop(uid) == "failed" and set(states.values()) == {"complete"}
    _no_temp(run)


def test_a_retried_unit_counts_its_episodes_once(tmp_path: Path) -> None:
    """The progress bar's count: a unit killed after it reported some episodes and run again counts each episode
    once, so the total is the run's, never more."""
    exp = tmp_path / "toy.yaml"
    exp.write_text(
        TOY.read_text()
        .replace("replicates: 3", "replicates: 1")
        .replace("n: 4", "n: 4\n  delay_s: 2.0\n  tick_first: true")
    )
    from legbots_cli.execution.runner import Progress

    class Count(Progress):
        n = 0

        def episodes(self, n: int) -> None:
            Count.n += n

    with WorkerPool(1, ["toy"]) as pool:

        def killer() -> None:
            _wait(lambda: 2 <= Count.n < 4)  # the first unit has reported some of its 4 episodes, not all
            os.kill(pool.pids()[0], signal.SIGKILL)

        t = threading.Thread(target=killer)
        t.start()
        (out,) = run_experiments([exp], tmp_path / "s", pool, progress=Count())
    t.join()
    assert out.status == "complete"
    assert sum("worker_deaths" in u for u in json.loads((out.path / "manifest.json").read_text())["units"]) == 1
    assert Count.n == 2 * 4  # two units of 4 episodes
