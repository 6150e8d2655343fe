"""Five-leg ripple gait: the phase schedule keeps >= 3 feet down, stance feet stay put, commands scale."""

import numpy as np
import pytest

from legbots_cli.robots.seastar.gait import (
    RippleGait,
    Twist,
    carry,
    command_twist,
    gait_count,
    max_speed_m_s,
    max_turn_rad_s,
    plan,
    schedule,
    se2_step,
    stance_time_s,
)
from legbots_cli.robots.seastar.geometry import N_LEGS, load_geometry
from legbots_cli.robots.seastar.kinematics import body_ik

G = load_geometry()
DT = 1.0 / 60.0


def test_gait_count_formula():
    assert gait_count(5) == 362880  # (2*5 - 1)! as in the paper
    assert gait_count(1) == 1 and gait_count(3) == 120
    with pytest.raises(ValueError):
        gait_count(0)


def test_schedule_three_feet_down_and_swing_legs_never_neighbours():
    phase = np.linspace(0.0, 1.0, 20001, endpoint=False)
    swing, _ = schedule(phase, G)
    assert (~swing).sum(axis=1).min() >= 3
    assert swing.sum(axis=1).max() == 2
    for row in swing[swing.sum(axis=1) == 2]:
        i, j = np.flatnonzero(row)
        assert (j - i) % N_LEGS not in (1, N_LEGS - 1)  # FC-FR-BR-BL-FL-FC are the neighbours
    assert np.allclose(swing.mean(axis=0), G.gait.swing_fraction, atol=1e-3)  # each leg swings its share


def test_command_of_one_is_the_largest_stride():
    tw = command_twist(1.0, 0.0, 0.0, G)
    assert tw.vx_m_s == pytest.approx(G.stance.max_stride_m / stance_time_s(G))
    assert command_twist(0.0, 0.0, 1.0, G).wz_rad_s == pytest.approx(max_turn_rad_s(G))
    mixed = command_twist(1.0, 1.0, 1.0, G).as_array()
    p = G.rest_feet[:, :2]
    foot_v = np.hypot(mixed[0] - mixed[2] * p[:, 1], mixed[1] + mixed[2] * p[:, 0])
    assert foot_v.max() == pytest.approx(max_speed_m_s(G))  # scaled down together
    assert command_twist(5.0, 0.0, 0.0, G) == tw  # clipped to [-1, 1]


def test_se2_step_exact_arc():
    d, th = se2_step(np.array([0.1, 0.0, 0.5]), np.pi)  # half a circle of radius 0.2
    assert th == pytest.approx(np.pi / 2 * 1.0)
    assert np.allclose(d, [0.2 * np.sin(np.pi / 2), 0.2 * (1 - np.cos(np.pi / 2))])
    pts = np.array([[1.0, 0.0]])
    assert np.allclose(carry(carry(pts, np.array([0.1, 0.2, 0.3]), 0.7), np.array([0.1, 0.2, 0.3]), -0.7), pts)


@pytest.mark.parametrize("cmd", [(1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1), (0.5, 0.3, -0.4)])
def test_plan_keeps_stance_feet_fixed_on_the_ground_and_reachable(cmd):
    tw = command_twist(*cmd, G)
    t, feet, swing = plan(G, tw, 4.0, DT)
    assert (~swing).sum(axis=1).min() >= 3
    q = body_ik(feet, G)  # raises if any target leaves the workspace or the +-50 deg hip range
    assert np.isfinite(q).all()
    # integrate the planned body pose and check stance feet do not move in the world after the first cycle
    xi = tw.as_array()
    poses = []
    x = np.zeros(2)
    yaw = 0.0
    for _ in range(t.size):
        poses.append((x.copy(), yaw))
        d, th = se2_step(xi, DT)
        c, s = np.cos(yaw), np.sin(yaw)
        x = x + np.array([c * d[0] - s * d[1], s * d[0] + c * d[1]])
        yaw += th

    def world(k, leg):
        (px, py), a = poses[k]
        b = feet[k, leg, :2]
        return np.array([px + np.cos(a) * b[0] - np.sin(a) * b[1], py + np.sin(a) * b[0] + np.cos(a) * b[1]])

    steady = t >= G.gait.period_s * 1.5
    for leg in range(N_LEGS):
        for k in range(1, t.size):
            if steady[k] and not swing[k, leg] and not swing[k - 1, leg]:
                assert np.allclose(world(k, leg), world(k - 1, leg), atol=1e-9)


def test_steady_planned_joint_rates_within_the_servo_speed():
    for cmd in [(1, 0, 0), (0, 1, 0), (0, 0, 1)]:
        t, feet, _ = plan(G, command_twist(*cmd, G), 4.0, DT)
        q = body_ik(feet, G)
        rate = np.abs(np.diff(q, axis=0)) / DT
        assert rate[t[1:] > 2.0].max() < G.servo.speed_rad_s


def test_zero_command_marches_in_place():
    t, feet, swing = plan(G, Twist(), 2.4, DT)
    assert np.allclose(feet[:, :, :2], G.rest_feet[None, :, :2])
    assert swing.any()


def test_the_kept_touchdown_follows_a_change_of_twist() -> None:
    """RippleGait keeps one twist's touchdown points; a new twist gets its own, equal to a fresh computation."""
    g = load_geometry()
    gait = RippleGait(g)
    a, b = command_twist(1.0, 0.0, 0.0, g), command_twist(0.0, 0.0, 1.0, g)
    first = gait.touchdown(a.as_array())
    assert np.array_equal(gait.touchdown(b.as_array()), RippleGait(g).touchdown(b.as_array()))
    assert not np.array_equal(first, gait.touchdown(b.as_array()))
    assert np.array_equal(gait.touchdown(a.as_array()), first)
