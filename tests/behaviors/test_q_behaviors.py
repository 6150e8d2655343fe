"""Q-learning behaviours: sec. 3.1 state and reward designs from hand-made readings, and the learner's bookkeeping."""

import numpy as np
import pytest

from legbots_cli.behaviors.q_behaviors import AvoidDesign, QAction, QBehavior, SearchDesign, pair_state
from legbots_cli.behaviors.readings import TOUCHING_CM, RangeLatch, Readings

AV = AvoidDesign(near_cm=30.0, very_near_cm=15.0)
SE = SearchDesign(near_level=230.0, very_near_level=330.0)


def _us(left: float, right: float) -> Readings:
    return Readings(us_left_cm=left, us_right_cm=right, light_left=200.0, light_right=200.0)


def _light(left: float, right: float) -> Readings:
    return Readings(us_left_cm=255.0, us_right_cm=255.0, light_left=left, light_right=right)


def test_pair_state_numbering_follows_section_3_1() -> None:
    assert [pair_state(False, False), pair_state(True, False), pair_state(False, True), pair_state(True, True)] == [
        0,
        1,
        2,
        3,
    ]


@pytest.mark.parametrize(
    "left,right,state,reward",
    [
        (255, 255, 0, 2.0),  # nothing in range: far both, not very near
        (20, 100, 1, 2.0),  # near left only, not very near
        (100, 25, 2, 2.0),  # near right only
        (20, 25, 3, 2.0),  # near both, neither very near
        (10, 100, 1, -1.0),  # very near on the left only
        (100, 5, 2, -1.0),  # very near on the right only
        (12, 25, 3, -1.0),  # near both, very near on one side
        (10, 14, 3, -2.0),  # very near on both sides
        (30, 15, 2, 2.0),  # strict thresholds: exactly 30 cm is far, exactly 15 cm near but not very near
    ],
)
def test_avoid_state_and_reward(left: float, right: float, state: int, reward: float) -> None:
    r = _us(left, right)
    assert AV.state(r) == state
    assert AV.reward(r) == reward


@pytest.mark.parametrize(
    "left,right,state,reward",
    [
        (200, 200, 0, -2.0),  # candle out of sight: far both, neither very near
        (260, 210, 1, -2.0),  # near left only
        (210, 300, 2, -2.0),  # near right only
        (300, 300, 3, -2.0),  # near both, neither very near
        (400, 250, 3, -1.0),  # very near on the left only
        (240, 500, 3, -1.0),  # very near on the right only
        (350, 200, 1, -1.0),  # very near left, right far
        (400, 420, 3, 4.0),  # very near on both sides: facing the candle close up
    ],
)
def test_search_state_and_reward(left: float, right: float, state: int, reward: float) -> None:
    r = _light(left, right)
    assert SE.state(r) == state
    assert SE.reward(r) == reward


def _behaviour(alpha: float = 0.5, gamma: float = 0.5) -> QBehavior:
    acts = [QAction("forward", 0.4, 0.0), QAction("left", 0.1, 0.3), QAction("right", 0.1, -0.3)]
    return QBehavior.create("avoid", acts, alpha=alpha, gamma=gamma)


def test_everywhere_the_learner_acts_and_learns_in_state_0() -> None:
    """everywhere=True (scope alone, not the paper's): the learned behaviour drives in all four states, state 0 too."""
    qb = QBehavior.create("avoid", _behaviour().actions, alpha=0.5, gamma=0.5, everywhere=True)
    rng = np.random.default_rng(0)
    a, resp = qb.propose(0, rng)
    assert 0 <= a < 3 and resp.active and (resp.v, resp.omega) == (qb.actions[a].v, qb.actions[a].omega)
    qb.commit(0, a)
    qb.observe(0, 2.0)
    assert qb.learner.q[0, a] == pytest.approx(1.0)


