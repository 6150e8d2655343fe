"""The lowest room: the task contract, the plugin records and the exit statuses (imports nothing of the project)."""

from __future__ import annotations

import dataclasses
import enum
import io
import types
import typing
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any, Generic, Literal, Protocol, TypeVar

import numpy as np
import pandas as pd
from pydantic import BaseModel, ConfigDict, ValidationInfo, field_validator


class ExitStatus(enum.IntEnum):
    """Process exit codes of every `legbots` command."""

    OK = 0
    DIFFERENCE = 1  # a comparison found a difference
    BAD_INPUT = 2  # usage, config, missing file: one line `file:line: field: what`, nothing written
    UNIT_FAILED = 3  # a unit (or the command) failed
    INTERRUPTED = 130  # Ctrl-C / SIGTERM


def _scalar_kinds(annotation: Any) -> set[Any]:
    """The types an annotation admits, `None` left out (`int | None` -> {int})."""
    union = typing.get_origin(annotation) in (typing.Union, types.UnionType)
    return {a for a in (typing.get_args(annotation) if union else (annotation,)) if a is not type(None)}


def field_comments(cls: type) -> dict[str, str]:
    """The comment of each field of a class body as written in its source: the comments on the lines of
    `name: type = ...` and its continuation comments (comment-only lines below it written `#   ...`), else the
    comment-only lines just above it."""
    import inspect
    import textwrap
    import tokenize

    try:
        src = textwrap.dedent(inspect.getsource(cls))
    except (OSError, TypeError):
        return {}
    lines = src.splitlines()
    comments: dict[int, str] = {}
    raw: dict[int, str] = {}
    code: set[int] = set()
    ends: dict[int, int] = {}  # first line of a statement -> its last line
    start: int | None = None
    skip = (tokenize.NL, tokenize.NEWLINE, tokenize.INDENT, tokenize.DEDENT, tokenize.ENDMARKER, tokenize.COMMENT)
    try:
        for tok in tokenize.generate_tokens(io.StringIO(src).readline):
            if tok.type == tokenize.COMMENT:
                comments[tok.start[0]], raw[tok.start[0]] = tok.string.lstrip("#").strip(), tok.string
            elif tok.type == tokenize.NEWLINE and start is not None:
                ends[start], start = tok.start[0], None
            elif tok.type not in skip:
                code.update(range(tok.start[0], tok.end[0] + 1))
                start = tok.start[0] if start is None else start
    except (tokenize.TokenError, SyntaxError):
        return {}

    def indent(k: int) -> int:
        return len(lines[k - 1]) - len(lines[k - 1].lstrip())

    body = next((indent(k) for k in range(2, len(lines) + 1) if k in code), 0)
    out: dict[str, str] = {}
    for i in range(2, len(lines) + 1):
        stripped = lines[i - 1].lstrip()
        head = stripped.split(":", 1)[0]
        if i not in code or indent(i) != body or ":" not in stripped or not head.isidentifier():
            continue
        if stripped.startswith(("def ", "class ", "@")) or head in ("model_config",):
            continue
        end = ends.get(i, i)
        parts = [comments[k] for k in range(i, end + 1) if k in comments]
        k = end + 1
        while parts and k in comments and k not in code and raw[k].startswith("#  "):
            parts.append(comments[k])
            k += 1
        if not parts:
            k = i - 1
            while k >= 1 and k in comments and k not in code and not raw[k].startswith("#  "):
                parts.insert(0, comments[k])
                k -= 1
        if parts:
            out[head] = " ".join(p for p in parts if p)
    return out


