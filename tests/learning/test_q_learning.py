"""Q-learning converges to the analytic Q* of a tiny deterministic MDP; the feasible-set max is respected."""

import numpy as np
import pytest

from legbots_cli.learning.policies import random_action
from legbots_cli.learning.q_learning import QLearner

# Two states, two actions, deterministic: (s, a) -> (s', r)
MDP = {(0, 0): (0, 0.0), (0, 1): (1, 1.0), (1, 0): (0, 2.0), (1, 1): (1, 0.0)}
GAMMA = 0.5
# Bellman optimality by hand: V0 = 1 + g V1, V1 = 2 + g V0  ->  V0 = 8/3, V1 = 10/3
Q_STAR = np.array([[0 + GAMMA * 8 / 3, 1 + GAMMA * 10 / 3], [2 + GAMMA * 8 / 3, 0 + GAMMA * 10 / 3]])


def test_converges_to_analytic_q_star() -> None:
    rng = np.random.default_rng(7)
    learner = QLearner(2, 2, alpha=0.5, gamma=GAMMA)
    s = 0
    for _ in range(4000):
        a = random_action(learner.q[s], rng)
        s_next, r = MDP[(s, a)]
        learner.update(s, a, r, s_next)
        s = s_next
    np.testing.assert_allclose(learner.q, Q_STAR, atol=1e-9)
    assert learner.explored_fraction() == 1.0
    assert learner.visits.sum() == 4000


def test_update_is_eq_5_12_and_returns_td_change() -> None:
    learner = QLearner(2, 2, alpha=0.25, gamma=0.9, q_init=1.0)
    change = learner.update(0, 1, r=2.0, s_next=1)
    expected = 0.25 * (2.0 + 0.9 * 1.0) + 0.75 * 1.0  # alpha [R + lambda max Q(s',.)] + (1 - alpha) Q
    assert learner.q[0, 1] == pytest.approx(expected)
    assert change == pytest.approx(expected - 1.0)
    assert learner.visits[0, 1] == 1


def test_bootstrap_max_ignores_infeasible_actions() -> None:
    mask = np.array([[True, True], [False, True]])
    learner = QLearner(2, 2, alpha=1.0, gamma=0.5, mask=mask)
    learner.q[1, 0] = 100.0  # infeasible entry: must not leak into the target
    learner.q[1, 1] = -2.0
    learner.update(0, 0, r=0.0, s_next=1)
    assert learner.q[0, 0] == pytest.approx(-1.0)
    with pytest.raises(ValueError):
        learner.update(1, 0, r=0.0, s_next=0)
    assert learner.explored_fraction() == pytest.approx(1 / 3)


def test_terminal_bootstraps_zero() -> None:
    learner = QLearner(1, 1, alpha=1.0, gamma=0.9, q_init=5.0)
    learner.update(0, 0, r=1.0, s_next=0, terminal=True)
    assert learner.q[0, 0] == pytest.approx(1.0)
