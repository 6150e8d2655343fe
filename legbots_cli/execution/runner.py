"""Run an experiment: create or resume its run directory, execute the missing units, merge and seal the results."""

from __future__ import annotations

import shutil
import socket
from collections.abc import Callable, Iterator
from contextlib import ExitStack
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any, Literal, Protocol, TypedDict, Unpack

from legbots_cli.config.choices import Executor, Profile
from legbots_cli.config.confine import confined, is_safe_name
from legbots_cli.config.errors import ConfigError
from legbots_cli.config.experiment import Experiment, load_experiment
from legbots_cli.config.paths import project_root
from legbots_cli.contracts import Unit
from legbots_cli.execution.executors import run_in_pool, run_in_process, run_on_ray
from legbots_cli.execution.faults import RunFailed, is_output_error, output_error, output_message, reserve_bytes
from legbots_cli.execution.memory import check_cap
from legbots_cli.execution.pool import Job, WorkerPool, longest_first
from legbots_cli.execution.timeouts import unit_timeout_s
from legbots_cli.execution.units import expand_units, unit_hash
from legbots_cli.registry import load_task
from legbots_cli.results.lock import RunLock
from legbots_cli.results.provenance import git_commit, host, package_versions
from legbots_cli.results.rundir import RunDir, check_writable, new_run_id, utc_now
from legbots_cli.sim.perturbation import perturbation_m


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
    def note(self, message: str) -> None: ...
    def stop(self) -> None: ...


@dataclass(frozen=True)
class Invocation:
    """What a run was asked for: the experiment file and how it is resolved (profile, `--set`, seed, replicates)."""

    path: str | Path
    profile: Profile = "paper"
    overrides: tuple[str, ...] = ()
    seed: int | None = None
    replicates: int | None = None

    def experiment(self) -> Experiment:
        """The experiment file resolved as asked (profile, `--set`, seed, replicates); ConfigError if it is bad."""
        return load_experiment(
            self.path, profile=self.profile, overrides=list(self.overrides), seed=self.seed, replicates=self.replicates
        )

    def record(self) -> dict[str, Any]:
        """The manifest's `invocation` (what `--resume` re-resolves the experiment from)."""
        return {
            "file": str(self.path),
            "profile": self.profile,
            "overrides": list(self.overrides),
            "seed": self.seed,
            "replicates": self.replicates,
        }


@dataclass(frozen=True)
class Execution:
    """How a run's units are executed: processes, executor, Ray cluster, a warm pool to reuse, the memory cap."""

    workers: int = 1
    executor: Executor = "auto"
    ray_address: str | None = None
    pool: WorkerPool | None = None
    max_memory_mb: float | None = None
    unit_timeout_s: float | None = None  # --unit-timeout: None for each task's default, 0 for none (timeouts.py)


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


class RunOptions(TypedDict, total=False):
    """`run_experiment`'s keywords: the fields of `Invocation` (but the path) and of `Execution`."""

    profile: Profile
    overrides: list[str] | tuple[str, ...] | None
    seed: int | None
    replicates: int | None
    workers: int
    executor: Executor
    ray_address: str | None
    pool: WorkerPool | None
    max_memory_mb: float | None
    unit_timeout_s: float | None


def run_experiment(
    path: str | Path,
    out: Path,
    *,
    resume: Path | None = None,
    progress: Progress | None = None,
    **options: Unpack[RunOptions],
) -> RunOutcome:
    """`execute` with the invocation and execution given as keywords (`profile=`, `overrides=`, `workers=`, ...:
    `RunOptions`), the form the tests and the benchmarks use."""
    i, e = Invocation(path), Execution()  # the defaults
    inv = Invocation(
        path,
        options.get("profile", i.profile),
        tuple(options.get("overrides") or ()),
        options.get("seed", i.seed),
        options.get("replicates", i.replicates),
    )
    exe = Execution(
        options.get("workers", e.workers),
        options.get("executor", e.executor),
        options.get("ray_address", e.ray_address),
        options.get("pool", e.pool),
        options.get("max_memory_mb", e.max_memory_mb),
        options.get("unit_timeout_s", e.unit_timeout_s),
    )
    return execute(inv, exe, out, resume=resume, progress=progress)


