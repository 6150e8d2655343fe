"""The committed transition tables: whole feasible grids Sim(s, a) shipped in the package, verified before use.

Thesis 003 §5.5, Algorithm 1 line 8: a transition is a pure function of (s, a) and the transition key
(`gait/cache.cache_key`: CACHE_VERSION, the code version of a move; the geometry; the URDF's hash; the SimSettings;
the faults; the test-only physics perturbation). Filling one grid costs 45,927 PyBullet moves (about 26 CPU-min), so
the project commits each grid the paper profile needs as `tables/<key>.parquet` (float columns as simulated; the
content's SHA-256 and the key's parts in the Parquet metadata). A unit that would fill a grid instead recomputes a
stated seeded sample of it on this machine (VERIFY_STATES start states x VERIFY_PER_STATE actions = 300 moves) and
uses the table only when the sample agrees within the gait-physics study's own criterion (`gait/agreement.py`:
s' identical on >= 99 % of the pairs, |dx| 99th percentile <= 1 mm); the check runs once per cache folder and table
(`checked`: one process runs it, the others wait for its record). `python -m legbots_cli.gait.table --write` builds
the tables from complete cache folders, each verified the same way first (`tasks/gait_table.py`).
"""

from __future__ import annotations

import hashlib
import json
import os
import time
from collections.abc import Callable
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from legbots_cli.gait.agreement import CRITERION, compare, passes, sample_pairs
from legbots_cli.gait.cache import COLUMNS, Transition

TABLE_DIR: Path = Path(__file__).resolve().parent / "tables"  # package data (setup.py ships tables/*.parquet)
META_KEY: bytes = b"legbots.transition_table"  # Parquet schema metadata entry: key, parts, content hash
VERIFY_SEED: int = 32  # the sample's seed (issue 32); fixed, so every machine checks the same pairs
VERIFY_STATES: int = 50  # start states in the verification sample
VERIFY_PER_STATE: int = 6  # feasible actions per start state: 300 moves
DTYPES: dict[str, str] = {
    "s": "uint16",
    "a": "uint16",
    **{c: "float64" for c in COLUMNS if c not in ("s_next", "fell")},
    "s_next": "uint16",
    "fell": "bool",
}


@dataclass(frozen=True)
class TransitionTable:
    """One committed grid: every feasible (s, a) of one transition key, sorted by (s, a)."""

    key: str
    frame: pd.DataFrame  # columns s, a and gait/cache COLUMNS
    meta: dict[str, Any]  # key parts and provenance (what made it: commit, pybullet, date)
    sha256: str  # of the content (`content_sha`)


@dataclass(frozen=True)
class Check:
    """A committed table against the same pairs recomputed on this machine."""

    key: str
    table_sha256: str
    seed: int
    n_pairs: int
    n_start_states: int
    identical: float  # share of pairs equal in every column, bit for bit
    s_next_agree: float
    fell_agree: float
    dx_err_p99_mm: float
    dx_err_max_mm: float
    max_err_mm: float  # largest |difference| of dx, dy, dz, mm
    max_err_mrad: float  # largest |difference| of the roll, pitch, yaw changes, mrad
    passed: bool
    criterion: str
    cpu_s: float  # CPU time of the recomputed sample, s

    def record(self) -> dict[str, Any]:
        return asdict(self)


def table_path(key: str, folder: Path = TABLE_DIR) -> Path:
    return folder / f"{key}.parquet"


def canonical(frame: pd.DataFrame) -> pd.DataFrame:
    """The table's columns in order and stored types, rows sorted by (s, a)."""
    df = frame[list(DTYPES)].astype(DTYPES).sort_values(["s", "a"], kind="stable")
    return df.reset_index(drop=True)


def content_sha(frame: pd.DataFrame) -> str:
    """SHA-256 of the canonical table's column bytes (name, then values), independent of the file's encoding."""
    df = canonical(frame)
    h = hashlib.sha256()
    for c in DTYPES:
        h.update(c.encode())
        h.update(np.ascontiguousarray(df[c].to_numpy()).tobytes())
    return h.hexdigest()


def write_table(frame: pd.DataFrame, key: str, meta: dict[str, Any], folder: Path = TABLE_DIR) -> Path:
    """Write a grid as `<folder>/<key>.parquet` (zstd; its key, `meta` and content hash in the schema metadata)."""
    import pyarrow as pa
    import pyarrow.parquet as pq

    df = canonical(frame)
    info = {"key": key, "sha256": content_sha(df), "rows": len(df), **meta}
    t = pa.Table.from_pandas(df, preserve_index=False)
    t = t.replace_schema_metadata({**(t.schema.metadata or {}), META_KEY: json.dumps(info, sort_keys=True).encode()})
    folder.mkdir(parents=True, exist_ok=True)
    path = table_path(key, folder)
    tmp = path.with_suffix(".tmp")
    pq.write_table(t, tmp, compression="zstd", compression_level=19)
    os.replace(tmp, path)
    return path


