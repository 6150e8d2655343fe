"""Every robot controller is a `robots.base.Robot`: pose2d / pose3d agree, joint state in radians."""

import numpy as np
import pytest

from legbots_cli.robots.base import Robot
from legbots_cli.robots.hexapod.robot import Hexapod, add_ground
from legbots_cli.robots.hexapod.states import configuration
from legbots_cli.robots.nxt import NxtRobot
from legbots_cli.robots.seastar.robot import SeaStar
from legbots_cli.sim.geometry import Pose2D
from legbots_cli.sim.world import World


def _check(robot: Robot, n_joints: int) -> None:
    assert isinstance(robot, Robot)
    p2, p3 = robot.pose2d(), robot.pose3d()
    assert p3.shape == (6,)
    assert (p2.x_m, p2.y_m) == pytest.approx((p3[0], p3[1]), abs=1e-12)
    assert np.cos(p2.yaw_rad - p3[5]) == pytest.approx(1.0, abs=1e-6)  # level robots: heading = yaw
    q, dq = robot.joint_positions(), robot.joint_velocities()
    assert q.size == dq.size == n_joints and np.all(np.isfinite(q)) and np.all(np.abs(q) <= 2 * np.pi)


def test_the_three_robots_follow_the_protocol() -> None:
    with World() as w:
        add_ground(w)
        nxt = NxtRobot(w, Pose2D(1.0, 0.5, 0.3))
        w.step(24)
        _check(nxt, 2)
    with World() as w:
        add_ground(w)
        hexa = Hexapod(w)
        hexa.stand(configuration(hexa.geom, (1, 2, 1, 2, 1, 2)), xy=(0.2, -0.1), yaw_rad=0.4, settle_s=0.1)
        _check(hexa, 18)
    with World() as w:
        add_ground(w)
        star = SeaStar(w, Pose2D(-0.3, 0.2, -0.5), settle_s=0.1)
        _check(star, 15)
