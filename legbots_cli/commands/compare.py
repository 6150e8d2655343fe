"""`legbots compare A B`: are two result sets the same within tolerance? Exit 1 if not."""

from __future__ import annotations

from pathlib import Path

import typer
from rich.table import Table

from legbots_cli import console
from legbots_cli.commands.common import guarded
from legbots_cli.config.errors import ConfigError
from legbots_cli.contracts import ExitStatus
from legbots_cli.results.compare import Tolerance, compare_runs
from legbots_cli.results.manifest import load_config, load_manifest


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
    """Per metric: both medians, the difference, a rank-test p-value, and a verdict.

    With --rtol/--atol the verdict is the tolerance on medians (golden checks; same counts and missing values
    required); without, it is statistical: a metric differs when Mann-Whitney's p < --alpha."""
    for p in (a, b):  # a garbage or unfinished run is refused, not compared
        m = load_manifest(p)
        if m["status"] != "complete":
            raise ConfigError(
                f"run is {m['status']}, not complete; finish it with legbots run --resume {p}", file=str(p)
            )
        load_config(p)
    statistical = rtol is None and atol is None
    tol = Tolerance(rtol=rtol or 0.0, atol=atol or 0.0, statistical=statistical, alpha=alpha)
    df = compare_runs(a, b, tol, tables or None)
    failed = df[~df["ok"]] if len(df) else df
    shown = df if show == "all" else failed
    if len(shown):
        rule = f"Mann-Whitney p >= {alpha}" if statistical else f"rtol={tol.rtol}, atol={tol.atol}"
        t = Table(title=f"compare {a} vs {b} ({rule})")
        for c in ["table", "condition", "metric", "n_a", "n_b", "median_a", "median_b", "diff", "p_value", "ok"]:
            t.add_column(c)
        for r in shown.itertuples(index=False):
            t.add_row(
                r.table,
                r.condition,
                r.metric,
                str(r.n_a),
                str(r.n_b),
                f"{r.median_a:.6g}",
                f"{r.median_b:.6g}",
                f"{r.diff:.3g}",
                f"{r.p_value:.3g}",
                "pass" if r.ok else "FAIL",
            )
        console.out.print(t)
    n_fail = int((~df["ok"]).sum()) if len(df) else 0
    console.out.print(f"{len(df) - n_fail} passed, {n_fail} failed" if len(df) else "nothing to compare")
    if n_fail or not len(df):
        raise typer.Exit(ExitStatus.DIFFERENCE)
