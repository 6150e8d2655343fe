"""Sea-star behaviours: rewards (8) and (9) case by case, activations, action sets, hybrid vs competitive selection."""

from __future__ import annotations

import math

import numpy as np
import pytest

from legbots_cli.behaviors.seastar import (
    OA_ACTIONS,
    TS_ACTIONS,
    FQLBehavior,
    OASettings,
    SeaResponse,
    SeaWanderSettings,
    StopSettings,
    TSSettings,
    coordinate,
    light_very_near,
    oa_activation,
    oa_partitions,
    oa_reward,
    on_target_mat,
    stop,
    ts_activation,
    ts_partitions,
    ts_reward,
    wander,
)
from legbots_cli.behaviors.wander import WanderState
from legbots_cli.coordination.hybrid import hierarchy, hierarchy_vector, hybrid_node_vector
from legbots_cli.coordination.types import Response
from legbots_cli.learning.fuzzy_q import FQLSettings


@pytest.mark.parametrize(
    ("d_s", "collided", "r"),
    [
        (0.0, False, 1.0),
        (300.0, False, 1.0),
        (300.5, False, 0.0),
        (1000.0, False, 0.0),
        (1000.5, False, -1.0),
        (1024.0, False, -1.0),
        (10.0, True, -1.0),
    ],
)
def test_oa_reward_eq8_as_printed(d_s: float, collided: bool, r: float) -> None:
    assert oa_reward(d_s, collided) == r


@pytest.mark.parametrize(
    ("d_s", "r"), [(0.0, -1.0), (299.9, -1.0), (300.0, 0.0), (799.9, 0.0), (800.0, 1.0), (1024.0, 1.0)]
)
def test_ts_reward_eq9_as_printed(d_s: float, r: float) -> None:
    assert ts_reward(d_s) == r


def test_action_sets_sizes_names_and_mirror_symmetry() -> None:
    assert len(OA_ACTIONS) == 5 and len(TS_ACTIONS) == 10
    printed_oa = {"turn_right", "little_turn_right", "move_forward", "little_turn_left"}
    assert printed_oa <= {a.name for a in OA_ACTIONS}
    printed_ts = {"turn_right", "little_turn_right", "shift_right", "shift_left", "backward"}
    assert printed_ts <= {a.name for a in TS_ACTIONS}
    for acts in (OA_ACTIONS, TS_ACTIONS):
        vecs = {a.vector for a in acts}
        assert len(vecs) == len(acts)
        assert all(max(abs(c) for c in v) <= 1.0 for v in vecs)
        assert all(math.hypot(*a.bounded().vector) <= 1.0 + 1e-12 for a in acts)  # issue 20: node leaves them as is
        assert all(a.bounded() == a for a in acts if math.hypot(*a.vector) <= 1.0)
        assert {(f, -lat, -t) for f, lat, t in vecs} == vecs  # every action has its mirror image in the set


def test_activations_grow_with_nearness_and_light() -> None:
    s = OASettings(ir_on=50.0, ir_full=1000.0)
    levels = [oa_activation(np.array([0.0, x, 0.0]), s) for x in (0.0, 50.0, 200.0, 525.0, 1000.0, 1024.0)]
    assert levels == pytest.approx([0.0, 0.0, 150 / 950, 0.5, 1.0, 1.0])
    t = TSSettings(light_on=250.0, light_full=450.0)
    assert ts_activation(np.array([100.0, 350.0]), t) == pytest.approx(0.5)
    mat = StopSettings(arrive_radius_m=0.3)
    assert on_target_mat((1.0, 1.0), (1.29, 1.0), mat)  # just inside the disc: arrived
    assert not on_target_mat((1.0, 1.0), (1.25, 1.2), mat)  # 0.32 m away
    assert stop(False).activation == 0.0
    halt = stop(on_target_mat((1.6, 1.45), (1.9, 1.45), mat))
    assert halt.activation == 1.0 and halt.command == (0.0, 0.0, 0.0)
    assert light_very_near(np.array([200.0, 800.0]), mat) and not light_very_near(np.array([799.0, 799.0]), mat)
    # the defaults (issue 33): graded from the noise floor / 'not seen' to full scale, not steps
    assert oa_activation(np.array([0.0, 24.0, 0.0]), OASettings()) == 0.0
    assert oa_activation(np.array([0.0, 524.0, 0.0]), OASettings()) == pytest.approx(500 / 1000)
    assert ts_activation(np.array([320.0, 300.0]), TSSettings()) == pytest.approx(160 / 864)
    assert ts_activation(np.array([1024.0, 0.0]), TSSettings()) == 1.0


