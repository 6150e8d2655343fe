"""Passages of the complete arenas: every gap wide enough for both coordinators' robots (issue 30), from code."""

import pytest
import yaml

from legbots_cli.behaviors.avoid import AvoidSettings, balance_range_cm
from legbots_cli.config.arena import Arena, load_arena
from legbots_cli.config.paths import data_dir
from legbots_cli.tasks.nxt_arena_family import FAMILY_SIZE, draw_layout, to_yaml
from legbots_cli.tasks.nxt_passages import ROBOT_WIDTH_M, needed_width_m, passages, stop_distance_m
from legbots_cli.tasks.params.nxt import ReachTargetParams

COORDINATORS = ("subsumption", "motor_schema")
ARENAS = ["complete"] + [f"complete_family_{k}" for k in range(1, FAMILY_SIZE + 1)]


def _experiment_params(name: str) -> ReachTargetParams:
    """The reach-target parameters an experiment file sets (its `params` block over the defaults)."""
    doc = yaml.safe_load((data_dir("experiments") / f"{name}.yaml").read_text())
    known = set(ReachTargetParams.model_fields)
    return ReachTargetParams(**{k: v for k, v in doc["params"].items() if k in known})


def test_balance_range_known_answers() -> None:
    s = AvoidSettings(near_cm=25.0, very_near_cm=10.0)
    assert balance_range_cm(s, 1.0, 0.3) == pytest.approx(20.5)  # 25 - 15 x 0.3
    assert balance_range_cm(s, 1.0, 0.0) == pytest.approx(25.0)
    assert balance_range_cm(s, 1.0, 5.0) == pytest.approx(10.0)  # clipped at the safety margin


def test_needed_widths_from_the_avoid_field() -> None:
    p = ReachTargetParams()
    assert needed_width_m(p, "motor_schema") == pytest.approx(ROBOT_WIDTH_M + 0.41)  # ~0.55 m
    assert needed_width_m(p, "subsumption") == pytest.approx(ROBOT_WIDTH_M + 0.20)
    wider = ReachTargetParams(gain_wander=0.15)  # a weaker forward pull is held off further out
    assert needed_width_m(wider, "motor_schema") > needed_width_m(p, "motor_schema")


@pytest.mark.parametrize("experiment", ["table1_coordination", "qlearning_navigation"])
@pytest.mark.parametrize("arena_name", ARENAS)
def test_every_passage_of_the_complete_arenas_fits_both_robots(experiment: str, arena_name: str) -> None:
    p = _experiment_params(experiment)
    arena = load_arena(arena_name)
    for coord in COORDINATORS:
        rep = passages(arena, needed_width_m(p, coord), stop_distance_m(arena, p.light_stop))
        assert rep.narrow == (), f"{arena_name}, {coord}: gaps narrower than {rep.width_m:.3f} m: {rep.narrow}"
        assert rep.unreachable == (), f"{arena_name}, {coord}: candle unreachable from {rep.unreachable}"


def test_the_old_pocket_fails_the_check() -> None:
    """The check can fail: a home boxed in by two 0.225 m exits (the earlier complete arena's home3) is caught."""
    arena = Arena.model_validate(
        {
            "name": "pocket",
            "size_x_m": 2.4,
            "size_y_m": 1.8,
            "boxes": [
                {"name": "low_wall", "x_m": 1.75, "y_m": 0.35, "size_x_m": 0.15, "size_y_m": 0.45, "height_m": 0.25},
                {"name": "lid", "x_m": 2.05, "y_m": 0.85, "size_x_m": 0.25, "size_y_m": 0.10, "height_m": 0.25},
            ],
            "candle": {"x_m": 2.10, "y_m": 1.45},
            "homes": {"home3": {"x_m": 2.10, "y_m": 0.25, "heading_rad": 1.5708}},
        }
    )
    p = ReachTargetParams()
    rep = passages(arena, needed_width_m(p, "motor_schema"), stop_distance_m(arena, p.light_stop))
    assert not rep.ok and rep.narrow and rep.unreachable == ("home3",)
    assert passages(arena, 0.05, stop_distance_m(arena, p.light_stop)).ok  # a thin robot would pass


@pytest.mark.parametrize("k", [0, 1])
def test_committed_layouts_are_the_generators(k: int) -> None:
    """arenas/complete*.yaml are what the seeded generator writes (nothing edited by hand)."""
    d = draw_layout(k)
    assert (data_dir("arenas") / f"{d.arena.name}.yaml").read_text() == to_yaml(d, k)
