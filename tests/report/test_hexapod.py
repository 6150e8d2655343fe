"""The hexapod reporter: Table 5.1 beside the thesis with residuals, figures, eq. (1.1) table, honest findings."""

from pathlib import Path

from legbots_cli.execution.runner import run_experiment
from legbots_cli.report.hexapod import build
from legbots_cli.report.verdicts import NOT_TESTABLE
from legbots_cli.results.run import RunData
from tests.helpers import assert_four_verdicts

ROOT = Path(__file__).resolve().parents[2]


def test_report_from_a_tiny_run(tmp_path: Path) -> None:
    outcome = run_experiment(
        ROOT / "experiments" / "hexapod_gaits.yaml",
        tmp_path / "runs",
        profile="quick",
        replicates=1,
        overrides=["period_s=[2.0]", "faults=[none]", "n_cycles=1"],
    )
    run = RunData(outcome.path)
    out = tmp_path / "rep"
    out.mkdir()
    sec = build(run, out)
    md = sec.markdown
    assert "theta62" in md and "0.5236" in md and "residual" in md
    assert "0.33" in md and "1.67" in md and "1.33" in md  # eq. (1.1): text numbers vs printed formula
    for png in (
        "joints_tripod.png",
        "joints_wave.png",
        "gait_diagram_tripod.png",
        "gait_diagram_wave.png",
        "footprints_tripod.png",
        "footprints_wave.png",
    ):
        assert (out / png).is_file() and f"]({png})" in md
    assert str(tmp_path) not in md
    verdicts = {f.claim.split(":")[0][:30]: f.held for f in sec.findings}
    assert sec.findings[0].held is True  # Table 5.1 reproduced
    text_numbers = next(f for f in sec.findings if f.claim.startswith("The text's numbers"))
    # one replicate per condition: no interval of the median, so the speed claims cannot be decided at this n
    assert text_numbers.verdict is not None and text_numbers.verdict.label == NOT_TESTABLE
    assert_four_verdicts(sec)
    assert len(sec.assumptions) >= 8 and verdicts