def test_as_a_layer_state_0_is_handed_off_and_its_value_learned() -> None:
    """Fig. 7 (the paper's, every Q experiment): released in states 1-3; the lower layers' state-0 iterations teach Q(0, .)."""
    qb = _behaviour(alpha=0.5, gamma=0.5)
    rng = np.random.default_rng(0)
    a, resp = qb.propose(0, rng)
    assert a == -1 and not resp.active
    a, resp = qb.propose(2, rng)
    assert 0 <= a < 3 and resp.active
    with pytest.raises(ValueError):
        qb.hand_off(2)
    qb.hand_off(0)
    tr = qb.observe(0, 2.0)  # wander drove one iteration in state 0 and earned +2
    assert tr is not None and tr.action == -1 and np.allclose(qb.learner.q[0], 1.0)  # never a frozen zero
    qb.commit(3, 1)
    qb.observe(0, 2.0)  # leaving "near both" for state 0 bootstraps on the learned value of state 0
    assert qb.learner.q[3, 1] == pytest.approx(0.5 * (2.0 + 0.5 * 1.0))


def test_range_latch_a_bump_is_very_near_and_punished() -> None:
    """An echo lost right after a near reading, or a touching side, reads 0 cm: a bump yields a negative reward."""
    latch = RangeLatch(near_cm=30.0)
    assert latch.apply(_us(20, 120)) == _us(20, 120)
    lost = latch.apply(_us(255, 120))  # the box came inside the minimum range on the left
    assert lost.us_left_cm == TOUCHING_CM and AV.reward(lost) == -1.0 and AV.state(lost) == 1
    assert latch.apply(_us(255, 255)).us_left_cm == TOUCHING_CM  # still no echo: still touching
    assert latch.apply(_us(40, 255)).us_left_cm == 40  # a real echo again; the right side was far: stays 255
    pressed = RangeLatch(near_cm=30.0).apply(_us(255, 255), touch_left=True, touch_right=True)
    assert AV.reward(pressed) == -2.0 and AV.state(pressed) == 3
    assert RangeLatch(near_cm=30.0).apply(_us(255, 255)) == _us(255, 255)  # open space is no bump


def test_observe_applies_watkins_update_only_after_commit() -> None:
    qb = _behaviour(alpha=0.5, gamma=0.5)
    assert qb.observe(1, 2.0) is None  # nothing pending: no update
    qb.learner.q[3] = [1.0, 4.0, 0.0]
    qb.commit(1, 2)
    tr = qb.observe(3, -1.0)
    # Q(1,2) <- 0 + 0.5 * (-1 + 0.5 * max Q(3,.) - 0) = 0.5 * (-1 + 2) = 0.5
    assert tr is not None and (tr.state, tr.action, tr.next_state, tr.reward) == (1, 2, 3, -1.0)
    assert qb.learner.q[1, 2] == pytest.approx(0.5) and tr.delta == pytest.approx(0.5)
    assert qb.pending is None and qb.observe(3, 2.0) is None
    qb.commit(1, 0)
    qb.observe(3, 4.0, terminal=True)  # terminal: no bootstrap
    assert qb.learner.q[1, 0] == pytest.approx(2.0)


def test_greedy_prefers_the_rewarded_action_and_avoids_the_punished_one() -> None:
    qb = _behaviour(alpha=1.0, gamma=0.0)
    rng = np.random.default_rng(1)
    qb.commit(3, 0)
    qb.observe(3, -2.0)  # forward in "near both" punished
    chosen = {qb.propose(3, rng)[0] for _ in range(50)}
    assert 0 not in chosen and chosen == {1, 2}  # random tie-break between the untried turns
    qb.commit(3, 1)
    qb.observe(0, 2.0)
    assert {qb.propose(3, rng)[0] for _ in range(20)} == {1}


def test_first_tie_break_takes_the_first_maximum_without_a_draw() -> None:
    """tie_break first (the NXC argmax loop): all-zero Q -> action 0; after punishing it, action 1; no rng draw."""
    acts = [QAction("forward", 0.4, 0.0), QAction("left", 0.1, 0.3), QAction("right", 0.1, -0.3)]
    qb = QBehavior.create("avoid", acts, 1.0, 0.0, tie_break="first")
    rng = np.random.default_rng(1)
    before = rng.bit_generator.state
    assert qb.propose(3, rng)[0] == 0
    qb.commit(3, 0)
    qb.observe(3, -2.0)
    assert {qb.propose(3, rng)[0] for _ in range(20)} == {1}  # the first of the tied untried actions, every time
    assert rng.bit_generator.state == before  # greedy with a first-max tie-break draws nothing
