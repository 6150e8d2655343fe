"""The sea-star physics study's criteria and tolerances (issue 32), fixed before the study ran: pure functions.

Each candidate (dt_s, solver_iterations) is compared with the fine reference on paired episodes (the same episode
seed, so the same start pose and the same first draws, in every setting):

| criterion | statistic | passes when |
|---|---|---|
| hand_arrival | hand controller, 30 paired episodes: exact McNemar p (binomial test on the discordant pairs) | p >= 0.05 |
| hand_time | censored median time to arrival (+inf where not arrived), relative to the reference's | <= 5 % |
| learned_arrival | the fixed learned q-table, 30 paired episodes: exact McNemar p | p >= 0.05 |
| learned_time | its censored median time to arrival, relative (both not reached at the median: equal) | <= 10 % |
| replay_ir_median / _max | IR counts along the replayed command sequence, median / max abs difference | median <= 1 IR noise sd (8); max <= max(3 sd, 3 x the reference's own max under a 1e-9 m perturbation) |
| replay_light_median / _max | the same for the light counts (noise sd 2) | as for the IR, with the light's sd |
| feet_min | the fewest feet on the ground in any episode (hand and learned) | >= min(3, the reference's) |
| feet_mean | the mean feet on the ground at the iterations' ends | within 0.25 feet of the reference's |
| falls | episodes that ended fallen | <= the reference's |
| walk_speed / walk_turn | issue 23's walking criterion (bench/seastar_physics_walk.py): largest per-pair error | <= 5 % of the planned speed / turn rate |

Why these tolerances: 5 % on the hand controller's median time is the issue's; the learned robot's policy is
epsilon-greedy (10 % exploration) and its times spread wider, so 10 %; the readings' medians are held to one noise sd
(a setting may not move a reading more than the sensor's own noise does) and their maxima to what a last-digit change
of the reference itself does (the replay is open loop, so its end drifts in any setting), at least 3 sd; feet 0.25
and no new fall as issue 23. Kept: the coarsest setting (largest dt_s, then fewest iterations) that passes every
criterion; and, named beside it, the coarsest that passes every outcome criterion (all but walk_speed / walk_turn,
the one kinematic number the issue says not to judge by alone).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from scipy.stats import binomtest

from legbots_cli.results.censored import median_time

ALPHA: float = 0.05  # McNemar's exact test, two-sided
N_PAIRED: int = 30  # paired episodes per controller and setting
HAND_TIME_TOL: float = 0.05  # relative difference of the censored median time, share
LEARNED_TIME_TOL: float = 0.10  # share
IR_NOISE_SD: float = 8.0  # counts: sim/ir.py IRModel.noise_counts
LIGHT_NOISE_SD: float = 2.0  # counts: sim/sensors.py LightModel.noise (the sea-star's LIGHT_MODEL keeps it)
MAX_SD: float = 3.0  # the readings' max: at least this many noise sd ...
FLOOR_FACTOR: float = 3.0  # ... or this many times the reference's own max under the perturbation
PERTURBATION_M: float = 1e-9  # the reference's last-digit change (sim/perturbation.py; the golden tests' value), m
MIN_FEET: int = 3
MEAN_FEET_TOL: float = 0.25  # feet
WALK_TOL: float = 0.05  # share of the planned speed / turn rate (issue 23)
KINEMATIC: frozenset[str] = frozenset({"walk_speed", "walk_turn"})


@dataclass(frozen=True)
class Criterion:
    """One criterion of the study: its name, what it measures and its tolerance as text."""

    name: str
    statistic: str
    tolerance: str


CRITERIA: tuple[Criterion, ...] = (
    Criterion("hand_arrival", "exact McNemar p, hand controller arrivals", f"p >= {ALPHA}"),
    Criterion("hand_time", "censored median time to arrival, relative difference", f"<= {HAND_TIME_TOL}"),
    Criterion("learned_arrival", "exact McNemar p, fixed learned q-table arrivals", f"p >= {ALPHA}"),
    Criterion("learned_time", "censored median time to arrival, relative difference", f"<= {LEARNED_TIME_TOL}"),
    Criterion("replay_ir_median", "median |IR difference| along the replay, counts", f"<= {IR_NOISE_SD}"),
    Criterion(
        "replay_ir_max", "max |IR difference| along the replay, counts", f"<= max({MAX_SD} sd, {FLOOR_FACTOR} x floor)"
    ),
    Criterion("replay_light_median", "median |light difference| along the replay, counts", f"<= {LIGHT_NOISE_SD}"),
    Criterion(
        "replay_light_max",
        "max |light difference| along the replay, counts",
        f"<= max({MAX_SD} sd, {FLOOR_FACTOR} x floor)",
    ),
    Criterion("feet_min", "fewest feet on the ground in any episode", f">= min({MIN_FEET}, reference)"),
    Criterion("feet_mean", "mean feet on the ground at iteration ends, abs difference", f"<= {MEAN_FEET_TOL}"),
    Criterion("falls", "episodes ended fallen", "<= reference"),
    Criterion("walk_speed", "issue 23: largest per-pair speed error, share of planned", f"<= {WALK_TOL}"),
    Criterion("walk_turn", "issue 23: largest per-pair turn-rate error, share of planned", f"<= {WALK_TOL}"),
)


def mcnemar_exact(a: Sequence[bool], b: Sequence[bool]) -> float:
    """Two-sided exact McNemar p of paired outcomes: the binomial test of one kind of discordant pair among all
    discordant pairs at 1/2; 1.0 when no pair is discordant."""
    x, y = np.asarray(a, dtype=bool), np.asarray(b, dtype=bool)
    if x.shape != y.shape:
        raise ValueError("paired outcomes need the same length")
    n01, n10 = int((~x & y).sum()), int((x & ~y).sum())
    if n01 + n10 == 0:
        return 1.0
    return float(binomtest(n01, n01 + n10, 0.5).pvalue)


def censored_median(times: Sequence[float], arrived: Sequence[bool]) -> float:
    """The median time to arrival counting an episode that did not arrive as +inf (results.censored)."""
    t = np.where(np.asarray(arrived, dtype=bool), np.asarray(times, dtype=float), math.inf)
    return median_time(t)


def relative_difference(x: float, ref: float) -> float:
    """|x - ref| / ref; 0 when both are +inf (neither reached at the median), +inf when only one is."""
    if math.isinf(x) or math.isinf(ref):
        return 0.0 if math.isinf(x) and math.isinf(ref) else math.inf
    return abs(x - ref) / ref


def reading_differences(a: np.ndarray, b: np.ndarray) -> tuple[float, float]:
    """(max, median) of |a - b| over every sample and sensor of two equally long reading sequences, counts."""
    if a.shape != b.shape:
        raise ValueError(f"reading sequences differ in shape: {a.shape} vs {b.shape}")
    d = np.abs(np.asarray(a, dtype=float) - np.asarray(b, dtype=float))
    return float(d.max()), float(np.median(d))


def max_tolerance(noise_sd: float, floor_max: float) -> float:
    """The readings' max tolerance: MAX_SD noise sd, or FLOOR_FACTOR x the reference's own max (perturbed)."""
    return max(MAX_SD * noise_sd, FLOOR_FACTOR * floor_max)


def coarsest(settings: Sequence[tuple[float, int]]) -> tuple[float, int] | None:
    """The coarsest of the settings: the largest dt_s, then the fewest solver iterations (None for none)."""
    return max(settings, key=lambda s: (s[0], -s[1]), default=None)
