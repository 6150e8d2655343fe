"""Issue 29 item 7: a rendered video ends on a frame naming the outcome, draws the path as a trail and labels the
target (a seeded short replay; the outcome text as a pure function of the episodes table)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from legbots_cli.contracts import UnitOutput
from legbots_cli.execution.runner import run_experiment
from legbots_cli.render.marks import TARGET_RGB, TRAIL_RGB, Target, draw_target, draw_trail
from legbots_cli.render.replay import Recorder, arena_size, load_unit, outcome_text, replay, target_of
from legbots_cli.sim.camera import Camera


def _out(**columns: list) -> UnitOutput:
    return UnitOutput(tables={"episodes": pd.DataFrame(columns)})


def test_outcome_text_names_how_each_task_ended() -> None:
    reach = _out(success=[True], time_to_target_s=[24.31], duration_s=[24.31])
    assert outcome_text(reach, 1) == "reached at 24.3 s"
    miss = _out(success=[False], time_to_target_s=[float("nan")], duration_s=[120.0])
    assert outcome_text(miss, 1) == "timeout at 120.0 s"
    trials = _out(
        trial=[1, 2, 3],
        success=[True, False, True],
        finish=["goal_line", "stalled", "candle"],
        time_s=[8.0, float("nan"), 5.5],
        duration_s=[8.0, 3.2, 5.5],
    )
    assert [outcome_text(trials, k) for k in (1, 2, 3)] == [
        "reached (goal line) at 8.0 s",
        "stalled at 3.2 s",
        "reached at 5.5 s",
    ]
    sea = _out(episode=[1, 2], success=[False, True], finish=["fallen", "target"], time_s=[np.nan, 40.0])
    assert outcome_text(sea, 1) == "fallen" and outcome_text(sea, 2) == "reached at 40.0 s"
    assert outcome_text(_out(distance_m=[0.4]), 1) == "episode over"  # a gait walk has no outcome
    assert outcome_text(UnitOutput(tables={}), 1) == "episode over"


def _count(img: np.ndarray, rgb: tuple[int, int, int]) -> int:
    return int(np.all(img == np.array(rgb, dtype=np.uint8), axis=-1).sum())


def test_trail_and_target_marks_are_drawn_where_projected() -> None:
    cam = Camera.top(2.0, 2.0, width=200, height=200)
    blank = np.zeros((200, 200, 3), np.uint8)
    assert (draw_trail(blank, cam, [(1.0, 1.0)]) == blank).all()  # one point: no line yet
    trail = draw_trail(blank, cam, [(0.5, 1.0), (1.5, 1.0)])
    assert _count(trail, TRAIL_RGB) > 50
    u, v = cam.project(np.array([[1.0, 1.0, 0.005]]))[0]
    assert np.all(trail[int(round(v)) - 1 : int(round(v)) + 2, int(u)] == TRAIL_RGB, axis=-1).any()
    marked = draw_target(blank, cam, Target(1.0, 1.0, 0.1, "candle"))
    assert _count(marked, TARGET_RGB) > 30


@pytest.fixture(scope="module")
def reach_run(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("runs")
    sets = ["home=home2", "coordinator=motor_schema", "timeout_s=3"]
    res = run_experiment("table1_coordination", out, overrides=sets, replicates=1, workers=1)
    assert res.status == "complete"
    return res.path


def test_a_replay_ends_on_the_outcome_with_its_path_and_the_candle_labelled(reach_run: Path) -> None:
    task, unit = load_unit(reach_run)
    assert target_of(task, unit.params) is not None and target_of(task, unit.params).name == "candle"
    rec = Recorder(episode=1, fps=5.0, arena_size_m=arena_size(unit.params), width=240, height=200, hold_s=1.0)
    replay(reach_run, task, unit, rec)
    stored = pd.read_parquet(reach_run / "episodes.parquet").iloc[0]
    assert not bool(stored["success"])  # 3 s from home2 is too short to reach the candle
    assert rec.labels[-1].endswith(f"outcome: timeout at {float(stored['duration_s']):.1f} s")
    assert rec.labels[-5:] == [rec.labels[-1]] * 5  # held for hold_s at 5 fps
    assert not any("outcome" in x for x in rec.labels[:-5])
    first, last = rec.frames[0], rec.frames[-1]
    assert _count(first, TRAIL_RGB) == 0 and _count(last, TRAIL_RGB) > 10  # the path drawn as the robot goes
    cam_h = rec.height - rec._band()  # the camera image above the text band
    assert _count(last[:cam_h], TARGET_RGB) > 20  # the candle's ring and name, on the camera image
