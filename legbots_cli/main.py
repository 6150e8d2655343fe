"""The legbots command-line application (Typer): one small module per command under commands/."""

from __future__ import annotations

import sys
from collections.abc import Sequence
from typing import Any

import typer

from legbots_cli import __version__
from legbots_cli.commands import (
    bench,
    common,
    compare,
    describe,
    listing,
    multiverse,
    render,
    report,
    reproduce,
    run,
    runs,
    show,
    style,
    validate,
)
from legbots_cli.contracts import ExitStatus

try:  # typer >= 0.20 vendors click
    from typer._click import exceptions as _click_errors
except ImportError:  # pragma: no cover - older typer uses click itself
    from click import exceptions as _click_errors  # type: ignore[no-redef,import-not-found,unused-ignore]


class _Group(style.Group):
    """The root command group, with usage errors in one line (not rich's boxed panel) and exit code 2."""

    def main(
        self,
        args: Sequence[str] | None = None,
        prog_name: str | None = None,
        complete_var: str | None = None,
        standalone_mode: bool = True,
        windows_expand_args: bool = True,
        **extra: Any,
    ) -> Any:
        try:
            rv = super().main(
                args=args,
                prog_name=prog_name,
                complete_var=complete_var,
                standalone_mode=False,
                windows_expand_args=windows_expand_args,
                **extra,
            )
        except _click_errors.NoArgsIsHelpError as e:
            sys.stdout.write(e.format_message() + "\n")
            rv = ExitStatus.OK
        except _click_errors.UsageError as e:
            where = e.ctx.command_path if e.ctx is not None else "legbots"
            message = " ".join(e.format_message().split())
            sys.stderr.write(f"error: {message} (see: {where} --help)\n")
            rv = ExitStatus.BAD_INPUT
        except _click_errors.ClickException as e:
            sys.stderr.write(f"error: {' '.join(e.format_message().split())}\n")
            rv = e.exit_code
        except typer.Abort:
            sys.stderr.write("error: aborted\n")
            rv = ExitStatus.INTERRUPTED
        except Exception as e:  # outside a command's own guard: still one line unless --debug
            if common.DEBUG["on"]:
                raise
            sys.stderr.write(f"error: {type(e).__name__}: {e} (rerun with --debug for the traceback)\n")
            rv = ExitStatus.UNIT_FAILED
        code = rv if isinstance(rv, int) else 0
        if standalone_mode:
            sys.exit(code)
        return code


app = typer.Typer(
    name="legbots",
    cls=_Group,
    add_completion=True,
    no_args_is_help=True,
    pretty_exceptions_enable=False,
    rich_markup_mode=None,
    help="Reproduce robot coordination and learning papers in PyBullet.",
)


@app.callback(invoke_without_command=True)
def _root(
    ctx: typer.Context,
    debug: bool = typer.Option(False, "--debug", help="Show tracebacks on errors (otherwise one line)."),
    version: bool = typer.Option(False, "--version", help="Print the version and exit."),
) -> None:
    """legbots: YAML experiments -> PyBullet runs -> Parquet results -> reports."""
    common.DEBUG["on"] = debug
    if version:
        typer.echo(f"legbots {__version__}")
        raise typer.Exit(ExitStatus.OK)
    if ctx.invoked_subcommand is None:
        sys.stderr.write("error: give a command (see: legbots --help)\n")
        raise typer.Exit(ExitStatus.BAD_INPUT)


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
app.command("multiverse", cls=style.Command)(multiverse.multiverse)
app.command("show", cls=style.Command)(show.show)

if __name__ == "__main__":
    app()