class TaskParams(BaseModel):
    """Base of every task's parameter model: frozen, unknown keys rejected, YAML booleans and numbers kept apart.
    A field without `description=` gets its source comment as its description (what `legbots describe` prints)."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    @classmethod
    def __pydantic_init_subclass__(cls, **kwargs: Any) -> None:
        super().__pydantic_init_subclass__(**kwargs)
        found = field_comments(cls)
        for name, f in cls.model_fields.items():
            if f.description:
                continue
            inherited = [
                b.model_fields[name].description
                for b in cls.__mro__[1:]
                if isinstance(b, type) and issubclass(b, BaseModel) and name in b.model_fields
            ]
            f.description = found.get(name) or next((d for d in inherited if d), None)

    @field_validator("*", mode="before")
    @classmethod
    def _booleans_are_not_numbers(cls, v: Any, info: ValidationInfo) -> Any:
        """`n: true` is not 1 and `flag: 1` is not true (pydantic's lax mode would take both)."""
        kinds = _scalar_kinds(cls.model_fields[info.field_name].annotation) if info.field_name else set()
        if isinstance(v, bool) and kinds and kinds <= {int, float}:
            raise ValueError("expected a number, not true/false")
        if kinds == {bool} and v is not None and not isinstance(v, bool):
            raise ValueError("expected true or false")
        return v


P = TypeVar("P", bound=TaskParams)


@dataclass(frozen=True)
class Unit(Generic[P]):
    """One simulation unit: a grid condition times one replicate, with its own seed (`Unit[P]`: params of type P)."""

    experiment: str
    unit_id: str  # stable hash of the resolved spec
    index: int  # position in the expanded grid x replicates (fixes the seed)
    replicate: int
    seed: int  # entropy for numpy.random.default_rng, spawned from the root seed
    condition: Mapping[str, Any]  # the grid values of this unit, e.g. {"home": "home1"}
    params: P  # resolved, validated task parameters (condition applied)


def _no_progress(n: int) -> None:
    """The default progress hook: ignore the count."""


StepHook = Callable[[Any, Mapping[str, Any]], None]
"""`on_step(world, info)`: called by a task once per control step when a unit is replayed (legbots render, --gui).

`world` is the task's sim.world.World, `info` a mapping with at least `episode` (int: the trial / walk number within
the unit, from 1), `t_s` (time since that episode started, s), `x_m`, `y_m`, `yaw_rad` (the robot's pose, as in
the steps table) and `label` (one line for the video overlay: behaviour, trial, learning iteration, ...).
The hook must not change the world's state or draw from the unit's generator: a replay is the run, re-simulated."""


Connection = Literal["direct", "gui"]
"""How a World connects to PyBullet: headless (DIRECT) or with its window (GUI)."""


@dataclass
class UnitContext:
    """What the runner hands a task besides its unit: the generator, a progress hook and a replay hook."""

    rng: np.random.Generator
    progress: Callable[[int], None] = _no_progress  # call with episodes just finished
    cache_dir: str | None = None  # shared, content-addressed cache folder (e.g. gait transitions)
    workers: int = 1  # processes this unit may use, itself included (decided by execution.runner.plan_workers)
    on_step: StepHook | None = None  # per-control-step frame hook when re-run for rendering (None in a run)
    connection: Connection = "direct"  # how the task opens its World: PyBullet DIRECT, or "gui" for `run --gui`


@dataclass
class UnitOutput:
    """Tidy tables produced by one unit, keyed by table name (episodes, steps, learning, ...).

    A task writes its measurements only; the run writer (results/rundir.py) adds the unit's identity columns."""

    tables: dict[str, pd.DataFrame] = field(default_factory=dict)
    blobs: dict[str, bytes] = field(default_factory=dict)  # small binary artefacts (e.g. .npy Q-tables)
    # how the unit came by what it did not simulate itself (e.g. the gait grid from a verified committed table):
    # recorded in the manifest's entry of the unit and in its unit.json
    provenance: dict[str, Any] = field(default_factory=dict)


def table(rows: Sequence[Any], row_type: type) -> pd.DataFrame:
    """Rows (instances of the dataclass `row_type`) as a table at the boundary: one column per field, in order."""
    names = [f.name for f in dataclasses.fields(row_type)]
    if not rows:
        return pd.DataFrame(columns=names)
    return pd.DataFrame([{n: getattr(r, n) for n in names} for r in rows], columns=names)


def npy_blob(array: np.ndarray) -> bytes:
    """An array as the bytes of a .npy file (for UnitOutput.blobs; read back with numpy.load)."""
    buf = io.BytesIO()
    np.save(buf, array, allow_pickle=False)
    return buf.getvalue()


class Task(Protocol[P]):
    """What a task module defines: `Params` (a TaskParams subclass), `episodes(params)` and `run(unit, ctx)`.

    Its optional members are the fields of `TaskSpec` with a default (`warm_up`, `cost`, `CONDITION_COLUMNS`,
    `SECONDS_PER_COST`)."""

    Params: type[P]

    def episodes(self, params: P) -> int: ...

    def run(self, unit: Unit[P], ctx: UnitContext) -> UnitOutput: ...


def _nothing() -> None:
    """The default `warm_up`: nothing to load."""


@dataclass(frozen=True)
class TaskSpec(Generic[P]):
    """A task as the runner uses it: the module's required members and its optional hooks, each typed, with defaults.

    `registry.load_task` builds one from the task module (`from_module`), so the runner never probes a module."""

    module: str
    Params: type[P]
    episodes: Callable[[P], int]  # progress ticks of one unit
    run: Callable[[Unit[P], UnitContext], UnitOutput]
    warm_up: Callable[[], None] = _nothing  # optional: run once per worker before units (e.g. load compiled kernels)
    cost: Callable[[P], float] | None = None  # optional: expected cost of a unit for scheduling (default: episodes)
    condition_columns: Mapping[str, str] = field(default_factory=dict)  # optional `CONDITION_COLUMNS`: knob -> column
    seconds_per_cost: float | None = None  # optional `SECONDS_PER_COST`: s per unit of cost, for the unit timeout

    @classmethod
    def from_module(cls, module: types.ModuleType) -> TaskSpec[Any]:
        """The spec of a task module; a module missing a required member raises TypeError naming it."""
        missing = [n for n in ("Params", "episodes", "run") if not hasattr(module, n)]
        if missing:
            raise TypeError(f"task module {module.__name__} lacks {', '.join(missing)}")
        optional = vars(module)
        return cls(
            module=module.__name__,
            Params=module.Params,
            episodes=module.episodes,
            run=module.run,
            warm_up=optional.get("warm_up", _nothing),
            cost=optional.get("cost"),
            condition_columns=dict(optional.get("CONDITION_COLUMNS", {})),
            seconds_per_cost=optional.get("SECONDS_PER_COST"),
        )

    def unit_cost(self, params: P) -> float:
        """The scheduling cost of a unit with these params: `cost(params)` if the task has one, else its episodes."""
        return float(self.cost(params) if self.cost is not None else self.episodes(params))


@dataclass(frozen=True)
class TaskEntry:
    """A registered task: its module, its Params model (importable without pybullet) and its reporter."""

    module: str  # the task module: Params, episodes(params), run(unit, ctx)
    params: str  # "module:Class" of its TaskParams model; imported to validate a file, needs no physics
    reporter: str | None = None  # module exposing build(run: RunData, out: Path) -> Section


@dataclass(frozen=True)
class BenchEntry:
    """A registered speed benchmark: "module:function" returning a DataFrame, its keyword arguments."""

    target: str
    kwargs: Mapping[str, Any] = field(default_factory=dict)
    quick: bool = False  # part of the default `legbots bench` set


@dataclass(frozen=True)
class Plugin:
    """What one `legbots.plugins` entry point names: tasks (with their reporters) and benchmarks."""

    tasks: Mapping[str, TaskEntry] = field(default_factory=dict)
    benches: Mapping[str, BenchEntry] = field(default_factory=dict)