def read_table(key: str, folder: Path = TABLE_DIR) -> TransitionTable | None:
    """The committed table of `key`, or None when there is none. A file whose content does not hash to the value
    it carries, or that names another key, is a ValueError (a damaged or misnamed table is never used)."""
    import pyarrow.parquet as pq

    path = table_path(key, folder)
    if not path.is_file():
        return None
    t = pq.read_table(path)
    info = json.loads((t.schema.metadata or {}).get(META_KEY, b"{}"))
    df = canonical(t.to_pandas())
    sha = content_sha(df)
    if info.get("key") != key or info.get("sha256") != sha:
        raise ValueError(f"{path}: transition table damaged or misnamed (key / SHA-256 do not match its content)")
    return TransitionTable(key, df, info, sha)


def frame_of(items: list[tuple[tuple[int, int], Transition]]) -> pd.DataFrame:
    """(s, a) -> Transition items as a table with columns s, a and COLUMNS."""
    rows = [(s, a, *(getattr(t, c) for c in COLUMNS)) for (s, a), t in sorted(items)]
    return pd.DataFrame(rows, columns=["s", "a", *COLUMNS])


def verify(
    table: TransitionTable,
    simulate: Callable[[int, int], Transition],
    seed: int | None = None,
    n_states: int | None = None,
    per_state: int | None = None,
) -> Check:
    """Recompute the seeded sample (default: VERIFY_SEED, VERIFY_STATES x VERIFY_PER_STATE) with `simulate` (this
    machine's Sim(s, a)) and judge the table's rows of the same pairs by the gait-physics study's criterion."""
    seed = VERIFY_SEED if seed is None else seed
    n_states = VERIFY_STATES if n_states is None else n_states
    per_state = VERIFY_PER_STATE if per_state is None else per_state
    pairs = sample_pairs(seed, n_states, per_state)
    t0 = time.process_time()
    got = frame_of([(p, simulate(*p)) for p in pairs])
    cpu = time.process_time() - t0
    idx = table.frame.set_index(["s", "a"])
    ref = idx.loc[pd.MultiIndex.from_tuples(pairs, names=["s", "a"])].reset_index()
    row = compare(ref, got)
    same = np.ones(len(pairs), dtype=bool)
    for c in COLUMNS:
        same &= ref[c].to_numpy().astype(float) == got[c].to_numpy().astype(float)
    lin = max(row[f"{c}_err_max_mm"] for c in ("dx", "dy", "dz"))
    ang = max(row[f"{c}_err_max_mrad"] for c in ("tx", "ty", "tz"))
    return Check(
        table.key,
        table.sha256,
        seed,
        len(pairs),
        len({s for s, _ in pairs}),
        float(same.mean()),
        row["s_next_agree"],
        row["fell_agree"],
        row["dx_err_p99_mm"],
        row["dx_err_max_mm"],
        float(lin),
        float(ang),
        passes(row),
        CRITERION,
        round(cpu, 3),
    )


def checked(
    folder: Path | None,
    table: TransitionTable,
    simulate: Callable[[int, int], Transition],
    poll_s: float = 0.2,
    stale_s: float = 900.0,
) -> Check:
    """`verify(table, simulate)` once per cache folder and table: the first process to ask claims a lock file,
    verifies and writes `table-check-<sha>.json`; the others wait for that record (a lock older than `stale_s`
    is taken over: its owner died). No folder: verified here."""
    if folder is None:
        return verify(table, simulate)
    folder.mkdir(parents=True, exist_ok=True)
    record, lock = folder / f"table-check-{table.sha256[:16]}.json", folder / f"table-check-{table.sha256[:16]}.lock"
    while True:
        if record.is_file():
            return Check(**json.loads(record.read_text(encoding="utf-8")))
        try:
            fd = os.open(lock, os.O_CREAT | os.O_EXCL | os.O_WRONLY)
        except FileExistsError:
            try:
                if time.time() - lock.stat().st_mtime > stale_s:
                    lock.unlink(missing_ok=True)
            except FileNotFoundError:
                pass
            time.sleep(poll_s)
            continue
        os.close(fd)
        try:
            check = verify(table, simulate)
            tmp = record.with_suffix(".tmp")
            tmp.write_text(json.dumps(check.record(), sort_keys=True), encoding="utf-8")
            os.replace(tmp, record)
            return check
        finally:
            lock.unlink(missing_ok=True)
