"""The legged-robot core: one leg-state definition, radians at the geometry boundary, shared support and IK error."""

import numpy as np
import pytest
import yaml

from legbots_cli.config.errors import ConfigError
from legbots_cli.gait import states as gait_states
from legbots_cli.robots.hexapod import kinematics as hk
from legbots_cli.robots.hexapod import states as hexapod_states
from legbots_cli.robots.hexapod.geometry import load_geometry as hexapod_geometry
from legbots_cli.robots.legged import kinematics as core_kinematics
from legbots_cli.robots.legged import states as core_states
from legbots_cli.robots.legged.geometry import LeggedGeometry, deg_range_to_rad
from legbots_cli.robots.seastar import kinematics as sk
from legbots_cli.robots.seastar.geometry import GEOMETRY_PATH
from legbots_cli.robots.seastar.geometry import load_geometry as seastar_geometry


def test_leg_state_codes_are_defined_once() -> None:
    for name in ("LIFTED", "FRONT", "BACK"):
        assert getattr(gait_states, name) is getattr(core_states, name)
        assert getattr(hexapod_states, name) is getattr(core_states, name)
    assert gait_states.LEG_STATE_NAMES is core_states.LEG_STATE_NAMES is hexapod_states.STATE_NAMES
    assert gait_states.N_LEGS == hexapod_geometry().n_legs == 6


def test_seastar_joint_ranges_are_radians_read_from_degrees() -> None:
    raw = yaml.safe_load(GEOMETRY_PATH.read_text(encoding="utf-8"))["joints"]
    j = seastar_geometry().joints
    for key in ("hip", "femur", "knee"):
        got = getattr(j, f"{key}_range_rad")
        assert got == tuple(float(v) for v in np.deg2rad(raw[f"{key}_range_deg"]))
    assert seastar_geometry().limits_rad[0, 1] == pytest.approx(np.pi * 50 / 180, abs=0)


def test_a_reversed_degree_range_is_refused(tmp_path) -> None:
    with pytest.raises(ValueError, match="lower 50.0 must be below upper -50.0"):
        deg_range_to_rad((50.0, -50.0))
    text = GEOMETRY_PATH.read_text(encoding="utf-8").replace("[-50.0, 50.0]", "[50.0, -50.0]")
    bad = tmp_path / "geometry.yaml"
    bad.write_text(text, encoding="utf-8")
    with pytest.raises(ConfigError, match="hip_range_deg"):
        seastar_geometry(bad)


def test_both_geometries_follow_the_core_protocol() -> None:
    geoms: list[LeggedGeometry] = [hexapod_geometry(), seastar_geometry()]
    for g in geoms:
        assert g.hips.shape == (g.n_legs, 3) and g.mount_angles_rad.shape == (g.n_legs,)
        assert g.total_mass_kg > 0 and g.stance_z_m > 0


def test_unreachable_errors_share_the_core_type() -> None:
    with pytest.raises(core_kinematics.UnreachableError, match="relative to P_1"):
        hk.leg_ik(np.full((1, 6, 3), 10.0), hexapod_geometry())
    with pytest.raises(core_kinematics.UnreachableError, match="in the leg frame"):
        sk.leg_ik(np.full((1, 5, 3), 10.0), seastar_geometry())


def test_the_kinematics_modules_follow_the_leg_ik_interface() -> None:
    """Each robot's kinematics module provides core_kinematics.LegKinematics (leg_fk, leg_ik, body_fk)."""
    for mod, g in ((hk, hexapod_geometry()), (sk, seastar_geometry())):
        q = np.zeros((g.n_legs, 3))
        q[:, 2] = 0.5
        tips = mod.leg_fk(q, g)
        assert np.allclose(mod.leg_ik(tips, g, check=False), q)
        assert mod.body_fk(q, g).shape == (g.n_legs, 3)
