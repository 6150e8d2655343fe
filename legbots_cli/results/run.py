"""The run reader: a read-only view of one run directory (manifest, resolved config, tables, blobs)."""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property
from pathlib import Path
from typing import Any

import pandas as pd

from legbots_cli.config.confine import confined
from legbots_cli.results.manifest import load_config, load_manifest, read_table


@dataclass
class RunData:
    """Read-only view of one run directory (runs/<experiment>/<run-id>/)."""

    path: Path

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

    def has_table(self, name: str) -> bool:
        return (self.path / f"{name}.parquet").is_file()

    def table(self, name: str) -> pd.DataFrame:
        """A run-level table (episodes, steps, learning, ...), rows ordered by unit index."""
        return read_table(self.path / f"{name}.parquet")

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
