"""docs/envs.md: one example per environment, each run as written (in a scratch folder: the gait cache goes there)."""

from __future__ import annotations

import contextlib
import io
import re
from pathlib import Path

import pytest

import legbots_cli.envs  # noqa: F401  (registers the ids)
from legbots_cli.envs import ENV_IDS

DOC = Path(__file__).resolve().parents[2] / "docs" / "envs.md"
BLOCKS = re.findall(r"```python\n(.*?)```", DOC.read_text(encoding="utf-8"), flags=re.S)


def test_every_environment_has_one_example() -> None:
    made = [re.findall(r'gym\.make\("([^"]+)"', b) for b in BLOCKS]
    assert sorted(ids[0] for ids in made) == sorted(ENV_IDS)


@pytest.mark.parametrize("block", BLOCKS, ids=[re.findall(r'"legbots/(\w+)', b)[0] for b in BLOCKS])
def test_example_runs_and_prints(block: str, tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(tmp_path)
    printed = io.StringIO()
    with contextlib.redirect_stdout(printed):
        exec(compile(block, str(DOC), "exec"), {})
    assert printed.getvalue().strip()
    if "NxtCandle" in block:
        assert re.match(r"(reached|timeout) at \d+\.\d s", printed.getvalue())
    if "HexapodGait" in block:
        assert any((tmp_path / "runs" / "cache").rglob("*.parquet"))  # the moves went to the cache
