"""Issue 19: in every paper Q-learning experiment the learner acts only where the Fig. 7 pseudo-code releases it.

001 sec. 3.1 (after Fig. 7) and 002 p. 477: obstacle avoidance learns only when an obstacle is near (states 1-3),
search target only when the candle is near (states 1-3); in state 0 the lower layers drive.  Seeded short runs of
the experiment files themselves (the quick profile, fewer and shorter trials).
"""

from __future__ import annotations

import numpy as np
import pytest

from legbots_cli.config.experiment import load_experiment
from legbots_cli.contracts import UnitContext
from legbots_cli.execution.units import expand_units
from legbots_cli.tasks import q_navigation as qn

EXPERIMENTS = ("qlearning_fixed_alpha", "table2_learning_rate", "qlearning_search_target", "qlearning_navigation")
STATE_COLUMN = {"avoid": "state_avoid", "seek": "state_search"}


def _learning_units(name: str):
    exp = load_experiment(f"experiments/{name}.yaml", "quick", overrides=["n_trials=2", "timeout_s=12"])
    units = [u for u in expand_units(exp) if u.params.learn != "none"]  # type: ignore[attr-defined]
    return exp, units[:1] + units[-1:] if len(units) > 1 else units


@pytest.mark.parametrize("name", EXPERIMENTS)
def test_no_learner_chosen_action_in_state_0(name: str) -> None:
    exp, units = _learning_units(name)
    assert units and all(u.params.scope == "layer" for u in expand_units(exp))  # type: ignore[attr-defined]
    for unit in units:
        out = qn.run(unit, UnitContext(rng=np.random.default_rng(unit.seed)))
        lr, st = out.tables["learning"], out.tables["steps"]
        own = lr[lr["action"] >= 0]
        assert len(own) > 0, "the learner never acted: the test would pass vacuously"
        assert (own["state"] != 0).all(), f"{name}: the learner chose an action in state 0"
        hand = lr[lr["action"] < 0]
        assert len(hand) > 0 and (hand["state"] == 0).all()  # state 0 is handed off, and learned from
        for layer in qn.learned_layers(unit.params):  # type: ignore[arg-type]
            driven = st[st["behavior"] == layer]
            assert (driven[STATE_COLUMN[layer]] != 0).all(), f"{name}: {layer} drove in state 0"


def test_the_non_paper_scope_does_act_in_state_0() -> None:
    """The check above can fail: with scope alone (not the paper's) the same run has learner actions in state 0."""
    exp = load_experiment(
        "experiments/qlearning_fixed_alpha.yaml", "quick", overrides=["n_trials=2", "timeout_s=12", "scope=alone"]
    )
    unit = expand_units(exp)[0]
    lr = qn.run(unit, UnitContext(rng=np.random.default_rng(unit.seed))).tables["learning"]
    assert ((lr["action"] >= 0) & (lr["state"] == 0)).any()
