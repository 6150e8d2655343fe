"""IR range finder scale and ray model, occluded light sensors, the sea-star's own legs invisible to its sensors."""

import dataclasses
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

    from legbots_cli.robots.seastar.robot import LIGHT_MODEL, SeaStar

    arena = SimpleNamespace(flame_xyz=(1.0, 0.0, 0.1), light_at_1m=60.0, ambient_light=200.0, candle=None)
    with World() as w:
        w.load_urdf("plane.urdf")
        robot = SeaStar(w, settle_s=0.1)
        lm = dataclasses.replace(LIGHT_MODEL, noise=0.0)
        ahead = robot.light_readings(arena, np.random.default_rng(0), model=lm)
        behind = robot.light_readings(arena, np.random.default_rng(0), model=lm, source_xyz=(-1.0, 0.0, 0.1))
        left = robot.light_readings(arena, np.random.default_rng(0), model=lm, source_xyz=(0.6, 0.2, 0.1))
        assert np.all(ahead > 200.0) and np.all(behind == 200.0)  # both sensors face forward of the sides
        assert left[0] > left[1]  # the light on the left reads higher on the left sensor


def _larger_reading(distance_m: float, heading_rad: float, clip: bool) -> float:
    """Eq. (9)'s input, noise-free: the larger of the two cells' readings with the body centre distance_m from the
    cluttered arena's lamp and the robot turned heading_rad away from it (the geometry.yaml cells and baffle)."""
    from legbots_cli.config.arena import load_arena
    from legbots_cli.robots.seastar.mounts import LIGHT_MOUNTS
    from legbots_cli.robots.seastar.robot import LIGHT_BAFFLE_SIDES, LIGHT_MODEL
    from legbots_cli.sim.geometry import Pose2D, mount_in_world
    from legbots_cli.sim.sensors import light_level

    a = load_arena("cluttered")
    lamp = np.array([0.0, 0.0, 0.12])
    pose = Pose2D(-distance_m, 0.0, heading_rad)
    i1 = a.candle.light_at_1m if clip else 1e-3  # tiny source: never clipped, same shape
    out = []
    for mount, side in zip(LIGHT_MOUNTS, LIGHT_BAFFLE_SIDES, strict=True):
        origin, yaw = mount_in_world(pose, mount)
        m = LIGHT_MODEL
        out.append(light_level(origin, yaw, lamp, i1, a.ambient_light, m.cos_power, True, side, m.baffle_cutoff_rad))
    return max(out)


@pytest.mark.parametrize("distance_m", [0.3, 0.4, 0.5, 0.75, 1.0, 1.25, 1.5, 1.75, 2.0])
def test_larger_light_reading_is_maximal_facing_the_lamp(distance_m):
    """Issue 20: eq. (9) rewards the larger reading, and the paper rewards 'faced toward the light'; that reading is
    largest at heading 0 at every distance 0.3-2 m (strictly for the unclipped model; clipped at 1024 it ties)."""
    headings = np.radians(np.arange(-90.0, 90.5, 0.5))
    raw = np.array([_larger_reading(distance_m, h, clip=False) for h in headings])
    assert headings[int(np.argmax(raw))] == 0.0
    off = np.abs(headings) >= np.radians(2.0)
    assert np.all(raw[off] < raw[headings == 0.0][0])
    counts = np.array([_larger_reading(distance_m, h, clip=True) for h in headings])
    assert np.all(counts <= counts[headings == 0.0][0])


def test_baffle_tells_the_lamps_side_and_the_reward_bands_from_home2():
    """The left cell reads more with the lamp to the left; facing from home2's 1.56 m eq. (9) gives 0, turned 25 deg
    away -1; the +1 band (>= 800) starts about 0.85 m out, wider than the arrival disc's 0.3 m."""
    from legbots_cli.sim.sensors import baffle_gain

    cut = math.radians(30.0)
    assert baffle_gain(0.2, 1, cut) == 1.0 and baffle_gain(-0.2, -1, cut) == 1.0
    assert baffle_gain(-math.radians(15.0), 1, cut) == pytest.approx(1 - math.tan(math.radians(15)) / math.tan(cut))
    assert baffle_gain(-math.radians(40.0), 1, cut) == 0.0 and baffle_gain(-0.5, 0, cut) == 1.0
    assert _larger_reading(1.56, 0.0, True) >= 310.0 > 300.0 > _larger_reading(1.56, math.radians(25.0), True)
    assert _larger_reading(0.8, 0.0, True) >= 800.0 > _larger_reading(0.9, 0.0, True)