def execute(
    inv: Invocation, exe: Execution, out: Path, resume: Path | None = None, progress: Progress | None = None
) -> RunOutcome:
    """Validate, then run every unit not yet complete; bad input raises ConfigError before any folder exists. The
    command builds `inv` (what is run: file, profile, `--set`, seed, replicates) and `exe` (how: workers, executor,
    pool, memory cap, unit timeout); with `resume`, the run's own saved experiment and invocation are used instead.

    The run directory is created with an atomic mkdir (a unique id even for identical runs started in the same
    second) and locked (results/lock.py) for as long as this call writes it; `resume` takes the lock first, so a
    run another live process is writing is refused before its manifest is touched.

    `exe.pool`: a warm WorkerPool to run the units on (reused across runs, e.g. by `reproduce`); without one, a run
    whose plan needs a pool starts its own and joins its workers before returning. `exe.max_memory_mb`: the cap on
    each worker's resident memory (execution/memory.py); it runs the units in worker processes even with one
    worker, so that a unit over it fails alone. `exe.unit_timeout_s`: how long a unit in a worker process may run
    before its worker is killed and the unit retried once (execution/timeouts.py; None: each task's default, 0:
    none); given, it too runs the units in worker processes even with one worker.

    A full disk or an output folder that cannot be written stops the run: its workers are stopped, temp folders
    removed, the manifest marked failed (resumable) and RunFailed raised with one line naming the folder (and the
    space the rest of the run needs)."""
    progress = progress or Progress()
    exe = replace(
        exe, executor=_memory_executor(exe.max_memory_mb, _timeout_executor(exe.unit_timeout_s, exe.executor))
    )
    with ExitStack() as held:  # the run lock, released however this call ends
        if resume is not None:
            exp, rd, lock = _reopen(resolve_resume(resume, out))  # goes on with this call's workers (plan_workers)
            held.callback(lock.release)
        else:
            exp = inv.experiment()
            check_writable(out)
            rd = None
        return _run(_begin(exp, rd, inv, exe, out, resume, held), exe, progress)


def _memory_executor(max_memory_mb: float | None, executor: Executor) -> Executor:
    """The executor a `--max-memory` cap needs: worker processes (the pool), each capped; the cap checked."""
    if max_memory_mb is None:
        return executor
    try:
        check_cap(max_memory_mb)
    except ValueError as e:
        raise ConfigError(str(e), field="--max-memory") from None
    if executor in ("process", "ray"):
        raise ConfigError(
            f"--max-memory needs the pool executor (units in worker processes), not {executor}", field="--max-memory"
        )
    return "pool"


def _timeout_executor(unit_timeout_s: float | None, executor: Executor) -> Executor:
    """The executor a given `--unit-timeout` needs: worker processes (the pool), which the manager can kill."""
    if unit_timeout_s is None or unit_timeout_s == 0:
        return executor
    if not unit_timeout_s > 0:  # negative or NaN
        raise ConfigError(f"must be a number of seconds >= 0, not {unit_timeout_s:g}", field="--unit-timeout")
    if executor in ("process", "ray"):
        raise ConfigError(
            f"--unit-timeout needs the pool executor (units in worker processes), not {executor}",
            field="--unit-timeout",
        )
    return "pool"


def _jobs(a: _Active, tag: Any, unit_workers: int, timeout_s: float | None) -> list[Job]:
    """A run's units still to do as pool jobs, longest first, each with its timeout (execution/timeouts.py)."""
    return [
        Job(
            a.exp.task,
            u,
            str(a.rd.path),
            a.cache_dir,
            unit_workers,
            tag,
            unit_timeout_s(a.exp.task, u.params, timeout_s),
        )
        for u in longest_first(a.exp.task, a.todo)
    ]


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
    notes: list[str] = field(default_factory=list)  # what resume repaired, for the caller to show