def test_wander_response() -> None:
    w = wander(WanderState(turn=0.3, drawn_at_s=0.0), SeaWanderSettings(speed=0.8))
    assert w.command == (0.8, 0.0, 0.3) and w.activation == 1.0


def test_vector_node_matches_the_2d_node() -> None:
    """On (v, omega) vectors the vector node and hierarchy equal the existing hybrid_node / hierarchy."""
    rs = [Response(0.0, 0.0, 0.0), Response(0.1, 0.6, 0.5), Response(0.7, -0.2, 0.3), Response(0.5, 0.0, 1.0)]
    ref = hierarchy(rs, k=2)
    v, a, _ = hierarchy_vector([np.array([r.v, r.omega]) for r in rs], [r.activation for r in rs], k=2)
    assert a == pytest.approx(ref.activation)
    np.testing.assert_allclose(v, [ref.v, ref.omega])
    _, a2, c_d, c_nd = hybrid_node_vector(np.array([0.4, 0.2]), 0.5, np.array([0.1, -0.5]), 0.8, k=2)
    assert a2 == pytest.approx(0.7) and c_d == pytest.approx(0.5 / 0.7) and c_nd == pytest.approx(0.2 / 0.7)


def _hand_made() -> list[tuple[str, SeaResponse]]:
    return [
        ("stop", SeaResponse((0.0, 0.0, 0.0), 0.0)),
        ("avoid", SeaResponse((0.2, 0.0, -1.0), 0.4)),
        ("search", SeaResponse((1.0, 0.0, 0.0), 0.5)),
        ("wander", SeaResponse((0.8, 0.0, 0.3), 1.0)),
    ]


def test_competitive_highest_priority_active_wins() -> None:
    out = coordinate("competitive", _hand_made())
    assert out.leader == "avoid" and out.activation == pytest.approx(0.4)
    np.testing.assert_allclose(out.command, [0.2, 0.0, -1.0])
    assert out.contributions == {"stop": 0.0, "avoid": 1.0, "search": 0.0, "wander": 0.0}


def test_hybrid_blends_by_hand_computation() -> None:
    """k = 1: search over wander: w = 1 * 0.5 -> a = 1, v = .5 s + .5 w; avoid over it: w = 1 * 0.6 -> a = 1,
    v = .4 avoid + .6 (.5 search + .5 wander); stop inactive passes it through."""
    out = coordinate("hybrid", _hand_made(), k=1)
    expected = 0.4 * np.array([0.2, 0, -1.0]) + 0.6 * (0.5 * np.array([1.0, 0, 0]) + 0.5 * np.array([0.8, 0, 0.3]))
    np.testing.assert_allclose(out.command, expected)
    assert out.contributions == pytest.approx({"stop": 0.0, "avoid": 0.4, "search": 0.3, "wander": 0.3})
    assert out.leader == "avoid"
    # larger k: the dominant suppresses the lower ones more
    out3 = coordinate("hybrid", _hand_made(), k=3)
    assert out3.contributions["search"] < out.contributions["search"]
    # stop fully active: purely competitive at the top, the robot halts
    halted = coordinate("hybrid", [("stop", SeaResponse((0.0, 0.0, 0.0), 1.0))] + _hand_made()[1:])
    np.testing.assert_allclose(halted.command, 0.0)
    assert halted.contributions["avoid"] == 0.0 and halted.leader == "stop"
    with pytest.raises(ValueError):
        coordinate("motor_schema", _hand_made())


