"""The thesis's gait rewards: functional (eq. 5.6), 6-input fuzzy and Lambda fuzzy (eq. 5.7), as Mamdani systems.

Thesis 003 §5.3. Inputs are the trunk motion over one action: displacements dx, dy, dz (m) and tilts
theta_x, theta_y, theta_z (rad). "Moving in x direction is forward movement and is the desired movement and
the other 5 inputs ... are undesired." The membership functions and rules are figures missing from the
text (Figs. 5.4, 5.5, 5.7, 5.8); this module reconstructs them from that sentence (RECONSTRUCTION below):

  dx (m), universe [-2 X, 2 X]:  backward = trap(-2X,-2X,-X,0), zero = tri(-X,0,X), forward = trap(0,X,2X,2X)
  each undesired u (dy, dz in m with scale Y; theta_* in rad with scale T), universe [-2U, 2U]:
                                  small = tri(-U,0,U), large = 1 - small (full at |u| >= U)
  Lambda (eq. 5.7, raw mix of m and rad as printed), universe [0, 2L]:
                                  small = tri(0,0,L),   large = 1 - small
  reward, universe [-1, 1]:       very_bad tri(-1,-1,-.5), bad tri(-1,-.5,0), neutral tri(-.5,0,.5),
                                  good tri(0,.5,1), very_good tri(.5,1,1)
  6-input rules: forward & all five small -> very_good; forward -> good; zero -> neutral;
                 backward -> very_bad; each undesired large -> bad (9 rules)
  Lambda rules:  forward & Lambda small -> very_good; forward -> good; zero -> neutral;
                 backward -> very_bad; Lambda large -> bad (5 rules: "the rules are decreased")
Inputs beyond a universe are clipped to it (scikit-fuzzy's clip_to_bounds).
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np
from pydantic import BaseModel, ConfigDict, Field

from legbots_cli.fuzzy.compiled import CompiledFis, evaluate_one, evaluate_one_norm
from legbots_cli.fuzzy.spec import FisSpec, FuzzyVar, Rule

REWARDS: tuple[str, ...] = ("functional", "fuzzy6", "fuzzy_lambda")
UNDESIRED: tuple[str, ...] = ("dy", "dz", "tx", "ty", "tz")
INPUTS: tuple[str, ...] = ("dx",) + UNDESIRED
N_UNIVERSE: int = 101  # points per discretised universe (scikit-fuzzy and the vectorised evaluator share it)


class RewardScales(BaseModel):
    """Where the reconstructed memberships saturate (full 'forward' / full 'large')."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    forward_m: float = Field(0.03, gt=0)  # dx of full 'forward': about one stride of the hexapod's stance legs
    drift_m: float = Field(0.02, gt=0)  # |dy|, |dz| of full 'large': a clear sideways / vertical lurch
    tilt_rad: float = Field(0.15, gt=0)  # |theta| of full 'large': ~8.6 deg, a clear wobble
    lambda_full: float = Field(0.15, gt=0)  # Lambda of full 'large' (eq. 5.7 mixes m and rad as printed)
    functional_floor: float = Field(1e-3, gt=0)  # added in quadrature to eq. 5.6's denominator (no 1/0)


def functional_reward(dx, dy, dz, tx, ty, tz, floor: float = 1e-3):
    """Eq. (5.6): R = forward / sqrt(translation^2 + tilt^2), forward = dx, translation^2 = dy^2 + dz^2,
    tilt^2 = tx^2 + ty^2 + tz^2; `floor` keeps a motionless move finite."""
    return np.asarray(dx) / np.sqrt(
        np.asarray(dy) ** 2
        + np.asarray(dz) ** 2
        + np.asarray(tx) ** 2
        + np.asarray(ty) ** 2
        + np.asarray(tz) ** 2
        + floor**2
    )


def lambda_of(dy, dz, tx, ty, tz):
    """Eq. (5.7): Lambda = sqrt(dy^2 + dz^2 + tx^2 + ty^2 + tz^2)."""
    return np.sqrt(
        np.asarray(dy) ** 2 + np.asarray(dz) ** 2 + np.asarray(tx) ** 2 + np.asarray(ty) ** 2 + np.asarray(tz) ** 2
    )


def _tri(x: np.ndarray, a: float, b: float, c: float) -> np.ndarray:
    import skfuzzy as fuzz

    return fuzz.trimf(x, [a, b, c])


def _trap(x: np.ndarray, a: float, b: float, c: float, d: float) -> np.ndarray:
    import skfuzzy as fuzz

    return fuzz.trapmf(x, [a, b, c, d])


def _dx_var(s: RewardScales) -> FuzzyVar:
    X = s.forward_m
    u = np.linspace(-2 * X, 2 * X, N_UNIVERSE)
    return FuzzyVar(
        "dx",
        u,
        {
            "backward": _trap(u, -2 * X, -2 * X, -X, 0.0),
            "zero": _tri(u, -X, 0.0, X),
            "forward": _trap(u, 0.0, X, 2 * X, 2 * X),
        },
    )


