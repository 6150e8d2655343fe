"""Convergence study of the sea-star's physics settings (issue 32): time step x solver iterations against a fine
reference, judged on what the sea-star experiments measure, with the cost of each setting.

Settings: the reference (1/480 s, 100 iterations), today's (1/240 s, 50) and coarser candidates (SETTINGS). The
episodes are experiments/seastar_learning.yaml's (paper profile: cluttered arena, home2, static light, stop on the
light, 40 s timeout), run through the task's own functions (`tasks.seastar_nav.reset / step / episode_row / act`)
with only dt_s and solver_iterations changed. Episode i of a controller has the same seed in every setting
(`SeedSequence(ROOT_SEED, spawn_key=(controller, i))`): the same start pose and the same first draws (paired).
Per setting:
- the hand-written ceiling controller (coordinator: hand), N_PAIRED episodes;
- one fixed learned q-table: one hybrid robot trained once for N_TRAIN episodes of the file's robot at today's setting
  (learning on, its own seeds), then frozen (learn: false, the file's epsilon kept) and run N_PAIRED episodes;
- the IR and light readings along a replayed command sequence: the commands the hand controller sent in the
  reference's first episode, sent open loop from the same start with the same noise draws (arrival off: the floor
  cue at a 1 um disc, so every command runs its whole iteration), and the reference replayed under a 1e-9 m
  perturbation (sim/perturbation.py) as the floor of what a last-digit change does;
- feet on the ground and falls over the hand and learned episodes;
- issue 23's walking criterion and a diagnosis of the walk (bench/seastar_physics_walk.py);
- the cost: this process's CPU seconds per simulated second of the episodes, and the real-time factor it gives.
The criteria and their tolerances are in bench/seastar_physics_criteria.py, fixed (and committed, with the CSV's
rows and tolerances and no values: `criteria_table()`) before any setting was run. Reproduce:
`nice -n 10 legbots bench seastar-physics` (one process, writes reports/bench/seastar_physics.csv).
"""

from __future__ import annotations

import os
import time
from collections.abc import Callable, Iterator, Mapping
from contextlib import contextmanager
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np
import pandas as pd

from legbots_cli.bench import seastar_physics_criteria as C
from legbots_cli.bench.seastar_physics_walk import diagnosis_rows, speed_errors, walks
from legbots_cli.config.arena import load_arena
from legbots_cli.config.experiment import load_experiment
from legbots_cli.config.paths import data_dir
from legbots_cli.sim.perturbation import ENV_VAR

if TYPE_CHECKING:  # the physics modules load when the study runs
    from legbots_cli.behaviors.seastar import FQLBehavior
    from legbots_cli.tasks.params.seastar import SeastarNavParams

# (role, dt_s, solver iterations): the reference, today's setting, then coarser ones
SETTINGS: tuple[tuple[str, float, int], ...] = (
    ("reference", 1.0 / 480.0, 100),
    ("current", 1.0 / 240.0, 50),
    ("candidate", 1.0 / 240.0, 20),
    ("candidate", 1.0 / 160.0, 50),
    ("candidate", 1.0 / 120.0, 50),
    ("candidate", 1.0 / 120.0, 20),
    ("candidate", 1.0 / 120.0, 10),
)
ROOT_SEED: int = 3232  # the study's seeds
HAND, LEARNED, TRAIN, REPLAY = 0, 1, 2, 3  # spawn keys of the controllers' episode seeds
N_TRAIN: int = 10  # training episodes of the learned robot (at today's setting), episodes
TRAIN_AT: tuple[float, int] = (1.0 / 240.0, 50)  # where the learned q-table is trained (today's setting)
EXPERIMENT: str = "seastar_learning"


def base_params() -> tuple[SeastarNavParams, SeastarNavParams]:
    """The hand and the hybrid learning robot's params of experiments/seastar_learning.yaml (paper profile)."""
    exp = load_experiment(data_dir("experiments") / f"{EXPERIMENT}.yaml", profile="paper")
    by = {(c["coordinator"], c["learn"]): p for c, p in zip(exp.conditions, exp.condition_params, strict=True)}
    return by[("hand", True)], by[("hybrid", True)]  # type: ignore[return-value]


def at(p: SeastarNavParams, dt_s: float, iterations: int, **kw: Any) -> SeastarNavParams:
    """The same params under one physics setting (validated)."""
    return type(p).model_validate({**p.model_dump(), "dt_s": dt_s, "solver_iterations": iterations, **kw})


