"""The fitted geometry reproduces thesis Table 5.1 (54 joint values) to < 1e-3 rad; the fit is reproducible."""

import numpy as np

from legbots_cli.robots.hexapod.fit_table51 import fit, residual_table, residuals, table51
from legbots_cli.robots.hexapod.geometry import load_geometry
from legbots_cli.robots.hexapod.states import configuration, leg_state_angles


def test_table51_data_has_54_entries_and_symmetry():
    t = table51()
    assert t.shape == (6, 3, 3)
    np.testing.assert_allclose(t[:, 0, 0], np.deg2rad([30, 90, 150, -150, -90, -30]), atol=1e-4)
    np.testing.assert_allclose(t[5, :, 1], t[0, :, 1])  # theta62 (printed as a second theta63) mirrors theta12


def test_committed_geometry_reproduces_table51():
    r = residuals(load_geometry())
    assert np.max(np.abs(r)) < 1e-3
    assert np.max(np.abs(r)) < 1e-4  # in fact at the table's rounding (4 decimals)
    df = residual_table(load_geometry())
    assert len(df) == 54 and set(df.state) == {"lifted", "front", "back"}


def test_fit_recovers_the_committed_geometry():
    g = load_geometry()
    res = fit(g, n_starts=12)
    assert res.max_abs_residual_rad < 1e-4
    assert res.n_converged >= 1 and res.converged_spread_m < 1e-6  # every converged start finds the same one
    committed = {**g.legs.model_dump(), **g.stance.model_dump()}
    for k, v in res.values.items():
        assert abs(v - committed[k]) < 2e-4, k  # the committed values are the fit rounded to 0.1 mm


def test_a_wrong_geometry_does_not_reproduce_table51():
    g = load_geometry().with_legs(tibia_m=0.12)
    assert np.max(np.abs(residuals(g))) > 1e-2


def test_leg_state_angles_and_configuration():
    g = load_geometry()
    q = leg_state_angles(g)
    assert q.shape == (6, 3, 3)
    c = configuration(g, [0, 1, 2, 0, 1, 2])
    np.testing.assert_allclose(c, q[np.arange(6), [0, 1, 2, 0, 1, 2]])
