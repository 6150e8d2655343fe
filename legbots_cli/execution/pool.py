"""A warm worker pool: started once per command, after the task modules are imported, and reused by its every run.

On Linux the workers are forked from the manager once it has imported what the units need (the task modules,
pybullet, numpy, pandas, pyarrow), so no worker imports anything and the pool's start costs milliseconds; other
platforms spawn them (each imports the task modules once). `legbots reproduce` keeps one pool for all its
experiments. Units are submitted longest first (by the task's `cost(params)`, else its episode count) so a long unit
never starts last, and their records are handed back as they finish. Each worker talks to the manager over its own
pipe (a unit to run; episode counts, batched; the unit's record).

A worker that dies (SIGKILL from the OOM killer, a segfault in PyBullet) costs only its unit: the manager sees its
process end, removes the unit's half-written folder, starts a new worker in its place and runs the unit again, once,
with the same seed (the same result). If the unit's second worker dies too, the unit is failed with the signal
named; every other unit goes on. A worker whose unit runs past the unit's timeout (a hung PyBullet call, a stopped
process; execution/timeouts.py) is killed by the manager and handled the same way. A retried unit's episodes count
once in the progress total. A replacement is forked while the manager has one thread, spawned once it has more
(a progress bar's), since forking a threaded process can deadlock the child. `close()` and `kill()` join every
worker before they return, so a finished or interrupted command leaves no process behind in its process group.
"""

from __future__ import annotations

import multiprocessing as mp
import os
import shutil
import signal
import sys
import threading
import time
from collections import deque
from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass
from multiprocessing.connection import Connection
from multiprocessing.connection import wait as wait_any
from pathlib import Path
from typing import Any

from legbots_cli.contracts import Unit
from legbots_cli.execution.memory import capped
from legbots_cli.registry import load_task

OnEpisodes = Callable[[int], None]
OnNote = Callable[[str], None]
PROGRESS_EVERY_S: float = 0.2  # a worker forwards its episode count at most this often, s
JOIN_TIMEOUT_S: float = 10.0  # how long close/kill wait for one worker to exit, s
POLL_S: float = 0.25  # the manager's longest wait between looks at its workers, s
START_TIMEOUT_S: float = 120.0  # how long a new worker may take to say it is ready (a spawned one imports), s
ATTEMPTS: int = 2  # runs of a unit whose worker died: the first and one retry
MAX_IDLE_DEATHS: int = 20  # workers dying with no unit (e.g. at start) before the pool gives up


_MANAGER_ENDS: set[Connection] = set()  # the manager's ends of its workers' pipes


def _drop_manager_ends() -> None:
    """In a forked child: close the inherited manager ends of other workers' pipes, so that a worker sees its
    pipe close (and leaves) when the manager dies, however it dies."""
    for c in list(_MANAGER_ENDS):
        try:
            os.close(c.fileno())
        except OSError:
            pass
    _MANAGER_ENDS.clear()


os.register_at_fork(after_in_child=_drop_manager_ends)


def start_method() -> str:
    """fork on Linux (workers inherit the manager's imports), spawn elsewhere."""
    return "fork" if sys.platform.startswith("linux") else "spawn"


def _preload(tasks: Iterable[str]) -> None:
    """Import what units of these tasks need (in the manager before forking, or in a spawned worker)."""
    import pyarrow.parquet  # noqa: F401  (units write Parquet)

    for t in tasks:
        load_task(t).warm_up()  # optional task hook (a no-op by default), e.g. load compiled kernels


def signal_name(exitcode: int | None) -> str:
    """How a worker process ended: `SIGKILL` for -9, `exit code 1` for 1."""
    if exitcode is not None and exitcode < 0:
        try:
            return signal.Signals(-exitcode).name
        except ValueError:
            return f"signal {-exitcode}"
    return f"exit code {exitcode}"


class _PipeProgress:
    """Sums a unit's episode counts and sends them to the manager at most every PROGRESS_EVERY_S (and at the end)."""

    def __init__(self, conn: Connection, jid: int) -> None:
        self.conn, self.jid, self.n, self.last = conn, jid, 0, time.monotonic()

    def __call__(self, n: int) -> None:
        self.n += n
        now = time.monotonic()
        if now - self.last >= PROGRESS_EVERY_S:
            self.flush()
            self.last = now

    def flush(self) -> None:
        if self.n:
            self.conn.send(("eps", self.jid, self.n))
            self.n = 0


