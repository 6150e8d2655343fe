"""The base-3 state codec of eq. (5.1) round-trips, leg 1 most significant."""

import numpy as np
import pytest

from legbots_cli.gait import states as S


def test_codec_round_trips_all_729() -> None:
    for j in range(S.N_STATES):
        assert S.encode(S.decode(j)) == j
    assert S.N_STATES == 729 and S.N_ACTIONS == 729


def test_leg1_most_significant_and_known_codes() -> None:
    assert S.encode((0, 0, 0, 0, 0, 0)) == 0
    assert S.encode((1, 0, 0, 0, 0, 0)) == 243
    assert S.encode((0, 0, 0, 0, 0, 1)) == 1
    assert S.encode((2, 2, 2, 2, 2, 2)) == 728
    assert S.decode(5) == (0, 0, 0, 0, 1, 2)
    assert S.label(243 + 2) == "100002"


def test_digits_table_matches_decode() -> None:
    table = S.digits_table()
    assert table.shape == (729, 6)
    for j in (0, 1, 100, 500, 728):
        assert tuple(table[j]) == S.decode(j)


def test_codec_rejects_bad_input() -> None:
    with pytest.raises(ValueError):
        S.encode((0, 0, 3, 0, 0, 0))
    with pytest.raises(ValueError):
        S.decode(729)
    with pytest.raises(ValueError):
        S.encode(np.zeros(5, dtype=int))
