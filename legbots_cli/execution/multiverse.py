"""Run an experiment's multiverse: each universe through the normal runner (reused, resumed or new), and its manifest.

The universes (config/assumptions.universes) are the experiment with `--set params.NAME=VALUE` overrides, so each
is an ordinary run directory under runs/multiverse/<experiment>/ (never an experiment's latest run: `latest_runs`
looks one level up), resumable with `legbots run --resume` and by running the multiverse again. The multiverse
manifest, runs/multiverse/<experiment>/multiverse.json, says which run directory is which universe, so the
report is rebuilt from it without simulating (report/multiverse.py).
"""

from __future__ import annotations

import json
from collections.abc import Callable
from contextlib import ExitStack
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal

from legbots_cli.config.assumptions import Universe, universes
from legbots_cli.config.errors import ConfigError
from legbots_cli.config.experiment import Experiment, load_experiment
from legbots_cli.config.paths import project_root
from legbots_cli.execution import runner
from legbots_cli.execution.pool import WorkerPool
from legbots_cli.execution.units import expand_units, unit_hash
from legbots_cli.results.atomic import write_text
from legbots_cli.results.manifest import load_manifest
from legbots_cli.results.provenance import git_commit

MULTIVERSE_DIR = "multiverse"  # runs/multiverse/<experiment>/: the universes' run directories and the manifest
MANIFEST = "multiverse.json"
Profile = Literal["paper", "quick"]
SlotState = Literal["complete", "resume", "new"]  # a universe's run: reused as is, resumed, or made new


@dataclass(frozen=True)
class Slot:
    """One universe of a plan: its resolved experiment, the identity of its units, and where it stands."""

    universe: Universe
    exp: Experiment
    units_hash: str  # hash of its unit ids: the same design is the same hash (results/manifest units)
    state: SlotState
    run: Path | None  # the run directory reused or resumed


@dataclass(frozen=True)
class Plan:
    """A multiverse before it runs: the experiment, how its universes were chosen, each universe's slot."""

    name: str
    file: str
    profile: Profile
    replicates: int  # n per condition in every universe (the chosen one included)
    full: bool
    slots: list[Slot]


def folder(runs_root: Path, name: str) -> Path:
    """runs/multiverse/<experiment>/."""
    return runs_root / MULTIVERSE_DIR / name


def units_hash(unit_ids: list[str]) -> str:
    return unit_hash({"units": unit_ids})


def _commit() -> str | None:
    sha = git_commit(project_root()).get("git_commit")  # provenance's dict: a str, or None outside a checkout
    return sha if isinstance(sha, str) else None


def _existing(runs_root: Path, name: str, digest: str, commit: str | None) -> tuple[SlotState, Path | None]:
    """A run of exactly these units: complete and made at this commit (in runs/<experiment>/ or the multiverse
    folder) is reused; an unfinished one in the multiverse folder is resumed; else a new run."""
    resumable = None
    for base, may_resume in ((runs_root / name, False), (folder(runs_root, name), True)):
        for m in sorted(base.glob("*/manifest.json")) if base.is_dir() else []:
            try:
                man = load_manifest(m.parent)
            except ConfigError:
                continue
            if man.get("physics_perturbation_m") or units_hash([u["unit_id"] for u in man["units"]]) != digest:
                continue
            if man.get("status") == "complete" and commit is not None and man.get("git_commit") == commit:
                return "complete", m.parent
            if may_resume and man.get("status") != "complete":
                resumable = m.parent
    return ("resume", resumable) if resumable is not None else ("new", None)


def plan(
    path: str | Path, runs_root: Path, profile: Profile = "paper", replicates: int | None = None, full: bool = False
) -> Plan:
    """Resolve every universe (all validated before anything runs: a bad one is ConfigError, nothing written)."""
    chosen = load_experiment(path, profile=profile, replicates=replicates)
    if not chosen.assumptions:
        raise ConfigError("the experiment has no assumptions: block to vary", file=chosen.path, field="assumptions")
    commit = _commit()
    slots = []
    for u in universes(chosen.assumptions, full):
        exp = load_experiment(path, profile=profile, overrides=list(u.overrides), replicates=replicates)
        digest = units_hash([x.unit_id for x in expand_units(exp)])
        state, run = _existing(runs_root, exp.name, digest, commit)
        slots.append(Slot(u, exp, digest, state, run))
    return Plan(chosen.name, chosen.path, profile, chosen.replicates, full, slots)


