"""Executors: in-process (one worker), a warm process pool (default, execution/pool.py), or Ray on a cluster."""

from __future__ import annotations

import time
from collections.abc import Callable, Iterator
from typing import Any

from legbots_cli.config.errors import ConfigError
from legbots_cli.contracts import Unit
from legbots_cli.execution.pool import Job, WorkerPool
from legbots_cli.execution.worker import execute_unit, failed_record
from legbots_cli.registry import load_task

OnEpisodes = Callable[[int], None]


def run_in_process(
    task: str, units: list[Unit], run_path: str, cache_dir: str | None, on_episodes: OnEpisodes, unit_workers: int = 1
) -> Iterator[dict[str, Any]]:
    """Run units one after another in this process (each may use `unit_workers` processes)."""
    for u in units:
        yield execute_unit(task, u, run_path, cache_dir, on_episodes, unit_workers)


def run_in_pool(
    jobs: list[Job],
    on_episodes: OnEpisodes,
    workers: int,
    pool: WorkerPool | None = None,
    on_note: Callable[[str], None] = lambda msg: None,
) -> Iterator[dict[str, Any]]:
    """Run jobs over a warm worker pool (the caller's, or one started for them and closed after); a worker that
    dies, or is killed past its job's timeout, costs a retry of its unit (execution/pool.py), told to `on_note`."""
    if pool is not None:
        for _, rec in pool.run_jobs(jobs, on_episodes, on_note):
            yield rec
        return
    with WorkerPool(workers, [j.task for j in jobs]) as own:
        for _, rec in own.run_jobs(jobs, on_episodes, on_note):
            yield rec


def _ray() -> Any:
    """The ray module, or one line saying how to install it."""
    try:
        import ray
    except ImportError:
        raise ConfigError("the Ray executor needs Ray: pip install 'legbots[ray]'", field="--executor") from None
    return ray


def run_on_ray(
    task: str, units: list[Unit], run_path: str, cache_dir: str | None, on_episodes: OnEpisodes, address: str | None
) -> Iterator[dict[str, Any]]:
    """Run units as Ray tasks (`--executor ray`, `--ray-address`); the run folder must be on shared storage."""
    cluster = RayCluster(address)
    jobs = [Job(task, u, run_path, cache_dir, 1, u.unit_id) for u in units]
    for _, rec in cluster.run_jobs(jobs, lambda n: None):
        yield rec


class RayCluster:
    """Units as Ray tasks on a cluster, behind the job interface of `WorkerPool` (`workers`, `run_jobs`, `kill`,
    `close`), so `legbots reproduce --executor ray` streams every experiment's units as the pool does.

    `address`: a running cluster (`ray start --head` prints it; "auto" finds the local one), None: start a local
    Ray. Each unit runs single-process on a worker (`execute_unit`, the pool's own function), writing its folder
    into the run directory, which must be on storage every node shares; the manager seals the runs."""

    def __init__(self, address: str | None) -> None:
        self._ray = _ray()
        self._ray.init(address=address, ignore_reinit_error=True, log_to_driver=False)
        self._remote = self._ray.remote(execute_unit)
        self.workers = max(1, int(self._ray.cluster_resources().get("CPU", 1)))
        self._pending: list[Any] = []

    def run_jobs(
        self, jobs: list[Job], on_episodes: OnEpisodes, on_note: Callable[[str], None] = lambda msg: None
    ) -> Iterator[tuple[Any, dict[str, Any]]]:
        """Submit every job (in order: Ray starts them in submission order as CPUs free up); yield (job.tag, status
        record) as each finishes. A task Ray could not run (a node lost beyond Ray's own retries) is a failed unit."""
        by_ref = {self._remote.remote(j.task, j.unit, j.run_path, j.cache_dir, None, 1): j for j in jobs}
        self._pending = list(by_ref)
        while self._pending:
            done, self._pending = self._ray.wait(self._pending, num_returns=1)
            job = by_ref[done[0]]
            t0 = time.perf_counter()
            try:
                rec = self._ray.get(done[0])
            except Exception as e:  # any error of Ray's is the unit's failure, not the run's
                on_note(f"unit {job.unit.unit_id} failed on the cluster: {type(e).__name__}")
                rec = failed_record(job.unit, e, t0)
            on_episodes(load_task(job.task).episodes(job.unit.params))
            yield job.tag, rec

    def kill(self, force: bool = False) -> None:
        """Cancel the units still queued or running (their half-written temp folders are the run's to clean)."""
        for ref in self._pending:
            self._ray.cancel(ref, force=True)
        self._pending = []

    def close(self) -> None:
        """Disconnect from the cluster (a cluster started elsewhere keeps running)."""
        self._ray.shutdown()

    def __enter__(self) -> RayCluster:
        return self

    def __exit__(self, *exc: object) -> None:
        if exc[0] is not None:
            self.kill()
        self.close()
