"""Short seeded PyBullet runs of Sim(s, a): standing up, a stance stroke moves the trunk forward, a limp leg."""

import numpy as np
import pytest

from legbots_cli.gait.states import encode
from legbots_cli.gait.transition import SimSettings, TransitionSimulator

STAND = encode([1] * 6)  # all feet down in front
BACK = encode([2] * 6)  # all feet down behind


@pytest.fixture(scope="module")
def sim():
    s = TransitionSimulator(SimSettings())
    yield s
    s.close()


def test_all_feet_front_to_back_pushes_trunk_forward(sim) -> None:
    t = sim(STAND, BACK)
    assert t.s_next == BACK
    assert 0.03 < t.dx_m < 0.12  # the 8 cm step of geometry.yaml, minus slip
    assert abs(t.dy_m) < 0.02 and not t.fell


def test_standing_up_from_lifted_raises_trunk(sim) -> None:
    t = sim(0, STAND)
    assert t.dz_m > 0.03 and t.s_next == STAND


def test_pure_and_repeatable(sim) -> None:
    a = sim(STAND, BACK)
    sim(0, STAND)
    assert sim(STAND, BACK) == a  # restored from the saved settled state: bit-identical


def test_limp_leg_does_not_follow_target() -> None:
    s = TransitionSimulator(SimSettings(), faults=(2,))
    try:
        t = s(0, STAND)  # stand up from all lifted: the limp leg 2 cannot put its foot down
        legs = [int(d) for d in np.base_repr(t.s_next, 3).zfill(6)]
        assert t.s_next != STAND and legs[1] == 0
        assert legs[0] == 1 and legs[2] == 1
    finally:
        s.close()


def test_transitions_do_not_depend_on_fill_order() -> None:
    """Two fresh simulators, the same pairs in two orders: bit-identical transitions (so a shared cache filled in
    any order by any process gives the same learned tables)."""
    from legbots_cli.gait.feasible import feasible_actions

    pairs = [(s, int(a)) for s in (0, STAND, BACK, 100, 500) for a in feasible_actions(s)[:3]]
    out = []
    for order in (pairs, pairs[::-1]):
        sim = TransitionSimulator(SimSettings())
        try:
            out.append({sa: sim(*sa) for sa in order})
        finally:
            sim.close()
    assert out[0] == out[1]
