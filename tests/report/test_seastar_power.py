"""The pilot power calculation of the sea-star learning pre-registration (report/seastar_power.py): known answers."""

from __future__ import annotations

import pandas as pd

from legbots_cli.report.seastar_power import arm_lines, power_at


def _episodes(hits: dict[str, list[list[bool]]]) -> pd.DataFrame:
    """An episodes table: per arm, one list of per-episode arrivals per robot."""
    rows = [
        {"coordinator": arm, "unit_id": f"{arm}{r:02d}", "episode": e + 1, "success": s}
        for arm, robots in hits.items()
        for r, robot in enumerate(robots)
        for e, s in enumerate(robot)
    ]
    return pd.DataFrame(rows)


def test_a_large_effect_has_full_power_and_none_has_little() -> None:
    """Hybrid robots all meet the criterion at once and arrive only in their last third; the others never arrive:
    every test reaches the level at n = 10. Identical arms: C1's power stays near its level (0.0083)."""
    hybrid = [[True, True, True, True, True, True]] * 3 + [[False, False, False, False, True, True]] * 3
    never = [[False] * 6] * 6
    eps = _episodes({"hybrid": hybrid, "competitive": never, "monolithic": never})
    p = power_at(eps, 10, n_sim=200)
    assert p["hybrid vs competitive"] == 1.0 and p["hybrid vs monolithic"] == 1.0
    mixed = [[True, True, False, False, False, False], [False] * 6, [False, False, True, True, False, False]]
    same = _episodes({"hybrid": mixed, "competitive": mixed})
    q = power_at(same, 10, n_sim=200)
    assert q["hybrid vs competitive"] < 0.1 and "hybrid vs monolithic" not in q
    assert len(arm_lines(eps)) == 3 and arm_lines(eps)[0].startswith("competitive: 6 robots")


def test_f10_power_resamples_pairs() -> None:
    """Every hybrid robot arrives in its last third and not its first: F10 has full power; the reverse, none."""
    up = _episodes({"hybrid": [[False, False, False, False, True, True]] * 4, "competitive": [[False] * 6] * 4})
    down = _episodes({"hybrid": [[True, True, False, False, False, False]] * 4, "competitive": [[False] * 6] * 4})
    assert power_at(up, 12, n_sim=100)["F10"] == 1.0
    assert power_at(down, 12, n_sim=100)["F10"] == 0.0
