"""Registration 2's sizing (report/seastar_power_2.py): known answers of its pure parts."""

from __future__ import annotations

import numpy as np
import pytest

from legbots_cli.report.seastar_power_2 import LEVEL, hazard, model_power, schoenfeld_events


def test_schoenfeld_events_and_the_geometric_hazard() -> None:
    # 4 (z_0.0083 + z_0.2)^2 / ln(4)^2 = 4 (2.394 + 0.842)^2 / 1.922 = 21.8
    assert schoenfeld_events(4.0, LEVEL) == pytest.approx(21.8, abs=0.1)
    assert schoenfeld_events(2.0, 0.025) == pytest.approx(65.3, abs=0.2)  # the textbook 1:1, alpha 0.05 two-sided
    # criterion met at episodes 3 and 4, one robot censored after 15: 2 events over 3 + 4 + 15 episodes at risk
    assert hazard(np.array([3, 4, 16]), 15) == pytest.approx(2 / 22)


def test_model_power_grows_with_the_effect_and_is_alpha_without_one() -> None:
    rng = np.random.default_rng
    assert model_power(0.03, 1.0, 20, 15, rng(1)) < 0.05  # no effect: about the level
    assert model_power(0.03, 5.0, 20, 15, rng(1)) > model_power(0.03, 2.0, 20, 15, rng(1))
