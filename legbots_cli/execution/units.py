"""Expand a resolved experiment into units: grid conditions x replicates, each with a stable id and its own seed."""

from __future__ import annotations

import hashlib
import json

import numpy as np

from legbots_cli.config.experiment import Experiment
from legbots_cli.contracts import Unit


def unit_seed(root_seed: int, index: int) -> int:
    """The unit's seed: child `index` of SeedSequence(root_seed), independent of workers and time."""
    child = np.random.SeedSequence(root_seed, spawn_key=(index,))
    return int(child.generate_state(2, dtype=np.uint32).astype(np.uint64) @ np.array([1, 2**32], dtype=np.uint64))


def unit_hash(spec: dict) -> str:
    """12 hex digits of the SHA-256 of a unit's canonical JSON spec."""
    blob = json.dumps(spec, sort_keys=True, separators=(",", ":"), default=str).encode()
    return hashlib.sha256(blob).hexdigest()[:12]


def expand_units(exp: Experiment) -> list[Unit]:
    """All units of an experiment, condition-major, replicate-minor; index fixes the seed."""
    units: list[Unit] = []
    for ci, (cond, params) in enumerate(zip(exp.conditions, exp.condition_params, strict=True)):
        for r in range(exp.replicates):
            index = ci * exp.replicates + r
            seed = unit_seed(exp.seed, index)
            spec = {
                "experiment": exp.name,
                "task": exp.task,
                "params": params.model_dump(mode="json"),
                "replicate": r,
                "seed": seed,
            }
            units.append(
                Unit(
                    experiment=exp.name,
                    unit_id=unit_hash(spec),
                    index=index,
                    replicate=r,
                    seed=seed,
                    condition=dict(cond),
                    params=params,
                )
            )
    return units
