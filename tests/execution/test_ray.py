"""The Ray executor gives the same tables as the pool, for `run` and for `reproduce` on a local `ray start --head`
(skipped when Ray is not installed: `pip install -e '.[ray]'`)."""

from __future__ import annotations

import os
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
from collections.abc import Iterator
from pathlib import Path

import pandas as pd
import pytest

from legbots_cli.execution.runner import run_experiment

ROOT = Path(__file__).resolve().parents[2]
TOY = Path(__file__).resolve().parents[1] / "fixtures" / "toy.yaml"
GOLDEN = ROOT / "tests" / "golden"


def test_ray_matches_in_process(tmp_path: Path, ray_head: str) -> None:
    """`run --executor ray` on the cluster writes the tables the in-process executor writes."""
    import ray

    try:
        a = run_experiment(TOY, tmp_path / "a", workers=1)
        b = run_experiment(TOY, tmp_path / "b", executor="ray", ray_address=ray_head)
    finally:
        ray.shutdown()
    assert b.status == "complete"
    pd.testing.assert_frame_equal(
        pd.read_parquet(a.path / "episodes.parquet"), pd.read_parquet(b.path / "episodes.parquet")
    )


def _free_port() -> int:
    """A TCP port nothing listens on now."""
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


@pytest.fixture(scope="module")
def ray_head() -> Iterator[str]:
    """A one-machine Ray cluster started as a user would (`ray start --head`), in its own session; its address."""
    pytest.importorskip("ray")
    ray_cli = str(Path(sys.executable).with_name("ray"))
    env = {**os.environ, "PYTHONPATH": str(ROOT), "RAY_USAGE_STATS_ENABLED": "0"}
    subprocess.run([ray_cli, "get-auth-token", "--generate"], env=env, capture_output=True, timeout=60)  # Ray >= 2.61
    temp = tempfile.mkdtemp(prefix="lbray-", dir="/tmp")  # short: Ray's socket paths must fit in 107 bytes
    port = _free_port()
    head = subprocess.Popen(
        [ray_cli, "start", "--head", "--block", f"--port={port}", "--num-cpus=2", "--include-dashboard=false"]
        + [f"--temp-dir={temp}", "--disable-usage-stats"],
        env=env,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
        text=True,
        start_new_session=True,
    )
    address = f"127.0.0.1:{port}"
    try:
        deadline = time.monotonic() + 90
        while time.monotonic() < deadline:
            if head.poll() is not None:
                pytest.fail(f"ray start --head failed: {head.stderr.read() if head.stderr else ''}")
            with socket.socket() as s:
                if s.connect_ex(("127.0.0.1", port)) == 0:
                    break
            time.sleep(0.5)
        yield address
    finally:
        os.killpg(head.pid, signal.SIGTERM)
        try:
            head.wait(timeout=30)
        except subprocess.TimeoutExpired:
            os.killpg(head.pid, signal.SIGKILL)
        shutil.rmtree(temp, ignore_errors=True)


def _home(tmp_path: Path) -> Path:
    """A LEGBOTS_HOME with two small experiments (the golden cases qlearning_small and table1_small)."""
    (tmp_path / "experiments").mkdir()
    for name in ("qlearning_small", "table1_small"):
        shutil.copy(GOLDEN / name / "experiment.yaml", tmp_path / "experiments" / f"{name}.yaml")
    for data in ("arenas", "robots"):
        (tmp_path / data).symlink_to(ROOT / data)
    return tmp_path


def _reproduce(home: Path, out: str, *extra: str) -> list[Path]:
    """`legbots reproduce` of the home's experiments into home/out; the run directories it printed."""
    env = {**os.environ, "PYTHONPATH": str(ROOT), "LEGBOTS_HOME": str(home)}
    cmd = [sys.executable, "-m", "legbots_cli", "reproduce", "--no-bench", "--out", str(home / out)]
    cmd += ["--reports", str(home / f"{out}_reports"), *extra]
    r = subprocess.run(cmd, cwd=home, env=env, capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr[-2000:]
    return sorted({Path(line) for line in r.stdout.split() if f"/{out}/" in line})


def test_reproduce_on_a_ray_cluster_equals_the_pool_bit_for_bit(tmp_path: Path, ray_head: str) -> None:
    """`reproduce --executor ray --ray-address` streams every experiment's units to the cluster; every table and
    Q-table equals the pool's exactly, and each run gets its report."""
    home = _home(tmp_path)
    on_ray = _reproduce(home, "ray", "--executor", "ray", "--ray-address", ray_head)
    on_pool = _reproduce(home, "pool", "--workers", "2")
    assert [p.parent.name for p in on_ray] == [p.parent.name for p in on_pool] == ["qlearning_small", "table1_small"]
    n_blobs = 0
    for a, b in zip(on_ray, on_pool, strict=True):
        for t in sorted(a.glob("*.parquet")):
            pd.testing.assert_frame_equal(pd.read_parquet(t), pd.read_parquet(b / t.name), check_exact=True)
        blobs = sorted(a.glob("units/*/*.npy"))
        assert [q.read_bytes() for q in blobs] == [(b / q.relative_to(a)).read_bytes() for q in blobs]
        n_blobs += len(blobs)
        assert (home / "ray_reports" / a.parent.name / "index.md").is_file()
    assert n_blobs > 0  # the Q-tables were compared, not an empty list
