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


def test_compare_refuses_runs_of_different_experiments(tmp_path: Path) -> None:
    other = tmp_path / "toy_copy.yaml"
    other.write_text(TOY.read_text().replace("name: toy", "name: toy_copy"))
    a = run_experiment(TOY, tmp_path / "runs").path
    b = run_experiment(other, tmp_path / "runs").path
    r = cli("compare", str(a), str(b))
    assert r.code == ExitStatus.BAD_INPUT and "different experiments" in r.err


def test_compare_states_its_power_floor_and_fits_80_columns(tmp_path: Path) -> None:
    a = run_experiment(TOY, tmp_path, overrides=["n=1"]).path  # 3 replicates x 1 episode: 3 vs 3 per condition
    b = run_experiment(TOY, tmp_path, overrides=["n=1", "seed=8"]).path
    r = cli("compare", str(a), str(b), "--show", "all")
    assert r.code == ExitStatus.OK
    assert "0 passed, 0 failed" in r.out and "not testable at this n" in r.out
    floor = [line for line in r.out.splitlines() if line.startswith("not testable at this n:")]
    assert len(floor) == 1 and "3 vs 3: 0.1" in r.out  # 2 / C(6, 3) = 0.1 >= 0.05
    assert max(len(line) for line in r.out.splitlines()) <= 80
    r = cli("compare", str(a), str(b), "--show", "all", "--alpha", "0.2")  # 0.1 < 0.2: testable now
    assert "not testable" not in r.out


def test_two_sided_floor_is_twice_the_one_sided() -> None:
    from legbots_cli.report.rank_tests import min_p_mann_whitney
    from legbots_cli.results.compare import min_p_two_sided

    assert min_p_two_sided(3, 3) == 2 * min_p_mann_whitney(3, 3) == 0.1
    assert min_p_two_sided(1, 1) == 1.0
