"""Motor-schema coordinator (Arkin 1987; Wicaksono et al. 2011, secs. 2.1 and 3.1): a gain-weighted vector sum.

Every released behaviour contributes its motor vector (v, omega) times gain x activation; the sum is
translated to wheel speeds (scaled back into [-1, 1] when larger).  The stop schema's contribution, once
released ("light sensors very near the candle"), is the braking vector that cancels all the others, so the
robot halts.  Wandering is always computed, as in the sec. 3.1 pseudocode.
"""

from __future__ import annotations

from collections.abc import Mapping

from legbots_cli.coordination.types import Decision, Response, wheel_commands


def blend(responses: Mapping[str, Response], gains: Mapping[str, float], stop_name: str = "stop") -> Decision:
    """Sum gain_i * activation_i * (v_i, omega_i) over the behaviours (in the mapping's order); stop brakes to zero."""
    weights = {name: float(gains.get(name, 0.0)) * r.activation for name, r in responses.items()}
    if stop_name in responses and responses[stop_name].active:
        return Decision(left=0.0, right=0.0, behavior=stop_name, weights=weights, stop=True)
    v = sum(weights[n] * r.v for n, r in responses.items())
    omega = sum(weights[n] * r.omega for n, r in responses.items())
    left, right = wheel_commands(v, omega)
    # the largest contributor by the length of its weighted motor vector (first one wins a tie)
    best, best_len = "none", 0.0
    for n, r in responses.items():
        length = weights[n] * (r.v * r.v + r.omega * r.omega) ** 0.5
        if length > best_len:
            best, best_len = n, length
    return Decision(left=left, right=right, behavior=best, weights=weights, stop=False)


def motor_schema(
    avoid: Response, stop: Response, seek: Response, wander: Response, gains: Mapping[str, float]
) -> Decision:
    """Sec. 3.1 motor schema over avoid, stop, search target and wander with the given gains."""
    return blend({"avoid": avoid, "stop": stop, "seek": seek, "wander": wander}, gains)
