"""Table 5.2 of thesis 003: time per reward evaluation, scikit-fuzzy simulation and vectorised evaluator side by side."""

from __future__ import annotations

import time
import warnings

import numpy as np
import pandas as pd

from legbots_cli.fuzzy.rewards import RewardScales, functional_reward, fuzzy6_spec, lambda_of, lambda_spec
from legbots_cli.fuzzy.spec import skfuzzy_evaluate, skfuzzy_simulation
from legbots_cli.fuzzy.vectorised import VectorisedFis

# Thesis Table 5.2 (003_0efb416e21d204ad.txt, §5.3): seconds per 1000 evaluations and ms per evaluation
PAPER_MS_PER_EVAL: dict[str, tuple[float, float]] = {  # (from the "per 1000" column, from the "single" column)
    "functional": (0.043, 0.043),
    "fuzzy6": (1.834, 1.834),
    "fuzzy_lambda": (0.072, 0.72),  # the table's two columns disagree; both readings are kept
}


def _inputs(rng: np.random.Generator, n: int, s: RewardScales) -> dict[str, np.ndarray]:
    """Trunk-motion inputs spread over the reward universes."""
    return {
        "dx": rng.uniform(-2 * s.forward_m, 2 * s.forward_m, n),
        "dy": rng.uniform(-2 * s.drift_m, 2 * s.drift_m, n),
        "dz": rng.uniform(-2 * s.drift_m, 2 * s.drift_m, n),
        "tx": rng.uniform(-2 * s.tilt_rad, 2 * s.tilt_rad, n),
        "ty": rng.uniform(-2 * s.tilt_rad, 2 * s.tilt_rad, n),
        "tz": rng.uniform(-2 * s.tilt_rad, 2 * s.tilt_rad, n),
    }


def _per_eval_s(fn, n: int, repeats: int = 3) -> float:
    """Best of `repeats` timings of fn() (n evaluations each), per evaluation: the least disturbed by other load."""
    best = float("inf")
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best / n


def bench_rewards(n_single: int = 200, n_batch: int = 50_000, seed: int = 0) -> pd.DataFrame:
    """One row per (reward, implementation): ms per evaluation (best of 3), the thesis's two readings, speed-up vs
    scikit-fuzzy (one evaluation per compute(), as the thesis evaluated) for the batched vectorised evaluator."""
    rng = np.random.default_rng(seed)
    s = RewardScales()
    x1 = _inputs(rng, n_single, s)
    xb = _inputs(rng, n_batch, s)
    k6 = ("dx", "dy", "dz", "tx", "ty", "tz")
    lam1 = {"dx": x1["dx"], "lam": lambda_of(*(x1[k] for k in k6[1:]))}
    lamb = {"dx": xb["dx"], "lam": lambda_of(*(xb[k] for k in k6[1:]))}
    rows = []

    def add(reward: str, impl: str, sec: float, batch: int) -> None:
        per1000, single = PAPER_MS_PER_EVAL[reward]
        rows.append(
            {
                "reward": reward,
                "implementation": impl,
                "batch_size": batch,
                "ms_per_eval": sec * 1e3,
                "paper_ms_per_eval_from_per_1000": per1000,
                "paper_ms_per_eval_single": single,
            }
        )

    add(
        "functional",
        "python_scalar",
        _per_eval_s(lambda: [functional_reward(*(float(x1[k][i]) for k in k6)) for i in range(n_single)], n_single),
        1,
    )
    dx, dy, dz, tx, ty, tz = (xb[k] for k in k6)
    add("functional", "numpy_batched", _per_eval_s(lambda: functional_reward(dx, dy, dz, tx, ty, tz), n_batch), n_batch)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", DeprecationWarning)  # scikit-fuzzy 0.5 calls np.maximum with 3 positionals
        for name, spec, ins1, insb in (
            ("fuzzy6", fuzzy6_spec(s), x1, xb),
            ("fuzzy_lambda", lambda_spec(s), lam1, lamb),
        ):
            sim = skfuzzy_simulation(spec)
            names = spec.input_names()
            sk = _per_eval_s(
                lambda sim=sim, spec=spec, ins1=ins1, names=names: [
                    skfuzzy_evaluate(sim, spec, {k: ins1[k][i] for k in names}) for i in range(n_single)
                ],
                n_single,
            )
            add(name, "skfuzzy_ControlSystemSimulation", sk, 1)
            fis = VectorisedFis(spec)
            fis(**{k: insb[k][:100] for k in names})  # warm-up
            vec = _per_eval_s(lambda fis=fis, insb=insb, names=names: fis(**{k: insb[k] for k in names}), n_batch)
            add(name, "vectorised_batched", vec, n_batch)
            rows[-1]["speedup_vs_skfuzzy"] = sk / vec
    return pd.DataFrame(rows)


if __name__ == "__main__":
    pd.set_option("display.width", 200)
    print(bench_rewards().to_string(index=False))
