"""Holm's step-down adjustment over a family of p-values (Holm 1979): the golden checks' and the reports' one Holm."""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np


def holm(p_values: Sequence[float]) -> list[float]:
    """Holm step-down adjusted p-values: sort the m finite p-values, p_(i) adjusted = max_{j <= i} min(1, (m - j + 1)
    p_(j)); NaN stays NaN and is not counted in the family (ties keep their order)."""
    p = np.asarray(p_values, float)
    ok = np.flatnonzero(np.isfinite(p))
    out = np.full(p.size, math.nan)
    m = ok.size
    running = 0.0
    for rank, i in enumerate(ok[np.argsort(p[ok], kind="stable")]):
        running = max(running, min(1.0, (m - rank) * p[i]))
        out[i] = running
    return [float(x) for x in out]
