"""How robust a verdict is across a multiverse: 'held in k of K universes' or 'depends on: arena (held 2 of 5)'.

An assumption is one a verdict depends on when two universes that differ in that assumption alone give the claim
different verdicts (verdicts compared by label: an inconclusive verdict's power moving is no change). Multiverse
analysis: Steegen et al. (2016); the specification curve: Simonsohn, Simmons and Nelson (2020).
"""

from __future__ import annotations

import json
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from legbots_cli.report.verdicts import HELD

COMBINATION = "a combination of assumptions"  # verdicts differ, but no single assumption alone flips them


def verdict_label(text: str) -> str:
    """'inconclusive (power 46 % ...)' -> 'inconclusive'."""
    return text.split(" (")[0].strip()


@dataclass(frozen=True)
class Robustness:
    """One claim across the universes that produced it."""

    chosen: str  # the chosen universe's verdict label
    same: int  # universes with the chosen verdict
    held: int  # universes where the claim held
    total: int  # universes with a verdict for the claim
    depends: tuple[str, ...]  # assumptions that alone flip the verdict ('' : none)

    @property
    def robust(self) -> bool:
        return self.same == self.total

    def text(self) -> str:
        """'held in 5 of 5 universes', or 'depends on: arena, wander (held 2 of 5)'."""
        if self.robust:
            return f"{self.chosen} in {self.same} of {self.total} universes"
        return f"depends on: {', '.join(self.depends) or COMBINATION} (held {self.held} of {self.total})"


def _differ(a: Mapping[str, Any], b: Mapping[str, Any]) -> set[str]:
    """The assumptions two universes set differently (a missing one is at its chosen value)."""
    keys = set(a) | set(b)
    canon = lambda m, k: json.dumps(m.get(k), sort_keys=True, default=str)  # noqa: E731
    return {k for k in keys if canon(a, k) != canon(b, k)}


def robustness(
    labels: Mapping[str, str], changes: Mapping[str, Mapping[str, Any]], chosen: str, order: list[str] | None = None
) -> Robustness:
    """A claim's robustness from its verdict label per universe (`labels`: universe id -> label; universes without
    one are left out), each universe's changed assumptions (`changes`: id -> {assumption: value}) and the chosen
    universe's id. `order`: the assumptions in the order to name them (default: sorted)."""
    if chosen not in labels:
        raise ValueError(f"the chosen universe {chosen!r} has no verdict for this claim")
    ids = list(labels)
    ref = verdict_label(labels[chosen])
    flips: set[str] = set()
    for i, u in enumerate(ids):
        for v in ids[i + 1 :]:
            diff = _differ(changes.get(u, {}), changes.get(v, {}))
            if len(diff) == 1 and verdict_label(labels[u]) != verdict_label(labels[v]):
                flips |= diff
    rank = {k: i for i, k in enumerate(order or [])}
    depends = tuple(sorted(flips, key=lambda k: (rank.get(k, len(rank)), k)))
    same = sum(verdict_label(t) == ref for t in labels.values())
    held = sum(verdict_label(t) == HELD for t in labels.values())
    return Robustness(ref, same, held, len(labels), depends)
