"""The committed URDF is the one generated from geometry.yaml, and loads with the intended masses and limits."""

import numpy as np

from legbots_cli.robots.hexapod.geometry import load_geometry
from legbots_cli.robots.hexapod.robot import Hexapod
from legbots_cli.robots.hexapod.states import leg_state_angles
from legbots_cli.robots.hexapod.urdf import URDF_PATH, build_urdf
from legbots_cli.sim.world import World


def test_committed_urdf_is_current():
    assert URDF_PATH.read_text(encoding="utf-8") == build_urdf(load_geometry()), (
        "robots/hexapod/hexapod.urdf is stale: run `python -m legbots_cli.robots.hexapod.urdf`"
    )


def test_urdf_loads_with_servo_limits_and_mass():
    g = load_geometry()
    with World() as w:
        h = Hexapod(w, g)
        p = w.p
        masses = sum(p.getDynamicsInfo(h.body, j)[0] for j in range(-1, p.getNumJoints(h.body)))
        assert abs(masses - g.total_mass_kg) < 1e-9
        for jid in h.joint_ids.ravel():
            info = p.getJointInfo(h.body, int(jid))
            assert info[2] == p.JOINT_REVOLUTE
            assert abs(info[10] - 0.785) < 1e-9 and abs(info[11] - 3.8785) < 1e-9  # GWS 03T torque, speed
        # every Table 5.1 state lies within the joint limits
        u = np.stack([h.to_urdf(leg_state_angles(g)[:, s]) for s in range(3)])
        for leg in range(6):
            for j in range(3):
                info = p.getJointInfo(h.body, int(h.joint_ids[leg, j]))
                assert np.all(u[:, leg, j] >= info[8]) and np.all(u[:, leg, j] <= info[9])