def test_fql_behaviour_propose_commit_observe() -> None:
    """An active OA behaviour picks per-rule actions; an inactive one draws nothing; observe applies one update."""
    b = FQLBehavior.create("avoid", oa_partitions(), OA_ACTIONS, FQLSettings(alpha=0.5, gamma=0.9, epsilon=0.0))
    rng = np.random.default_rng(1)
    state = rng.bit_generator.state
    idle = b.propose([0.0, 0.0, 0.0], 0.0, rng)
    assert idle.response.activation == 0.0 and rng.bit_generator.state == state
    b.system.learner.q[:, 0] = 1.0  # every rule prefers turn_right
    p = b.propose([0.0, 650.0, 0.0], 0.6, rng)  # front half near, half very near: two rules fire
    assert np.count_nonzero(p.chosen >= 0) == 2 and set(p.chosen[p.chosen >= 0]) == {0}
    assert p.response.command == pytest.approx(OA_ACTIONS[0].bounded().vector) and p.response.activation == 0.6
    assert b.observe(1.0, [0.0, 0.0, 0.0]) is None  # nothing committed yet
    before = b.system.learner.q.copy()
    b.commit(p, weight=0.0)  # contributed nothing to the executed command: no change
    b.observe(-1.0, [0.0, 0.0, 0.0])
    np.testing.assert_array_equal(b.system.learner.q, before)
    b.commit(p)
    td = b.observe(-1.0, [0.0, 0.0, 0.0])
    assert td == pytest.approx(-1.0 + 0.9 * 1.0 - 1.0)
    assert b.system.learner.q[p.chosen >= 0, 0] == pytest.approx(1.0 + 0.5 * td * 0.5)
    assert b.dominant_action(p) == 0
    ts = FQLBehavior.create("search", ts_partitions(), TS_ACTIONS, FQLSettings(0.5, 0.9, 0.1))
    assert ts.system.learner.q.shape == (9, 10)


def test_monolithic_union_of_actions_and_all_five_inputs() -> None:
    from legbots_cli.behaviors.seastar import monolithic_actions, monolithic_partitions, monolithic_reward

    acts = monolithic_actions(OA_ACTIONS, TS_ACTIONS)
    assert len(acts) == 14  # 5 + 10, move_forward (1, 0, 0) offered once
    assert len({a.vector for a in acts}) == len(acts) and len({a.name for a in acts}) == len(acts)
    assert {a.vector for a in acts} == {a.vector for a in OA_ACTIONS} | {a.vector for a in TS_ACTIONS}
    assert [p.name for p in monolithic_partitions()] == ["ir_left", "ir_front", "ir_right", "light_left", "light_right"]
    assert monolithic_reward(-1.0, 1.0) == 0.0 and monolithic_reward(1.0, 1.0) == 2.0


def test_largest_light_reading_peaks_when_the_robot_faces_the_light() -> None:
    """Eq. (9) rewards the robot 'when it is faced toward the light source' through the largest reading: with the
    mounts of geometry.yaml that reading is larger facing the lamp than with the lamp 60 deg to either side."""
    import math

    from legbots_cli.config.arena import load_arena
    from legbots_cli.robots.seastar.mounts import LIGHT_MOUNTS
    from legbots_cli.sim.geometry import Pose2D, mount_in_world
    from legbots_cli.sim.sensors import light_level

    a = load_arena("cluttered")
    src = np.array([1.0, 0.0, 0.1])

    from legbots_cli.robots.seastar.robot import LIGHT_MODEL

    def largest(heading: float, at: float = 0.0) -> float:
        pose = Pose2D(at, 0.0, heading)
        levels = []
        for m in LIGHT_MOUNTS:
            xyz, yaw = mount_in_world(pose, m)
            levels.append(
                light_level(
                    np.asarray(xyz), yaw, src, a.candle.light_at_1m, a.ambient_light, LIGHT_MODEL.cos_power, True
                )
            )
        return max(levels)

    facing = largest(0.0)
    assert facing > largest(math.radians(60.0)) and facing > largest(math.radians(-60.0))
    assert facing > largest(math.radians(120.0)) and largest(math.pi) == a.ambient_light
    # from 1.5 m eq. (9) tells facing (0) from the lamp 60 deg to a side (-1): a reward the action changes
    assert ts_reward(largest(0.0, at=-0.5)) == 0.0 and ts_reward(largest(math.radians(60.0), at=-0.5)) == -1.0
