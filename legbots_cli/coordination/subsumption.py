"""Subsumption coordinator (Brooks 1986; Wicaksono et al. 2011, sec. 3.1 pseudocode): one behaviour at a time.

IF distance sensors near the obstacle      THEN avoid
ELSE IF light sensors very near the candle THEN stop
ELSE IF light sensors near the candle      THEN move towards the candle (search target)
ELSE wander
"""

from __future__ import annotations

from collections.abc import Sequence

from legbots_cli.coordination.types import Decision, Response

PRIORITY: tuple[str, ...] = ("avoid", "stop", "seek", "wander")  # highest first, as in the sec. 3.1 pseudocode


def select(ordered: Sequence[tuple[str, Response]]) -> Decision:
    """The first released behaviour in priority order subsumes all below it; its motor vector drives the wheels."""
    for name, response in ordered:
        if response.active:
            left, right = response.wheels()
            weights = {n: (1.0 if n == name else 0.0) for n, _ in ordered}
            return Decision(left=left, right=right, behavior=name, weights=weights, stop=(name == "stop"))
    weights = {n: 0.0 for n, _ in ordered}
    return Decision(left=0.0, right=0.0, behavior="none", weights=weights, stop=False)


def subsumption(avoid: Response, stop: Response, seek: Response, wander: Response) -> Decision:
    """Sec. 3.1: avoid > stop > search target > wander, exactly one behaviour applied per control step."""
    return select((("avoid", avoid), ("stop", stop), ("seek", seek), ("wander", wander)))
