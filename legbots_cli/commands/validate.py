"""`legbots validate`: check experiment files without running them."""

from __future__ import annotations

import typer

from legbots_cli import console
from legbots_cli.commands.common import guarded
from legbots_cli.config.choices import ProfileChoice
from legbots_cli.config.errors import ConfigError, error_lines
from legbots_cli.config.experiment import load_experiment
from legbots_cli.contracts import ExitStatus


@guarded
def validate(
    files: list[str] = typer.Argument(..., help="Experiment YAML files."),
    profile: ProfileChoice | None = typer.Option(None, "--profile", help="paper or quick (default: check both)."),
    sets: list[str] = typer.Option([], "--set", help="Override a knob: key=value."),
) -> None:
    """Validate experiment files on every profile (or the one given); one line per file, exit 2 if any is bad."""
    profiles = [profile.literal()] if profile is not None else [p.literal() for p in ProfileChoice]
    bad = 0
    for f in files:
        exps = []
        for p in profiles:
            try:
                exps.append(load_experiment(f, profile=p, overrides=sets))
            except ConfigError as e:
                for line in error_lines(e):  # every problem; the profile named if only it fails
                    console.error(f"{line} ({p} profile)" if exps else line)
                break
        if len(exps) < len(profiles):
            bad += 1
            continue
        counts = ", ".join(
            f"{e.profile}: {len(e.conditions)} conditions x {e.replicates} replicates = "
            f"{len(e.conditions) * e.replicates} units"
            for e in exps
        )
        console.out.print(f"ok {f}: task {exps[0].task}; {counts}")
        for exp in exps:  # what each profile changes in the file, one line each
            for line in exp.profile_changes:
                console.note(line)
    if bad:
        raise typer.Exit(ExitStatus.BAD_INPUT)
