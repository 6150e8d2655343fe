"""The experiment file: pydantic model, `--set` overrides, grid expansion into validated task parameters."""

from __future__ import annotations

import copy
import difflib
import itertools
import types
from pathlib import Path
from typing import Any, Union, get_args, get_origin

from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator

from legbots_cli import console
from legbots_cli.config import strict_yaml
from legbots_cli.config.assumptions import Assumption, check_assumptions
from legbots_cli.config.choices import Profile
from legbots_cli.config.confine import confined
from legbots_cli.config.errors import ConfigError, raise_all
from legbots_cli.config.paths import data_dir
from legbots_cli.config.yamlio import Located, load_yaml, validation_errors
from legbots_cli.contracts import TaskParams
from legbots_cli.registry import load_params, tasks


class QuickProfile(BaseModel):
    """What the quick profile shortens: fewer replicates and/or cheaper parameters."""

    model_config = ConfigDict(extra="forbid", frozen=True)
    replicates: int | None = Field(default=None, ge=1, le=10_000, strict=True)  # strict: `true` is not 1
    params: dict[str, Any] = Field(default_factory=dict)
    grid: dict[str, list[Any]] = Field(default_factory=dict)


class ExperimentFile(BaseModel):
    """The top level of an experiment YAML."""

    model_config = ConfigDict(extra="forbid", frozen=True)
    name: str | None = Field(default=None, pattern=r"^[A-Za-z0-9_\-]+$")  # default: the file's stem
    title: str = ""
    source: str = ""  # seed file, table/figure the experiment reproduces
    description: str = ""
    task: str
    seed: int = Field(default=0, ge=0, le=2**63 - 1, strict=True)
    replicates: int = Field(default=1, ge=1, le=10_000, strict=True)  # strict: `true` is not 1
    grid: dict[str, list[Any]] = Field(default_factory=dict)
    params: dict[str, Any] = Field(default_factory=dict)
    quick: QuickProfile = Field(default_factory=QuickProfile)
    pin: list[str] = Field(default_factory=list)  # values no profile may change: `replicates`, a param or grid knob
    paper: dict[str, Any] = Field(default_factory=dict)  # free-form paper values with provenance
    assumptions: list[Assumption] = Field(default_factory=list)  # choices the paper leaves open (config/assumptions)

    @field_validator("task")
    @classmethod
    def _known_task(cls, v: str) -> str:
        known = tasks()
        if v not in known:
            raise ValueError(f"unknown task {v!r}; known: {', '.join(sorted(known))}")
        return v

    @field_validator("grid")
    @classmethod
    def _nonempty_lists(cls, v: dict[str, list[Any]]) -> dict[str, list[Any]]:
        for k, vals in v.items():
            if len(vals) == 0:
                raise ValueError(f"grid knob {k!r} has no values")
        return v


class Experiment(BaseModel):
    """A fully resolved experiment: the file after profile and overrides, with each condition validated."""

    model_config = ConfigDict(frozen=True, arbitrary_types_allowed=True)
    name: str
    title: str
    source: str
    task: str
    seed: int
    replicates: int
    profile: Profile
    grid: dict[str, list[Any]]
    params: dict[str, Any]
    path: str
    conditions: list[dict[str, Any]]  # one dict of grid values per condition, grid order
    condition_params: list[TaskParams]  # validated task parameters per condition
    seed_keys: tuple[str, ...] = ()  # the parameters that name a cell: the file's grid knobs and any added, sorted
    assumptions: tuple[Assumption, ...] = ()  # the file's `assumptions:` block (the multiverse's axes)
    profile_changes: tuple[str, ...] = ()  # one line per value of the file the profile changes or is pinned from

    def resolved_dict(self) -> dict[str, Any]:
        """The resolved experiment as plain data (written to config.yaml and the manifest)."""
        return {
            "name": self.name,
            "title": self.title,
            "source": self.source,
            "task": self.task,
            "seed": self.seed,
            "replicates": self.replicates,
            "profile": self.profile,
            "grid": self.grid,
            "params": self.params,
            "file": self.path,
            "resolved_params": [p.model_dump(mode="json") for p in self.condition_params],
        }


def resolve_experiment_path(name_or_path: str | Path) -> Path:
    """`table1_coordination` -> experiments/table1_coordination.yaml; a path is taken as is."""
    p = Path(name_or_path)
    if p.suffix in (".yaml", ".yml") or p.exists():
        return p
    cand = confined(data_dir("experiments"), f"{name_or_path}.yaml", field="EXPERIMENT", what="experiment")
    if cand.is_file():
        return cand
    known = sorted(x.stem for x in data_dir("experiments").glob("*.yaml"))
    near = difflib.get_close_matches(str(name_or_path), known, n=1, cutoff=0.5)
    hint = f"; did you mean {near[0]!r}?" if near else ""
    raise ConfigError(f"unknown experiment {str(name_or_path)!r}{hint} known: {', '.join(known)}")


