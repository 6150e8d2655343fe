"""The gait learning loop (Algorithm 1) with a fake Sim: feasible actions only, eq. (5.12), snapshots, determinism."""

import numpy as np

from legbots_cli.gait.cache import Transition
from legbots_cli.gait.feasible import feasible_mask
from legbots_cli.gait.learning_loop import LoopSettings, greedy_policy, run_learning
from legbots_cli.gait.states import decode


def fake_sim(s: int, a: int) -> Transition:
    """Forward motion when more legs go front -> back; the next state is the action."""
    ds, da = decode(s), decode(a)
    pushes = sum(1 for x, y in zip(ds, da, strict=True) if (x, y) == (1, 2))
    return Transition(0.01 * pushes, 0.001, 0.0, 0.0, 0.0, 0.01, a, False)


def _run(selection: str, n: int = 1200, seed: int = 3):
    st = LoopSettings(iterations=n, selection=selection, reward="fuzzy_lambda", alpha=0.5, gamma=0.8, epsilon=0.2)
    return run_learning(st, fake_sim, np.random.default_rng(seed))


def test_only_feasible_actions_and_chain() -> None:
    res = _run("random")
    mask = feasible_mask()
    log = res.log
    assert log["s"].iloc[0] == 0  # s0 = 000000
    assert mask[log["s"], log["a"]].all()
    assert (log["s"].iloc[1:].to_numpy() == log["s_next"].iloc[:-1].to_numpy()).all()
    assert log["explored_fraction"].is_monotonic_increasing


def test_snapshots_and_td_change() -> None:
    res = _run("egreedy")
    assert set(res.snapshots) == {0, 10, 100, 1000, 1200}
    assert not res.snapshots[0].any()
    assert res.explored[1200].sum() == res.learner.n_explored
    q_from_td = np.zeros((729, 729))
    for r in res.log.itertuples():
        q_from_td[r.s, r.a] += r.td_change
    np.testing.assert_allclose(q_from_td, res.learner.q, atol=1e-12)


def test_deterministic_given_seed_and_all_policies_run() -> None:
    for sel in ("random", "egreedy", "softmax", "ucb"):
        a, b = _run(sel, 300, seed=11), _run(sel, 300, seed=11)
        assert a.log.equals(b.log)
    assert not _run("random", 300, seed=11).log.equals(_run("random", 300, seed=12).log)


def test_greedy_policy_is_feasible_argmax() -> None:
    res = _run("egreedy")
    pi = greedy_policy(res.learner.q, np.random.default_rng(0))
    mask = feasible_mask()
    assert mask[np.arange(729), pi].all()
    q = np.where(mask, res.learner.q, -np.inf)
    assert np.allclose(q[np.arange(729), pi], q.max(axis=1))
