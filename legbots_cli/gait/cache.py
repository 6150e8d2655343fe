"""Content-addressed Parquet cache of gait transitions Sim(s, a) (thesis 003 Algorithm 1, line 8).

A transition is a pure function of (s, a, geometry, sim settings, faults), so results are keyed by a hash of
everything but (s, a) -- `cache_key(...)` -- and stored under `<cache_dir>/gait_transitions/<key>/` as Parquet
part files, one row per (s, a). Every write is a new part file made atomically (temp file + os.replace), so
processes sharing a key never overwrite each other; readers pick up parts they have not read yet. A change of
geometry or settings changes the key: a fresh, empty folder.

`fill_all` computes the whole feasible set cooperatively: the 729 start states are cut into chunks, a process
claims a chunk by creating its lock file exclusively, simulates it and writes it as a part; other processes
(units running in parallel) take other chunks, then wait for the chunks in flight.
"""

from __future__ import annotations

import hashlib
import json
import os
import tempfile
import time
from collections.abc import Callable
from dataclasses import asdict, dataclass, fields
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

CACHE_VERSION: int = 3  # bump when the meaning of a stored transition changes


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
    fell: bool  # trunk tipped over at the end of the move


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


def _write_atomic(df: pd.DataFrame, path: Path) -> None:
    """Write a Parquet file via a temp file in the same folder and os.replace."""
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=".", suffix=".tmp")
    os.close(fd)
    try:
        df.to_parquet(tmp, index=False)
        os.chmod(tmp, 0o644)
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)


def _frame(items: list[tuple[tuple[int, int], Transition]]) -> pd.DataFrame:
    items = sorted(items)
    return pd.DataFrame(
        [(s, a, *(getattr(t, c) for c in COLUMNS)) for (s, a), t in items], columns=["s", "a", *COLUMNS]
    )


class TransitionCache:
    """In-memory dict of (s, a) -> Transition backed by a folder of Parquet parts (None dir: memory only)."""

    def __init__(self, cache_dir: str | Path | None, key: str, flush_every: int = 1000) -> None:
        self.key = key
        self.folder = None if cache_dir is None else Path(cache_dir) / "gait_transitions" / key
        self.flush_every = flush_every
        self._data: dict[tuple[int, int], Transition] = {}
        self._pending: list[tuple[int, int]] = []
        self._read: set[str] = set()
        self._parts = 0
        self.simulated = 0  # pairs simulated by this process
        self.hits = 0
        self.reload()

    def reload(self) -> None:
        """Read the part files not read yet."""
        if self.folder is None or not self.folder.is_dir():
            return
        for f in sorted(self.folder.glob("*.parquet")):
            if f.name in self._read:
                continue
            self._read.add(f.name)
            df = pd.read_parquet(f)
            cols = [df[c].to_numpy() for c in ("s", "a", *COLUMNS)]
            for s, a, dx, dy, dz, tx, ty, tz, sn, fell in zip(*cols, strict=True):
                k = (int(s), int(a))
                if k not in self._data:
                    self._data[k] = Transition(
                        float(dx), float(dy), float(dz), float(tx), float(ty), float(tz), int(sn), bool(fell)
                    )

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
        self.reload()  # another process may have it by now
        t = self._data.get(k)
        if t is not None:
            self.hits += 1
            return t
        t = simulate(k[0], k[1])
        self._data[k] = t
        self.simulated += 1
        self._pending.append(k)
        if len(self._pending) >= self.flush_every:
            self.flush()
        return t

    def frame(self) -> pd.DataFrame:
        """All cached transitions as a table sorted by (s, a)."""
        return _frame(list(self._data.items()))

    def flush(self) -> None:
        """Write the transitions simulated since the last flush as a new part file."""
        pending, self._pending = self._pending, []
        if self.folder is None or not pending:
            return
        self._parts += 1
        name = f"lazy-{os.getpid()}-{time.monotonic_ns()}-{self._parts}.parquet"  # unique; content is what counts
        _write_atomic(_frame([(k, self._data[k]) for k in pending]), self.folder / name)
        self._read.add(name)

    def fill_all(
        self,
        feasible: Callable[[int], np.ndarray],
        simulate: Callable[[int, int], Transition],
        states_per_chunk: int = 9,
        poll_s: float = 0.5,
        stale_s: float = 900.0,
        on_pairs: Callable[[int], None] = lambda n: None,
    ) -> None:
        """Make every feasible pair cached, sharing the work with other processes on the same key."""
        if self.folder is None:
            for s in range(729):
                for a in feasible(s):
                    self.get(s, int(a), simulate)
            return
        self.folder.mkdir(parents=True, exist_ok=True)
        chunks = [range(i, min(i + states_per_chunk, 729)) for i in range(0, 729, states_per_chunk)]
        todo = list(range(len(chunks)))
        while todo:
            waiting = []
            for c in todo:
                part = self.folder / f"chunk-{c:03d}.parquet"
                if part.is_file():
                    continue
                lock = self.folder / f"chunk-{c:03d}.lock"
                try:
                    fd = os.open(lock, os.O_CREAT | os.O_EXCL | os.O_WRONLY)
                except FileExistsError:
                    try:
                        if time.time() - lock.stat().st_mtime > stale_s:  # its owner died: take it over
                            lock.unlink(missing_ok=True)
                    except FileNotFoundError:  # finished meanwhile
                        pass
                    waiting.append(c)
                    continue
                os.close(fd)
                try:
                    self.reload()
                    items = []
                    for s in chunks[c]:
                        for a in feasible(s):
                            k = (s, int(a))
                            t = self._data.get(k)
                            if t is None:
                                t = simulate(*k)
                                self._data[k] = t
                                self.simulated += 1
                            items.append((k, t))
                        on_pairs(len(feasible(s)))
                    _write_atomic(_frame(items), part)
                    self._read.add(part.name)
                finally:
                    lock.unlink(missing_ok=True)
            todo = waiting
            if todo:
                time.sleep(poll_s)
        self.reload()
