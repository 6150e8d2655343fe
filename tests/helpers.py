"""Helpers shared by tests: invoke the CLI in-process and capture stdout, stderr and exit code."""

from __future__ import annotations

from dataclasses import dataclass

from typer.testing import CliRunner

from legbots_cli.contracts import Unit, UnitOutput
from legbots_cli.main import app
from legbots_cli.results.rundir import identity_columns, with_identity


@dataclass
class Result:
    code: int
    out: str
    err: str


def cli(*args: str) -> Result:
    """Run `legbots ARGS...` in-process."""
    r = CliRunner().invoke(app, list(args))
    return Result(r.exit_code, r.stdout, r.stderr)


def written(unit: Unit, out: UnitOutput, renames: dict[str, str] | None = None) -> UnitOutput:
    """A task's output with its tables as the run writer stores them (identity columns added)."""
    ids = identity_columns(unit, renames)
    return UnitOutput(tables={k: with_identity(v, ids) for k, v in out.tables.items()}, blobs=dict(out.blobs))
