"""Durable writes: each file is fsync'd before its os.replace and its folder after; a unit folder likewise."""

from __future__ import annotations

import os
import sys
from pathlib import Path

import pandas as pd
import pytest

from legbots_cli.contracts import Unit, UnitOutput
from legbots_cli.results import atomic
from legbots_cli.results.rundir import RunDir

pytestmark = pytest.mark.skipif(not sys.platform.startswith("linux"), reason="reads /proc/self/fd")


@pytest.fixture
def calls(monkeypatch: pytest.MonkeyPatch) -> list[tuple[str, str]]:
    """Every os.fsync (the path its descriptor names) and os.replace (the destination), in call order."""
    seen: list[tuple[str, str]] = []
    real_fsync, real_replace = os.fsync, os.replace

    def fsync(fd: int) -> None:
        seen.append(("fsync", os.readlink(f"/proc/self/fd/{fd}")))
        real_fsync(fd)

    def replace(src: str | Path, dst: str | Path) -> None:
        seen.append(("replace", f"{Path(src).resolve()} -> {Path(dst).resolve()}"))
        real_replace(src, dst)

    monkeypatch.setattr(os, "fsync", fsync)
    monkeypatch.setattr(os, "replace", replace)
    return seen


def _one_file(calls: list[tuple[str, str]], final: Path) -> None:
    """fsync(temp), replace(temp -> final), fsync(folder): exactly, in this order."""
    assert [c for c, _ in calls] == ["fsync", "replace", "fsync"], calls
    tmp = calls[0][1]
    assert Path(tmp).parent == final.parent.resolve() and Path(tmp).name.startswith(f".{final.name}.")
    assert calls[1][1] == f"{tmp} -> {final.resolve()}"
    assert calls[2][1] == str(final.parent.resolve())


@pytest.mark.parametrize("kind", ["bytes", "json", "parquet"])
def test_a_file_is_fsynced_before_the_replace_and_its_folder_after(
    tmp_path: Path, calls: list[tuple[str, str]], kind: str
) -> None:
    final = tmp_path / "sub" / f"f.{kind}"
    if kind == "bytes":
        atomic.write_bytes(final, b"abc")
    elif kind == "json":
        atomic.write_json(final, {"a": 1})
    else:
        atomic.write_parquet(final, pd.DataFrame({"x": [1.0, 2.0]}))
    _one_file(calls, final)
    assert final.is_file() and not list(final.parent.glob(".*.tmp"))


def test_the_manifest_write_is_durable(tmp_path: Path, calls: list[tuple[str, str]]) -> None:
    rd = RunDir(tmp_path)
    rd.write_manifest({"status": "running"})
    _one_file(calls, tmp_path / "manifest.json")


def test_a_unit_folder_every_file_then_the_folder_then_its_new_name(
    tmp_path: Path, calls: list[tuple[str, str]]
) -> None:
    (tmp_path / "units").mkdir()
    rd = RunDir(tmp_path)
    unit = Unit(experiment="e", unit_id="u0", index=0, replicate=0, seed=7, condition={}, params=None)
    out = UnitOutput(tables={"episodes": pd.DataFrame({"x": [1.0]})}, blobs={"q.npy": b"\x00"})
    rd.write_unit(unit, out, {"status": "complete"})
    tmp = str((tmp_path / "units" / f".tmp-u0-{os.getpid()}").resolve())
    final, units = str((tmp_path / "units" / "u0").resolve()), str((tmp_path / "units").resolve())
    files = [c for c in calls if c[0] == "replace" and c[1].startswith(tmp + "/")]
    assert [Path(c[1].split(" -> ")[1]).name for c in files] == ["episodes.parquet", "q.npy", "unit.json"]
    for c in files:  # each file: fsync'd just before its replace, the temp folder just after
        i = calls.index(c)
        assert calls[i - 1][0] == "fsync" and calls[i - 1][1].startswith(tmp + "/.")
        assert calls[i + 1] == ("fsync", tmp)
    assert calls[-3:] == [("fsync", tmp), ("replace", f"{tmp} -> {final}"), ("fsync", units)]
