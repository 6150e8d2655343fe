"""Gait planning (thesis 003 §3.3, eqs. 3.21-3.23, 1.1) and the support-polygon test."""

import numpy as np
import pytest

from legbots_cli.robots.hexapod.gait import TRIPOD, WAVE, leg_offsets, plan_gait, predicted_speed
from legbots_cli.robots.hexapod.geometry import load_geometry
from legbots_cli.robots.legged.support import com_in_support, stability_margin, tilt

G = load_geometry()


@pytest.mark.parametrize("gait", [TRIPOD, WAVE])
def test_stance_feet_stay_put_and_swing_lands_one_stride_ahead(gait):
    T, L, dt = 2.0, 0.08, 1 / 480
    plan = plan_gait(gait, G, T, L, 0.03, 2 * T, dt)
    v = np.diff(plan.tips, axis=0) / dt
    stance = ~plan.swing[1:] & ~plan.swing[:-1]
    assert np.max(np.abs(v[stance])) < 1e-9
    assert np.allclose(plan.tips[~plan.swing][:, 2], G.links.foot_radius_m)  # stance feet on the ground
    assert plan.speed_m_s == pytest.approx(L / (gait.duty_factor * T))
    # each leg swings (1 - beta) of the time
    np.testing.assert_allclose(plan.swing[:-1].mean(axis=0), 1 - gait.duty_factor, atol=0.01)
    # a foot's ground displacement per cycle = trunk's = V T
    k = int(round(T / dt))
    np.testing.assert_allclose(plan.tips[k, :, 0] - plan.tips[0, :, 0], plan.speed_m_s * T, atol=1e-9)


def test_swing_has_zero_velocity_at_both_ends_and_peak_height():
    phase = np.linspace(0, 1, 100001)
    u, z, swing = leg_offsets(TRIPOD, phase, 0.08, 0.03)
    leg = 0  # swings in [0, 0.5)
    ground_x = u[:, leg] + (0.08 / 0.5) * phase  # add the trunk's motion (stride per cycle = L / beta)
    dx = np.gradient(ground_x, phase)
    assert abs(dx[0]) < 1e-3 and abs(dx[49999]) < 1e-2
    assert z[:, leg].max() == pytest.approx(0.03, abs=1e-8)
    assert u[0, leg] == pytest.approx(-0.04) and u[50000, leg] == pytest.approx(0.04, abs=1e-5)


def test_tripod_groups_and_wave_order():
    _, _, sw = leg_offsets(TRIPOD, np.array([0.25, 0.75]), 0.08, 0.03)
    assert sw[0].tolist() == [True, False, True, False, True, False]
    assert sw[1].tolist() == [False, True, False, True, False, True]
    phases = (np.arange(6) + 0.5) / 6
    _, _, sw = leg_offsets(WAVE, phases, 0.08, 0.03)
    order = [int(np.flatnonzero(row)[0]) + 1 for row in sw]
    assert order == [4, 5, 6, 3, 2, 1]  # Fig. 3.11
    assert sw.sum(axis=1).tolist() == [1] * 6


def test_eq_1_1_printed_and_text_forms():
    for n, text, printed in ((4, 1 / 3, 4 / 3), (6, 1.0, 2.0), (8, 5 / 3, 8 / 3)):
        beta = 3 / n
        assert predicted_speed(1.0, 1.0, beta, "text") == pytest.approx(text)
        assert predicted_speed(1.0, 1.0, beta, "printed") == pytest.approx(printed)


def test_support_polygon_known_answers():
    tri = np.array([[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]])
    assert com_in_support(np.array([0.2, 0.2]), tri)
    assert not com_in_support(np.array([0.8, 0.8]), tri)
    assert not com_in_support(np.array([0.1, 0.1]), tri[:2])  # two feet: no polygon
    assert not com_in_support(np.array([0.5, 0.0]), np.array([[0, 0], [1, 0], [2, 0]]))  # collinear
    assert com_in_support(np.array([0.2, 0.2]), np.vstack([tri, [[np.nan, np.nan]]]))
    assert stability_margin(np.array([0.25, 0.25]), np.array([[0, 0], [1, 0], [1, 1], [0, 1.0]])) == pytest.approx(0.25)
    assert tilt(np.array([0.0, 0.1]), np.array([0.0, 0.0])) == pytest.approx([0.0, 0.1])
