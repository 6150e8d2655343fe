"""Arkin's (1989) noise schema: fixed gain, a uniformly random direction over all angles, held for the persistence."""

import math

import numpy as np
import pytest

from legbots_cli.behaviors.noise import NoiseSettings, NoiseState, noise_update, noise_vector

S = NoiseSettings(persistence_s=4.0)


def _draws(n: int, seed: int = 11) -> np.ndarray:
    rng = np.random.default_rng(seed)
    st, out = NoiseState(), []
    for k in range(n):
        st = noise_update(st, k * S.persistence_s, S, rng)  # one new draw per persistence window
        out.append(st.direction_rad)
    return np.array(out)


def test_directions_cover_every_angle_uniformly() -> None:
    d = _draws(4000)
    assert (d >= 0.0).all() and (d < 2 * math.pi).all()
    counts, _ = np.histogram(d, bins=12, range=(0.0, 2 * math.pi))
    assert counts.min() > 0.8 * 4000 / 12 and counts.max() < 1.2 * 4000 / 12  # every 30 deg sector, ~equally
    behind = np.abs(np.remainder(d + math.pi, 2 * math.pi) - math.pi) > math.radians(150)
    assert behind.mean() > 0.1  # pointing backwards (beyond +-150 deg) as often as chance gives (1/6)


def test_direction_held_within_the_persistence_window_then_redrawn() -> None:
    rng = np.random.default_rng(3)
    first = noise_update(NoiseState(), 10.0, S, rng)
    assert first.drawn_at_s == 10.0
    for t in np.arange(10.0, 10.0 + S.persistence_s, 0.1):  # every control step inside the window
        assert noise_update(first, float(t), S, rng) == first
    later = noise_update(first, 10.0 + S.persistence_s, S, rng)
    assert later.drawn_at_s == pytest.approx(14.0) and later.direction_rad != first.direction_rad


def test_same_seed_same_directions() -> None:
    assert np.array_equal(_draws(50, seed=5), _draws(50, seed=5))
    assert not np.array_equal(_draws(50, seed=5), _draws(50, seed=6))


@pytest.mark.parametrize(
    ("direction", "yaw", "xy"),
    [
        (0.0, 0.0, (1.0, 0.0)),  # world +x, robot facing +x: straight ahead
        (math.pi / 2, 0.0, (0.0, 1.0)),  # world +y: to the left
        (math.pi, 0.0, (-1.0, 0.0)),  # behind
        (math.pi / 2, math.pi / 2, (1.0, 0.0)),  # robot turned to face it: ahead
        (0.0, math.pi / 2, (0.0, -1.0)),  # robot facing +y, world +x is on its right
    ],
)
def test_vector_has_the_gain_and_the_world_direction_in_the_robot_frame(direction, yaw, xy) -> None:
    v = noise_vector(NoiseState(direction, 0.0), yaw, 0.3)
    assert (v.x, v.y) == pytest.approx((0.3 * xy[0], 0.3 * xy[1]), abs=1e-12)
    assert v.length == pytest.approx(0.3) and not v.dominant


def test_magnitude_is_the_gain_for_every_draw_and_heading() -> None:
    rng = np.random.default_rng(0)
    for d, yaw in zip(_draws(200), rng.uniform(-math.pi, math.pi, 200), strict=True):
        assert noise_vector(NoiseState(float(d), 0.0), float(yaw), 0.3).length == pytest.approx(0.3)
