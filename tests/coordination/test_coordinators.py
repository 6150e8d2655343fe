"""Subsumption picks one behaviour by the sec. 3.1 priority; motor schema sums gain-weighted vectors."""

import pytest

from legbots_cli.behaviors import AvoidSettings, Readings, SeekSettings, StopSettings, avoid, seek, stop
from legbots_cli.coordination.motor_schema import blend, motor_schema
from legbots_cli.coordination.subsumption import subsumption
from legbots_cli.coordination.types import INACTIVE, Response, wheel_commands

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


def test_motor_schema_hand_computed_sum() -> None:
    a = Response(0.2, -0.4, 0.5)
    k = Response(0.5, 0.4, 1.0)
    w = Response(0.5, 0.1, 1.0)
    d = motor_schema(a, INACTIVE, k, w, GAINS)
    v = 1.0 * 0.5 * 0.2 + 0.7 * 0.5 + 0.3 * 0.5  # 0.6
    om = 1.0 * 0.5 * -0.4 + 0.7 * 0.4 + 0.3 * 0.1  # 0.11
    assert (d.left, d.right) == pytest.approx((v - om, v + om))
    assert d.weights["avoid"] == pytest.approx(0.5) and d.weights["seek"] == pytest.approx(0.7)
    assert d.behavior == "seek" and not d.stop


def test_motor_schema_blends_where_subsumption_switches() -> None:
    rd = Readings(us_left_cm=200, us_right_cm=22, light_left=260, light_right=320)  # obstacle right, light right
    a, s, k = responses(rd)
    sub = subsumption(a, s, k, WANDER)
    ms = motor_schema(a, s, k, WANDER, GAINS)
    assert sub.behavior == "avoid" and sub.right > sub.left  # turns left, away from the light
    assert ms.right < ms.left  # the weak avoid contribution does not override seeking the light


def test_motor_schema_stop_brakes_everything() -> None:
    d = blend({"avoid": Response(0.2, 0.4, 1.0), "stop": Response(0, 0, 1.0), "wander": WANDER}, GAINS)
    assert d.stop and (d.left, d.right) == (0.0, 0.0) and d.behavior == "stop"


def test_response_rejects_bad_activation() -> None:
    with pytest.raises(ValueError):
        Response(0.0, 0.0, 1.5)
