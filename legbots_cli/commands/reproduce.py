"""`legbots reproduce`: run every experiment of experiments/ on a profile, then write the report."""

from __future__ import annotations

import os
from pathlib import Path

import typer

from legbots_cli import console
from legbots_cli.commands.common import guarded
from legbots_cli.commands.report import do_report
from legbots_cli.commands.run import do_run
from legbots_cli.config.errors import ConfigError
from legbots_cli.config.experiment import load_experiment
from legbots_cli.config.paths import data_dir
from legbots_cli.execution.pool import WorkerPool


@guarded
def reproduce(
    profile: str = typer.Option("quick", "--profile", help="quick (minutes) or paper (the papers' sizes)."),
    workers: int = typer.Option(os.cpu_count() or 1, "--workers", min=1, help="Worker processes."),
    out: Path = typer.Option(Path("runs"), "--out", help="Folder of run directories."),
    reports: Path = typer.Option(Path("reports"), "--reports", help="Report folder."),
    only: list[str] = typer.Option([], "--only", help="Run only these experiments (names)."),
    bench: bool = typer.Option(True, "--bench/--no-bench", help="Also run the reward benchmark (Table 5.2)."),
) -> None:
    """Reproduce the papers' results: every experiment, then `legbots report`."""
    if profile not in ("paper", "quick"):
        raise ConfigError(f"unknown profile {profile!r}; use paper or quick", field="--profile")
    files = sorted(data_dir("experiments").glob("*.yaml"))
    if only:
        files = [f for f in files if f.stem in only]
        missing = set(only) - {f.stem for f in files}
        if missing:
            raise ConfigError(f"unknown experiment(s): {', '.join(sorted(missing))}", field="--only")
    # validate all first: a bad file stops everything before any run starts
    tasks = [load_experiment(f, profile=profile).task for f in files]  # type: ignore[arg-type]
    runs = []
    pool = WorkerPool(workers, tasks) if workers > 1 else None  # one warm pool for every experiment
    try:
        for f in files:
            console.note(f"== {f.stem} ({profile} profile)")
            runs.append(do_run(str(f), out, profile, None, None, [], workers, "auto", None, None, False, pool=pool))
    except BaseException:
        if pool is not None:
            pool.kill()
        raise
    if pool is not None:
        pool.close()
    if bench:
        from legbots_cli.commands.bench import run_bench

        try:
            run_bench("rewards", reports / "bench")
        except ModuleNotFoundError as e:
            console.note(f"reward benchmark unavailable: {e}")
    do_report(runs, out, reports)
