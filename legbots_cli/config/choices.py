"""The command line's choice options as Enums (typer lists and checks their values), each with the Literal it means."""

from __future__ import annotations

from enum import StrEnum
from typing import Literal

Profile = Literal["paper", "quick"]  # an experiment file's profile: the papers' sizes, or the quick one's
Executor = Literal["auto", "process", "pool", "ray"]  # what runs a run's units (execution/runner.plan_workers)


class ProfileChoice(StrEnum):
    """`--profile`."""

    paper = "paper"
    quick = "quick"

    def literal(self) -> Profile:
        return _PROFILES[self]


class ExecutorChoice(StrEnum):
    """`run --executor`: auto, process (in-process), pool or ray."""

    auto = "auto"
    process = "process"
    pool = "pool"
    ray = "ray"

    def literal(self) -> Executor:
        return _EXECUTORS[self]


class StreamExecutor(StrEnum):
    """`reproduce --executor`: pool (this machine's cores) or ray (a Ray cluster)."""

    pool = "pool"
    ray = "ray"


_PROFILES: dict[ProfileChoice, Profile] = {ProfileChoice.paper: "paper", ProfileChoice.quick: "quick"}
_EXECUTORS: dict[ExecutorChoice, Executor] = {
    ExecutorChoice.auto: "auto",
    ExecutorChoice.process: "process",
    ExecutorChoice.pool: "pool",
    ExecutorChoice.ray: "ray",
}
