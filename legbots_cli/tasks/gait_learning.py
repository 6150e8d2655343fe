"""Task `gait_learning`: thesis 003 ch. 5 -- Q-learning of the hexapod's leg sequencing over 729 x 729 (Alg. 1).

One unit = one learning run (selection policy x reward x faults) of `iterations` updates of eq. (5.12) from
s0 = 000000 over the feasible set of §5.2, with transitions Sim(s, a) from PyBullet memoised in the shared
Parquet cache; then the greedy policy (eq. 5.13) and the tripod baseline are walked in one continuous run each.
Tables: `learning` (per iteration, thinned by `log_every`), `gait_rollout` (per walked step), `episodes`
(one summary row per walked gait: learned, tripod, `control_walks` random feasible policies as the control, and
pi* of each reward). When the whole feasible set is simulated up front, the model is known exactly: value iteration
gives Q* and pi* per reward (gait/optimal.py), table `optimal`, and the learning is measured against pi* of its own
reward at checkpoints, table `convergence`. Blobs: `q_<iter>.npy` (float32 Q snapshots), `explored_<iter>.npy`
(bool mask of updated pairs) at the snapshot iterations <= iterations, and `rewards.npy` (memoised R).
"""

from __future__ import annotations

import hashlib
import os
import sys
from collections.abc import Callable
from typing import TYPE_CHECKING, Any

import numpy as np
import pandas as pd

from legbots_cli.console import warn
from legbots_cli.contracts import Unit, UnitContext, UnitOutput, npy_blob
from legbots_cli.gait.against_optimal import Optima, Recorder, checkpoints, compute_optima, model_cycle
from legbots_cli.gait.cache import Transition, TransitionCache, cache_key
from legbots_cli.gait.feasible import feasible_actions, feasible_count
from legbots_cli.gait.learning_loop import LoopSettings, greedy_policy, run_learning
from legbots_cli.gait.rollout import random_feasible_policy, summarise, tripod_policy, walk
from legbots_cli.gait.states import label
from legbots_cli.gait.table import checked, read_table
from legbots_cli.gait.transition import SimSettings, TransitionSimulator
from legbots_cli.tasks.params.hexapod import GaitLearningParams as Params

if TYPE_CHECKING:
    from multiprocessing.pool import Pool

# grid knob -> its column (`reward` is a number; the task writes `fault` itself as none / leg2_limp)
CONDITION_COLUMNS: dict[str, str] = {"reward": "reward_kind", "faults": "fault"}
SECONDS_PER_COST: float = 0.005  # s per unit of cost, an upper bound: execution/timeouts.py
# measured: a pair: paper 0.0024 s on average (the fill included); quick units are mostly fixed cost, under FLOOR_S


def fault_name(faults: list[int] | tuple[int, ...]) -> str:
    """The `fault` column value: 'none', or 'leg2_limp' (several: 'leg2_limp+leg5_limp', as hexapod_walk)."""
    return "+".join(f"leg{leg}_limp" for leg in sorted(faults)) or "none"


def warm_up() -> None:
    """Load (compiling on first use) the fuzzy reward kernels once, before the worker pool forks."""
    from legbots_cli.fuzzy.rewards import reward, reward_one

    for kind in ("fuzzy6", "fuzzy_lambda"):
        reward(kind, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0)
        reward_one(kind, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0)


def _precomputes(params: Params) -> bool:
    """Whether the unit fills the whole feasible set before learning."""
    return params.precompute == "all" or (params.precompute == "auto" and params.iterations >= 20_000)


def episodes(params: Params) -> int:
    """Progress is counted in learning iterations, plus the feasible pairs of an up-front fill."""
    return params.iterations + (feasible_count() if _precomputes(params) else 0)


def cost(params: Params) -> float:
    """Expected relative cost, for scheduling only (the pool starts the longest units first): about the number of
    distinct pairs a unit simulates. An epsilon-greedy learner keeps revisiting its greedy pairs, so it simulates
    fewer (on the quick grid, 3000 iterations: random, softmax, ucb 2900-3000 pairs; epsilon 0.1 / 0.2 / 0.5:
    1500 / 1700 / 2250)."""
    kind, eps = _selection(params)
    share = min(1.0, 0.45 + eps) if kind == "egreedy" else 1.0
    fill = feasible_count() if _precomputes(params) else 0
    return float(fill + params.iterations * share + 2 * params.rollout_steps)  # two walks of rollout_steps moves


