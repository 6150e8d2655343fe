"""Verdicts under a last-digit perturbation: does a committed verdict survive what another CPU would change?

A run's **perturbed twin** is a complete run of the same experiment, root seed, profile and resolved configuration
made with `LEGBOTS_PHYSICS_PERTURBATION_M` set (sim/perturbation.py), found beside it under runs/<experiment>/.
Its findings are built by the same reporter, and each of the run's verdicts is shown with the twin's (issue 18:
a verdict that a change of CPU flips is not a finding, and the report says so beside it).
"""

from __future__ import annotations

import tempfile
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from legbots_cli.config.errors import ConfigError
from legbots_cli.report.base import RunData, Section
from legbots_cli.results.manifest import load_manifest


@dataclass(frozen=True)
class Twin:
    """The perturbed twin of a run and the verdict text of each of its findings, by claim."""

    run: RunData
    perturbation_m: float
    verdicts: dict[str, str]

    def note(self, claim: str, verdict: str) -> str:
        """'same' or 'flips to <verdict>' for one finding ('n/a' when the twin has no such claim); verdicts are
        compared by their label (an inconclusive verdict's power may move a little and is not a flip)."""
        other = self.verdicts.get(claim)
        if other is None:
            return "n/a"
        return "same" if other.split(" (")[0] == verdict.split(" (")[0] else f"flips to {other}"


def is_perturbed(run: RunData) -> bool:
    """The run was made under the test-only physics perturbation."""
    return bool(run.manifest.get("physics_perturbation_m"))


def _same_design(a: RunData, b: RunData) -> bool:
    ma, mb = a.manifest, b.manifest
    keys = ("experiment", "root_seed", "profile", "n_units")
    return all(ma.get(k) == mb.get(k) for k in keys) and a.config == b.config


def find_twin(run: RunData) -> RunData | None:
    """The newest complete perturbed run of the same design beside `run` (None when there is none)."""
    if is_perturbed(run):
        return None
    found = None
    for m in sorted(run.path.parent.glob("*/manifest.json")):
        cand = m.parent
        if cand == run.path:
            continue
        try:
            if load_manifest(cand).get("status") != "complete":
                continue
            other = RunData(cand)
            if is_perturbed(other) and _same_design(run, other):
                found = other
        except ConfigError:
            continue
    return found


def twin_of(run: RunData, build: Callable[[RunData, Path], Section]) -> Twin | None:
    """Build the twin's findings with the run's own reporter (its figures go to a scratch folder)."""
    twin = find_twin(run)
    if twin is None:
        return None
    with tempfile.TemporaryDirectory() as tmp:
        section = build(twin, Path(tmp))
    return Twin(twin, float(twin.manifest["physics_perturbation_m"]), {f.claim: f.text() for f in section.findings})
