"""Run an experiment: create or resume its run directory, execute the missing units, merge and seal the results."""

from __future__ import annotations

import socket
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal

from legbots_cli.config.errors import ConfigError
from legbots_cli.config.experiment import Experiment, load_experiment
from legbots_cli.config.paths import project_root
from legbots_cli.contracts import Unit
from legbots_cli.execution.executors import run_in_pool, run_in_process, run_on_ray
from legbots_cli.execution.units import expand_units, unit_hash
from legbots_cli.registry import load_task
from legbots_cli.results.provenance import git_commit, host, package_versions
from legbots_cli.results.rundir import RunDir, check_writable, new_run_id, utc_now

Executor = Literal["auto", "process", "pool", "ray"]


@dataclass
class RunOutcome:
    """What a run ended with."""

    path: Path
    status: str  # complete / failed / interrupted
    n_units: int
    n_run: int
    failed: list[dict[str, Any]]


class Progress:
    """Hooks the CLI passes in to show progress (no-ops by default)."""

    def start(self, total_units: int, total_episodes: int, done_units: int, done_episodes: int) -> None: ...
    def episodes(self, n: int) -> None: ...
    def unit_done(self, record: dict[str, Any]) -> None: ...
    def stop(self) -> None: ...


def _manifest(exp: Experiment, run_id: str, units: list[Unit], invocation: dict[str, Any]) -> dict:
    return {
        "experiment": exp.name,
        "run_id": run_id,
        "status": "running",
        "task": exp.task,
        "profile": exp.profile,
        "root_seed": exp.seed,
        "replicates": exp.replicates,
        "n_units": len(units),
        "invocation": invocation,
        "config": exp.resolved_dict(),
        "units": [
            {
                "unit_id": u.unit_id,
                "index": u.index,
                "replicate": u.replicate,
                "seed": u.seed,
                "condition": dict(u.condition),
                "status": "pending",
            }
            for u in units
        ],
        "versions": package_versions(),
        **git_commit(project_root()),
        "host": {**host(), "fqdn": socket.getfqdn()},
        "started_utc": utc_now(),
        "ended_utc": None,
        "tables": [],
    }


def run_experiment(
    path: str | Path,
    out: Path,
    *,
    profile: Literal["paper", "quick"] = "paper",
    overrides: list[str] | None = None,
    seed: int | None = None,
    replicates: int | None = None,
    workers: int = 1,
    executor: Executor = "auto",
    ray_address: str | None = None,
    resume: Path | None = None,
    progress: Progress | None = None,
) -> RunOutcome:
    """Validate, then run every unit not yet complete; bad input raises ConfigError before any folder exists."""
    progress = progress or Progress()
    if resume is not None:
        exp, rd = _reopen(resume)  # the resumed run goes on with this call's workers (plan_workers)
    else:
        exp = load_experiment(path, profile=profile, overrides=overrides, seed=seed, replicates=replicates)
        check_writable(out)
        rd = None
    units = expand_units(exp)
    task = load_task(exp.task)
    if rd is None:
        config_hash = unit_hash({"units": [u.unit_id for u in units]})
        run_path = out / exp.name / new_run_id(config_hash)
        invocation = {
            "file": str(path),
            "profile": profile,
            "overrides": list(overrides or []),
            "seed": seed,
            "replicates": replicates,
        }
        rd = RunDir.create(
            run_path,
            _manifest(exp, run_path.name, units, invocation),
            exp.resolved_dict(),
            Path(exp.path).read_text(encoding="utf-8"),
        )
    manifest = rd.read_manifest()
    known = [u["unit_id"] for u in manifest["units"]]
    if known != [u.unit_id for u in units]:
        raise ConfigError(
            "the run's units no longer match its experiment (code or file changed); start a new run",
            file=str(rd.path / "manifest.json"),
        )
    rd.clean_temp()
    todo = [u for u in units if not rd.is_done(u.unit_id)]
    eps = {u.unit_id: task.episodes(u.params) for u in units}
    progress.start(
        len(units),
        sum(eps.values()),
        len(units) - len(todo),
        sum(eps[u.unit_id] for u in units if rd.is_done(u.unit_id)),
    )
    manifest["status"] = "running"
    manifest.setdefault("resumed_utc", [])
    if resume is not None:
        manifest["resumed_utc"].append(utc_now())
    manifest.setdefault("workers", []).append(workers)  # per start and resume: provenance, not identity
    rd.write_manifest(manifest)
    by_id = {u["unit_id"]: u for u in manifest["units"]}
    for u in units:
        if rd.is_done(u.unit_id):
            by_id[u.unit_id]["status"] = "complete"
    cache_dir = str(out / "cache") if resume is None else str(rd.path.parents[1] / "cache")
    failed: list[dict[str, Any]] = []
    n_run = 0
    status = "complete"
    try:
        stream = _stream(exp.task, todo, str(rd.path), cache_dir, progress, workers, executor, ray_address, eps)
        for rec in stream:
            n_run += 1
            entry = by_id[rec["unit_id"]]
            entry["status"] = rec["status"]
            entry["wall_s"] = rec.get("wall_s")
            if rec["status"] != "complete":
                entry["error"] = rec.get("error")
                failed.append(rec)
            progress.unit_done(rec)
            rd.write_manifest(manifest)
    except KeyboardInterrupt:
        status = "interrupted"
    except BaseException:
        manifest["status"], manifest["ended_utc"] = "failed", utc_now()
        rd.write_manifest(manifest)
        raise
    finally:
        progress.stop()
    if status != "interrupted" and failed:
        status = "failed"
    if status == "complete":
        manifest["tables"] = rd.merge_tables([u.unit_id for u in units])
    manifest["status"] = status
    manifest["ended_utc"] = utc_now()
    rd.write_manifest(manifest)
    if status == "interrupted":
        raise KeyboardInterrupt(str(rd.path))
    return RunOutcome(path=rd.path, status=status, n_units=len(units), n_run=n_run, failed=failed)


