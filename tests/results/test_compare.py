"""`legbots compare`: a run equals itself; a shifted run fails unless the tolerance covers the shift."""

from pathlib import Path

from legbots_cli.execution.runner import run_experiment
from tests.helpers import cli

TOY = Path(__file__).resolve().parents[1] / "fixtures" / "toy.yaml"


def test_compare_self_passes_and_shift_fails(tmp_path: Path) -> None:
    a = run_experiment(TOY, tmp_path, overrides=["n=20"]).path
    b = run_experiment(TOY, tmp_path, overrides=["n=20", "seed=8"]).path
    r = cli("compare", str(a), str(a))
    assert r.code == 0 and "0 failed" in r.out
    r = cli("compare", str(a), str(b))  # other seed: medians differ, zero tolerance fails
    assert r.code == 1 and "FAIL" in r.out
    assert cli("compare", str(a), str(b), "--atol", "5").code == 0
    assert cli("compare", str(a), str(tmp_path / "nope")).code == 2
