"""Faults of the output, not of a unit: a full disk or a folder that cannot be written, told in one line."""

from __future__ import annotations

import errno
import shutil
from pathlib import Path
from typing import Any

# the disk is full (space, quota, file size), or the folder cannot be written
DISK_FULL = frozenset({errno.ENOSPC, errno.EDQUOT, errno.EFBIG})
UNWRITABLE = frozenset({errno.EROFS, errno.EACCES, errno.EPERM})
RESERVE_MIN_BYTES: int = 64 * 1024  # space a run folder sets aside to mark its manifest failed on a full disk


class RunFailed(Exception):
    """A run stopped as a whole (disk full, output unwritable, a unit's tables unreadable at merge): one line,
    exit 3; its manifest says failed when it could be written, and `legbots run --resume` completes it."""


def is_output_error(e: BaseException) -> bool:
    """An OSError of the output: a full disk or an unwritable folder."""
    return isinstance(e, OSError) and e.errno in DISK_FULL | UNWRITABLE


def output_error(rec: dict[str, Any]) -> OSError:
    """The OSError a worker's `kind: output` record describes (execution/worker.py)."""
    return OSError(int(rec["errno"]), str(rec.get("strerror") or ""), str(rec.get("filename") or "") or None)


def human_bytes(n: float) -> str:
    """1536 -> '1.5 kB' (powers of 1024)."""
    for unit in ("bytes", "kB", "MB", "GB"):
        if n < 1024 or unit == "GB":
            return f"{n:.0f} {unit}" if unit == "bytes" else f"{n:.1f} {unit}"
        n /= 1024
    return f"{n:.1f} TB"  # pragma: no cover


def free_bytes(folder: Path) -> int | None:
    """Free space on the file system of `folder` (or its nearest existing parent), bytes."""
    for p in (folder, *folder.parents):
        if p.exists():
            try:
                return shutil.disk_usage(p).free
            except OSError:
                return None
    return None


def output_message(e: OSError, folder: Path, resume: Path | None, needed: int | None = None) -> str:
    """One line: what happened to which folder, the free space the rest of the run needs, how to go on."""
    go_on = f"then resume: legbots run --resume {resume}" if resume is not None else "then run it again"
    if e.errno in DISK_FULL:
        free = free_bytes(folder)
        have = f"{human_bytes(free)} free" if free is not None else "free space unknown"
        if needed is not None:
            want = f"the rest of the run needs about {human_bytes(needed)}"
        else:
            want = "the size of a unit is not known yet (none finished): free more than one unit needs"
        return f"no space left on device for {folder} ({have}; {want}); free space, {go_on}"
    where = f" ({e.filename})" if e.filename else ""
    return f"cannot write to {folder}: {e.strerror or e}{where}; make it writable, {go_on}"


def reserve_bytes(manifest_bytes: int) -> int:
    """The space a run sets aside to write its failed manifest on a full disk: twice the manifest, 64 kB at least."""
    return max(RESERVE_MIN_BYTES, 2 * manifest_bytes + 16 * 1024)