def run(
    p: Plan,
    runs_root: Path,
    exe: runner.Execution,
    progress: Callable[[Universe], runner.Progress] = lambda u: runner.Progress(),
    on_note: Callable[[str], None] = lambda s: None,
) -> dict[str, Path]:
    """Run every universe not yet complete (one warm pool for all of them when it runs several units side by
    side); the manifest is written before and after each universe, so a killed multiverse goes on from it.
    Returns universe id -> run directory of the complete universes; one with failed units stays `failed` in the
    manifest (resumable: run the multiverse again) and is left out of the verdicts."""
    out = runs_root / MULTIVERSE_DIR
    share_cache(runs_root)
    done: dict[str, Path] = {s.universe.id: s.run for s in p.slots if s.state == "complete" and s.run}
    status: dict[str, str] = {k: "complete" for k in done}
    write_manifest(p, runs_root, done, status)
    with ExitStack() as stack:
        pool = exe.pool
        todo = [s for s in p.slots if s.state != "complete"]
        if pool is None and exe.executor in ("auto", "pool") and exe.workers > 1 and todo:
            pool = stack.enter_context(WorkerPool(exe.workers, [p.slots[0].exp.task], max_memory_mb=exe.max_memory_mb))
        for s in todo:
            on_note(f"universe {s.universe.id} ({s.universe.label()}): {'resumed' if s.run else 'new run'}")
            outcome = runner.run_experiment(
                p.file,
                out,
                profile=p.profile,
                overrides=list(s.universe.overrides),
                replicates=p.replicates,
                workers=exe.workers,
                executor=exe.executor,
                ray_address=exe.ray_address,
                resume=s.run,
                progress=progress(s.universe),
                pool=pool,
                max_memory_mb=exe.max_memory_mb,
            )
            done[s.universe.id], status[s.universe.id] = outcome.path, outcome.status
            write_manifest(p, runs_root, done, status)
    return {k: v for k, v in done.items() if status.get(k) == "complete"}


def share_cache(runs_root: Path) -> None:
    """The universes use the runs folder's own cache (runs/multiverse/cache -> ../cache): the gait cache is keyed
    by its simulation settings, so a universe that changes only the learning reuses every simulated move."""
    link = runs_root / MULTIVERSE_DIR / "cache"
    if link.exists() or link.is_symlink():
        return
    (runs_root / "cache").mkdir(parents=True, exist_ok=True)
    link.parent.mkdir(parents=True, exist_ok=True)
    link.symlink_to(Path("..") / "cache", target_is_directory=True)


def _rel(path: Path, root: Path) -> str:
    try:
        return str(path.resolve().relative_to(root.resolve()))
    except ValueError:
        return str(path.resolve())


def write_manifest(p: Plan, runs_root: Path, runs: dict[str, Path], status: dict[str, str]) -> Path:
    """runs/multiverse/<experiment>/multiverse.json: the design and which run directory is which universe (paths
    relative to the runs folder, so the folder can move)."""
    target = folder(runs_root, p.name) / MANIFEST
    target.parent.mkdir(parents=True, exist_ok=True)
    chosen = p.slots[0].exp
    doc: dict[str, Any] = {
        "experiment": p.name,
        "file": p.file,
        "profile": p.profile,
        "replicates": p.replicates,
        "mode": "full" if p.full else "one-at-a-time",
        "assumptions": [a.model_dump(mode="json") | {"label": a.label} for a in chosen.assumptions],
        "universes": [
            {
                "id": s.universe.id,
                "changes": s.universe.changes,
                "overrides": list(s.universe.overrides),
                "units_hash": s.units_hash,
                "n_units": len(s.exp.conditions) * s.exp.replicates,
                "run": _rel(runs[s.universe.id], runs_root) if s.universe.id in runs else None,
                "status": status.get(s.universe.id, "pending"),
            }
            for s in p.slots
        ],
    }
    write_text(target, json.dumps(doc, indent=2, default=str) + "\n")
    return target


def load(manifest: Path) -> dict[str, Any]:
    """A multiverse manifest, checked (ConfigError naming the file when it does not read)."""
    try:
        doc = json.loads(manifest.read_text(encoding="utf-8"))
    except (OSError, ValueError) as e:
        raise ConfigError(f"cannot read the multiverse manifest: {e}", file=str(manifest)) from None
    if not isinstance(doc, dict) or not isinstance(doc.get("universes"), list):
        raise ConfigError("not a multiverse manifest (no universes)", file=str(manifest))
    return doc


def runs_root_of(manifest: Path) -> Path:
    """The runs folder a manifest's paths are relative to (runs/multiverse/<experiment>/multiverse.json)."""
    return manifest.parent.parent.parent
