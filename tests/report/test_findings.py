"""Every report finding on fixtures: one where the paper's claim holds ("held") and one where it does not."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from legbots_cli.report import coordination as C
from legbots_cli.report import gait_learning as G
from legbots_cli.report.qlearning import findings as Q
from legbots_cli.report.qlearning import paper_values as q_paper

QF = q_paper()["findings"]
CF = C.paper_values()["findings"]
GP = G.paper_values()
N = 8  # robots per condition: enough for every test to reach p < 0.05


def _learning(
    improves: bool,
    n: int = N,
    iters: int = 40,
    alpha: float = 0.5,
    behavior: str = "avoid",
    values: tuple[float, float] | None = None,
) -> pd.DataFrame:
    """Rewards `values` (first half, second half) per robot; default: -1 then 2 (improves) or 2 then -1."""
    rows = []
    a, b = values or ((-1.0, 2.0) if improves else (2.0, -1.0))
    for u in range(n):
        r = np.where(np.arange(iters) < iters // 2, a, b - 0.01 * u)
        for i, v in enumerate(r):
            rows.append(
                {
                    "unit_id": f"u{alpha}{u}",
                    "unit_index": u,
                    "iteration": i + 1,
                    "behavior": behavior,
                    "reward": v,
                    "alpha": alpha,
                }
            )
    df = pd.DataFrame(rows)
    df["cumulative_reward"] = df.groupby("unit_id")["reward"].cumsum()
    return df


def _eps(learns: bool, n: int = N, trials: int = 6, alpha: float = 0.5, both_sides: bool = True) -> pd.DataFrame:
    rows = []
    for u in range(n):
        for t in range(1, trials + 1):
            good = (t > 1) if learns else (t == 1)
            rows.append(
                {
                    "unit_id": f"u{alpha}{u}",
                    "unit_index": u,
                    "replicate": u,
                    "trial": t,
                    "alpha": alpha,
                    "learn": "avoid",
                    "success": good,
                    "collisions": 0 if good else 2,
                    "time_s": (20.0 - t - 0.1 * u) if good else np.nan,
                    "control_steps": (200 - 20 * t + u) if learns else (50 + 20 * t + u),
                    "iterations_seek": (100 - 10 * t + u) if learns else (25 + 10 * t + u),
                    "start_x_m": 1.0,
                    "final_x_m": 1.0 + ((-1) ** u if both_sides else 1) * 0.3,
                }
            )
    return pd.DataFrame(rows)


@pytest.mark.parametrize(
    "fn,holds,fails",
    [
        (lambda d: Q.avoid_reward_improves(d, QF), _learning(True), _learning(False)),
        (lambda d: Q.avoid_total_grows(d, QF), _learning(True), _learning(True, values=(-1.0, -0.5))),
        (
            lambda d: Q.search_negative(d, QF),
            _learning(True, behavior="seek", values=(-1.0, -2.0)),
            _learning(True, behavior="seek", values=(4.0, -1.0)),
        ),
    ],
)
def test_learning_curve_findings(fn, holds, fails) -> None:
    assert fn(holds).held is True
    assert fn(fails).held is False


@pytest.mark.parametrize("fn", [lambda e: Q.learns_avoid(e, QF), lambda e: Q.search_faster_later(e, QF)])
def test_trial_findings(fn) -> None:
    assert fn(_eps(True)).held is True
    assert fn(_eps(False)).held is False
    assert fn(_eps(True, n=2, trials=2)).held is None  # 2 robots x 2 trials: no data could pass


def test_robots_differ() -> None:
    assert Q.robots_differ(_eps(True), QF).held is True
    assert Q.robots_differ(_eps(True, both_sides=False), QF).held is False


def _table2(good_alphas: tuple[float, ...], faster_with_alpha: bool) -> tuple[pd.DataFrame, pd.DataFrame]:
    eps, learning = [], []
    for k, a in enumerate((0.25, 0.5, 0.75, 1.0)):
        e = _eps(a in good_alphas, alpha=a)
        shift = (-k if faster_with_alpha else k) * 3.0
        e.loc[e["trial"] == 1, "success"] = True
        e.loc[e["trial"] == 1, "collisions"] = np.where(a in good_alphas, 1, 0)
        e.loc[e["trial"] == 1, "time_s"] = 30.0 + shift + 0.1 * e.loc[e["trial"] == 1, "unit_index"]
        eps.append(e)
        lr = _learning(True, alpha=a)
        lr["reward"] += (k if faster_with_alpha else -k) * 0.5 + 0.01 * lr["unit_index"]
        lr["cumulative_reward"] = lr.groupby("unit_id")["reward"].cumsum()
        learning.append(lr)
    return pd.concat(eps, ignore_index=True), pd.concat(learning, ignore_index=True)


def test_table2_findings() -> None:
    e_ok, l_ok = _table2((0.5, 0.75, 1.0), True)
    e_no, l_no = _table2((0.25, 0.5, 0.75, 1.0), False)
    assert Q.alpha_025_fails(e_ok, QF).held is True and Q.alpha_025_fails(e_no, QF).held is False
    assert Q.higher_alpha_faster(e_ok, QF).held is True and Q.higher_alpha_faster(e_no, QF).held is False
    assert Q.higher_alpha_more_reward(l_ok, QF).held is True and Q.higher_alpha_more_reward(l_no, QF).held is False
    assert Q.table2_after_faster(e_ok, QF).held is True
    e_slow = e_ok.copy()
    e_slow.loc[e_slow["trial"] == e_slow["trial"].max(), "success"] = False
    assert Q.table2_after_faster(e_slow, QF).held is False


def test_navigation_succeeds() -> None:
    e = _eps(True)
    assert Q.navigation_succeeds(e, QF).held is True
    assert Q.navigation_succeeds(_eps(False), QF).held is False


def _coord(ms_faster: bool, n: int = 6, homes: tuple[str, ...] = ("home1", "home2", "home3")) -> pd.DataFrame:
    rows = []
    for _h_i, h in enumerate(homes):
        for c in ("subsumption", "motor_schema"):
            for r in range(n):
                fast = (c == "motor_schema") == ms_faster
                rows.append(
                    {
                        "home": h,
                        "coordinator": c,
                        "replicate": r,
                        "success": True,
                        "time_to_target_s": (10.0 if fast else 30.0) + r + (15 if h == "home2" else 0),
                        "mean_speed_m_s": (0.13 if c == "motor_schema" else 0.22) + 0.001 * r,
                        "mean_abs_turn_rate_rad_s": (0.3 if c == "motor_schema" else 1.1) + 0.01 * r,
                        "target_lost_s": (0.0 + 0.1 * r if c == "motor_schema" else 3.0 + r),
                    }
                )
    return pd.DataFrame(rows)


def test_coordination_findings() -> None:
    homes = ["home1", "home2", "home3"]
    ok, no = _coord(True), _coord(False)
    assert C.finding_motor_schema_faster(ok, CF, homes, True).held is True
    assert C.finding_motor_schema_faster(no, CF, homes, True).held is False
    assert C.finding_motor_schema_faster(_coord(True, n=3), CF, homes, True).held is None  # 3 vs 3
    assert C.finding_home2_slowest(ok, CF, homes).held is True
    drawn = C.finding_home2_slowest(ok, CF, homes, drawn_homes=True)  # issue 30: home2 of a drawn layout is a label
    assert drawn.held is None and "second home its seeded generator drew" in drawn.evidence
    assert (
        C.finding_home2_slowest(
            ok.assign(time_to_target_s=ok["time_to_target_s"] - 30 * (ok["home"] == "home2")), CF, homes
        ).held
        is False
    )
    for key, col in (
        ("subsumption_moves_faster", "mean_speed_m_s"),
        ("subsumption_sharper", "mean_abs_turn_rate_rad_s"),
        ("tvo_motor_schema_slower", "mean_speed_m_s"),
    ):
        assert C.finding_lower(ok, CF, key, col, "x", "u", 2).held is True
        swapped = ok.assign(
            coordinator=ok["coordinator"].map({"subsumption": "motor_schema", "motor_schema": "subsumption"})
        )
        assert C.finding_lower(swapped, CF, key, col, "x", "u", 2).held is False
    assert C.finding_leaves_target(ok, CF).held is True
    swapped = ok.assign(
        coordinator=ok["coordinator"].map({"subsumption": "motor_schema", "motor_schema": "subsumption"})
    )
    assert C.finding_leaves_target(swapped, CF).held is False


def _walks(learned_far: bool, straight: bool, fault: str = "none", n_learned: int = 6) -> pd.DataFrame:
    rows = []
    for k in range(n_learned):
        rows.append(
            {
                "gait": "learned",
                "fault": fault,
                "selection": "egreedy_0.2",
                "replicate": k,
                "walk": 0,
                "distance_x_m": (1.0 if learned_far else 0.1) + 0.01 * k,
                "fallen": False,
                "drift_y_m": 0.05 if straight else 1.5,  # not straight: more sideways than forward
                "heading_change_rad": 0.1,
                "max_tilt_rad": 0.07 if straight else 0.4,
                "speed_x_m_s": 0.01,
            }
        )
    for k in range(20):
        rows.append(
            {
                "gait": "random",
                "fault": fault,
                "selection": "egreedy_0.2",
                "replicate": 0,
                "walk": k + 1,
                "distance_x_m": 0.3 + 0.01 * k,
                "fallen": False,
                "drift_y_m": 0.1,
                "heading_change_rad": 0.5,
                "max_tilt_rad": 0.3,
                "speed_x_m_s": 0.005,
            }
        )
    return pd.DataFrame(rows)


def test_gait_walk_findings() -> None:
    claim = GP["claims"]["learned_walks_x"]
    assert G.finding_walks(_walks(True, True), True, claim).held is True
    assert G.finding_walks(_walks(True, False), True, claim).held is False  # far but more sideways: not mainly +x
    assert G.finding_walks(_walks(False, True), True, claim).held is False  # no farther than random
    ours = GP["ours"]["straight_little_tilt"]
    assert G.finding_straight(_walks(True, True), ours, 60).held is True
    assert G.finding_straight(_walks(True, False), ours, 60).held is False  # drifting and tilted
    fclaim = GP["ours"]["fault_tolerant"]
    assert G.finding_walks(_walks(True, True, "leg2_limp"), False, fclaim).held is True
    assert G.finding_walks(_walks(False, True, "leg2_limp"), False, fclaim).held is False
    assert G.finding_walks(_walks(True, True, "leg2_limp", n_learned=1).iloc[:6], False, fclaim).held is None


def test_gait_epsilon_finding() -> None:
    def last(order: list[float]) -> pd.DataFrame:
        return pd.DataFrame(
            [
                {"selection": f"egreedy_{e}", "fault": "none", "explored_fraction": v + 0.001 * r}
                for e, v in zip((0.1, 0.2, 0.5), order, strict=False)
                for r in range(3)
            ]
        )

    assert G.finding_epsilon_wider(last([0.16, 0.29, 0.68]), GP).held is True
    assert G.finding_epsilon_wider(last([0.68, 0.29, 0.16]), GP).held is False
    one = pd.DataFrame(
        [
            {"selection": f"egreedy_{e}", "fault": "none", "explored_fraction": v}
            for e, v in zip((0.1, 0.2, 0.5), (0.1, 0.2, 0.3), strict=False)
        ]
    )
    assert G.finding_epsilon_wider(one, GP).held is None  # one run per epsilon: smallest p 1/6


def test_gait_lambda_finding() -> None:
    def bench(lam: float) -> pd.DataFrame:
        return pd.DataFrame(
            [
                {"reward": "fuzzy6", "implementation": "skfuzzy_ControlSystemSimulation", "ms_per_eval": 2.0},
                {"reward": "fuzzy_lambda", "implementation": "skfuzzy_ControlSystemSimulation", "ms_per_eval": lam},
            ]
        )

    assert G.finding_lambda_faster(bench(0.8), GP).held is True
    assert G.finding_lambda_faster(bench(1.5), GP).held is False


def test_where_trials_ended_and_what_the_stalled_ones_met() -> None:
    """Known answer: finish counts in goal line / candle / timeout / stalled order; a stalled robot beside the box
    counts as the obstacle, one at the wall as the wall; the last logged step names who drove."""
    eps = pd.DataFrame(
        {
            "unit_id": ["u"] * 5,
            "trial": [1, 2, 3, 4, 5],
            "finish": ["stalled", "candle", "stalled", "timeout", "stalled"],
            "final_x_m": [0.75, 0.7, 0.05, 0.5, 1.45],
            "final_y_m": [0.62, 1.1, 0.7, 0.5, 0.3],
        }
    )
    assert Q.where_ended(eps) == "Where the 5 trials ended: 1 at the candle, 1 timed out, 3 stalled."
    box = {"x_m": 0.75, "y_m": 0.75, "size_x_m": 0.4, "size_y_m": 0.12}
    steps = pd.DataFrame(
        {"unit_id": ["u"] * 4, "trial": [1, 1, 3, 5], "time_s": [0.0, 1.0, 1.0, 1.0]}
        | {"behavior": ["seek", "wander", "wander", "seek"]}
    )
    text = Q.why_search_unfinished(eps, (1.5, 1.5), [box], steps)
    assert "1 ended nearer the obstacle box than a wall and 2 nearer a wall" in text
    assert "driven by wander in 2, seek in 1" in text


def test_fig16_counts_only_the_learners_iterations() -> None:
    """Issue 30: hand-offs (action -1, state 0, certain +2) late in the run would make the curve 'improve'; the
    finding leaves them out, renumbers the learner's iterations and reports the negative shares of the tenths."""
    rows = []
    for u in range(N):
        it = 0
        for i in range(40):
            it += 1
            rows.append({"unit_id": f"u{u}", "unit_index": u, "iteration": it, "behavior": "avoid",
                         "action": i % 3, "reward": -1.0 - 0.01 * u, "alpha": 0.5})  # fmt: skip
            if i >= 20:  # the hand-offs of the lower layers, all +2, in the second half only
                it += 1
                rows.append({"unit_id": f"u{u}", "unit_index": u, "iteration": it, "behavior": "avoid",
                             "action": -1, "reward": 2.0, "alpha": 0.5})  # fmt: skip
    df = pd.DataFrame(rows)
    df["cumulative_reward"] = df.groupby("unit_id")["reward"].cumsum()
    own = Q.learner_rows(df, "avoid")
    assert len(own) == 40 * N and own.groupby("unit_id")["learner_iteration"].max().eq(40).all()
    assert own.groupby("unit_id")["learner_cumulative"].last().lt(0).all()
    assert Q.avoid_reward_improves(df, QF).held is not True
    assert Q.avoid_total_grows(df, QF).held is False  # the learner's own total is negative
    first, last, n = Q.negative_shares(df, "avoid")
    assert n == N and (first == 1.0).all() and (last == 1.0).all()
    assert "negative share" in Q.early_late_md(df, "avoid") and "Hand-offs" in Q.early_late_md(df, "avoid")
