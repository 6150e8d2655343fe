"""Checked reading of a run directory's files: manifest.json, config.yaml and Parquet tables, each refused in one line.

Everything `report`, `compare` and `--resume` read from a run directory goes through here, so a corrupt, truncated,
empty or hand-edited file ends in a ConfigError (exit 2) naming the file and what is wrong, never in a traceback,
and the names a manifest carries (experiment, run id, unit ids, tables) are plain names (config/confine.py) before
anything turns them into paths.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any, Literal

import pandas as pd
from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator

from legbots_cli.config import strict_yaml
from legbots_cli.config.confine import is_safe_name
from legbots_cli.config.errors import ConfigError

MAX_MANIFEST_BYTES = 64_000_000  # bytes; a 10,000-unit manifest is about 5 MB
STATUSES = ("running", "complete", "failed", "interrupted")


def _plain(v: str) -> str:
    if not is_safe_name(v):
        raise ValueError("must be a plain name (letters, digits, _ . -; no '/' or '..')")
    return v


class _UnitEntry(BaseModel):
    model_config = ConfigDict(extra="allow")
    unit_id: str
    index: int = Field(ge=0, strict=True)
    status: str

    check_id = field_validator("unit_id")(_plain)


class _Invocation(BaseModel):
    model_config = ConfigDict(extra="allow")
    profile: Literal["paper", "quick"] = "paper"
    overrides: list[str] = Field(default_factory=list)
    seed: int | None = Field(default=None, strict=True)
    replicates: int | None = Field(default=None, strict=True)


class _Manifest(BaseModel):
    """The fields of manifest.json that legbots reads back (the rest is provenance, kept as written)."""

    model_config = ConfigDict(extra="allow")
    experiment: str
    run_id: str
    status: Literal["running", "complete", "failed", "interrupted"]
    task: str
    root_seed: int = Field(strict=True)
    n_units: int = Field(ge=0, strict=True)
    units: list[_UnitEntry]
    invocation: _Invocation = Field(default_factory=_Invocation)
    tables: list[str] = Field(default_factory=list)

    check_names = field_validator("experiment", "run_id")(_plain)

    @field_validator("tables")
    @classmethod
    def _table_names(cls, v: list[str]) -> list[str]:
        for t in v:
            _plain(t)
        return v


def load_manifest(run_dir: Path) -> dict[str, Any]:
    """A run's manifest.json, checked; ConfigError naming the file (and line or field) for anything wrong."""
    path = run_dir / "manifest.json"
    if not path.is_file():
        raise ConfigError("not a run directory (no manifest.json)", file=str(run_dir))
    try:
        size = path.stat().st_size
        if size > MAX_MANIFEST_BYTES:
            raise ConfigError(f"file is {size} bytes, over the {MAX_MANIFEST_BYTES}-byte limit", file=str(path))
        raw = path.read_bytes()
    except OSError as e:
        raise ConfigError(f"cannot read: {e.strerror}", file=str(path)) from None
    if not raw.strip():
        raise ConfigError("empty file (the run was killed while creating it?)", file=str(path))
    try:
        data = json.loads(raw.decode("utf-8"))
    except UnicodeDecodeError:
        raise ConfigError("not UTF-8 text (corrupt)", file=str(path)) from None
    except json.JSONDecodeError as e:
        raise ConfigError(
            f"not valid JSON ({e.msg}, column {e.colno}; truncated or edited?)", file=str(path), line=e.lineno
        ) from None
    except RecursionError:
        raise ConfigError("not a manifest (nested too deeply)", file=str(path)) from None
    if not isinstance(data, dict):
        raise ConfigError(f"not a manifest (a JSON {type(data).__name__}, not an object)", file=str(path))
    try:
        _Manifest.model_validate(data)
    except ValidationError as e:
        first = e.errors()[0]
        field = ".".join(str(x) for x in first["loc"]) or None
        raise ConfigError(first["msg"].removeprefix("Value error, "), file=str(path), field=field) from None
    if data["n_units"] != len(data["units"]):
        raise ConfigError(
            f"n_units is {data['n_units']} but {len(data['units'])} units are listed", file=str(path), field="n_units"
        )
    return data


def load_config(run_dir: Path) -> dict[str, Any]:
    """A run's resolved config.yaml (strict YAML), checked to be a mapping whose grid is a mapping."""
    path = run_dir / "config.yaml"
    if not path.is_file():
        raise ConfigError("run directory has no config.yaml", file=str(run_dir))
    _, data = strict_yaml.parse(path, strict_yaml.read_text(path, MAX_MANIFEST_BYTES))
    if not isinstance(data, dict) or not isinstance(data.get("grid", {}), dict) or "task" not in data:
        raise ConfigError("not a resolved experiment (a mapping with task and grid)", file=str(path))
    return data


def read_table(path: Path) -> pd.DataFrame:
    """A Parquet table; a truncated or corrupt file is a ConfigError naming it."""
    try:
        return pd.read_parquet(path)
    except FileNotFoundError:
        raise ConfigError("no such table", file=str(path)) from None
    except (OSError, ValueError):  # pyarrow.ArrowInvalid is a ValueError; ArrowIOError an OSError
        raise ConfigError("not a readable Parquet file (truncated or corrupt)", file=str(path)) from None
