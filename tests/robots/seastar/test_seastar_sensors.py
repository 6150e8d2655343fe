"""IR range finder scale and ray model, occluded light sensors, the sea-star's own legs invisible to its sensors."""

import math

import numpy as np
import pytest

from legbots_cli.robots.seastar.mounts import IR_MOUNTS, LIGHT_MOUNTS
from legbots_cli.sim.geometry import Pose2D
from legbots_cli.sim.ir import IRModel, ir_counts, ir_distance_m, read_ir, read_light
from legbots_cli.sim.sensors import LightModel, light_level
from legbots_cli.sim.world import World

QUIET = IRModel(noise_counts=0.0)


def test_ir_scale_end_points_and_monotone():
    m = IRModel()
    assert ir_counts(0.0, m) == pytest.approx(1024.0)
    assert ir_counts(m.max_range_m, m) == pytest.approx(0.0)
    assert ir_counts(5.0, m) == 0.0
    d = np.linspace(0.0, m.max_range_m, 200)
    assert np.all(np.diff(ir_counts(d, m)) < 0)
    assert ir_distance_m(ir_counts(0.17, m), m) == pytest.approx(0.17)
    assert ir_distance_m(300.0, m) == pytest.approx(0.169, abs=1e-3)  # the paper's d_k = 300


def _box(w, x, y, half=(0.05, 0.3, 0.15)):
    return w.static_box(half, (x, y, half[2]), 0.0, (0.5, 0.5, 0.5, 1.0))


def test_ir_sees_a_wall_ahead_at_its_distance_and_nothing_else():
    with World() as w:
        _box(w, 0.105 + 0.25 + 0.05, 0.0)  # wall face 0.25 m in front of the front sensor
        r = read_ir(w, Pose2D(0.0, 0.0, 0.0), IR_MOUNTS, QUIET, np.random.default_rng(0))
        assert r[1] == pytest.approx(round(float(ir_counts(0.25))), abs=1)
        far = read_ir(w, Pose2D(0.0, 0.0, math.pi), IR_MOUNTS, QUIET, np.random.default_rng(0))
        assert np.all(far == 0.0)


def test_ir_noise_comes_from_the_generator():
    with World() as w:
        _box(w, 0.5, 0.0)
        a = read_ir(w, Pose2D(0.0, 0.0, 0.0), IR_MOUNTS, IRModel(), np.random.default_rng(3))
        b = read_ir(w, Pose2D(0.0, 0.0, 0.0), IR_MOUNTS, IRModel(), np.random.default_rng(3))
        c = read_ir(w, Pose2D(0.0, 0.0, 0.0), IR_MOUNTS, IRModel(), np.random.default_rng(4))
        assert np.array_equal(a, b) and not np.array_equal(a, c)


def test_light_ambient_plus_source_and_occlusion():
    src = (1.0, 0.0, 0.1)
    lm = LightModel(noise=0.0)
    with World() as w:
        lit = read_light(w, Pose2D(0.0, 0.0, 0.0), LIGHT_MOUNTS, src, 60.0, 200.0, np.random.default_rng(0), lm)
        expect = [round(light_level(*_world_mount(m), np.array(src), 60.0, 200.0, 1.0, True)) for m in LIGHT_MOUNTS]
        assert list(lit) == expect and np.all(lit > 200.0)
        _box(w, 0.5, 0.0)
        dark = read_light(w, Pose2D(0.0, 0.0, 0.0), LIGHT_MOUNTS, src, 60.0, 200.0, np.random.default_rng(0), lm)
        assert np.all(dark == 200.0)


def _world_mount(m):
    return np.array([m.x_m, m.y_m, m.z_m]), m.yaw_rad


def test_robot_does_not_see_its_own_legs():
    from legbots_cli.robots.seastar.robot import SeaStar, SeaStarCommand

    with World() as w:
        w.load_urdf("plane.urdf")
        robot = SeaStar(w)
        robot.command(SeaStarCommand(forward=1.0))
        rng = np.random.default_rng(0)
        for _ in range(6):
            robot.advance(0.2)
            assert np.all(robot.ir_readings(None, rng, model=QUIET) == 0.0)


def test_walking_into_a_wall_touches_it_and_the_ir_rises():
    from legbots_cli.robots.seastar.robot import SeaStar, SeaStarCommand

    with World() as w:
        w.load_urdf("plane.urdf")
        wall = _box(w, 0.45, 0.0, half=(0.05, 0.5, 0.15))  # face at x = 0.40 m
        robot = SeaStar(w)
        rng = np.random.default_rng(1)
        first = robot.ir_readings(None, rng, model=QUIET)[1]
        assert not robot.touching([wall])
        robot.command(SeaStarCommand(forward=1.0))
        touched = False
        for _ in range(40):
            robot.advance(0.2)
            if robot.touching([wall]):
                touched = True
                break
        assert touched
        assert robot.ir_readings(None, rng, model=QUIET)[1] > first + 200


def test_light_readings_follow_a_moved_source():
    from types import SimpleNamespace

    from legbots_cli.robots.seastar.robot import SeaStar

    arena = SimpleNamespace(flame_xyz=(1.0, 0.0, 0.1), light_at_1m=60.0, ambient_light=200.0, candle=None)
    with World() as w:
        w.load_urdf("plane.urdf")
        robot = SeaStar(w, settle_s=0.1)
        lm = LightModel(noise=0.0)
        ahead = robot.light_readings(arena, np.random.default_rng(0), model=lm)
        behind = robot.light_readings(arena, np.random.default_rng(0), model=lm, source_xyz=(-1.0, 0.0, 0.1))
        left = robot.light_readings(arena, np.random.default_rng(0), model=lm, source_xyz=(0.0, 0.5, 0.1))
        assert np.all(ahead > 200.0) and np.all(behind == 200.0)  # both sensors face forward of the sides
        assert left[0] > left[1]  # the light on the left reads higher on the left sensor
