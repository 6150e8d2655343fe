"""Content-addressed Parquet cache of gait transitions Sim(s, a) (thesis 003 Algorithm 1, line 8).

A transition is a pure function of (s, a, geometry, sim settings, faults), so results are keyed by a hash of
everything but (s, a) -- `cache_key(...)` -- and stored under `<cache_dir>/gait_transitions/<key>/` as Parquet
part files, one row per (s, a). Every write is a new part file made atomically (temp file + os.replace), so
processes sharing a key never overwrite each other; readers pick up parts they have not read yet. A change of
geometry or settings changes the key: a fresh, empty folder.

Lazy filling is shared too: a process that misses (s, a) claims the pair (an exclusive `pairs/<s>-<a>.claim`
file naming its host and pid), simulates it and publishes it at once as `pairs/<s>-<a>.bin` (8 float64, written
atomically) before it drops the claim; a process that finds the pair claimed waits for the published result (or
takes the claim over if its owner died). So units running at the same time never simulate a pair twice, and since
a transition is a pure function of (s, a) and the key (a fresh world state per start state, restored per move;
tested), what a unit reads does not depend on which process simulated it or in what order. `flush` moves the
published pairs into a Parquet part and removes their .bin files (claim first, then read the parts, then the .bin:
a pair is always found in one of them).

`fill_all` computes the whole feasible set cooperatively: the 729 start states are cut into chunks, a process
claims a chunk by creating its lock file exclusively, simulates it and writes it as a part; other processes
(units running in parallel) take other chunks, then wait for the chunks in flight.
"""

from __future__ import annotations

import hashlib
import json
import os
import socket
import tempfile
import time
from collections.abc import Callable
from dataclasses import asdict, dataclass, fields
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from legbots_cli.sim.perturbation import perturbation_m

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
CLAIM_POLL_S: float = 0.002  # how often a process waiting for a claimed pair looks for its result, s
CLAIM_STALE_S: float = 600.0  # a claim this old from another host is taken over, s
STATES_PER_CHUNK: int = 9  # start states per chunk of a whole-feasible-set fill (81 chunks)


def _n_chunks(states_per_chunk: int) -> int:
    return -(-729 // states_per_chunk)


def _pack(t: Transition) -> bytes:
    return np.array([getattr(t, c) for c in COLUMNS], dtype=np.float64).tobytes()


def _unpack(b: bytes) -> Transition:
    v = np.frombuffer(b, dtype=np.float64)
    return Transition(
        float(v[0]), float(v[1]), float(v[2]), float(v[3]), float(v[4]), float(v[5]), int(v[6]), bool(v[7])
    )


def _owner_dead(claim: Path) -> bool:
    """Whether a claim file's owner is gone: a dead pid on this host, or an old claim from another host."""
    try:
        text = claim.read_text(encoding="utf-8")
        age = time.time() - claim.stat().st_mtime
    except (FileNotFoundError, UnicodeDecodeError):
        return False  # released meanwhile (or half-written this instant): look again
    hostname, _, pid = text.partition(" ")
    if hostname != socket.gethostname() or not pid.strip().isdigit():
        return age > CLAIM_STALE_S
    try:
        os.kill(int(pid), 0)
    except ProcessLookupError:
        return True
    except PermissionError:
        return False
    return False


def cache_key(**parts: Any) -> str:
    """Stable hex digest of the JSON of `parts` (sorted keys), e.g. geometry dict, settings, faults."""
    d = perturbation_m()  # a perturbed world's transitions are other transitions: never mixed with unperturbed ones
    extra = {"physics_perturbation_m": d} if d else {}
    blob = json.dumps({"version": CACHE_VERSION, **parts, **extra}, sort_keys=True, default=_jsonable)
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


def _write_bytes_atomic(data: bytes, path: Path) -> None:
    """Write bytes via a temp file in the same folder and os.replace (readers see all or nothing)."""
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=".", suffix=".tmp")
    try:
        os.write(fd, data)
    finally:
        os.close(fd)
    os.replace(tmp, path)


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
            self.absorb(pd.read_parquet(f))

    def absorb(self, df: pd.DataFrame) -> None:
        """Hold the transitions of a table with columns s, a and COLUMNS (a part file, or the committed table of
        gait/table.py) in memory; pairs already held keep theirs. Nothing is written to the folder."""
        cols = [df[c].to_numpy() for c in ("s", "a", *COLUMNS)]
        for s, a, dx, dy, dz, tx, ty, tz, sn, fell in zip(*cols, strict=True):
            k = (int(s), int(a))
            if k not in self._data:
                self._data[k] = Transition(
                    float(dx), float(dy), float(dz), float(tx), float(ty), float(tz), int(sn), bool(fell)
                )

    def filled(self, states_per_chunk: int = STATES_PER_CHUNK) -> bool:
        """Whether a whole-feasible-set fill (`fill_all`) has written every chunk of this key's folder."""
        if self.folder is None:
            return False
        return all((self.folder / f"chunk-{c:03d}.parquet").is_file() for c in range(_n_chunks(states_per_chunk)))

    def __len__(self) -> int:
        return len(self._data)

    def __contains__(self, sa: tuple[int, int]) -> bool:
        return sa in self._data

    def get(self, s: int, a: int, simulate: Callable[[int, int], Transition]) -> Transition:
        """The cached transition of (s, a); on a miss read another process's result, or claim and simulate it."""
        k = (int(s), int(a))
        t = self._data.get(k)
        if t is not None:
            self.hits += 1
            return t
        if self.folder is None:
            t = simulate(*k)
            self._data[k] = t
            self.simulated += 1
            return t
        pairs = self.folder / "pairs"
        result, claim = pairs / f"{k[0]}-{k[1]}.bin", pairs / f"{k[0]}-{k[1]}.claim"
        while True:
            t = self._published(k, result)
            if t is not None:
                return t
            pairs.mkdir(parents=True, exist_ok=True)
            try:
                fd = os.open(claim, os.O_CREAT | os.O_EXCL | os.O_WRONLY, 0o644)
            except FileExistsError:  # another process simulates it now: wait for its result
                while claim.exists() and not result.exists():
                    if _owner_dead(claim):
                        claim.unlink(missing_ok=True)
                        break
                    time.sleep(CLAIM_POLL_S)
                continue
            try:
                os.write(fd, f"{socket.gethostname()} {os.getpid()}".encode())
                os.close(fd)
                t = self._published(k, result)  # published (or flushed into a part) before we claimed
                if t is not None:
                    return t
                t = simulate(*k)
                self._data[k] = t
                self.simulated += 1
                self._pending.append(k)
                _write_bytes_atomic(_pack(t), result)
            finally:
                claim.unlink(missing_ok=True)
            if len(self._pending) >= self.flush_every:
                self.flush()
            return t

    def _published(self, k: tuple[int, int], result: Path) -> Transition | None:
        """(s, a) as another process published it (a .bin file, else a part file), remembered; None if absent."""
        t = None
        try:
            t = _unpack(result.read_bytes())
        except FileNotFoundError:
            self.reload()
            t = self._data.get(k)
            if t is None:
                return None
        self._data[k] = t
        self.hits += 1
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
        for s, a in pending:  # now in a part: their published copies go
            (self.folder / "pairs" / f"{s}-{a}.bin").unlink(missing_ok=True)

    def fill_all(
        self,
        feasible: Callable[[int], np.ndarray],
        simulate: Callable[[int, int], Transition],
        states_per_chunk: int = STATES_PER_CHUNK,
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
