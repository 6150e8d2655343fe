"""Fit the leg geometry with which the thesis's IK (eqs. 3.14-3.20) reproduces all 54 entries of Table 5.1.

Unknowns (7 free ratios + 1 scale): coxa l0, femur l1, tibia l2, rest-foot reach r, step length s, lifted-foot reach
and height; the stance height H fixes the scale (angles are scale-free). Least squares (scipy.optimize) from many
seeded starts; run `python -m legbots_cli.robots.hexapod.fit_table51` to print the fit and the residual of each entry.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd
import yaml
from scipy.optimize import least_squares

from legbots_cli.robots.hexapod.geometry import Geometry, load_geometry
from legbots_cli.robots.hexapod.kinematics import ik_lengths
from legbots_cli.robots.hexapod.states import STATE_NAMES, leg_state_angles, state_vectors

PAPER_PATH: Path = Path(__file__).resolve().parents[2] / "report" / "paper" / "hexapod.yaml"
FIT_NAMES: tuple[str, ...] = (
    "coxa_m",
    "femur_m",
    "tibia_m",
    "foot_reach_m",
    "step_length_m",
    "lifted_reach_m",
    "lifted_z_m",
)


def table51(path: Path = PAPER_PATH) -> np.ndarray:
    """Table 5.1 as an array (6 legs, 3 states, 3 joints), rad, read from the paper-values file."""
    rows = yaml.safe_load(path.read_text(encoding="utf-8"))["table_5_1"]["rows"]
    out = np.empty((6, 3, 3))
    for leg in range(6):
        for j in range(3):
            out[leg, :, j] = rows[f"theta{leg + 1}{j + 1}"]
    return out


def residuals(geom: Geometry, table: np.ndarray | None = None) -> np.ndarray:
    """IK angles of the three states minus Table 5.1, rad, shape (6, 3, 3)."""
    table = table51() if table is None else table
    return leg_state_angles(geom) - table


def residual_table(geom: Geometry, table: np.ndarray | None = None) -> pd.DataFrame:
    """Tidy rows (joint, leg, joint_index, state, paper_rad, reproduced_rad, residual_rad) of all 54 entries."""
    table = table51() if table is None else table
    got = leg_state_angles(geom)
    rows = []
    for leg in range(6):
        for j in range(3):
            for s in range(3):
                rows.append(
                    {
                        "joint": f"theta{leg + 1}{j + 1}",
                        "leg": leg + 1,
                        "joint_index": j + 1,
                        "state": STATE_NAMES[s],
                        "paper_rad": float(table[leg, s, j]),
                        "reproduced_rad": float(got[leg, s, j]),
                        "residual_rad": float(got[leg, s, j] - table[leg, s, j]),
                    }
                )
    return pd.DataFrame(rows)


@dataclass(frozen=True)
class FitResult:
    """Fitted dimensions (m), the scale assumption and the residuals."""

    values: dict[str, float]
    stance_height_m: float
    max_abs_residual_rad: float
    rms_residual_rad: float
    n_starts: int
    n_converged: int  # starts that reached max |residual| < CONVERGED_RAD
    converged_spread_m: float  # largest deviation of any converged start's dimensions from the best, m


CONVERGED_RAD: float = 1e-4  # a start "reproduces" Table 5.1 at its 4-decimal rounding


def _residual_vector(x: np.ndarray, mount: np.ndarray, h: float, table: np.ndarray) -> np.ndarray:
    l0, l1, l2, reach, step, lreach, lz = x
    with np.errstate(invalid="ignore", divide="ignore"):
        q = ik_lengths(state_vectors(mount, reach, h, step, lreach, lz), np.array((l0, l1, l2)), check=False)
    return np.nan_to_num(q, nan=10.0).ravel() - table.ravel()


def fit(base: Geometry | None = None, n_starts: int = 30, seed: int = 51) -> FitResult:
    """Least-squares fit of the 7 dimensions (stance height held at base's value) to Table 5.1."""
    base = base or load_geometry()
    table = table51()
    h = base.stance.height_m
    rng = np.random.default_rng(seed)
    lo = np.array([0.0, 0.05, 0.05, 0.01, 0.0, 0.0, -3.0]) * h
    hi = np.array([3.0, 3.0, 3.0, 3.0, 3.0, 5.0, 3.0]) * h
    sols = []
    for _ in range(n_starts):
        x0 = rng.uniform(lo, hi)
        sols.append(
            least_squares(
                _residual_vector, x0, bounds=(lo, hi), args=(base.mount_angles_rad, h, table), xtol=1e-14, ftol=1e-14
            )
        )
    best = min(sols, key=lambda s: s.cost)
    good = [s.x for s in sols if np.max(np.abs(s.fun)) < CONVERGED_RAD]
    spread = float(np.max(np.abs(np.array(good) - best.x))) if good else float("nan")
    r = best.fun
    return FitResult(
        values=dict(zip(FIT_NAMES, (float(v) for v in best.x), strict=True)),
        stance_height_m=h,
        max_abs_residual_rad=float(np.max(np.abs(r))),
        rms_residual_rad=float(np.sqrt(np.mean(r**2))),
        n_starts=n_starts,
        n_converged=len(good),
        converged_spread_m=spread,
    )


def main() -> None:
    """Print the fitted dimensions, the committed geometry, and the per-entry residuals."""
    geom = load_geometry()
    res = fit(geom)
    print(f"fit from {res.n_starts} starts, stance height fixed at {res.stance_height_m:.4f} m (scale assumption)")
    print(
        f"max |residual| {res.max_abs_residual_rad:.2e} rad, rms {res.rms_residual_rad:.2e} rad; "
        f"{res.n_converged} starts reproduce the table, all within {res.converged_spread_m:.1e} m of the best"
    )
    committed = {**geom.legs.model_dump(), **geom.stance.model_dump()}
    for k, v in res.values.items():
        print(f"  {k:16s} fitted {v:.6f} m   committed {committed[k]:.4f} m")
    df = residual_table(geom)
    print(f"committed geometry: max |residual| {df.residual_rad.abs().max():.2e} rad over {len(df)} entries")
    print(df.to_string(index=False, float_format=lambda v: f"{v:.5f}"))


if __name__ == "__main__":
    main()