@dataclass(frozen=True)
class WorkerPlan:
    """How a run spends its `--workers` processes: the one place that decides it."""

    executor: Literal["process", "pool", "ray"]
    pool_size: int  # processes running units side by side (1: in this process)
    unit_workers: int  # processes each unit may use itself (UnitContext.workers; e.g. a gait-cache fill)


def plan_workers(workers: int, n_units: int, executor: Executor = "auto") -> WorkerPlan:
    """Units first: up to `workers` of them side by side; the processes left over go to the units (at least 1)."""
    workers = max(1, workers)
    if executor == "ray":
        return WorkerPlan("ray", 1, 1)  # the cluster schedules; a remote unit stays single-process
    if executor == "process" or (executor == "auto" and (workers <= 1 or n_units <= 1)):
        return WorkerPlan("process", 1, workers)
    pool = max(1, min(workers, n_units))
    return WorkerPlan("pool", pool, max(1, workers // pool))


def _stream(
    task: str,
    todo: list[Unit],
    run_path: str,
    cache_dir: str,
    progress: Progress,
    workers: int,
    executor: Executor,
    ray_address: str | None,
    eps: dict[str, int],
):
    plan = plan_workers(workers, len(todo), executor)
    if plan.executor == "ray":
        for rec in run_on_ray(task, todo, run_path, cache_dir, progress.episodes, ray_address):
            progress.episodes(eps[rec["unit_id"]])
            yield rec
    elif plan.executor == "process":
        yield from run_in_process(task, todo, run_path, cache_dir, progress.episodes, plan.unit_workers)
    else:
        yield from run_in_pool(task, todo, run_path, cache_dir, progress.episodes, plan.pool_size, plan.unit_workers)


def _reopen(run_dir: Path) -> tuple[Experiment, RunDir]:
    """Re-resolve a run's experiment from its own saved copy and invocation, for --resume (workers are not part of
    a run's identity: the resuming call's `workers` decide, through plan_workers)."""
    rd = RunDir(run_dir)
    if not (run_dir / "manifest.json").is_file():
        raise ConfigError("not a run directory (no manifest.json)", file=str(run_dir), field="--resume")
    m = rd.read_manifest()
    inv = m.get("invocation", {})
    saved = run_dir / "experiment.yaml"
    exp = load_experiment(
        saved if saved.is_file() else inv["file"],
        profile=inv.get("profile", "paper"),
        overrides=inv.get("overrides"),
        seed=inv.get("seed"),
        replicates=inv.get("replicates"),
        check_name=not saved.is_file(),
    )
    return exp, rd
