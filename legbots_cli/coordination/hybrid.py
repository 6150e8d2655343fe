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
