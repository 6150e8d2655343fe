"""Content-addressed Parquet cache of gait transitions Sim(s, a) (thesis 003 Algorithm 1, line 8).

A transition is a pure function of (s, a, geometry, sim settings, faults), so results are keyed by a hash of
everything but (s, a) -- `cache_key(...)` -- and stored one file per key, `<cache_dir>/gait_transitions/<key>.parquet`,
with one row per (s, a). Writes are atomic (temp file + os.replace) and merge with whatever another process
wrote meanwhile, so units running in parallel share their simulations; a pair is never simulated twice by one
process and, after a flush, by none. A change of geometry or settings changes the key: a fresh cache file.
"""

from __future__ import annotations

import hashlib
import json
import os
import tempfile
from collections.abc import Callable
from dataclasses import asdict, dataclass, fields
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

CACHE_VERSION: int = 1  # bump when the meaning of a stored transition changes


@dataclass(frozen=True)
class Transition:
    """Trunk motion over one action (start-heading frame) and the leg configuration reached."""

    dx_m: float
    dy_m: float
    dz_m: float
    tx_rad: float  # roll change
    ty_rad: float  # pitch change
    tz_rad: float  # yaw change
    s_next: int  # state index reached (differs from a when a leg cannot follow)
    fell: bool  # trunk upside down or belly on the ground at the end of the move


COLUMNS: tuple[str, ...] = tuple(f.name for f in fields(Transition))


def cache_key(**parts: Any) -> str:
    """Stable hex digest of the JSON of `parts` (sorted keys), e.g. geometry dict, settings, faults."""
    blob = json.dumps({"version": CACHE_VERSION, **parts}, sort_keys=True, default=_jsonable)
    return hashlib.sha256(blob.encode()).hexdigest()[:24]


def _jsonable(o: Any) -> Any:
    if isinstance(o, np.ndarray):
        return o.tolist()
    if isinstance(o, (np.integer, np.floating)):
        return o.item()
    if hasattr(o, "model_dump"):
        return o.model_dump()
    if hasattr(o, "__dataclass_fields__"):
        return asdict(o)
    raise TypeError(f"cannot hash {type(o).__name__}")


class TransitionCache:
    """In-memory dict of (s, a) -> Transition backed by one Parquet file per key (None dir: memory only)."""

    def __init__(self, cache_dir: str | Path | None, key: str, flush_every: int = 2000) -> None:
        self.key = key
        self.path = None if cache_dir is None else Path(cache_dir) / "gait_transitions" / f"{key}.parquet"
        self.flush_every = flush_every
        self._data: dict[tuple[int, int], Transition] = {}
        self._new = 0
        self.simulated = 0  # pairs simulated by this process
        self.hits = 0
        self.reload()

    def reload(self) -> None:
        """Merge what is on disk into memory."""
        if self.path is None or not self.path.is_file():
            return
        df = pd.read_parquet(self.path)
        for row in df.itertuples(index=False):
            k = (int(row.s), int(row.a))
            if k not in self._data:
                self._data[k] = Transition(float(row.dx_m), float(row.dy_m), float(row.dz_m), float(row.tx_rad),
                                           float(row.ty_rad), float(row.tz_rad), int(row.s_next), bool(row.fell))

    def __len__(self) -> int:
        return len(self._data)

    def __contains__(self, sa: tuple[int, int]) -> bool:
        return sa in self._data

    def get(self, s: int, a: int, simulate: Callable[[int, int], Transition]) -> Transition:
        """The cached transition of (s, a), simulating (and remembering) it on a miss."""
        k = (int(s), int(a))
        t = self._data.get(k)
        if t is not None:
            self.hits += 1
            return t
        t = simulate(k[0], k[1])
        self._data[k] = t
        self.simulated += 1
        self._new += 1
        if self._new >= self.flush_every:
            self.flush()
        return t

    def frame(self) -> pd.DataFrame:
        """All cached transitions as a table sorted by (s, a)."""
        keys = sorted(self._data)
        rows = [(s, a, *(getattr(self._data[(s, a)], c) for c in COLUMNS)) for s, a in keys]
        return pd.DataFrame(rows, columns=["s", "a", *COLUMNS])

    def flush(self) -> None:
        """Merge with the file on disk and replace it atomically."""
        self._new = 0
        if self.path is None:
            return
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self.reload()  # keep what other processes added
        df = self.frame()
        fd, tmp = tempfile.mkstemp(dir=self.path.parent, prefix=f".{self.key}.", suffix=".tmp")
        os.close(fd)
        try:
            df.to_parquet(tmp, index=False)
            os.replace(tmp, self.path)
        finally:
            if os.path.exists(tmp):
                os.unlink(tmp)