def _selection(params: Params) -> tuple[str, float]:
    if params.selection.startswith("egreedy_"):
        return "egreedy", float(params.selection.split("_", 1)[1])
    return params.selection, params.epsilon


def sim_settings(params: Params) -> SimSettings:
    """The transition simulator's settings (all of them enter the transition cache key)."""
    return SimSettings(
        dt_s=params.dt_s,
        solver_iterations=params.solver_iterations,
        settle_s=params.settle_s,
        margin_s=params.margin_s,
        drive=params.drive,
    )


def transition_key(params: Params) -> str:
    """Hash of everything Sim(s, a) depends on besides (s, a): geometry, URDF, sim settings, faults."""
    from legbots_cli.robots.hexapod.geometry import load_geometry
    from legbots_cli.robots.hexapod.urdf import URDF_PATH

    urdf = hashlib.sha256(URDF_PATH.read_bytes()).hexdigest()
    return cache_key(
        geometry=load_geometry().model_dump(), urdf=urdf, settings=sim_settings(params), faults=list(params.faults)
    )


def _fill_helper(cache_dir: str, key: str, settings: SimSettings, faults: tuple[int, ...]) -> int:
    """A helper process of the whole-feasible-set fill: takes chunks no one else has claimed."""
    cache = TransitionCache(cache_dir, key)
    sim = TransitionSimulator(settings, faults)
    try:
        cache.fill_all(feasible_actions, sim)
    finally:
        sim.close()
    return cache.simulated


def die_with_parent(parent: int) -> None:
    """A fill helper's first act: ask the kernel (Linux prctl PR_SET_PDEATHSIG) to SIGKILL it when the process
    that started it dies, so a unit worker killed mid-fill (the OOM killer, its unit timeout) leaves no helper
    behind; if that process is already gone, leave now. Elsewhere a no-op (the helpers end with their fill)."""
    if not sys.platform.startswith("linux"):
        return
    import ctypes
    import signal

    pr_set_pdeathsig = 1  # <linux/prctl.h>
    ctypes.CDLL(None, use_errno=True).prctl(pr_set_pdeathsig, int(signal.SIGKILL), 0, 0, 0)
    if os.getppid() != parent:
        os._exit(1)


def helper_pool(n: int) -> Pool:
    """`n` fill helper processes that die with the process starting them (`die_with_parent`); forked on Linux (no
    imports to pay; a spawned pool would also start a resource tracker that outlives us)."""
    import multiprocessing as mp

    ctx = mp.get_context("fork" if sys.platform.startswith("linux") else "spawn")
    return ctx.Pool(n, initializer=die_with_parent, initargs=(os.getpid(),))


def _whole_grid(
    cache: TransitionCache,
    params: Params,
    settings: SimSettings,
    simulate: Callable[[int, int], Transition],
    ctx: UnitContext,
) -> dict[str, Any]:
    """Make every feasible pair available and say how (the unit's provenance in the manifest): a cache folder
    already filled on this machine; else the committed table of the key (gait/table.py) once a seeded sample
    recomputed here agrees within the gait-physics study's criterion; else (no table, `recompute`, or a sample that
    disagrees: said on stderr) simulated, sharing the fill with other units (`_fill`)."""
    base: dict[str, Any] = {"transition_key": cache.key}
    if cache.filled():  # every part already read (TransitionCache reads the folder)
        ctx.progress(feasible_count())
        return {**base, "transitions": "simulated (cache filled earlier on this machine)"}
    table = None if params.recompute else read_table(cache.key)
    if table is None:
        _fill(cache, params, settings, simulate, ctx.progress, ctx.workers)
        why = "--set recompute=true" if params.recompute else "no committed table for this key"
        return {**base, "transitions": f"simulated ({why})", "simulated_here": cache.simulated}
    check = checked(cache.folder, table, simulate)
    if check.passed:
        cache.absorb(table.frame)
        ctx.progress(feasible_count())
        return {**base, "transitions": "committed table, verified", "table_check": check.record()}
    warn(
        f"gait transition table {cache.key}: this machine's sample of {check.n_pairs} moves disagrees with it "
        f"(s' agree {check.s_next_agree:.3f}, dx p99 {check.dx_err_p99_mm:.2f} mm; {check.criterion}): "
        "simulating the whole grid here instead"
    )
    _fill(cache, params, settings, simulate, ctx.progress, ctx.workers)
    return {**base, "transitions": "simulated (the table's sample disagreed)", "table_check": check.record()}


