"""Executors: in-process (one worker), a warm process pool (default, execution/pool.py), or Ray on a cluster."""

from __future__ import annotations

from collections.abc import Callable, Iterator
from typing import Any

from legbots_cli.config.errors import ConfigError
from legbots_cli.contracts import Unit
from legbots_cli.execution.pool import WorkerPool
from legbots_cli.execution.worker import execute_unit

OnEpisodes = Callable[[int], None]


def run_in_process(
    task: str, units: list[Unit], run_path: str, cache_dir: str | None, on_episodes: OnEpisodes, unit_workers: int = 1
) -> Iterator[dict[str, Any]]:
    """Run units one after another in this process (each may use `unit_workers` processes)."""
    for u in units:
        yield execute_unit(task, u, run_path, cache_dir, on_episodes, unit_workers)


def run_in_pool(
    task: str,
    units: list[Unit],
    run_path: str,
    cache_dir: str | None,
    on_episodes: OnEpisodes,
    workers: int,
    unit_workers: int = 1,
    pool: WorkerPool | None = None,
    on_note: Callable[[str], None] = lambda msg: None,
) -> Iterator[dict[str, Any]]:
    """Run units over a warm worker pool (the caller's, or one started for these units and closed after); a
    worker that dies costs a retry of its unit (execution/pool.py), told to `on_note`."""
    if pool is not None:
        yield from pool.run_units(task, units, run_path, cache_dir, on_episodes, unit_workers, on_note)
        return
    with WorkerPool(workers, [task]) as own:
        yield from own.run_units(task, units, run_path, cache_dir, on_episodes, unit_workers, on_note)


def run_on_ray(
    task: str, units: list[Unit], run_path: str, cache_dir: str | None, on_episodes: OnEpisodes, address: str | None
) -> Iterator[dict[str, Any]]:
    """Run units as Ray tasks (`--executor ray`, `--ray-address`); the run folder must be on shared storage."""
    try:
        import ray
    except ImportError:
        raise ConfigError("the Ray executor needs Ray: pip install 'legbots[ray]'", field="--executor") from None
    ray.init(address=address, ignore_reinit_error=True, log_to_driver=False)
    remote = ray.remote(execute_unit)
    refs = [remote.remote(task, u, run_path, cache_dir, None) for u in units]
    while refs:
        done, refs = ray.wait(refs, num_returns=1)
        yield ray.get(done[0])
