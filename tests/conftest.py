"""Test setup: register the toy task used to exercise the runner without physics; schedule the tests for xdist.

Scheduling (pytest-xdist `--dist loadgroup`, pyproject addopts) changes only where and in which order tests run,
never what they assert:
- the tests of a module-scoped fixture (one seeded physics run read by several tests) run in one process, so the
  run is made once, not once per process (`xdist_group` named after the fixture's module);
- the long tests start first (SLOW_FIRST), so no worker is left with one long test at the end while the other idles.
"""

import os
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
os.environ["LEGBOTS_TASKS"] = "toy=tests.fixtures.toytask"
os.environ.setdefault("MPLBACKEND", "Agg")

# node-id prefixes of the tests that take longest (seeded physics runs, tens of seconds each on 2 cores), longest
# first; a test missing here only starts later
SLOW_FIRST: tuple[str, ...] = (
    "tests/golden/test_golden.py::test_golden[gait_small]",
    "tests/golden/test_golden.py::test_golden_catches_a_regression[gait_small]",
    "tests/golden/test_golden.py::test_golden_survives_a_last_digit_perturbation[gait_small]",
    "tests/report/test_gait_learning.py",
    "tests/envs/test_envs.py::test_tabular_q_learner_through_the_gait_env_raises_the_return",
    "tests/tasks/test_gait_learning.py",
    "tests/execution/test_task_contract.py",
    "tests/golden/test_golden.py",
    "tests/robots/hexapod/test_table51_fit_stored.py",
    "tests/render/test_replay.py",
    "tests/envs/test_docs_envs.py",
    "tests/report/test_stability.py",
    "tests/packaging/test_wheel.py",
    "tests/reliability/test_faults.py",
    "tests/report/test_coordination.py",
    "tests/report/test_qlearning.py",
    "tests/report/test_seastar_nav.py",
    "tests/execution/test_kill_resume.py",
    "tests/results/test_notebook.py",
    "tests/report/test_hexapod.py",
    "tests/reliability/test_disk_full.py",
)


def _rank(item: pytest.Item) -> int:
    return next((i for i, p in enumerate(SLOW_FIRST) if item.nodeid.startswith(p)), len(SLOW_FIRST))


def _shared_fixture_modules(item: pytest.Item) -> list[str]:
    """Where the module- or session-scoped fixtures of this test's are defined (the project's own, not pytest's)."""
    info = getattr(item, "_fixtureinfo", None)
    if info is None:
        return []
    return sorted(
        {
            d.baseid
            for defs in info.name2fixturedefs.values()
            for d in defs
            if d.scope in ("module", "package", "session") and d.baseid.startswith("tests")
        }
    )


def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    for item in items:
        if shared := _shared_fixture_modules(item):
            item.add_marker(pytest.mark.xdist_group("shared:" + "+".join(shared)))
    items.sort(key=_rank)  # stable: the order within a file (and a fixture's tests) is kept
