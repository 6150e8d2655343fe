"""The feasible set of §5.2, derived from its rule, has the thesis's 45927 pairs (8.64 % of 729^2)."""

import numpy as np

from legbots_cli.gait import states as S
from legbots_cli.gait.feasible import feasible_actions, feasible_count, feasible_mask, leg_move_allowed


def test_count_is_thesis_45927() -> None:
    assert feasible_count() == 45927
    assert round(100 * feasible_count() / 729**2, 2) == 8.64


def test_rule_brute_force_agrees() -> None:
    mask = feasible_mask()
    cycle = {(0, 0), (1, 1), (2, 2), (0, 1), (1, 2), (2, 0)}
    rng = np.random.default_rng(0)
    for s, a in rng.integers(729, size=(3000, 2)):
        ds, da = S.decode(int(s)), S.decode(int(a))
        expected = all((x, y) in cycle for x, y in zip(ds, da, strict=True)) and s != a
        assert mask[s, a] == expected


def test_text_examples_are_excluded() -> None:
    assert not leg_move_allowed(S.LIFTED, S.BACK)  # "lifted, moving to state 3 does not make sense"
    assert not leg_move_allowed(S.FRONT, S.LIFTED)  # "state 2, moving back to state 1 does not help"
    assert leg_move_allowed(S.BACK, S.LIFTED)
    assert not feasible_mask()[0, 0]
    assert len(feasible_actions(0)) == 63
    assert all(len(feasible_actions(s)) == 63 for s in range(729))
