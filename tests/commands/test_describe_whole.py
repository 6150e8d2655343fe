"""Issue 29 item 7: `describe` prints whole comments, the experiment's description, papers by name (not seed-file
hashes), a unit on every number, and action sets as values."""

from __future__ import annotations

import inspect
import re
import typing
from pathlib import Path

import pytest

from legbots_cli.commands.describe import source_text, unit_of
from legbots_cli.contracts import ExitStatus, TaskParams
from legbots_cli.registry import load_params, tasks
from tests.helpers import cli

TASKS = sorted(t for t in tasks() if t != "toy")  # toy: the tests' own fixture
NUMBERS = {int, float}


def _numeric(annotation: typing.Any) -> bool:
    """int, float, an optional one, or a list of them (a Literal of numbers is a choice, not a quantity)."""
    if annotation in NUMBERS:
        return True
    if typing.get_origin(annotation) is typing.Literal:
        return False
    return any(_numeric(a) for a in typing.get_args(annotation) if a is not type(None) and a is not Ellipsis)


@pytest.mark.parametrize("task", TASKS)
def test_every_number_has_a_unit(task: str) -> None:
    model = load_params(task)
    missing = [
        n for n, f in model.model_fields.items() if _numeric(f.annotation) and not unit_of(n, f.description or "")
    ]
    assert not missing, f"{task}: end these descriptions with ', <unit>' (describe.DESCRIPTION_UNITS): {missing}"


def _param_classes() -> list[type[TaskParams]]:
    found: dict[str, type[TaskParams]] = {}
    for task in TASKS:
        for cls in load_params(task).__mro__:
            if isinstance(cls, type) and issubclass(cls, TaskParams) and cls is not TaskParams:
                found[cls.__qualname__] = cls
    return list(found.values())


@pytest.mark.parametrize("cls", _param_classes(), ids=lambda c: c.__name__)
def test_no_comment_of_a_parameter_is_lost(cls: type[TaskParams]) -> None:
    """Every comment among a model's fields (before its first method) is part of some field's description: a
    continuation written '# ...' instead of '#   ...' was dropped after its first line (credit)."""
    src = inspect.getsource(cls).split("\n    @", 1)[0].split("\n    def ", 1)[0]
    comments = [m.group(1).strip() for m in re.finditer(r"#(.*)$", src, flags=re.M)]
    comments = [c for c in comments if c and not c.startswith(("noqa", "type:"))]
    described = " ".join(f.description or "" for f in cls.model_fields.values())
    lost = [c for c in comments if c not in described]
    assert not lost, f"{cls.__name__}: comments no description carries: {lost}"


def test_sources_are_named_by_paper() -> None:
    text = source_text("000_c9ea17c6a866ab49.txt (Prihastono et al. 2012), Conclusion (the claim)")
    assert text == (
        'Prihastono et al. 2012, "Autonomous Five Legs Rescue Robot Navigation in Cluttered Environment", '
        "Conclusion (the claim)"
    )
    assert source_text("001_35fba935060f4212.txt, section 4.1").startswith('H. Wicaksono et al. 2011, "Behaviors')
    assert source_text("999_0000000000000000.txt, x") == "999_0000000000000000.txt, x"  # unknown: kept


def test_describe_prints_description_papers_whole_comments_units_and_actions() -> None:
    r = cli("describe", "seastar_learning_credit")
    assert r.code == ExitStatus.OK, r.err
    flat = " ".join(r.out.split())
    assert not re.search(r"\d{3}_[0-9a-f]{16}", r.out)  # no seed-file hashes
    assert 'source: Prihastono et al. 2012, "Autonomous Five Legs Rescue Robot' in flat
    assert "description: Exploratory sensitivity run of seastar_learning" in flat
    assert "(Jouffe's FQL step unchanged)" in flat  # the second line of credit's comment
    for name, unit in (("ir_on", "IR counts"), ("light_on", "light counts"), ("alpha", "(dimensionless)")):
        assert re.search(rf"\b{name} = [-\d.]+ {re.escape(unit)} ·", flat), name
    assert "oa_actions = 5 entries (below)" in flat and "turn_right: forward -0.3, lateral 0.0, turn -1.0" in flat
    assert "tuple[" not in r.out and "tasks.params" not in r.out
    assert max(len(line) for line in r.out.splitlines()) <= 80
    nxt = " ".join(cli("describe", "table1_coordination").out.split())
    assert "cruise_speed = 0.5 (fraction of top wheel speed)" in nxt and 'source: H. Wicaksono et al. 2011' in nxt


def test_every_experiment_describes(tmp_path: Path) -> None:
    root = Path(__file__).resolve().parents[2] / "experiments"
    for f in sorted(root.glob("*.yaml")):
        r = cli("describe", f.stem)
        assert r.code == ExitStatus.OK, (f.name, r.err)
        assert not re.search(r"\d{3}_[0-9a-f]{16}\.txt", r.out), f.name
