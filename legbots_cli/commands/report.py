"""`legbots report`: rebuild reports/<experiment>/ from run directories (no simulation)."""

from __future__ import annotations

from pathlib import Path

import typer

from legbots_cli import console
from legbots_cli.commands.common import guarded
from legbots_cli.config.errors import ConfigError
from legbots_cli.report.builder import build_one, write_index
from legbots_cli.results.manifest import load_config, load_manifest
from legbots_cli.results.run import RunData
from legbots_cli.results.rundir import check_writable, latest_runs


def do_report(run_dirs: list[Path], runs_root: Path, out: Path) -> list[Path]:
    """Build one report per run (default: the latest complete run of each experiment) and the index."""
    import matplotlib

    matplotlib.use("Agg")
    if not run_dirs:
        run_dirs = latest_runs(runs_root)
        if not run_dirs:
            raise ConfigError("no complete runs found; run an experiment first (legbots run ...)", file=str(runs_root))
    for rd in run_dirs:  # every run checked (manifest, config, status) before anything is written
        m = load_manifest(rd)
        if m["status"] != "complete":
            raise ConfigError(
                f"run is {m['status']}, not complete; finish it with legbots run --resume {rd}", file=str(rd)
            )
        load_config(rd)
    created = not out.exists()
    check_writable(out)
    written = []
    try:
        for rd in run_dirs:
            path = build_one(RunData(rd), out)
            console.note(f"report {path}")
            written.append(path)
    except BaseException:
        if created and not any(out.iterdir()):  # leave no empty folder behind a refused report
            out.rmdir()
        raise
    index = write_index(out)
    console.out.print(str(index))
    return written


@guarded
def report(
    run_dirs: list[Path] = typer.Argument(None, help="Run directories (default: latest run of each experiment)."),
    out: Path = typer.Option(Path("reports"), "--out", help="Report folder."),
    runs: Path = typer.Option(Path("runs"), "--runs", help="Where to look for the latest runs."),
) -> None:
    """Rebuild tables and figures from Parquet results."""
    do_report(list(run_dirs or []), runs, out)
