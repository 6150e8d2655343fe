"""The ladder's ceiling (issue 33): the hand-written controller's decisions, and it reaching the light."""

from __future__ import annotations

import numpy as np
import pytest

from legbots_cli.behaviors.seastar_hand import HandSettings, hand_action
from legbots_cli.contracts import Unit, UnitContext
from legbots_cli.signals.seastar import OA_ACTIONS, TS_ACTIONS
from legbots_cli.tasks import seastar_nav as nav

S = HandSettings()


def _act(ir: list[float], light: list[float]) -> str:
    return hand_action(np.array(ir), np.array(light), OA_ACTIONS, TS_ACTIONS, S).name


def test_decisions_turn_away_then_steer_to_the_brighter_cell_then_forward() -> None:
    assert _act([400.0, 0.0, 100.0], [500.0, 200.0]) == "turn_right"  # obstacle on the left wins over the light
    assert _act([0.0, 350.0, 301.0], [500.0, 200.0]) == "turn_left"  # nearer on the right
    assert _act([0.0, 300.0, 0.0], [400.0, 300.0]) == "little_turn_left"  # 300 is not above d_k
    assert _act([0.0, 0.0, 0.0], [300.0, 400.0]) == "little_turn_right"
    assert _act([0.0, 0.0, 0.0], [405.0, 400.0]) == "move_forward"  # within the margin
    assert _act([0.0, 0.0, 0.0], [150.0, 155.0]) == "move_forward"  # light not seen
    turn = hand_action(np.zeros(3), np.array([400.0, 200.0]), OA_ACTIONS, TS_ACTIONS, S)
    assert np.linalg.norm(turn.vector) <= 1.0  # bounded like the learners' actions
    with pytest.raises(ValueError, match="little_turn_left"):
        hand_action(np.zeros(3), np.array([400.0, 200.0]), OA_ACTIONS, TS_ACTIONS[:1], S)


def test_hand_controller_reaches_the_light_from_home2() -> None:
    """Seeded: from home2 the ceiling arrives (stop's light cue) within 30 s, nothing learns, no collision."""
    p = nav.Params(coordinator="hand", home="home2", n_episodes=1, timeout_s=30.0)
    out = nav.run(Unit("seastar_test", "u0", 0, 0, 5, {}, p), UnitContext(rng=np.random.default_rng(11)))
    e, steps = out.tables["episodes"].iloc[0], out.tables["steps"]
    assert bool(e["success"]) and e["finish"] == "target" and e["time_s"] < 30.0
    assert int(e["collisions"]) == 0 and out.blobs == {}
    assert set(steps["behavior"]) == {"hand"} and not steps["learned_avoid"].any()
    assert steps["d_s_light"].iloc[-1] >= 800.0 > steps["d_s_light"].iloc[:-1].max()
