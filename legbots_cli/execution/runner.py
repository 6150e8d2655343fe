"""Run an experiment: create or resume its run directory, execute the missing units, merge and seal the results."""

from __future__ import annotations

import socket
from collections.abc import Callable
from contextlib import ExitStack
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal

from legbots_cli.config.confine import confined, is_safe_name
from legbots_cli.config.errors import ConfigError
from legbots_cli.config.experiment import Experiment, load_experiment
from legbots_cli.config.paths import project_root
from legbots_cli.contracts import Unit
from legbots_cli.execution.executors import run_in_pool, run_in_process, run_on_ray
from legbots_cli.execution.pool import Job, WorkerPool, longest_first
from legbots_cli.execution.units import expand_units, unit_hash
from legbots_cli.registry import load_task
from legbots_cli.results.lock import RunLock
from legbots_cli.results.provenance import git_commit, host, package_versions
from legbots_cli.results.rundir import RunDir, check_writable, new_run_id, utc_now
from legbots_cli.sim.perturbation import perturbation_m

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
        **({"physics_perturbation_m": perturbation_m()} if perturbation_m() else {}),  # test-only knob, if set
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
    pool: WorkerPool | None = None,
) -> RunOutcome:
    """Validate, then run every unit not yet complete; bad input raises ConfigError before any folder exists.

    The run directory is created with an atomic mkdir (a unique id even for identical runs started in the same
    second) and locked (results/lock.py) for as long as this call writes it; `resume` takes the lock first, so a
    run another live process is writing is refused before its manifest is touched.

    `pool`: a warm WorkerPool to run the units on (reused across runs, e.g. by `reproduce`); without one, a run
    whose plan needs a pool starts its own and joins its workers before returning."""
    progress = progress or Progress()
    with ExitStack() as held:  # the run lock, released however this call ends
        if resume is not None:
            exp, rd, lock = _reopen(resolve_resume(resume, out))  # goes on with this call's workers (plan_workers)
            held.callback(lock.release)
        else:
            exp = load_experiment(path, profile=profile, overrides=overrides, seed=seed, replicates=replicates)
            check_writable(out)
            rd = None
        return _run(
            exp,
            rd,
            path,
            out,
            profile,
            overrides,
            seed,
            replicates,
            workers,
            executor,
            ray_address,
            resume,
            progress,
            held,
            pool,
        )


@dataclass
class _Active:
    """One experiment's run between its set-up (`_begin`) and its seal (`_end`)."""

    exp: Experiment
    rd: RunDir
    units: list[Unit]
    todo: list[Unit]
    manifest: dict[str, Any]
    by_id: dict[str, dict[str, Any]]
    eps: dict[str, int]
    cache_dir: str
    plan: WorkerPlan
    failed: list[dict[str, Any]] = field(default_factory=list)
    n_run: int = 0


def _begin(
    exp: Experiment,
    rd: RunDir | None,
    path: str | Path,
    out: Path,
    profile: str,
    overrides: list[str] | None,
    seed: int | None,
    replicates: int | None,
    workers: int,
    executor: Executor,
    resume: Path | None,
    held: ExitStack,
) -> _Active:
    """Create (or reopen) the run directory, lock it, check its units and mark it running."""
    units = expand_units(exp)
    task = load_task(exp.task)
    if rd is None:
        config_hash = unit_hash({"units": [u.unit_id for u in units]})
        run_path = RunDir.allocate(confined(out, exp.name, field="name"), new_run_id(config_hash))
        held.enter_context(RunLock(run_path))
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
    plan = plan_workers(workers, len(todo), executor)
    eps = {u.unit_id: task.episodes(u.params) for u in units}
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
    cache_dir = str(out / "cache") if resume is None else str(rd.path.resolve().parents[1] / "cache")
    return _Active(exp, rd, units, todo, manifest, by_id, eps, cache_dir, plan)


