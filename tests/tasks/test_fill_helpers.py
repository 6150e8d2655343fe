"""The gait-cache fill helpers die with the unit worker that started them (no orphans when it is killed)."""

from __future__ import annotations

import multiprocessing as mp
import os
import signal
import sys
import time
from multiprocessing.connection import Connection
from pathlib import Path

import pytest

from legbots_cli.tasks.gait_learning import helper_pool

pytestmark = pytest.mark.skipif(not sys.platform.startswith("linux"), reason="prctl(PR_SET_PDEATHSIG) is Linux's")


def _unit_worker(conn: Connection) -> None:
    """Stands in for a unit worker mid-fill: two helpers busy for a minute, their pids sent, then it waits."""
    pool = helper_pool(2)
    for _ in range(2):
        pool.apply_async(time.sleep, (60,))
    conn.send([p.pid for p in pool._pool])  # type: ignore[attr-defined]
    time.sleep(60)


def _alive(pid: int) -> bool:
    """The process exists and is not a zombie."""
    try:
        return Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0] != "Z"
    except (FileNotFoundError, ProcessLookupError):
        return False


def test_the_fill_helpers_die_with_a_killed_unit_worker() -> None:
    ctx = mp.get_context("fork")
    mine, theirs = ctx.Pipe()
    worker = ctx.Process(target=_unit_worker, args=(theirs,))
    worker.start()
    helpers = mine.recv()
    assert len(helpers) == 2 and all(_alive(p) for p in helpers)
    os.kill(worker.pid, signal.SIGKILL)  # as the OOM killer, or the pool past the unit's timeout
    worker.join()
    deadline = time.monotonic() + 30
    while any(_alive(p) for p in helpers) and time.monotonic() < deadline:
        time.sleep(0.05)
    assert not any(_alive(p) for p in helpers), "a fill helper outlived its unit worker"
