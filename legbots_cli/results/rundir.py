"""A run directory: runs/<experiment>/<run-id>/ with manifest.json, config.yaml, per-unit folders and merged tables."""

from __future__ import annotations

import datetime as dt
import hashlib
import json
import os
import shutil
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
import yaml

from legbots_cli.config.confine import confined
from legbots_cli.config.errors import ConfigError
from legbots_cli.contracts import Unit, UnitOutput
from legbots_cli.results.atomic import fsync_dir, replace_dir, write_bytes, write_json, write_parquet, write_text
from legbots_cli.results.manifest import load_manifest, read_table

UNIT_DONE = "unit.json"  # written last inside a unit folder; its presence means the unit is complete
RESERVE = ".reserve"  # space set aside in a run folder to record a full disk in the manifest


def _sha256(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


def identity_columns(unit: Unit, renames: Mapping[str, str] | None = None) -> dict[str, Any]:
    """The columns naming a unit, in table order: unit_index, unit_id, experiment, replicate, seed (uint64), then
    its condition knobs (grid values; non-scalars as text), each under `renames.get(knob, knob)`."""
    cols: dict[str, Any] = {
        "unit_index": unit.index,
        "unit_id": unit.unit_id,
        "experiment": unit.experiment,
        "replicate": unit.replicate,
        "seed": np.uint64(unit.seed),
    }
    for key, value in unit.condition.items():
        name = (renames or {}).get(str(key), str(key))
        cols.setdefault(name, value if np.isscalar(value) else str(value))
    return cols


def with_identity(df: pd.DataFrame, ids: Mapping[str, Any]) -> pd.DataFrame:
    """`df` with the identity columns in front; a column the task already wrote keeps the task's values."""
    df = df.copy()
    at = 0
    for name, value in ids.items():
        if name in df.columns:
            continue
        if isinstance(value, np.uint64):
            df.insert(at, name, np.full(len(df), value, dtype=np.uint64))
        else:
            df.insert(at, name, [value] * len(df))
        at += 1
    return df


class _NoAliasDumper(yaml.SafeDumper):
    """SafeDumper that writes repeated values out instead of as &anchors (the strict reader refuses aliases)."""

    def ignore_aliases(self, data: Any) -> bool:
        return True


def utc_now() -> str:
    return dt.datetime.now(dt.UTC).strftime("%Y-%m-%dT%H:%M:%SZ")


def new_run_id(config_hash: str) -> str:
    """Sortable run id: UTC time plus a short config hash."""
    return dt.datetime.now(dt.UTC).strftime("%Y%m%d-%H%M%S") + f"-{config_hash[:6]}"


def check_writable(out: Path) -> None:
    """Fail early (ConfigError, exit 2) if the output folder cannot be created or written."""
    if out.exists() and not out.is_dir():
        raise ConfigError("output folder is a file", file=str(out), field="--out")
    try:
        out.mkdir(parents=True, exist_ok=True)
        probe = out / f".probe-{os.getpid()}"
        probe.write_bytes(b"")
        probe.unlink()
    except OSError as e:
        raise ConfigError(f"output folder is not writable: {e.strerror}", file=str(out), field="--out") from None


class RunDir:
    """Writer side of a run directory; the main process owns the manifest."""

    def __init__(self, path: Path) -> None:
        self.path = path
        self.units_dir = path / "units"

    @staticmethod
    def allocate(parent: Path, run_id: str, tries: int = 1000) -> Path:
        """Create a new, empty run directory `parent/run_id` atomically (mkdir); if that id is taken (two identical
        runs started in the same second), `run_id-2`, `run_id-3`, ... The returned folder belongs to the caller."""
        confined(parent, run_id, field="run id")
        parent.mkdir(parents=True, exist_ok=True)
        for n in range(1, tries + 1):
            path = parent / (run_id if n == 1 else f"{run_id}-{n}")
            try:
                path.mkdir()
                return path
            except FileExistsError:
                continue
        raise ConfigError(f"{tries} run directories named {run_id}* already exist", file=str(parent))

    @classmethod
    def create(cls, path: Path, manifest: dict[str, Any], resolved: dict[str, Any], source_text: str) -> RunDir:
        """Fill a folder made by `allocate` (or make it) with config.yaml, experiment.yaml and the manifest."""
        path.mkdir(parents=True, exist_ok=True)
        rd = cls(path)
        rd.units_dir.mkdir()
        write_text(path / "config.yaml", yaml.dump(resolved, Dumper=_NoAliasDumper, sort_keys=False))
        write_text(path / "experiment.yaml", source_text)
        rd.write_manifest(manifest)  # fsyncs the run folder (its files and units/)
        fsync_dir(path.parent)  # ... and the run folder's own name
        return rd

    def read_manifest(self) -> dict[str, Any]:
        """The manifest, checked (results/manifest.py)."""
        return load_manifest(self.path)

    def write_manifest(self, manifest: dict[str, Any]) -> None:
        write_json(self.path / "manifest.json", manifest)

    def unit_dir(self, unit_id: str) -> Path:
        return self.units_dir / unit_id

    def is_done(self, unit_id: str) -> bool:
        return (self.unit_dir(unit_id) / UNIT_DONE).is_file()

    def write_unit(
        self, unit: Unit, out: UnitOutput, meta: dict[str, Any], renames: Mapping[str, str] | None = None
    ) -> None:
        """Write a unit's tables (identity columns added here, once for every task) and blobs into a temp folder,
        then rename it into place; `unit.json` (written last) holds each file's SHA-256, so that a resume can tell
        a unit whose files no longer read back (`damage`). A write that fails (a full disk) removes its temp folder
        and raises. `renames`: the task's CONDITION_COLUMNS (grid knob -> column name)."""
        ids = identity_columns(unit, renames)
        final = self.unit_dir(unit.unit_id)
        tmp = self.units_dir / f".tmp-{unit.unit_id}-{os.getpid()}"
        if tmp.exists():
            shutil.rmtree(tmp)
        tmp.mkdir()
        try:
            files: dict[str, str] = {}
            for name, df in sorted(out.tables.items()):
                df = with_identity(df, ids)
                if (
                    "seed" in df.columns
                ):  # the unit's seed, whoever wrote it: uint64 (int64/uint64 frames merge as float)
                    df["seed"] = np.full(len(df), np.uint64(unit.seed), dtype=np.uint64)
                write_parquet(tmp / f"{name}.parquet", df)
                files[f"{name}.parquet"] = _sha256((tmp / f"{name}.parquet").read_bytes())
            for name, data in sorted(out.blobs.items()):
                write_bytes(tmp / name, data)
                files[name] = _sha256(data)
            write_json(tmp / UNIT_DONE, {**meta, "files": files})
            if final.exists():  # a stale incomplete folder from a killed run
                shutil.rmtree(final)
            replace_dir(tmp, final)  # every file in it fsync'd; the folder's entries, then its new name
        except BaseException:
            shutil.rmtree(tmp, ignore_errors=True)
            raise

    def damage(self, unit_id: str) -> str | None:
        """Why a complete unit's files do not read back (None: they do): unit.json unreadable, a file missing,
        or its bytes not the ones written (SHA-256 in unit.json). A unit written before the hashes were recorded
        is checked by reading each table back and counting its rows."""
        d = self.unit_dir(unit_id)
        try:
            meta = json.loads((d / UNIT_DONE).read_text(encoding="utf-8"))
            if not isinstance(meta, dict):
                raise ValueError
        except (OSError, ValueError):
            return f"{UNIT_DONE} does not read back"
        files = meta.get("files")
        if isinstance(files, dict):
            for name, digest in files.items():
                try:
                    data = (d / str(name)).read_bytes()
                except OSError:
                    return f"{name} is missing"
                if _sha256(data) != digest:
                    return f"{name} is not the file written (truncated or corrupt)"
            return None
        for name, rows in (meta.get("rows") or {}).items():
            try:
                n = len(read_table(d / f"{name}.parquet"))
            except ConfigError:
                return f"{name}.parquet does not read back (missing, truncated or corrupt)"
            if n != rows:
                return f"{name}.parquet has {n} rows, not {rows}"
        return None

    def repair(self, unit_ids: list[str]) -> dict[str, str]:
        """Remove the folders of complete units whose files do not read back (they run again); unit -> why."""
        bad = {}
        for uid in unit_ids:
            if self.is_done(uid):
                why = self.damage(uid)
                if why is not None:
                    shutil.rmtree(self.unit_dir(uid), ignore_errors=True)
                    bad[uid] = why
        return bad

    def clean_temp(self) -> list[Path]:
        """Remove what killed writers left behind: unit temp folders (.tmp-*) and atomic-write temp files
        (.<name>.<random>.tmp) in the run and units folders; the paths removed."""
        gone = []
        for p in [*self.units_dir.glob(".tmp-*"), *self.path.glob(".*.tmp"), *self.units_dir.glob(".*.tmp")]:
            if p.is_dir() and not p.is_symlink():
                shutil.rmtree(p, ignore_errors=True)
            else:
                p.unlink(missing_ok=True)
            gone.append(p)
        return gone

    def unit_bytes(self, unit_id: str) -> tuple[int, int]:
        """Bytes a unit's folder takes on disk (its files' blocks, or sizes if larger): all of it, its tables."""
        sizes = {f: max(f.stat().st_size, f.stat().st_blocks * 512) for f in self.unit_dir(unit_id).iterdir()}
        return sum(sizes.values()), sum(n for f, n in sizes.items() if f.suffix == ".parquet")

    def reserve(self, nbytes: int) -> None:
        """Set aside `nbytes` in the run folder (RESERVE), so that a full disk still leaves room to mark the
        manifest failed (`release_reserve` first). OSError if the disk has not that much."""
        write_bytes(self.path / RESERVE, b"\0" * nbytes)

    def release_reserve(self) -> None:
        (self.path / RESERVE).unlink(missing_ok=True)

    def merge_tables(self, unit_ids_in_order: list[str]) -> list[str]:
        """Concatenate every unit's tables, in unit order, into run-level Parquet files."""
        names: set[str] = set()
        for uid in unit_ids_in_order:
            names.update(p.stem for p in self.unit_dir(uid).glob("*.parquet"))
        for name in sorted(names):
            frames = [
                read_table(self.unit_dir(uid) / f"{name}.parquet")
                for uid in unit_ids_in_order
                if (self.unit_dir(uid) / f"{name}.parquet").is_file()
            ]
            frames = [f for f in frames if len(f)]
            df = pd.concat(frames, ignore_index=True) if frames else pd.DataFrame()
            write_parquet(self.path / f"{name}.parquet", df)
        return sorted(names)


def find_runs(root: Path, experiment: str | None = None, complete_only: bool = True) -> list[Path]:
    """Run directories under `root` (runs/), oldest first."""
    if not root.is_dir():
        return []
    exps = [root / experiment] if experiment else sorted(p for p in root.iterdir() if p.is_dir())
    out = []
    for e in exps:
        for r in sorted(e.glob("*/manifest.json")):
            if complete_only:
                try:
                    if load_manifest(r.parent).get("status") != "complete":
                        continue
                except ConfigError:  # a corrupt run directory is not anyone's latest run
                    continue
            out.append(r.parent)
    return out


def latest_runs(root: Path) -> list[Path]:
    """The newest complete run of each experiment under `root` (runs made under the test-only physics perturbation
    are no experiment's latest run: they are read as the perturbed twin of one, report/stability.py)."""
    by_exp: dict[str, Path] = {}
    for r in find_runs(root):
        if load_manifest(r).get("physics_perturbation_m"):
            continue
        by_exp[r.parent.name] = r  # find_runs is sorted oldest first
    return [by_exp[k] for k in sorted(by_exp)]