def parse_set(item: str) -> tuple[str, Any]:
    """Parse one `--set key=value` (value in YAML syntax: 0.5, true, [a, b])."""
    if "=" not in item:
        raise ConfigError(f"--set {item!r}: expected key=value")
    key, raw = item.split("=", 1)
    key = key.strip()
    if not key:
        raise ConfigError(f"--set {item!r}: empty key")
    try:
        value = strict_yaml.parse_value(raw) if raw.strip() else ""
    except ValueError as e:
        raise ConfigError(f"--set {key}: {e}") from None
    return key, value


TOP_LEVEL_SETTABLE = ("seed", "replicates", "title")


def list_fields(model: type[BaseModel]) -> set[str]:
    """The parameters whose value may itself be a list (for `--set name=[a, b]` that is the value, not a grid)."""
    out = set()
    for name, f in model.model_fields.items():
        ann = f.annotation
        kinds = [ann, *get_args(ann)] if get_origin(ann) in (Union, types.UnionType) else [ann]
        if any(get_origin(k) in (list, tuple, set, frozenset) or k in (list, tuple) for k in kinds):
            out.add(name)
    return out


def _apply_overrides(data: dict[str, Any], overrides: list[tuple[str, Any]], list_valued: set[str]) -> None:
    """Apply `--set` overrides: top-level keys, `params.x` (a value), `grid.x` (a grid knob), or a bare task
    parameter name: a list makes it a grid knob (any parameter), unless the parameter itself takes a list and is
    not a grid knob already (write `grid.x=[[a], [b]]` for a grid of lists)."""
    for key, value in overrides:
        parts = key.split(".")
        if parts[0] in TOP_LEVEL_SETTABLE and len(parts) == 1:
            data[parts[0]] = value
            continue
        if parts[0] in ("params", "grid"):
            parts = parts[1:]
        if not parts:
            raise ConfigError(f"--set {key}: no parameter named")
        name = parts[0]
        grid = data.setdefault("grid", {}) or {}
        params = data.setdefault("params", {}) or {}
        as_grid = key.startswith("grid.") or (
            not key.startswith("params.") and (name in grid or name not in list_valued)
        )
        if len(parts) == 1 and isinstance(value, list) and as_grid:
            grid[name] = value
            params.pop(name, None)
            continue
        grid.pop(name, None)
        target = params
        for p in parts[:-1]:
            target = target.setdefault(p, {})
            if not isinstance(target, dict):  # `--set arena.x=1` where arena is a name, not a mapping
                raise ConfigError(f"--set {key}: {p!r} is a single value, not a group of parameters")
        target[parts[-1]] = value


