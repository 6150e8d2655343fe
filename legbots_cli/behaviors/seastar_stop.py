"""What arriving at the light is worth (issue 33): stop's terminal value and the discounted-return comparison of
arriving against staying in any band of eqs. (8)-(9) short of arrival (Prihastono et al. 2012, seed 000).

Stop is a behaviour with the highest priority (000, line 23), not the end of the world: once it fires the robot
stands still at the light, and eqs. (8)-(9) would go on paying what they pay at that pose at every further
iteration.  The simulation ends the episode there, so a learner's last transition bootstraps on the value of the
held stop, V_stop = r_stop / (1 - gamma) (`stop_value: held`; `zero`: V = 0, registration 1's termination).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

StopCue = Literal["light", "floor"]
StopValue = Literal["held", "zero"]
Learner = Literal["avoid", "search", "both"]  # OA-FQL on eq. (8), TS-FQL on eq. (9), the monolithic on (8) + (9)

R_TS_BANDS: tuple[float, ...] = (-1.0, 0.0, 1.0)  # eq. (9)'s three bands (d_s < 300, < 800, otherwise)
R_OA_BANDS: tuple[float, ...] = (-1.0, 0.0, 1.0)  # eq. (8)'s three bands (collision, near, clear)


def held_value(r_stop: float, gamma: float) -> float:
    """Discounted value of standing at the light for ever, paid r_stop per iteration: r_stop / (1 - gamma)."""
    return r_stop / (1.0 - gamma)


def terminal_value(r_stop: float, gamma: float, how: StopValue) -> float:
    """The bootstrap of a learner's transition into stop: the held stop's value, or 0 (episode cut)."""
    return held_value(r_stop, gamma) if how == "held" else 0.0


def learner_reward(learner: Learner, r_oa: float, r_ts: float) -> float:
    """The reward a learner is told for an iteration with eq. (8) r_oa and eq. (9) r_ts."""
    return {"avoid": r_oa, "search": r_ts, "both": r_oa + r_ts}[learner]


@dataclass(frozen=True)
class ArrivalWorth:
    """Discounted returns of one learner: arriving now, and staying for ever in each (r_oa, r_ts) band pair that
    the stop cue leaves short of arrival."""

    arrive: float
    stay: dict[tuple[float, float], float]

    @property
    def best_stay(self) -> float:
        """The best band to stay in short of arrival."""
        return max(self.stay.values())


def arrival_worth(learner: Learner, gamma: float, cue: StopCue, how: StopValue) -> ArrivalWorth:
    """Arriving (the arrival iteration pays eq. (9)'s +1 and eq. (8)'s +1, clear of obstacles, then the terminal
    value of the same rewards held) against staying in a band for ever (r / (1 - gamma)).  With the light cue stop
    fires at eq. (9)'s upper threshold, so every band short of arrival has r_ts <= 0; with the floor cue (a 0.3 m
    disc, registration 1) eq. (9)'s +1 band reaches 0.5 m further out than arrival, so it is short of it too."""
    r_arrive = learner_reward(learner, 1.0, 1.0)
    arrive = r_arrive + gamma * terminal_value(r_arrive, gamma, how)
    ts_short = tuple(r for r in R_TS_BANDS if cue == "floor" or r < 1.0)
    stay = {(o, t): held_value(learner_reward(learner, o, t), gamma) for o in R_OA_BANDS for t in ts_short}
    return ArrivalWorth(arrive, stay)
