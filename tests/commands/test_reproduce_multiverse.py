"""`reproduce --profile paper` runs the NXT experiments' multiverses (issue 34) and leaves their reports to be rebuilt."""

from __future__ import annotations

from pathlib import Path

import pytest

from legbots_cli.commands import reproduce
from legbots_cli.config.paths import data_dir
from legbots_cli.execution import runner


def test_nxt_multiverses_run_and_their_reports_are_rebuilt(monkeypatch: pytest.MonkeyPatch, tmp_path: Path) -> None:
    ran: list[str] = []
    import legbots_cli.commands.multiverse as mv

    monkeypatch.setattr(mv, "do_multiverse", lambda ask, *a, **k: ran.append(Path(ask.experiment).stem) or tmp_path)
    files = sorted(data_dir("experiments").glob("*.yaml"))
    built = {tmp_path / "table1_coordination" / "r1": Path("a"), tmp_path / "hexapod_gaits" / "r2": Path("b")}
    left = reproduce._multiverses(files, tmp_path, tmp_path, runner.Execution(), built)
    assert "table1_coordination" in ran and "qlearning_navigation" in ran and "target_vs_obstacle" in ran
    assert not any(n.startswith(("seastar", "hexapod", "gait")) for n in ran)  # their own command, a smaller n
    assert list(left) == [tmp_path / "hexapod_gaits" / "r2"]  # the NXT report is built again, with robustness