def episode_rng(controller: int, i: int) -> np.random.Generator:
    """Episode i's generator of a controller: the same in every setting (paired)."""
    return np.random.default_rng(np.random.SeedSequence(ROOT_SEED, spawn_key=(controller, i)))


@dataclass
class Episodes:
    """The episodes of one controller under one setting: rows, feet at iteration ends, cost."""

    rows: pd.DataFrame
    feet: list[int]
    commands: list[tuple[float, float, float]]  # the first episode's commands, in order
    cpu_s: float
    sim_s: float


def run_episodes(
    p: SeastarNavParams, make_fql: Callable[[], dict[str, FQLBehavior]], controller: int, n: int
) -> Episodes:
    """n paired episodes of one controller (fresh behaviours from make_fql each, or one set kept: the caller's)."""
    from legbots_cli.sim.world import World
    from legbots_cli.tasks import seastar_nav as nav

    arena, rows = load_arena(p.arena), []
    feet: list[int] = []
    cmds: list[tuple[float, float, float]] = []
    c0 = time.process_time()
    with World(nav.world_settings(p)) as world:
        for i in range(n):
            ep = nav.reset(i + 1, p, arena, world, make_fql(), episode_rng(controller, i))
            while ep.it < ep.max_iters and nav.step(ep):
                pass
            rows.append(nav.episode_row(ep))
            feet.extend(int(s["feet_on_ground"]) for s in ep.steps)
            if i == 0:
                cmds = [(s["forward_cmd"], s["lateral_cmd"], s["turn_cmd"]) for s in ep.steps]
    cpu = time.process_time() - c0
    df = pd.DataFrame(rows)
    return Episodes(df, feet, cmds, cpu, float(df["duration_s"].sum()))


def train_q(hybrid: SeastarNavParams) -> dict[str, np.ndarray]:
    """One hybrid robot learning for N_TRAIN episodes at TRAIN_AT (its q-tables kept between episodes): its q."""
    from legbots_cli.tasks import seastar_nav as nav

    p = at(hybrid, *TRAIN_AT, learn=True)
    fql = nav.make_behaviors(p)
    run_episodes(p, lambda: fql, TRAIN, N_TRAIN)
    return {name: b.system.learner.q.copy() for name, b in fql.items()}


def frozen(p: SeastarNavParams, q: dict[str, np.ndarray]) -> Callable[[], dict[str, FQLBehavior]]:
    """Fresh behaviours of p holding a copy of the learned q (p has learn: false: they stay as trained)."""
    from legbots_cli.tasks import seastar_nav as nav

    def make() -> dict[str, FQLBehavior]:
        fql = nav.make_behaviors(p)
        for name, b in fql.items():
            b.system.learner.q[...] = q[name]
        return fql

    return make


@contextmanager
def perturbed(distance_m: float) -> Iterator[None]:
    """The physics perturbation (sim/perturbation.py) set for the duration, the variable restored after."""
    saved = os.environ.get(ENV_VAR)
    os.environ[ENV_VAR] = repr(distance_m)
    try:
        yield
    finally:
        if saved is None:
            os.environ.pop(ENV_VAR, None)
        else:
            os.environ[ENV_VAR] = saved


def replay(p: SeastarNavParams, commands: list[tuple[float, float, float]]) -> tuple[np.ndarray, np.ndarray]:
    """The IR (n, 3) and light (n, 2) readings at every sensor sample of the commands sent open loop from the
    replay's start (its own seed, so the same noise in every setting); arrival off (a 1 um floor disc)."""
    from legbots_cli.sim.world import World
    from legbots_cli.tasks import seastar_nav as nav

    q = at(p, p.dt_s, p.solver_iterations, stop_on="floor", arrive_radius_m=1e-6)
    ir, light = [], []
    with World(nav.world_settings(q)) as world:
        ep = nav.reset(1, q, load_arena(q.arena), world, {}, episode_rng(REPLAY, 0))

        def sample(_world: Any, _info: Mapping[str, Any]) -> None:
            ir.append(ep.ir.copy())
            light.append(ep.light.copy())

        for cmd in commands:
            nav.act(ep, np.asarray(cmd, dtype=np.float64), on_step=sample)
    return np.asarray(ir), np.asarray(light)


@dataclass
class Measured:
    """Everything measured under one setting."""

    hand: Episodes
    learned: Episodes
    ir: np.ndarray
    light: np.ndarray
    walk: pd.DataFrame