def _worker_main(conn: Connection, tasks: tuple[str, ...], spawned: bool, max_memory_mb: float | None) -> None:
    """A worker: run the units the manager sends until it sends None (or its pipe closes). The manager alone
    handles Ctrl-C and SIGTERM (it stops the workers). A unit that went over the memory cap ends the worker after
    its record is sent, so the memory goes back to the system; the manager starts a fresh one."""
    from legbots_cli.execution.worker import execute_unit, failed_record

    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_DFL)
    if spawned:
        _preload(tasks)
    conn.send(("ready", os.getpid()))
    while True:
        try:
            msg = conn.recv()
        except (EOFError, OSError):
            return
        if msg is None:
            return
        jid, task, unit, run_path, cache_dir, unit_workers = msg
        prog = _PipeProgress(conn, jid)
        t0 = time.perf_counter()
        mem: dict[str, Any] = {"over_cap": False}
        try:
            with capped(max_memory_mb) as mem:
                rec = execute_unit(task, unit, run_path, cache_dir, prog, unit_workers)
        except MemoryError as e:  # the watchdog fired outside the unit's own error handling (or at its start)
            rec = failed_record(unit, e, t0)
            mem["over_cap"] = True
        prog.flush()
        over = bool(mem["over_cap"]) or str(rec.get("error", "")).startswith(("MemoryError", "MemoryCapExceeded"))
        if rec["status"] != "complete" and over and max_memory_mb is not None:
            watchdog = str(rec.get("error", "")).startswith("MemoryCapExceeded")
            why = "" if watchdog else "an allocation over the address-space backstop of "
            rec["error"] = f"{rec['error']} ({why}--max-memory {max_memory_mb:g} MB)"
            rec["kind"] = "memory"
        rec["pid"] = os.getpid()
        if mem.get("peak_rss_mb") is not None:
            rec["peak_rss_mb"] = round(float(mem["peak_rss_mb"]), 1)
        conn.send(("done", jid, rec, over))  # over: it leaves now, and takes no more units
        if over:
            return


@dataclass
class _Worker:
    """One worker process, its end of the pipe, and the job it runs (None: idle)."""

    proc: Any
    conn: Connection
    job: int | None = None
    pid: int | None = None
    leaving: bool = False  # it said it leaves (over the memory cap): no more units for it
    started: float = 0.0  # when it was sent its job (time.monotonic), s
    timed_out: float | None = None  # the timeout it was killed for, s (None: not killed for one)


def unit_cost(task: str, unit: Unit) -> float:
    """Expected cost of a unit for scheduling: the task's `cost(params)` if it has one, else its episodes."""
    return load_task(task).unit_cost(unit.params)


def longest_first(task: str, units: list[Unit]) -> list[Unit]:
    """Units in the order to queue them: by `unit_cost`, largest first (stable: ties keep grid order)."""
    return sorted(units, key=lambda u: -unit_cost(task, u))


@dataclass(frozen=True)
class Job:
    """One unit to run on the pool: its task, run folder, cache folder, processes it may use, a caller's tag, and
    how long it may run before its worker is killed (None: no limit; execution/timeouts.py)."""

    task: str
    unit: Unit
    run_path: str
    cache_dir: str | None
    unit_workers: int
    tag: Any
    timeout_s: float | None = None


