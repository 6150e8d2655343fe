"""`legbots reproduce`: run every experiment of experiments/ on a profile, then write the report."""

from __future__ import annotations

import os
import signal
import threading
from collections.abc import Callable
from contextlib import AbstractContextManager
from pathlib import Path

import typer

from legbots_cli import console
from legbots_cli.commands.common import guarded
from legbots_cli.commands.report import do_report
from legbots_cli.commands.run import MAX_MEMORY, UNIT_TIMEOUT, RichProgress, do_run, failed_line, terminate_as_interrupt
from legbots_cli.config.choices import Profile, ProfileChoice, StreamExecutor
from legbots_cli.config.errors import ConfigError
from legbots_cli.config.experiment import load_experiment
from legbots_cli.config.paths import data_dir
from legbots_cli.contracts import ExitStatus
from legbots_cli.execution import runner
from legbots_cli.execution.executors import RayCluster
from legbots_cli.execution.pool import WorkerPool
from legbots_cli.execution.runner import Execution, Invocation


def _stream_all(
    files: list[Path],
    out: Path,
    profile: Profile,
    runner_of: Callable[[], AbstractContextManager[runner.JobRunner]],
    reports: Path,
    built: dict[Path, Path],
    unit_timeout: float | None = None,
) -> list[Path]:
    """Every experiment's units as one stream on one job runner (runner.run_experiments: a warm pool, or a Ray
    cluster); each run's report is built in this process as soon as the run is sealed, while the workers go on with
    the next units (`built`:
    run -> report; a report that fails here is left to do_report, which raises its error). Exit 3 after all the
    experiments ran if a unit failed."""
    if threading.current_thread() is threading.main_thread():
        signal.signal(signal.SIGTERM, terminate_as_interrupt)
    from legbots_cli.report.builder import build_one
    from legbots_cli.results.run import RunData

    def done(o: runner.RunOutcome) -> None:
        console.note(f"{o.path.parent.name}: {o.n_units} units ({o.n_run} run now) -> {o.path}")
        console.out.print(str(o.path))
        if o.status != "complete":
            return
        try:
            built[o.path] = build_one(RunData(o.path), reports)
        except Exception:  # any error: built again by do_report, which reports it
            return
        console.note(f"report {built[o.path]}")

    names = ", ".join(f.stem for f in files)
    console.note(f"== {len(files)} experiments ({profile} profile), units queued in this order: {names}")
    with runner_of() as pool:  # one warm pool (or cluster connection); killed on any exception
        outcomes = runner.run_experiments(
            [str(f) for f in files],
            out,
            pool,
            profile=profile,
            progress=RichProgress("reproduce"),
            on_done=done,
            unit_timeout_s=unit_timeout,
        )
    failed = [o for o in outcomes if o.status != "complete"]
    for o in failed:
        console.error(failed_line(o))
    if failed:
        raise typer.Exit(ExitStatus.UNIT_FAILED)
    return [o.path for o in outcomes]


def _check_timeout(unit_timeout: float | None, executor: str) -> float | None:
    """`--unit-timeout` checked before anything runs: seconds >= 0, and not with Ray (a Ray task is Ray's to stop)."""
    if unit_timeout is None:
        return None
    if not unit_timeout >= 0:
        raise ConfigError(f"must be a number of seconds >= 0, not {unit_timeout:g}", field="--unit-timeout")
    if executor == "ray" and unit_timeout > 0:
        raise ConfigError("--unit-timeout needs the pool executor, not ray", field="--unit-timeout")
    return unit_timeout


