"""A warm worker pool: started once per command, after the task modules are imported, and reused by its every run.

On Linux the workers are forked from the manager once it has imported what the units need (the task modules,
pybullet, numpy, pandas, pyarrow), so no worker imports anything and the pool's start costs milliseconds; other
platforms spawn them (each imports the task modules once, in its initializer). `legbots reproduce` keeps one pool
for all its experiments. Units are submitted longest first (by the task's `cost(params)`, else its episode
count) so a long unit never starts last, and their records are handed back as they finish. Progress comes back
through one queue, batched per worker. `close()` and `kill()` join every worker before they return, so a finished
or interrupted command leaves no process behind in its process group.
"""

from __future__ import annotations

import multiprocessing as mp
import signal
import sys
import time
from collections.abc import Callable, Iterable, Iterator
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from dataclasses import dataclass
from typing import Any

from legbots_cli.contracts import Unit
from legbots_cli.registry import load_task

OnEpisodes = Callable[[int], None]
PROGRESS_EVERY_S: float = 0.2  # a worker forwards its episode count at most this often, s
JOIN_TIMEOUT_S: float = 10.0  # how long close/kill wait for one worker to exit, s

_progress_queue: Any = None  # set in each worker by _init_worker


def start_method() -> str:
    """fork on Linux (workers inherit the manager's imports), spawn elsewhere."""
    return "fork" if sys.platform.startswith("linux") else "spawn"


def _preload(tasks: Iterable[str]) -> None:
    """Import what units of these tasks need (in the manager before forking, or in a spawned worker)."""
    import pyarrow.parquet  # noqa: F401  (units write Parquet)

    for t in tasks:
        warm = getattr(load_task(t), "warm_up", None)  # optional task hook, e.g. load compiled kernels
        if warm is not None:
            warm()


def _init_worker(q: Any, tasks: tuple[str, ...]) -> None:
    """Worker start: the manager alone handles Ctrl-C and SIGTERM (it stops the workers)."""
    global _progress_queue
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_DFL)
    _progress_queue = q
    if start_method() != "fork":
        _preload(tasks)


def _ready() -> int:
    import os

    return os.getpid()


class _BatchedProgress:
    """Sums a unit's episode counts and forwards them at most every PROGRESS_EVERY_S (and at the end)."""

    def __init__(self, q: Any) -> None:
        self.q, self.n, self.last = q, 0, time.monotonic()

    def __call__(self, n: int) -> None:
        self.n += n
        now = time.monotonic()
        if now - self.last >= PROGRESS_EVERY_S:
            self.flush()
            self.last = now

    def flush(self) -> None:
        if self.n:
            self.q.put(self.n)
            self.n = 0


def _run_unit(task: str, unit: Unit, run_path: str, cache_dir: str | None, unit_workers: int) -> dict[str, Any]:
    from legbots_cli.execution.worker import execute_unit

    prog = _BatchedProgress(_progress_queue)
    try:
        return execute_unit(task, unit, run_path, cache_dir, prog, unit_workers)
    finally:
        prog.flush()


def unit_cost(task: str, unit: Unit) -> float:
    """Expected cost of a unit for scheduling: the task's `cost(params)` if it has one, else its episodes."""
    mod = load_task(task)
    fn = getattr(mod, "cost", None)
    return float(fn(unit.params) if fn is not None else mod.episodes(unit.params))


def longest_first(task: str, units: list[Unit]) -> list[Unit]:
    """Units in the order to queue them: by `unit_cost`, largest first (stable: ties keep grid order)."""
    return sorted(units, key=lambda u: -unit_cost(task, u))


@dataclass(frozen=True)
class Job:
    """One unit to run on the pool: its task, run folder, cache folder, processes it may use, and a caller's tag."""

    task: str
    unit: Unit
    run_path: str
    cache_dir: str | None
    unit_workers: int
    tag: Any


class WorkerPool:
    """`workers` processes kept warm for the lifetime of a command (a context manager)."""

    def __init__(self, workers: int, tasks: Iterable[str] = ()) -> None:
        self.workers = max(1, int(workers))
        self.tasks = tuple(dict.fromkeys(tasks))
        ctx = mp.get_context(start_method())
        if ctx.get_start_method() == "fork":
            _preload(self.tasks)
        self._queue = ctx.SimpleQueue()  # put() writes to the pipe before it returns: nothing lags behind a result
        self._pool = ProcessPoolExecutor(
            max_workers=self.workers, mp_context=ctx, initializer=_init_worker, initargs=(self._queue, self.tasks)
        )
        self._closed = False
        wait([self._pool.submit(_ready) for _ in range(self.workers)])  # start them all now (before any thread)

    def __enter__(self) -> WorkerPool:
        return self

    def __exit__(self, exc_type: object, exc: object, tb: object) -> None:
        if exc_type is None:
            self.close()
        else:
            self.kill()

    def pids(self) -> list[int]:
        """Process ids of the live workers."""
        return [p.pid for p in self._processes() if p.pid is not None]

    def _processes(self) -> list[Any]:
        return list((getattr(self._pool, "_processes", None) or {}).values())

    def run_units(
        self,
        task: str,
        units: list[Unit],
        run_path: str,
        cache_dir: str | None,
        on_episodes: OnEpisodes,
        unit_workers: int = 1,
    ) -> Iterator[dict[str, Any]]:
        """Run units longest first (each may use `unit_workers` processes, execution.runner.plan_workers); yield
        each unit's status record as soon as it finishes."""
        jobs = [Job(task, u, run_path, cache_dir, unit_workers, None) for u in longest_first(task, units)]
        for _, rec in self.run_jobs(jobs, on_episodes):
            yield rec

    def run_jobs(self, jobs: list[Job], on_episodes: OnEpisodes) -> Iterator[tuple[Any, dict[str, Any]]]:
        """Queue every job in the given order (units of several runs may be mixed; `runner.run_experiments`);
        yield (job.tag, status record) as each finishes."""
        if self._closed:
            raise RuntimeError("the worker pool is closed")
        pending: dict[Future, Any] = {
            self._pool.submit(_run_unit, j.task, j.unit, j.run_path, j.cache_dir, j.unit_workers): j.tag for j in jobs
        }
        try:
            while pending:
                done, _ = wait(pending, timeout=0.25, return_when=FIRST_COMPLETED)
                self._drain(on_episodes)
                for f in done:
                    yield pending.pop(f), f.result()
            self._drain(on_episodes)
        except BaseException:  # Ctrl-C / SIGTERM / a broken worker: stop and reap the workers now
            self.kill()
            raise

    def _drain(self, on_episodes: OnEpisodes) -> None:
        try:
            while not self._queue.empty():
                on_episodes(self._queue.get())
        except (EOFError, OSError, ValueError):
            return

    def close(self) -> None:
        """Let the workers finish and join them."""
        if self._closed:
            return
        self._closed = True
        self._pool.shutdown(wait=True)
        self._close_queue()

    def kill(self) -> None:
        """Terminate the workers (their units in flight are lost) and join them before returning."""
        if self._closed:
            return
        self._closed = True
        procs = self._processes()
        for p in procs:
            if p.is_alive():
                p.terminate()
        self._pool.shutdown(wait=False, cancel_futures=True)
        for p in procs:
            p.join(JOIN_TIMEOUT_S)
            if p.is_alive():
                p.kill()
                p.join(JOIN_TIMEOUT_S)
        self._close_queue()

    def _close_queue(self) -> None:
        self._queue.close()
