"""`legbots show RUN`: a run's main table (its episodes) in the terminal, or as CSV on stdout or into a file."""

from __future__ import annotations

import math
from pathlib import Path

import pandas as pd
import typer
from rich.table import Table

from legbots_cli import console
from legbots_cli.commands.common import guarded
from legbots_cli.config.confine import is_safe_name
from legbots_cli.config.errors import ConfigError
from legbots_cli.results.atomic import write_text
from legbots_cli.results.run import RunData

MAIN_TABLE = "episodes"  # every task writes one row per episode (walk, trial) of every unit
HIDDEN = ("unit_index", "unit_id", "experiment", "seed")  # identity columns the terminal view leaves out
DEFAULT_ROWS = 40


def find_run(arg: Path, runs_root: Path) -> Path:
    """A run directory, or a bare run id looked up as runs_root/<experiment>/<id>."""
    if (arg / "manifest.json").is_file():
        return arg
    if is_safe_name(str(arg)) and not arg.exists():
        found = sorted(p for p in runs_root.glob(f"*/{arg}") if (p / "manifest.json").is_file())
        if len(found) == 1:
            return found[0]
        if found:
            raise ConfigError(
                f"run id {str(arg)!r} is in {len(found)} experiments; give the run directory", field="RUN"
            )
        raise ConfigError(f"no run {str(arg)!r} under {runs_root}/", field="RUN")
    raise ConfigError("not a run directory (no manifest.json)", file=str(arg), field="RUN")


def main_table(run: RunData, name: str | None = None, columns: list[str] | None = None) -> pd.DataFrame:
    """The run's table `name` (default: episodes, else its first table), with only `columns` when given."""
    names = list(run.tables)
    name = name or (MAIN_TABLE if MAIN_TABLE in names else (names[0] if names else None))
    if name is None or name not in names:
        raise ConfigError(
            f"no table {name!r}; the run has {', '.join(names) or 'no tables'}", file=str(run.path), field="--table"
        )
    df = run.tables[name]
    if columns:
        unknown = [c for c in columns if c not in df.columns]
        if unknown:
            raise ConfigError(
                f"no column {unknown[0]!r} in {name}; it has {', '.join(map(str, df.columns))}", field="--columns"
            )
        df = df[columns]
    return df


def _cell(v: object) -> str:
    if isinstance(v, float):
        return "-" if math.isnan(v) else f"{v:.4g}"  # a missing value (e.g. the time of an episode not reached)
    return str(v)


def _width(df: pd.DataFrame, col: str) -> int:
    return max([len(str(col)), *(len(_cell(v)) for v in df[col])])


def blocks(df: pd.DataFrame, keys: list[str], width: int) -> list[list[str]]:
    """The columns in blocks that each fit `width` characters, every block led by the `keys` (the condition
    columns), as pandas' to_string wraps a wide frame: no cell is cut or elided."""
    keys = [k for k in keys if k in df.columns]
    rest = [c for c in df.columns if c not in keys]
    used = sum(_width(df, k) + 2 for k in keys)
    out: list[list[str]] = []
    block: list[str] = []
    for c in rest:
        w = _width(df, c) + 2
        if block and used + sum(_width(df, b) + 2 for b in block) + w > width:
            out.append(keys + block)
            block = []
        block.append(c)
    if block or not out:
        out.append(keys + block)
    return out


def rich_table(df: pd.DataFrame, columns: list[str]) -> Table:
    """A Rich table of `columns`, every cell whole (each column as wide as its widest cell)."""
    table = Table(show_header=True, box=None, pad_edge=False)
    for c in columns:
        numeric = pd.api.types.is_numeric_dtype(df[c]) and not pd.api.types.is_bool_dtype(df[c])
        table.add_column(str(c), no_wrap=True, min_width=_width(df, c), justify="right" if numeric else "left")
    for row in df[columns].itertuples(index=False):
        table.add_row(*(_cell(v) for v in row))
    return table


@guarded
def show(
    run_dir: Path = typer.Argument(..., help="Run directory (or its run id)."),
    table: str | None = typer.Option(None, "--table", help="Which table (default: episodes)."),
    columns: str | None = typer.Option(None, "--columns", help="Comma-separated columns (default: all but ids)."),
    rows: int = typer.Option(DEFAULT_ROWS, "--rows", min=0, help="Rows shown in the terminal (0: all)."),
    csv: bool = typer.Option(False, "--csv", help="CSV, every row and column (or --columns), instead of a table."),
    csv_out: Path | None = typer.Option(None, "--out", help="With --csv: write the CSV to this file, not stdout."),
    runs: Path = typer.Option(Path("runs"), "--runs", help="Where a bare run id is looked up."),
) -> None:
    """Print a run's main table, or export it as CSV (stdout, or --out FILE)."""
    out = csv_out
    if out is not None and not csv:
        raise ConfigError("--out writes the CSV: add --csv", field="--out")
    run = RunData(find_run(run_dir, runs))
    picked = [c.strip() for c in columns.split(",") if c.strip()] if columns else None
    df = main_table(run, table, picked)
    if csv:
        text = df.to_csv(index=False, lineterminator="\n")
        if out is None:
            typer.echo(text, nl=False)
            return
        write_text(out, text)
        console.note(f"{len(df)} rows x {len(df.columns)} columns -> {out}")
        console.out.print(str(out))
        return
    if picked is None:
        df = df[[c for c in df.columns if c not in HIDDEN]]
    shown = df if rows == 0 else df.head(rows)
    keys = ["replicate", *(run.config.get("grid") or {})]
    console.out.print(f"{run.experiment}/{run.run_id}: {table or MAIN_TABLE}, {len(df)} rows")
    for i, cols in enumerate(blocks(shown, keys if picked is None else [], console.out.width)):
        if i:
            console.out.print("")
        console.out.print(rich_table(shown, cols))
    if rows and len(df) > rows:
        console.note(f"{len(df) - rows} more rows: --rows 0 shows them all, --csv exports them")
