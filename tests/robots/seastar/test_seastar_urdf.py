"""The committed sea-star URDF is the one generated from geometry.yaml and loads with the intended masses/limits."""

import math
import xml.etree.ElementTree as ET

import pytest

from legbots_cli.robots.seastar.geometry import load_geometry
from legbots_cli.robots.seastar.robot import SeaStar
from legbots_cli.robots.seastar.urdf import URDF_PATH, build_urdf
from legbots_cli.sim.world import World


def test_committed_urdf_is_current():
    assert URDF_PATH.read_text(encoding="utf-8") == build_urdf(load_geometry()), (
        "robots/seastar/seastar.urdf is stale: run `python -m legbots_cli.robots.seastar.urdf`"
    )


def test_urdf_loads_with_hs422_limits_hip_range_and_mass():
    g = load_geometry()
    with World() as w:
        w.load_urdf("plane.urdf")
        r = SeaStar(w, settle_s=0.0)
        mass = sum(w.mass(r.body, j) for j in range(-1, w.num_joints(r.body)))
        assert mass == pytest.approx(g.total_mass_kg, abs=1e-9)
        assert len(r.joint_ids) == 15
    root = ET.fromstring(URDF_PATH.read_text(encoding="utf-8"))
    joints = [j for j in root.iter("joint") if j.get("type") == "revolute"]
    assert len(joints) == 15
    for j in joints:
        lim = j.find("limit")
        assert float(lim.get("effort")) == pytest.approx(0.324)  # HS-422 at 4.8 V
        assert float(lim.get("velocity")) == pytest.approx(4.987)
        if j.get("name").startswith("hip_"):  # the paper's -50..50 deg
            assert float(lim.get("lower")) == pytest.approx(-math.radians(50), abs=1e-6)
            assert float(lim.get("upper")) == pytest.approx(math.radians(50), abs=1e-6)


def test_body_fits_a_1280_board_and_five_hip_servos():
    g = load_geometry()
    board_half_diagonal = math.hypot(0.1016, 0.0533) / 2  # Arduino-Mega-size ATmega1280 board, m
    assert board_half_diagonal < g.legs.hip_radius_m - 0.02  # inside the ring of hip servos (20 mm wide)
    assert g.body.radius_m >= g.legs.hip_radius_m
