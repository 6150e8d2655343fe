"""One physics world per unit: a typed wrapper over a DIRECT BulletClient with deterministic settings."""

from __future__ import annotations

import contextlib
import ctypes
import os
import sys
from collections.abc import Iterator
from dataclasses import dataclass
from typing import Any

import pybullet
import pybullet_data
from pybullet_utils import bullet_client

GRAVITY_M_S2: float = 9.81  # standard gravity, m/s^2


_LIBC = ctypes.CDLL(None)


@contextlib.contextmanager
def _quiet_stdout() -> Iterator[None]:
    """Send file descriptor 1 to /dev/null for the duration (C-level prints included)."""
    sys.stdout.flush()
    saved = os.dup(1)
    devnull = os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(devnull, 1)
        yield
    finally:
        sys.stdout.flush()
        _LIBC.fflush(None)  # C stdio buffers what it prints when stdout is a pipe; flush it away now
        os.dup2(saved, 1)
        os.close(saved)
        os.close(devnull)


@dataclass(frozen=True)
class WorldSettings:
    """Fixed-step physics settings of a world."""

    dt_s: float = 1.0 / 240.0  # physics time step, s
    solver_iterations: int = 50  # constraint-solver iterations per step
    gravity_m_s2: float = GRAVITY_M_S2


class World:
    """A private PyBullet world (DIRECT mode) that owns its client; nothing else passes client ids around."""

    connection_mode: int = pybullet.DIRECT  # render.gui.gui_worlds() switches it to GUI for `legbots run --gui`

    def __init__(self, settings: WorldSettings | None = None) -> None:
        self.settings = settings or WorldSettings()
        with _quiet_stdout():  # the C library prints "argv[0]=" on stdout, which is for results
            self.client = bullet_client.BulletClient(connection_mode=self.connection_mode)
        self.reset()

    def reset(self) -> None:
        """Empty the world and apply the deterministic fixed-step settings."""
        p = self.client
        p.resetSimulation()
        p.setPhysicsEngineParameter(
            fixedTimeStep=self.settings.dt_s,
            numSolverIterations=self.settings.solver_iterations,
            deterministicOverlappingPairs=1,
        )
        p.setGravity(0.0, 0.0, -self.settings.gravity_m_s2)
        p.setRealTimeSimulation(0)
        p.setAdditionalSearchPath(pybullet_data.getDataPath())
        self.t_s = 0.0
        self.steps = 0

    @property
    def p(self) -> Any:
        """The underlying BulletClient (pybullet API bound to this world)."""
        return self.client

    def step(self, n: int = 1) -> None:
        """Advance the world by n fixed time steps."""
        for _ in range(n):
            self.client.stepSimulation()
        self.steps += n
        self.t_s = self.steps * self.settings.dt_s

    def close(self) -> None:
        """Disconnect the client."""
        try:
            self.client.disconnect()
        except Exception:  # already disconnected
            pass

    def __enter__(self) -> "World":
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
