"""Atomic, durable file writes: a temporary name in the same folder, fsync'd, os.replace'd, then the folder fsync'd."""

from __future__ import annotations

import json
import os
import tempfile
from pathlib import Path
from typing import Any

import pandas as pd
import pyarrow as pa
import pyarrow.parquet as pq


def fsync_path(path: Path) -> None:
    """Flush a file's (or a folder's) data and metadata to the disk (os.fsync on a read-only descriptor)."""
    fd = os.open(path, os.O_RDONLY)
    try:
        os.fsync(fd)
    finally:
        os.close(fd)


def fsync_dir(folder: Path) -> None:
    """Flush a folder's entries (a rename into it, a new file) to the disk; a no-op where folders cannot be opened
    (Windows)."""
    if os.name == "posix":
        fsync_path(folder)


def _replace(tmp: str | Path, path: Path) -> None:
    """Move a complete, fsync'd temp file into place and make the new name durable: fsync the file, os.replace,
    fsync the folder (in this order: after a power cut the name shows the old file or the whole new one)."""
    fsync_path(Path(tmp))
    os.replace(tmp, path)
    fsync_dir(path.parent)


def write_bytes(path: Path, data: bytes) -> None:
    """Write bytes so that readers (and the disk after a power cut) see either the old file or the whole new one."""
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data)
        _replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def write_text(path: Path, text: str) -> None:
    write_bytes(path, text.encode("utf-8"))


def write_json(path: Path, obj: Any) -> None:
    write_text(path, json.dumps(obj, indent=2, sort_keys=True, default=str) + "\n")


def write_parquet(path: Path, df: pd.DataFrame) -> None:
    """Write a frame to Parquet atomically and durably (a killed writer leaves only a hidden temp file); the schema
    metadata carries each column's data-dictionary entry (results/schema.py)."""
    from legbots_cli.results.schema import parquet_metadata

    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    os.close(fd)
    try:
        table = pa.Table.from_pandas(df.reset_index(drop=True), preserve_index=False)
        table = table.replace_schema_metadata(
            {**(table.schema.metadata or {}), **parquet_metadata([str(c) for c in df.columns])}
        )
        pq.write_table(table, tmp)
        _replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def replace_dir(tmp: Path, final: Path) -> None:
    """Rename a complete folder (its files already written durably) into place and fsync its parent, so the
    folder's new name survives a power cut."""
    fsync_dir(tmp)
    os.replace(tmp, final)
    fsync_dir(final.parent)
