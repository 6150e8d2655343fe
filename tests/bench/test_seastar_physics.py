"""The sea-star physics study's agreement criterion: known answers on hand-made walking tables (no physics)."""

from __future__ import annotations

import numpy as np
import pandas as pd

from legbots_cli.bench.seastar_physics import SPEED_TOL, _agreement


def _eps(**shift: float) -> pd.DataFrame:
    """Four walking units as the task's episodes table has them, optionally shifted per column."""
    base = pd.DataFrame(
        {
            "unit_index": [0, 1, 2, 3],
            "forward_speed_m_s": [0.06, 0.0, 0.0, 0.04],
            "lateral_speed_m_s": [0.0, 0.06, 0.0, 0.01],
            "turn_rate_rad_s": [0.0, 0.0, 0.34, 0.11],
            "min_feet_on_ground": [3, 3, 3, 3],
            "mean_feet_on_ground": [3.55, 3.55, 3.55, 3.55],
            "fallen": [False] * 4,
            "max_tilt_rad": [0.02, 0.005, 0.001, 0.002],
        }
    )
    for col, d in shift.items():
        base[col] = base[col] + d
    return base


def test_a_setting_agrees_with_itself_and_a_drift_beyond_the_tolerance_fails() -> None:
    v, w = 0.06, 0.34
    assert _agreement(_eps(), _eps(), v, w)["passes"] is True
    assert _agreement(_eps(forward_speed_m_s=0.5 * SPEED_TOL * v), _eps(), v, w)["passes"] is True
    assert _agreement(_eps(forward_speed_m_s=2 * SPEED_TOL * v), _eps(), v, w)["passes"] is False
    assert _agreement(_eps(turn_rate_rad_s=2 * SPEED_TOL * w), _eps(), v, w)["passes"] is False
    assert _agreement(_eps(min_feet_on_ground=-1), _eps(), v, w)["passes"] is False  # fewer than 3 feet down
    nan = _eps()
    nan.loc[0, "forward_speed_m_s"] = np.nan
    assert _agreement(nan, _eps(), v, w)["passes"] is False  # an unmeasured speed agrees with nothing
