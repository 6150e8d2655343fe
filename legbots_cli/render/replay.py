"""Re-simulate a stored unit from its run directory (resolved config + seed, nothing new drawn) with a frame hook."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal

import numpy as np
import pandas as pd

from legbots_cli.config.errors import ConfigError
from legbots_cli.config.experiment import Experiment
from legbots_cli.contracts import StepHook, Unit, UnitContext, UnitOutput
from legbots_cli.registry import load_task
from legbots_cli.sim.camera import Camera

CameraMode = Literal["top", "follow"]
HEXAPOD_SPAN_M: float = 0.6  # side of the floor square a top view of a robot without arena shows, m


def stored_experiment(run_dir: Path) -> Experiment:
    """A run's experiment re-resolved from its saved experiment.yaml and invocation, read only (no lock taken)."""
    from legbots_cli.config.experiment import load_experiment
    from legbots_cli.results.rundir import RunDir

    saved = run_dir / "experiment.yaml"
    if not (run_dir / "manifest.json").is_file() or not saved.is_file():
        raise ConfigError(
            "not a run directory (no manifest.json / experiment.yaml)", file=str(run_dir), field="RUN_DIR"
        )
    inv = RunDir(run_dir).read_manifest().get("invocation", {})
    return load_experiment(
        saved,
        profile=inv.get("profile", "paper"),
        overrides=inv.get("overrides"),
        seed=inv.get("seed"),
        replicates=inv.get("replicates"),
        check_name=False,
    )


def load_unit(run_dir: Path, unit_id: str | None = None) -> tuple[str, Unit]:
    """The task name and the Unit (params, seed) of a stored run's unit; default: its first unit."""
    from legbots_cli.execution.units import expand_units

    exp = stored_experiment(run_dir)
    units = expand_units(exp)
    if unit_id is None:
        return exp.task, units[0]
    for u in units:
        if u.unit_id == unit_id or str(u.index) == unit_id:
            return exp.task, u
    raise ConfigError(
        f"no unit {unit_id!r} in this run; units: {', '.join(u.unit_id for u in units[:12])}"
        + (" ..." if len(units) > 12 else ""),
        file=str(run_dir),
        field="--unit",
    )


def replay(run_dir: Path, task_name: str, unit: Unit, on_step: StepHook | None) -> UnitOutput:
    """Run the unit's task again exactly as the run did (same seed, same cache folder), calling on_step."""
    task = load_task(task_name)
    ctx = UnitContext(
        rng=np.random.default_rng(unit.seed), cache_dir=str(run_dir.parents[1] / "cache"), on_step=on_step
    )
    return task.run(unit, ctx)


def differs_from_stored(run_dir: Path, unit: Unit, out: UnitOutput) -> list[str]:
    """Tables whose replayed rows differ from the stored unit's (empty: the replay is the run)."""
    folder = run_dir / "units" / unit.unit_id
    bad = []
    for name, df in out.tables.items():
        path = folder / f"{name}.parquet"
        if not path.is_file():
            continue
        stored = pd.read_parquet(path)
        cols = [c for c in df.columns if c in stored.columns]
        a = df[cols].reset_index(drop=True)
        b = stored[cols].reset_index(drop=True)
        if len(a) != len(b) or not a.astype(object).equals(b.astype(object)):
            bad.append(name)
    return bad


@dataclass
class Recorder:
    """The frame hook: keeps every pose of the chosen episode and renders one frame every 1/fps s of sim time."""

    episode: int = 1
    fps: float = 10.0
    camera: CameraMode = "top"
    arena_size_m: tuple[float, float] | None = None  # (x, y) of a walled arena; None: a top view follows the robot
    width: int = 480
    height: int = 360
    title: str = ""
    span_m: float = HEXAPOD_SPAN_M  # the floor square a top view without arena shows, m
    render: bool = True
    frames: list[np.ndarray] = field(default_factory=list)
    poses: list[dict[str, Any]] = field(default_factory=list)
    episodes_seen: set[int] = field(default_factory=set)
    _next_t: float = 0.0
    _top: Camera | None = None

    def _band(self) -> int:
        from legbots_cli.render.overlay import band_height

        return min(band_height(self.title, self.width), self.height // 2)

    def _camera(self, info: Any) -> Camera:
        x, y, yaw = float(info["x_m"]), float(info["y_m"]), float(info["yaw_rad"])
        cam_h = self.height - self._band()  # the overlay band sits below the camera image, not over it
        if self.camera == "follow":
            far = self.arena_size_m is None  # the hexapod is bigger than the NXT
            return Camera.follow(
                x,
                y,
                yaw,
                distance_m=1.0 if far else 0.6,
                height_m=0.6 if far else 0.45,
                width=self.width,
                height=cam_h,
            )
        if self.arena_size_m is not None:
            if self._top is None:
                self._top = Camera.top(*self.arena_size_m, width=self.width, height=cam_h)
            return self._top
        return Camera.around(x, y, self.span_m, self.width, cam_h)

    def __call__(self, world: Any, info: Any) -> None:
        ep = int(info["episode"])
        self.episodes_seen.add(ep)
        if ep != self.episode:
            return
        self.poses.append({k: v for k, v in info.items() if k != "label"})
        t = float(info["t_s"])
        if not self.render or t + 1e-9 < self._next_t:
            return
        from legbots_cli.render.legs import draw_legs
        from legbots_cli.render.overlay import with_band

        cam = self._camera(info)
        frame = draw_legs(cam.frame(world), world, cam)
        label = " · ".join(x for x in (f"t = {t:6.2f} s", str(info.get("label", ""))) if x)
        shown = with_band(frame, self.title, label, self.height - frame.shape[0])
        while self._next_t <= t + 1e-9:  # control steps longer than 1/fps: hold the frame (playback stays real time)
            self.frames.append(shown)
            self._next_t += 1.0 / self.fps


def arena_size(params: Any) -> tuple[float, float] | None:
    """The (x, y) size of the unit's arena, when its task has one."""
    name = getattr(params, "arena", None)
    if not isinstance(name, str):
        return None
    from legbots_cli.config.arena import load_arena

    a = load_arena(name)
    return (a.size_x_m, a.size_y_m)


def nearly(a: float, b: float) -> bool:
    return math.isclose(a, b, rel_tol=0.0, abs_tol=1e-9)
