"""Learning measured against the exact optimum (issue 31): Q* and pi* of each reward on the cached gait model, and at
each checkpoint the learned greedy policy's agreement with pi*, the Bellman residual and max |Q - Q*|."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
import pandas as pd

from legbots_cli.fuzzy.rewards import REWARDS, RewardScales
from legbots_cli.gait.cache import Transition
from legbots_cli.gait.model import gait_model, motion_arrays
from legbots_cli.gait.optimal import Model, Optimum, bellman_residual, greedy_is_optimal, path, slots, value_iteration


@dataclass(frozen=True)
class Optima:
    """Per reward kind: the gait model, its Q*, pi* and the states pi* visits from s0 in the model."""

    models: dict[str, Model]
    optima: dict[str, Optimum]
    policies: dict[str, np.ndarray]
    paths: dict[str, list[int]]
    cycles: dict[str, int]  # length of the cycle pi*'s model path enters
    yaw: np.ndarray  # (729, 63) the model's yaw change of every feasible pair, rad


def compute_optima(
    lookup: Callable[[int, int], Transition], gamma: float, scales: RewardScales, s0: int = 0, kinds=REWARDS
) -> Optima:
    """Value iteration for each reward kind on the transitions `lookup` returns for every feasible pair."""
    motion, s_next, actions = motion_arrays(lookup)
    models, optima, pols, paths, cycles = {}, {}, {}, {}, {}
    for kind in kinds:
        m = gait_model(motion, s_next, actions, kind, scales)
        opt = value_iteration(m, gamma)
        pol = opt.policy(m)
        states, cycle = path(m, pol, s0)
        models[kind], optima[kind], pols[kind], paths[kind], cycles[kind] = m, opt, pol, states, cycle
    return Optima(models, optima, pols, paths, cycles, motion["tz_rad"])


def model_cycle(model: Model, policy: Callable[[int], int], s0: int = 0) -> int:
    """Length of the cycle a deterministic policy's model path from s0 enters."""
    table = np.array([policy(s) for s in range(model.n_states)], dtype=np.int64)
    return path(model, table, s0)[1]


@dataclass
class Recorder:
    """The on_checkpoint of run_learning: one row per checkpoint against pi* of the learner's own reward."""

    model: Model
    optimum: Optimum
    gamma: float
    pi_path: list[int]
    rows: list[dict] = field(default_factory=list)

    def __call__(self, iteration: int, q: np.ndarray, last_change: np.ndarray) -> None:
        ok = greedy_is_optimal(q, self.model, self.optimum)
        on_path = np.asarray(self.pi_path, dtype=np.int64)
        self.rows.append(
            {
                "iteration": iteration,
                "agree_pi_path": float(ok[on_path].mean()),
                "agree_all": float(ok.mean()),
                "bellman_residual": bellman_residual(q, self.model, self.gamma),
                "q_error_max": float(np.abs(slots(q, self.model) - self.optimum.q).max()),
                "last_change_all": int(last_change.max()),
                "last_change_pi_path": int(last_change[on_path].max()),
            }
        )

    def frame(self) -> pd.DataFrame:
        return pd.DataFrame(self.rows)


def checkpoints(iterations: int, every: int, early: tuple[int, ...] = (10, 100, 1000)) -> frozenset[int]:
    """The iterations measured: the early snapshots, every `every` iterations, and the last."""
    return frozenset({*(i for i in early if i <= iterations), *range(every, iterations + 1, every), iterations})
