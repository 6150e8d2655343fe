"""A short physics walk: the sea-star moves by its legs, keeps >= 3 feet on the ground and does not fall."""

import math

import pytest

from legbots_cli.robots.seastar.robot import SeaStar, SeaStarCommand
from legbots_cli.sim.geometry import Pose2D
from legbots_cli.sim.world import World

CYCLES = 3


ORIGIN = Pose2D(0.0, 0.0, 0.0)


def _walk(cmd: SeaStarCommand, start: Pose2D = ORIGIN):
    with World() as w:
        w.load_urdf("plane.urdf")
        robot = SeaStar(w, start)
        p0 = robot.pose2d()
        robot.command(cmd)
        stats = robot.advance(CYCLES * robot.geom.gait.period_s)
        return robot.max_speed_m_s, robot.max_turn_rad_s, p0, robot.pose2d(), stats, CYCLES * robot.geom.gait.period_s


@pytest.mark.parametrize("forward,lateral", [(1.0, 0.0), (-1.0, 0.0), (0.0, 1.0)])
def test_translation_by_the_legs(forward, lateral):
    v, _, p0, p1, stats, t = _walk(SeaStarCommand(forward, lateral, 0.0), Pose2D(0.2, -0.1, 0.5))
    c, s = math.cos(p0.yaw_rad), math.sin(p0.yaw_rad)
    dx, dy = p1.x_m - p0.x_m, p1.y_m - p0.y_m
    along, side = c * dx + s * dy, -s * dx + c * dy  # displacement in the start frame
    planned = v * t
    assert forward * along + lateral * side > 0.6 * planned
    assert stats.min_feet_on_ground >= 3 and not stats.fallen


def test_rotate_on_the_spot():
    _, w, p0, p1, stats, t = _walk(SeaStarCommand(0.0, 0.0, -1.0))
    turned = math.remainder(p1.yaw_rad - p0.yaw_rad, 2 * math.pi)
    assert -turned > 0.6 * w * t
    assert math.hypot(p1.x_m - p0.x_m, p1.y_m - p0.y_m) < 0.05
    assert stats.min_feet_on_ground >= 3 and not stats.fallen


def test_the_per_step_foot_count_agrees_with_foot_contacts() -> None:
    """feet_on_ground (plain floats, run at every physics step) counts what foot_contacts flags, through a walk
    that stands on 3, 4 and 5 feet."""
    with World() as w:
        w.load_urdf("plane.urdf")
        robot = SeaStar(w, ORIGIN)
        robot.command(SeaStarCommand(1.0, 0.5, 0.3))
        seen = set()
        for _ in range(240):
            robot.advance(1 / 60)
            n = robot.feet_on_ground()
            assert n == int(robot.foot_contacts().sum())
            seen.add(n)
        assert {3, 4, 5} <= seen