@guarded
def reproduce(
    profile_choice: ProfileChoice = typer.Option(
        ProfileChoice.quick, "--profile", metavar="paper|quick", help="quick (minutes) or paper (the papers' sizes)."
    ),
    workers: int = typer.Option(os.cpu_count() or 1, "--workers", min=1, help="Worker processes."),
    out: Path = typer.Option(Path("runs"), "--out", help="Folder of run directories."),
    reports: Path = typer.Option(
        None,
        "--reports",
        help="Report folder (default: reports/ for the paper profile, reports/quick/ for the quick one).",
    ),
    only: list[str] = typer.Option([], "--only", help="Run only these experiments (names)."),
    bench: bool = typer.Option(True, "--bench/--no-bench", help="Also run the reward benchmark (Table 5.2)."),
    max_memory: float | None = MAX_MEMORY,
    unit_timeout: float | None = UNIT_TIMEOUT,
    executor: StreamExecutor = typer.Option(
        StreamExecutor.pool,
        "--executor",
        metavar="pool|ray",
        help="pool (this machine's cores) or ray (a Ray cluster).",
    ),
    ray_address: str | None = typer.Option(
        None, "--ray-address", help="Ray cluster address for --executor ray (e.g. auto: the local `ray start --head`)."
    ),
    multiverse: bool = typer.Option(
        True, "--multiverse/--no-multiverse", help="Paper profile: also run the NXT experiments' multiverses."
    ),
) -> None:
    """Reproduce the papers' results: the reward benchmark, every experiment, then `legbots report` (paper
    profile: reports/ and the README's results block; quick profile: reports/quick/, the committed reports
    untouched). With several workers the experiments' units run as one stream on one warm pool, and each report is
    built as soon as its run is complete."""
    profile = profile_choice.literal()
    if executor == "ray" and max_memory is not None:
        raise ConfigError("--max-memory needs the pool executor, not ray", field="--max-memory")
    timeout = _check_timeout(unit_timeout, executor)
    if max_memory is not None:
        from legbots_cli.execution.memory import check_cap

        try:
            check_cap(max_memory)
        except ValueError as e:
            raise ConfigError(str(e), field="--max-memory") from None
    files = sorted(data_dir("experiments").glob("*.yaml"))
    if only:
        files = [f for f in files if f.stem in only]
        missing = set(only) - {f.stem for f in files}
        if missing:
            raise ConfigError(f"unknown experiment(s): {', '.join(sorted(missing))}", field="--only")
    # validate all first: a bad file stops everything before any run starts
    tasks = [load_experiment(f, profile=profile).task for f in files]
    from legbots_cli.report.builder import default_out

    reports = reports if reports is not None else default_out(profile)
    if bench:  # first, on a machine nothing else of this command loads (its timings), and before the reports
        from legbots_cli.commands.bench import run_bench

        try:  # quick: best of 3 interleaved rounds of 100 single calls (`legbots bench rewards`: 5 of 200)
            run_bench("rewards", reports / "bench", **({"rounds": 3, "n_single": 100} if profile == "quick" else {}))
        except ModuleNotFoundError as e:
            console.note(f"reward benchmark unavailable: {e}")
    runs = []
    built: dict[Path, Path] = {}
    if executor == "ray":
        runs = _stream_all(files, out, profile, lambda: RayCluster(ray_address), reports, built)
    elif workers > 1:
        runs = _stream_all(
            files, out, profile, lambda: WorkerPool(workers, tasks, max_memory_mb=max_memory), reports, built, timeout
        )
    else:
        for f in files:
            console.note(f"== {f.stem} ({profile} profile)")
            runs.append(
                do_run(
                    Invocation(str(f), profile),
                    Execution(workers, "auto", None, None, max_memory, timeout),
                    out,
                    None,
                    False,
                )
            )
    if multiverse and profile == "paper":
        exe = runner.Execution(workers, "ray" if executor == "ray" else "pool", ray_address, None, max_memory)
        built = _multiverses(files, out, reports, exe, built)
    do_report(runs, out, reports, reports_root=reports if profile == "paper" else Path("reports"), built=built)


def _multiverses(
    files: list[Path], out: Path, reports: Path, exe: runner.Execution, built: dict[Path, Path]
) -> dict[Path, Path]:
    """The NXT experiments' multiverses (issue 34), each universe at the experiment's own n; the chosen universe is
    the run just made (same units, same commit). Their reports are left to do_report, to show the robustness."""
    from legbots_cli.commands.multiverse import Ask, do_multiverse
    from legbots_cli.plugins import NXT

    nxt = [f for f in files if load_experiment(f).task in NXT.tasks and load_experiment(f).assumptions]
    for f in nxt:
        console.note(f"== multiverse of {f.stem}")
        do_multiverse(Ask(str(f), "paper"), out, reports, exe, quiet=True, rebuild=False)
    names = {f.stem for f in nxt}
    return {run: rep for run, rep in built.items() if run.parent.name not in names}