def _begin(
    exp: Experiment, rd: RunDir | None, inv: Invocation, exe: Execution, out: Path, resume: Path | None, held: ExitStack
) -> _Active:
    """Create (or reopen) the run directory, lock it, check its units and mark it running."""
    units = expand_units(exp)
    task = load_task(exp.task)
    if rd is None:
        config_hash = unit_hash({"units": [u.unit_id for u in units]})
        run_path = RunDir.allocate(confined(out, exp.name, field="name"), new_run_id(config_hash))
        held.enter_context(RunLock(run_path))
        try:
            rd = RunDir.create(
                run_path,
                _manifest(exp, run_path.name, units, inv.record()),
                exp.resolved_dict(),
                Path(exp.path).read_text(encoding="utf-8"),
            )
            rd.reserve(reserve_bytes((rd.path / "manifest.json").stat().st_size))
        except OSError as e:  # nothing to resume: the half-made folder goes
            shutil.rmtree(run_path, ignore_errors=True)
            if is_output_error(e):
                raise RunFailed(output_message(e, run_path.parent, None)) from None
            raise
    manifest = rd.read_manifest()
    known = [u["unit_id"] for u in manifest["units"]]
    if known != [u.unit_id for u in units]:
        raise ConfigError(
            "the run's units no longer match its experiment (code or file changed); start a new run",
            file=str(rd.path / "manifest.json"),
        )
    notes = []
    if resume is not None:
        stale = rd.clean_temp()
        if stale:
            notes.append(f"removed {len(stale)} temp file(s) a killed run left")
        damaged = rd.repair([u.unit_id for u in units])
        for uid, why in damaged.items():
            notes.append(f"unit {uid} runs again: {why}")
        try:
            rd.reserve(reserve_bytes((rd.path / "manifest.json").stat().st_size))
        except OSError as e:
            if is_output_error(e):
                raise RunFailed(output_message(e, rd.path, rd.path)) from None
            raise
    todo = [u for u in units if not rd.is_done(u.unit_id)]
    plan = plan_workers(exe.workers, len(todo), exe.executor)
    eps = {u.unit_id: task.episodes(u.params) for u in units}
    manifest["status"] = "running"
    manifest.pop("error", None)  # a full disk's line, from the run this one resumes
    manifest.setdefault("resumed_utc", [])
    if resume is not None:
        manifest["resumed_utc"].append(utc_now())
    manifest.setdefault("workers", []).append(exe.workers)  # per start and resume: provenance, not identity
    rd.write_manifest(manifest)
    by_id = {u["unit_id"]: u for u in manifest["units"]}
    for u in units:
        by_id[u.unit_id]["status"] = "complete" if rd.is_done(u.unit_id) else by_id[u.unit_id]["status"]
        if by_id[u.unit_id]["status"] == "complete" and not rd.is_done(u.unit_id):  # repaired: to run again
            by_id[u.unit_id]["status"] = "pending"
    cache_dir = str(out / "cache") if resume is None else str(rd.path.resolve().parents[1] / "cache")
    return _Active(exp, rd, units, todo, manifest, by_id, eps, cache_dir, plan, notes=notes)


def _record(a: _Active, rec: dict[str, Any], progress: Progress) -> None:
    """Note one finished unit in its run's manifest."""
    a.n_run += 1
    entry = a.by_id[rec["unit_id"]]
    entry["status"] = rec["status"]
    entry["wall_s"] = rec.get("wall_s")
    for key in ("peak_rss_mb", "worker_deaths", "provenance"):  # the worker's peak memory, the signals it survived,
        # what the unit did not compute itself (contracts.UnitOutput.provenance)
        if rec.get(key) is not None:
            entry[key] = rec[key]
    if rec["status"] != "complete":
        entry["error"] = rec.get("error")
        a.failed.append(rec)
    progress.unit_done(rec)
    a.rd.write_manifest(a.manifest)


