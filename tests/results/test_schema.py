"""The data dictionary: every column of every golden table is documented, docs/data.md is current, seeds are uint64,
and the Parquet files carry the dictionary in their schema metadata."""

from __future__ import annotations

from pathlib import Path

import pandas as pd
import pyarrow.parquet as pq
import pytest

from legbots_cli.results.atomic import write_parquet
from legbots_cli.results.schema import RETIRED, data_dictionary_md, describe

ROOT = Path(__file__).resolve().parents[2]
GOLDEN = sorted((ROOT / "tests" / "golden").glob("*/expected/*.parquet"))


def test_docs_data_md_is_generated_from_the_schema() -> None:
    assert (ROOT / "docs" / "data.md").read_text(encoding="utf-8") == data_dictionary_md()


@pytest.mark.parametrize("path", GOLDEN, ids=lambda p: f"{p.parents[1].name}/{p.stem}")
def test_golden_tables_use_the_vocabulary(path: Path) -> None:
    df = pd.read_parquet(path)
    undocumented = [c for c in df.columns if describe(str(c)) is None]
    assert not undocumented, f"columns missing from results/schema.py: {undocumented}"
    assert not set(df.columns) & set(RETIRED), "retired column names"
    assert "experiment" in df.columns
    if "seed" in df.columns:
        assert df["seed"].dtype == "uint64"
    if "fault" in df.columns:
        assert set(df["fault"]) <= {"none"} | {x for x in df["fault"] if x.startswith("leg")}
    meta = pq.read_schema(path).metadata
    assert meta and any(k.startswith(b"legbots.column.") for k in meta)


def test_parquet_metadata_names_unit_and_missing_meaning(tmp_path: Path) -> None:
    write_parquet(
        tmp_path / "t.parquet", pd.DataFrame({"time_to_target_s": [1.0, float("nan")], "q12_rad": [0.1, 0.2]})
    )
    meta = pq.read_schema(tmp_path / "t.parquet").metadata
    entry = meta[b"legbots.column.time_to_target_s"].decode()
    assert "unit=s" in entry and "not reached" in entry
    assert b"legbots.column.q12_rad" in meta


def test_big_seeds_survive_as_uint64(tmp_path: Path) -> None:
    from legbots_cli.execution.runner import run_experiment

    toy = ROOT / "tests" / "fixtures" / "toy.yaml"
    run = run_experiment(toy, tmp_path / "runs").path
    df = pd.read_parquet(run / "episodes.parquet")
    assert df["seed"].dtype == "uint64"
    import json

    seeds = [u["seed"] for u in json.loads((run / "manifest.json").read_text())["units"]]
    assert [int(s) for s in df.drop_duplicates("unit_id")["seed"]] == seeds
    assert max(seeds) >= 2**63  # the toy run has a seed that float64 and int64 would both corrupt
