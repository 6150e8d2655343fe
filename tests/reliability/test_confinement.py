"""Names never escape their folder: a crafted run directory cannot make `report` write or delete outside --out."""

from __future__ import annotations

import json
import os
import shutil
from pathlib import Path

import pytest

from legbots_cli.config.confine import confined, is_safe_name
from legbots_cli.config.errors import ConfigError
from legbots_cli.report.base import RunData
from tests.helpers import cli

TOY = Path(__file__).resolve().parents[1] / "fixtures" / "toy.yaml"


def _tree(folder: Path) -> dict[str, bytes]:
    return {
        str(p.relative_to(folder)): (p.read_bytes() if p.is_file() else b"<dir>")
        for p in sorted(folder.rglob("*"))
        if p.name != ".lock"
    }


@pytest.fixture()
def world(tmp_path: Path) -> tuple[Path, Path, Path]:
    """A complete toy run under tmp/runs, a victim folder holding a file, and tmp/out (absent)."""
    r = cli("run", str(TOY), "--out", str(tmp_path / "runs"), "--workers", "1", "--quiet")
    assert r.code == 0, r.err
    victim = tmp_path / "victim"
    victim.mkdir()
    (victim / "precious.txt").write_text("keep me")
    return Path(r.out.strip().splitlines()[-1]), victim, tmp_path / "out"


@pytest.mark.parametrize(
    "experiment", ["../victim", "../../victim", "/tmp", "..", ".", "a/../../victim", "victim/../..", ""]
)
def test_crafted_experiment_name_cannot_escape_out(world: tuple[Path, Path, Path], experiment: str) -> None:
    run, victim, out = world
    m = json.loads((run / "manifest.json").read_text())
    m["experiment"] = experiment
    (run / "manifest.json").write_text(json.dumps(m))
    root = run.parents[2]
    before = _tree(root)
    r = cli("report", str(run), "--out", str(out))
    assert r.code == 2, r.out + r.err
    assert "manifest.json" in r.err and "experiment" in r.err
    assert _tree(root) == before  # nothing written, changed or deleted anywhere under tmp
    assert not out.exists()


def test_report_refuses_a_symlink_out_of_out(world: tuple[Path, Path, Path]) -> None:
    run, victim, out = world
    out.mkdir()
    os.symlink(victim, out / "toy")  # out/toy -> victim: the report would replace the victim folder
    before = _tree(victim)
    r = cli("report", str(run), "--out", str(out))
    assert r.code == 2, r.out + r.err
    assert "outside" in r.err
    assert _tree(victim) == before and (victim / "precious.txt").read_text() == "keep me"


def test_report_inside_out_still_works(world: tuple[Path, Path, Path]) -> None:
    run, victim, out = world
    r = cli("report", str(run), "--out", str(out))
    assert r.code == 0, r.err
    assert (out / "toy" / "index.md").is_file()
    assert (victim / "precious.txt").read_text() == "keep me"


def test_blob_paths_are_confined_to_the_run(world: tuple[Path, Path, Path]) -> None:
    run = RunData(world[0])
    uid = run.manifest["units"][0]["unit_id"]
    assert run.blob_path(uid, "q.npy").is_file()
    for bad in ("../../../victim", "/etc"):
        with pytest.raises(ConfigError):
            run.blob_path(bad, "precious.txt")


def test_confined_function(tmp_path: Path) -> None:
    base = tmp_path / "base"
    base.mkdir()
    (tmp_path / "outside").mkdir()
    os.symlink(tmp_path / "outside", base / "link")
    assert confined(base, "a") == base / "a"
    assert confined(base, "a/b.yaml") == base / "a" / "b.yaml"
    for bad in ("", "/etc/passwd", "..", "../x", "a/../../x", "a\x00b", "C:\\x", "link", "link/x"):
        with pytest.raises(ConfigError):
            confined(base, bad)
    assert is_safe_name("20261213-050318-e45554-2") and is_safe_name("toy")
    for bad in ("", ".", "..", ".hidden", "a/b", "a b", "x" * 200, 3, None):
        assert not is_safe_name(bad)


def test_run_directory_names_are_confined(tmp_path: Path) -> None:
    """A run writes only under --out/<experiment>/: the experiment name is a plain name (or refused)."""
    exp = tmp_path / "escape.yaml"
    shutil.copy(TOY, exp)
    exp.write_text(exp.read_text().replace("name: toy", "name: ../escape"))
    r = cli("run", str(exp), "--out", str(tmp_path / "runs"), "--workers", "1", "--quiet")
    assert r.code == 2 and "name" in r.err
    assert not (tmp_path / "runs").exists() and not (tmp_path / "escape").exists()