def load_experiment(
    path: str | Path,
    profile: Profile = "paper",
    overrides: list[str] | None = None,
    seed: int | None = None,
    replicates: int | None = None,
    check_name: bool = True,
) -> Experiment:
    """Load, validate and resolve an experiment file; any problem raises ConfigError naming file:line: field."""
    path = resolve_experiment_path(path)
    doc = load_yaml(path)
    if not isinstance(doc.data, dict):
        raise ConfigError("an experiment file must be a mapping", file=str(path), line=1)
    try:
        ef = ExperimentFile.model_validate(doc.data)
    except ValidationError as e:
        raise_all(
            validation_errors(e, doc, known=list(ExperimentFile.model_fields)) + _raw_param_errors(doc, path, profile)
        )
        raise
    data = copy.deepcopy(ef.model_dump())
    if ef.name is None:
        data["name"] = path.stem  # a copied file needs no name of its own
    elif check_name and path.stem != "experiment" and ef.name != path.stem:  # experiment.yaml: a saved copy
        _warn_once(
            f"{path}:{doc.line_of(('name',))}: name {ef.name!r} differs from the file name {path.stem!r}; "
            f"its runs go to runs/{ef.name}/"
        )
    _check_pins(ef, doc, path)
    if profile == "quick":
        pinned = set(ef.pin)
        if ef.quick.replicates is not None and "replicates" not in pinned:
            data["replicates"] = ef.quick.replicates
        data["params"].update({k: copy.deepcopy(v) for k, v in ef.quick.params.items() if k not in pinned})
        for k, v in ef.quick.grid.items():
            if k not in pinned:
                data["grid"][k] = copy.deepcopy(v)
    parsed = [parse_set(s) for s in (overrides or [])]
    _apply_overrides(data, parsed, list_fields(_params_model(ef.task)) if parsed else set())
    if seed is not None:
        data["seed"] = seed
    if replicates is not None:
        data["replicates"] = replicates
    try:
        ef2 = ExperimentFile.model_validate({k: data[k] for k in ExperimentFile.model_fields if k in data})
    except ValidationError as e:
        raise_all(
            [
                ConfigError(
                    one["msg"].removeprefix("Value error, "), file=str(path), field=".".join(str(x) for x in one["loc"])
                )
                for one in e.errors()
            ]
        )
        raise
    params_model = _params_model(ef2.task)  # the Params model alone: no physics imported
    keys = list(ef2.grid)
    conditions = [dict(zip(keys, combo, strict=True)) for combo in itertools.product(*(ef2.grid[k] for k in keys))]
    set_keys = {k.split(".")[-1] if k.startswith(("params.", "grid.")) else k.split(".")[0] for k, _ in parsed}
    condition_params: list[TaskParams] = []
    problems: dict[str, ConfigError] = {}  # every distinct problem of every condition, in order
    for cond in conditions:
        merged = {**copy.deepcopy(ef2.params), **cond}
        try:
            condition_params.append(params_model.model_validate(merged, context={"experiment_file": str(path)}))
        except ValidationError as e:
            for err in _param_errors(e, doc, path, cond, set_keys, profile, valid_keys(params_model)):
                problems.setdefault(str(err), err)
    raise_all(list(problems.values()))
    shortened = set(ef.quick.params) - set(ef.pin) if profile == "quick" else set()  # the quick profile's values
    raise_all(check_assumptions(ef.assumptions, doc, path, params_model, ef2.params, ef2.grid, set_keys, shortened))
    return Experiment(
        name=ef2.name or path.stem,
        title=ef2.title,
        source=ef2.source,
        task=ef2.task,
        seed=ef2.seed,
        replicates=ef2.replicates,
        profile=profile,
        grid=ef2.grid,
        params=ef2.params,
        path=str(path),
        conditions=conditions,
        condition_params=condition_params,
        seed_keys=tuple(sorted(set(ef.grid) | set(ef.quick.grid) | set(ef2.grid))),
        assumptions=tuple(ef.assumptions),
        profile_changes=tuple(profile_lines(ef, doc, path, profile)),
    )


PIN_FIELDS = ("replicates",)  # top-level values a file may pin besides its params and grid knobs


def _check_pins(ef: ExperimentFile, doc: Located, path: Path) -> None:
    """Each pinned name is a value the file sets itself: `replicates`, a key of `params` or of `grid`."""
    settable = [*PIN_FIELDS, *ef.params, *ef.grid]
    errors = []
    for i, name in enumerate(ef.pin):
        if name not in settable or (name == "replicates" and "replicates" not in doc.data):
            near = difflib.get_close_matches(name, settable, n=1, cutoff=0.5)
            hint = f"; did you mean {near[0]!r}?" if near else ""
            errors.append(
                ConfigError(
                    f"{name!r} is not a value this file sets (replicates, params or grid){hint}",
                    file=str(path),
                    line=doc.line_of(("pin", i)),
                    field=f"pin.{i}",
                )
            )
    raise_all(errors)


def _flow(v: Any) -> str:
    """A value as the file would write it: 45, 0.5, home1, [30, 60]."""
    if isinstance(v, list):
        return "[" + ", ".join(_flow(x) for x in v) + "]"
    if isinstance(v, dict):
        return "{" + ", ".join(f"{k}: {_flow(x)}" for k, x in v.items()) + "}"
    if isinstance(v, bool):
        return "true" if v else "false"
    return str(v)


def profile_lines(ef: ExperimentFile, doc: Located, path: Path, profile: Profile) -> list[str]:
    """One line per value the file sets explicitly that the profile changes ('params.timeout_s: 45 in the file,
    quick profile uses 60'), or would change but the file pins; none for the paper profile (the file itself)."""
    if profile != "quick":
        return []
    pinned = set(ef.pin)
    changed: list[tuple[tuple[str, ...], Any, Any, bool]] = []
    if ef.quick.replicates is not None and "replicates" in doc.data and ef.quick.replicates != ef.replicates:
        changed.append((("replicates",), ef.replicates, ef.quick.replicates, "replicates" in pinned))
    for k, v in ef.quick.params.items():
        if k in ef.params and ef.params[k] != v:
            changed.append((("params", k), ef.params[k], v, k in pinned))
    for k, v in ef.quick.grid.items():
        if k in ef.grid and ef.grid[k] != v:
            changed.append((("grid", k), ef.grid[k], v, k in pinned))
    out = []
    for loc, filed, quick, pin in changed:
        where = f"{path}:{doc.line_of(loc)}: {'.'.join(loc)}: {_flow(filed)} in the file, "
        out.append(
            where
            + (f"pinned (the quick profile would use {_flow(quick)})" if pin else f"quick profile uses {_flow(quick)}")
        )
    return out


