"""The batched servo set-points (issue 32, item 2) equal the one-update-at-a-time reference bit for bit: the gait's
feet and swing flags (RippleGait.steps), and the robot's set-points (gait, IK, limits, slew) over random commands,
start phases and batch sizes, the stance clip included."""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from legbots_cli.robots.seastar import gait as gait_module
from legbots_cli.robots.seastar.gait import RippleGait, command_twist
from legbots_cli.robots.seastar.geometry import load_geometry
from legbots_cli.robots.seastar.robot import SeaStar
from legbots_cli.sim.world import World, WorldSettings
from tests.robots.seastar.reference_gait import StepGait, servo_update

G = load_geometry()


def _commands(rng: np.random.Generator, n: int) -> list[tuple[np.ndarray, int]]:
    """n (command, updates) pairs: random commands (a fifth of them zero), 0 to 24 updates each."""
    return [(rng.uniform(-1.0, 1.0, 3) * (rng.uniform() < 0.8), int(rng.integers(0, 25))) for _ in range(n)]


def _alternating(n: int) -> list[tuple[np.ndarray, int]]:
    """Full forward and full backward, 7 updates each: stance feet pushed past the clip."""
    return [(np.array([1.0 if k % 2 else -1.0, 0.0, 0.3]), 7) for k in range(n)]


def test_the_batched_gait_equals_the_step_by_step_one(monkeypatch: pytest.MonkeyPatch) -> None:
    clips = [0]

    def counted(rel_x: float, rel_y: float, c: float, s: float, rest_x: float, rest_y: float, lim: float):
        off = (c * rel_x + s * rel_y - rest_x, -s * rel_x + c * rel_y - rest_y)
        clips[0] += bool(np.hypot(*off) > lim)
        return stance_step(rel_x, rel_y, c, s, rest_x, rest_y, lim)

    stance_step = gait_module._stance_step
    monkeypatch.setattr(gait_module, "_stance_step", counted)
    for dt_s, phase in itertools.product([1.0 / 60.0, 1.0 / 30.0, 0.0123], [0.0, 0.37, 0.9]):
        rng = np.random.default_rng(int(1000 * phase + 1 / dt_s))
        ref, new = StepGait(G, phase), RippleGait(G, phase)
        for cmd, n in _commands(rng, 40) + _alternating(6):
            tw = command_twist(float(cmd[0]), float(cmd[1]), float(cmd[2]), G)
            expect = [ref.step(dt_s, tw) for _ in range(n)]
            feet, swing = new.steps(dt_s, tw, n)
            assert feet.shape == (n, 5, 3) and swing.shape == (n, 5)
            for k, (f, sw) in enumerate(expect):
                assert np.array_equal(feet[k], f) and np.array_equal(swing[k], sw)
            assert ref.phase == new.phase and ref.t_s == new.t_s
            for name in ("feet", "swing", "waiting", "liftoff"):
                assert np.array_equal(getattr(ref, name), getattr(new, name)), name
        assert np.array_equal(RippleGait(G, phase).step(dt_s, tw)[0], RippleGait(G, phase).steps(dt_s, tw, 1)[0][0])
    assert clips[0] > 0  # the stance clip acted: that branch is compared too


def test_the_robots_setpoints_equal_one_servo_update_at_a_time() -> None:
    rng = np.random.default_rng(32)
    with World(WorldSettings()) as w:
        robot = SeaStar(w, settle_s=0.0)
        ref, q_set = StepGait(G), robot._q_set.copy()
        for cmd, n in _commands(rng, 30):
            robot.twist = command_twist(float(cmd[0]), float(cmd[1]), float(cmd[2]), G)
            got = robot._setpoints(n)
            assert len(got) == n
            for k in range(n):
                q_set = servo_update(ref, q_set, robot.twist, robot.control_dt_s)
                assert got[k] == q_set.tolist()
            assert np.array_equal(robot._q_set, q_set)
