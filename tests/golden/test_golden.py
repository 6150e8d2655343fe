"""Golden result sets: rerun each tests/golden/<case>/experiment.yaml and check it against its committed tables by the
case's golden.yaml (legbots_cli/results/golden.py; the design: tests/golden/README.md).

Three tests per design: the plain rerun passes; a rerun under a last-digit perturbation of the physics (the stand-in
for another CPU) passes; deliberate regressions (a changed reward scale, a changed gait, a changed sensor range) fail.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from legbots_cli.execution.runner import run_experiment
from legbots_cli.results.golden import check_golden, load_spec, untestable_shift_checks
from legbots_cli.results.run import RunData
from legbots_cli.sim.perturbation import ENV_VAR

HERE = Path(__file__).resolve().parent
CASES = sorted(p.name for p in HERE.iterdir() if (p / "golden.yaml").is_file() and (p / "expected").is_dir())
PERTURBATION_M = "1e-9"  # every placed body shifted 1 nm in x and y: a last-digit change, m

# (case, --set overrides, what the regression is): each must fail its golden check
REGRESSIONS = [
    ("gait_small", ["reward_scales.forward_m=0.06"], "reward scale: full 'forward' at 6 cm instead of 3 cm"),
    ("walk_small", ["step_length_m=0.06"], "gait: stroke 6 cm instead of Table 5.1's 8 cm"),
    ("table1_small", ["us_near_cm=15"], "sensor range: the ultrasonic 'near' releaser at 15 cm instead of 25 cm"),
]


def _case_out(case: str, factory: pytest.TempPathFactory) -> Path:
    """The output folder of a case's unperturbed runs (the plain rerun, then its regression), one per case and test
    process: the regression reuses the gait transitions the plain rerun simulated (a transition is a pure function
    of (s, a) and its cache key, which holds every sim setting and the perturbation but no reward scale:
    gait/cache.py). The plain rerun goes first in collection order, on a cold cache."""
    out = factory.getbasetemp() / f"golden-{case}"
    out.mkdir(exist_ok=True)
    return out


def _together(case: str) -> pytest.MarkDecorator:
    """Runs a case's plain rerun and its regression in one xdist process, so they share `_case_out`."""
    return pytest.mark.xdist_group(f"golden-{case}")


def _rerun(case: str, out: Path, overrides: list[str] | None = None) -> pd.DataFrame:
    run = run_experiment(HERE / case / "experiment.yaml", out, workers=2, overrides=overrides)
    assert run.status == "complete"
    return check_golden(run.path, HERE / case / "expected", load_spec(HERE / case / "golden.yaml"))


def _failures(df: pd.DataFrame) -> str:
    cols = ["table", "metric", "share", "min_share", "shift", "min_effect", "p_holm", "why"]
    return df.loc[~df["ok"], [c for c in cols if c in df]].to_string()


@pytest.mark.parametrize("case", [pytest.param(c, marks=_together(c)) for c in CASES])
def test_golden(case: str, tmp_path_factory: pytest.TempPathFactory) -> None:
    """The rerun agrees with the committed tables by the case's design, and every shift test can fail at this n."""
    df = _rerun(case, _case_out(case, tmp_path_factory))
    assert len(df) > 0
    assert df["ok"].all(), _failures(df)
    assert untestable_shift_checks(df, load_spec(HERE / case / "golden.yaml").alpha) == []


@pytest.mark.parametrize("case", CASES)
def test_golden_survives_a_last_digit_perturbation(case: str, tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """The stand-in for another CPU: a 1 nm shift of every placed body changes the tables, and the check still passes."""
    monkeypatch.setenv(ENV_VAR, PERTURBATION_M)
    run = run_experiment(HERE / case / "experiment.yaml", tmp_path, workers=2)
    assert run.status == "complete"
    assert RunData(run.path).manifest["physics_perturbation_m"] == float(PERTURBATION_M)
    spec = load_spec(HERE / case / "golden.yaml")
    df = check_golden(run.path, HERE / case / "expected", spec)
    assert df["ok"].all(), _failures(df)
    changed = [
        t
        for t in spec.tables
        if not RunData(run.path)
        .table(t)
        .select_dtypes("number")
        .equals(RunData(HERE / case / "expected").table(t).select_dtypes("number"))
    ]
    assert changed, "the perturbation changed nothing: this case does not show that its check survives noise"


@pytest.mark.parametrize(
    ("case", "overrides", "what"),
    [pytest.param(*r, marks=_together(r[0])) for r in REGRESSIONS],
    ids=[r[0] for r in REGRESSIONS],
)
def test_golden_catches_a_regression(
    case: str, overrides: list[str], what: str, tmp_path_factory: pytest.TempPathFactory
) -> None:
    """A deliberate change of mechanism fails the same check that the perturbation passes."""
    df = _rerun(case, _case_out(case, tmp_path_factory), overrides)
    assert not df["ok"].all(), f"{what}: not caught\n{df.to_string()}"


def test_holm_and_hodges_lehmann_known_answers() -> None:
    from legbots_cli.results.golden import hodges_lehmann, signed_rank_p
    from legbots_cli.results.multiplicity import holm

    assert holm([0.01, 0.04, 0.03]) == pytest.approx([0.03, 0.06, 0.06])
    assert hodges_lehmann(np.array([1.0, 2.0, 3.0])) == pytest.approx(2.0)
    p, p_min = signed_rank_p(np.array([1.0] * 10))
    assert p_min == pytest.approx(2 / 1024) and p < 0.01
    assert signed_rank_p(np.zeros(5)) == (1.0, pytest.approx(2 / 32))  # identical tables: nothing moved