def _fail(a: _Active, error: BaseException | None = None) -> BaseException | None:
    """Mark a run failed after `error` (its workers already stopped): remove its temp folders, write the manifest
    (a full disk first gives back the space reserved for this). Returns what to raise: RunFailed with one line
    for an output error, else `error` itself."""
    try:
        a.rd.clean_temp()
    except OSError:
        pass
    message = None
    if isinstance(error, OSError) and is_output_error(error):
        a.rd.release_reserve()
        message = output_message(error, a.rd.path, a.rd.path, _space_needed(a))
    elif isinstance(error, RunFailed):
        message = str(error)
    a.manifest["status"], a.manifest["ended_utc"] = "failed", utc_now()
    if message is not None:
        a.manifest["error"] = message
    try:
        a.rd.write_manifest(a.manifest)
    except OSError:
        if message is not None:
            message += " (the manifest could not be updated: it still says running; resume works the same)"
    return RunFailed(message) if message is not None else error


def _space_needed(a: _Active) -> int | None:
    """Bytes the rest of a run needs, from its finished units: the folders of the units left, their tables once
    more in the merged tables, and the reserve. None before any unit finished."""
    done = [u.unit_id for u in a.units if a.rd.is_done(u.unit_id)]
    if not done:
        return None
    sizes = [a.rd.unit_bytes(uid) for uid in done]
    per_unit, tables = sum(s for s, _ in sizes) / len(done), sum(t for _, t in sizes) / len(done)
    manifest = (a.rd.path / "manifest.json").stat().st_size if (a.rd.path / "manifest.json").exists() else 0
    return int(per_unit * (len(a.units) - len(done)) + tables * len(a.units) + reserve_bytes(manifest))


def _end(a: _Active, status: str) -> RunOutcome:
    """Seal a run: merge its tables (when complete) and write its final manifest. A unit table that no longer
    reads back is RunFailed (the manifest marked failed; `--resume` runs the unit again)."""
    if status != "interrupted" and a.failed:
        status = "failed"
    if status == "complete":
        try:
            a.manifest["tables"] = a.rd.merge_tables([u.unit_id for u in a.units])
        except ConfigError as e:
            raise RunFailed(
                f"{e.file}: {e.message}; resume to run its unit again: legbots run --resume {a.rd.path}"
            ) from None
    a.manifest["status"] = status
    a.manifest["ended_utc"] = utc_now()
    a.rd.release_reserve()  # its space was for this last write (a resume sets it aside again)
    a.rd.write_manifest(a.manifest)
    return RunOutcome(path=a.rd.path, status=status, n_units=len(a.units), n_run=a.n_run, failed=a.failed)


def _run(a: _Active, exe: Execution, progress: Progress) -> RunOutcome:
    """One experiment's run, begun (folder, lock, manifest): stream its units to the executor, record each, seal."""
    pool = exe.pool
    for n in a.notes:
        progress.note(n)
    own_pool = None
    if pool is None and a.plan.executor == "pool":  # before the progress bar's thread starts
        own_pool = pool = WorkerPool(a.plan.pool_size, [a.exp.task], max_memory_mb=exe.max_memory_mb)
    done = [u for u in a.units if a.rd.is_done(u.unit_id)]
    progress.start(len(a.units), sum(a.eps.values()), len(done), sum(a.eps[u.unit_id] for u in done))
    status = "complete"
    try:
        stream = _stream(a, progress, exe, pool)
        for rec in stream:
            if rec.get("kind") == "output":  # a full disk or an unwritable folder: stop here
                raise output_error(rec)
            _record(a, rec, progress)
        outcome = _end(a, status)
    except KeyboardInterrupt:
        status = "interrupted"
    except BaseException as e:
        status = "failed"
        if pool is not None:
            pool.kill()  # no worker writes into the run while it is marked failed
        raise (_fail(a, e) or e) from None
    finally:
        progress.stop()
        if own_pool is not None:
            own_pool.close() if status == "complete" else own_pool.kill()
    if status == "interrupted":
        _end(a, status)
        raise KeyboardInterrupt(str(a.rd.path))
    return outcome


class JobRunner(Protocol):
    """What runs a stream of jobs: the warm `WorkerPool`, or `executors.RayCluster` on a cluster."""

    workers: int

    def run_jobs(
        self, jobs: list[Job], on_episodes: Callable[[int], None], on_note: Callable[[str], None]
    ) -> Iterator[tuple[Any, dict[str, Any]]]: ...

    def kill(self, force: bool = False) -> None: ...


