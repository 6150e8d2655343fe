"""Issue 29 item 5: `runs`, `compare` (incl. --show all) and `run --dry-run` fit 80 and 120 columns, break lines
between whole words only, and keep every status word, commit hash, id and column name whole."""

from __future__ import annotations

import io
import json
import shutil
from collections.abc import Iterator
from pathlib import Path

import pandas as pd
import pytest
from rich.console import Console

from legbots_cli import console
from legbots_cli.commands.compare import COLUMNS as COMPARE_COLUMNS
from legbots_cli.commands.compare import _table
from legbots_cli.commands.run import DRY_RUN_COLUMNS
from legbots_cli.commands.runs import COLUMNS as RUNS_COLUMNS
from legbots_cli.commands.tables import Col, fitted, layout, tokens, wrap
from legbots_cli.config.experiment import load_experiment
from legbots_cli.execution.runner import run_experiment
from legbots_cli.execution.units import expand_units

TOY = Path(__file__).resolve().parents[1] / "fixtures" / "toy.yaml"
WIDTHS = (80, 120)


@pytest.fixture
def screen(monkeypatch: pytest.MonkeyPatch) -> Iterator[dict[str, Console]]:
    """console.out replaced by a Console of a given width writing to a buffer (set screen['out'] per width)."""
    holder: dict[str, Console] = {}

    def use(width: int) -> Console:
        c = Console(width=width, file=io.StringIO(), soft_wrap=True, highlight=False, color_system=None)
        monkeypatch.setattr(console, "out", c)
        holder["out"] = c
        return c

    holder["use"] = use  # type: ignore[assignment]
    yield holder


def _text(c: Console) -> str:
    f = c.file
    assert isinstance(f, io.StringIO)
    return f.getvalue()


def _words(text: str) -> set[str]:
    return set(text.split())


def test_tokens_and_wrap_break_only_between_whole_words() -> None:
    assert tokens("seastar_learning_credit/20261222-111209-072539", "/") == [
        "seastar_learning_credit/",
        "20261222-111209-072539",
    ]
    assert tokens("a b.c", ".") == ["a", "b.", "c"]
    assert wrap("home=home1, coordinator=motor_schema, timeout_s=30", 26) == (
        "home=home1,\ncoordinator=motor_schema,\ntimeout_s=30"
    )
    assert wrap("toy/20261222-111206-e3f394", 10, "/") == "toy/\n20261222-111206-e3f394"  # too long: own line
    assert wrap("4/6 (2 failed)", 7) == "4/6 (2\nfailed)"
    assert wrap("a=1, coordinator=motor_schema, home=home1", 16, "=") == "a=1,\ncoordinator=\nmotor_schema,\nhome=home1"


def test_layout_drops_the_highest_drop_first_and_keeps_minima() -> None:
    cols = (Col("a", wrap=False), Col("b", wrap=False, drop=1), Col("c", wrap=False, drop=2))
    rows = [["x" * 10, "y" * 10, "z" * 10]]
    assert layout(cols, rows, 34) == {0: 10, 1: 10, 2: 10}
    assert layout(cols, rows, 30) == {0: 10, 1: 10}  # c (drop 2) goes first
    assert layout(cols, rows, 15) == {0: 10}
    table, left_out = fitted(cols, rows, 15)
    assert left_out == ["b", "c"] and len(table.columns) == 1


def _runs_dir(tmp_path: Path) -> Path:
    out = tmp_path / "runs"
    ok = run_experiment(TOY, out, profile="quick")
    bad = run_experiment(TOY, out, overrides=["fail_replicate=1"])
    assert ok.status == "complete" and bad.status == "failed"
    shutil.copytree(bad.path, out / "seastar_learning_credit" / bad.path.name)  # the longest experiment name
    return out


@pytest.mark.parametrize("width", WIDTHS)
def test_runs_table_keeps_status_commit_ids_and_names_whole(tmp_path: Path, width: int, screen: dict) -> None:
    out = _runs_dir(tmp_path)
    c = screen["use"](width)
    from legbots_cli.commands.runs import runs

    runs("", out, False)
    text = _text(c)
    assert max(len(line.rstrip()) for line in text.splitlines()) <= width, text
    words = _words(text)
    for col in RUNS_COLUMNS:
        assert col.name in words, (col.name, text)
    for d in sorted(out.glob("*/2*")):
        m = json.loads((d / "manifest.json").read_text())
        commit = (m.get("git_commit") or "?")[:7] + ("*" if m.get("git_dirty") else "")
        assert m["status"] in words and commit in words, text
        whole = f"{d.parent.name}/{d.name}" in words
        assert whole or {f"{d.parent.name}/", d.name} <= words, text  # broken after the slash only
    assert "comp" not in words and "lete" not in words


@pytest.mark.parametrize("width", WIDTHS)
def test_dry_run_table_keeps_ids_seeds_and_conditions_whole(width: int, screen: dict) -> None:
    c = screen["use"](width)
    sets = ["timeout_s=[30,60]"]
    from legbots_cli.commands.run import dry_run_units
    from legbots_cli.execution.runner import Invocation

    dry_run_units(Invocation("table1_coordination", "quick", tuple(sets)), None)
    text = _text(c)
    assert max(len(line.rstrip()) for line in text.splitlines()) <= width, text
    words = _words(text)
    assert {col.name for col in DRY_RUN_COLUMNS} <= words, text
    exp = load_experiment("table1_coordination", profile="quick", overrides=sets)
    for u in expand_units(exp):
        assert u.unit_id in words and str(u.seed) in words, text
        for k, v in u.condition.items():
            assert f"{k}={v}," in words or f"{k}={v}" in words, (k, v, text)
    assert "…" not in text  # nothing elided


def _compare_rows() -> pd.DataFrame:
    rows = []
    for cond in ("coordinator=motor_schema, home=home1", "coordinator=subsumption, home=home3"):
        for metric in ("time_to_target_s", "path_length_m", "collisions"):
            rows.append(
                {
                    "table": "outcomes",
                    "condition": cond,
                    "metric": metric,
                    "n_a": 10,
                    "n_b": 10,
                    "median_a": 24.43333333,
                    "median_b": float("nan"),
                    "p_value": 0.0123456,
                    "verdict": "not testable at this n" if metric == "collisions" else "FAIL",
                }
            )
    return pd.DataFrame(rows)


@pytest.mark.parametrize("width", WIDTHS)
@pytest.mark.parametrize("several", [False, True])
def test_compare_table_keeps_metric_names_and_verdicts_whole(width: int, several: bool) -> None:
    table, left_out = _table(_compare_rows(), several=several, width=width)
    c = Console(width=width, file=io.StringIO(), color_system=None)
    c.print(table)
    text = _text(c)
    assert max(len(line.rstrip()) for line in text.splitlines()) <= width, text
    words = _words(text)
    shown = {col.name for col in COMPARE_COLUMNS} - set(left_out)
    assert all(w in words for name in shown for w in name.split()), text
    for metric in ("time_to_target_s", "path_length_m", "collisions"):
        assert metric in words or f"outcomes.{metric}" in words or "outcomes." in words, text
        assert any(w.endswith(metric) for w in words), text
    assert {"home=home1", "FAIL", "testable", "n/a", "24.43"} <= words, text
    assert "coordinator=motor_schema," in words or {"coordinator=", "motor_schema,"} <= words, text  # after "=" only
    assert left_out == [] or width < 120
