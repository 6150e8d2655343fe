"""Reports keep every condition (issue 29, item 2): a grid knob added by --set is a condition column in every table,
the report built once per value, the assumptions stating each value."""

from __future__ import annotations

from pathlib import Path

from legbots_cli.commands.report import do_report
from legbots_cli.config.paths import data_dir
from legbots_cli.execution.runner import run_experiment
from legbots_cli.report.base import Finding, Section
from legbots_cli.report.slices import Slice, _assumptions, added_knobs, merge_tables, varying_values, with_columns
from legbots_cli.results.run import RunData

TOY = Path(__file__).resolve().parents[1] / "fixtures" / "toy.yaml"


def test_condition_columns_are_added_to_every_table() -> None:
    md = "intro\n\n| a | b |\n|---|---|\n| 1 | 2 |\n| 3 | 4 |\n\ntext\n\n| c |\n|---|\n| x |\n"
    got = with_columns(md, Slice({"timeout_s": 30, "light": "on"}))
    assert got == (
        "intro\n\n| timeout_s | light | a | b |\n|---|---|---|---|\n| 30 | on | 1 | 2 |\n| 30 | on | 3 | 4 |\n\n"
        "text\n\n| timeout_s | light | c |\n|---|---|---|\n| 30 | on | x |\n"
    )


def test_slices_whose_tables_line_up_become_one_table() -> None:
    a = with_columns("head\n\n| x |\n|---|\n| 1 |\n", Slice({"k": 1}))
    b = with_columns("head\n\n| x |\n|---|\n| 2 |\n", Slice({"k": 2}))
    assert merge_tables([a, b]) == "head\n\n| k | x |\n|---|---|\n| 1 | 1 |\n| 2 | 2 |\n"
    c = with_columns("other\n\n| y |\n|---|\n| 3 |\n", Slice({"k": 3}))
    assert merge_tables([a, c]) == a + "\n" + c  # not the same shape: one after the other


def test_assumptions_state_each_value_that_differs() -> None:
    one = Section("t", "", assumptions=["arena complete", "timeout 30.0 s"])
    two = Section("t", "", assumptions=["arena complete", "timeout 60.0 s"])
    got = _assumptions([(Slice({"timeout_s": 30}), one), (Slice({"timeout_s": 60}), two)])
    assert got == ["arena complete", "timeout_s = 30: timeout 30.0 s", "timeout_s = 60: timeout 60.0 s"]


def test_a_knob_of_the_file_does_not_split_the_report(tmp_path: Path) -> None:
    run = RunData(run_experiment(TOY, tmp_path / "runs", overrides=["mu=[0.0, 2.0]", "shift=[0, 1]"], workers=1).path)
    assert added_knobs(run) == ["shift"]  # mu is the file's own grid knob
    assert varying_values(run) == [
        "Parameters that differ across this run's conditions: `mu` 0.0, 2.0; `shift` 0.0, 1.0."
    ]


def test_a_table1_copy_with_two_timeouts_reports_them_as_separate_rows(tmp_path: Path) -> None:
    copy = tmp_path / "my_table1.yaml"  # a copied file: its own name, so its runs and reports are its own
    copy.write_text((data_dir("experiments") / "table1_coordination.yaml").read_text().replace("name: ", "# name: "))
    run = run_experiment(
        copy, tmp_path / "runs", overrides=["home=home2", "timeout_s=[10, 20]"], replicates=1, workers=1
    ).path
    (index,) = do_report([run], tmp_path / "runs", None, reports_root=tmp_path / "reports")
    text = index.read_text()
    table = [ln for ln in text.splitlines() if ln.startswith("| ") and "| home2 | Subsumption |" in ln]
    assert [ln.split(" | ")[0] for ln in table] == ["| 10", "| 20"]  # one row per timeout, the timeout its column
    assert "| timeout_s | home | coordinator |" in text
    assert (
        "\n## timeout_s = 10\n" in text
        and "\n## timeout_s = 20\n" in text
        and "\n### Table 1 - time to reach the target" in text
    )
    assert "(timeout_s-10/trajectories.png)" in text and (index.parent / "timeout_s-20" / "trajectories.png").is_file()
    assumptions = text.split("## Assumptions")[1]
    assert "timeout_s = 10: Timing:" in assumptions and "timeout 10.0 s" in assumptions
    assert "timeout_s = 20: Timing:" in assumptions and "timeout 20.0 s" in assumptions
    assert "`coordinator` subsumption, motor_schema; `timeout_s` 10.0, 20.0." in assumptions
    assert "[timeout_s = 10] |" in text and "[timeout_s = 20] |" in text  # each finding names its slice
    summary = (index.parent / "summary.md").read_text()
    rows = [ln for ln in summary.splitlines() if ln.startswith("| 10 |") or ln.startswith("| 20 |")]
    assert len(rows) == 2  # the README entry's table: one row per timeout


def test_a_finding_is_labelled_by_its_slice() -> None:
    from legbots_cli.report.slices import _finding

    f = _finding(Finding("claim", "src", True, "ev"), Slice({"k": "a"}))
    assert f.claim == "claim [k = a]" and f.held is True
