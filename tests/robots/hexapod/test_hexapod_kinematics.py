"""Known-answer and identity tests of the hexapod kinematics (thesis 003, eqs. 3.1-3.20)."""

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from legbots_cli.robots.hexapod.geometry import load_geometry
from legbots_cli.robots.hexapod.kinematics import (
    UnreachableError,
    body_fk,
    leg_fk,
    leg_ik,
    leg_to_world,
    rotation,
    world_ik,
    world_to_leg,
)

G = load_geometry()


def _random_reachable(rng: np.random.Generator, n: int) -> np.ndarray:
    """n random robot configurations inside the IK's domain (feet outward of the femur joints) -> leg vectors."""
    out = np.empty((0, 6, 3))
    while len(out) < n:
        out = np.concatenate([out, _draw(rng, 4 * n)])
    return out[:n]


def _draw(rng: np.random.Generator, n: int) -> np.ndarray:
    a = G.mount_angles_rad
    q = np.empty((n, 6, 3))
    q[..., 0] = a + rng.uniform(-1.0, 1.0, size=(n, 6))
    q[..., 1] = rng.uniform(-1.2, 1.0, size=(n, 6))
    q[..., 2] = rng.uniform(0.2, 2.6, size=(n, 6))
    p = leg_fk(q, G)
    l0, l1, l2 = G.lengths
    rho = l0 + l1 * np.cos(q[..., 1]) + l2 * np.cos(q[..., 1] + q[..., 2])  # signed reach along theta1
    keep = np.all(rho > l0 + 0.005, axis=1)
    return p[keep]


def test_fk_of_ik_is_identity_on_random_reachable_feet_all_legs():
    rng = np.random.default_rng(7)
    p = _random_reachable(rng, 5000)
    q = leg_ik(p, G)
    np.testing.assert_allclose(leg_fk(q, G), p, atol=1e-12)


def test_ik_of_fk_recovers_angles_in_the_thesis_branch():
    # elbow-up branch of (3.16)-(3.20): theta3 in (0, pi), foot outward of the femur joint
    q = np.array(
        [
            [0.5236, -0.4593, 1.8850],
            [1.5708, -0.2, 2.0],
            [2.618, 0.3, 1.2],
            [-2.618, -1.0, 2.5],
            [-1.5708, 0.0, 1.5708],
            [-0.5236, -1.8928, 2.8055],
        ]
    )
    np.testing.assert_allclose(leg_ik(leg_fk(q, G), G), q, atol=1e-12)


def test_fk_known_answer_straight_leg():
    q = np.zeros((6, 3))
    q[:, 0] = G.mount_angles_rad
    p = leg_fk(q, G)
    reach = G.legs.coxa_m + G.legs.femur_m + G.legs.tibia_m
    np.testing.assert_allclose(np.hypot(p[:, 0], p[:, 1]), reach)
    np.testing.assert_allclose(p[:, 2], 0.0, atol=1e-15)
    # femur horizontal, knee bent 90 deg: the tibia hangs straight down
    q[:, 2] = np.pi / 2
    p = leg_fk(q, G)
    np.testing.assert_allclose(np.hypot(p[:, 0], p[:, 1]), G.legs.coxa_m + G.legs.femur_m)
    np.testing.assert_allclose(p[:, 2], -G.legs.tibia_m)


def test_vectorised_over_time_and_legs():
    rng = np.random.default_rng(3)
    p = _random_reachable(rng, 300).reshape(30, 10, 6, 3)
    q = leg_ik(p, G)
    assert q.shape == (30, 10, 6, 3)
    np.testing.assert_allclose(leg_ik(p[4, 7], G), q[4, 7])


@pytest.mark.parametrize("leg", [1, 2, 3, 4, 5, 6])
def test_unreachable_far_raises_naming_the_leg(leg):
    p = leg_fk(np.tile([[0.0, -0.4, 2.0]], (6, 1)) + np.c_[G.mount_angles_rad, np.zeros((6, 2))], G)
    a = G.mount_angles_rad[leg - 1]
    p[leg - 1] = [0.5 * np.cos(a), 0.5 * np.sin(a), -0.05]
    with pytest.raises(UnreachableError, match=f"leg {leg}: foot target") as e:
        leg_ik(p, G)
    assert isinstance(e.value, ValueError)
    assert e.value.leg == leg
    assert "exceeds l1 + l2" in str(e.value)


def test_unreachable_near_and_inside_coxa_raise():
    p = leg_fk(np.c_[G.mount_angles_rad, np.full(6, -0.4), np.full(6, 2.0)], G)
    q = p.copy()
    q[2] = [0.0, 0.0, -0.01]  # under the hip: horizontally inside the coxa
    with pytest.raises(UnreachableError, match="leg 3: .*inside the coxa"):
        leg_ik(q, G)
    a = G.mount_angles_rad[4]
    r = G.legs.coxa_m + 0.01
    q = p.copy()
    q[4] = [r * np.cos(a), r * np.sin(a), 0.0]  # 1 cm from the femur axis: nearer than l2 - l1
    with pytest.raises(UnreachableError, match=r"leg 5: .*below \|l2 - l1\|"):
        leg_ik(q, G)


def test_rotation_matches_scipy_zyx():
    rng = np.random.default_rng(1)
    rpy = rng.uniform(-1, 1, size=(50, 3))
    ref = Rotation.from_euler("xyz", rpy).as_matrix()  # extrinsic x, y, z = Rz Ry Rx
    np.testing.assert_allclose(rotation(rpy), ref, atol=1e-12)


def test_trunk_transform_known_answers():
    tips = body_fk(np.c_[G.mount_angles_rad, np.full(6, -0.45), np.full(6, 2.1)], G)  # in {O'}
    # level trunk at the origin: leg vector = tip - P_i  (3.4)
    np.testing.assert_allclose(world_to_leg(tips, np.zeros(6), G), tips - G.hips, atol=1e-15)
    # trunk translated: subtract OO'
    pose = np.array([0.3, -0.2, 0.09, 0, 0, 0])
    np.testing.assert_allclose(world_to_leg(tips + pose[:3], pose, G), tips - G.hips, atol=1e-15)
    # trunk yawed by +90 deg: a world +y offset is the trunk's +x
    pose = np.array([0, 0, 0, 0, 0, np.pi / 2])
    one = np.tile([[0.0, 1.0, 0.0]], (6, 1))
    np.testing.assert_allclose(world_to_leg(one, pose, G) + G.hips, np.tile([[1.0, 0, 0]], (6, 1)), atol=1e-15)


def test_world_ik_with_tilted_trunk_round_trips():
    rng = np.random.default_rng(5)
    p = _random_reachable(rng, 100)
    pose = np.c_[rng.uniform(-1, 1, (100, 2)), rng.uniform(0.05, 0.1, 100), rng.uniform(-0.3, 0.3, (100, 3))]
    tips = leg_to_world(p, pose, G)
    q = world_ik(tips, pose, G)
    np.testing.assert_allclose(leg_to_world(leg_fk(q, G), pose, G), tips, atol=1e-12)
