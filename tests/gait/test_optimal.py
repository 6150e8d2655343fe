"""Value iteration, the Bellman residual and greedy agreement on tiny MDPs with answers worked by hand."""

import numpy as np
import pytest

from legbots_cli.gait.optimal import (
    Model,
    bellman_residual,
    greedy_is_optimal,
    path,
    trailing_cycle,
    value_iteration,
)


def _two_state(r00: float, r01: float, r10: float, r11: float) -> Model:
    """Two states, actions 0 and 1 in each: action a leads to state a."""
    return Model(
        actions=np.array([[0, 1], [0, 1]]),
        reward=np.array([[r00, r01], [r10, r11]], dtype=float),
        s_next=np.array([[0, 1], [0, 1]]),
    )


def test_known_answer_gamma_half() -> None:
    # V(1) = 2 / (1 - 0.5) = 4 (stay); V(0) = max(0.5 V(0), 1 + 0.5 * 4) = 3
    m = _two_state(0.0, 1.0, 0.0, 2.0)
    opt = value_iteration(m, 0.5)
    np.testing.assert_allclose(opt.q, [[1.5, 3.0], [1.5, 4.0]], atol=1e-10)
    assert opt.policy(m).tolist() == [1, 1]
    assert opt.tied_states() == 0
    assert bellman_residual(opt.q, m, 0.5) < 1e-11  # the full Q matrix is the slot matrix here (actions 0, 1)
    assert bellman_residual(np.zeros((2, 2)), m, 0.5) == pytest.approx(2.0)


def test_looks_ahead_past_a_smaller_immediate_reward() -> None:
    # state 0: stay for 1 now, or move to state 1 for 0 now and 3 per step after; gamma 0.9: V(1) = 30,
    # Q(0, 1) = 27 > Q(0, 0) = 1 + 0.9 * 27 = 25.3, so pi*(0) = 1 though its reward is lower
    m = _two_state(1.0, 0.0, 3.0, 3.0)
    opt = value_iteration(m, 0.9)
    np.testing.assert_allclose(opt.q[0], [25.3, 27.0], atol=1e-9)
    assert opt.policy(m)[0] == 1
    np.testing.assert_allclose(opt.q[1], [27.3, 30.0], atol=1e-9)  # leaving state 1: 3 + 0.9 * 27
    assert opt.tied_states() == 0
    states, cycle = path(m, opt.policy(m), 0)
    assert states == [0, 1] and cycle == 1


def test_ties_and_greedy_agreement() -> None:
    m = _two_state(1.0, 1.0, 0.0, 1.0)  # gamma 0: state 0 ties, state 1 prefers action 1
    opt = value_iteration(m, 0.0)
    assert opt.tied_states() == 1 and opt.policy(m).tolist() == [0, 1]  # ties: the lowest action index
    zero = np.zeros((2, 2))
    assert greedy_is_optimal(zero, m, opt).tolist() == [True, False]  # at Q = 0 every action is greedy
    learned = np.array([[0.0, 0.7], [0.2, 0.9]])
    assert greedy_is_optimal(learned, m, opt).tolist() == [True, True]
    wrong = np.array([[0.0, 0.7], [0.9, 0.2]])
    assert greedy_is_optimal(wrong, m, opt).tolist() == [True, False]


def test_gathers_feasible_slots_of_a_wider_q() -> None:
    # three actions in a full Q matrix, two feasible per state (columns 0 and 2)
    m = Model(
        actions=np.array([[0, 2], [0, 2]]), reward=np.array([[0.0, 1.0], [1.0, 0.0]]), s_next=np.array([[0, 1], [0, 1]])
    )
    opt = value_iteration(m, 0.5)
    q_full = np.zeros((2, 3))
    q_full[:, [0, 2]] = opt.q
    q_full[:, 1] = 99.0  # an infeasible column never counts
    assert bellman_residual(q_full, m, 0.5) < 1e-11
    assert greedy_is_optimal(q_full, m, opt).all()
    assert opt.policy(m).tolist() == [2, 0]


def test_cycle_of_a_walked_sequence() -> None:
    assert trailing_cycle([0, 1, 2, 3, 4, 5, 6, 7, 4, 5, 6, 7, 4, 5, 6, 7]) == 4
    assert trailing_cycle([3, 3, 3, 3]) == 1
    assert trailing_cycle(list(range(10))) == 0


def test_bad_model_is_refused() -> None:
    with pytest.raises(ValueError):
        Model(actions=np.array([[0, 1]]), reward=np.array([[0.0, 1.0]]), s_next=np.array([[0, 5]]))
    with pytest.raises(ValueError):
        Model(actions=np.array([[0, 1]]), reward=np.array([[0.0, np.nan]]), s_next=np.array([[0, 0]]))
