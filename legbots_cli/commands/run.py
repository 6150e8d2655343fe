"""`legbots run`: simulate an experiment and write its run directory (last stdout line: the run directory)."""

from __future__ import annotations

import os
import signal
import threading
from pathlib import Path
from typing import Any

import typer
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn, TimeRemainingColumn

from legbots_cli import console
from legbots_cli.commands.common import guarded
from legbots_cli.commands.tables import Col, fitted, left_out_line
from legbots_cli.config.choices import ExecutorChoice, ProfileChoice
from legbots_cli.contracts import ExitStatus
from legbots_cli.execution import runner
from legbots_cli.execution.memory import ENV_CAP


class RichProgress(runner.Progress):
    """A progress bar over episodes (ETA) with a unit counter, on stderr."""

    def __init__(self, label: str, enabled: bool = True) -> None:
        self.label = label
        self.enabled = enabled
        self.bar: Progress | None = None

    def start(self, total_units: int, total_episodes: int, done_units: int, done_episodes: int) -> None:
        self.total_units, self.done_units = total_units, done_units
        if not self.enabled:
            return
        self.bar = Progress(
            TextColumn("{task.description}"),
            BarColumn(),
            MofNCompleteColumn(),
            TextColumn("episodes"),
            TimeElapsedColumn(),
            TextColumn("eta"),
            TimeRemainingColumn(),
            console=console.err,
            transient=False,
        )
        self.bar.start()
        self.task = self.bar.add_task(self._desc(), total=max(total_episodes, 1), completed=done_episodes)

    def _desc(self) -> str:
        return f"{self.label} units {self.done_units}/{self.total_units}"

    def episodes(self, n: int) -> None:
        if self.bar:
            self.bar.advance(self.task, n)

    def unit_done(self, record: dict[str, Any]) -> None:
        self.done_units += 1
        if record["status"] != "complete":
            console.error(f"unit {record['unit_id']} failed: {record.get('error')}")
        if self.bar:
            self.bar.update(self.task, description=self._desc())

    def note(self, message: str) -> None:
        console.note(message)

    def stop(self) -> None:
        if self.bar:
            self.bar.stop()


def failed_line(outcome: runner.RunOutcome) -> str:
    """The one line a run with failed units ends with: the first failed unit and its error, how many, and the
    command that runs them again."""
    first = outcome.failed[0] if outcome.failed else {}
    more = f" (and {len(outcome.failed) - 1} more)" if len(outcome.failed) > 1 else ""
    return (
        f"unit {first.get('unit_id')} failed: {first.get('error')}{more}; {len(outcome.failed)} of "
        f"{outcome.n_units} units failed (see {outcome.path}/manifest.json); rerun them with: "
        f"legbots run --resume {outcome.path}"
    )


MAX_MEMORY = typer.Option(
    None,
    "--max-memory",
    envvar=ENV_CAP,
    show_envvar=True,
    help="Cap on each worker's resident memory, MB: a unit over it fails alone (exit 3), the machine is spared.",
)


UNIT_TIMEOUT = typer.Option(
    None,
    "--unit-timeout",
    metavar="S",
    help="Seconds a unit in a worker process may run before its worker is killed and the unit retried once "
    "(default: from each task's cost estimate, see `legbots describe`; 0: no limit).",
)


def terminate_as_interrupt(signum: int, frame: object) -> None:
    """SIGTERM (a scheduler or `kill`) ends a run like Ctrl-C: finished units are kept, the run is resumable."""
    raise KeyboardInterrupt


def do_run(inv: runner.Invocation, exe: runner.Execution, out: Path, resume: Path | None, quiet: bool) -> Path:
    """Run one experiment (`inv`: what, `exe`: how, on `exe.pool` if given) and print its run directory; exit 3 if
    a unit failed."""
    label = Path(inv.path).stem if inv.path else (resume.parent.name if resume else "run")
    if threading.current_thread() is threading.main_thread():
        signal.signal(signal.SIGTERM, terminate_as_interrupt)
    progress = RichProgress(label, enabled=not quiet)
    outcome = runner.execute(inv, exe, out, resume=resume, progress=progress)
    if outcome.status != "complete":
        console.error(failed_line(outcome))
        console.out.print(str(outcome.path))
        raise typer.Exit(ExitStatus.UNIT_FAILED)
    console.note(f"{outcome.n_units} units ({outcome.n_run} run now) -> {outcome.path}")
    console.out.print(str(outcome.path))
    return outcome.path


