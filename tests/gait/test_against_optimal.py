"""Learning against the exact optimum on the real 729-state feasible structure with a synthetic transition model
(no physics): the checkpoint measures at Q = 0 and at Q = Q*, and the greedy-change record of the learning loop."""

import numpy as np

from legbots_cli.fuzzy.rewards import RewardScales, reward_one
from legbots_cli.gait.against_optimal import Recorder, checkpoints, compute_optima, model_cycle
from legbots_cli.gait.cache import Transition
from legbots_cli.gait.feasible import feasible_mask
from legbots_cli.gait.learning_loop import LoopSettings, run_learning
from legbots_cli.learning.q_learning import QLearner


def fake(s: int, a: int) -> Transition:
    """A deterministic stand-in for Sim(s, a): forward motion that depends on the action, some yaw; s' = a."""
    return Transition(0.01 * (a % 7) / 7, 0.001 * (s % 5), 0.0, 0.0, 0.0, 0.01 * ((s + a) % 3 - 1), a, False)


def test_recorder_at_zero_and_at_the_optimum() -> None:
    opt = compute_optima(fake, 0.8, RewardScales(), kinds=("fuzzy_lambda",))
    m, o = opt.models["fuzzy_lambda"], opt.optima["fuzzy_lambda"]
    assert m.reward[0, 0] == reward_one(
        "fuzzy_lambda",
        *[getattr(fake(0, int(m.actions[0, 0])), c) for c in ("dx_m", "dy_m", "dz_m", "tx_rad", "ty_rad", "tz_rad")],
    )
    rec = Recorder(m, o, 0.8, opt.paths["fuzzy_lambda"])
    zero = np.zeros((729, 729))
    rec(0, zero, np.zeros(729, dtype=np.int64))
    q_star = np.full((729, 729), -99.0)  # infeasible entries must not count
    np.put_along_axis(q_star, m.actions, o.q, axis=1)
    rec(1, q_star, np.zeros(729, dtype=np.int64))
    r0, r1 = rec.frame().to_dict("records")
    assert abs(r0["bellman_residual"] - np.abs(m.reward).max()) < 1e-12  # |0 - (R + 0.8 * 0)|
    assert abs(r0["q_error_max"] - np.abs(o.q).max()) < 1e-12
    assert r0["agree_all"] < 1.0  # at Q = 0 every action is greedy
    assert r1["bellman_residual"] < 1e-9 and r1["q_error_max"] == 0.0
    assert r1["agree_all"] == 1.0 and r1["agree_pi_path"] == 1.0
    # s' = a: pi* path from s0 enters a cycle; the policy's own model cycle agrees with it
    pol = opt.policies["fuzzy_lambda"]
    assert model_cycle(m, lambda s: int(pol[s])) == opt.cycles["fuzzy_lambda"]


def test_greedy_change_record_replays() -> None:
    st = LoopSettings(iterations=400, selection="random", reward="fuzzy_lambda", alpha=0.5, gamma=0.8)
    seen = []
    res = run_learning(
        st,
        fake,
        np.random.default_rng(3),
        checkpoints=frozenset({100, 400}),
        on_checkpoint=lambda i, q, lc: seen.append((i, int(lc.max()))),
    )
    assert [i for i, _ in seen] == [0, 100, 400]
    # replay the log: the greedy action (ties to the lowest index) after every update
    mask = feasible_mask()
    idx = [np.flatnonzero(r) for r in mask]
    lr = QLearner(729, 729, alpha=0.5, gamma=0.8, mask=mask)
    greedy = np.array([r[0] for r in idx])
    last = np.zeros(729, dtype=np.int64)
    for row in res.log.itertuples():
        lr.update(row.state, row.action, row.reward, row.next_state)
        g = idx[row.state][int(np.argmax(lr.q[row.state, idx[row.state]]))]
        if g != greedy[row.state]:
            greedy[row.state], last[row.state] = g, row.iteration
    assert np.array_equal(last, res.last_change) and res.last_change.max() > 0
    assert seen[-1][1] == int(res.last_change.max())


def test_checkpoints() -> None:
    assert sorted(checkpoints(12000, 5000)) == [10, 100, 1000, 5000, 10000, 12000]
    assert sorted(checkpoints(60, 5000)) == [10, 60]
