"""The legbots command-line application (Typer): one small module per command under commands/."""

from __future__ import annotations

import typer

from legbots_cli import __version__
from legbots_cli.commands import (
    bench,
    common,
    compare,
    describe,
    listing,
    render,
    report,
    reproduce,
    run,
    runs,
    style,
    validate,
)

app = typer.Typer(
    add_completion=True,
    no_args_is_help=True,
    pretty_exceptions_enable=False,
    cls=style.Group,
    help="Reproduce robot coordination and learning papers in PyBullet.",
)


def _print_version(value: bool) -> None:
    if value:
        typer.echo(f"legbots {__version__}")
        raise typer.Exit(0)


@app.callback()
def _root(
    debug: bool = typer.Option(False, "--debug", help="Show tracebacks on errors."),
    version: bool = typer.Option(
        False, "--version", callback=_print_version, is_eager=True, help="Print the version and exit."
    ),
) -> None:
    """legbots: YAML experiments -> PyBullet runs -> Parquet results -> reports."""
    common.DEBUG["on"] = debug


app.command("run", cls=style.Command)(run.run)
app.command("validate", cls=style.Command)(validate.validate)
app.command("report", cls=style.Command)(report.report)
app.command("compare", cls=style.Command)(compare.compare)
app.command("list", cls=style.Command)(listing.list_)
app.command("bench", cls=style.Command)(bench.bench)
app.command("reproduce", cls=style.Command)(reproduce.reproduce)
app.command("describe", cls=style.Command)(describe.describe)
app.command("runs", cls=style.Command)(runs.runs)
app.command("render", cls=style.Command)(render.render)

if __name__ == "__main__":
    app()
