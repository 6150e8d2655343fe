"""Sea-star nav reporter: episodes to criterion, the smallest reachable p, and the three verdicts."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from legbots_cli.execution.runner import run_experiment
from legbots_cli.report.seastar_learning import (
    WINDOW,
    comparison_claim,
    decide_family,
    episodes_to_criterion,
    etc_by_arm,
    learning_claim,
)
from legbots_cli.report.seastar_nav import build
from legbots_cli.results.run import RunData

TINY = """name: seastar_tiny
task: seastar_nav
seed: 3
replicates: 1
grid:
  coordinator: [hybrid, competitive]
params: {arena: cluttered, home: home3, light: moving, n_episodes: 2, timeout_s: 2.4}
"""


def _unit(success: list[bool]) -> pd.DataFrame:
    return pd.DataFrame({"episode": np.arange(1, len(success) + 1), "success": success})


def test_episodes_to_criterion_window_and_censoring() -> None:
    assert WINDOW == 2
    assert episodes_to_criterion(_unit([False, True, True, False, False])) == 2
    assert episodes_to_criterion(_unit([True, False, True, False, True])) == 6  # never two in a row: n + 1


def _eps(arm_success: dict[str, list[list[bool]]]) -> pd.DataFrame:
    rows = []
    for arm, units in arm_success.items():
        for u, succ in enumerate(units):
            for e, s in enumerate(succ, start=1):
                rows.append({"coordinator": arm, "unit_id": f"{arm}{u}", "episode": e, "success": s})
    return pd.DataFrame(rows)


def test_family_verdicts_held_contradicted_inconclusive() -> None:
    """Hybrid meets the criterion at once, competitive never: C1 held; monolithic faster than hybrid: C2
    contradicted; hybrid's own arrivals improve over its episodes: F10 held.  Identical arms: inconclusive with a
    power."""
    fast, never = [True] * 6, [False] * 6
    late = [False, False, False, False, True, True]
    eps = _eps({"hybrid": [late] * 12, "competitive": [never] * 12, "monolithic": [fast] * 12})
    n_ep = 6
    etc = etc_by_arm(eps)
    claims = [
        comparison_claim("C1", etc["hybrid"], etc["competitive"], n_ep, ("hybrid", "competitive")),
        comparison_claim("C2", etc["hybrid"], etc["monolithic"], n_ep, ("hybrid", "monolithic")),
        learning_claim("F10", eps[eps["coordinator"] == "hybrid"]),
    ]
    out = decide_family(claims)
    assert out["C1"][0].label == "held" and out["C2"][0].label == "contradicted" and out["F10"][0].label == "held"
    mixed = [late, never, fast, never] * 3
    same = _eps({"hybrid": mixed, "competitive": mixed})
    etc2 = etc_by_arm(same)
    res = decide_family([comparison_claim("C1", etc2["hybrid"], etc2["competitive"], n_ep, ("h", "c"))])
    v, q, power = res["C1"]
    assert v.label == "inconclusive" and q == pytest.approx(1.0) and 0.0 <= power <= 0.2
    assert "power" in v.text()


def test_build_on_a_tiny_run(tmp_path: Path) -> None:
    """A real two-unit run (moving light, 2 episodes of 2 iterations) turns into a report with every section."""
    exp = tmp_path / "seastar_tiny.yaml"
    exp.write_text(TINY)
    out = run_experiment(exp, tmp_path / "runs", workers=1)
    assert out.status == "complete"
    section = build(RunData(out.path), tmp_path / "report")
    for png in ("trajectories.png", "learning_curves.png", "rules_avoid.png", "rules_search.png"):
        assert (tmp_path / "report" / png).is_file()
    claim = [f for f in section.findings if f.claim.startswith("C1: Hybrid coordination")]
    assert len(claim) == 1 and claim[0].verdict is not None
    assert claim[0].verdict.label == "not testable at this n"  # 1 vs 1 robots
    assert all(f.verdict is not None for f in section.findings)
    assert any("turn_left" in a for a in section.assumptions)
    physics = [a for a in section.assumptions if a.startswith("Physics: PyBullet time step 1/240 s, 50 ")]
    assert len(physics) == 1 and "reports/bench/seastar_physics.csv" in physics[0]  # issue 32


TINY_LADDER = """name: seastar_tiny_ladder
task: seastar_nav
seed: 3
replicates: 1
grid:
  coordinator: [hybrid, hand]
  learn: [true, false]
params: {arena: cluttered, home: home2, n_episodes: 2, timeout_s: 2.4}
"""


def test_build_on_a_tiny_ladder_run(tmp_path: Path) -> None:
    """Registration 2's design (issue 33): the ladder table and figure, the learners' tables, the gate's text."""
    exp = tmp_path / "seastar_tiny_ladder.yaml"
    exp.write_text(TINY_LADDER)
    out = run_experiment(exp, tmp_path / "runs", workers=1)
    assert out.status == "complete"
    section = build(RunData(out.path), tmp_path / "report")
    assert (tmp_path / "report" / "ladder.png").is_file()
    md = section.markdown
    assert "## The ladder (issue 33)" in md and "| ceiling " in md and "| floor " in md
    assert "Learning gate" in md and "Episodes (learners)" in md
    assert any("very near" in a for a in section.assumptions)
    f10 = [f for f in section.findings if f.claim.startswith("F10")]
    assert len(f10) == 1 and f10[0].verdict is not None
