"""Shared glue of the commands: error handling that maps exceptions to exit codes."""

from __future__ import annotations

import functools
import traceback
from collections.abc import Callable
from typing import Any, TypeVar, cast

import typer

from legbots_cli import console
from legbots_cli.config.errors import ConfigError, error_lines
from legbots_cli.contracts import ExitStatus
from legbots_cli.execution.faults import RunFailed

F = TypeVar("F", bound=Callable[..., Any])
DEBUG = {"on": False}


def guarded(fn: F) -> F:
    """Run a command; ConfigError -> one line + exit 2, Ctrl-C -> exit 130, RunFailed (one line) and anything
    else -> exit 3."""

    @functools.wraps(fn)
    def wrapper(*args: Any, **kwargs: Any) -> Any:
        try:
            return fn(*args, **kwargs)
        except typer.Exit:
            raise
        except ConfigError as e:
            for line in error_lines(e):
                console.error(line)
            raise typer.Exit(ExitStatus.BAD_INPUT) from None
        except RunFailed as e:  # disk full, output unwritable, unreadable tables: the line says what to do
            console.error(str(e))
            raise typer.Exit(ExitStatus.UNIT_FAILED) from None
        except KeyboardInterrupt as e:
            where = f"; resume with: legbots run --resume {e}" if str(e) else ""
            console.error(f"interrupted{where}")
            raise typer.Exit(ExitStatus.INTERRUPTED) from None
        except Exception as e:  # pragma: no cover - last resort
            if DEBUG["on"]:
                traceback.print_exc()
            console.error(f"{type(e).__name__}: {e} (rerun with --debug for the traceback)")
            raise typer.Exit(ExitStatus.UNIT_FAILED) from None

    return cast(F, wrapper)
