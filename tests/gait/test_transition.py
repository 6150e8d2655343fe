"""Sim(s, a): the move's trajectory (known answers), and short seeded PyBullet runs: standing up, a stance stroke
moves the trunk forward, the joints arrive together, a limp leg."""

import numpy as np
import pytest

from legbots_cli.gait.states import encode
from legbots_cli.gait.transition import SimSettings, TransitionSimulator, move_fraction, move_time_s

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


def test_cosine_profile_known_answers() -> None:
    """(1 - cos(pi u)) / 2: 0 at the start, half way at mid-time, 1 at the end, zero rate at both ends."""
    assert move_fraction(0.0, "cosine") == 0.0 and move_fraction(1.0, "cosine") == pytest.approx(1.0)
    assert move_fraction(0.5, "cosine") == pytest.approx(0.5)
    assert move_fraction(0.25, "cosine") == pytest.approx((1 - np.cos(np.pi / 4)) / 2)
    h = 1e-6
    assert move_fraction(h, "cosine") / h < 1e-4 and (1 - move_fraction(1 - h, "cosine")) / h < 1e-4
    assert move_fraction(0.3, "linear") == pytest.approx(0.3) and move_fraction(0.0, "step") == 1.0
    with pytest.raises(ValueError):
        SimSettings(drive="jump")


def test_move_time_keeps_the_peak_rate_at_servo_speed() -> None:
    """Linear: travel / speed; cosine: pi/2 times that, so its peak rate (pi/2 x mean) equals the servo speed."""
    q0, q1 = np.zeros((6, 3)), np.zeros((6, 3))
    q1[2, 1] = 0.6  # rad, the largest travel
    q1[0, 0] = -0.2
    assert move_time_s(q0, q1, 2.0, "linear") == pytest.approx(0.3)
    t = move_time_s(q0, q1, 2.0, "cosine")
    assert t == pytest.approx(0.3 * np.pi / 2)
    u = np.linspace(0, 1, 2001)
    rate = np.diff([move_fraction(x, "cosine") for x in u]) / np.diff(u) * 0.6 / t
    assert rate.max() == pytest.approx(2.0, rel=1e-3)


def test_joints_arrive_together(sim) -> None:
    """Cosine driving of a stance stroke: at mid-trajectory every moving joint is about half way (no joint runs
    ahead at its own servo speed), and at the end of the trajectory all are near a's angles."""
    q0, q1 = sim._config(STAND), sim._config(BACK)
    n_move, _ = sim.move_steps(STAND, BACK)
    seen = {}

    def look(k: int) -> None:
        seen[k] = sim.robot.joint_angles()

    sim._start(STAND)
    sim.drive(STAND, BACK, look, 1)
    moving = np.abs(q1 - q0) > 0.05
    half = (seen[n_move // 2] - q0)[moving] / (q1 - q0)[moving]
    assert np.all((half > 0.3) & (half < 0.7)), half
    assert np.abs(seen[n_move] - q1)[moving].max() < 0.1


def test_step_driving_lets_each_servo_slew_alone() -> None:
    """The earlier model (all targets at once): at mid-time the fast joints are already (almost) there while the
    slowest is not, which is what the smooth driving removes."""
    s = TransitionSimulator(SimSettings(drive="step"))
    try:
        q0, q1 = s._config(STAND), s._config(BACK)
        n_move, _ = s.move_steps(STAND, BACK)
        seen = {}
        s._start(STAND)
        s.drive(STAND, BACK, lambda k: seen.__setitem__(k, s.robot.joint_angles()), 1)
        moving = np.abs(q1 - q0) > 0.05
        frac = (seen[n_move // 2] - q0)[moving] / (q1 - q0)[moving]
        assert frac.max() - frac.min() > 0.3
    finally:
        s.close()
