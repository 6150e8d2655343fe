"""The NXT model: mass, wheel-driven straight-line speed at the motor limit, turning direction."""

import math

import pytest

from legbots_cli.robots.nxt import MAX_SPEED_M_S, TRACK_M, NxtRobot, Pose2D
from legbots_cli.sim.world import World


def _plane(w: World) -> None:
    p = w.p
    p.createMultiBody(0.0, p.createCollisionShape(p.GEOM_PLANE), -1, (0, 0, 0))


def test_mass_is_nxt_like() -> None:
    with World() as w:
        _plane(w)
        r = NxtRobot(w, Pose2D(0, 0, 0))
        total = sum(w.p.getDynamicsInfo(r.body, j)[0] for j in range(-1, w.p.getNumJoints(r.body)))
        assert 0.6 <= total <= 0.8


def test_full_command_drives_straight_at_motor_speed() -> None:
    with World() as w:
        _plane(w)
        r = NxtRobot(w, Pose2D(0, 0, 0.3))
        r.set_wheels(1.0, 1.0)
        w.step(240)  # 1 s to accelerate
        a = r.pose2d()
        w.step(240)
        b = r.pose2d()
        speed = math.hypot(b.x_m - a.x_m, b.y_m - a.y_m)
        assert speed == pytest.approx(MAX_SPEED_M_S, rel=0.05)
        # once rolling, it travels along its heading (the start from rest may slip a little)
        assert math.atan2(b.y_m - a.y_m, b.x_m - a.x_m) == pytest.approx(a.yaw_rad, abs=0.02)
        assert abs(b.yaw_rad - a.yaw_rad) < 0.02


def test_pose_is_the_axle_midpoint_on_the_floor() -> None:
    with World() as w:
        _plane(w)
        r = NxtRobot(w, Pose2D(0.5, -0.2, 1.0))
        w.step(48)
        q = r.pose2d()
        assert (q.x_m, q.y_m, q.yaw_rad) == pytest.approx((0.5, -0.2, 1.0), abs=2e-3)


def test_commands_are_clipped_and_differential_turns_left() -> None:
    with World() as w:
        _plane(w)
        r = NxtRobot(w, Pose2D(0, 0, 0))
        r.set_wheels(-0.25, 0.25)  # spin on the spot, counter-clockwise
        w.step(240)
        expected = 2 * 0.25 * MAX_SPEED_M_S / TRACK_M
        assert r.yaw_rate() == pytest.approx(expected, rel=0.15)
        r.set_wheels(5.0, 5.0)
        w.step(240)
        assert r.speed() == pytest.approx(MAX_SPEED_M_S, rel=0.05)
