"""Physics worlds, arenas and sensors. Only `sim/world.World` touches pybullet's client (ARCHITECTURE.md: pybullet
only behind the World); this package imports pybullet once, on import, with its build banner muted."""

import os as _os
import sys as _sys


def _import_pybullet_quietly() -> None:
    """Import pybullet once with file descriptor 2 muted: its C library prints a build banner on import."""
    if "pybullet" in _sys.modules:
        return
    _sys.stderr.flush()
    saved = _os.dup(2)
    devnull = _os.open(_os.devnull, _os.O_WRONLY)
    try:
        _os.dup2(devnull, 2)
        import pybullet  # noqa: F401
    finally:
        _os.dup2(saved, 2)
        _os.close(saved)
        _os.close(devnull)


_import_pybullet_quietly()
