"""The last-digit physics perturbation: a test-only knob that stands in for another CPU (issue 18, tests/golden).

PyBullet's results differ in their last digits across CPUs, and learning and legged walking amplify that. Setting
`LEGBOTS_PHYSICS_PERTURBATION_M` to a tiny distance (the golden tests use 1e-9 m) shifts every body the World
places (`load_urdf`, `reset_base`) by that distance in x and y: a deterministic last-digit change of the physics
that a golden comparison must survive. Unset (the default, and always in a real run) it changes nothing.
"""

from __future__ import annotations

import math
import os

ENV_VAR = "LEGBOTS_PHYSICS_PERTURBATION_M"
MAX_PERTURBATION_M = 1e-6  # larger than this is not a last-digit change any more, m


def perturbation_m() -> float:
    """The active perturbation distance, m (0.0 when the variable is unset or empty)."""
    raw = os.environ.get(ENV_VAR, "").strip()
    if not raw:
        return 0.0
    try:
        value = float(raw)
    except ValueError:
        raise ValueError(f"{ENV_VAR}={raw!r}: not a number (a distance in m, e.g. 1e-9)") from None
    if not (math.isfinite(value) and 0.0 <= abs(value) <= MAX_PERTURBATION_M):
        raise ValueError(f"{ENV_VAR}={raw!r}: must be a distance of at most {MAX_PERTURBATION_M:g} m")
    return value


def shifted(position: tuple[float, ...]) -> tuple[float, ...]:
    """`position` moved by the active perturbation in x and y (unchanged when none is active)."""
    d = perturbation_m()
    if d == 0.0:
        return position
    x, y, *rest = position
    return (x + d, y + d, *rest)
