"""The notebook API (issue 29, item 6): `load_run` on a str or a Path, censored times that say "not reached", and
docs/notebook.md's code reproducing the report's Table 1 from a run."""

from __future__ import annotations

import math
import re
from pathlib import Path

import pandas as pd
import pytest

from legbots_cli.config.errors import ConfigError
from legbots_cli.config.paths import data_dir
from legbots_cli.execution.runner import run_experiment

ROOT = Path(__file__).resolve().parents[2]
TOY = ROOT / "tests" / "fixtures" / "toy.yaml"
DOC = ROOT / "docs" / "notebook.md"


def test_load_run_takes_a_str_or_a_path(tmp_path: Path) -> None:
    from legbots_cli import RunData, load_run

    path = run_experiment(TOY, tmp_path / "runs", workers=1).path
    by_str, by_path = load_run(str(path)), load_run(path)
    assert isinstance(by_str.path, Path) and by_str.path == by_path.path
    assert RunData(str(path)).manifest == by_path.manifest  # the reader itself takes a str
    assert list(by_str.tables) == ["episodes"] and len(by_str.tables) == 1
    pd.testing.assert_frame_equal(by_str.tables["episodes"], by_path.table("episodes"))
    assert by_str.config["grid"] == {"mu": [0.0, 1.0]} and by_str.manifest["experiment"] == "toy"
    with pytest.raises(KeyError, match="no such table; it has episodes"):
        by_str.tables["steps"]
    with pytest.raises(ConfigError):
        load_run(tmp_path / "nothing")


def test_a_condition_with_none_reached_is_not_reached() -> None:
    from legbots_cli import median_reached, reached_times

    eps = pd.DataFrame(
        {
            "cond": ["a", "a", "a", "b", "b", "b", "c", "c"],
            "success": [True, True, False, False, False, False, True, False],
            "time_to_target_s": [10.0, 20.0, math.nan, math.nan, math.nan, math.nan, 24.4, math.nan],
        }
    )
    assert reached_times(eps).tolist()[:3] == [10.0, 20.0, math.inf]
    naive = eps.groupby("cond").time_to_target_s.median()
    assert naive["a"] == 15.0 and naive["c"] == 24.4  # what a plain median says: the misses skipped
    got = median_reached(eps, ["cond"])
    assert got["median"].tolist() == ["20.0", "not reached", "not reached"]
    assert got["reached"].tolist() == [2, 0, 1] and got["n"].tolist() == [3, 3, 2]
    assert math.isinf(got["median_s"].iloc[1])


def _blocks() -> list[str]:
    return re.findall(r"```python\n(.*?)```", DOC.read_text(encoding="utf-8"), flags=re.S)


def _report_table(index: Path) -> pd.DataFrame:
    """The report's 'Table 1 - time to reach the target' table."""
    text = index.read_text().split("## Table 1 - time to reach the target", 1)[1]
    all_lines = text.splitlines()
    first = next(i for i, ln in enumerate(all_lines) if ln.startswith("|"))
    end = next((i for i in range(first, len(all_lines)) if not all_lines[i].startswith("|")), len(all_lines))
    lines = all_lines[first:end]  # the first table after the heading
    head = [c.strip() for c in lines[0].strip("|").split("|")]
    rows = [[c.strip() for c in ln.strip("|").split("|")] for ln in lines[2:]]
    return pd.DataFrame(rows, columns=head)


def test_the_notebook_page_reproduces_the_reports_table1(tmp_path: Path) -> None:
    from legbots_cli.commands.report import do_report

    run = run_experiment(
        data_dir("experiments") / "table1_coordination.yaml",
        tmp_path / "runs",
        overrides=["home=[home1, home3]", "timeout_s=25"],  # short episodes: some reach the candle, some not
        replicates=2,
        workers=1,
    ).path
    (index,) = do_report([run], tmp_path / "runs", None, reports_root=tmp_path / "reports")
    blocks = _blocks()
    assert len(blocks) == 3
    first = blocks[0].replace('RUN = "runs/table1_coordination/20261218-084948-d12a16"', f"RUN = {str(run)!r}")
    assert first != blocks[0]  # the page's run directory was replaced by the test's run
    ns: dict = {}
    for code in [first, *blocks[1:]]:
        exec(compile(code, str(DOC), "exec"), ns)  # noqa: S102 - the documentation's own code
    table1 = ns["table1"]
    report = _report_table(index)[list(table1.columns)]
    pd.testing.assert_frame_equal(table1.astype(str), report)
    assert len(table1) == 4
