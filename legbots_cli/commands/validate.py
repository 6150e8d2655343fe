"""`legbots validate`: check experiment files without running them."""

from __future__ import annotations

import typer

from legbots_cli import console
from legbots_cli.commands.common import guarded
from legbots_cli.config.errors import ConfigError, error_lines
from legbots_cli.config.experiment import load_experiment
from legbots_cli.contracts import ExitStatus


@guarded
def validate(
    files: list[str] = typer.Argument(..., help="Experiment YAML files."),
    profile: str = typer.Option("paper", "--profile", help="paper or quick."),
    sets: list[str] = typer.Option([], "--set", help="Override a knob: key=value."),
) -> None:
    """Validate experiment files; print one line per file, exit 2 on the first bad one."""
    bad = 0
    for f in files:
        try:
            exp = load_experiment(f, profile=profile, overrides=sets)  # type: ignore[arg-type]
        except ConfigError as e:
            for line in error_lines(e):
                console.error(line)
            bad += 1
            continue
        n = len(exp.conditions) * exp.replicates
        console.out.print(
            f"ok {f}: task {exp.task}, {len(exp.conditions)} conditions x {exp.replicates} replicates = {n} units"
        )
    if bad:
        raise typer.Exit(ExitStatus.BAD_INPUT)
