"""Expand a resolved experiment into units: grid conditions x replicates, each with a stable id and its own seed."""

from __future__ import annotations

import hashlib
import json
from typing import Any

import numpy as np

from legbots_cli.config.experiment import Experiment
from legbots_cli.contracts import Unit


def condition_key(cell: dict[str, Any]) -> str:
    """The canonical text of a cell: its parameter values as sorted, compact JSON (what its seed is drawn from)."""
    return json.dumps(cell, sort_keys=True, separators=(",", ":"), default=str)


def unit_seed(root_seed: int, cell: dict[str, Any], replicate: int) -> int:
    """The unit's seed, from the root seed, its cell and its replicate alone.

    The cell's canonical JSON is hashed (SHA-256, four 32-bit words) into the spawn key of
    `SeedSequence(root_seed)`, followed by the replicate. The seed does not depend on the unit's position in
    the grid, the workers or the time: the same cell has the same seed in any grid that contains it, so one cell
    of a big run can be rerun alone, and a multiverse's universes share their condition seeds.
    """
    digest = hashlib.sha256(condition_key(cell).encode()).digest()
    words = tuple(int.from_bytes(digest[i : i + 4], "little") for i in range(0, 16, 4))
    child = np.random.SeedSequence(root_seed, spawn_key=(*words, replicate))
    return int(child.generate_state(2, dtype=np.uint32).astype(np.uint64) @ np.array([1, 2**32], dtype=np.uint64))


def seed_cell(exp: Experiment, params: dict[str, Any]) -> dict[str, Any]:
    """A condition's cell: the values of the experiment's seed keys (its grid knobs, whether from the file, the
    profile or `--set`, and kept when `--set` fixes a knob to one value), read from its validated parameters."""
    return {k: params[k] for k in exp.seed_keys if k in params}


def unit_hash(spec: dict) -> str:
    """12 hex digits of the SHA-256 of a unit's canonical JSON spec."""
    blob = json.dumps(spec, sort_keys=True, separators=(",", ":"), default=str).encode()
    return hashlib.sha256(blob).hexdigest()[:12]


def expand_units(exp: Experiment) -> list[Unit]:
    """All units of an experiment, condition-major, replicate-minor; the cell and replicate fix the seed."""
    units: list[Unit] = []
    for ci, (cond, params) in enumerate(zip(exp.conditions, exp.condition_params, strict=True)):
        dumped = params.model_dump(mode="json")
        cell = seed_cell(exp, dumped)
        for r in range(exp.replicates):
            index = ci * exp.replicates + r
            seed = unit_seed(exp.seed, cell, r)
            spec = {
                "experiment": exp.name,
                "task": exp.task,
                "params": dumped,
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