class WorkerPool:
    """`workers` processes kept warm for the lifetime of a command (a context manager).

    `max_memory_mb`: the cap on each worker's resident memory (execution/memory.py); a unit over it fails cleanly."""

    def __init__(self, workers: int, tasks: Iterable[str] = (), max_memory_mb: float | None = None) -> None:
        self.workers = max(1, int(workers))
        self.tasks = tuple(dict.fromkeys(tasks))
        self.max_memory_mb = max_memory_mb
        self._ctx = mp.get_context(start_method())
        if self._ctx.get_start_method() == "fork":
            _preload(self.tasks)
        self._closed = False
        self._idle_deaths = 0
        self._live: list[_Worker] = []
        try:
            for _ in range(self.workers):  # start them all now (before any thread)
                self._live.append(self._start_worker())
            for w in self._live:
                self._await_ready(w)
        except BaseException:
            self.kill()
            raise

    def __enter__(self) -> WorkerPool:
        return self

    def __exit__(self, exc_type: object, exc: object, tb: object) -> None:
        if exc_type is None:
            self.close()
        else:
            self.kill()

    def pids(self) -> list[int]:
        """Process ids of the live workers."""
        return [w.proc.pid for w in self._live if w.proc.pid is not None]

    def _start_worker(self) -> _Worker:
        """Fork a worker (spawn one if this process has threads: a fork would copy their held locks)."""
        ctx: Any = self._ctx  # a fork or spawn context (typeshed's BaseContext has no Process)
        if ctx.get_start_method() == "fork" and threading.active_count() > 1:
            ctx = mp.get_context("spawn")
        spawned = ctx.get_start_method() != "fork"
        mine, theirs = ctx.Pipe(duplex=True)
        _MANAGER_ENDS.add(mine)
        proc = ctx.Process(target=_worker_main, args=(theirs, self.tasks, spawned, self.max_memory_mb))
        proc.start()
        theirs.close()
        return _Worker(proc, mine)

    def _await_ready(self, w: _Worker) -> None:
        """Wait for a new worker's hello (RuntimeError if it does not come: it died or hangs at its start)."""
        try:
            if w.conn.poll(START_TIMEOUT_S):
                _, w.pid = w.conn.recv()
                return
        except (EOFError, OSError):
            pass
        w.proc.join(1.0)
        raise RuntimeError(f"a pool worker did not start ({signal_name(w.proc.exitcode)})")

    def run_jobs(
        self, jobs: list[Job], on_episodes: OnEpisodes, on_note: OnNote = lambda msg: None
    ) -> Iterator[tuple[Any, dict[str, Any]]]:
        """Queue every job in the given order (units of several runs may be mixed; `runner.run_experiments`);
        yield (job.tag, status record) as each finishes. A job whose worker died, or ran past the job's
        `timeout_s` and was killed for it, is run again once, first in the queue; `on_note` hears of it. A record
        of a retried unit carries `worker_deaths` (the signals, or the timeout)."""
        if self._closed:
            raise RuntimeError("the worker pool is closed")
        queue: deque[int] = deque(range(len(jobs)))
        deaths: dict[int, list[str]] = {}
        counts = _Episodes(on_episodes)
        try:
            while queue or any(w.job is not None for w in self._live):
                self._hand_out(jobs, queue)
                wait_any([w.conn for w in self._live] + [w.proc.sentinel for w in self._live], POLL_S)
                self._kill_overdue(jobs)
                finished: list[tuple[int, dict[str, Any]]] = []
                for w in list(self._live):
                    finished += self._read(w, counts)
                    if w.proc.is_alive():
                        continue
                    finished += self._read(w, counts)  # a record sent just before it ended counts
                    pid, how = w.pid, _ended(w)
                    lost = self._bury(w)
                    if lost is None:
                        continue
                    j = jobs[lost]
                    _remove_partial(j, pid)
                    counts.restart(lost)
                    deaths.setdefault(lost, []).append(how)
                    if len(deaths[lost]) < ATTEMPTS:
                        queue.appendleft(lost)
                        on_note(
                            f"worker {pid} died ({how}) running unit {j.unit.unit_id}; "
                            "a new worker runs it again (same seed)"
                        )
                    else:
                        finished.append((lost, _died_record(j.unit, deaths[lost], self.max_memory_mb)))
                for jid, rec in finished:
                    if jid in deaths:
                        rec["worker_deaths"] = list(deaths[jid])
                    yield jobs[jid].tag, rec
        except BaseException:  # Ctrl-C / SIGTERM / an error: stop and reap the workers now
            self.kill()
            raise

    def _hand_out(self, jobs: list[Job], queue: deque[int]) -> None:
        """Give each idle worker the next job of the queue (its clock starts now)."""
        for w in self._live:
            if w.job is None and queue and not w.leaving:
                w.job = queue.popleft()
                w.started, w.timed_out = time.monotonic(), None
                j = jobs[w.job]
                try:
                    w.conn.send((w.job, j.task, j.unit, j.run_path, j.cache_dir, j.unit_workers))
                except OSError:  # it died meanwhile: its death, below, gives the job back
                    pass

    def _kill_overdue(self, jobs: list[Job]) -> None:
        """SIGKILL every worker whose job ran past its timeout (a hung PyBullet call, a stopped process): its death
        is then handled as any other (retried once, then failed alone)."""
        now = time.monotonic()
        for w in self._live:
            if w.job is None or w.timed_out is not None:
                continue
            limit = jobs[w.job].timeout_s
            if limit is not None and now - w.started > limit:
                w.timed_out = limit
                _kill_worker(w.proc.pid)

    def _read(self, w: _Worker, counts: _Episodes) -> list[tuple[int, dict[str, Any]]]:
        """Every message waiting on a worker's pipe: episode counts go to `counts`; its finished record."""
        out: list[tuple[int, dict[str, Any]]] = []
        try:
            while w.conn.poll():
                msg = w.conn.recv()
                if msg[0] == "eps":
                    counts.add(msg[1], msg[2])
                elif msg[0] == "done":
                    out.append((msg[1], msg[2]))
                    w.leaving = bool(msg[3])
                    if w.job == msg[1]:
                        w.job = None
        except (EOFError, OSError):
            pass
        return out

    def _bury(self, w: _Worker) -> int | None:
        """Join a dead worker, put a new one in its place; the job it had not finished (None if idle)."""
        w.proc.join(JOIN_TIMEOUT_S)
        _close(w.conn)
        lost, w.job = w.job, None
        if lost is None and w.proc.exitcode != 0:  # 0: it left on purpose (over the memory cap)
            self._idle_deaths += 1
            if self._idle_deaths > MAX_IDLE_DEATHS:
                raise RuntimeError(f"pool workers keep dying ({signal_name(w.proc.exitcode)})")
        fresh = self._start_worker()
        self._live[self._live.index(w)] = fresh
        self._await_ready(fresh)
        return lost

    def close(self) -> None:
        """Let the workers finish and join them."""
        if self._closed:
            return
        self._closed = True
        for w in self._live:
            try:
                w.conn.send(None)
            except OSError:
                pass
        for w in self._live:
            w.proc.join(JOIN_TIMEOUT_S)
        self.kill(force=True)

    def kill(self, force: bool = False) -> None:
        """Terminate the workers (their units in flight are lost) and join them before returning."""
        if self._closed and not force:
            return
        self._closed = True
        for w in self._live:
            if w.proc.is_alive():
                w.proc.terminate()
        for w in self._live:
            w.proc.join(JOIN_TIMEOUT_S)
            if w.proc.is_alive():
                w.proc.kill()
                w.proc.join(JOIN_TIMEOUT_S)
            _close(w.conn)


