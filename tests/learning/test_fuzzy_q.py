"""Known-answer tests of fuzzy Q-learning (Glorennec & Jouffe 1997): memberships, tabular limit, a 1-D toy optimum."""

from __future__ import annotations

import numpy as np
import pytest
import skfuzzy as fuzz

from legbots_cli.learning.fuzzy_q import (
    FQLSettings,
    FQLSystem,
    FuzzyQ,
    Partition,
    firing_strengths,
    triangular_memberships,
)
from legbots_cli.learning.policies import epsilon_greedy
from legbots_cli.learning.q_learning import QLearner


def test_memberships_match_scikit_fuzzy() -> None:
    """The strong triangular partition equals skfuzzy trapmf (shoulders) / trimf (inner sets) at every x."""
    c = np.array([0.0, 300.0, 1000.0])
    xs = np.linspace(-50.0, 1100.0, 237)
    ref = np.stack(
        [
            fuzz.trapmf(xs, [-1e9, -1e9, c[0], c[1]]),
            fuzz.trimf(xs, [c[0], c[1], c[2]]),
            fuzz.trapmf(xs, [c[1], c[2], 1e9, 1e9]),
        ],
        axis=1,
    )
    ours = np.stack([triangular_memberships(float(x), c) for x in xs])
    np.testing.assert_allclose(ours, ref, atol=1e-9)
    assert np.allclose(ours.sum(axis=1), 1.0)


def test_firing_strengths_product_and_order() -> None:
    """Product t-norm, C order over inputs: rule (i, j) of a 2 x 3 grid is index 3 i + j."""
    phi = firing_strengths([np.array([0.25, 0.75]), np.array([0.0, 0.4, 0.6])])
    assert phi.shape == (6,)
    np.testing.assert_allclose(phi, [0.0, 0.1, 0.15, 0.0, 0.3, 0.45])
    assert firing_strengths([np.array([0.0, 0.0])]).sum() == 0.0


def test_inferred_action_q_and_value_by_hand() -> None:
    """A(x), Q(x, A), V(x) and the proportional update on a two-rule, two-action system, computed by hand."""
    sys_ = FQLSystem.create([Partition("x", (0.0, 1.0))], np.array([[-1.0], [1.0]]), FQLSettings(alpha=0.5, gamma=0.9))
    sys_.learner.q[:] = [[1.0, 2.0], [4.0, 3.0]]
    phi = sys_.firing([0.25])
    np.testing.assert_allclose(phi, [0.75, 0.25])
    chosen = np.array([0, 0])
    assert sys_.inferred_action(phi, chosen)[0] == pytest.approx(-1.0)
    assert sys_.learner.q_value(phi, chosen) == pytest.approx(0.75 * 1 + 0.25 * 4)
    assert sys_.learner.value(phi) == pytest.approx(0.75 * 2 + 0.25 * 4)
    phi2 = sys_.firing([1.0])  # rule 1 only: V = 4
    td = sys_.learner.update(phi, chosen, reward=1.0, phi_next=phi2)
    assert td == pytest.approx(1.0 + 0.9 * 4.0 - 1.75)
    np.testing.assert_allclose(sys_.learner.q, [[1.0 + 0.5 * td * 0.75, 2.0], [4.0 + 0.5 * td * 0.25, 3.0]])


def _chain_mdp(s: int, a: int, n: int) -> tuple[int, float, bool]:
    """A 5-state chain: action 1 moves right, 0 left; reaching the right end pays 1 and ends; each step -0.05."""
    s2 = min(n - 1, s + 1) if a == 1 else max(0, s - 1)
    return s2, (1.0 if s2 == n - 1 else -0.05), s2 == n - 1


def test_crisp_memberships_equal_tabular_q_learning_step_for_step() -> None:
    """One-hot memberships (a crisp partition): FQL's choices and q's equal tabular Q-learning's at every step."""
    n, n_act = 5, 2
    fql = FuzzyQ(n, n_act, FQLSettings(alpha=0.3, gamma=0.9, epsilon=0.2))
    tab = QLearner(n, n_act, alpha=0.3, gamma=0.9)
    rng_f, rng_t = np.random.default_rng(11), np.random.default_rng(11)
    onehot = np.eye(n)
    steps = 0
    for _ in range(40):
        s = 0
        for _ in range(30):
            phi = onehot[s]
            chosen = fql.select(phi, rng_f)
            a_tab = epsilon_greedy(tab.q[s], rng_t, 0.2)
            assert chosen[s] == a_tab and np.all(np.delete(chosen, s) == -1)
            s2, r, done = _chain_mdp(s, a_tab, n)
            fql.update(phi, chosen, r, onehot[s2], terminal=done)
            tab.update(s, a_tab, r, s2, terminal=done)
            np.testing.assert_array_equal(fql.q, tab.q)
            steps += 1
            s = s2
            if done:
                break
    assert steps > 100
    assert np.all(fql.greedy()[:-1] == 1)  # learned: always move right