def _fill(
    cache: TransitionCache,
    params: Params,
    settings: SimSettings,
    simulate,
    progress: Callable[[int], None],
    workers: int,
) -> None:
    """Simulate every feasible pair into the cache, with `workers - 1` helper processes (the runner's UnitContext
    .workers: the one place that decides how many processes a unit may use)."""
    helpers = []
    pool = None
    if workers > 1 and cache.folder is not None:
        pool = helper_pool(workers - 1)
        args = (str(cache.folder.parents[1]), cache.key, settings, tuple(params.faults))
        helpers = [pool.apply_async(_fill_helper, args) for _ in range(workers - 1)]
        pool.close()
    reported = 0

    def on_pairs(n: int) -> None:
        nonlocal reported
        reported += n
        progress(n)

    try:
        cache.fill_all(feasible_actions, simulate, on_pairs=on_pairs)
        for h in helpers:
            h.get()
    except BaseException:  # Ctrl-C / SIGTERM / a failed helper: stop the helpers now
        if pool is not None:
            pool.terminate()
        raise
    finally:
        if pool is not None:
            pool.join()  # every helper reaped before the unit returns
    progress(feasible_count() - reported)  # chunks other processes simulated


_SIMULATORS: dict[tuple[SimSettings, tuple[int, ...]], TransitionSimulator] = {}
os.register_at_fork(after_in_child=_SIMULATORS.clear)  # a forked worker builds its own worlds


def _simulator(settings: SimSettings, faults: tuple[int, ...]) -> TransitionSimulator:
    """This process's simulator for these settings and faults, kept for its next units (a warm pool worker runs
    many): the start states it settled are reused. Sim(s, a) does not depend on what it simulated before (each
    start state is settled from the clean world and restored per move; tests/gait/test_transition.py)."""
    key = (settings, faults)
    if key not in _SIMULATORS:
        _SIMULATORS[key] = TransitionSimulator(settings, faults)
    return _SIMULATORS[key]


def _walk_row(
    steps: pd.DataFrame, lookup: Callable[[int, int], Transition], optima: Optima | None, kind: str, pi
) -> dict:
    """One walk's summary plus the model's view of it: the yaw the reset model predicts for the walked moves,
    summed, and the cycle the policy's model path from s0 enters (-1 without the whole model)."""
    yaw = sum(lookup(int(s), int(a)).tz_rad for s, a in zip(steps["state"], steps["action"], strict=True))
    cycle = model_cycle(optima.models[kind], pi) if optima is not None else -1
    return {**summarise(steps), "model_yaw_sum_rad": float(yaw), "model_cycle_length": cycle}


def _gaits(
    params: Params, policy: np.ndarray, optima: Optima | None, rng: np.random.Generator, replicate: int
) -> list[tuple[str, int, Callable[[int], int]]]:
    """The walked gaits in order: learned, tripod, the random controls (drawn from rng), then pi* per reward --
    walked by the first replicate of a condition only: pi* depends on the model, the reward and gamma, not on the
    learning, and a walk is deterministic, so every replicate would walk the same."""
    gaits: list[tuple[str, int, Callable[[int], int]]] = [
        ("learned", 0, lambda s: int(policy[s])),
        ("tripod", 0, tripod_policy()),
    ]
    gaits += [("random", k + 1, random_feasible_policy(rng)) for k in range(params.control_walks)]
    if optima is not None and replicate == 0:
        gaits += [(f"optimal_{kind}", 0, _table_policy(pol)) for kind, pol in optima.policies.items()]
    return gaits


def _table_policy(table: np.ndarray) -> Callable[[int], int]:
    return lambda s: int(table[s])


def _names(params: Params, gait: str) -> str:
    if gait.startswith("optimal_"):
        return f"optimal policy pi* ({gait.removeprefix('optimal_')} reward, value iteration)"
    return {
        "learned": f"learned gait ({params.selection}, {params.iterations} it.)",
        "tripod": "tripod baseline",
        "random": "random feasible policy (control)",
    }[gait]


