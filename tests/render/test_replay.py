"""`legbots render`: a replay re-simulates the stored unit exactly (poses equal the steps table), headless video."""

from __future__ import annotations

from pathlib import Path

import pandas as pd
import pytest

from legbots_cli.execution.runner import run_experiment
from legbots_cli.render.replay import Recorder, differs_from_stored, load_unit, replay
from tests.helpers import cli

CASES = {
    "reach_target": ("table1_coordination", ["home=home2", "coordinator=motor_schema", "timeout_s=4"]),
    "q_navigation": ("qlearning_navigation", ["learn=avoid", "home=home1", "n_trials=2", "timeout_s=3"]),
    "hexapod_walk": (
        "hexapod_gaits",
        ["gait=tripod", "step_length_m=0.08", "period_s=2.0", "faults=none", "n_cycles=1", "settle_s=0.2"],
    ),
    "seastar_walk": ("seastar_gait", ["motion=arc_left", "magnitude=1.0", "n_cycles=1", "settle_s=0.2"]),
    "seastar_nav": ("seastar_learning", ["coordinator=hybrid", "learn=true", "n_episodes=2", "timeout_s=5"]),
    "gait_learning": (
        "hexapod_gait_learning",
        ["selection=egreedy_0.2", "iterations=40", "rollout_steps=3", "precompute=lazy", "control_walks=1"],
    ),
}


@pytest.fixture(scope="module")
def runs(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    out = tmp_path_factory.mktemp("runs")
    paths = {}
    for task, (exp, sets) in CASES.items():
        res = run_experiment(exp, out, overrides=sets, replicates=1, workers=1)
        assert res.status == "complete"
        paths[task] = res.path
    return paths


def _replayed(run_dir: Path, episode: int) -> tuple[pd.DataFrame, Recorder, list[str]]:
    task, unit = load_unit(run_dir)
    rec = Recorder(episode=episode, render=False)
    out = replay(run_dir, task, unit, rec)
    return pd.DataFrame(rec.poses), rec, differs_from_stored(run_dir, unit, out)


@pytest.mark.parametrize("task,episode", [("reach_target", 1), ("q_navigation", 2), ("hexapod_walk", 1)])
def test_replayed_poses_equal_the_stored_steps_table(runs: dict[str, Path], task: str, episode: int) -> None:
    poses, _, differs = _replayed(runs[task], episode)
    assert differs == []  # every table of the replay equals the stored one
    steps = pd.read_parquet(runs[task] / "steps.parquet")
    if "trial" in steps.columns:
        steps = steps[steps["trial"] == episode]
    merged = steps.merge(poses.rename(columns={"t_s": "time_s"}), on="time_s", suffixes=("", "_replay"), how="left")
    assert len(merged) == len(steps) > 3
    for c in ("x_m", "y_m", "yaw_rad"):
        assert (merged[c] == merged[f"{c}_replay"]).all(), c  # bit for bit: no new randomness


def test_replayed_learned_gait_walk_equals_the_stored_rollout(runs: dict[str, Path]) -> None:
    poses, rec, differs = _replayed(runs["gait_learning"], 1)
    assert differs == [] and rec.episodes_seen == {1, 2, 3}  # the learned gait, the tripod, one random control
    roll = pd.read_parquet(runs["gait_learning"] / "gait_rollout.parquet")
    learned = roll[roll["gait"] == "learned"].reset_index(drop=True)
    ends = poses.groupby("step").last().reset_index()  # the pose at the end of each move
    assert len(ends) == len(learned) == 3
    for c in ("x_m", "y_m", "yaw_rad"):
        assert (ends[c].to_numpy() == learned[c].to_numpy()).all(), c


def test_render_writes_gif_and_mp4_headless(runs: dict[str, Path], tmp_path: Path) -> None:
    from PIL import Image

    gif = tmp_path / "walk.gif"
    r = cli(
        "render",
        str(runs["hexapod_walk"]),
        "--out",
        str(gif),
        "--fps",
        "5",
        "--width",
        "160",
        "--height",
        "120",
        "--camera",
        "follow",
    )
    assert r.code == 0, r.err
    assert r.out.strip().splitlines()[-1] == str(gif)
    img = Image.open(gif)
    assert img.size == (160, 120) and img.n_frames == 11 + 1  # 2 s walk at 5 fps, then the outcome frame (held)
    assert f"{img.n_frames} frames in the file" in r.err  # the printed count is the file's
    mp4 = tmp_path / "nxt.mp4"
    r = cli(
        "render",
        str(runs["q_navigation"]),
        "--episode",
        "2",
        "--out",
        str(mp4),
        "--fps",
        "5",
        "--width",
        "160",
        "--height",
        "120",
    )
    assert r.code == 0, r.err
    import imageio.v2 as imageio

    with imageio.get_reader(mp4) as reader:
        frames = [f for f in reader]
    assert len(frames) > 3 and frames[0].shape == (120, 160, 3)


def test_render_bad_episode_and_bad_suffix_are_exit_2(runs: dict[str, Path], tmp_path: Path) -> None:
    r = cli("render", str(runs["reach_target"]), "--out", str(tmp_path / "x.avi"))
    assert r.code == 2 and ".mp4 or .gif" in r.err
    r = cli("render", str(runs["reach_target"]), "--episode", "3", "--out", str(tmp_path / "x.gif"))
    assert r.code == 2 and "no episode 3" in r.err and not (tmp_path / "x.gif").exists()


def test_gui_without_display_is_one_line_and_exit_2(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    monkeypatch.setattr("sys.platform", "linux")
    r = cli("run", "table1_coordination", "--gui")
    assert r.code == 2
    assert len(r.err.strip().splitlines()) == 1 and "no display" in r.err


def test_replayed_seastar_walk_equals_the_stored_steps(runs: dict[str, Path]) -> None:
    poses, _, differs = _replayed(runs["seastar_walk"], 1)
    assert differs == []
    steps = pd.read_parquet(runs["seastar_walk"] / "steps.parquet")
    assert len(poses) == len(steps) > 3
    for c in ("x_m", "y_m", "yaw_rad"):
        assert (poses[c].to_numpy() == steps[c].to_numpy()).all(), c
    assert (poses["t_s"].to_numpy() == steps["time_s"].to_numpy()).all()


def test_replayed_seastar_navigation_episode_equals_the_stored_steps(runs: dict[str, Path]) -> None:
    poses, rec, differs = _replayed(runs["seastar_nav"], 2)
    assert differs == [] and rec.episodes_seen == {1, 2}
    steps = pd.read_parquet(runs["seastar_nav"] / "steps.parquet")
    steps = steps[steps["episode"] == 2].reset_index(drop=True)
    ends = poses.groupby("step").last().reset_index()  # the pose at the end of each FQL iteration
    assert len(ends) == len(steps) > 3
    for c in ("x_m", "y_m", "yaw_rad"):
        assert (ends[c].to_numpy() == steps[c].to_numpy()).all(), c
