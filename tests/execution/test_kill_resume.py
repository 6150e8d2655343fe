"""A run killed with SIGTERM keeps its finished units, exits 130, and `--resume` completes it to the same tables."""

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd

from legbots_cli.contracts import ExitStatus
from legbots_cli.execution.runner import run_experiment

ROOT = Path(__file__).resolve().parents[2]
TOY = ROOT / "tests" / "fixtures" / "toy.yaml"


def test_sigterm_then_resume(tmp_path: Path) -> None:
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    cmd = [
        sys.executable,
        "-m",
        "legbots_cli",
        "run",
        str(TOY),
        "--out",
        str(tmp_path),
        "-q",
        "--workers",
        "2",
        "--set",
        "delay_s=0.6",
        "--replicates",
        "6",
    ]
    proc = subprocess.Popen(cmd, cwd=ROOT, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    units = tmp_path / "toy"
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline:  # wait until some, not all, units are done
        done = list(units.glob("*/units/*/unit.json")) if units.exists() else []
        if len(done) >= 2:
            break
        time.sleep(0.05)
    proc.send_signal(signal.SIGTERM)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == ExitStatus.INTERRUPTED, err
    assert "--resume" in err
    run_dir = next(units.iterdir())
    m = json.loads((run_dir / "manifest.json").read_text())
    n_done = len(list((run_dir / "units").glob("*/unit.json")))  # a unit may land after the manifest's last write
    assert m["status"] == "interrupted" and 2 <= n_done < 12
    assert sum(u["status"] == "complete" for u in m["units"]) <= n_done
    assert not (run_dir / "episodes.parquet").exists()

    resumed = run_experiment("", tmp_path, resume=run_dir)
    assert resumed.status == "complete" and resumed.n_run == 12 - n_done
    full = run_experiment(TOY, tmp_path / "full", overrides=["delay_s=0.6"], replicates=6, workers=2)
    pd.testing.assert_frame_equal(
        pd.read_parquet(run_dir / "episodes.parquet"), pd.read_parquet(full.path / "episodes.parquet")
    )
