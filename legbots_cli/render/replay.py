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
from legbots_cli.render.marks import Target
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
    """Run the unit's task again exactly as the run did (same seed, same cache folder), calling on_step; a
    Recorder is shown the unit's target first and given the episode's outcome at the end (its last frame)."""
    task = load_task(task_name)
    if isinstance(on_step, Recorder) and on_step.target is None:
        on_step.target = target_of(task_name, unit.params)
    ctx = UnitContext(
        rng=np.random.default_rng(unit.seed), cache_dir=str(run_dir.parents[1] / "cache"), on_step=on_step
    )
    out = task.run(unit, ctx)
    if isinstance(on_step, Recorder):
        on_step.finish(outcome_text(out, on_step.episode))
    return out


TARGET_NAMES: dict[str, str] = {"seastar_nav": "light"}  # task -> what its arena's candle is to it (else "candle")


def target_of(task_name: str, params: Any) -> Target | None:
    """The unit's target to label: its arena's candle (the sea-star's light; "light start" when the light moves),
    None without an arena or a light."""
    name = getattr(params, "arena", None)
    if not isinstance(name, str) or getattr(params, "light", "static") == "none":
        return None
    from legbots_cli.config.arena import load_arena

    c = load_arena(name).candle
    label = TARGET_NAMES.get(task_name, "candle")
    if getattr(params, "light", "static") == "moving":
        label += " start"
    return Target(c.x_m, c.y_m, c.height_m, label)


def outcome_text(out: UnitOutput, episode: int) -> str:
    """How the episode ended, from the unit's `episodes` table: 'reached' (with how, when the task says, e.g.
    goal_line) or the task's own finish ('timeout', 'stalled', 'fallen', ...), and when; 'episode over' for a task
    whose episodes have no outcome (a gait walk)."""
    eps = out.tables.get("episodes")
    if eps is None or not len(eps):
        return "episode over"
    key = next((c for c in ("trial", "episode") if c in eps.columns), None)
    rows = eps[eps[key] == episode] if key else eps.iloc[episode - 1 : episode]
    if not len(rows) or "success" not in rows.columns:
        return "episode over"
    row = rows.iloc[0]
    how = str(row["finish"]) if "finish" in rows.columns and str(row["finish"]) else ""
    t = next((float(row[c]) for c in ("time_to_target_s", "time_s") if c in rows.columns), math.nan)
    if bool(row["success"]):
        word = "reached" + (
            f" ({how.replace('_', ' ')})" if how and how not in ("reached", "candle", "light", "target") else ""
        )
        return word + (f" at {t:.1f} s" if math.isfinite(t) else "")
    end = float(row["duration_s"]) if "duration_s" in rows.columns else math.nan
    return (how or "timeout").replace("_", " ") + (f" at {end:.1f} s" if math.isfinite(end) else "")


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
    target: Target | None = None  # labelled on every frame (replay sets it from the unit's arena)
    hold_s: float = 1.5  # the last frame, naming the outcome, is shown this long, s
    frames: list[np.ndarray] = field(default_factory=list)
    labels: list[str] = field(default_factory=list)  # the band's label of each frame
    poses: list[dict[str, Any]] = field(default_factory=list)
    episodes_seen: set[int] = field(default_factory=set)
    _next_t: float = 0.0
    _top: Camera | None = None
    _last: tuple[np.ndarray, Camera, float] | None = None  # the last camera image (legs drawn), its camera, time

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
        self._last = (frame, cam, t)
        label = " · ".join(x for x in (f"t = {t:6.2f} s", str(info.get("label", ""))) if x)
        shown = with_band(self._marked(frame, cam), self.title, label, self.height - frame.shape[0])
        while self._next_t <= t + 1e-9:  # control steps longer than 1/fps: hold the frame (playback stays real time)
            self.frames.append(shown)
            self.labels.append(label)
            self._next_t += 1.0 / self.fps

    def _marked(self, frame: np.ndarray, cam: Camera) -> np.ndarray:
        """The camera image with the path so far and the labelled target drawn on it."""
        from legbots_cli.render.marks import draw_target, draw_trail

        marked = draw_trail(frame, cam, [(float(q["x_m"]), float(q["y_m"])) for q in self.poses])
        return draw_target(marked, cam, self.target) if self.target is not None else marked

    def finish(self, outcome: str) -> None:
        """Append the closing frame: the last image with the whole path, its band naming the outcome ('reached at
        24.3 s', 'timeout at 120.0 s'), held for `hold_s` (nothing when no frame was rendered)."""
        if self._last is None or not self.render:
            return
        from legbots_cli.render.overlay import with_band

        frame, cam, t = self._last
        t = float(self.poses[-1]["t_s"]) if self.poses else t  # the episode's last step (frames come every 1/fps)
        label = f"t = {t:6.2f} s · outcome: {outcome}"
        shown = with_band(self._marked(frame, cam), self.title, label, self.height - frame.shape[0])
        for _ in range(max(1, round(self.hold_s * self.fps))):
            self.frames.append(shown)
            self.labels.append(label)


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
