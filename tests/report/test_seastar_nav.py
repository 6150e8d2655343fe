"""Sea-star nav reporter: episodes to criterion, the smallest reachable p, and the three verdicts."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from legbots_cli.execution.runner import run_experiment
from legbots_cli.report.seastar_nav import build, episodes_to_criterion, min_one_sided_p, verdict
from legbots_cli.results.run import RunData

TINY = """name: seastar_tiny
task: seastar_nav
seed: 3
replicates: 1
grid:
  coordinator: [hybrid, competitive]
params: {arena: cluttered, home: home3, light: moving, n_episodes: 2, timeout_s: 2.4}
"""


def _unit(success: list[bool], collisions: list[int]) -> pd.DataFrame:
    return pd.DataFrame({"episode": np.arange(1, len(success) + 1), "success": success, "collisions": collisions})


def test_episodes_to_criterion_window_and_censoring() -> None:
    assert episodes_to_criterion(_unit([False, True, True, True, False], [3, 0, 0, 0, 0])) == 2
    # a success with a collision breaks the run of clean successes
    assert episodes_to_criterion(_unit([True, True, True, True, True], [0, 1, 0, 0, 0])) == 3
    assert episodes_to_criterion(_unit([True, True, False, True, True], [0] * 5)) == 6  # never: n + 1


def test_min_one_sided_p() -> None:
    assert min_one_sided_p(1, 1) == pytest.approx(0.5)
    assert min_one_sided_p(3, 3) == pytest.approx(0.05)  # 1 / C(6, 3): not below 0.05
    assert min_one_sided_p(10, 10) == pytest.approx(1 / 184756)


def test_verdicts() -> None:
    n = 10
    fast, slow = np.array([2, 3, 2, 4, 3]), np.array([8, 9, 11, 7, 11])
    few, many = np.array([1.0, 0, 2, 1, 0]), np.array([5.0, 6, 4, 7, 9])
    held = verdict({"hybrid": fast, "competitive": slow}, {"hybrid": few, "competitive": many}, n)
    assert held.held is True
    lost = verdict({"hybrid": slow, "competitive": fast}, {"hybrid": many, "competitive": few}, n)
    assert lost.held is False
    small = verdict({"hybrid": fast[:3], "competitive": slow[:3]}, {"hybrid": few[:3], "competitive": many[:3]}, n)
    assert small.held is None and "not testable" in small.evidence
    # nobody met the criterion: the stated fallback (summed collisions) decides
    never = np.full(5, n + 1)
    fb = verdict({"hybrid": never, "competitive": never}, {"hybrid": few, "competitive": many}, n)
    assert fb.held is True and "fallback" in fb.evidence
    # the monolithic arm: the same test against the third group, under its own claim
    three = {"hybrid": fast, "competitive": fast, "monolithic": slow}
    mono = verdict(three, {"hybrid": few, "competitive": few, "monolithic": many}, n, other="monolithic")
    assert mono.held is True and "monolithic" in mono.claim and "monolithic" in mono.evidence
    assert verdict(three, {"hybrid": few, "competitive": few, "monolithic": many}, n).held is False


def test_build_on_a_tiny_run(tmp_path: Path) -> None:
    """A real two-unit run (moving light, 2 episodes of 2 iterations) turns into a report with every section."""
    exp = tmp_path / "seastar_tiny.yaml"
    exp.write_text(TINY)
    out = run_experiment(exp, tmp_path / "runs", workers=1)
    assert out.status == "complete"
    section = build(RunData(out.path), tmp_path / "report")
    for png in ("trajectories.png", "learning_curves.png", "rules_avoid.png", "rules_search.png"):
        assert (tmp_path / "report" / png).is_file()
    claim = [f for f in section.findings if f.claim.startswith("Hybrid coordination")]
    assert len(claim) == 1 and claim[0].held is None and "not testable" in claim[0].evidence
    assert any("turn_left" in a for a in section.assumptions)
