"""A short seeded gait-learning unit in PyBullet: deterministic tables, snapshots as blobs, cache reuse."""

import io
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from legbots_cli.contracts import Unit, UnitContext
from legbots_cli.tasks import gait_learning as G
from tests.helpers import written


def _unit(params: G.Params, seed: int = 5) -> Unit:
    return Unit(
        experiment="t",
        unit_id="u1",
        index=0,
        replicate=0,
        seed=seed,
        condition={"selection": params.selection},
        params=params,
    )


N_ITER = 120  # learning iterations of the shared run: past the 0, 10 and 100 snapshots; each new (s, a) is a move


@pytest.fixture(scope="module")
def outputs(tmp_path_factory):
    cache = tmp_path_factory.mktemp("cache")
    p = G.Params(iterations=N_ITER, selection="egreedy_0.2", rollout_steps=6, control_walks=2)
    a = G.run(_unit(p), UnitContext(rng=np.random.default_rng(5), cache_dir=str(cache)))
    b = G.run(_unit(p), UnitContext(rng=np.random.default_rng(5), cache_dir=str(cache)))
    return a, b, cache


def test_short_run_is_deterministic(outputs) -> None:
    a, b, _ = outputs
    for name in ("learning", "gait_rollout", "episodes"):
        assert a.tables[name].equals(b.tables[name]), name
    assert a.blobs.keys() == b.blobs.keys()
    assert all(a.blobs[k] == b.blobs[k] for k in a.blobs)


def test_tables_and_blobs(outputs) -> None:
    a, _, _ = outputs
    a = written(_unit(G.Params(iterations=N_ITER, selection="egreedy_0.2", rollout_steps=6)), a, G.CONDITION_COLUMNS)
    learn = a.tables["learning"]
    assert len(learn) == N_ITER and learn["iteration"].iloc[-1] == N_ITER
    for col in (
        "experiment",
        "iteration",
        "state",
        "action",
        "reward",
        "next_state",
        "td_change",
        "explored_fraction",
        "unit_id",
        "replicate",
        "seed",
        "selection",
        "fault",
    ):
        assert col in learn.columns
    eps = a.tables["episodes"]
    assert set(eps["gait"]) == {"learned", "tripod", "random"} and (eps["gait"] == "random").sum() == 2
    assert set(eps["fault"]) == {"none"} and "fallen" in eps.columns
    # the random controls are distinct feasible policies walked like the learned one
    rollout = a.tables["gait_rollout"]
    r1, r2 = (rollout[(rollout["gait"] == "random") & (rollout["walk"] == k)]["action"].tolist() for k in (1, 2))
    assert r1 != r2
    assert {"q_0.npy", "q_10.npy", "q_100.npy", f"q_{N_ITER}.npy", f"explored_{N_ITER}.npy"} <= set(a.blobs)
    q = np.load(io.BytesIO(a.blobs[f"q_{N_ITER}.npy"]))
    assert q.shape == (729, 729) and q.dtype == np.float32


def test_second_run_simulates_nothing(outputs) -> None:
    a, _, cache = outputs
    parts = list(Path(cache, "gait_transitions").glob("*/*.parquet"))
    rows = pd.concat([pd.read_parquet(f) for f in parts])
    # the first run wrote one part after learning and one after its walks (the walked pairs the model's summed
    # yaw reads); the second, identical run wrote no new part
    assert len(parts) <= 2
    assert not rows.duplicated(["s", "a"]).any()
    learned = a.tables["learning"][["state", "action"]].drop_duplicates()
    assert len(learned) == a.tables["episodes"]["pairs_simulated"].iloc[0] <= len(rows)


def test_learned_tables_do_not_depend_on_cache_fill_order(outputs, tmp_path: Path) -> None:
    """The pairs the first run simulated, simulated again in reverse order by another simulator into a fresh
    cache: the unit run on that cache learns bit-identical tables (what fills the shared cache does not matter)."""
    from legbots_cli.gait.cache import TransitionCache
    from legbots_cli.gait.transition import TransitionSimulator

    a, _, cache = outputs
    rows = pd.concat([pd.read_parquet(f) for f in Path(cache, "gait_transitions").glob("*/*.parquet")])
    p = G.Params(iterations=N_ITER, selection="egreedy_0.2", rollout_steps=6)
    other = TransitionCache(tmp_path, G.transition_key(p))
    sim = TransitionSimulator(G.sim_settings(p))
    try:
        for s, act in list(zip(rows["s"], rows["a"], strict=True))[::-1]:
            other.get(int(s), int(act), sim)
    finally:
        sim.close()
    other.flush()
    c = G.run(_unit(p), UnitContext(rng=np.random.default_rng(5), cache_dir=str(tmp_path)))
    assert c.tables["learning"].equals(a.tables["learning"])
    assert all(c.blobs[k] == a.blobs[k] for k in a.blobs)


def test_params_validation() -> None:
    with pytest.raises(ValueError):
        G.Params(faults=[7])
    with pytest.raises(ValueError):
        G.Params(selection="greedy")
    assert G._selection(G.Params(selection="egreedy_0.5")) == ("egreedy", 0.5)
    assert G.episodes(G.Params(iterations=42)) == 42


def test_cost_puts_exploring_units_first() -> None:
    """Scheduling estimate only: random explores more pairs than epsilon-greedy 0.1, a whole fill costs most."""
    short = G.cost(G.Params(iterations=3000, selection="egreedy_0.1"))
    assert short < G.cost(G.Params(iterations=3000, selection="random")) < G.cost(G.Params(precompute="all"))


def test_whole_model_unit_measures_learning_against_pi_star(tmp_path: Path, monkeypatch) -> None:
    """With the whole feasible set in the cache (here a synthetic Sim, so no 45927 PyBullet moves), the unit writes
    pi* per reward (table `optimal`, walked as gaits optimal_<reward>) and the learning's checkpoints against pi*."""
    from tests.gait.test_against_optimal import fake

    monkeypatch.setattr(G, "_simulator", lambda settings, faults: fake)
    p = G.Params(iterations=1200, selection="egreedy_0.2", rollout_steps=3, control_walks=1, precompute="all")
    out = G.run(_unit(p), UnitContext(rng=np.random.default_rng(5), cache_dir=str(tmp_path)))
    opt, conv, eps = out.tables["optimal"], out.tables["convergence"], out.tables["episodes"]
    assert sorted(opt["optimal_reward"]) == ["functional", "fuzzy6", "fuzzy_lambda"]
    assert (opt["sweeps"] > 10).all() and (opt["model_cycle_length"] >= 1).all()
    assert conv["iteration"].tolist() == [0, 10, 100, 1000, 1200]
    assert conv["bellman_residual"].iloc[0] > 0 and conv["agree_all"].between(0, 1).all()
    assert conv["last_change_all"].is_monotonic_increasing
    assert eps["gait"].tolist() == ["learned", "tripod", "random", *(f"optimal_{k}" for k in opt["optimal_reward"])]
    assert (eps["model_cycle_length"] >= 1).all() and (eps["cycle_length"] >= 0).all()
    assert eps["last_greedy_change"].iloc[0] == conv["last_change_all"].iloc[-1]
    # the model's yaw summed over the walked moves, as the synthetic Sim gives it
    roll = out.tables["gait_rollout"]
    first = roll[roll["gait"] == "learned"]
    want = sum(fake(int(s), int(a)).tz_rad for s, a in zip(first["state"], first["action"], strict=True))
    assert eps["model_yaw_sum_rad"].iloc[0] == want
