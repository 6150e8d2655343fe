"""The stored Table 5.1 fit (read by the report, which runs no fit) is what the fit gives today."""

from __future__ import annotations

import json

from legbots_cli.robots.hexapod.fit_table51 import FIT_FILE, fit, fit_record, load_fit


def test_stored_fit_is_current() -> None:
    stored = json.loads(FIT_FILE.read_text(encoding="utf-8"))
    assert stored == fit_record(fit()), "rerun: python -m legbots_cli.robots.hexapod.fit_table51 --write"
    assert load_fit().max_abs_residual_rad < 1e-3
