"""The multiverse (issue 34): an assumption that flips a finding is what that finding depends on; one that flips
nothing leaves it robust. A toy experiment (tests/fixtures/toytask.py, toyreport.py): fast, no physics."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from legbots_cli.contracts import ExitStatus
from legbots_cli.report.robustness import robustness
from tests.fixtures.toyreport import COUNTED, SHIFTED
from tests.helpers import cli

TOY_MV = """\
name: toy
title: Toy multiverse
task: toy
seed: 7
replicates: 2
grid:
  mu: [0.0, 1.0]
params:
  n: 4
assumptions:
  - name: shift
    parameter: shift
    chosen: 0.0
    alternatives: [-5.0]
    why: a changed mechanism that moves every value
  - name: blob
    parameter: blob_kb
    chosen: 0
    alternatives: [1]
    why: an extra blob drawn after the values; the tables do not depend on it
"""


@pytest.fixture
def toy(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    monkeypatch.setenv("LEGBOTS_REPORTERS", "toy=tests.fixtures.toyreport")
    f = tmp_path / "toy.yaml"
    f.write_text(TOY_MV)
    return f


def _mv(toy: Path, *extra: str):
    root = toy.parent
    return cli("multiverse", str(toy), "--out", str(root / "runs"), "--reports", str(root / "reports"),
               "--workers", "1", "--quiet", *extra)  # fmt: skip


def test_flipping_assumption_is_named_and_unflipped_finding_is_robust(toy: Path) -> None:
    r = _mv(toy)
    assert r.code == ExitStatus.OK, r.err
    data = json.loads((toy.parent / "reports" / "toy" / "multiverse.json").read_text())
    assert [u["id"] for u in data["universes"]] == ["u00", "u01", "u02"]  # chosen, shift=-5, blob=1
    md = (toy.parent / "reports" / "toy" / "multiverse.md").read_text()
    row = {
        ln.split(" | ")[0].lstrip("| "): ln
        for ln in md.splitlines()
        if ln.startswith("| The") or ln.startswith("| Every")
    }
    assert "depends on: shift (held 2 of 3)" in row[SHIFTED]
    assert "held in 3 of 3 universes" in row[COUNTED]
    assert (toy.parent / "reports" / "toy" / "multiverse_curve.png").is_file()
    assert "depends on: shift" in " ".join(r.out.split())  # the printed claim x universe table
    assert all(len(ln) <= 80 for ln in r.out.splitlines()), r.out  # laid out for the terminal (tables.fitted)
    letters = {ln.split()[-1] for ln in r.out.splitlines() if ln.strip()[-3:] in ("HHH", "HCH", "HIH", "HNH")}
    assert "HHH" in letters and letters & {"HCH", "HIH", "HNH"}, r.out  # one letter per universe, u00 to u02
    # common random numbers: the blob universe's values equal the chosen universe's, unit for unit
    import pandas as pd

    runs = toy.parent / "runs"
    run_of = {u["id"]: runs / u["run"] for u in data["universes"]}
    a, b = (pd.read_parquet(run_of[k] / "episodes.parquet") for k in ("u00", "u02"))
    assert (a["value"].to_numpy() == b["value"].to_numpy()).all() and (a["seed"] == b["seed"]).all()
    # resumable: a second call runs nothing (every universe complete at this commit, or resumed) and agrees
    again = _mv(toy)
    assert again.code == ExitStatus.OK, again.err
    assert (
        json.loads((toy.parent / "reports" / "toy" / "multiverse.json").read_text())["universes"] == data["universes"]
    )


def test_report_shows_robustness_beside_each_verdict(toy: Path) -> None:
    from legbots_cli.commands.report import do_report
    from legbots_cli.execution.runner import run_experiment

    root = toy.parent
    chosen = run_experiment(toy, root / "runs").path  # the experiment's own run: reused as the chosen universe
    assert _mv(toy).code == ExitStatus.OK
    data = json.loads((root / "runs" / "multiverse" / "toy" / "multiverse.json").read_text())
    assert data["universes"][0]["run"] == f"toy/{chosen.name}"  # reused, not run again
    do_report([chosen], root / "runs", None, reports_root=root / "reports")
    index = (root / "reports" / "toy" / "index.md").read_text()
    assert "across the multiverse" in index and "depends on: shift (held 2 of 3)" in index
    summary = (root / "reports" / "toy" / "summary.md").read_text()
    assert f"{SHIFTED}: **held** (depends on: shift (held 2 of 3))" in summary
    assert f"{COUNTED}: **held** (held in 3 of 3 universes)" in summary
    assert (root / "reports" / "toy" / "multiverse.md").is_file()  # kept through the report's rebuild


def test_replicates_sets_every_universes_n_and_dry_run_writes_nothing(toy: Path) -> None:
    r = _mv(toy, "--dry-run", "--replicates", "1")
    assert r.code == ExitStatus.OK, r.err
    assert "3 universes at n = 1" in r.err and not (toy.parent / "runs").exists()


def test_alternative_the_params_refuse_is_exit_2_naming_line(toy: Path) -> None:
    toy.write_text(TOY_MV.replace("alternatives: [-5.0]", "alternatives: [-50.0]"))
    r = cli("validate", str(toy))
    assert r.code == ExitStatus.BAD_INPUT
    line = TOY_MV.splitlines().index("    alternatives: [-5.0]") + 1
    assert f"{toy}:{line}: assumptions.0.alternatives.0: not a valid value: shift" in r.err


def test_chosen_must_be_the_experiments_value(toy: Path) -> None:
    toy.write_text(TOY_MV.replace("chosen: 0.0", "chosen: 1.0"))
    r = cli("validate", str(toy))
    assert r.code == ExitStatus.BAD_INPUT and "assumptions.0.chosen: chosen 1.0 is not the experiment's value" in r.err


def test_grid_knob_is_refused(toy: Path) -> None:
    toy.write_text(TOY_MV.replace("parameter: shift", "parameter: mu"))
    r = cli("validate", str(toy))
    assert r.code == ExitStatus.BAD_INPUT and "'mu' is a grid knob" in r.err


def test_robustness_known_answers() -> None:
    changes = {"u00": {}, "u01": {"a": 1}, "u02": {"b": 2}, "u03": {"a": 1, "b": 2}}
    held = {"u00": "held", "u01": "held", "u02": "held", "u03": "held"}
    assert robustness(held, changes, "u00").text() == "held in 4 of 4 universes"
    flip_a = {"u00": "held", "u01": "contradicted", "u02": "held", "u03": "contradicted"}
    assert robustness(flip_a, changes, "u00").text() == "depends on: a (held 2 of 4)"
    power_moves = {"u00": "inconclusive (power 40 %)", "u01": "inconclusive (power 55 %)"}
    assert robustness(power_moves, changes, "u00").text() == "inconclusive in 2 of 2 universes"
    only_both = {"u00": "held", "u01": "held", "u02": "held", "u03": "contradicted"}
    assert robustness(only_both, changes, "u00").text() == "depends on: a, b (held 3 of 4)"


def test_describe_shows_the_block(toy: Path) -> None:
    r = cli("describe", str(toy))
    assert r.code == ExitStatus.OK, r.err
    assert "shift (shift) = 0.0" in r.out and "alternatives: -5.0" in r.out
    assert "a changed mechanism that moves every value" in r.out


def test_effect_reads_the_key_figure() -> None:
    from legbots_cli.report.multiverse import effect

    pair = effect("mean speed: motor schema 0.057 [0.047, 0.060] vs subsumption 0.109 [0.082, 0.129] m/s; p = 9.3e-07")
    assert pair is not None and pair.kind == "pair" and pair.points == ((0.057, 0.047, 0.06), (0.109, 0.082, 0.129))
    assert abs(pair.order - (0.057 - 0.109)) < 1e-12
    one = effect("measured / predicted 1.04 [1.04, 1.06], n = 40")
    assert one is not None and one.kind == "value" and one.points == ((1.04, 1.04, 1.06),)
    open_ = effect("final 23.7 [16.2, not reached] s")
    assert open_ is not None and open_.points[0][0] == 23.7 and open_.points[0][2] != open_.points[0][2]  # NaN
    p = effect("home1 not reached vs 24 s, p = 0.998")
    assert p is not None and p.kind == "p" and p.points[0][0] == 0.998
    assert effect("45927 pairs") is None


def test_full_factorial_and_its_limit(toy: Path) -> None:
    r = _mv(toy, "--full")
    assert r.code == ExitStatus.OK, r.err
    data = json.loads((toy.parent / "reports" / "toy" / "multiverse.json").read_text())
    assert [u["changes"] for u in data["universes"]] == [{}, {"blob": 1}, {"shift": -5.0}, {"blob": 1, "shift": -5.0}]
    assert "depends on: shift (held 2 of 4)" in (toy.parent / "reports" / "toy" / "multiverse.md").read_text()

    from legbots_cli.config.assumptions import MAX_FULL_UNIVERSES, Assumption, universes
    from legbots_cli.config.errors import ConfigError

    axes = [Assumption(parameter=f"p{i}", chosen=0, alternatives=[1, 2, 3], why="x") for i in range(3)]
    assert len(universes(axes, full=True)) == 64 == MAX_FULL_UNIVERSES
    with pytest.raises(ConfigError, match="65|above the limit"):
        universes([*axes, Assumption(parameter="q", chosen=0, alternatives=[1], why="x")], full=True)
    assert len(universes(axes)) == 1 + 9


def test_failed_universe_is_exit_3_and_the_next_call_resumes_it(toy: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    toy.write_text(
        TOY_MV
        + "  - name: fail\n    parameter: fail_replicate\n    chosen: -1\n    alternatives: [0]\n"
        + "    why: a universe whose first replicate fails\n"
    )
    r = _mv(toy)
    assert r.code == ExitStatus.UNIT_FAILED and "u03" in r.err
    manifest = toy.parent / "runs" / "multiverse" / "toy" / "multiverse.json"
    first = {u["id"]: u for u in json.loads(manifest.read_text())["universes"]}
    assert first["u03"]["status"] == "failed" and first["u00"]["status"] == "complete"
    monkeypatch.setenv("TOY_NO_FAIL", "1")
    again = _mv(toy)
    assert again.code == ExitStatus.OK, again.err
    second = {u["id"]: u for u in json.loads(manifest.read_text())["universes"]}
    assert second["u03"]["status"] == "complete" and second["u03"]["run"] == first["u03"]["run"]  # resumed


def test_a_multiverse_at_another_n_is_reported_locally_and_states_its_n(toy: Path) -> None:
    from legbots_cli.commands.report import do_report
    from legbots_cli.execution.runner import run_experiment

    root = toy.parent
    filed = run_experiment(toy, root / "runs").path  # the experiment as filed (n = 2)
    r = _mv(toy, "--replicates", "1")
    assert r.code == ExitStatus.OK, r.err
    assert not (root / "reports" / "toy" / "multiverse.md").exists()  # not beside the as-filed report
    local = list((root / "reports" / "local" / "toy").glob("*/multiverse.md"))
    assert len(local) == 1 and "n = 1 replicate(s) per condition in every universe" in local[0].read_text()
    do_report([filed], root / "runs", None, reports_root=root / "reports")
    summary = (root / "reports" / "toy" / "summary.md").read_text()
    assert f"{SHIFTED}: **held** (at n = 1: " in summary  # the n=2 report names the multiverse's own n
