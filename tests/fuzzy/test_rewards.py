"""The thesis rewards: eq. (5.6) by hand, eq. (5.7), and the reconstructed fuzzy systems' direction."""

import numpy as np
import pytest

from legbots_cli.fuzzy.rewards import functional_reward, lambda_of, reward


def test_functional_reward_eq_5_6() -> None:
    r = functional_reward(0.03, 0.01, 0.0, 0.0, 0.02, 0.0, floor=1e-3)
    assert r == pytest.approx(0.03 / np.sqrt(0.01**2 + 0.02**2 + 1e-6))
    assert functional_reward(-0.03, 0.01, 0, 0, 0, 0) < 0


def test_lambda_eq_5_7() -> None:
    assert lambda_of(3.0, 0.0, 4.0, 0.0, 0.0) == pytest.approx(5.0)


@pytest.mark.parametrize("kind", ["fuzzy6", "fuzzy_lambda", "functional"])
def test_forward_is_good_other_motion_is_bad(kind: str) -> None:
    z = np.zeros(1)
    fwd = reward(kind, z + 0.03, z + 0.001, z, z, z, z + 0.001)
    still = reward(kind, z, z + 0.001, z, z, z, z + 0.001)
    back = reward(kind, z - 0.03, z + 0.001, z, z, z, z + 0.001)
    wobbly_fwd = reward(kind, z + 0.03, z + 0.02, z + 0.02, z + 0.1, z + 0.1, z + 0.1)
    assert fwd[0] > still[0] > back[0]
    assert fwd[0] > wobbly_fwd[0]


def test_unknown_reward() -> None:
    with pytest.raises(ValueError):
        reward("nope", 0, 0, 0, 0, 0, 0)
