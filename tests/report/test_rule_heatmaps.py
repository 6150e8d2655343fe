"""Issue 29 item 7: the sea-star rule heatmaps are readable: row labels >= 8 pt under a row axis title, one colour
scale symmetric about 0 at the largest |q| (nothing saturates), its limit stated."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
import pytest

from legbots_cli.behaviors.seastar import OA_ACTIONS, TS_ACTIONS
from legbots_cli.report import seastar_nav
from legbots_cli.tasks.params.seastar import SeastarNavParams


class _Run:
    """The blob lookup rule_heatmaps uses, over a folder of q-tables."""

    def __init__(self, root: Path) -> None:
        self.root = root

    def blob_path(self, unit_id: str, name: str) -> Path:
        return self.root / unit_id / name


def _tables(root: Path, rng: np.random.Generator) -> pd.DataFrame:
    rows = []
    for coordinator, scale in (("hybrid", 0.04), ("competitive", 0.3)):
        for r in range(3):
            uid = f"{coordinator}{r}"
            (root / uid).mkdir(parents=True)
            np.save(root / uid / "q_final_avoid.npy", rng.normal(0.0, scale, (27, len(OA_ACTIONS))))
            np.save(root / uid / "q_final_search.npy", rng.normal(0.0, scale, (9, len(TS_ACTIONS))))
            rows.append({"unit_id": uid, "coordinator": coordinator, "replicate": r})
    return pd.DataFrame(rows)


def test_rule_heatmaps_are_readable_and_do_not_saturate(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    eps = _tables(tmp_path / "blobs", np.random.default_rng(0))
    figures: dict[str, Any] = {}

    def keep(fig: Any, path: Path, **_: Any) -> str:
        figures[path.name] = fig
        return path.name

    monkeypatch.setattr(seastar_nav, "save_png", keep)
    p = SeastarNavParams()  # the default action sets (OA_ACTIONS, TS_ACTIONS)
    assert [a.name for a in p.oa_actions] == [a.name for a in OA_ACTIONS]
    assert [a.name for a in p.ts_actions] == [a.name for a in TS_ACTIONS]
    names = seastar_nav.rule_heatmaps(_Run(tmp_path / "blobs"), eps, "coordinator", p, tmp_path)
    assert names == ["rules_avoid.png", "rules_search.png"]
    for name, n_rules in (("rules_avoid.png", 27), ("rules_search.png", 9)):
        fig = figures[name]
        panels = [ax for ax in fig.axes if ax.images]
        assert len(panels) == 2  # one per coordinator
        first = panels[0]
        ticks = [t for t in first.get_yticklabels() if t.get_text()]
        assert len(ticks) == n_rules and min(t.get_fontsize() for t in ticks) >= 8.0
        assert first.get_ylabel().startswith("rule: fuzzy set of ")
        shown = np.concatenate([np.asarray(ax.images[0].get_array()).ravel() for ax in panels])
        lo, hi = panels[0].images[0].get_clim()
        assert lo == -hi and hi == pytest.approx(np.abs(shown).max())  # symmetric, at the largest |q|: no cell beyond
        assert all(ax.images[0].get_clim() == (lo, hi) for ax in panels)  # one scale for both panels
        bars = [ax for ax in fig.axes if not ax.images and ax not in panels]
        assert any(f"{hi:.3g}" in ax.get_ylabel() for ax in bars)  # the limit is stated on the colour bar
        inches = fig.get_size_inches()[1] * 72.0 / n_rules  # vertical room per row label, pt
        assert inches >= 8.0
        plt.close(fig)
