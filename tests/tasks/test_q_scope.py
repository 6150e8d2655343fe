"""Issue 19: in every paper Q-learning experiment the learner acts only where the Fig. 7 pseudo-code releases it.

001 sec. 3.1 (after Fig. 7) and 002 p. 477: obstacle avoidance learns only when an obstacle is near (states 1-3),
search target only when the candle is near (states 1-3); in state 0 the lower layers drive: wander alone in the
single-behaviour experiments (secs. 4.4-4.6, `lower_layers: wander`), the full hierarchy in sec. 4.7.  Seeded short
runs of the experiment files themselves (the quick profile, fewer and shorter trials).
"""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest
from pydantic import ValidationError

from legbots_cli.config.experiment import load_experiment
from legbots_cli.contracts import UnitContext
from legbots_cli.execution.units import expand_units
from legbots_cli.tasks import q_navigation as qn
from legbots_cli.tasks.params.nxt import QNavigationParams

EXPERIMENTS = ("qlearning_fixed_alpha", "table2_learning_rate", "qlearning_search_target", "qlearning_navigation")
STATE_COLUMN = {"avoid": "state_avoid", "seek": "state_search"}


SINGLE = ("qlearning_fixed_alpha", "table2_learning_rate", "qlearning_search_target")  # secs. 4.4-4.6


def _learning_units(name: str, extra: tuple[str, ...] = ()):
    exp = load_experiment(f"experiments/{name}.yaml", "quick", overrides=["n_trials=2", "timeout_s=12", *extra])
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


def _state_of_learner(unit, st: pd.DataFrame) -> pd.Series:
    (layer,) = qn.learned_layers(unit.params)
    return st[STATE_COLUMN[layer]]


@pytest.mark.parametrize("name", SINGLE)
def test_single_behaviour_experiments_have_only_wander_below(name: str) -> None:
    """Secs. 4.4-4.6: in state 0 only wander drives; nothing but the learner and wander ever drives; the trial ends
    at the experiment's own finish (never at the candle for the goal-line obstacle task)."""
    exp, units = _learning_units(name)
    assert all(u.params.lower_layers == "wander" for u in expand_units(exp))  # type: ignore[attr-defined]
    for unit in units[:1]:
        out = qn.run(unit, UnitContext(rng=np.random.default_rng(unit.seed)))
        st, eps = out.tables["steps"], out.tables["episodes"]
        (layer,) = qn.learned_layers(unit.params)  # type: ignore[arg-type]
        in0 = _state_of_learner(unit, st) == 0
        assert in0.any() and (~in0).any(), "the run never left (or never entered) state 0: vacuous"
        assert (st.loc[in0, "behavior"] == "wander").all(), f"{name}: something but wander drove in state 0"
        assert set(st["behavior"]) <= {layer, "wander"}, f"{name}: a fixed layer drove: {set(st['behavior'])}"
        allowed = {"goal_line"} if unit.params.goal == "line" else {"candle"}  # type: ignore[attr-defined]
        assert set(eps["finish"]) <= allowed | {"timeout", "stalled"}


def test_hierarchy_below_keeps_the_fixed_layers() -> None:
    """Sec. 4.7 mode on the same seeded obstacle run: the fixed stop / search target drive in state 0 (so the
    check above can fail), and the learner still never chooses an action there."""
    _, units = _learning_units("qlearning_fixed_alpha", ("lower_layers=hierarchy",))
    unit = units[0]
    out = qn.run(unit, UnitContext(rng=np.random.default_rng(unit.seed)))
    st, lr = out.tables["steps"], out.tables["learning"]
    in0 = _state_of_learner(unit, st) == 0
    assert set(st.loc[in0, "behavior"]) - {"wander"}, "hierarchy mode: only wander drove in state 0"
    assert not ((lr["action"] >= 0) & (lr["state"] == 0)).any()
    nav = expand_units(load_experiment("experiments/qlearning_navigation.yaml", "quick"))
    assert all(u.params.lower_layers == "hierarchy" for u in nav)  # type: ignore[attr-defined]


@pytest.mark.parametrize("learn", ["none", "both"])
def test_wander_below_needs_exactly_one_learner(learn: str) -> None:
    with pytest.raises(ValidationError, match="single-behaviour"):
        QNavigationParams(learn=learn, lower_layers="wander")
