"""The rich consoles: messages and progress on stderr, results on stdout (exit codes: `contracts.ExitStatus`)."""

from __future__ import annotations

from rich.console import Console
from rich.text import Text

out = Console(soft_wrap=True, highlight=False)  # results
err = Console(stderr=True, soft_wrap=True, highlight=False)  # messages, progress


def error(message: str) -> None:
    """Print a one-line error on stderr."""
    err.print(Text.assemble(("error: ", "bold red"), message))


def warn(message: str) -> None:
    """Print a one-line warning on stderr."""
    err.print(Text.assemble(("warning: ", "bold yellow"), message))


def note(message: str) -> None:
    """Print an informational line on stderr."""
    err.print(Text(message, style="dim"))
