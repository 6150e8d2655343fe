"""Table 5.2 of thesis 003: time per reward evaluation; scikit-fuzzy, the numpy and the compiled evaluators side by side."""

from __future__ import annotations

import time
import warnings
from collections.abc import Callable
from typing import cast

import numpy as np
import pandas as pd

from legbots_cli.fuzzy.compiled import CompiledFis
from legbots_cli.fuzzy.rewards import (
    RewardScales,
    functional_reward,
    fuzzy6_spec,
    lambda_of,
    lambda_spec,
    reward_one,
)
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


def bench_rewards(n_single: int = 200, n_batch: int = 50_000, seed: int = 0, rounds: int = 5) -> pd.DataFrame:
    """One row per (reward, implementation, batch size): ms per evaluation and the speed-up against scikit-fuzzy
    (one evaluation per compute(), as the thesis evaluated). Every implementation is timed in each of `rounds`
    interleaved rounds and its best round kept, so slow moments of a shared machine hit all of them alike.
    Single-evaluation rows call the evaluator once per input: `compiled_single` is `fuzzy.rewards.reward_one`, the
    call the learning makes once per new pair (six Python floats in, one float out; for Lambda it also computes
    eq. 5.7's Lambda, which scikit-fuzzy is given ready), the like-for-like comparison with the thesis's per-call
    figure; batched rows evaluate `n_batch` inputs in one call."""
    rng = np.random.default_rng(seed)
    s = RewardScales()
    x1 = _inputs(rng, n_single, s)
    xb = _inputs(rng, n_batch, s)
    k6 = ("dx", "dy", "dz", "tx", "ty", "tz")
    lam1 = {"dx": x1["dx"], "lam": lambda_of(*(x1[k] for k in k6[1:]))}
    lamb = {"dx": xb["dx"], "lam": lambda_of(*(xb[k] for k in k6[1:]))}
    rows1 = [tuple(float(x1[k][i]) for k in k6) for i in range(n_single)]  # one move's six floats, as learning has
    cases: list[tuple[str, str, int, object]] = [  # (reward, implementation, evaluations per timing, callable)
        (
            "functional",
            "python_scalar",
            n_single,
            lambda: [functional_reward(*(float(x1[k][i]) for k in k6)) for i in range(n_single)],
        ),
        (
            "functional",
            "numpy_batched",
            n_batch,
            lambda: functional_reward(xb["dx"], xb["dy"], xb["dz"], xb["tx"], xb["ty"], xb["tz"]),
        ),
    ]
    for name, spec, ins1, insb in (("fuzzy6", fuzzy6_spec(s), x1, xb), ("fuzzy_lambda", lambda_spec(s), lam1, lamb)):
        sim = skfuzzy_simulation(spec)
        names = spec.input_names()
        vec, comp = VectorisedFis(spec), CompiledFis(spec)
        comp(**{k: insb[k][:10] for k in names})  # compile (or load the compiled kernels) before timing
        reward_one(name, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0)
        vec(**{k: insb[k][:100] for k in names})
        cases += [
            (
                name,
                "skfuzzy_ControlSystemSimulation",
                n_single,
                lambda sim=sim, spec=spec, names=names, ins1=ins1: [
                    skfuzzy_evaluate(sim, spec, {k: ins1[k][i] for k in names}) for i in range(n_single)
                ],
            ),
            (
                name,
                "numpy_vectorised_batched",
                n_batch,
                lambda vec=vec, names=names, insb=insb: vec(**{k: insb[k] for k in names}),
            ),
            (
                name,
                "compiled_batched",
                n_batch,
                lambda comp=comp, names=names, insb=insb: comp(**{k: insb[k] for k in names}),
            ),
            (
                name,
                "compiled_single",
                n_single,
                lambda name=name: [reward_one(name, dx, dy, dz, tx, ty, tz) for dx, dy, dz, tx, ty, tz in rows1],
            ),
        ]
    best = [float("inf")] * len(cases)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", DeprecationWarning)  # scikit-fuzzy 0.5 calls np.maximum with three positionals
        for _ in range(rounds):
            for i, (_, _, n, fn) in enumerate(cases):
                t0 = time.perf_counter()
                cast(Callable[[], object], fn)()  # each case's last item is its timed call
                best[i] = min(best[i], (time.perf_counter() - t0) / n)
    rows = []
    sk = {c[0]: b for c, b in zip(cases, best, strict=True) if c[1].startswith("skfuzzy")}
    for (reward, impl, n, _), sec in zip(cases, best, strict=True):
        per1000, single = PAPER_MS_PER_EVAL[reward]
        batch = n if "batched" in impl else 1
        rows.append(
            {
                "reward": reward,
                "implementation": impl,
                "batch_size": batch,
                "ms_per_eval": sec * 1e3,
                "paper_ms_per_eval_from_per_1000": per1000,
                "paper_ms_per_eval_single": single,
                "speedup_vs_skfuzzy": (sk[reward] / sec)
                if reward in sk and not impl.startswith("skfuzzy")
                else float("nan"),
                "rounds": rounds,
            }
        )
    return pd.DataFrame(rows)


if __name__ == "__main__":
    pd.set_option("display.width", 200)
    print(bench_rewards().to_string(index=False))