@guarded
def run(
    experiment: str = typer.Argument("", help="Experiment YAML (or its name under experiments/)."),
    out: Path = typer.Option(Path("runs"), "--out", help="Folder of run directories."),
    seed: int | None = typer.Option(None, "--seed", help="Root seed (overrides the file's)."),
    replicates: int | None = typer.Option(None, "--replicates", min=1, help="Replicates per condition."),
    sets: list[str] = typer.Option([], "--set", help="Override a knob: key=value (YAML value; a list forms a grid)."),
    workers: int = typer.Option(
        os.cpu_count() or 1,
        "--workers",
        min=1,
        show_default="one per core",
        help="Worker processes (1 runs in-process).",
    ),
    profile: ProfileChoice = typer.Option(ProfileChoice.paper, "--profile", help="paper or quick."),
    executor: ExecutorChoice = typer.Option(
        ExecutorChoice.auto,
        "--executor",
        metavar="auto|process|pool|ray",
        help="auto, process (in-process), pool or ray.",
    ),
    ray_address: str | None = typer.Option(None, "--ray-address", help="Ray cluster address for --executor ray."),
    resume: Path | None = typer.Option(
        None, "--resume", help="Run only the missing units of this run directory (or run id)."
    ),
    quiet: bool = typer.Option(False, "--quiet", "-q", help="No progress bar."),
    max_memory: float | None = MAX_MEMORY,
    unit_timeout: float | None = UNIT_TIMEOUT,
    dry_run: bool = typer.Option(False, "--dry-run", help="Print the units it would run and exit; write nothing."),
    gui: bool = typer.Option(
        False, "--gui", help="Watch the first unit in PyBullet's window (needs a display); writes nothing."
    ),
) -> None:
    """Simulate an experiment; write Parquet results under runs/<experiment>/<run-id>/."""
    from legbots_cli.config.errors import ConfigError

    if not experiment and resume is None:
        raise ConfigError("give an experiment file or --resume RUN_DIR", field="EXPERIMENT")
    if resume is not None and (experiment or sets or seed is not None or replicates is not None):
        raise ConfigError(
            "a resumed run keeps its experiment and settings; drop EXPERIMENT, --set, --seed and --replicates",
            field="--resume",
        )
    if resume is None:  # what the profile changes in the file, one line each (issue 29)
        from legbots_cli.config.experiment import profile_changes

        for line in profile_changes(experiment, profile.literal()):
            console.note(line)
    inv = runner.Invocation(experiment, profile.literal(), tuple(sets), seed, replicates)
    if dry_run:
        dry_run_units(inv, resume)
        return
    if gui:
        from legbots_cli.render.gui import watch

        watch(inv)
        return
    exe = runner.Execution(workers, executor.literal(), ray_address, None, max_memory, unit_timeout)
    do_run(inv, exe, out, resume, quiet)


DRY_RUN_COLUMNS: tuple[Col, ...] = (
    Col("index", justify="right", wrap=False, short="#"),
    Col("unit_id", wrap=False),
    Col("replicate", justify="right", wrap=False, short="rep"),
    Col("seed", justify="right", wrap=False, drop=1),  # the unit's seed; at a narrow terminal left out
    Col("condition", breaks="="),  # "k=v, k=v": wraps between entries, at a pinch after an "="
)


def dry_run_units(inv: runner.Invocation, resume: Path | None) -> None:
    """Print the units a run would execute (with --resume: the ones not yet complete); writes nothing."""
    from legbots_cli.execution.units import expand_units

    if resume is not None:
        from legbots_cli.render.replay import stored_experiment
        from legbots_cli.results.rundir import RunDir

        exp, rd = stored_experiment(resume), RunDir(resume)  # read only: a dry run takes no lock
        units = [u for u in expand_units(exp) if not rd.is_done(u.unit_id)]
    else:
        exp = inv.experiment()
        units = expand_units(exp)
    rows = [
        [str(u.index), u.unit_id, str(u.replicate), str(u.seed), ", ".join(f"{k}={v}" for k, v in u.condition.items())]
        for u in units
    ]
    table, left_out = fitted(DRY_RUN_COLUMNS, rows, console.out.width)
    console.out.print(table)
    if left_out:
        console.out.print(left_out_line(left_out, console.out.width))
    console.note(
        f"{exp.name}: {len(units)} units would run (profile {exp.profile}, root seed {exp.seed}); "
        "dry run, nothing written"
    )
