"""The legbots command-line application (Typer): one small module per command under commands/."""

from __future__ import annotations

import typer

from legbots_cli import __version__
from legbots_cli.commands import bench, common, compare, listing, report, reproduce, run, validate
from legbots_cli.contracts import ExitStatus

app = typer.Typer(
    add_completion=False,
    no_args_is_help=True,
    pretty_exceptions_enable=False,
    help="Reproduce robot coordination and learning papers in PyBullet.",
)


@app.callback()
def _root(
    debug: bool = typer.Option(False, "--debug", help="Show tracebacks on errors."),
    version: bool = typer.Option(False, "--version", help="Print the version and exit."),
) -> None:
    """legbots: YAML experiments -> PyBullet runs -> Parquet results -> reports."""
    common.DEBUG["on"] = debug
    if version:
        typer.echo(__version__)
        raise typer.Exit(ExitStatus.OK)


app.command("run")(run.run)
app.command("validate")(validate.validate)
app.command("report")(report.report)
app.command("compare")(compare.compare)
app.command("list")(listing.list_)
app.command("bench")(bench.bench)
app.command("reproduce")(reproduce.reproduce)

if __name__ == "__main__":
    app()
