"""The per-unit timeout: from a task's cost estimate with a wide margin, or `--unit-timeout S` (0: none)."""

from __future__ import annotations

from legbots_cli.contracts import TaskParams
from legbots_cli.registry import load_task

FLOOR_S: float = 600.0  # every unit may take this long whatever its cost (start-up, a cold cache, a loaded machine), s
MARGIN: float = 10.0  # times the task's measured seconds per cost unit: the headroom over a typical unit
DEFAULT_SECONDS_PER_COST: float = 10.0  # for a task that states no SECONDS_PER_COST (e.g. a plugin's), s per cost unit


def default_timeout_s(task: str, params: TaskParams) -> float:
    """FLOOR_S + MARGIN x the task's `SECONDS_PER_COST` x its `cost(params)` (else its episodes), s.

    `SECONDS_PER_COST` is an upper bound measured on the reference machine (reports/bench/reproduce.csv and the
    quick profile's manifests), so a unit that takes ten times its usual time plus ten minutes is taken as hung."""
    spec = load_task(task)
    per = spec.seconds_per_cost if spec.seconds_per_cost is not None else DEFAULT_SECONDS_PER_COST
    return FLOOR_S + MARGIN * per * spec.unit_cost(params)


def unit_timeout_s(task: str, params: TaskParams, given: float | None) -> float | None:
    """A unit's timeout, s: `--unit-timeout` when given (0: no limit, None returned), else the default."""
    if given is None:
        return default_timeout_s(task, params)
    return given if given > 0 else None


def describe_timeout(task: str, paper: list[TaskParams], quick: list[TaskParams]) -> str:
    """One line for `legbots describe`: the default timeout of each profile's longest unit, and the rule."""
    spec = load_task(task)
    per = spec.seconds_per_cost if spec.seconds_per_cost is not None else DEFAULT_SECONDS_PER_COST
    longest = [max((default_timeout_s(task, p) for p in ps), default=FLOOR_S) for ps in (paper, quick)]
    return (
        f"unit timeout: paper {longest[0]:.0f} s, quick {longest[1]:.0f} s for the longest unit (the default: "
        f"{FLOOR_S:.0f} s + {MARGIN:g} x {per:g} s x the unit's cost estimate; --unit-timeout S on run and "
        "reproduce, 0: none; it applies to units in worker processes)"
    )
