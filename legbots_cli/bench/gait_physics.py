"""Convergence study of the gait-transition physics settings (issue 14): which dt, solver iterations, settling and
margin Sim(s, a) (thesis 003 §5.5, Algorithm 1 line 8) needs, measured against a fine reference.

The thesis gives no solver settings. A fixed sample of feasible pairs (seeded) is simulated under a fine reference
(REFERENCE) and under coarser settings, one knob at a time around the settings in use, then the coarsest passing
value of every knob together (stepped back one notch at a time, dt first, until it passes). Per
setting: the share of pairs whose s' (and fall flag) equals the reference's, the error of dx, dy, dz (mm) and of
the roll, pitch, yaw changes (mrad), ms per move and per settling, and the estimated time of the whole feasible
set from an empty cache (729 settlings + 45927 moves, one process). A setting passes when s' agrees on at least
AGREE_MIN of the sample and the 99th percentile of |dx - dx_ref| is at most DX_TOL_M (the sample is small, so the
percentile is almost the maximum; the maximum is reported too; the criterion is gait/agreement.py's). Every setting drives its moves the way the
settings in use do (`drive`, the cosine joint-space trajectory since issue 19). The machine's 1-minute load
average at the start and the end is recorded (`load_start`, `load_end`): ms figures taken under load are high.
"""

from __future__ import annotations

import os
import time
from dataclasses import asdict, replace
from typing import Any

import pandas as pd

from legbots_cli.gait.agreement import CRITERION, compare, passes, sample_pairs
from legbots_cli.gait.feasible import feasible_count
from legbots_cli.gait.transition import SimSettings, TransitionSimulator

REFERENCE = SimSettings(dt_s=1.0 / 480.0, solver_iterations=100, settle_s=2.0, margin_s=0.3)  # the fine reference
# candidate values of each knob, finest first (the reference's value is not repeated)
KNOBS: dict[str, tuple[float, ...]] = {
    "dt_s": (1.0 / 240.0, 1.0 / 120.0, 1.0 / 90.0, 1.0 / 60.0),
    "solver_iterations": (50, 30, 20, 10),
    "settle_s": (1.0, 0.5, 0.25),
    "margin_s": (0.15, 0.1, 0.05),
}
N_STATES: int = 40  # start states in the sample
ACTIONS_PER_STATE: int = 5  # feasible actions per start state


def simulate_sample(settings: SimSettings, pairs: list[tuple[int, int]]) -> tuple[pd.DataFrame, float, float]:
    """Transitions of the pairs under `settings`, with ms per settling and ms per move (this process)."""
    sim = TransitionSimulator(settings)
    rows, settle_s, move_s, n_settle = [], 0.0, 0.0, 0
    try:
        for s, a in pairs:
            if s not in sim._settled:
                t0 = time.perf_counter()
                sim._start(s)
                settle_s += time.perf_counter() - t0
                n_settle += 1
            t0 = time.perf_counter()
            t = sim(s, a)
            move_s += time.perf_counter() - t0
            rows.append({"s": s, "a": a, **asdict(t)})
    finally:
        sim.close()
    return pd.DataFrame(rows), 1e3 * settle_s / max(n_settle, 1), 1e3 * move_s / len(pairs)


def bench_gait_physics(seed: int = 14, current: SimSettings | None = None, n_states: int = N_STATES) -> pd.DataFrame:
    """Run the study; one row per setting tried (role: reference; floor = the reference with half its time step,
    i.e. how well the reference itself is converged; current = the settings in use; sweep; combined; chosen).
    `n_states` start states in the sample (ACTIONS_PER_STATE actions each)."""
    current = current or SimSettings()
    load_start = os.getloadavg()[0]
    reference = replace(REFERENCE, drive=current.drive)
    pairs = sample_pairs(seed, n_states, ACTIONS_PER_STATE)
    ref, ref_settle_ms, ref_move_ms = simulate_sample(reference, pairs)
    n_states = len({s for s, _ in pairs})
    rows: list[dict] = []
    results: dict[SimSettings, dict] = {}

    def measure(st: SimSettings, role: str, knob: str = "") -> dict:
        if st in results:
            row = {**results[st], "role": role, "knob": knob}
        else:
            got, settle_ms, move_ms = simulate_sample(st, pairs)
            row = {
                "role": role,
                "knob": knob,
                **asdict(st),
                "n_pairs": len(pairs),
                "n_start_states": n_states,
                **compare(ref, got),
                "ms_per_settle": settle_ms,
                "ms_per_move": move_ms,
                "grid_estimate_s": (729 * settle_ms + feasible_count() * move_ms) / 1e3,
            }
            row["passes"] = passes(row)
            results[st] = row
        rows.append(row)
        return row

    rows.append(
        {
            "role": "reference",
            "knob": "",
            **asdict(reference),
            "n_pairs": len(pairs),
            "n_start_states": n_states,
            **compare(ref, ref),
            "ms_per_settle": ref_settle_ms,
            "ms_per_move": ref_move_ms,
            "grid_estimate_s": (729 * ref_settle_ms + feasible_count() * ref_move_ms) / 1e3,
            "passes": True,
        }
    )
    measure(replace(reference, dt_s=reference.dt_s / 2.0), "floor")  # the reference against a finer one
    measure(current, "current")
    best: dict[str, float] = {}
    for knob, values in KNOBS.items():  # one knob at a time, the others as in use; every value is measured
        c = getattr(current, knob)
        best[knob] = c
        ok_so_far = bool(results[current]["passes"])
        for v in values:
            if v == c:
                continue
            ok = measure(_with(current, {knob: v}), "sweep", knob)["passes"]
            if _coarser(knob, v, c):
                ok_so_far = ok_so_far and ok  # the chosen value: coarsest with every value up to it passing
                if ok_so_far:
                    best[knob] = v
    chosen = _with(current, best)
    while chosen != current:
        row = measure(chosen, "combined")
        if row["passes"]:
            break
        chosen = _back_off(chosen, current)  # one knob one notch finer
    final = results.get(chosen) or measure(chosen, "combined")
    rows.append({**final, "role": "chosen", "knob": ""})
    df = pd.DataFrame(rows)
    df["criterion"] = CRITERION
    df["chosen_is_current"] = chosen == current
    df["load_start"], df["load_end"] = load_start, os.getloadavg()[0]
    return df


def _with(st: SimSettings, changes: dict[str, Any]) -> SimSettings:
    """The settings with these knobs changed (names of KNOBS, values from its lists)."""
    return replace(st, **changes)


def _coarser(knob: str, v: float, than: float) -> bool:
    """Whether value v of `knob` is coarser (cheaper) than `than`."""
    return v > than if knob == "dt_s" else v < than


def _back_off(st: SimSettings, current: SimSettings) -> SimSettings:
    """The combined setting with one knob (dt first, then iterations, settling, margin) a notch back toward
    the settings in use."""
    for knob, values in KNOBS.items():
        v, c = getattr(st, knob), getattr(current, knob)
        if v == c:
            continue
        i = values.index(v)
        nv = values[i - 1] if i > 0 else c
        return _with(st, {knob: nv if _coarser(knob, nv, c) else c})
    return current
