"""The sea-star physics study's criteria (issue 32): known answers on hand-made outcomes and tables (no physics)."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

from legbots_cli.bench import seastar_physics as S
from legbots_cli.bench import seastar_physics_criteria as C
from legbots_cli.bench.seastar_physics_walk import speed_errors, steps_at


def test_mcnemar_exact_counts_only_the_discordant_pairs() -> None:
    ref = [True] * 30
    assert C.mcnemar_exact(ref, ref) == 1.0  # no discordant pair
    six_lost = [False] * 6 + [True] * 24
    assert C.mcnemar_exact(six_lost, ref) == pytest.approx(2 * 0.5**6)  # 0 of 6 one way: p = 0.03125 < 0.05
    five_one = [False] * 5 + [True] * 25
    other = [True] * 5 + [False] + [True] * 24
    assert C.mcnemar_exact(five_one, other) == pytest.approx(0.21875)  # 1 of 6: 2 x (1 + 6) / 64
    with pytest.raises(ValueError):
        C.mcnemar_exact([True], [True, False])


def test_censored_median_and_relative_difference() -> None:
    assert C.censored_median([10.0, 12.0, 99.0], [True, True, False]) == 12.0  # the miss counts as +inf
    assert math.isinf(C.censored_median([10.0, 12.0, 14.0], [True, False, False]))
    assert C.relative_difference(21.0, 20.0) == pytest.approx(0.05)
    assert C.relative_difference(math.inf, math.inf) == 0.0 and math.isinf(C.relative_difference(20.0, math.inf))


def test_reading_differences_and_the_max_tolerance() -> None:
    a = np.array([[0.0, 10.0, 0.0], [5.0, 0.0, 0.0]])
    assert C.reading_differences(a, np.zeros_like(a)) == (10.0, 0.0)
    with pytest.raises(ValueError):
        C.reading_differences(a, np.zeros((3, 3)))
    assert C.max_tolerance(C.IR_NOISE_SD, 0.0) == 24.0 and C.max_tolerance(C.IR_NOISE_SD, 20.0) == 60.0


def test_coarsest_is_the_largest_step_then_the_fewest_iterations() -> None:
    assert C.coarsest([(1 / 240, 50), (1 / 120, 50), (1 / 120, 20), (1 / 160, 10)]) == (1 / 120, 20)
    assert C.coarsest([]) is None


def _table(passing: dict[tuple[float, int], dict[str, bool]]) -> pd.DataFrame:
    rows = [{"role": "reference", "dt_s": 1 / 480, "solver_iterations": 100, "criterion": "hand_time", "passed": None}]
    for (dt, it), crit in passing.items():
        rows += [
            {"role": "candidate", "dt_s": dt, "solver_iterations": it, "criterion": c, "passed": ok}
            for c, ok in crit.items()
        ]
    return pd.DataFrame(rows)


def test_kept_is_the_coarsest_setting_passing_all_and_kept_outcomes_ignores_the_walking_numbers() -> None:
    df = S.mark_kept(
        _table(
            {
                (1 / 240, 50): {"hand_time": True, "walk_speed": True},
                (1 / 120, 50): {"hand_time": True, "walk_speed": False},
                (1 / 120, 10): {"hand_time": False, "walk_speed": True},
            }
        )
    )
    kept = df[df["kept"]][["dt_s", "solver_iterations"]].drop_duplicates().to_numpy().tolist()
    outcomes = df[df["kept_outcomes"]][["dt_s", "solver_iterations"]].drop_duplicates().to_numpy().tolist()
    assert kept == [[1 / 240, 50]] and outcomes == [[1 / 120, 50]]
    none = S.mark_kept(_table({(1 / 120, 10): {"hand_time": False}}))  # nothing passes: the reference is kept
    assert none[none["kept"]]["role"].tolist() == ["reference"]


def test_the_criteria_table_has_every_setting_and_criterion_with_a_tolerance_and_no_value() -> None:
    t = S.criteria_table()
    assert len(t) == len(S.SETTINGS) * len(C.CRITERIA)
    assert t["tolerance"].str.len().min() > 0 and t["value"].isna().all() and t["passed"].isna().all()
    assert S.SETTINGS[0][0] == "reference" and (S.SETTINGS[1][1], S.SETTINGS[1][2]) == (1 / 240, 50)


def test_issue_23_walking_errors_pair_units_by_index() -> None:
    ref = pd.DataFrame(
        {
            "unit_index": [0, 1],
            "forward_speed_m_s": [0.06, 0.0],
            "lateral_speed_m_s": [0.0, 0.06],
            "turn_rate_rad_s": [0.0, 0.3],
        }
    )
    shifted = ref.assign(forward_speed_m_s=ref["forward_speed_m_s"] + 0.003)
    assert speed_errors(shifted, ref, 0.06, 0.3) == (pytest.approx(0.05), 0.0)
    assert math.isinf(speed_errors(ref.assign(turn_rate_rad_s=[np.nan, 0.3]), ref, 0.06, 0.3)[1])
    assert steps_at(1 / 240, 60.0) == 4 and steps_at(1 / 120, 60.0) == 2 and steps_at(1 / 480, 60.0) == 8
