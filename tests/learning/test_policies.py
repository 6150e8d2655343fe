"""Action-selection policies: exploration rate, eq. (5.8) probabilities, UCB order, random tie-break."""

import numpy as np
import pytest

from legbots_cli.learning import policies as P


def test_epsilon_greedy_explores_at_stated_rate() -> None:
    rng = np.random.default_rng(11)
    values = np.array([0.0, 3.0, 1.0, -1.0])
    eps, n = 0.2, 40000
    picks = np.array([P.epsilon_greedy(values, rng, eps) for _ in range(n)])
    non_greedy = np.mean(picks != 1)
    expected = eps * 3 / 4  # a random draw hits the greedy action 1 time in 4
    assert abs(non_greedy - expected) < 4 * np.sqrt(expected * (1 - expected) / n)
    assert set(np.unique(picks)) == {0, 1, 2, 3}


def test_epsilon_greedy_respects_mask() -> None:
    rng = np.random.default_rng(3)
    values = np.array([9.0, 0.0, 1.0])
    mask = np.array([False, True, True])
    picks = {P.epsilon_greedy(values, rng, 0.5, mask) for _ in range(500)}
    assert picks == {1, 2}


def test_softmax_probabilities_match_eq_5_8() -> None:
    values = np.array([0.5, -1.0, 2.0, 0.0])
    beta = 1.7
    expected = np.exp(beta * values) / np.exp(beta * values).sum()
    np.testing.assert_allclose(P.softmax_probabilities(values, beta), expected, rtol=1e-12)
    mask = np.array([True, False, True, True])
    em = np.where(mask, np.exp(beta * values), 0.0)
    np.testing.assert_allclose(P.softmax_probabilities(values, beta, mask), em / em.sum(), rtol=1e-12)


def test_softmax_draws_follow_eq_5_8() -> None:
    rng = np.random.default_rng(5)
    values = np.array([0.5, -1.0, 2.0, 0.0])
    beta, n = 0.8, 40000
    p = P.softmax_probabilities(values, beta)
    freq = np.bincount([P.softmax(values, rng, beta) for _ in range(n)], minlength=4) / n
    assert np.all(np.abs(freq - p) < 4 * np.sqrt(p * (1 - p) / n) + 1e-9)


def test_ucb_tries_every_action_before_repeating() -> None:
    rng = np.random.default_rng(2)
    n_actions = 7
    values = np.array([5.0, 0.0, 1.0, 2.0, -3.0, 0.5, 4.0])
    counts = np.zeros(n_actions)
    first = []
    for t in range(1, n_actions + 1):
        a = P.ucb(values, rng, counts, t, reward_bound=1.0)
        first.append(a)
        counts[a] += 1
    assert sorted(first) == list(range(n_actions))
    # then the bound of eq. (5.9): with equal counts the highest value wins
    assert P.ucb(values, rng, counts, n_actions + 1) == 0


def test_ucb_scores_eq_5_9() -> None:
    scores = P.ucb_scores(np.array([1.0, 2.0]), np.array([4, 1]), t=10, reward_bound=2.0)
    np.testing.assert_allclose(scores, [1 + 2 * np.sqrt(2 * np.log(10) / 4), 2 + 2 * np.sqrt(2 * np.log(10))])


def test_ties_break_at_random_deterministically() -> None:
    values = np.array([1.0, 1.0, 0.0])
    draws = [P.greedy(values, np.random.default_rng(42)) for _ in range(1)]
    rng = np.random.default_rng(42)
    seq = [P.greedy(values, rng) for _ in range(200)]
    assert set(seq) == {0, 1}
    rng2 = np.random.default_rng(42)
    assert seq == [P.greedy(values, rng2) for _ in range(200)]
    assert draws[0] == seq[0]


def test_random_action_uniform_over_mask() -> None:
    rng = np.random.default_rng(9)
    mask = np.array([True, False, True, True])
    picks = np.array([P.random_action(np.zeros(4), rng, mask) for _ in range(3000)])
    assert 1 not in picks
    freq = np.bincount(picks, minlength=4)[[0, 2, 3]] / 3000
    assert np.all(np.abs(freq - 1 / 3) < 0.04)


def test_select_action_dispatch_and_errors() -> None:
    rng = np.random.default_rng(0)
    v = np.array([0.0, 1.0])
    assert P.select_action("greedy", v, rng) == 1
    assert P.select_action("ucb", v, rng, counts=np.array([1, 0]), t=1) == 1
    with pytest.raises(ValueError):
        P.select_action("nope", v, rng)
    with pytest.raises(ValueError):
        P.greedy(v, rng, np.array([False, False]))
