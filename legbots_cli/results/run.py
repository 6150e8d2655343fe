"""The run reader: a read-only view of one run directory (manifest, resolved config, tables, blobs); also the
notebook API (`legbots_cli.load_run`)."""

from __future__ import annotations

from collections.abc import Iterator, Mapping
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path
from typing import Any, TypeVar

import pandas as pd
from pydantic import BaseModel, ValidationError

from legbots_cli.config.confine import confined
from legbots_cli.config.errors import ConfigError
from legbots_cli.results.manifest import load_config, load_manifest, read_table

P = TypeVar("P", bound=BaseModel)


@dataclass
class RunData:
    """Read-only view of one run directory (runs/<experiment>/<run-id>/); `path` may be a str or a Path."""

    path: Path

    def __post_init__(self) -> None:
        self.path = Path(self.path)

    @cached_property
    def manifest(self) -> dict[str, Any]:
        """manifest.json, checked (results/manifest.py): a corrupt one is a ConfigError naming it."""
        return load_manifest(self.path)

    @cached_property
    def config(self) -> dict[str, Any]:
        """The resolved experiment (as written to config.yaml)."""
        return load_config(self.path)

    @property
    def experiment(self) -> str:
        return str(self.manifest["experiment"])

    @property
    def run_id(self) -> str:
        return str(self.manifest["run_id"])

    def params(self, model: type[P], condition: int = 0) -> P:
        """One condition's resolved parameters (the first by default) validated into the task's typed Params, so a
        reporter reads each value, and its default, from the model and not by string. A run whose parameters do
        not validate (made by another version of the code) is a ConfigError naming its config.yaml."""
        resolved = self.config.get("resolved_params") or [self.config.get("params") or {}]
        try:
            return model.model_validate(resolved[condition])
        except (ValidationError, IndexError) as e:
            first = e.errors()[0] if isinstance(e, ValidationError) else {"loc": ("resolved_params",), "msg": str(e)}
            where = ".".join(str(x) for x in first["loc"])
            raise ConfigError(
                f"{where}: {first['msg']} (not {model.__name__}'s parameters: a run of another code version?)",
                file=str(self.path / "config.yaml"),
            ) from None

    def has_table(self, name: str) -> bool:
        return (self.path / f"{name}.parquet").is_file()

    def table(self, name: str) -> pd.DataFrame:
        """A run-level table (episodes, steps, learning, ...), rows ordered by unit index."""
        return read_table(self.path / f"{name}.parquet")

    @property
    def tables(self) -> Mapping[str, pd.DataFrame]:
        """Every run-level table by name (episodes, steps, ...), each read when first asked for."""
        return _Tables(self)

    def blob_path(self, unit_id: str, name: str) -> Path:
        """Path of a unit's binary artefact (e.g. a Q-table .npy)."""
        return confined(self.path / "units", f"{unit_id}/{name}", what="unit blob")

    def provenance(self) -> str:
        """One line naming the run: experiment/run-id, root seed, commit."""
        m = self.manifest
        return (
            f"run `{m['experiment']}/{m['run_id']}` (root seed {m['root_seed']}, "
            f"commit {str(m.get('git_commit') or 'unknown')[:10]}, {m.get('n_units')} units)"
        )


class _Tables(Mapping[str, pd.DataFrame]):
    """A run's tables as a read-on-demand mapping (a steps table is read only if it is asked for)."""

    def __init__(self, run: RunData) -> None:
        self._run = run
        self._read: dict[str, pd.DataFrame] = {}

    def _names(self) -> list[str]:
        return sorted(p.stem for p in self._run.path.glob("*.parquet"))

    def __getitem__(self, name: str) -> pd.DataFrame:
        if not self._run.has_table(name):
            raise KeyError(f"{name!r}: the run has no such table; it has {', '.join(self._names()) or 'none'}")
        if name not in self._read:
            self._read[name] = self._run.table(name)
        return self._read[name]

    def __iter__(self) -> Iterator[str]:
        return iter(self._names())

    def __len__(self) -> int:
        return len(self._names())


def load_run(path: str | Path) -> RunData:
    """A run directory for a notebook: `.tables` (name -> DataFrame), `.manifest`, `.config`; checked on opening
    (a missing or corrupt manifest or config is a ConfigError naming the file)."""
    run = RunData(Path(path))
    _ = run.manifest, run.config
    return run