def _record(a: _Active, rec: dict[str, Any], progress: Progress) -> None:
    """Note one finished unit in its run's manifest."""
    a.n_run += 1
    entry = a.by_id[rec["unit_id"]]
    entry["status"] = rec["status"]
    entry["wall_s"] = rec.get("wall_s")
    if rec["status"] != "complete":
        entry["error"] = rec.get("error")
        a.failed.append(rec)
    progress.unit_done(rec)
    a.rd.write_manifest(a.manifest)


def _fail(a: _Active) -> None:
    a.manifest["status"], a.manifest["ended_utc"] = "failed", utc_now()
    a.rd.write_manifest(a.manifest)


def _end(a: _Active, status: str) -> RunOutcome:
    """Seal a run: merge its tables (when complete) and write its final manifest."""
    if status != "interrupted" and a.failed:
        status = "failed"
    if status == "complete":
        a.manifest["tables"] = a.rd.merge_tables([u.unit_id for u in a.units])
    a.manifest["status"] = status
    a.manifest["ended_utc"] = utc_now()
    a.rd.write_manifest(a.manifest)
    return RunOutcome(path=a.rd.path, status=status, n_units=len(a.units), n_run=a.n_run, failed=a.failed)


def _run(
    exp: Experiment,
    rd: RunDir | None,
    path: str | Path,
    out: Path,
    profile: str,
    overrides: list[str] | None,
    seed: int | None,
    replicates: int | None,
    workers: int,
    executor: Executor,
    ray_address: str | None,
    resume: Path | None,
    progress: Progress,
    held: ExitStack,
    pool: WorkerPool | None,
) -> RunOutcome:
    a = _begin(exp, rd, path, out, profile, overrides, seed, replicates, workers, executor, resume, held)
    own_pool = None
    if pool is None and a.plan.executor == "pool":
        own_pool = pool = WorkerPool(a.plan.pool_size, [exp.task])  # before the progress bar's thread starts
    done = [u for u in a.units if a.rd.is_done(u.unit_id)]
    progress.start(len(a.units), sum(a.eps.values()), len(done), sum(a.eps[u.unit_id] for u in done))
    status = "complete"
    try:
        stream = _stream(exp.task, a.todo, str(a.rd.path), a.cache_dir, progress, a.plan, ray_address, a.eps, pool)
        for rec in stream:
            _record(a, rec, progress)
    except KeyboardInterrupt:
        status = "interrupted"
    except BaseException:
        _fail(a)
        raise
    finally:
        progress.stop()
        if own_pool is not None:
            own_pool.close() if status == "complete" else own_pool.kill()
    outcome = _end(a, status)
    if status == "interrupted":
        raise KeyboardInterrupt(str(a.rd.path))
    return outcome