def profile_changes(path: str | Path, profile: Profile) -> list[str]:
    """`profile_lines` of an experiment file read as is (no validation; [] if it does not read: the run's own
    load then reports the problem)."""
    try:
        p = resolve_experiment_path(path)
        doc = load_yaml(p)
        ef = ExperimentFile.model_validate(doc.data)
    except (ConfigError, ValidationError, OSError):
        return []
    return profile_lines(ef, doc, p, profile)


_WARNED: set[str] = set()  # warnings already printed by this process (validate loads a file once per profile)


def _warn_once(message: str) -> None:
    if message not in _WARNED:
        _WARNED.add(message)
        console.warn(message)


def _raw_param_errors(doc: Located, path: Path, profile: Profile) -> list[ConfigError]:
    """Best effort, when the top level is invalid: the task-parameter errors of the file as written too."""
    d = doc.data
    grid, params = d.get("grid") or {}, d.get("params") or {}
    if d.get("task") not in tasks() or not isinstance(grid, dict) or not isinstance(params, dict):
        return []
    if not all(isinstance(v, list) and v for v in grid.values()):
        return []
    try:
        model = _params_model(d["task"])
    except ConfigError:
        return []
    out: dict[str, ConfigError] = {}
    for combo in itertools.product(*grid.values()):
        cond = dict(zip(grid, combo, strict=True))
        try:
            model.model_validate({**params, **cond}, context={"experiment_file": str(path)})
        except ValidationError as e:
            for err in _param_errors(e, doc, path, cond, set(), "paper", valid_keys(model)):
                out.setdefault(str(err), err)
        except ConfigError as e:  # e.g. a broken arena file
            out.setdefault(str(e), e)
    return list(out.values())


def valid_keys(model: type[BaseModel]) -> list[str]:
    """What `--set` accepts: the top-level keys and the task's parameters."""
    return [*TOP_LEVEL_SETTABLE, *model.model_fields]


def unknown_key_message(name: str, valid: list[str]) -> str:
    """'unknown parameter 'x'; did you mean 'y'? valid: ...' (nearest match by difflib)."""
    near = difflib.get_close_matches(name, valid, n=1, cutoff=0.5)
    hint = f"; did you mean {near[0]!r}?" if near else ""
    return f"unknown parameter {name!r}{hint} valid: {', '.join(valid)}"


def _param_errors(
    e: ValidationError,
    doc: Located,
    path: Path,
    cond: dict[str, Any],
    set_keys: set[str],
    profile: Profile,
    valid: list[str],
) -> list[ConfigError]:
    """Locate each task-parameter error in the file (grid, quick.params or params) or in `--set`."""
    out: list[ConfigError] = []
    for one in e.errors():
        loc = tuple(one["loc"])
        name = loc[0] if loc else None
        field_path = ".".join(str(x) for x in loc)
        if one["type"] == "extra_forbidden":
            msg = unknown_key_message(str(name), valid) if len(loc) == 1 else "unknown parameter"
        else:
            msg = one["msg"].removeprefix("Value error, ")
        if one["type"] not in ("extra_forbidden", "missing") and "input" in one:
            msg = f"{msg} (got {one['input']!r})"
        if name in set_keys:
            out.append(ConfigError(msg, field=f"--set {field_path}"))
            continue
        if name in cond:
            section: tuple = ("grid", name)
            vals = (doc.data.get("grid") or {}).get(name) or []
            if cond[name] in vals:
                section = ("grid", name, vals.index(cond[name]))
            if profile == "quick" and name in ((doc.data.get("quick") or {}).get("grid") or {}):
                section = ("quick", "grid", name)
        elif profile == "quick" and name in ((doc.data.get("quick") or {}).get("params") or {}):
            section = ("quick", "params") + loc
        else:
            section = ("params",) + loc
        out.append(ConfigError(msg, file=str(path), line=doc.line_of(section), field=".".join(str(x) for x in section)))
    return out


def _params_model(task: str) -> type[TaskParams]:
    """The task's Params model; a registered module that is not there (a LEGBOTS_TASKS typo) is a ConfigError."""
    target = tasks()[task].params
    module = target.partition(":")[0]
    try:
        return load_params(task)
    except ImportError as e:
        if e.name and (module + ".").startswith(e.name + "."):  # the registered module itself is missing
            raise ConfigError(f"task {task!r}: no module {module!r} (check LEGBOTS_TASKS)", field="task") from None
        raise
    except AttributeError:
        raise ConfigError(
            f"task {task!r}: {target!r} does not exist (a task module needs Params)", field="task"
        ) from None
