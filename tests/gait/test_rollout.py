"""The half-cycle tripod baseline: its moves in the 3-state language (known answers) and a seeded short walk."""

import pandas as pd
import pytest

from legbots_cli.gait.feasible import feasible_mask
from legbots_cli.gait.rollout import TRIPOD_CYCLE, summarise, tripod_policy, walk
from legbots_cli.gait.states import LIFTED, decode, encode, label
from legbots_cli.gait.transition import SimSettings


def _down_through(s: int, a: int) -> int:
    """Legs on the ground at both ends of a move (a leg down in s and in a never leaves the ground)."""
    return sum(x != LIFTED and y != LIFTED for x, y in zip(decode(s), decode(a), strict=True))


def test_cycle_is_the_half_cycle_tripod() -> None:
    pi = tripod_policy()
    assert [label(c) for c in TRIPOD_CYCLE] == ["020202", "121212", "202020", "212121"]
    for i, s in enumerate(TRIPOD_CYCLE):
        assert pi(s) == TRIPOD_CYCLE[(i + 1) % 4]
    # each tripod spends one move lifted, one pushing (front -> back) and two back or landing: half a cycle apart
    a_legs = [decode(c)[0] for c in TRIPOD_CYCLE]
    b_legs = [decode(c)[1] for c in TRIPOD_CYCLE]
    assert a_legs == [0, 1, 2, 2] and b_legs == [2, 2, 0, 1]
    assert b_legs == a_legs[2:] + a_legs[:2]


def test_every_move_is_feasible_and_keeps_three_feet_down() -> None:
    pi, mask = tripod_policy(), feasible_mask()
    s, seq = 0, []
    for _ in range(14):
        a = pi(s)
        assert mask[s, a]
        seq.append((s, a))
        s = a
    assert [label(a) for _, a in seq[:3]] == ["111111", "121212", "202020"]  # stand up on six, enter the cycle
    for s, a in seq[1:]:  # after standing up from s0 (all lifted, the trunk on the ground)
        assert _down_through(s, a) >= 3, (label(s), label(a))


def test_the_old_third_cycle_move_would_have_no_foot_down() -> None:
    """The move the earlier baseline made, 202020 -> 010101, keeps no leg on the ground; the new cycle never."""
    assert _down_through(encode([2, 0] * 3), encode([0, 1] * 3)) == 0
    assert min(_down_through(s, tripod_policy()(s)) for s in TRIPOD_CYCLE) == 3


def test_a_limp_leg_does_not_stop_the_other_five() -> None:
    pi = tripod_policy()
    s = encode([0, 0, 0, 2, 0, 2])  # 020202 with leg 2 stuck lifted
    a = decode(pi(s))
    assert [a[i] for i in (0, 2, 3, 4, 5)] == [1, 1, 2, 1, 2]  # the others go on to 121212
    # a leg 2 that never leaves "lifted" (limp, hanging): the other five keep cycling, no self-loop
    seen, s = [], 0
    for _ in range(16):
        a = list(decode(pi(s)))
        a[1] = LIFTED
        s = encode(a)
        seen.append(s)
    others = {tuple(decode(x)[i] for i in (0, 2, 3, 4, 5)) for x in seen[4:]}
    assert len(others) == 4  # all four phases of the cycle, over and over


@pytest.fixture(scope="module")
def tripod_walk():
    return walk(tripod_policy(), 18, SimSettings())


def test_tripod_walk_keeps_three_feet_down_and_walks_straight(tripod_walk) -> None:
    """Seeded short physics run (18 moves, 4 cycles): >= 3 feet down after every move; the report's straightness
    criterion (per move and per metre: distance, drift, heading, tilt, no fall) and the thesis's (+x) hold."""
    from legbots_cli.report.gait_learning import mainly_x, walks_straight

    steps = tripod_walk
    assert (steps["next_state"] == steps["action"]).all()  # every leg reached its target state
    assert int(steps["feet_down"].min()) >= 3
    summary = summarise(steps)
    assert summary["distance_x_m"] > 0.5
    assert walks_straight(pd.DataFrame([summary]), len(steps)).all(), summary
    assert mainly_x(pd.DataFrame([summary])).all()
    assert summary["cycle_length"] == 4  # the half-cycle tripod repeats every 4 moves


def test_feet_stay_down_within_every_cycle_move() -> None:
    """Within each move (every physics step) at least three feet touch the ground, once the robot stood up."""
    from legbots_cli.gait.transition import TransitionSimulator

    sim = TransitionSimulator(SimSettings())
    try:
        pi, s = tripod_policy(), encode([1] * 6)
        sim._start(s)
        lowest = []
        for _ in range(8):
            a = pi(s)
            counts: list[int] = []
            sim.drive(s, a, lambda k, c=counts: c.append(int(sim.robot.foot_contacts().sum())), 2)
            lowest.append(min(counts))
            s = a
        assert min(lowest) >= 3, lowest
    finally:
        sim.close()