def run_experiments(
    paths: list[str | Path],
    out: Path,
    pool: WorkerPool,
    *,
    profile: Literal["paper", "quick"] = "paper",
    progress: Progress | None = None,
    on_done: Callable[[RunOutcome], None] = lambda outcome: None,
) -> list[RunOutcome]:
    """Run several experiments as one stream of units on a warm pool (`legbots reproduce`): every experiment's
    run directory is created first, then all their units are queued, experiment after experiment (each one's
    longest first), so a core that finishes an experiment's last unit starts the next experiment's units instead
    of waiting for the slowest. Each run is sealed (tables merged in unit order, manifest) as soon as its own last
    unit is in, and `on_done` is called with its outcome: every run directory is exactly what `run_experiment`
    writes. A unit runs single-process here (`UnitContext.workers` = 1): the pool keeps the cores busy.

    Ctrl-C / SIGTERM: the workers are stopped and every run not yet sealed is marked interrupted (resumable with
    `legbots run --resume`), then KeyboardInterrupt is raised; any other error marks them failed and is raised."""
    progress = progress or Progress()
    with ExitStack() as held:  # every run's lock until this call ends
        actives: list[_Active] = []
        for p in paths:
            exp = load_experiment(p, profile=profile)
            check_writable(out)
            actives.append(_begin(exp, None, p, out, profile, None, None, None, pool.workers, "pool", None, held))
        progress.start(sum(len(a.units) for a in actives), sum(sum(a.eps.values()) for a in actives), 0, 0)
        outcomes: dict[int, RunOutcome] = {}
        status = "complete"
        try:
            for i, a in enumerate(actives):
                if not a.todo:
                    outcomes[i] = _end(a, "complete")
                    on_done(outcomes[i])
            jobs = [
                Job(a.exp.task, u, str(a.rd.path), a.cache_dir, 1, i)
                for i, a in enumerate(actives)
                for u in longest_first(a.exp.task, a.todo)
            ]
            for i, rec in pool.run_jobs(jobs, progress.episodes):
                a = actives[i]
                _record(a, rec, progress)
                if a.n_run == len(a.todo):
                    outcomes[i] = _end(a, "complete")
                    on_done(outcomes[i])
        except KeyboardInterrupt:
            status = "interrupted"
        except BaseException:
            for i, a in enumerate(actives):
                if i not in outcomes:
                    _fail(a)
            raise
        finally:
            progress.stop()
        if status == "interrupted":
            for i, a in enumerate(actives):
                if i not in outcomes:
                    outcomes[i] = _end(a, "interrupted")
            raise KeyboardInterrupt(", ".join(str(a.rd.path) for a in actives))
        return [outcomes[i] for i in range(len(actives))]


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
    plan: WorkerPlan,
    ray_address: str | None,
    eps: dict[str, int],
    pool: WorkerPool | None,
):
    if plan.executor == "ray":
        for rec in run_on_ray(task, todo, run_path, cache_dir, progress.episodes, ray_address):
            progress.episodes(eps[rec["unit_id"]])
            yield rec
    elif plan.executor == "process":
        yield from run_in_process(task, todo, run_path, cache_dir, progress.episodes, plan.unit_workers)
    else:
        yield from run_in_pool(
            task, todo, run_path, cache_dir, progress.episodes, plan.pool_size, plan.unit_workers, pool
        )


def resolve_resume(arg: Path, out: Path) -> Path:
    """`--resume` takes a run directory, or a bare run id looked up as `out/<experiment>/<id>`; else ConfigError."""
    if (arg / "manifest.json").is_file():
        return arg
    s = str(arg)
    if is_safe_name(s) and not arg.exists():
        matches = sorted(p for p in out.glob(f"*/{s}") if (p / "manifest.json").is_file()) if out.is_dir() else []
        if len(matches) == 1:
            return matches[0]
        if matches:
            raise ConfigError(
                f"run id {s!r} is in {len(matches)} experiments; give the run directory", field="--resume"
            )
        raise ConfigError(
            f"no run {s!r} under {out}/; give the run directory (runs/<experiment>/<run-id>)", field="--resume"
        )
    if not arg.is_dir():
        raise ConfigError("no such run directory", file=s, field="--resume")
    raise ConfigError("not a run directory (no manifest.json)", file=s, field="--resume")


def _reopen(run_dir: Path) -> tuple[Experiment, RunDir, RunLock]:
    """Lock a run directory, then re-resolve its experiment from its own saved copy and invocation (--resume).

    Everything is checked before anything is written: the lock, the manifest, the saved experiment.yaml. Workers
    are not part of a run's identity: the resuming call's `workers` decide, through plan_workers."""
    lock = RunLock(run_dir).acquire()
    try:
        rd = RunDir(run_dir)
        m = rd.read_manifest()
        inv = m.get("invocation", {})
        saved = run_dir / "experiment.yaml"
        if not saved.is_file():
            raise ConfigError(
                "run directory has no experiment.yaml (its saved experiment); start a new run",
                file=str(run_dir),
                field="--resume",
            )
        exp = load_experiment(
            saved,
            profile=inv.get("profile", "paper"),
            overrides=inv.get("overrides"),
            seed=inv.get("seed"),
            replicates=inv.get("replicates"),
            check_name=False,
        )
        if exp.name != m["experiment"]:
            raise ConfigError(
                f"manifest names experiment {m['experiment']!r} but its experiment.yaml is {exp.name!r}",
                file=str(run_dir / "manifest.json"),
                field="experiment",
            )
    except BaseException:
        lock.release()
        raise
    return exp, rd, lock
