"""--max-memory: a worker over the cap fails its unit cleanly (exit 3, one line) and the other units go on."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from legbots_cli.contracts import ExitStatus
from legbots_cli.execution.memory import capped, rss_mb
from legbots_cli.execution.runner import run_experiment
from tests.helpers import cli

ROOT = Path(__file__).resolve().parents[2]
TOY = ROOT / "tests" / "fixtures" / "toy.yaml"

pytestmark = pytest.mark.skipif(rss_mb() is None, reason="needs /proc (Linux)")


def test_a_tiny_cap_fails_every_unit_cleanly(tmp_path: Path) -> None:
    r = cli("run", str(TOY), "--out", str(tmp_path), "-q", "--workers", "2", "--max-memory", "1")
    assert r.code == ExitStatus.UNIT_FAILED, r.err
    last = [x for x in r.err.splitlines() if x.startswith("error:")][-1]
    assert "MemoryError" in last or "MemoryCapExceeded" in last
    assert "--max-memory 1 MB" in last and "legbots run --resume" in last
    (run,) = (tmp_path / "toy").iterdir()
    m = json.loads((run / "manifest.json").read_text())
    assert m["status"] == "failed" and {u["status"] for u in m["units"]} == {"failed"}
    assert not list(run.rglob(".tmp-*"))


def test_the_cap_from_the_environment_and_one_worker(tmp_path: Path, monkeypatch) -> None:
    """LEGBOTS_MAX_MEMORY_MB is --max-memory's default; with it even --workers 1 runs units in a worker."""
    monkeypatch.setenv("LEGBOTS_MAX_MEMORY_MB", "1")
    r = cli("run", str(TOY), "--out", str(tmp_path), "-q", "--workers", "1")
    assert r.code == ExitStatus.UNIT_FAILED and "--max-memory 1 MB" in r.err
    assert cli("run", str(TOY), "--out", str(tmp_path), "-q", "--max-memory", "0").code == ExitStatus.BAD_INPUT
    r = cli("run", str(TOY), "--out", str(tmp_path / "p"), "-q", "--max-memory", "500", "--executor", "process")
    assert r.code == ExitStatus.BAD_INPUT and "needs the pool executor" in r.err
    assert not (tmp_path / "p").exists()


def test_only_the_unit_over_the_cap_fails_and_the_rest_is_measured(tmp_path: Path) -> None:
    cap = round(rss_mb() + 150)  # a forked worker starts at about this process's size
    out = run_experiment(
        TOY,
        tmp_path / "runs",
        workers=2,
        overrides=["alloc_mb=600", "alloc_replicate=1"],
        max_memory_mb=cap,
    )
    assert out.status == "failed"
    m = json.loads((out.path / "manifest.json").read_text())
    by_rep = {(u["condition"]["mu"], u["replicate"]): u for u in m["units"]}
    for (_, rep), u in by_rep.items():
        if rep == 1:
            assert u["status"] == "failed" and f"over the cap of {cap} MB" in u["error"]
        else:
            assert u["status"] == "complete" and 0 < u["peak_rss_mb"] < cap
    resumed = run_experiment("", tmp_path / "runs", resume=out.path, workers=2)  # no cap now: it completes
    assert resumed.status == "complete" and resumed.n_run == 2


def test_capped_measures_the_peak_of_its_body() -> None:
    import numpy as np

    with capped(None) as mem:
        block = np.ones(64 * 2**20 // 8)  # 64 MB, touched
        del block
    assert mem["peak_rss_mb"] >= rss_mb() + 50 and not mem["over_cap"]