def _undesired_var(name: str, U: float) -> FuzzyVar:
    u = np.linspace(-2 * U, 2 * U, N_UNIVERSE)
    small = _tri(u, -U, 0.0, U)
    return FuzzyVar(name, u, {"small": small, "large": 1.0 - small})


def _reward_var() -> FuzzyVar:
    u = np.linspace(-1.0, 1.0, N_UNIVERSE)
    return FuzzyVar(
        "reward",
        u,
        {
            "very_bad": _tri(u, -1.0, -1.0, -0.5),
            "bad": _tri(u, -1.0, -0.5, 0.0),
            "neutral": _tri(u, -0.5, 0.0, 0.5),
            "good": _tri(u, 0.0, 0.5, 1.0),
            "very_good": _tri(u, 0.5, 1.0, 1.0),
        },
    )


_DX_RULES = (
    Rule((("dx", "forward"),), "good"),
    Rule((("dx", "zero"),), "neutral"),
    Rule((("dx", "backward"),), "very_bad"),
)


def fuzzy6_spec(s: RewardScales = RewardScales()) -> FisSpec:
    """The 6-input fuzzy reward of §5.3 (Figs. 5.4-5.5, reconstructed)."""
    scale = {"dy": s.drift_m, "dz": s.drift_m, "tx": s.tilt_rad, "ty": s.tilt_rad, "tz": s.tilt_rad}
    inputs = (_dx_var(s),) + tuple(_undesired_var(n, scale[n]) for n in UNDESIRED)
    rules = (
        (Rule((("dx", "forward"),) + tuple((n, "small") for n in UNDESIRED), "very_good"),)
        + _DX_RULES
        + tuple(Rule(((n, "large"),), "bad") for n in UNDESIRED)
    )
    return FisSpec("fuzzy6", inputs, _reward_var(), rules)


def lambda_spec(s: RewardScales = RewardScales()) -> FisSpec:
    """The Lambda fuzzy reward of eq. (5.7) (Figs. 5.7-5.8, reconstructed): inputs dx and Lambda."""
    L = s.lambda_full
    u = np.linspace(0.0, 2 * L, N_UNIVERSE)
    small = _tri(u, 0.0, 0.0, L)
    lam = FuzzyVar("lam", u, {"small": small, "large": 1.0 - small})
    rules = (
        (Rule((("dx", "forward"), ("lam", "small")), "very_good"),) + _DX_RULES + (Rule((("lam", "large"),), "bad"),)
    )
    return FisSpec("fuzzy_lambda", (_dx_var(s), lam), _reward_var(), rules)


@lru_cache(maxsize=16)
def _evaluators(s: RewardScales) -> tuple[CompiledFis, CompiledFis]:
    return CompiledFis(fuzzy6_spec(s)), CompiledFis(lambda_spec(s))


_DEFAULT_SCALES = RewardScales()
_last: list = [None, (), ()]  # [scales of the last call (by identity), its fuzzy6 tables, its Lambda tables]


def reward_one(
    kind: str, dx: float, dy: float, dz: float, tx: float, ty: float, tz: float, scales: RewardScales = _DEFAULT_SCALES
) -> float:
    """Reward of the given kind (one of REWARDS) for one move (Python floats): one compiled call, the tables built
    once per scales. Equal to `float(reward(kind, ...))` bit for bit; this is what the learning calls."""
    if scales is not _last[0]:
        f6, fl = _evaluators(scales)
        _last[:] = [scales, f6.tables, fl.tables]
    if kind == "fuzzy_lambda":
        F, I, W = _last[2]  # noqa: E741
        return evaluate_one_norm(dx, dy, dz, tx, ty, tz, F, I, W)  # (dx, Lambda of eq. 5.7)
    if kind == "fuzzy6":
        F, I, W = _last[1]  # noqa: E741
        return evaluate_one(dx, dy, dz, tx, ty, tz, F, I, W)
    if kind == "functional":
        return float(functional_reward(dx, dy, dz, tx, ty, tz, scales.functional_floor))
    raise ValueError(f"unknown reward {kind!r}; one of {REWARDS}")


def reward(kind: str, dx, dy, dz, tx, ty, tz, scales: RewardScales = RewardScales()) -> np.ndarray:
    """Reward of the given kind (one of REWARDS) for arrays of the six trunk-motion inputs (vectorised)."""
    if kind == "functional":
        return functional_reward(dx, dy, dz, tx, ty, tz, scales.functional_floor)
    f6, fl = _evaluators(scales)
    if kind == "fuzzy6":
        return f6(dx=dx, dy=dy, dz=dz, tx=tx, ty=ty, tz=tz)
    if kind == "fuzzy_lambda":
        return fl(dx=dx, lam=lambda_of(dy, dz, tx, ty, tz))
    raise ValueError(f"unknown reward {kind!r}; one of {REWARDS}")
