"""`legbots bench memory`: one row per worker with its peak RSS, the largest experiment of each robot marked."""

from __future__ import annotations

from pathlib import Path

import pytest

from legbots_cli.bench.memory import bench_memory
from legbots_cli.execution.memory import rss_mb

ROOT = Path(__file__).resolve().parents[2]
TOY = ROOT / "tests" / "fixtures" / "toy.yaml"

pytestmark = pytest.mark.skipif(rss_mb() is None, reason="needs /proc (Linux)")


def test_bench_memory_measures_each_worker_and_marks_the_largest(tmp_path: Path, monkeypatch) -> None:
    (tmp_path / "experiments").mkdir()
    for name, alloc in (("toy_small", 0), ("toy_big", 200)):
        text = TOY.read_text().replace("name: toy", f"name: {name}").replace("n: 4", f"n: 4\n  alloc_mb: {alloc}")
        (tmp_path / "experiments" / f"{name}.yaml").write_text(text)
    monkeypatch.setenv("LEGBOTS_HOME", str(tmp_path))
    df = bench_memory(profile="quick", workers=2)
    assert set(df["experiment"]) == {"toy_small", "toy_big"} and set(df["robot"]) == {"other"}
    assert (df["status"] == "complete").all() and df.groupby("experiment")["units_run"].sum().eq(4).all()
    big = df[df["experiment"] == "toy_big"]["peak_rss_mb"].max()
    small = df[df["experiment"] == "toy_small"]["peak_rss_mb"].max()
    # the 200 MB the big units hold are in their workers' peaks; at least half of it shows over the small ones (a
    # forked worker's RSS also counts the pages it shares with the manager, which blurs peaks by tens of MB)
    assert big >= small + 100
    assert df[df["largest"]]["experiment"].unique().tolist() == ["toy_big"]
