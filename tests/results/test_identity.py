"""The run writer adds a unit's identity columns once, for every task: names, order, dtypes, task columns kept."""

from __future__ import annotations

import numpy as np
import pandas as pd

from legbots_cli.contracts import TaskParams, Unit
from legbots_cli.results.rundir import identity_columns, with_identity

BIG_SEED = 2**64 - 5  # above int64: must survive as uint64


def _unit(condition: dict) -> Unit:
    return Unit("exp", "abc123", 7, 2, BIG_SEED, condition, TaskParams())


def test_identity_columns_in_front_in_order_with_uint64_seed() -> None:
    df = with_identity(pd.DataFrame({"x_m": [0.1, 0.2]}), identity_columns(_unit({"home": "home1", "faults": [2, 5]})))
    assert list(df.columns) == ["unit_index", "unit_id", "experiment", "replicate", "seed", "home", "faults", "x_m"]
    assert df["seed"].dtype == np.uint64 and int(df["seed"].iloc[0]) == BIG_SEED
    assert df["faults"].tolist() == ["[2, 5]", "[2, 5]"] and df["unit_index"].tolist() == [7, 7]


def test_task_columns_win_and_renames_apply() -> None:
    ids = identity_columns(_unit({"reward": "fuzzy6", "faults": [2]}), {"reward": "reward_kind"})
    df = with_identity(pd.DataFrame({"reward": [1.5], "faults": ["2"]}), ids)
    assert df["reward"].tolist() == [1.5] and df["reward_kind"].tolist() == ["fuzzy6"]
    assert df["faults"].tolist() == ["2"]  # the task's form of the knob is kept


def test_empty_table_gets_the_columns() -> None:
    df = with_identity(pd.DataFrame(columns=["trial"]), identity_columns(_unit({})))
    assert len(df) == 0 and {"unit_id", "seed", "experiment"} <= set(df.columns)
