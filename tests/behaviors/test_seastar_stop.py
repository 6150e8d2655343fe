"""Known answer (issue 33): under eqs. (8)-(9) and stop's termination, arriving is worth more than staying in any
band short of arrival - and registration 1's design (floor disc, V = 0 at stop) is the one where it is not."""

from __future__ import annotations

import pytest

from legbots_cli.behaviors.seastar_stop import arrival_worth, held_value, terminal_value

GAMMA = 0.9  # the learning experiments' discount


def test_held_stop_value_is_the_geometric_sum() -> None:
    assert held_value(1.0, GAMMA) == pytest.approx(10.0)
    assert terminal_value(1.0, GAMMA, "held") == pytest.approx(10.0)
    assert terminal_value(1.0, GAMMA, "zero") == 0.0


def test_light_cue_with_the_held_stop_pays_arrival_above_every_band() -> None:
    """Registration 2: stop at eq. (9)'s +1 threshold, bootstrap on the held stop."""
    ts = arrival_worth("search", GAMMA, "light", "held")
    assert ts.arrive == pytest.approx(1.0 + 0.9 * 10.0)  # +1 then the held +1 for ever: 10
    assert sorted(set(round(v, 9) for v in ts.stay.values())) == [
        -10.0,
        0.0,
    ]  # the -1 and 0 bands of eq. (9); no +1 band short of arrival
    assert ts.arrive > ts.best_stay
    both = arrival_worth("both", GAMMA, "light", "held")
    assert both.arrive == pytest.approx(20.0) and both.best_stay == pytest.approx(10.0)  # clear and dim: 1 + 0
    assert both.arrive > both.best_stay
    oa = arrival_worth("avoid", GAMMA, "light", "held")
    assert oa.arrive == pytest.approx(oa.best_stay) and oa.arrive == pytest.approx(
        10.0
    )  # eq. (8) pays for clearance only


def test_light_cue_with_zero_value_still_suits_ts_but_not_the_monolithic_learner() -> None:
    assert arrival_worth("search", GAMMA, "light", "zero").arrive == 1.0 > 0.0  # 1 > the 0 band
    both = arrival_worth("both", GAMMA, "light", "zero")
    assert both.arrive == 2.0 < both.best_stay and both.best_stay == pytest.approx(
        10.0
    )  # wandering clear beats arriving


def test_registration_1_floor_disc_paid_hovering_more_than_arriving() -> None:
    """The 0.3 m disc sat inside eq. (9)'s +1 band, and stop ended with V = 0: hovering 10, arriving 1."""
    ts = arrival_worth("search", GAMMA, "floor", "zero")
    assert ts.stay[(1.0, 1.0)] == pytest.approx(10.0) and ts.arrive == 1.0
    assert ts.best_stay > ts.arrive
    held = arrival_worth("search", GAMMA, "floor", "held")
    assert held.arrive == pytest.approx(held.best_stay)  # even held, the disc ties with hovering: never more
