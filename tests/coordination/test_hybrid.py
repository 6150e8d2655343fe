"""Carreras hybrid node: hand-computed outputs, the competitive and pass-through limits, the hierarchy fold."""

import math

import pytest

from legbots_cli.coordination.hybrid import hierarchy, hybrid_node
from legbots_cli.coordination.types import Response


def test_dominant_fully_active_is_competitive() -> None:
    out = hybrid_node(Response(0.2, -0.4, 1.0), Response(0.9, 0.3, 0.8), k=1)
    assert (out.v, out.omega, out.activation) == pytest.approx((0.2, -0.4, 1.0))


def test_inactive_dominant_passes_non_dominant_through() -> None:
    out = hybrid_node(Response(0.2, -0.4, 0.0), Response(0.5, 0.3, 0.6), k=2)
    assert (out.v, out.omega, out.activation) == pytest.approx((0.5, 0.3, 0.6))


def test_hand_computed_node() -> None:
    # a_d = 0.5, a_nd = 0.8, k = 2: w = 0.8 * 0.25 = 0.2, a = 0.7
    # v = (0.5*0.4 + 0.2*0.1)/0.7 = 0.22/0.7; omega = (0.5*0.2 + 0.2*(-0.5))/0.7 = 0
    out = hybrid_node(Response(0.4, 0.2, 0.5), Response(0.1, -0.5, 0.8), k=2)
    assert out.activation == pytest.approx(0.7)
    assert out.v == pytest.approx(0.22 / 0.7) and out.omega == pytest.approx(0.0)


def test_large_vectors_are_scaled_to_unit_norm() -> None:
    out = hybrid_node(Response(1.0, 1.0, 0.6), Response(1.0, 1.0, 1.0), k=1)
    assert math.hypot(out.v, out.omega) == pytest.approx(1.0)
    assert out.activation == pytest.approx(1.0)


def test_k_must_be_positive() -> None:
    with pytest.raises(ValueError):
        hybrid_node(Response(0, 0, 0), Response(0, 0, 0), k=0)


def test_hierarchy_folds_from_the_bottom() -> None:
    stop, avoid, wander = Response(0.0, 0.0, 0.0), Response(0.1, 0.6, 0.5), Response(0.5, 0.0, 1.0)
    out = hierarchy([stop, avoid, wander], k=1)
    ref = hybrid_node(stop, hybrid_node(avoid, hybrid_node(wander, Response(0, 0, 0))))
    assert (out.v, out.omega, out.activation) == pytest.approx((ref.v, ref.omega, ref.activation))
    # avoid (a=0.5) dominates wander: w = 1 * 0.5 = 0.5, a = 1 -> v = 0.05 + 0.25, omega = 0.3
    assert (out.v, out.omega) == pytest.approx((0.3, 0.3))
