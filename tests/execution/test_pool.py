"""The warm worker pool: no process outlives a finished or killed `legbots run --workers 2`; longest units first."""

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

from legbots_cli.execution.pool import WorkerPool, unit_cost
from legbots_cli.execution.runner import run_experiment

ROOT = Path(__file__).resolve().parents[2]
TOY = ROOT / "tests" / "fixtures" / "toy.yaml"


def _group_alive(pgid: int) -> bool:
    try:
        os.killpg(pgid, 0)
    except ProcessLookupError:
        return False
    return True


def _start(tmp_path: Path, *extra: str) -> subprocess.Popen:
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    cmd = [sys.executable, "-m", "legbots_cli", "run", str(TOY), "--out", str(tmp_path), "-q", "--workers", "2", *extra]
    return subprocess.Popen(
        cmd, cwd=ROOT, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, start_new_session=True
    )  # its own process group, which must be empty at its exit


def test_finished_run_leaves_no_process_in_its_group(tmp_path: Path) -> None:
    proc = _start(tmp_path)
    _, err = proc.communicate(timeout=120)
    assert proc.returncode == 0, err
    assert not _group_alive(proc.pid)


def test_killed_run_reaps_its_workers_before_it_returns(tmp_path: Path) -> None:
    proc = _start(tmp_path, "--set", "delay_s=0.5", "--replicates", "8")
    units = tmp_path / "toy"
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline and len(list(units.glob("*/units/*/unit.json"))) < 2:
        time.sleep(0.05)
    proc.send_signal(signal.SIGTERM)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 130, err
    assert not _group_alive(proc.pid)


def test_pool_is_reused_across_runs_and_gives_identical_tables(tmp_path: Path) -> None:
    import pandas as pd

    with WorkerPool(2, ["toy"]) as pool:
        pids = pool.pids()
        a = run_experiment(TOY, tmp_path / "a", workers=2, pool=pool)
        b = run_experiment(TOY, tmp_path / "b", workers=2, pool=pool, overrides=["n=7"])
        assert sorted(pool.pids()) == sorted(pids)  # the same two warm workers ran both
    one = run_experiment(TOY, tmp_path / "c", workers=1, overrides=["n=7"])
    assert a.status == b.status == "complete"
    pd.testing.assert_frame_equal(
        pd.read_parquet(b.path / "episodes.parquet"), pd.read_parquet(one.path / "episodes.parquet")
    )
    assert not any(_pid_alive(p) for p in pids)


def _pid_alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    return True


def test_cost_defaults_to_episodes() -> None:
    from legbots_cli.config.experiment import load_experiment
    from legbots_cli.execution.units import expand_units

    costs = {unit_cost("toy", expand_units(load_experiment(TOY, overrides=[f"n={n}"]))[0]) for n in (3, 9)}
    assert costs == {3.0, 9.0}


def test_progress_from_the_workers_adds_up(tmp_path: Path) -> None:
    from legbots_cli.execution.runner import Progress

    class Count(Progress):
        n = 0

        def episodes(self, n: int) -> None:
            self.n += n

    seen = Count()
    out = run_experiment(TOY, tmp_path, workers=2, progress=seen)  # 2 x 3 units of 4 episodes
    assert out.status == "complete" and seen.n == 24


def _toys(tmp_path: Path, **params: str) -> list[Path]:
    """Three toy experiments (different names, sizes, one optionally failing) as files."""
    files = []
    for name, n, extra in (("toy_a", 3, ""), ("toy_b", 9, params.get("b", "")), ("toy_c", 1, "")):
        f = tmp_path / f"{name}.yaml"
        f.write_text(TOY.read_text().replace("name: toy", f"name: {name}").replace("n: 4", f"n: {n}{extra}"))
        files.append(f)
    return files


def test_experiments_streamed_on_one_pool_equal_separate_runs(tmp_path: Path) -> None:
    """reproduce's stream: every run directory is what its own `run_experiment` writes (tables, blobs, manifest)."""
    import pandas as pd

    from legbots_cli.execution.runner import run_experiments

    files = _toys(tmp_path)
    sealed: list[str] = []
    with WorkerPool(2, ["toy"]) as pool:
        outs = run_experiments(files, tmp_path / "s", pool, on_done=lambda o: sealed.append(o.path.parent.name))
    assert sorted(sealed) == ["toy_a", "toy_b", "toy_c"] and [o.status for o in outs] == ["complete"] * 3
    for f, o in zip(files, outs, strict=True):
        one = run_experiment(f, tmp_path / "one", workers=1)
        pd.testing.assert_frame_equal(
            pd.read_parquet(o.path / "episodes.parquet"), pd.read_parquet(one.path / "episodes.parquet")
        )
        for q in (one.path / "units").glob("*/q.npy"):
            assert (o.path / "units" / q.parent.name / "q.npy").read_bytes() == q.read_bytes()
        m = json.loads((o.path / "manifest.json").read_text())
        assert m["status"] == "complete" and m["ended_utc"] and m["tables"] == ["episodes"]
        assert all(u["status"] == "complete" for u in m["units"])


def test_a_failed_unit_fails_its_run_only(tmp_path: Path) -> None:
    from legbots_cli.execution.runner import run_experiments

    files = _toys(tmp_path, b="\n  fail_replicate: 1")
    with WorkerPool(2, ["toy"]) as pool:
        outs = run_experiments(files, tmp_path / "s", pool)
    assert [o.status for o in outs] == ["complete", "failed", "complete"]
    assert len(outs[1].failed) == 2  # replicate 1 of both conditions


def _reproduce(home: Path, *extra: str) -> subprocess.Popen:
    env = {**os.environ, "PYTHONPATH": str(ROOT), "LEGBOTS_HOME": str(home)}
    cmd = [sys.executable, "-m", "legbots_cli", "reproduce", "--no-bench", "--workers", "2", *extra]
    cmd += ["--out", str(home / "runs"), "--reports", str(home / "quick_reports")]  # home/reports: the committed root
    return subprocess.Popen(
        cmd, cwd=home, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, start_new_session=True
    )


def test_reproduce_streams_every_experiment_and_reports(tmp_path: Path) -> None:
    (tmp_path / "experiments").mkdir()
    _toys(tmp_path / "experiments")
    proc = _reproduce(tmp_path)
    out, err = proc.communicate(timeout=180)
    assert proc.returncode == 0, err
    assert not _group_alive(proc.pid)
    runs = sorted(Path(line).parent.name for line in out.split() if "/runs/" in line)
    assert runs == ["toy_a", "toy_b", "toy_c"]
    for name in runs:
        assert (tmp_path / "quick_reports" / name).is_dir()


def test_reproduce_killed_marks_unsealed_runs_interrupted_and_reaps_its_workers(tmp_path: Path) -> None:
    (tmp_path / "experiments").mkdir()
    _toys(tmp_path / "experiments", b="\n  delay_s: 0.5")
    proc = _reproduce(tmp_path, "--only", "toy_b")
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline and len(list(tmp_path.glob("runs/toy_b/*/units/*/unit.json"))) < 1:
        time.sleep(0.05)
    proc.send_signal(signal.SIGTERM)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 130, err
    assert not _group_alive(proc.pid)
    (m,) = tmp_path.glob("runs/toy_b/*/manifest.json")
    assert json.loads(m.read_text())["status"] == "interrupted"