class _Episodes:
    """Passes a pool's episode counts on to the progress hook, each job's at most once: a retried unit's episodes
    count only beyond what its killed attempt already counted (same seed, same episodes), so the bar never passes
    the run's total."""

    def __init__(self, on_episodes: OnEpisodes) -> None:
        self.on_episodes = on_episodes
        self.counted: dict[int, int] = {}  # per job: episodes passed on
        self.attempt: dict[int, int] = {}  # per job: episodes its current attempt reported

    def add(self, jid: int, n: int) -> None:
        self.attempt[jid] = self.attempt.get(jid, 0) + n
        new = self.attempt[jid] - self.counted.get(jid, 0)
        if new > 0:
            self.counted[jid] = self.attempt[jid]
            self.on_episodes(new)

    def restart(self, jid: int) -> None:
        """The job runs again from its start."""
        self.attempt[jid] = 0


def _ended(w: _Worker) -> str:
    """How a dead worker ended: `timeout 30 s` if the manager killed it for its job's timeout, else the signal."""
    return f"timeout {w.timed_out:g} s" if w.timed_out is not None else signal_name(w.proc.exitcode)


def _kill_worker(pid: int | None) -> None:
    """SIGKILL a worker (a stopped one too); the helpers its unit started die with it (they ask the kernel to:
    tasks/gait_learning.py)."""
    if pid is not None:
        try:
            os.kill(pid, signal.SIGKILL)
        except ProcessLookupError:
            pass


def _close(conn: Connection) -> None:
    _MANAGER_ENDS.discard(conn)
    conn.close()


def _remove_partial(job: Job, pid: int | None) -> None:
    """The half-written folder a dead worker left for its unit (results/rundir.py names it .tmp-<unit>-<pid>)."""
    if pid is not None:
        shutil.rmtree(Path(job.run_path) / "units" / f".tmp-{job.unit.unit_id}-{pid}", ignore_errors=True)


def _died_record(unit: Unit, deaths: list[str], cap_mb: float | None) -> dict[str, Any]:
    """The failed record of a unit whose every worker died."""
    capped = f" (under --max-memory {cap_mb:g} MB: a C extension may abort on an allocation refused)" if cap_mb else ""
    slow = any(d.startswith("timeout") for d in deaths)
    longer = "; to give it longer: --unit-timeout S (0: no limit)" if slow else ""
    return {
        "unit_id": unit.unit_id,
        "index": unit.index,
        "status": "failed",
        "error": f"its worker died twice ({' then '.join(deaths)}){capped}; retried once with the same seed{longer}",
        "kind": "timeout" if slow else "worker died",
        "worker_deaths": list(deaths),
        "wall_s": None,
    }
