"""Subsumption picks one behaviour by the sec. 3.1 priority; motor schema sums planar vectors (Arkin 1987)."""

import math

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
    avoid_vector,
    seek,
    seek_vector,
    stop,
    wander,
    wander_update,
    wander_vector,
)
from legbots_cli.coordination.motor_schema import (
    SchemaDrive,
    SchemaVector,
    motor_schema,
    steer,
    vector_sum,
)
from legbots_cli.coordination.subsumption import subsumption
from legbots_cli.coordination.types import Response, wheel_commands

WANDER = Response(0.5, 0.1, 1.0)
GAINS = {"avoid": 1.0, "stop": 1.0, "seek": 0.7, "wander": 0.3}


def responses(rd: Readings) -> tuple[Response, Response, Response]:
    return avoid(rd, AvoidSettings()), stop(rd, StopSettings()), seek(rd, SeekSettings())


def test_wheel_commands_scale_back_into_range() -> None:
    assert wheel_commands(0.5, 0.1) == pytest.approx((0.4, 0.6))
    assert wheel_commands(1.0, 1.0) == pytest.approx((0.0, 1.0))
    assert max(abs(x) for x in wheel_commands(-2.0, 0.5)) == pytest.approx(1.0)


def test_subsumption_obstacle_left_overrides_candle_and_turns_right() -> None:
    rd = Readings(us_left_cm=15, us_right_cm=200, light_left=800, light_right=800)  # candle very near, too
    d = subsumption(*responses(rd), WANDER)
    assert d.behavior == "avoid" and d.right < d.left and not d.stop
    assert d.weights == {"avoid": 1.0, "stop": 0.0, "seek": 0.0, "wander": 0.0}


def test_subsumption_priority_stop_then_seek_then_wander() -> None:
    d = subsumption(*responses(Readings(200, 200, 750, 600)), WANDER)
    assert d.behavior == "stop" and d.stop and (d.left, d.right) == (0.0, 0.0)
    d = subsumption(*responses(Readings(200, 200, 300, 260)), WANDER)
    assert d.behavior == "seek" and d.right > d.left
    d = subsumption(*responses(Readings(200, 200, 205, 203)), WANDER)
    assert d.behavior == "wander" and (d.left, d.right) == pytest.approx((0.4, 0.6))


def _schema(rd: Readings, turn: float = 0.0):
    av, sk = AvoidSettings(), SeekSettings()
    vectors = {
        "avoid": avoid_vector(rd, av, GAINS["avoid"]),
        "seek": seek_vector(rd, sk, GAINS["seek"]),
        "wander": wander_vector(WanderState(turn=turn), SchemaDrive().turn_gain, GAINS["wander"]),
    }
    return motor_schema(vectors, stop(rd, StopSettings()).active, SchemaDrive())


def test_motor_schema_hand_computed_planar_sum() -> None:
    vs = {"seek": SchemaVector(0.7, 0.0), "wander": SchemaVector(0.0, 0.3), "avoid": SchemaVector(-0.2, -0.1)}
    total = vector_sum(vs)
    assert (total.x, total.y) == pytest.approx((0.5, 0.2)) and not total.dominant
    phi = math.atan2(0.2, 0.5)
    v, om = steer(total, SchemaDrive(cruise=0.5, turn_gain=0.4))
    assert v == pytest.approx(0.5 * math.hypot(0.5, 0.2) * math.cos(phi))
    assert om == pytest.approx(0.4 * phi / (math.pi / 2))
    d = motor_schema(vs, False, SchemaDrive(cruise=0.5, turn_gain=0.4))
    assert (d.left, d.right) == pytest.approx((v - om, v + om)) and d.behavior == "seek" and not d.stop


def test_avoid_vector_arkin_magnitudes() -> None:
    s = AvoidSettings(near_cm=25.0, very_near_cm=10.0)
    assert avoid_vector(Readings(200, 200, 200, 200), s, 1.0).length == 0.0  # outside the sphere of influence
    half = avoid_vector(Readings(17.5, 200, 200, 200), s, 1.0)  # halfway to the safety margin on the left
    assert half.length == pytest.approx(0.5) and half.x < 0 and half.y < 0  # back and to the right
    inside = avoid_vector(Readings(9, 8, 200, 200), s, 1.0)
    assert inside.dominant and inside.length == math.inf and inside.x < 0