def run_experiments(
    paths: list[str | Path],
    out: Path,
    pool: JobRunner,
    *,
    profile: Profile = "paper",
    progress: Progress | None = None,
    on_done: Callable[[RunOutcome], None] = lambda outcome: None,
    unit_timeout_s: float | None = None,
) -> list[RunOutcome]:
    """Run several experiments as one stream of units on a warm pool (`legbots reproduce`): every experiment's
    run directory is created first, then all their units are queued, experiment after experiment (each one's
    longest first), so a core that finishes an experiment's last unit starts the next experiment's units instead
    of waiting for the slowest. Each run is sealed (tables merged in unit order, manifest) as soon as its own last
    unit is in, and `on_done` is called with its outcome: every run directory is exactly what `run_experiment`
    writes. A unit runs single-process here (`UnitContext.workers` = 1): the pool keeps the cores busy. A unit past
    its timeout (`unit_timeout_s`, as `run_experiment`'s) has its worker killed and is retried once.

    Ctrl-C / SIGTERM: the workers are stopped and every run not yet sealed is marked interrupted (resumable with
    `legbots run --resume`), then KeyboardInterrupt is raised; any other error marks them failed and is raised."""
    progress = progress or Progress()
    with ExitStack() as held:  # every run's lock until this call ends
        actives: list[_Active] = []
        for p in paths:
            exp = load_experiment(p, profile=profile)
            check_writable(out)
            kind: Executor = "pool" if isinstance(pool, WorkerPool) else "ray"
            inv, exe = Invocation(p, profile), Execution(pool.workers, kind)
            actives.append(_begin(exp, None, inv, exe, out, None, held))
        progress.start(sum(len(a.units) for a in actives), sum(sum(a.eps.values()) for a in actives), 0, 0)
        outcomes: dict[int, RunOutcome] = {}
        status = "complete"
        where = 0  # the run whose unit came in last
        try:
            for i, a in enumerate(actives):
                if not a.todo:
                    outcomes[i] = _end(a, "complete")
                    on_done(outcomes[i])
            jobs = [j for i, a in enumerate(actives) for j in _jobs(a, i, 1, unit_timeout_s)]
            for i, rec in pool.run_jobs(jobs, progress.episodes, progress.note):
                a, where = actives[i], i
                if rec.get("kind") == "output":  # a full disk or an unwritable folder: stop every run here
                    raise output_error(rec)
                _record(a, rec, progress)
                if a.n_run == len(a.todo):
                    outcomes[i] = _end(a, "complete")
                    on_done(outcomes[i])
        except KeyboardInterrupt:
            status = "interrupted"
        except BaseException as e:
            pool.kill()  # no worker writes into a run while it is marked failed
            unsealed = sorted((i for i in range(len(actives)) if i not in outcomes), key=lambda i: i != where)
            raised: BaseException = e
            for k, i in enumerate(unsealed):  # the run it happened in first: the message names it
                r = _fail(actives[i], e if k == 0 else raised)
                raised = (r or e) if k == 0 else raised
            if isinstance(raised, RunFailed) and len(unsealed) > 1:
                raised = RunFailed(f"{raised} (and {len(unsealed) - 1} more unsealed runs under {out}/)")
            raise raised from None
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


def _stream(a: _Active, progress: Progress, exe: Execution, pool: WorkerPool | None) -> Iterator[dict]:
    """The records of a run's units still to do, from the executor its plan chose (in-process, pool or Ray)."""
    task, todo, run_path, cache_dir, plan, eps = a.exp.task, a.todo, str(a.rd.path), a.cache_dir, a.plan, a.eps
    if plan.executor == "ray":
        for rec in run_on_ray(task, todo, run_path, cache_dir, progress.episodes, exe.ray_address):
            progress.episodes(eps[rec["unit_id"]])
            yield rec
    elif plan.executor == "process":
        yield from run_in_process(task, todo, run_path, cache_dir, progress.episodes, plan.unit_workers)
    else:
        jobs = _jobs(a, None, plan.unit_workers, exe.unit_timeout_s)
        yield from run_in_pool(jobs, progress.episodes, plan.pool_size, pool, progress.note)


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