def measure(
    hand: SeastarNavParams,
    learner: SeastarNavParams,
    q: dict[str, np.ndarray],
    commands: list[tuple[float, float, float]] | None,
) -> Measured:
    """The hand and the learned episodes, the replay and the walking units under one setting (hand's dt_s and
    iterations; `commands`: the replay's, None for the reference, which replays its own first hand episode's)."""
    h = run_episodes(hand, dict, HAND, C.N_PAIRED)
    lr = run_episodes(learner, frozen(learner, q), LEARNED, C.N_PAIRED)
    ir, light = replay(hand, h.commands if commands is None else commands)
    return Measured(h, lr, ir, light, walks(hand.dt_s, hand.solver_iterations))


def criteria_table() -> pd.DataFrame:
    """The study's rows before it ran: one per setting and criterion, with the tolerance and no values."""
    rows = [
        {
            "role": role,
            "dt_s": dt,
            "solver_iterations": it,
            "criterion": c.name,
            "statistic": c.statistic,
            "tolerance": c.tolerance,
            "value": None,
            "reference_value": None,
            "detail": "",
            "passed": None,
        }
        for role, dt, it in SETTINGS
        for c in C.CRITERIA
    ]
    return pd.DataFrame(rows)


def _row(role: str, dt: float, it: int, name: str, value: float, ref: float, detail: str, ok: bool | None) -> dict:
    c = next(c for c in C.CRITERIA if c.name == name)
    return {
        "role": role,
        "dt_s": dt,
        "solver_iterations": it,
        "criterion": name,
        "statistic": c.statistic,
        "tolerance": c.tolerance,
        "value": value,
        "reference_value": ref,
        "detail": detail,
        "passed": ok,
    }


def _outcomes(m: Measured, ref: Measured, key: str, tol: float) -> list[tuple[str, float, float, str, bool]]:
    """Arrival (exact McNemar) and censored median time of one controller against the reference's."""
    a, b = getattr(m, key).rows, getattr(ref, key).rows
    p = C.mcnemar_exact(a["success"], b["success"])
    ta, tb = C.censored_median(a["time_s"], a["success"]), C.censored_median(b["time_s"], b["success"])
    rel = C.relative_difference(ta, tb)
    n01, n10 = int((~a["success"] & b["success"]).sum()), int((a["success"] & ~b["success"]).sum())
    name = "hand" if key == "hand" else "learned"
    arrivals = f"{int(a['success'].sum())}/{len(a)} vs reference {int(b['success'].sum())}/{len(b)}"
    return [
        (f"{name}_arrival", p, float(b["success"].mean()), f"{arrivals}; discordant {n01} + {n10}", p >= C.ALPHA),
        (f"{name}_time", rel, tb, f"median {ta:.2f} s vs reference {tb:.2f} s", rel <= tol),
    ]


def _feet(m: Measured) -> tuple[int, float, int]:
    """Fewest feet in any episode, mean feet at the iterations' ends, falls: hand and learned episodes together."""
    rows = pd.concat([m.hand.rows, m.learned.rows], ignore_index=True)
    return (
        int(rows["min_feet_on_ground"].min()),
        float(np.mean(m.hand.feet + m.learned.feet)),
        int((rows["finish"] == "fallen").sum()),
    )


def evaluate(
    setting: tuple[str, float, int],
    m: Measured,
    ref: Measured,
    floor: tuple[float, float],
    planned: tuple[float, float],
) -> list[dict]:
    """One setting's rows: every criterion against the reference, and its cost."""
    role, dt, it = setting
    out = [(*o,) for o in _outcomes(m, ref, "hand", C.HAND_TIME_TOL) + _outcomes(m, ref, "learned", C.LEARNED_TIME_TOL)]
    for sensor, a, b, sd, fl in (
        ("ir", m.ir, ref.ir, C.IR_NOISE_SD, floor[0]),
        ("light", m.light, ref.light, C.LIGHT_NOISE_SD, floor[1]),
    ):
        mx, med = C.reading_differences(a, b)
        tol = C.max_tolerance(sd, fl)
        n = f"{a.shape[0]} samples x {a.shape[1]} sensors"
        out.append((f"replay_{sensor}_median", med, 0.0, n, med <= sd))
        out.append((f"replay_{sensor}_max", mx, fl, f"{n}; tolerance {tol:g} (floor {fl:g})", mx <= tol))
    fmin, fmean, falls = _feet(m)
    rmin, rmean, rfalls = _feet(ref)
    out.append(("feet_min", fmin, rmin, "", fmin >= min(C.MIN_FEET, rmin)))
    out.append(
        (
            "feet_mean",
            abs(fmean - rmean),
            rmean,
            f"mean {fmean:.3f} vs reference {rmean:.3f}",
            abs(fmean - rmean) <= C.MEAN_FEET_TOL,
        )
    )
    out.append(("falls", falls, rfalls, "", falls <= rfalls))
    dv, dw = speed_errors(m.walk, ref.walk, *planned)
    out.append(("walk_speed", dv, 0.0, f"{len(m.walk)} paired walking units", dv <= C.WALK_TOL))
    out.append(("walk_turn", dw, 0.0, f"{len(m.walk)} paired walking units", dw <= C.WALK_TOL))
    is_ref = role == "reference"
    rows = [_row(role, dt, it, n, float(v), float(r), d, None if is_ref else bool(ok)) for n, v, r, d, ok in out]
    cpu, sim = m.hand.cpu_s + m.learned.cpu_s, m.hand.sim_s + m.learned.sim_s
    rows.append(
        {
            "role": role,
            "dt_s": dt,
            "solver_iterations": it,
            "criterion": "cost",
            "statistic": "CPU s per simulated s of the hand and learned episodes (this process)",
            "tolerance": "",
            "value": round(cpu / sim, 5),
            "reference_value": None,
            "detail": f"real-time factor {sim / cpu:.1f} ({sim:.0f} simulated s in {cpu:.0f} CPU s)",
            "passed": None,
        }
    )
    return rows


