"""The sea-star learning ladder (issue 33): rungs, the learning gate and its verdict override, on synthetic runs."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from legbots_cli.report.seastar_ladder import (
    NO_LEARNING,
    arrivals_figure,
    gate_text,
    gates_pass,
    ladder_table,
    learning_gates,
    rungs,
)
from legbots_cli.report.seastar_nav import COLOURS, _learning_findings
from legbots_cli.tasks.params.seastar import SeastarNavParams as Params


def _eps(arms: dict[tuple[str, bool], np.ndarray]) -> pd.DataFrame:
    """arms[(coordinator, learn)] = robots x episodes success matrix."""
    rows = []
    for (arm, learn), m in arms.items():
        for i, robot in enumerate(m):
            for e, hit in enumerate(robot, start=1):
                rows.append(
                    {
                        "unit_id": f"{arm}-{learn}-{i}",
                        "coordinator": arm,
                        "learn": learn,
                        "episode": e,
                        "success": bool(hit),
                        "time_s": 15.0 if hit else np.nan,
                    }
                )
    return pd.DataFrame(rows)


def _learning(n: int, n_ep: int, start: int) -> np.ndarray:
    """Robots that never arrive before episode `start`, then always."""
    return np.array([[e >= start for e in range(1, n_ep + 1)] for _ in range(n)])


def test_rungs_and_a_passing_gate(tmp_path: Path) -> None:
    n, n_ep = 8, 9
    none = np.zeros((n, n_ep), bool)
    eps = _eps(
        {
            ("hybrid", True): _learning(n, n_ep, 3),
            ("competitive", True): _learning(n, n_ep, 5),
            ("hybrid", False): none,
            ("competitive", False): none,
            ("hand", True): np.ones((2, n_ep), bool),
        }
    )
    r = rungs(eps, Params())
    assert set(r[eps["coordinator"] == "hand"]) == {"ceiling"}
    assert set(r[(eps["coordinator"] == "hybrid") & ~eps["learn"]]) == {"floor"}
    gates = learning_gates(eps, Params())
    assert [g.arm for g in gates] == ["competitive", "hybrid"] and gates_pass(gates)
    assert all(g.floor_rate == 0.0 and g.learner_last == 1.0 for g in gates)
    table = ladder_table(eps, Params())
    assert "ceiling" in table and "floor" in table and "18/18 (100%)" in table
    assert "testable" in gate_text(gates) and NO_LEARNING not in gate_text(gates)
    assert (tmp_path / arrivals_figure(eps, Params(), COLOURS, tmp_path)).is_file()


def test_a_failed_gate_makes_every_hybrid_verdict_not_testable_no_learning() -> None:
    """Competitive's learners arrive no more often than its floor: C1 and F10 say 'not testable: no learning',
    even though hybrid learned."""
    n, n_ep = 8, 9
    some = np.array([[(i + e) % 4 == 0 for e in range(n_ep)] for i in range(n)])
    eps = _eps(
        {
            ("hybrid", True): _learning(n, n_ep, 2),
            ("competitive", True): some,
            ("hybrid", False): np.zeros((n, n_ep), bool),
            ("competitive", False): some,
        }
    )
    gates = learning_gates(eps, Params())
    assert {g.arm: g.passed for g in gates} == {"competitive": False, "hybrid": True}
    assert NO_LEARNING in gate_text(gates)
    learners = eps[eps["learn"]]
    failed = tuple(g.arm for g in gates if not g.passed)
    assert not gates_pass(gates)
    findings, _ = _learning_findings(learners, registration=2, not_learned=failed)
    assert {f.claim.split(":")[0] for f in findings} == {"C1", "F10"}
    for f in findings:
        assert f.verdict is not None and f.verdict.label == "not testable at this n"
        assert f.verdict.text() == "not testable at this n (no learning: competitive not above its untrained floor)"
        assert f.evidence.startswith(f"**{NO_LEARNING}**") and "registered power" in f.evidence
    held, _ = _learning_findings(learners, registration=2)
    assert any(f.verdict is not None and f.verdict.label != "not testable at this n" for f in held)
