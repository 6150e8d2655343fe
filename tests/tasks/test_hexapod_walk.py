"""The hexapod_walk task: parameter validation, tables and their columns, determinism given the unit seed."""

import numpy as np
import pytest
from pydantic import ValidationError

from legbots_cli.contracts import Unit, UnitContext
from legbots_cli.registry import load_task
from legbots_cli.tasks import hexapod_walk as hw
from tests.helpers import written


def _unit(params: hw.Params, seed: int = 11) -> Unit:
    return Unit("hexapod_gaits", "u-test", 0, 0, seed, {"gait": params.gait, "faults": params.faults}, params)


def test_registered_and_params_validate():
    assert load_task("hexapod_walk").run is hw.run
    assert hw.parse_faults("none") == ()
    assert hw.parse_faults("leg5_locked+leg2_limp") == ((2, "limp"), (5, "locked"))
    for bad in (
        {"faults": "leg7_limp"},
        {"faults": "leg2_broken"},
        {"faults": "leg2_limp+leg2_locked"},
        {"gait": "gallop"},
        {"period_s": 0.0},
        {"colour": "red"},
    ):
        with pytest.raises(ValidationError):
            hw.Params(**bad)
    assert hw.episodes(hw.Params()) == 1


def test_run_returns_tidy_tables_and_is_deterministic():
    p = hw.Params(gait="tripod", period_s=1.5, n_cycles=1, settle_s=0.2, faults="leg2_limp")
    out = written(_unit(p), hw.run(_unit(p), UnitContext(rng=np.random.default_rng(11))), hw.CONDITION_COLUMNS)
    eps, steps = out.tables["episodes"], out.tables["steps"]
    assert len(eps) == 1
    assert "faults" not in eps.columns  # the vocabulary has `fault` only
    for col in (
        "unit_id",
        "replicate",
        "seed",
        "gait",
        "fault",
        "step_length_m",
        "period_s",
        "forward_speed_m_s",
        "lateral_drift_m",
        "max_tilt_rad",
        "support_fraction",
        "fallen",
        "predicted_speed_printed_m_s",
        "predicted_speed_text_m_s",
    ):
        assert col in eps.columns, col
    assert eps.predicted_speed_printed_m_s.iloc[0] == pytest.approx(0.08 / (0.5 * 1.5))
    assert eps.forward_speed_m_s.iloc[0] > 0.0
    assert {"time_s", "x_m", "yaw_rad", "q11_rad", "q63_target_rad", "contact_6", "supported"} <= set(steps.columns)
    assert steps.time_s.diff().dropna().round(6).eq(0.05).all()
    again = written(_unit(p), hw.run(_unit(p), UnitContext(rng=np.random.default_rng(11))), hw.CONDITION_COLUMNS)
    assert eps.equals(again.tables["episodes"]) and steps.equals(again.tables["steps"])
    other = hw.run(_unit(p, 12), UnitContext(rng=np.random.default_rng(12)))
    assert other.tables["episodes"].start_yaw_rad.iloc[0] != eps.start_yaw_rad.iloc[0]  # jitter from the seed
