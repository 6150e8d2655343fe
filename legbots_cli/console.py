"""The rich consoles (messages and progress on stderr, results on stdout) and the exit codes of DESIGN.md."""

from __future__ import annotations

from rich.console import Console
from rich.text import Text

EXIT_OK = 0
EXIT_DIFFERENT = 1  # a comparison found a difference
EXIT_BAD_INPUT = 2  # usage, config, missing file
EXIT_RUN_FAILED = 3
EXIT_INTERRUPTED = 130

out = Console(soft_wrap=True, highlight=False)  # results
err = Console(stderr=True, soft_wrap=True, highlight=False)  # messages, progress


def error(message: str) -> None:
    """Print a one-line error on stderr."""
    err.print(Text.assemble(("error: ", "bold red"), message))


def note(message: str) -> None:
    """Print an informational line on stderr."""
    err.print(Text(message, style="dim"))
