"""`legbots run ... --gui`: run an experiment's first unit in PyBullet's window, paced to real time; writes nothing."""

from __future__ import annotations

import os
import sys
import time
from typing import TYPE_CHECKING, Any

import numpy as np

from legbots_cli import console
from legbots_cli.config.errors import ConfigError

if TYPE_CHECKING:
    from legbots_cli.execution.runner import Invocation


def display_available() -> bool:
    """A window can open: an X or Wayland display on Linux (macOS and Windows always have one)."""
    if not sys.platform.startswith("linux"):
        return True
    return bool(os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY"))


class RealTime:
    """A step hook that sleeps so simulated time runs no faster than the wall clock."""

    def __init__(self) -> None:
        self.episode: int | None = None
        self.t0 = 0.0

    def __call__(self, world: Any, info: Any) -> None:
        if info["episode"] != self.episode:
            self.episode, self.t0 = info["episode"], time.perf_counter()
        ahead = float(info["t_s"]) - (time.perf_counter() - self.t0)
        if ahead > 0:
            time.sleep(ahead)


def watch(inv: Invocation) -> None:
    """Open the GUI on the experiment's first unit; a headless machine gets one line and exit 2."""
    if not display_available():
        raise ConfigError(
            "no display ($DISPLAY is not set): --gui needs a window; on a headless machine record "
            "a video instead: legbots render RUN_DIR",
            field="--gui",
        )
    from legbots_cli.contracts import UnitContext
    from legbots_cli.execution.units import expand_units
    from legbots_cli.registry import load_task

    exp = inv.experiment()
    unit = expand_units(exp)[0]
    console.note(f"watching unit {unit.unit_id} of {exp.name} ({dict(unit.condition)}); nothing is written")
    ctx = UnitContext(rng=np.random.default_rng(unit.seed), on_step=RealTime(), connection="gui")
    load_task(exp.task).run(unit, ctx)