def test_one_dimensional_toy_converges_to_known_optimum() -> None:
    """Continuous 1-D toy: x ~ U[0, 1], reward -(A(x) - x)^2, one step. With centres = candidate actions = {0, .25,
    .5, .75, 1} the optimum is rule i choosing action i, whose inferred action A(x) = x exactly; FQL finds it."""
    centres = (0.0, 0.25, 0.5, 0.75, 1.0)
    sys_ = FQLSystem.create(
        [Partition("x", centres)], np.array(centres)[:, None], FQLSettings(alpha=0.1, gamma=0.0, epsilon=0.3)
    )
    rng = np.random.default_rng(3)
    for _ in range(6000):
        x = float(rng.uniform())
        phi = sys_.firing([x])
        chosen = sys_.learner.select(phi, rng)
        a = sys_.inferred_action(phi, chosen)[0]
        sys_.learner.update(phi, chosen, -((a - x) ** 2), None, terminal=True)
    np.testing.assert_array_equal(sys_.learner.greedy(), np.arange(5))
    grid = np.linspace(0.0, 1.0, 41)
    err = max(abs(sys_.greedy_action([x])[0] - x) for x in grid)
    assert err < 1e-9


def test_weight_scales_the_step() -> None:
    """weight w gives the update of learning rate alpha * w (a coordinator's share of the executed command)."""
    a, b = FuzzyQ(2, 2, FQLSettings(alpha=0.5, gamma=0.0)), FuzzyQ(2, 2, FQLSettings(alpha=0.25, gamma=0.0))
    phi, c = np.array([0.6, 0.4]), np.array([1, 0])
    a.update(phi, c, 1.0, None, terminal=True, weight=0.5)
    b.update(phi, c, 1.0, None, terminal=True)
    np.testing.assert_allclose(a.q, b.q)


def test_traces_off_by_default_and_lambda_zero_is_plain_update() -> None:
    """lambda = 0 with traces gives the same q's as no traces; lambda > 0 also credits the previous choice."""
    a = FuzzyQ(3, 2, FQLSettings(alpha=0.5, gamma=0.9))
    b = FuzzyQ(3, 2, FQLSettings(alpha=0.5, gamma=0.9, trace_lambda=0.8))
    phi0, phi1 = np.array([1.0, 0.0, 0.0]), np.array([0.0, 1.0, 0.0])
    c0, c1 = np.array([1, -1, -1]), np.array([-1, 0, -1])
    for learner in (a, b):
        learner.update(phi0, c0, 0.0, phi1)
        learner.update(phi1, c1, 1.0, None, terminal=True)
    assert a.q[0, 1] == 0.0 and a.q[1, 0] == pytest.approx(0.5)
    assert b.q[1, 0] == pytest.approx(0.5)
    assert b.q[0, 1] == pytest.approx(0.5 * 1.0 * 0.9 * 0.8)
    assert np.all(b.traces == 0.0)  # cleared at the terminal step


def test_bad_parameters_raise() -> None:
    for bad in ({"alpha": 0.0}, {"alpha": 1.5}, {"gamma": 1.0}, {"epsilon": -0.1}, {"trace_lambda": 1.2}):
        with pytest.raises(ValueError, match=next(iter(bad))):
            FQLSettings(**{"alpha": 0.5, "gamma": 0.5, **bad})
    with pytest.raises(ValueError):
        Partition("x", (1.0, 0.0))
    with pytest.raises(ValueError):
        FQLSystem.create([Partition("x", (0.0, 1.0))], np.eye(2), FQLSettings(0.5, 0.5)).firing([0.1, 0.2])


def test_settings_are_built_from_a_tasks_params() -> None:
    """The five values travel as one frozen object, taken from the task's Params with its values."""
    from dataclasses import FrozenInstanceError

    from legbots_cli.tasks.params.seastar import SeastarNavParams

    p = SeastarNavParams(alpha=0.3, gamma=0.8, epsilon=0.05, q_init=1.0, trace_lambda=0.5)
    s = FQLSettings.of(p)
    assert s == FQLSettings(0.3, 0.8, 0.05, 1.0, 0.5)
    with pytest.raises(FrozenInstanceError):
        s.alpha = 0.9  # type: ignore[misc]
    assert FuzzyQ(2, 3, s).q.tolist() == [[1.0] * 3] * 2
