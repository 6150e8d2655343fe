"""`--resume` re-runs the units whose files no longer read back and removes what killed writers left behind."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pandas as pd

from legbots_cli.execution.runner import run_experiment
from legbots_cli.results.rundir import RunDir
from tests.helpers import cli

ROOT = Path(__file__).resolve().parents[2]
TOY = ROOT / "tests" / "fixtures" / "toy.yaml"


def _damage(run: Path) -> dict[str, str]:
    """Damage five of the six units of a complete toy run in five ways; unit id -> how."""
    units = sorted(p for p in (run / "units").iterdir() if p.is_dir())
    how = {}
    a, b, c, d, e = units[:5]
    t = a / "episodes.parquet"
    t.write_bytes(t.read_bytes()[: t.stat().st_size // 2])
    how[a.name] = "truncated"
    t = b / "episodes.parquet"
    raw = bytearray(t.read_bytes())
    raw[len(raw) // 3] ^= 0xFF  # one byte in the data: the file may still parse
    t.write_bytes(bytes(raw))
    how[b.name] = "corrupt"
    (c / "q.npy").unlink()
    how[c.name] = "blob missing"
    (d / "unit.json").write_text("{not json")
    how[d.name] = "unit.json garbage"
    meta = json.loads((e / "unit.json").read_text())  # a unit written before the hashes were recorded
    meta.pop("files")
    (e / "unit.json").write_text(json.dumps(meta))
    (e / "episodes.parquet").write_bytes(b"PAR1 garbage")
    how[e.name] = "old unit.json, garbage table"
    return how


def test_resume_reruns_damaged_units_and_removes_stale_temp_files(tmp_path: Path) -> None:
    first = run_experiment(TOY, tmp_path / "runs", workers=1)
    run = first.path
    before = pd.read_parquet(run / "episodes.parquet")
    blobs = {p.parent.name: p.read_bytes() for p in (run / "units").glob("*/q.npy")}
    damaged = _damage(run)
    intact = [p.name for p in (run / "units").iterdir() if p.name not in damaged]
    intact_mtime = {u: (run / "units" / u / "unit.json").stat().st_mtime_ns for u in intact}
    (run / "units" / ".tmp-0123456789ab-4242").mkdir()  # a killed worker's half-written unit
    (run / "units" / ".tmp-0123456789ab-4242" / "episodes.parquet").write_bytes(b"half")
    (run / ".manifest.json.k1ll3d.tmp").write_text("{")  # a killed atomic write
    m = json.loads((run / "manifest.json").read_text())
    m["status"] = "running"  # as a kill -9 leaves it
    (run / "manifest.json").write_text(json.dumps(m))

    r = cli("run", "--resume", str(run), "-q", "--workers", "1")
    assert r.code == 0, r.err
    for uid in damaged:
        assert f"unit {uid} runs again" in r.err
    assert "removed 2 temp file(s)" in r.err
    assert "5 run now" in r.err  # the damaged ones, and only them
    assert {u: (run / "units" / u / "unit.json").stat().st_mtime_ns for u in intact} == intact_mtime
    assert not list(run.rglob(".tmp-*")) and not list(run.rglob(".*.tmp"))
    assert all(RunDir(run).damage(u) is None for u in damaged)
    pd.testing.assert_frame_equal(pd.read_parquet(run / "episodes.parquet"), before)
    assert {p.parent.name: p.read_bytes() for p in (run / "units").glob("*/q.npy")} == blobs
    assert json.loads((run / "manifest.json").read_text())["status"] == "complete"


def test_damage_is_none_for_a_fresh_unit_and_names_what_is_wrong(tmp_path: Path) -> None:
    run = run_experiment(TOY, tmp_path / "runs", workers=1).path
    rd = RunDir(run)
    uids = [p.name for p in sorted((run / "units").iterdir())]
    assert [rd.damage(u) for u in uids] == [None] * len(uids)
    shutil.copy(run / "units" / uids[1] / "q.npy", run / "units" / uids[0] / "q.npy")  # another unit's blob
    assert rd.damage(uids[0]) == "q.npy is not the file written (truncated or corrupt)"


def test_a_table_damaged_before_the_merge_fails_the_run_and_resume_repairs_it(tmp_path: Path, monkeypatch) -> None:
    """A unit table that does not read back when a run merges (damaged by hand, or the disk): the run is marked
    failed with one line naming the file and the resume command (it used to stay `running`)."""
    from legbots_cli.results import rundir

    real = rundir.RunDir.merge_tables

    def damage_then_merge(self: RunDir, ids: list[str]) -> list[str]:
        (self.unit_dir(ids[0]) / "episodes.parquet").write_bytes(b"garbage")
        return real(self, ids)

    monkeypatch.setattr(rundir.RunDir, "merge_tables", damage_then_merge)
    r = cli("run", str(TOY), "--out", str(tmp_path / "runs"), "-q", "--workers", "1")
    assert r.code == 3, r.err
    (run,) = (tmp_path / "runs" / "toy").iterdir()
    (line,) = [x for x in r.err.splitlines() if x.startswith("error:")]
    assert "episodes.parquet" in line and f"legbots run --resume {run}" in line
    assert json.loads((run / "manifest.json").read_text())["status"] == "failed"
    monkeypatch.setattr(rundir.RunDir, "merge_tables", real)
    out = run_experiment("", tmp_path / "runs", resume=run)
    assert out.status == "complete" and out.n_run == 1
