"""An internal error is one line and exit 3; `--debug` shows its traceback."""

from __future__ import annotations

from pathlib import Path

import pytest

from legbots_cli.commands import validate as validate_cmd
from tests.helpers import cli

TOY = Path(__file__).resolve().parents[1] / "fixtures" / "toy.yaml"


def _boom(*args: object, **kwargs: object) -> None:
    raise RuntimeError("an internal error")


def test_internal_error_is_one_line_without_debug(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(validate_cmd, "load_experiment", _boom)
    r = cli("validate", str(TOY))
    assert r.code == 3
    assert "Traceback" not in r.out + r.err
    assert r.err.strip().splitlines() == [
        "error: RuntimeError: an internal error (rerun with --debug for the traceback)"
    ]


def test_debug_shows_the_traceback(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(validate_cmd, "load_experiment", _boom)
    r = cli("--debug", "validate", str(TOY))
    assert r.code == 3
    assert "Traceback" in r.err and "_boom" in r.err
