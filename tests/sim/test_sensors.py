"""Ultrasonic and light sensor models: range to a known wall, no-echo value, inverse-square light, occlusion."""

import math
from pathlib import Path

import numpy as np
import pytest

from legbots_cli.config.arena import load_arena
from legbots_cli.robots.nxt import LIGHT_LEFT, NXT_MOUNTS, US_LEFT, NxtRobot, Pose2D
from legbots_cli.sim.arena import build_arena
from legbots_cli.sim.sensors import LIGHT_MAX, LightModel, SensorSuite, UltrasonicModel, light_level
from legbots_cli.sim.world import World

ARENA = """name: box
size_x_m: 2.0
size_y_m: 2.0
ambient_light: 200
boxes: [{name: blocker, x_m: 1.0, y_m: 1.6, size_x_m: 0.3, size_y_m: 0.05, height_m: 0.25}]
candle: {x_m: 1.0, y_m: 1.8, light_at_1m: 60}
homes: {h: {x_m: 1.0, y_m: 0.5, heading_rad: 0.0}}
"""


def test_light_level_inverse_square_and_cosine() -> None:
    s = np.array([0.0, 0.0, 0.1])
    f1 = np.array([1.0, 0.0, 0.1])
    f2 = np.array([2.0, 0.0, 0.1])
    assert light_level(s, 0.0, f1, 60.0, 200.0, 1.0, True) == pytest.approx(260.0)
    assert light_level(s, 0.0, f2, 60.0, 200.0, 1.0, True) == pytest.approx(215.0)
    assert light_level(s, math.radians(60), f1, 60.0, 200.0, 1.0, True) == pytest.approx(230.0)
    assert light_level(s, math.pi, f1, 60.0, 200.0, 1.0, True) == 200.0  # facing away
    assert light_level(s, 0.0, f1, 60.0, 200.0, 1.0, False) == 200.0  # occluded
    assert light_level(s, 0.0, np.array([0.01, 0.0, 0.1]), 60.0, 200.0, 1.0, True) == LIGHT_MAX


@pytest.fixture()
def scene(tmp_path: Path):
    f = tmp_path / "box.yaml"
    f.write_text(ARENA)
    arena = load_arena(f)
    w = World()
    built = build_arena(w, arena)
    robot = NxtRobot(w, Pose2D(1.0, 0.5, 0.0))
    yield w, built, robot
    w.close()


def test_ultrasonic_reads_distance_to_wall_in_whole_cm(scene) -> None:
    w, built, robot = scene
    quiet = SensorSuite(
        w, robot.body, built, UltrasonicModel(n_rays=7, noise_cm=0.0), LightModel(noise=0.0), mounts=NXT_MOUNTS
    )
    rng = np.random.default_rng(0)
    # facing -y: the south wall's inner face is at y = 0, the left/right sensors look 20 deg off
    pose = Pose2D(1.0, 0.5, -math.pi / 2)
    rd = quiet.read(pose, rng)
    # the nearest ray of the left cone is its innermost one at 20 - 15 = 5 deg off the heading
    y_sensor = 0.5 - US_LEFT.x_m
    expected = round(100 * y_sensor / math.cos(math.radians(5.0)))
    assert rd.us_left_cm == rd.us_right_cm == pytest.approx(expected, abs=1)
    assert float(rd.us_left_cm).is_integer()


def test_ultrasonic_no_echo_reads_255() -> None:
    arena = load_arena("simple")
    with World() as w:
        built = build_arena(w, arena)
        robot = NxtRobot(w, Pose2D(0.3, 0.3, 0.0))
        suite = SensorSuite(w, robot.body, built, UltrasonicModel(noise_cm=0.0), mounts=NXT_MOUNTS)
        # lift the pose reading above the walls: rays at 0.10 m from (x, y) far outside see nothing
        rd = suite.read(Pose2D(10.0, 10.0, 0.0), np.random.default_rng(0))
        assert rd.us_left_cm == 255.0 and rd.us_right_cm == 255.0


def test_light_is_occluded_by_an_obstacle(scene) -> None:
    w, built, robot = scene
    suite = SensorSuite(w, robot.body, built, light=LightModel(noise=0.0), mounts=NXT_MOUNTS)
    rng = np.random.default_rng(0)
    behind_blocker = suite.read(Pose2D(1.0, 1.2, math.pi / 2), rng)  # the box stands between robot and candle
    clear = suite.read(Pose2D(1.6, 1.2, math.pi / 2 + 0.6), rng)  # off to the side, facing the candle
    assert behind_blocker.light_left == behind_blocker.light_right == 200.0
    assert clear.light_left > 230.0


def test_noise_comes_only_from_the_generator(scene) -> None:
    w, built, robot = scene
    suite = SensorSuite(w, robot.body, built, UltrasonicModel(noise_cm=3.0), LightModel(noise=5.0), mounts=NXT_MOUNTS)
    pose = Pose2D(1.0, 0.5, -math.pi / 2)
    a = suite.read(pose, np.random.default_rng(7))
    b = suite.read(pose, np.random.default_rng(7))
    c = [suite.read(pose, np.random.default_rng(s)) for s in range(8)]
    assert a == b
    assert len({x.us_left_cm for x in c}) > 1 and len({x.light_left for x in c}) > 1
    assert LIGHT_LEFT.yaw_rad > 0


def test_ultrasonic_minimum_range_gives_no_echo(scene) -> None:
    """NXT 9846: a surface inside the ~6 cm minimum range returns no echo (255), as when pressed against it."""
    w, built, robot = scene
    rng = np.random.default_rng(0)
    us = UltrasonicModel(n_rays=7, noise_cm=0.0)
    quiet = SensorSuite(w, robot.body, built, us, LightModel(noise=0.0), mounts=NXT_MOUNTS)
    near = Pose2D(1.0, US_LEFT.x_m + 0.03, -math.pi / 2)  # the sensors 3 cm from the south wall
    assert quiet.read(near, rng).us_left_cm == 255.0
    ok = Pose2D(1.0, US_LEFT.x_m + 0.12, -math.pi / 2)  # 12 cm: a normal echo
    assert quiet.read(ok, rng).us_left_cm == pytest.approx(12.0 / math.cos(math.radians(5.0)), abs=1)
    blind = SensorSuite(
        w, robot.body, built, UltrasonicModel(n_rays=7, noise_cm=0.0, min_range_cm=0.0), mounts=NXT_MOUNTS
    )
    assert blind.read(near, rng).us_left_cm <= 4.0  # without the minimum range the 3 cm would be measured