def run(unit: Unit[Params], ctx: UnitContext) -> UnitOutput:
    params = unit.params
    kind, eps = _selection(params)
    settings = sim_settings(params)
    cache = TransitionCache(ctx.cache_dir, transition_key(params))

    def simulate(s: int, a: int):
        return _simulator(settings, tuple(params.faults))(s, a)

    def sim(s: int, a: int):
        return cache.get(s, a, simulate)

    loop = LoopSettings(
        iterations=params.iterations,
        selection=kind,
        reward=params.reward,
        alpha=params.alpha,
        gamma=params.gamma,
        epsilon=eps,
        softmax_beta=params.softmax_beta,
        ucb_reward_bound=params.ucb_reward_bound,
        scales=params.reward_scales,
    )
    optima: Optima | None = None
    recorder: Recorder | None = None
    provenance: dict[str, Any] = {}
    try:
        if _precomputes(params):
            provenance = _whole_grid(cache, params, settings, simulate, ctx)
            optima = compute_optima(sim, params.gamma, params.reward_scales)
            recorder = Recorder(
                optima.models[params.reward], optima.optima[params.reward], params.gamma, optima.paths[params.reward]
            )
        res = run_learning(
            loop,
            sim,
            ctx.rng,
            on_progress=ctx.progress,
            checkpoints=checkpoints(params.iterations, params.checkpoint_every) if recorder else frozenset(),
            on_checkpoint=recorder,
        )
    finally:
        cache.flush()

    # the knobs in the form the report reads (whether or not they are grid knobs); the run writer adds the
    # unit's identity columns and its other grid knobs (CONDITION_COLUMNS names the renamed one)
    ids = {"selection": params.selection, "reward_kind": params.reward, "fault": fault_name(params.faults)}
    log = res.log
    if params.log_every > 1:
        keep = (log["iteration"] % params.log_every == 0) | (log["iteration"] == params.iterations)
        log = log[keep].reset_index(drop=True)
    learning = log.assign(**ids)

    policy = greedy_policy(res.learner.q, ctx.rng)
    walks = []
    summaries = []
    # render episodes: 1 the learned gait, 2 the tripod baseline, 3.. the random feasible controls, then pi*
    try:
        for episode, (gait, walk_no, pi) in enumerate(_gaits(params, policy, optima, ctx.rng, unit.replicate), 1):
            steps = walk(
                pi,
                params.rollout_steps,
                settings,
                tuple(params.faults),
                on_step=ctx.on_step,
                episode=episode,
                name=_names(params, gait) + (f" {walk_no}" if walk_no else ""),
                connection=ctx.connection,
            )
            walks.append(steps.assign(gait=gait, walk=walk_no))
            row = _walk_row(steps, sim, optima, params.reward, pi)
            summaries.append({"gait": gait, "walk": walk_no, **row})
    finally:
        cache.flush()
    rollout = pd.concat(walks, ignore_index=True).assign(**ids)
    eps_df = pd.DataFrame(summaries).assign(
        **ids,
        iterations=params.iterations,
        explored_fraction=res.learner.explored_fraction(),
        pairs_simulated=int(np.isfinite(res.rewards).sum()),
        last_greedy_change=int(res.last_change.max()),
    )
    tables = {"learning": learning, "gait_rollout": rollout, "episodes": eps_df}
    if recorder is not None and optima is not None:
        tables["convergence"] = recorder.frame().assign(**ids)
        tables["optimal"] = _optimal_table(optima, params).assign(**ids)

    blobs = {f"q_{it}.npy": npy_blob(q) for it, q in res.snapshots.items()}
    blobs.update({f"explored_{it}.npy": npy_blob(m) for it, m in res.explored.items()})
    blobs["rewards.npy"] = npy_blob(res.rewards.astype(np.float32))
    return UnitOutput(tables=tables, blobs=blobs, provenance=provenance)


def _optimal_table(optima: Optima, params: Params) -> pd.DataFrame:
    """One row per reward kind: value iteration's sweeps, Q* at s0, ties, pi*'s model path and its summed yaw."""
    rows = []
    for k, opt in optima.optima.items():
        m, pol, states = optima.models[k], optima.policies[k], optima.paths[k]
        cyc = optima.cycles[k]
        cycle_states = states[len(states) - cyc :]
        cols = [int(np.flatnonzero(m.actions[s] == pol[s])[0]) for s in cycle_states]
        rows.append(
            {
                "optimal_reward": k,
                "gamma": params.gamma,
                "sweeps": opt.sweeps,
                "v_s0": float(opt.q[0].max()),
                "tied_states": opt.tied_states(),
                "path_states": len(states),
                "model_cycle_length": cyc,
                "cycle": " -> ".join(label(s) for s in cycle_states),
                "cycle_reward_mean": float(np.mean([m.reward[s, j] for s, j in zip(cycle_states, cols, strict=True)])),
                "cycle_model_yaw_rad": float(sum(optima.yaw[s, j] for s, j in zip(cycle_states, cols, strict=True))),
            }
        )
    return pd.DataFrame(rows)
