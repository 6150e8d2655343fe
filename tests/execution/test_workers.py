"""`--workers` is decided in one place (plan_workers): units side by side first, left-over processes to each unit."""

from __future__ import annotations

from legbots_cli.execution.runner import WorkerPlan, plan_workers


def test_units_first_then_leftover_processes_per_unit() -> None:
    assert plan_workers(1, 10) == WorkerPlan("process", 1, 1)
    assert plan_workers(4, 10) == WorkerPlan("pool", 4, 1)
    assert plan_workers(8, 2) == WorkerPlan("pool", 2, 4)
    assert plan_workers(3, 2) == WorkerPlan("pool", 2, 1)
    assert plan_workers(6, 1) == WorkerPlan("process", 1, 6)  # one unit: it may use every process itself


def test_executor_choice_is_kept() -> None:
    assert plan_workers(4, 10, "process") == WorkerPlan("process", 1, 4)
    assert plan_workers(4, 10, "ray") == WorkerPlan("ray", 1, 1)
    assert plan_workers(0, 3) == WorkerPlan("process", 1, 1)
