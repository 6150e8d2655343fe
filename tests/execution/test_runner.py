"""The runner: run directories, manifests, determinism across workers, failures and resume."""

import json
import shutil
from pathlib import Path

import pandas as pd

from legbots_cli.contracts import ExitStatus
from legbots_cli.execution.runner import run_experiment
from tests.helpers import cli

TOY = Path(__file__).resolve().parents[1] / "fixtures" / "toy.yaml"


def test_run_writes_manifest_config_and_tables(tmp_path: Path) -> None:
    r = cli("run", str(TOY), "--out", str(tmp_path), "-q")
    assert r.code == ExitStatus.OK, r.err
    run_dir = Path(r.out.strip().splitlines()[-1])
    m = json.loads((run_dir / "manifest.json").read_text())
    assert m["status"] == "complete" and m["root_seed"] == 7 and m["n_units"] == 6
    assert {"numpy", "pybullet", "python"} <= set(m["versions"]) and "git_commit" in m
    assert all(u["status"] == "complete" for u in m["units"])
    ep = pd.read_parquet(run_dir / "episodes.parquet")
    assert len(ep) == 24 and list(ep["unit_index"].unique()) == list(range(6))
    assert (run_dir / "config.yaml").is_file()


def test_a_units_provenance_reaches_the_manifest_and_its_unit_json(tmp_path: Path, monkeypatch) -> None:
    monkeypatch.setenv("TOY_PROVENANCE", "grid from a verified table")
    for workers in (1, 2):  # in this process, and through the pool's workers
        run = run_experiment(TOY, tmp_path / str(workers), workers=workers)
        m = json.loads((run.path / "manifest.json").read_text())
        assert [u["provenance"] for u in m["units"]] == [{"note": "grid from a verified table"}] * 6
        unit = json.loads(next((run.path / "units").glob("*/unit.json")).read_text())
        assert unit["provenance"] == {"note": "grid from a verified table"}
    monkeypatch.delenv("TOY_PROVENANCE")
    m = json.loads((run_experiment(TOY, tmp_path / "none", workers=1).path / "manifest.json").read_text())
    assert all("provenance" not in u for u in m["units"])


def test_same_tables_with_one_or_two_workers(tmp_path: Path) -> None:
    one = run_experiment(TOY, tmp_path / "a", workers=1)
    two = run_experiment(TOY, tmp_path / "b", workers=2)
    pd.testing.assert_frame_equal(
        pd.read_parquet(one.path / "episodes.parquet"), pd.read_parquet(two.path / "episodes.parquet")
    )


def test_failed_unit_exit_3_then_resume_completes(tmp_path: Path, monkeypatch) -> None:
    r = cli("run", str(TOY), "--out", str(tmp_path), "-q", "--set", "fail_replicate=1")
    assert r.code == ExitStatus.UNIT_FAILED
    run_dir = Path(r.out.strip().splitlines()[-1])
    m = json.loads((run_dir / "manifest.json").read_text())
    assert m["status"] == "failed" and sum(u["status"] == "failed" for u in m["units"]) == 2
    assert not (run_dir / "episodes.parquet").exists()
    monkeypatch.setenv("TOY_NO_FAIL", "1")
    r2 = cli("run", "--resume", str(run_dir), "-q")
    assert r2.code == ExitStatus.OK, r2.err
    m2 = json.loads((run_dir / "manifest.json").read_text())
    assert m2["status"] == "complete" and len(m2["resumed_utc"]) == 1


def test_resume_runs_only_missing_units_and_matches_full_run(tmp_path: Path) -> None:
    full = run_experiment(TOY, tmp_path / "full")
    killed = run_experiment(TOY, tmp_path / "killed")
    # simulate a kill: two units lost in flight, a half-written temp folder left behind
    units = sorted((killed.path / "units").iterdir())
    for u in units[:2]:
        shutil.rmtree(u)
    (killed.path / "units" / ".tmp-deadbeef-1").mkdir()
    (killed.path / "episodes.parquet").unlink()
    before = {u.name: u.stat().st_mtime_ns for u in units[2:]}
    out = run_experiment("", tmp_path, resume=killed.path)
    assert out.status == "complete" and out.n_run == 2
    assert {u.name: u.stat().st_mtime_ns for u in units[2:]} == before
    assert not list((killed.path / "units").glob(".tmp-*"))
    pd.testing.assert_frame_equal(
        pd.read_parquet(full.path / "episodes.parquet"), pd.read_parquet(killed.path / "episodes.parquet")
    )
