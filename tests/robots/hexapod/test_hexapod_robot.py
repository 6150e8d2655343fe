"""The hexapod controller in PyBullet: standing, angle conventions, FK agreement, contacts and faults."""

import numpy as np
import pytest

from legbots_cli.robots.hexapod.geometry import load_geometry
from legbots_cli.robots.hexapod.kinematics import leg_fk, leg_ik, leg_to_world
from legbots_cli.robots.hexapod.robot import Hexapod, add_ground
from legbots_cli.robots.hexapod.states import configuration, rest_leg_vectors
from legbots_cli.sim.world import World

G = load_geometry()
REST = leg_ik(rest_leg_vectors(G)[None], G)[0]


@pytest.fixture()
def robot():
    with World() as w:
        add_ground(w)
        yield Hexapod(w, G)


def test_stands_at_the_stance_height_on_six_feet(robot):
    pose = robot.stand(REST, xy=(0.1, -0.2), yaw_rad=0.3, settle_s=0.5)
    assert abs(pose[2] - G.stance_z_m) < 0.002
    assert abs(pose[0] - 0.1) < 0.005 and abs(pose[1] + 0.2) < 0.005 and abs(pose[5] - 0.3) < 0.01
    assert np.all(robot.foot_contacts()) and not robot.trunk_contact()
    assert np.max(np.abs(robot.joint_positions() - REST)) < 0.01
    # the simulated feet are where the thesis's FK puts them
    fk = leg_to_world(leg_fk(robot.joint_positions(), G), robot.pose3d(), G)
    np.testing.assert_allclose(robot.foot_positions(), fk, atol=1e-4)
    com = robot.com()
    assert abs(com[0] - 0.1) < 0.01 and abs(com[1] + 0.2) < 0.01


def test_all_lifted_rests_on_the_belly(robot):
    robot.stand(configuration(G, [0] * 6), settle_s=0.5)
    assert robot.trunk_contact() and not np.any(robot.foot_contacts())


def test_angle_convention_round_trip(robot):
    q = configuration(G, [1, 2, 0, 2, 1, 0])
    np.testing.assert_allclose(robot.from_urdf(robot.to_urdf(q)), q, atol=1e-12)
    with pytest.raises(ValueError):
        robot.set_joint_targets(np.zeros((6, 2)))


def test_limp_leg_gives_way_and_locked_leg_holds(robot):
    robot.stand(REST, settle_s=0.3)
    robot.set_fault(1, "locked")
    locked = robot.joint_positions()[0].copy()
    robot.set_fault(2, "limp")
    lifted = configuration(G, [0] * 6)
    robot.set_joint_targets(lifted)  # every healthy leg lifts; the robot sinks onto its belly
    robot.settle(1.0)
    q = robot.joint_positions()
    assert np.max(np.abs(q[0] - locked)) < 0.02  # locked leg ignores the command
    assert np.max(np.abs(q[2:] - lifted[2:])) < 0.05  # healthy legs follow
    assert np.max(np.abs(q[1] - lifted[1])) > 0.3  # the limp leg did not lift
    with pytest.raises(ValueError):
        robot.set_fault(7, "limp")
    with pytest.raises(ValueError):
        robot.set_fault(1, "broken")
