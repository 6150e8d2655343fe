"""Sea-star leg IK/FK: hand-computed poses, FK(IK(p)) == p, reachability errors."""

import math

import numpy as np
import pytest

from legbots_cli.robots.seastar.geometry import N_LEGS, load_geometry
from legbots_cli.robots.seastar.kinematics import (
    UnreachableError,
    body_fk,
    body_ik,
    leg_fk,
    leg_ik,
    rest_angles,
)

G = load_geometry()
L0, L1, L2 = (float(v) for v in G.lengths)


def _all_legs(p):
    return np.tile(np.asarray(p, dtype=float), (N_LEGS, 1))


def test_fk_hand_computed_straight_leg_and_vertical_tibia():
    assert np.allclose(leg_fk(np.zeros((N_LEGS, 3)), G), _all_legs([L0 + L1 + L2, 0.0, 0.0]))
    q = _all_legs([0.0, 0.0, math.pi / 2])
    assert np.allclose(leg_fk(q, G), _all_legs([L0 + L1, 0.0, -L2]))


def test_ik_hand_computed_pose():
    # foot straight below the knee with the femur level, the leg yawed by 30 deg: q = (30 deg, 0, 90 deg)
    rho = L0 + L1
    p = _all_legs([rho * math.cos(math.radians(30)), rho * math.sin(math.radians(30)), -L2])
    q = leg_ik(p, G)
    assert np.allclose(q, _all_legs([math.radians(30), 0.0, math.pi / 2]), atol=1e-12)


def test_rest_posture_is_the_geometry_file_stance():
    q = rest_angles(G)
    assert np.allclose(body_fk(q, G), G.rest_feet, atol=1e-12)
    assert np.allclose(q[:, 0], 0.0, atol=1e-12)  # feet radially out: no hip yaw
    # all five legs identical by symmetry
    assert np.allclose(q, q[0], atol=1e-12)


def test_fk_of_ik_is_identity_on_random_reachable_feet():
    rng = np.random.default_rng(9)
    feet = G.rest_feet[None] + rng.uniform(-0.03, 0.03, size=(500, N_LEGS, 3)) * np.array([1.0, 1.0, 0.5])
    q = body_ik(feet, G)
    assert np.allclose(body_fk(q, G), feet, atol=1e-10)


def test_unreachable_far_target_names_leg_and_reason():
    p = _all_legs([0.10, 0.0, -0.065])
    p[2] = [L0 + L1 + L2 + 0.01, 0.0, 0.0]
    with pytest.raises(UnreachableError) as e:
        leg_ik(p, G)
    assert e.value.leg == 2 and "exceeds l1 + l2" in str(e.value)


def test_unreachable_hip_yaw_beyond_50_deg():
    rho = L0 + L1
    a = math.radians(55.0)
    p = _all_legs([rho * math.cos(a), rho * math.sin(a), -L2])
    with pytest.raises(UnreachableError, match=r"hip angle 55.0 deg is outside its range \[-50, 50\]"):
        leg_ik(p, G)
    assert np.allclose(leg_ik(p, G, check=False)[:, 0], a)


def test_ik_with_kept_leg_frames_is_the_ik_bit_for_bit() -> None:
    """A walking robot's kept leg_frames give the same joint angles as computing the frames each call."""
    from legbots_cli.robots.seastar.kinematics import body_ik, leg_frames

    g = load_geometry()
    feet = g.rest_feet + np.random.default_rng(3).uniform(-0.01, 0.01, size=(7, 5, 3))
    assert body_ik(feet, g, check=False, frames=leg_frames(g)).tobytes() == body_ik(feet, g, check=False).tobytes()
