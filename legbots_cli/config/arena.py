"""Pydantic model of an arena file (walls, box and cylinder obstacles, a candle, named homes) and its resolver."""

from __future__ import annotations

import math
from pathlib import Path

from pydantic import BaseModel, ConfigDict, Field, ValidationError, model_validator

from legbots_cli.config.confine import confined
from legbots_cli.config.errors import ConfigError
from legbots_cli.config.paths import data_dir
from legbots_cli.config.yamlio import load_model, load_yaml


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class Box(_Strict):
    """A static box obstacle standing on the floor."""

    name: str
    x_m: float  # centre x, m
    y_m: float  # centre y, m
    size_x_m: float = Field(gt=0.0, le=10.0)
    size_y_m: float = Field(gt=0.0, le=10.0)
    height_m: float = Field(gt=0.0, le=3.0)
    yaw_rad: float = Field(default=0.0, ge=-math.pi, le=math.pi)


class Cylinder(_Strict):
    """A static upright cylinder obstacle standing on the floor."""

    name: str
    x_m: float
    y_m: float
    radius_m: float = Field(gt=0.0, le=5.0)
    height_m: float = Field(gt=0.0, le=3.0)


class Candle(_Strict):
    """The target: a candle body with a point light source (its flame) above it."""

    x_m: float
    y_m: float
    radius_m: float = Field(default=0.02, gt=0.0, le=0.5)  # candle body radius, m
    height_m: float = Field(default=0.12, gt=0.0, le=1.0)  # candle body height, m
    flame_above_m: float = Field(default=0.02, ge=0.0, le=0.5)  # flame centre above the body's top, m
    light_at_1m: float = Field(default=60.0, ge=0.0, le=1024.0)  # light-sensor counts on axis at 1 m (raw 0-1024)


class Waypoint(_Strict):
    """A point of a scripted light path on the floor plane."""

    x_m: float
    y_m: float


class LightPath(_Strict):
    """A moving light (seed 000: "a moving light source, displaced manually"), scripted: it starts at the candle and
    is carried at a constant speed through the waypoints; moved between control steps, never the robot."""

    waypoints: list[Waypoint] = Field(min_length=1)
    speed_m_s: float = Field(gt=0.0, le=1.0)  # carrying speed along the path, m/s
    start_s: float = Field(default=0.0, ge=0.0, le=3600.0)  # the light stays at the candle until this time, s
    loop: bool = True  # after the last waypoint, back to the candle and round again (else it stays at the end)


class Home(_Strict):
    """A named start pose of the robot."""

    x_m: float
    y_m: float
    heading_rad: float = Field(ge=-2 * math.pi, le=2 * math.pi)  # 0 = facing +x, counter-clockwise positive


class Arena(_Strict):
    """A rectangular walled arena [0, size_x_m] x [0, size_y_m] with obstacles, one candle and home poses."""

    name: str
    description: str = ""
    size_x_m: float = Field(gt=0.2, le=20.0)
    size_y_m: float = Field(gt=0.2, le=20.0)
    wall_height_m: float = Field(default=0.3, gt=0.0, le=3.0)
    wall_thickness_m: float = Field(default=0.02, gt=0.0, le=1.0)
    ambient_light: float = Field(default=200.0, ge=0.0, le=1024.0)  # light-sensor counts with no candle
    boxes: list[Box] = Field(default_factory=list)
    cylinders: list[Cylinder] = Field(default_factory=list)
    candle: Candle
    homes: dict[str, Home] = Field(min_length=1)
    light_path: LightPath | None = None  # a scripted path of the candle's light (the sea-star's moving target)

    @model_validator(mode="after")
    def _inside(self) -> Arena:
        def check(what: str, x: float, y: float) -> None:
            if not (0.0 < x < self.size_x_m and 0.0 < y < self.size_y_m):
                raise ValueError(
                    f"{what} at ({x}, {y}) lies outside the arena [0, {self.size_x_m}] x [0, {self.size_y_m}]"
                )

        check("candle", self.candle.x_m, self.candle.y_m)
        for name, h in self.homes.items():
            check(f"home {name!r}", h.x_m, h.y_m)
        for b in self.boxes:
            check(f"box {b.name!r}", b.x_m, b.y_m)
        for c in self.cylinders:
            check(f"cylinder {c.name!r}", c.x_m, c.y_m)
        for i, w in enumerate(self.light_path.waypoints if self.light_path else []):
            check(f"light_path waypoint {i}", w.x_m, w.y_m)
        names = [b.name for b in self.boxes] + [c.name for c in self.cylinders]
        if len(set(names)) != len(names):
            raise ValueError("obstacle names must be unique")
        return self


