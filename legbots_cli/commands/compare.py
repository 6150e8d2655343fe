"""`legbots compare A B`: are two result sets the same within tolerance? Exit 1 if not."""

from __future__ import annotations

import textwrap
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
import typer
from rich import box
from rich.table import Table

from legbots_cli import console
from legbots_cli.commands.common import guarded
from legbots_cli.commands.tables import Col, fitted, left_out_line
from legbots_cli.config.errors import ConfigError
from legbots_cli.contracts import ExitStatus
from legbots_cli.report.rank_tests import TestResult
from legbots_cli.report.verdicts import NOT_TESTABLE, testable
from legbots_cli.results.compare import Tolerance, compare_runs, different_experiments
from legbots_cli.results.manifest import load_config, load_manifest
from legbots_cli.results.run import RunData


@guarded
def compare(
    a: Path = typer.Argument(..., help="Run directory A."),
    b: Path = typer.Argument(..., help="Run directory B (the reference, e.g. a golden set)."),
    rtol: float | None = typer.Option(None, "--rtol", min=0.0, help="Relative tolerance on medians."),
    atol: float | None = typer.Option(None, "--atol", min=0.0, help="Absolute tolerance on medians."),
    alpha: float = typer.Option(
        0.05, "--alpha", min=0.0, max=1.0, help="Without tolerances: a metric fails when the rank test gives p < alpha."
    ),
    tables: list[str] = typer.Option([], "--table", help="Tables to compare (default: all but steps)."),
    show: str = typer.Option("fail", "--show", help="Rows to print: all or fail."),
) -> None:
    """Per metric: both medians, a rank-test p-value, and a verdict (runs of one experiment only).

    With --rtol/--atol the verdict is the tolerance on medians (golden checks; same counts and missing values
    required); without, it is statistical: a metric differs when Mann-Whitney's p < --alpha, and is "not
    testable at this n" when the smallest p the test can reach at these n is >= --alpha."""
    for p in (a, b):  # a garbage or unfinished run is refused, not compared
        m = load_manifest(p)
        if m["status"] != "complete":
            raise ConfigError(
                f"run is {m['status']}, not complete; finish it with legbots run --resume {p}", file=str(p)
            )
        load_config(p)
    why = different_experiments(RunData(a), RunData(b))
    if why:
        raise ConfigError(why, file=str(a))
    statistical = rtol is None and atol is None
    tol = Tolerance(rtol=rtol or 0.0, atol=atol or 0.0, statistical=statistical, alpha=alpha)
    df = compare_runs(a, b, tol, tables or None)
    if len(df):
        df["verdict"] = [_verdict(r, statistical, alpha) for r in df.itertuples(index=False)]
    counts = df["verdict"].value_counts().to_dict() if len(df) else {}
    shown = df if show == "all" else df[df["verdict"] == FAIL] if len(df) else df
    rule = f"Mann-Whitney, two-sided, alpha {alpha}" if statistical else f"rtol={tol.rtol}, atol={tol.atol}"
    for line in (f"A: {a}", f"B: {b}", f"rule: {rule}"):
        console.out.print(_wrap(line))
    if len(shown):
        table, left_out = _table(shown, several=df["table"].nunique() > 1, width=console.out.width)
        console.out.print(table)
        if left_out:
            console.out.print(left_out_line(left_out, console.out.width))
    n_fail, n_pass, n_nt = counts.get(FAIL, 0), counts.get(PASS, 0), counts.get(NOT_TESTABLE, 0)
    if not len(df):
        console.out.print("nothing to compare")
    else:
        tail = f", {n_nt} {NOT_TESTABLE}" if n_nt else ""
        console.out.print(f"{n_pass} passed, {n_fail} failed{tail}")
    if n_nt:
        console.out.print(_wrap(power_floor_line(df[df["verdict"] == NOT_TESTABLE], alpha)))
    if n_fail or not len(df):
        raise typer.Exit(ExitStatus.DIFFERENCE)


PASS, FAIL = "pass", "FAIL"
WIDTH: int = 80  # compare's output fits an 80-column terminal


def _wrap(line: str) -> str:
    return "\n".join(textwrap.wrap(line, WIDTH, subsequent_indent="  ", break_on_hyphens=False)) or line


def _verdict(r: Any, statistical: bool, alpha: float) -> str:
    """pass / FAIL, or (statistical rule) 'not testable at this n' when the rank test cannot reach p < alpha."""
    if not r.ok:
        return FAIL
    if statistical and r.metric != "(table)":
        t = TestResult(float(r.p_value), float(r.p_min), "two-sided Mann-Whitney", f"{r.n_a} vs {r.n_b}")
        if not testable(t, alpha=alpha):
            return NOT_TESTABLE
    return PASS


def power_floor_line(rows: pd.DataFrame, alpha: float) -> str:
    """One line: at these n the rank test cannot find any difference (its smallest p is >= alpha)."""
    sizes = sorted({(int(r.n_a), int(r.n_b), float(r.p_min)) for r in rows.itertuples(index=False)})
    parts = [f"{na} vs {nb}: {pm:.3g}" if np.isfinite(pm) else f"{na} vs {nb}: no values" for na, nb, pm in sizes]
    return (
        f"{NOT_TESTABLE}: {len(rows)} metric(s) cannot differ at alpha {alpha}, whatever the data; the smallest "
        f"two-sided Mann-Whitney p at n = {'; '.join(parts[:3])}{' ...' if len(parts) > 3 else ''} is >= alpha "
        "(more replicates, or --rtol/--atol)"
    )


def _num(v: float) -> str:
    return "n/a" if not np.isfinite(v) else f"{v:.4g}"


COLUMNS: tuple[Col, ...] = (
    Col("metric", breaks="."),  # table.metric: may break after the dot, never inside a name
    Col("condition", breaks="="),  # "k=v, k=v": wraps between entries, at a pinch after an "="
    Col("n", justify="right", wrap=False),
    Col("median A", justify="right", wrap=False),
    Col("median B", justify="right", wrap=False),
    Col("p", justify="right", wrap=False, drop=1),  # at a narrow terminal the p-value is left out (the verdict stays)
    Col("verdict"),
)


def _table(rows: pd.DataFrame, several: bool, width: int) -> tuple[Table, list[str]]:
    """The rows as a table fitted to `width` characters, and the columns left out."""
    cells = [
        [
            f"{r.table}.{r.metric}" if several else str(r.metric),
            str(r.condition),
            f"{r.n_a}/{r.n_b}",
            _num(r.median_a),
            _num(r.median_b),
            _num(r.p_value),
            "not testable" if r.verdict == NOT_TESTABLE else str(r.verdict),
        ]
        for r in rows.itertuples(index=False)
    ]
    return fitted(COLUMNS, cells, width, box=box.SIMPLE_HEAD)
