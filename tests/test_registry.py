"""The one registry: entry points name the plugins; LEGBOTS_TASKS / LEGBOTS_REPORTERS extend it; nothing is imported early."""

from __future__ import annotations

import subprocess
import sys

import pytest

from legbots_cli import registry
from legbots_cli.contracts import TaskParams
from legbots_cli.plugins import BUILTIN


def test_builtin_plugins_are_what_the_entry_points_name() -> None:
    plugins = registry.plugins()
    assert {"nxt", "hexapod"} <= set(plugins)
    assert plugins["nxt"] is BUILTIN["nxt"] and plugins["hexapod"] is BUILTIN["hexapod"]


def test_every_task_has_params_without_physics_and_a_reporter() -> None:
    for name, entry in registry.tasks().items():
        if name == "toy":
            continue
        assert issubclass(registry.load_params(name), TaskParams)
        assert entry.reporter is not None and entry.reporter.startswith("legbots_cli.report.")
    assert registry.load_params("q_avoid") is registry.load_task("q_avoid").Params


def test_env_hooks_add_a_task_and_its_reporter(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("LEGBOTS_TASKS", "toy=tests.fixtures.toytask, other = tests.fixtures.toytask")
    monkeypatch.setenv("LEGBOTS_REPORTERS", "other=tests.fixtures.toyreport,reach_target=x.y")
    t = registry.tasks()
    assert t["other"].module == "tests.fixtures.toytask" and t["other"].params == "tests.fixtures.toytask:Params"
    assert t["other"].reporter == "tests.fixtures.toyreport" and t["reach_target"].reporter == "x.y"
    assert registry.reporter_module("toy") is None


def test_benches_have_a_quick_default_set() -> None:
    quick = [n for n, b in registry.benches().items() if b.quick]
    assert sorted(quick) == ["hexapod", "learning", "qlearning", "rewards", "seastar", "sim"]


def test_reading_the_registry_imports_no_task() -> None:
    code = (
        "import sys\nfrom legbots_cli import registry\nregistry.tasks(); registry.benches()\n"
        "print(sorted(m for m in sys.modules if m.startswith('legbots_cli.tasks') or m == 'pybullet'))"
    )
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert r.stdout.strip() == "[]", r.stdout