def known_arenas(directory: Path | None = None) -> list[str]:
    """Names of the arena files shipped in `arenas/` (sorted)."""
    return sorted(p.stem for p in (directory or data_dir("arenas")).glob("*.yaml"))


def arena_path(name_or_path: str | Path) -> Path:
    """Resolve `complete` to arenas/complete.yaml (confined there), or accept an explicit path to a .yaml file.

    An explicit path (one with a `/` or a .yaml suffix) is read but never echoed: `load_arena` reports only the
    line and field of what is wrong with it, never its values. Anything else raises ConfigError."""
    s = str(name_or_path)
    p = Path(s)
    if s.endswith((".yaml", ".yml")) or "/" in s or "\\" in s:
        if not s.endswith((".yaml", ".yml")):
            raise ConfigError("an arena is a name from arenas/ or a path to a .yaml file", field="arena")
        if not p.is_file():
            raise ConfigError("no such arena file", file=s)
        return p
    candidate = confined(data_dir("arenas"), f"{s}.yaml", field="arena", what="arena")
    if candidate.is_file():
        return candidate
    raise ConfigError(f"unknown arena {s!r}; known arenas: {', '.join(known_arenas()) or '(none)'}", field="arena")


def _is_shipped(path: Path) -> bool:
    """True for a file inside the project's arenas/ folder (its values may be shown in errors)."""
    root = data_dir("arenas").resolve()
    return root in path.resolve().parents


def _load_quietly(path: Path) -> Arena:
    """Validate a user-given arena file, naming the line and field of an error but none of its values."""
    doc = load_yaml(path)
    if not isinstance(doc.data, dict):
        raise ConfigError("not an arena file (not a YAML mapping)", file=str(path), line=1)
    try:
        return Arena.model_validate(doc.data)
    except ValidationError as e:
        first = e.errors()[0]
        loc = tuple(first["loc"])
        msg = first["msg"].removeprefix("Value error, ")
        if first["type"] == "extra_forbidden":
            msg, loc_shown = "unknown field", loc[:-1]
        else:
            loc_shown = loc
        field = ".".join(str(x) for x in loc_shown) or None
        raise ConfigError(msg, file=str(path), line=doc.line_of(loc), field=field) from None


_LOADED: dict[tuple[str, int, int, int, int], Arena] = {}  # (path, inode, mtime, ctime, size) -> arena
_LOADED_MAX: int = 32  # arenas kept per process


def load_arena(name_or_path: str | Path) -> Arena:
    """Load and validate an arena by name (a file in arenas/) or by path; errors are ConfigError with file:line.

    Memoised per process by the file's resolved path, inode, change times and size (a changed file is read again):
    validating an experiment loads its arena once per condition and every unit loads it again, ~10 ms each. The
    arena is shared between callers (a frozen model: treat its lists and dicts as read-only). A worker forked
    after the manager validated the experiment inherits the entry."""
    path = arena_path(name_or_path)
    resolved = path.resolve()
    st = resolved.stat()
    key = (str(resolved), st.st_ino, st.st_mtime_ns, st.st_ctime_ns, st.st_size)
    hit = _LOADED.get(key)
    if hit is not None:
        return hit
    arena = load_model(path, Arena) if _is_shipped(path) else _load_quietly(path)
    if len(_LOADED) >= _LOADED_MAX:
        _LOADED.clear()
    _LOADED[key] = arena
    return arena
