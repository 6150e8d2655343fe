"""reports/README.md indexes the experiments; the benchmark tables are bench/README.md's, rounded, with units
(issue 29, item 8). The committed files are what the builder makes of the committed reports and CSVs."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pandas as pd

from legbots_cli.config.paths import project_root
from legbots_cli.report.builder import bench_table, verdict_counts, write_index

REPORTS = project_root() / "reports"


def test_bench_cells_are_rounded_with_units_and_no_nan() -> None:
    df = pd.DataFrame(
        {"metric": ["a", "b"], "value": [0.0020833333333333333, 12345678.9], "unit": ["s", None], "wall_s": [1.5, 2]}
    )
    got = bench_table(df)
    assert list(got.columns) == ["metric", "value", "unit", "wall [s]"]
    assert got["value"].tolist() == ["0.002083", "1.235e+07"] and got["unit"].tolist() == ["s", ""]
    mixed = bench_table(pd.DataFrame({"value": ["298.18", "complete", "6", "0.30000000000000004"]}))
    assert mixed["value"].tolist() == ["298.2", "complete", "6", "0.3"]


def test_verdict_counts() -> None:
    meta = {"verdicts": [{"verdict": "held"}, {"verdict": "inconclusive (power 5 %)"}, {"verdict": "held"}]}
    assert verdict_counts(meta) == "2 held, 1 inconclusive"
    assert verdict_counts({}) == "no findings"


def test_the_index_has_one_line_per_experiment_and_no_bench_table(tmp_path: Path) -> None:
    root = tmp_path / "reports"
    (root / "a").mkdir(parents=True)
    (root / "a" / "index.md").write_text("# a")
    (root / "a" / "report.json").write_text(
        json.dumps({"profile": "paper", "title": "Title A", "verdicts": [{"verdict": "contradicted"}]})
    )
    (root / "bench").mkdir()
    (root / "bench" / "x.csv").write_text("metric,value,unit\nwall,0.0020833333333333333,\n")
    text = write_index(root).read_text()
    assert "- [a](a/index.md) — Title A: 1 contradicted" in text
    assert "[bench/README.md](bench/README.md)" in text and "| metric |" not in text
    bench = (root / "bench" / "README.md").read_text()
    assert "| wall | 0.002083 |  |" in bench and "nan" not in bench


def test_the_committed_indexes_are_the_builders(tmp_path: Path) -> None:
    copy = tmp_path / "reports"
    shutil.copytree(REPORTS, copy, ignore=shutil.ignore_patterns("quick", "local", "perturbed", "*.png", "*.gif"))
    write_index(copy)
    assert (copy / "README.md").read_text() == (REPORTS / "README.md").read_text()
    assert (copy / "bench" / "README.md").read_text() == (REPORTS / "bench" / "README.md").read_text()
    assert len((REPORTS / "README.md").read_text()) < 8000  # an index, not the benchmark tables


def test_report_index_only_rebuilds_the_indexes_from_the_folder(tmp_path: Path) -> None:
    from legbots_cli.contracts import ExitStatus
    from tests.helpers import cli

    copy = tmp_path / "reports"
    shutil.copytree(REPORTS, copy, ignore=shutil.ignore_patterns("quick", "local", "perturbed", "*.png", "*.gif"))
    (copy / "README.md").unlink()
    (copy / "bench" / "README.md").unlink()
    r = cli("report", "--index-only", "--out", str(copy))
    assert r.code == ExitStatus.OK and r.out.strip() == str(copy / "README.md")
    assert (copy / "README.md").read_text() == (REPORTS / "README.md").read_text()
    assert (copy / "bench" / "README.md").is_file()
    assert cli("report", "--index-only", "--out", str(tmp_path / "none")).code == ExitStatus.BAD_INPUT
