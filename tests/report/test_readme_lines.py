"""Issue 21 sec. 2: the README results block one can scan - one line per claim (verdict, key figure, link), papers
by authors and year, long per-condition tables and the repeated '(n < 6: no interval)' cells left to the reports."""

from __future__ import annotations

import json
from pathlib import Path
from types import SimpleNamespace

import pandas as pd

from legbots_cli.report.base import Finding, Section
from legbots_cli.report.builder import readme_results, short_citation, summary_md
from legbots_cli.report.qlearning.findings import finished_cell
from legbots_cli.report.verdicts import INCONCLUSIVE, Verdict

SEED1 = "001_35fba935060f4212.txt"


def _run(source: str = f"{SEED1}, Table 1") -> SimpleNamespace:
    manifest = {"profile": "paper", "replicates": 5, "experiment": "table1_coordination", "run_id": "r1"}
    return SimpleNamespace(manifest=manifest, config={"source": source})


def _section() -> Section:
    long_table = "| a | b |\n|---|---|\n" + "".join(f"| {i} | 0.3 (n < 6: no interval) |\n" for i in range(24))
    short_table = "| home | time |\n|---|---|\n| home1 | 12.0 (n < 6: no interval) |\n"
    summary = (
        f"Paper values from {SEED1}, Table 1.\n\n{short_table}\nSpeeds per condition:\n\n{long_table}\n![f](f.png)\n"
    )
    f = Finding.judged(
        "Motor schema is faster",
        "src",
        Verdict(INCONCLUSIVE, power=0.46, effect="the observed effect", n="10 vs 10"),
        "long evidence",
        figure="14 vs 24 s, p = 0.073, n = 10 vs 10",
    )
    return Section(title="Table 1", markdown="", findings=[f], summary=summary)


def test_one_line_per_claim_with_verdict_figure_and_link() -> None:
    text = summary_md(_run(), _section())  # type: ignore[arg-type]
    line = (
        "- Motor schema is faster: **inconclusive (power 46 % at n = 10 vs 10 against the observed effect)** — "
        "14 vs 24 s, p = 0.073, n = 10 vs 10 ([report](index.md))"
    )
    assert line in text.splitlines()
    assert "not reproduced" not in text


def test_papers_by_authors_and_year_and_long_tables_left_to_the_report() -> None:
    text = summary_md(_run(), _section())  # type: ignore[arg-type]
    assert SEED1 not in text and "H. Wicaksono et al. (2011)" in text
    assert "| home1 | 12.0† |" in text  # the short key table stays, its cell marked
    assert "Speeds per condition: a table of 24 rows, in the report." in text
    assert "| 23 |" not in text and "![f]" not in text
    assert text.count("n < 6") == 0 and text.count("fewer than 6 values") == 1  # one footnote
    assert short_citation("003_0efb416e21d204ad.txt") == "MSc thesis (2013)"


def test_readme_block_points_each_report_link_into_reports(tmp_path: Path) -> None:
    d = tmp_path / "reports" / "table1_coordination"
    d.mkdir(parents=True)
    (d / "summary.md").write_text(summary_md(_run(), _section()))  # type: ignore[arg-type]
    (d / "report.json").write_text(json.dumps({"profile": "paper", "run_id": "r1"}))
    block = readme_results(tmp_path / "reports")
    assert "([report](reports/table1_coordination/index.md))" in block and "](index.md)" not in block
    assert "Full report" not in block


def test_table2_cells_say_how_many_finished_and_their_median() -> None:
    e = pd.DataFrame({"success": [True, False, True, False], "time_s": [10.0, float("nan"), 14.0, 99.0]})
    assert finished_cell(e) == "2/4 finished, median 12.0 s"
    assert finished_cell(e.assign(success=False)) == "0/4 finished"
