"""The gait-physics study's criterion (issue 14): when do two sets of transitions Sim(s, a) agree.

Thesis 003 §5.5, Algorithm 1 line 8. Two simulations of the same (s, a) pairs agree when s' is identical on at least
AGREE_MIN of the pairs and the 99th percentile of |dx - dx_ref| is at most DX_TOL_M. `bench/gait_physics.py`
judges coarser physics settings against a fine reference with it; `gait/table.py` judges a committed transition
table against moves recomputed on this machine with it.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from legbots_cli.gait.feasible import feasible_actions

AGREE_MIN: float = 0.99  # share of pairs whose s' must equal the reference's
DX_TOL_M: float = 0.001  # 99th percentile of |dx - dx_ref| allowed, m
CRITERION: str = f"s_next_agree >= {AGREE_MIN} and dx_err_p99_mm <= {DX_TOL_M * 1e3:g}"
ERROR_COLUMNS: tuple[tuple[str, float, str], ...] = (
    ("dx_m", 1e3, "mm"),
    ("dy_m", 1e3, "mm"),
    ("dz_m", 1e3, "mm"),
    ("tx_rad", 1e3, "mrad"),
    ("ty_rad", 1e3, "mrad"),
    ("tz_rad", 1e3, "mrad"),
)


def sample_pairs(seed: int, n_states: int, per_state: int) -> list[tuple[int, int]]:
    """A fixed, seeded sample of feasible (s, a) pairs: `n_states` start states, `per_state` actions each (sorted)."""
    rng = np.random.default_rng(seed)
    states = [s for s in range(729) if len(feasible_actions(s))]
    pairs = []
    for s in sorted(int(x) for x in rng.choice(states, n_states, replace=False)):
        fa = feasible_actions(s)
        pairs += [(s, int(a)) for a in sorted(rng.choice(fa, min(per_state, len(fa)), replace=False))]
    return pairs


def compare(ref: pd.DataFrame, got: pd.DataFrame) -> dict[str, float]:
    """Agreement of `got` with the reference (same pairs, same order): s' and fall shares, mm / mrad error
    quantiles of the trunk motion."""
    out: dict[str, float] = {
        "s_next_agree": float((ref.s_next.to_numpy() == got.s_next.to_numpy()).mean()),
        "fell_agree": float((ref.fell.to_numpy() == got.fell.to_numpy()).mean()),
        "dx_within_tol": float((np.abs(got.dx_m.to_numpy() - ref.dx_m.to_numpy()) <= DX_TOL_M).mean()),
    }
    for c, scale, unit in ERROR_COLUMNS:
        err = np.abs(got[c].to_numpy() - ref[c].to_numpy()) * scale
        name = c.rsplit("_", 1)[0]
        out[f"{name}_err_mean_{unit}"] = float(err.mean())
        out[f"{name}_err_median_{unit}"] = float(np.median(err))
        out[f"{name}_err_p99_{unit}"] = float(np.quantile(err, 0.99))
        out[f"{name}_err_max_{unit}"] = float(err.max())
    return out


def passes(row: dict[str, float]) -> bool:
    """The study's criterion: s' identical on >= AGREE_MIN of the sample, dx within DX_TOL_M (99th percentile)."""
    return row["s_next_agree"] >= AGREE_MIN and row["dx_err_p99_mm"] <= DX_TOL_M * 1e3
