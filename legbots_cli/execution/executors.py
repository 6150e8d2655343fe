"""Executors: in-process (one worker), a spawn-based process pool (default), or Ray on a cluster."""

from __future__ import annotations

import multiprocessing as mp
import queue as queue_mod
from collections.abc import Callable, Iterator
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from typing import Any

from legbots_cli.config.errors import ConfigError
from legbots_cli.contracts import Unit
from legbots_cli.execution.worker import execute_unit, execute_unit_pooled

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
) -> Iterator[dict[str, Any]]:
    """Run units over a pool of spawned processes; each builds its own physics world."""
    ctx = mp.get_context("spawn")
    with ctx.Manager() as manager:
        q = manager.Queue()
        with ProcessPoolExecutor(max_workers=workers, mp_context=ctx) as pool:
            pending = {pool.submit(execute_unit_pooled, task, u, run_path, cache_dir, q, unit_workers) for u in units}
            try:
                while pending:
                    done, pending = wait(pending, timeout=0.25, return_when=FIRST_COMPLETED)
                    _drain(q, on_episodes)
                    for f in done:
                        yield f.result()
                _drain(q, on_episodes)
            except BaseException:  # Ctrl-C / SIGTERM: stop the workers now; their units in flight are lost
                for p in list((getattr(pool, "_processes", None) or {}).values()):
                    p.terminate()
                pool.shutdown(wait=False, cancel_futures=True)
                raise


def _drain(q: Any, on_episodes: OnEpisodes) -> None:
    while True:
        try:
            on_episodes(q.get_nowait())
        except queue_mod.Empty:
            return
        except (EOFError, OSError):
            return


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
