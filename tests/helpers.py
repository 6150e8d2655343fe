"""Helpers shared by tests: invoke the CLI in-process and capture stdout, stderr and exit code."""

from __future__ import annotations

from dataclasses import dataclass

from typer.testing import CliRunner

from legbots_cli.main import app


@dataclass
class Result:
    code: int
    out: str
    err: str


def cli(*args: str) -> Result:
    """Run `legbots ARGS...` in-process."""
    r = CliRunner().invoke(app, list(args))
    return Result(r.exit_code, r.stdout, r.stderr)
