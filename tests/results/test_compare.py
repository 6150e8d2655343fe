"""`legbots compare`: a run equals itself; a shifted run fails unless the tolerance covers the shift."""

from pathlib import Path

from legbots_cli.contracts import ExitStatus
from legbots_cli.execution.runner import run_experiment
from tests.helpers import cli

TOY = Path(__file__).resolve().parents[1] / "fixtures" / "toy.yaml"


def test_compare_self_passes_and_shift_fails(tmp_path: Path) -> None:
    a = run_experiment(TOY, tmp_path, overrides=["n=20"]).path
    b = run_experiment(TOY, tmp_path, overrides=["n=20", "seed=8"]).path
    r = cli("compare", str(a), str(a))
    assert r.code == ExitStatus.OK and "0 failed" in r.out
    r = cli("compare", str(a), str(b), "--atol", "0")  # other seed: medians differ, zero tolerance fails
    assert r.code == ExitStatus.DIFFERENCE and "FAIL" in r.out
    assert cli("compare", str(a), str(b), "--atol", "5").code == ExitStatus.OK
    assert cli("compare", str(a), str(b)).code == ExitStatus.OK  # same distribution: the rank test finds no difference
    c = run_experiment(TOY, tmp_path, overrides=["n=20", "shift=3"]).path
    r = cli("compare", str(a), str(c))  # means shifted by 3 sd: the rank test finds it
    assert r.code == ExitStatus.DIFFERENCE and "FAIL" in r.out
    d = run_experiment(TOY, tmp_path, overrides=["n=20", "mu=[3.0, 4.0]"]).path
    assert cli("compare", str(a), str(d)).code == ExitStatus.DIFFERENCE  # conditions present on one side only fail
    assert cli("compare", str(a), str(tmp_path / "nope")).code == ExitStatus.BAD_INPUT
