"""A worker's memory: its resident set (RSS) now and at peak, and the cap that fails a unit cleanly (--max-memory).

The cap is on the worker's RSS as the kernel counts it (/proc/self/status VmRSS; the pages a forked worker shares
copy-on-write with its manager are included, so it over-counts, never under-counts). When a unit starts, and while
it runs, a SIGALRM timer every WATCHDOG_EVERY_S, it is sampled; MemoryError is raised in the unit's own thread once
it is over the cap (a unit shorter than one period can finish over it; its worker leaves all the same);
the unit fails (execution/worker.py records it) and the worker leaves, so its memory goes back to the system. A
single allocation too large for a sample to catch is stopped by a backstop: RLIMIT_AS (address space) at the
worker's size when the unit starts plus BACKSTOP_FACTOR x the cap, so that allocation fails with MemoryError too.
Linux only (/proc); elsewhere the cap is refused by the command and the peaks are not recorded.
"""

from __future__ import annotations

import os
import resource
import signal
from collections.abc import Iterator
from contextlib import contextmanager
from typing import Any

ENV_CAP = "LEGBOTS_MAX_MEMORY_MB"  # the default of --max-memory
WATCHDOG_EVERY_S: float = 0.05  # RSS sampling period while a unit runs, s
BACKSTOP_FACTOR: float = 2.0  # RLIMIT_AS = address space at unit start + this x the cap
MB: int = 1024 * 1024  # bytes


def _status_kb(field: str) -> int | None:
    """A `kB` field of /proc/self/status (VmRSS, VmHWM, VmSize), or None where there is no /proc."""
    try:
        with open("/proc/self/status", encoding="ascii") as f:
            for line in f:
                if line.startswith(field + ":"):
                    return int(line.split()[1])
    except OSError:
        return None
    return None


def rss_mb() -> float | None:
    """This process's resident set now, MB."""
    kb = _status_kb("VmRSS")
    return None if kb is None else kb / 1024


def peak_rss_mb() -> float | None:
    """This process's resident set at its peak since the last `reset_peak`, MB (VmHWM)."""
    kb = _status_kb("VmHWM")
    return None if kb is None else kb / 1024


def reset_peak() -> None:
    """Start a new peak (writing 5 to /proc/self/clear_refs resets VmHWM to VmRSS; Linux >= 4.0)."""
    try:
        with open("/proc/self/clear_refs", "w", encoding="ascii") as f:
            f.write("5")
    except OSError:
        pass


class MemoryCapExceeded(MemoryError):
    """A unit's worker went over --max-memory."""


@contextmanager
def capped(cap_mb: float | None) -> Iterator[dict[str, Any]]:
    """Run the body under the memory cap (none: only measure); yields a dict that gets `peak_rss_mb` at the end
    and `over_cap` True if the cap was hit (the worker should then leave)."""
    info: dict[str, Any] = {"over_cap": False}
    reset_peak()
    if cap_mb is None:
        try:
            yield info
        finally:
            info["peak_rss_mb"] = peak_rss_mb()
        return
    old_as = resource.getrlimit(resource.RLIMIT_AS)
    size_kb = _status_kb("VmSize") or 0
    backstop = int(size_kb * 1024 + BACKSTOP_FACTOR * cap_mb * MB)
    hard = old_as[1]
    resource.setrlimit(resource.RLIMIT_AS, (backstop if hard == resource.RLIM_INFINITY else min(backstop, hard), hard))

    def check(signum: int, frame: object) -> None:
        now = rss_mb()
        if now is not None and now > cap_mb:
            info["over_cap"] = True
            signal.setitimer(signal.ITIMER_REAL, 0)  # one MemoryError; the unit unwinds
            raise MemoryCapExceeded(f"worker resident memory {now:.0f} MB is over the cap of {cap_mb:g} MB")

    old_handler = signal.signal(signal.SIGALRM, check)
    try:
        check(signal.SIGALRM, None)  # a worker already over the cap runs nothing
        signal.setitimer(signal.ITIMER_REAL, WATCHDOG_EVERY_S, WATCHDOG_EVERY_S)
        yield info
    except MemoryError:
        info["over_cap"] = True
        raise
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, old_handler)
        resource.setrlimit(resource.RLIMIT_AS, old_as)
        info["peak_rss_mb"] = peak_rss_mb()
        if (info["peak_rss_mb"] or 0) > cap_mb:
            info["over_cap"] = True


def check_cap(cap_mb: float | None) -> None:
    """Refuse a cap this platform cannot enforce (ValueError)."""
    if cap_mb is None:
        return
    if cap_mb <= 0:
        raise ValueError("must be a positive number of MB")
    if not os.path.exists("/proc/self/status"):
        raise ValueError("needs Linux (/proc) to measure a worker's memory")