def test_motor_schema_box_straight_ahead_candle_visible_behind_does_not_drive_on() -> None:
    """Inside the safety margin the unbounded avoid vector wins over seek + wander: no forward command."""
    rd = Readings(us_left_cm=9, us_right_cm=8, light_left=420, light_right=420)  # box ahead, candle bright behind
    d = _schema(rd, turn=0.1)
    assert d.behavior == "avoid" and d.left + d.right <= 0.0
    # just outside the margin the robot still slows but seeks; farther out the obstacle has no say
    far = _schema(Readings(us_left_cm=60, us_right_cm=60, light_left=420, light_right=420))
    assert far.behavior == "seek" and far.left + far.right > 0.0 and far.weights["avoid"] == 0.0


def test_motor_schema_blends_where_subsumption_switches() -> None:
    rd = Readings(us_left_cm=200, us_right_cm=22, light_left=260, light_right=320)  # obstacle right, light right
    a, s, k = responses(rd)
    sub = subsumption(a, s, k, WANDER)
    ms = _schema(rd)
    assert sub.behavior == "avoid" and sub.right > sub.left  # turns left, away from the light
    assert ms.right < ms.left  # the weak avoid contribution (far from the safety margin) does not override the light


def test_motor_schema_stop_brakes_everything() -> None:
    d = _schema(Readings(200, 200, 750, 720))
    assert d.stop and (d.left, d.right) == (0.0, 0.0) and d.behavior == "stop"


def test_response_rejects_bad_activation() -> None:
    with pytest.raises(ValueError):
        Response(0.0, 0.0, 1.5)


def test_motor_schema_wander_is_subsumptions_wander() -> None:
    """001 lines 88, 119, 129: with nothing else released, both coordinators drive the same wander (one seeded
    sequence of random turns): the same turn command every step, motor schema's forward command scaled by its gain."""
    rd = Readings(us_left_cm=200, us_right_cm=200, light_left=200, light_right=200)  # no obstacle, no candle
    ws, drive, gain = WanderSettings(), SchemaDrive(), GAINS["wander"]
    rng, state, turns = np.random.default_rng(5), WanderState(), []
    for k in range(12):
        state = wander_update(state, 0.5 * k, ws, rng)
        sub = subsumption(*responses(rd), wander(state, ws))
        vec = wander_vector(state, drive.turn_gain, gain)
        ms = motor_schema(
            {
                "avoid": avoid_vector(rd, AvoidSettings(), 1.0),
                "seek": seek_vector(rd, SeekSettings(), 0.7),
                "wander": vec,
            },
            False,
            drive,
        )
        assert sub.behavior == "wander" and ms.behavior == "wander"
        sub_turn, ms_turn = (sub.right - sub.left) / 2, (ms.right - ms.left) / 2
        assert ms_turn == pytest.approx(sub_turn, abs=1e-12) and sub_turn == pytest.approx(state.turn)
        phi = state.turn / drive.turn_gain * math.pi / 2
        assert (ms.right + ms.left) / 2 == pytest.approx(drive.cruise * gain * math.cos(phi))
        assert vec.length == pytest.approx(gain)
        turns.append(state.turn)
    assert len(set(turns)) == 6 and max(abs(t) for t in turns) <= ws.turn_max  # redrawn every period_s = 1 s


def test_wander_vector_turns_like_the_behaviour_not_like_noise() -> None:
    """Straight wander -> straight ahead; a left turn -> a vector to the left, never behind the robot."""
    assert wander_vector(WanderState(turn=0.0), 0.4, 0.3).y == 0.0
    left = wander_vector(WanderState(turn=0.2), 0.4, 0.3)
    assert left.y > 0 and left.x > 0 and math.degrees(math.atan2(left.y, left.x)) == pytest.approx(45.0)
