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


def assert_four_verdicts(section: object) -> None:
    """Every finding of a reporter's Section has one of the four verdicts (with its power where inconclusive), and
    nothing the report prints says 'not reproduced' (issue 21)."""
    from legbots_cli.report.builder import _findings_md
    from legbots_cli.report.verdicts import INCONCLUSIVE, NOT_REPRODUCED, VERDICTS

    findings = section.findings  # type: ignore[attr-defined]
    for f in findings:
        assert f.verdict is not None and f.verdict.label in VERDICTS, f.claim
        if f.verdict.label == INCONCLUSIVE:
            assert f.verdict.power is not None and "power" in f.text(), f.claim
    printed = section.markdown + section.summary + _findings_md(section)  # type: ignore[attr-defined]
    assert NOT_REPRODUCED not in printed.lower()
