"""Hybrid coordination node and hierarchy (Carreras, Batlle, Ridao & Yuh 2005), as used by the sea-star paper.

Seed 000_c9ea17c6a866ab49.txt (Prihastono et al. 2012), Fig. 7, gives the node as an image; the seeds' README
states Carreras's definition over a dominant response (v_d, a_d) and a non-dominant one (v_nd, a_nd), k >= 1:

    a = min(1, a_d + a_nd (1 - a_d)^k)
    v = (a_d v_d + a_nd (1 - a_d)^k v_nd) / a,   scaled back to |v| <= 1 when larger.

With a_d = 1 the node is purely competitive; with a_d = 0 it passes the non-dominant response through. Here the
motor vector is (v, omega) and |v| is its Euclidean norm. A hierarchy folds the node from the lowest-priority
behaviour upwards, so the highest priority is dominant at the top (stop > avoid > search > wander).
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from legbots_cli.coordination.types import INACTIVE, Response


def hybrid_node(dominant: Response, non_dominant: Response, k: int = 1) -> Response:
    """Combine two responses with one Carreras node (k: how sharply the dominant one suppresses)."""
    if k < 1:
        raise ValueError(f"k must be an integer >= 1, got {k}")
    a_d, a_nd = dominant.activation, non_dominant.activation
    w_nd = a_nd * (1.0 - a_d) ** k
    a = min(1.0, a_d + w_nd)
    if a <= 0.0:
        return INACTIVE
    v = (a_d * dominant.v + w_nd * non_dominant.v) / a
    omega = (a_d * dominant.omega + w_nd * non_dominant.omega) / a
    norm = math.hypot(v, omega)
    if norm > 1.0:
        v, omega = v / norm, omega / norm
    return Response(v=v, omega=omega, activation=a)


def hierarchy(responses: Sequence[Response], k: int = 1) -> Response:
    """Fold nodes over responses given highest priority first: node(r0, node(r1, node(r2, ...)))."""
    out = INACTIVE
    for r in reversed(responses):
        out = hybrid_node(r, out, k)
    return out


def hybrid_node_vector(
    v_d: np.ndarray, a_d: float, v_nd: np.ndarray, a_nd: float, k: int = 1
) -> tuple[np.ndarray, float, float, float]:
    """The same Carreras node over control vectors of any length (the sea-star's forward, lateral, turn).

    Returns (v, a, c_d, c_nd): the output vector and activation, and the coefficients with which the dominant and
    the non-dominant input vectors enter v (v = c_d v_d + c_nd v_nd, the unit-norm scaling included)."""
    if k < 1:
        raise ValueError(f"k must be an integer >= 1, got {k}")
    w_nd = a_nd * (1.0 - a_d) ** k
    a = min(1.0, a_d + w_nd)
    if a <= 0.0:
        return np.zeros_like(np.asarray(v_d, dtype=np.float64)), 0.0, 0.0, 0.0
    c_d, c_nd = a_d / a, w_nd / a
    v = c_d * np.asarray(v_d, dtype=np.float64) + c_nd * np.asarray(v_nd, dtype=np.float64)
    norm = float(np.linalg.norm(v))
    if norm > 1.0:
        v, c_d, c_nd = v / norm, c_d / norm, c_nd / norm
    return v, a, c_d, c_nd


def hierarchy_vector(
    vectors: Sequence[np.ndarray], activations: Sequence[float], k: int = 1
) -> tuple[np.ndarray, float, np.ndarray]:
    """Fold vector nodes over behaviours given highest priority first; returns (v, a, contributions).

    contributions[i] is the coefficient of behaviour i's vector in the output (v = sum_i c_i v_i): 0 for a
    behaviour that the ones above it suppress completely."""
    n = len(vectors)
    if n == 0 or len(activations) != n:
        raise ValueError("need one activation per vector and at least one behaviour")
    v = np.zeros_like(np.asarray(vectors[0], dtype=np.float64))
    a = 0.0
    contrib = np.zeros(n, dtype=np.float64)
    for i in range(n - 1, -1, -1):
        v, a, c_d, c_nd = hybrid_node_vector(vectors[i], float(activations[i]), v, a, k)
        contrib *= c_nd
        contrib[i] = c_d
    return v, a, contrib
