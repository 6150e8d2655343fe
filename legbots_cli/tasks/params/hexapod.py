"""Parameters of the hexapod tasks (hexapod_walk, gait_learning): pydantic models, no physics imports."""

from __future__ import annotations

import re
from typing import Literal

from pydantic import Field, field_validator

from legbots_cli.contracts import TaskParams
from legbots_cli.fuzzy.rewards import RewardScales

_FAULT = re.compile(r"^leg([1-6])_(locked|limp)$")


def parse_faults(text: str) -> tuple[tuple[int, str], ...]:
    """'none' -> (); 'leg2_limp' or 'leg2_limp+leg5_locked' -> ((2, 'limp'), (5, 'locked'))."""
    if text.strip() in ("", "none"):
        return ()
    out = []
    for part in text.split("+"):
        m = _FAULT.match(part.strip())
        if not m:
            raise ValueError(f"fault {part!r} is not 'none' or leg<1-6>_<locked|limp>")
        out.append((int(m.group(1)), m.group(2)))
    legs = [leg for leg, _ in out]
    if len(set(legs)) != len(legs):
        raise ValueError(f"a leg is named twice in faults {text!r}")
    return tuple(sorted(out))


class HexapodWalkParams(TaskParams):
    """Knobs of one walking episode; defaults are plausible values where the thesis is silent (see the report)."""

    gait: Literal["tripod", "wave"] = "tripod"  # tripod (beta = 1/2) or wave (one leg at a time), thesis sec. 1.3.3
    step_length_m: float = Field(default=0.08, gt=0.0, le=0.12)  # foot stroke relative to the trunk (Table 5.1: 0.08)
    period_s: float = Field(default=2.0, gt=0.1, le=60.0)  # gait cycle time T, s
    n_cycles: int = Field(default=3, ge=1, le=100)  # length of the walk, gait cycles
    swing_height_m: float = Field(default=0.03, ge=0.0, le=0.06)  # h of eq. (3.23); thesis silent
    faults: str = "none"  # 'none' or e.g. 'leg2_limp', 'leg1_locked', 'leg2_limp+leg5_locked'
    settle_s: float = Field(default=0.5, ge=0.0, le=10.0)  # standing time before walking, s
    jitter_xy_m: float = Field(default=0.005, ge=0.0, le=0.1)  # uniform +- start position jitter, m
    jitter_yaw_rad: float = Field(default=0.035, ge=0.0, le=0.5)  # uniform +- start heading jitter, rad
    jitter_q_rad: float = Field(default=0.01, ge=0.0, le=0.1)  # uniform +- jitter of the standing joint angles, rad
    dt_s: float = Field(default=1.0 / 240.0, gt=0.0, le=0.01)  # physics time step, s
    log_period_s: float = Field(default=0.05, gt=0.0, le=10.0)  # thinning of the steps table, s

    @field_validator("faults")
    @classmethod
    def _faults(cls, v: str) -> str:
        parse_faults(v)
        return v


Selection = Literal["random", "egreedy", "egreedy_0.1", "egreedy_0.2", "egreedy_0.5", "softmax", "ucb"]


class GaitLearningParams(TaskParams):
    """Knobs of a gait-learning unit; values the thesis does not give are marked in the experiment YAML."""

    iterations: int = Field(150_000, ge=1)  # Q-learning iterations (one action each), thesis sec. 5.4, iterations
    selection: Selection = "random"  # egreedy_<eps> is shorthand for selection egreedy with that epsilon
    epsilon: float = Field(0.1, ge=0.0, le=1.0)  # exploration probability of egreedy, probability
    softmax_beta: float = Field(5.0, gt=0.0)  # eq. 5.8 greediness beta (1 / temperature), 1/reward units
    # R of eq. 5.9; None: matched to the reward's range (2 for the fuzzy rewards in [-1, 1];
    # gait/learning_loop.ucb_R), reward units
    ucb_reward_bound: float | None = Field(None, gt=0.0)
    reward: Literal["functional", "fuzzy6", "fuzzy_lambda"] = "fuzzy_lambda"  # Algorithm 1 line 9: Lambda FIS
    alpha: float = Field(0.5, gt=0.0, le=1.0)  # Q-learning rate, dimensionless
    gamma: float = Field(0.8, ge=0.0, lt=1.0)  # the thesis's lambda < 1, dimensionless
    faults: list[int] = Field(default_factory=list)  # disabled (limp) legs, 1..6, leg numbers
    reward_scales: RewardScales = RewardScales()  # input scales of the reward FIS (dx, dy, tilts)
    dt_s: float = Field(1.0 / 120.0, gt=0.0, le=0.02)  # physics time step of Sim(s, a), s
    solver_iterations: int = Field(30, ge=1)  # PyBullet constraint-solver iterations per step, solver iterations
    settle_s: float = Field(1.0, gt=0.0)  # settling time of a start state before each move, s
    margin_s: float = Field(0.15, ge=0.0)  # extra time after the slowest joint reaches its target, s
    # how a move is driven (gait/transition.py): cosine joint-space trajectory (thesis swing profile 3.21-3.23);
    # step = all 18 targets at once (the earlier model, for comparison); linear = constant-rate interpolation
    drive: Literal["cosine", "linear", "step"] = "cosine"
    rollout_steps: int = Field(60, ge=1)  # actions per evaluation walk (learned, tripod, random), moves
    control_walks: int = Field(20, ge=0)  # uniformly random feasible policies walked as the learned gait's control,
    #   walks
    # learning measured against pi* (value iteration on the cached model; only when the whole feasible set is
    # simulated up front): every this many iterations, plus 10, 100, 1000 and the last, iterations
    checkpoint_every: int = Field(5000, ge=1)
    log_every: int = Field(1, ge=1)  # keep every n-th iteration in `learning` (and always the last), iterations
    # simulate the whole feasible set up front, shared between parallel units (auto: when iterations >= 20000,
    # where learning visits most pairs anyway) or only the pairs learning visits (lazy)
    precompute: Literal["auto", "all", "lazy"] = "auto"
    # a whole-grid unit simulates every pair (--set recompute=true) instead of using the committed transition table
    # of its key after a sample recomputed here agrees (gait/table.py); how, not what: left out of the unit's
    # identity (model_dump), stated in the invocation and in the manifest's provenance of each unit
    recompute: bool = Field(False, exclude=True)

    @field_validator("faults")
    @classmethod
    def _legs(cls, v: list[int]) -> list[int]:
        if any(not 1 <= x <= 6 for x in v) or len(set(v)) != len(v):
            raise ValueError("faults are distinct leg numbers 1..6")
        return sorted(v)
