"""Known-answer tests of the avoid, seek, stop and wander behaviours on hand-made sensor readings."""

import numpy as np
import pytest

from legbots_cli.behaviors import (
    AvoidSettings,
    Readings,
    SeekSettings,
    StopSettings,
    WanderSettings,
    WanderState,
    avoid,
    seek,
    stop,
    wander,
    wander_update,
)

FAR = 255.0
AMBIENT = 200.0


def r(us_l: float = FAR, us_r: float = FAR, l_l: float = AMBIENT, l_r: float = AMBIENT) -> Readings:
    return Readings(us_left_cm=us_l, us_right_cm=us_r, light_left=l_l, light_right=l_r)


def test_avoid_inactive_when_far() -> None:
    assert not avoid(r(100, 100), AvoidSettings()).active


def test_avoid_left_obstacle_turns_right_and_right_turns_left() -> None:
    s = AvoidSettings(near_cm=25, very_near_cm=10, speed=0.2, turn=0.4)
    left = avoid(r(us_l=15), s)
    assert left.active and left.omega == pytest.approx(-0.4) and left.v == pytest.approx(0.2)
    right = avoid(r(us_r=15), s)
    assert right.omega == pytest.approx(0.4)


def test_avoid_activation_ramps_from_near_to_very_near() -> None:
    s = AvoidSettings(near_cm=25, very_near_cm=10)
    assert avoid(r(us_l=17.5), s).activation == pytest.approx(0.5)
    assert avoid(r(us_l=5), s).activation == 1.0


def test_avoid_both_near_turns_to_freer_side_and_reverses_when_very_near() -> None:
    s = AvoidSettings(near_cm=25, very_near_cm=10, speed=0.2, turn=0.4)
    resp = avoid(r(us_l=20, us_r=8), s)
    assert resp.omega > 0 and resp.v == pytest.approx(-0.2)


def test_seek_steers_to_brighter_side() -> None:
    s = SeekSettings(near_level=230, speed=0.5, turn_gain=0.4)
    assert not seek(r(l_l=220, l_r=225), s).active
    left_bright = seek(r(l_l=400, l_r=300), s)
    assert left_bright.active and left_bright.omega > 0 and left_bright.v == 0.5
    assert seek(r(l_l=300, l_r=400), s).omega < 0
    assert seek(r(l_l=400, l_r=400), s).omega == 0.0


def test_stop_fires_only_when_very_near() -> None:
    s = StopSettings(very_near_level=700)
    assert not stop(r(l_l=699, l_r=500), s).active
    fired = stop(r(l_l=710, l_r=500), s)
    assert fired.active and fired.v == 0 and fired.omega == 0


def test_wander_redraws_turn_only_after_its_period() -> None:
    s = WanderSettings(speed=0.5, turn_max=0.2, period_s=1.0)
    rng = np.random.default_rng(1)
    st = wander_update(WanderState(), 0.0, s, rng)
    assert abs(st.turn) <= 0.2 and st.drawn_at_s == 0.0
    assert wander_update(st, 0.5, s, rng) is st
    st2 = wander_update(st, 1.0, s, rng)
    assert st2.drawn_at_s == 1.0 and st2.turn != st.turn
    w = wander(st2, s)
    assert w.active and w.v == 0.5 and w.omega == st2.turn
