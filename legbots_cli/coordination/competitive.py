"""Competitive coordination over control vectors (subsumption-like; Brooks 1986, as Carreras et al. 2005 contrast it
with their hybrid node): the highest-priority active behaviour drives alone, the others are suppressed."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np


def competitive_vector(
    vectors: Sequence[np.ndarray], activations: Sequence[float], threshold: float = 0.0
) -> tuple[np.ndarray, float, np.ndarray]:
    """Behaviours given highest priority first; the first with activation > threshold wins outright.

    Returns (v, a, contributions) like coordination.hybrid.hierarchy_vector: the winner's vector and activation,
    contribution 1 for the winner and 0 for every other behaviour (all zero when none is active)."""
    n = len(vectors)
    if n == 0 or len(activations) != n:
        raise ValueError("need one activation per vector and at least one behaviour")
    contrib = np.zeros(n, dtype=np.float64)
    for i, a in enumerate(activations):
        if a > threshold:
            contrib[i] = 1.0
            return np.asarray(vectors[i], dtype=np.float64).copy(), float(a), contrib
    return np.zeros_like(np.asarray(vectors[0], dtype=np.float64)), 0.0, contrib
