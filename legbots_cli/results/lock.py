"""The run lock: the live process writing a run directory holds an flock on its `.lock` file (pid + start time).

The kernel drops an flock when its holder dies however it dies (kill -9 included), so a stale `.lock` left by a
dead process is simply taken over by the next `run --resume`; while the holder lives, a second writer is refused
with a message naming it. POSIX hosts only (fcntl); on a network file system flock is only as good as its server.
"""

from __future__ import annotations

import datetime as dt
import json
import os
import socket
from pathlib import Path

from legbots_cli.config.errors import ConfigError

LOCK_NAME = ".lock"
_HELD: set[int] = set()  # lock file descriptors this process holds


def _drop_inherited_locks() -> None:
    """In a forked child (a pool worker): close the inherited lock descriptors, so that only the process that
    took a lock holds it (closing, unlike LOCK_UN, leaves the parent's lock in place)."""
    for fd in list(_HELD):
        try:
            os.close(fd)
        except OSError:
            pass
    _HELD.clear()


os.register_at_fork(after_in_child=_drop_inherited_locks)


class RunLock:
    """An exclusive, non-blocking lock on one run directory, held until `release()` or the process ends."""

    def __init__(self, run_dir: Path) -> None:
        self.run_dir = run_dir
        self.path = run_dir / LOCK_NAME
        self.fd: int | None = None

    def acquire(self) -> RunLock:
        """Take the lock or raise ConfigError naming the live process that holds it."""
        import fcntl

        fd = os.open(self.path, os.O_RDWR | os.O_CREAT, 0o644)
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            holder = _describe(fd)
            os.close(fd)
            raise ConfigError(
                f"the run is being written by {holder}; wait for it to end (or stop it), then resume",
                file=str(self.run_dir),
                field="--resume",
            ) from None
        info = {
            "pid": os.getpid(),
            "host": socket.gethostname(),
            "started_utc": dt.datetime.now(dt.UTC).strftime("%Y-%m-%dT%H:%M:%SZ"),
        }
        os.ftruncate(fd, 0)
        os.pwrite(fd, (json.dumps(info) + "\n").encode(), 0)
        self.fd = fd
        _HELD.add(fd)
        return self

    def release(self) -> None:
        """Let go of the lock (the file stays; it is only a name to lock)."""
        if self.fd is not None:
            _HELD.discard(self.fd)
            os.close(self.fd)
            self.fd = None

    def __enter__(self) -> RunLock:
        return self.acquire()

    def __exit__(self, *exc: object) -> None:
        self.release()


def _describe(fd: int) -> str:
    """`process 1234 on host (since 2026-...)` from the lock file, or a generic phrase if it cannot be read."""
    try:
        info = json.loads(os.pread(fd, 4096, 0).decode() or "{}")
        return f"process {int(info['pid'])} on {str(info['host'])[:64]} (since {str(info['started_utc'])[:20]})"
    except (OSError, ValueError, KeyError, TypeError):
        return "another live process"
