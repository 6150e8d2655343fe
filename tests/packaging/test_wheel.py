"""A built wheel carries the experiments, arenas and robots, and runs an experiment by its bare name from any folder."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def wheel(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """Build the wheel offline from a copy of the checkout (no build/ left in the worktree)."""
    src = tmp_path_factory.mktemp("src")
    for name in ("legbots_cli", "experiments", "arenas", "robots"):
        shutil.copytree(ROOT / name, src / name, ignore=shutil.ignore_patterns("__pycache__", "*.pyc"))
    for name in ("pyproject.toml", "setup.py", "README.md"):
        shutil.copy2(ROOT / name, src / name)
    out = tmp_path_factory.mktemp("wheel")
    subprocess.run(
        [
            sys.executable,
            "-m",
            "pip",
            "wheel",
            "--quiet",
            "--no-deps",
            "--no-build-isolation",
            "--no-index",
            "-w",
            str(out),
            str(src),
        ],
        check=True,
        capture_output=True,
    )
    (whl,) = out.glob("legbots-*.whl")
    return whl


def test_wheel_carries_the_data_list_needs(wheel: Path) -> None:
    names = set(zipfile.ZipFile(wheel).namelist())
    for folder in ("experiments", "arenas"):
        for f in (ROOT / folder).glob("*.yaml"):
            assert f"legbots_cli/_data/{folder}/{f.name}" in names
    for f in (ROOT / "robots").rglob("*"):
        if f.is_file():
            assert f"legbots_cli/_data/{f.relative_to(ROOT).as_posix()}" in names
    assert "legbots_cli/report/paper/coordination.yaml" in names
    tables = sorted((ROOT / "legbots_cli" / "gait" / "tables").glob("*.parquet"))
    assert tables  # the committed gait transition grids (gait/table.py)
    for f in tables:
        assert f"legbots_cli/gait/tables/{f.name}" in names


def test_installed_wheel_lists_and_runs_from_any_folder(wheel: Path, tmp_path: Path) -> None:
    site = tmp_path / "site"
    subprocess.run(
        [
            sys.executable,
            "-m",
            "pip",
            "install",
            "--quiet",
            "--no-deps",
            "--no-index",
            "--target",
            str(site),
            str(wheel),
        ],
        check=True,
        capture_output=True,
    )
    work = tmp_path / "elsewhere"
    work.mkdir()
    env = {k: v for k, v in os.environ.items() if k not in ("LEGBOTS_HOME", "LEGBOTS_TASKS")}
    env["PYTHONPATH"] = str(site)

    def legbots(*args: str) -> subprocess.CompletedProcess:
        return subprocess.run(
            [sys.executable, "-m", "legbots_cli.main", *args], cwd=work, env=env, capture_output=True, text=True
        )

    where = subprocess.run(
        [sys.executable, "-c", "import legbots_cli; print(legbots_cli.__file__)"],
        cwd=work,
        env=env,
        capture_output=True,
        text=True,
        check=True,
    ).stdout
    assert where.startswith(str(site))  # the installed copy, not the checkout
    listing = legbots("list")
    assert listing.returncode == 0, listing.stderr
    for name in ("table1_coordination", "hexapod_gaits", "complete", "simple", "nxt", "hexapod"):
        assert name in listing.stdout
    r = legbots(
        "run",
        "table1_coordination",
        "--profile",
        "quick",
        "--replicates",
        "1",
        "--set",
        "timeout_s=3",
        "--workers",
        "1",
        "--quiet",
        "--out",
        str(work / "runs"),
    )
    assert r.returncode == 0, r.stderr
    run_dir = Path(r.stdout.strip().splitlines()[-1])
    assert (run_dir / "steps.parquet").is_file() and run_dir.is_relative_to(work)