def mark_kept(df: pd.DataFrame) -> pd.DataFrame:
    """Columns kept (the coarsest setting passing every criterion; the reference when none does) and
    kept_outcomes (the same over every criterion but the kinematic walk_speed / walk_turn)."""
    gates = df[df["passed"].notna() & (df["role"] != "reference")]
    out = df.copy()
    for col, crit in (("kept", gates), ("kept_outcomes", gates[~gates["criterion"].isin(C.KINEMATIC)])):
        ok = crit.groupby(["dt_s", "solver_iterations"])["passed"].all()
        best = C.coarsest([k for k, v in ok.items() if v]) or (SETTINGS[0][1], SETTINGS[0][2])
        out[col] = (out["dt_s"] == best[0]) & (out["solver_iterations"] == best[1])
    return out


def _diagnosis() -> list[dict]:
    """The walking diagnosis (bench/seastar_physics_walk.py) as rows without tolerance."""
    rows = []
    for d in diagnosis_rows(tuple((dt, it) for _, dt, it in SETTINGS)):
        for k in (
            "servo_hz",
            "forward_speed_m_s",
            "tracking_error_rad",
            "slip_mm_per_foot_cycle",
            "slip_ahead_mm_per_foot_cycle",
            "mean_feet_on_ground",
        ):
            rows.append(
                {
                    "role": "diagnosis",
                    "dt_s": d["dt_s"],
                    "solver_iterations": d["solver_iterations"],
                    "criterion": f"walk {k} (servo rate {d['servo']})",
                    "statistic": "forward walk, magnitude 1, 3 steady cycles, mean of 3 headings",
                    "value": d[k],
                }
            )
    return rows


def bench_seastar_physics() -> pd.DataFrame:
    """The outcome-level study: one row per setting and criterion (value, tolerance, passed), the kept setting
    marked, each setting's cost, the walking diagnosis and the study's own CPU time."""
    from legbots_cli.robots.seastar.gait import max_speed_m_s, max_turn_rad_s
    from legbots_cli.robots.seastar.geometry import load_geometry

    c0 = time.process_time()
    geom = load_geometry()
    planned = (max_speed_m_s(geom), max_turn_rad_s(geom))
    hand0, hybrid0 = base_params()
    q = train_q(hybrid0)
    role0, dt0, it0 = SETTINGS[0]
    ref = measure(at(hand0, dt0, it0), at(hybrid0, dt0, it0, learn=False), q, None)
    commands = ref.hand.commands
    with perturbed(C.PERTURBATION_M):
        fir, flight = replay(at(hand0, dt0, it0), commands)
    floor = (C.reading_differences(fir, ref.ir)[0], C.reading_differences(flight, ref.light)[0])
    rows = evaluate(SETTINGS[0], ref, ref, floor, planned)
    for role, dt, it in SETTINGS[1:]:
        m = measure(at(hand0, dt, it), at(hybrid0, dt, it, learn=False), q, commands)
        rows += evaluate((role, dt, it), m, ref, floor, planned)
    df = mark_kept(pd.DataFrame(rows))
    diag = pd.DataFrame(_diagnosis())
    total = {
        "role": "study",
        "criterion": "cpu_s_total",
        "statistic": "this process's CPU time for the whole study",
        "value": round(time.process_time() - c0, 1),
    }
    return pd.concat([df, diag, pd.DataFrame([total])], ignore_index=True)
