"""The contract every registered task keeps (like stable-baselines3's tests run over every algorithm): on tiny
parameters, a run twice in one process, once on a 2-worker pool, and a run killed after its first unit then resumed
all write the same tables, bit for bit."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import pytest

from legbots_cli.execution.runner import run_experiment
from legbots_cli.registry import tasks

ROOT = Path(__file__).resolve().parents[2]
EXP = ROOT / "experiments"

# per registered task: an experiment of it, and `--set`s that make it tiny (two units, seconds each)
TINY: dict[str, tuple[Path, list[str]]] = {
    "toy": (ROOT / "tests" / "fixtures" / "toy.yaml", ["replicates=1", "delay_s=0.5"]),
    "reach_target": (EXP / "target_vs_obstacle.yaml", ["replicates=1", "timeout_s=4"]),
    "q_avoid": (
        EXP / "table2_learning_rate.yaml",
        ["replicates=1", "grid.alpha=[0.5, 1.0]", "n_trials=2", "timeout_s=4"],
    ),
    "q_search": (EXP / "qlearning_search_target.yaml", ["replicates=1", "n_trials=2", "timeout_s=4"]),
    "q_navigation": (
        EXP / "qlearning_navigation.yaml",
        ["replicates=1", "grid.home=[home1]", "n_trials=1", "timeout_s=8"],
    ),
    "hexapod_walk": (
        EXP / "hexapod_gaits.yaml",
        ["replicates=1", "grid.step_length_m=[0.08]", "grid.period_s=[2.0]", "grid.faults=[none]", "n_cycles=1"],
    ),
    "gait_learning": (EXP / "gait_learning_fault.yaml", ["iterations=10", "rollout_steps=3", "control_walks=1"]),
    "seastar_walk": (EXP / "seastar_gait.yaml", ["replicates=1", "grid.motion=[forward, rotate_left]", "n_cycles=1"]),
    "seastar_nav": (EXP / "seastar_wander.yaml", ["replicates=2", "n_episodes=1", "timeout_s=3"]),
}


def test_every_registered_task_has_a_tiny_case() -> None:
    assert sorted(tasks()) == sorted(TINY), "give the new task a tiny case in TINY"


def _tables(run: Path) -> dict[str, pd.DataFrame]:
    return {p.stem: pd.read_parquet(p) for p in sorted(run.glob("*.parquet"))}


def _same(a: Path, b: Path) -> None:
    ta, tb = _tables(a), _tables(b)
    assert sorted(ta) == sorted(tb) and ta, (sorted(ta), sorted(tb))
    for name in ta:
        pd.testing.assert_frame_equal(ta[name], tb[name], check_exact=True, obj=f"{a.name}/{name}")


def _units_done(out: Path) -> list[Path]:
    """The unit folders renamed into place (not a temp folder being written)."""
    return [p for p in out.glob("*/*/units/*/unit.json") if not p.parent.name.startswith(".")]


def _killed_after_one_unit(exp: Path, sets: list[str], out: Path) -> Path:
    """A `legbots run --workers 1` killed with SIGKILL (its whole process group) once its first unit is written."""
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    cmd = [sys.executable, "-m", "legbots_cli", "run", str(exp), "--out", str(out), "--workers", "1", "--profile"]
    cmd += ["quick", "-q", *[a for s in sets for a in ("--set", s)]]
    proc = subprocess.Popen(
        cmd, cwd=ROOT, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, start_new_session=True
    )
    try:
        deadline = time.monotonic() + 300
        while not _units_done(out) and proc.poll() is None and time.monotonic() < deadline:
            time.sleep(0.01)
        os.killpg(proc.pid, signal.SIGKILL)
    finally:
        proc.communicate(timeout=60)
    (run,) = out.glob("*/*/manifest.json")
    return run.parent


@pytest.mark.parametrize("task", sorted(TINY))
def test_a_task_writes_the_same_tables_twice_on_one_or_two_workers_and_after_a_resume(
    task: str, tmp_path: Path
) -> None:
    exp, sets = TINY[task]
    if task not in tasks():
        pytest.skip(f"{task} is not registered here")
    kw = {"profile": "quick", "overrides": sets}
    first = run_experiment(exp, tmp_path / "a", workers=1, **kw)
    assert first.status == "complete" and first.n_units >= 2, (first.status, first.n_units)
    again = run_experiment(exp, tmp_path / "b", workers=1, **kw)  # the same process: no state kept between runs
    pooled = run_experiment(exp, tmp_path / "c", workers=2, **kw)  # units side by side on a pool
    for other in (again, pooled):
        assert other.status == "complete"
        _same(first.path, other.path)
    killed = _killed_after_one_unit(exp, sets, tmp_path / "d")
    resumed = run_experiment("", tmp_path / "d", resume=killed)
    assert resumed.status == "complete" and resumed.n_run < resumed.n_units  # the unit written before the kill stays
    _same(first.path, resumed.path)
