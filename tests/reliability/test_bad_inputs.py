"""The bad-input corpus (bad_inputs.txt): every case exits as stated, in at most two lines, with no traceback,
naming what it must, echoing nothing it must not, and changing no file."""

from __future__ import annotations

import json
import os
import re
import shlex
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from tests.helpers import cli

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
TOY = ROOT / "tests" / "fixtures" / "toy.yaml"


def _cases() -> list[tuple[int, list[str], str, str]]:
    cases = []
    for raw in (HERE / "bad_inputs.txt").read_text(encoding="utf-8").splitlines():
        if not raw.strip() or raw.lstrip().startswith("#"):
            continue
        code, words, setup, command = (part.strip() for part in raw.split(" | ", 3))
        cases.append((int(code), [w.strip() for w in words.split(",") if w.strip()], setup, command))
    return cases


CASES = _cases()


@pytest.fixture(scope="module")
def toy_run(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """One complete toy run, copied by each case that needs a run directory."""
    out = tmp_path_factory.mktemp("runs")
    r = cli("run", str(TOY), "--out", str(out), "--workers", "1", "--quiet")
    assert r.code == 0, r.err
    return Path(r.out.strip().splitlines()[-1])


def _setup(run: Path, setup: str) -> None:
    if setup == "-":
        return
    if setup.startswith("rm "):
        (run / setup[3:].strip()).unlink()
        return
    m = re.match(r"^([\w.]+)([=~:])(.*)$", setup)
    assert m, f"bad setup {setup!r}"
    name, op, rest = m.groups()
    path = run / name
    if op == "=":
        path.write_text(rest.replace("\\n", "\n"), encoding="utf-8")
    elif op == "~":
        path.write_bytes(path.read_bytes()[: int(rest)])
    else:
        key, _, value = rest.partition("=")
        data = json.loads(path.read_text())
        data[key] = json.loads(value)
        path.write_text(json.dumps(data))


def _snapshot(folder: Path) -> dict[str, tuple[int, int]]:
    """Every file under `folder` (but run locks, which a refused --resume may leave) with its size and mtime."""
    return {
        str(p.relative_to(folder)): (p.stat().st_size, p.stat().st_mtime_ns)
        for p in sorted(folder.rglob("*"))
        if p.name != ".lock"
    }


@pytest.mark.parametrize("code,words,setup,command", CASES, ids=[f"{i:02d}:{c[3][:60]}" for i, c in enumerate(CASES)])
def test_bad_input(
    code: int,
    words: list[str],
    setup: str,
    command: str,
    tmp_path: Path,
    toy_run: Path,
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    work = tmp_path / "work"
    work.mkdir()
    run = work / "run"
    good = work / "good"
    shutil.copytree(toy_run, run)
    shutil.copytree(toy_run, good)
    _setup(run, setup)
    if "{big}" in command:
        (work / "big.yaml").write_text("name: big\ntask: toy\n" + "# padding\n" * 120_000)
    subs = {
        "{in}": str(HERE / "inputs"),
        "{toy}": str(TOY),
        "{exp}": str(ROOT / "experiments"),
        "{tmp}": str(work),
        "{run}": str(run),
        "{good}": str(good),
        "{big}": str(work / "big.yaml"),
    }
    for k, v in subs.items():
        command = command.replace(k, v)
    args = shlex.split(command)
    env = {}
    while args and re.match(r"^[A-Z_]+=", args[0]):
        k, _, v = args.pop(0).partition("=")
        env[k] = v
    monkeypatch.chdir(work)
    before = _snapshot(work)
    if env:  # environment read at import time: a fresh interpreter
        full_env = {**os.environ, **env, "PYTHONPATH": str(ROOT)}
        p = subprocess.run(
            [sys.executable, "-m", "legbots_cli", *args],
            capture_output=True,
            text=True,
            env=full_env,
            cwd=work,
            timeout=300,
        )
        got_code, out, err = p.returncode, p.stdout, p.stderr
    else:
        r = cli(*args)
        got_code, out, err = r.code, r.out, r.err
    text = out + err
    assert got_code == code, f"exit {got_code}, expected {code}:\n{text}"
    assert "Traceback" not in text, text
    lines = [ln for ln in err.splitlines() if ln.strip()]
    assert 1 <= len(lines) <= 2, f"{len(lines)} lines on stderr:\n{err}"
    for w in words:
        if w.startswith("!"):
            assert w[1:].lower() not in text.lower(), f"{w[1:]!r} echoed:\n{text}"
        else:
            assert w.lower() in text.lower(), f"{w!r} missing:\n{text}"
    assert _snapshot(work) == before, "a file was written, changed or deleted"
