"""The committed transition tables: a grid round-trips bit for bit, a damaged file is refused, the verification
passes the table against this machine's moves and fails a tampered one, and a whole-grid unit says which it used."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from legbots_cli.gait import table as gt
from legbots_cli.gait.agreement import AGREE_MIN, sample_pairs
from legbots_cli.gait.cache import Transition, TransitionCache
from legbots_cli.gait.feasible import feasible_count
from legbots_cli.gait.transition import TransitionSimulator
from legbots_cli.tasks import gait_learning
from legbots_cli.tasks.gait_learning import Params, sim_settings, transition_key


def fake(s: int, a: int) -> Transition:
    """A pure stand-in for Sim(s, a) with values that do not round-trip by accident (not short decimals)."""
    return Transition(
        np.sqrt(s + 2) / 97,
        np.sin(a) / 53,
        -1 / (s + 3),
        0.1 / (a + 7),
        -np.pi / (s + a + 11),
        0.3,
        (s * 7 + a) % 729,
        s % 5 == 0,
    )


def table_of(pairs: list[tuple[int, int]], simulate=fake, key: str = "k" * 24) -> gt.TransitionTable:
    frame = gt.canonical(gt.frame_of([(p, simulate(*p)) for p in pairs]))
    return gt.TransitionTable(key, frame, {}, gt.content_sha(frame))


SAMPLE = sample_pairs(gt.VERIFY_SEED, gt.VERIFY_STATES, gt.VERIFY_PER_STATE)


def test_tiny_grid_round_trips_bit_for_bit(tmp_path: Path) -> None:
    pairs = [(0, 1), (0, 3), (5, 14), (728, 0), (400, 402)]
    t = table_of(pairs)
    path = gt.write_table(t.frame, t.key, {"faults": [2], "settings": {"dt_s": 1 / 120}}, tmp_path)
    back = gt.read_table(t.key, tmp_path)
    assert back is not None and back.sha256 == t.sha256 and back.meta["faults"] == [2]
    pd.testing.assert_frame_equal(back.frame, t.frame, check_exact=True)
    assert dict(back.frame.dtypes.astype(str)) == gt.DTYPES
    cache = TransitionCache(None, t.key)
    cache.absorb(back.frame)
    assert all(cache.get(s, a, lambda *_: pytest.fail("simulated")) == fake(s, a) for s, a in pairs)
    assert gt.read_table("x" * 24, tmp_path) is None  # no table for another key
    path.rename(gt.table_path("x" * 24, tmp_path))
    with pytest.raises(ValueError, match="damaged or misnamed"):  # a table filed under another key
        gt.read_table("x" * 24, tmp_path)


def test_a_table_whose_values_changed_is_refused(tmp_path: Path) -> None:
    import pyarrow.parquet as pq

    t = table_of([(0, 1), (0, 3)])
    path = gt.write_table(t.frame, t.key, {}, tmp_path)
    raw = pq.read_table(path)
    df = raw.to_pandas()
    df.loc[0, "dx_m"] += 1e-9
    pq.write_table(raw.from_pandas(df, preserve_index=False).replace_schema_metadata(raw.schema.metadata), path)
    with pytest.raises(ValueError, match="damaged"):
        gt.read_table(t.key, tmp_path)


def test_verification_known_answers() -> None:
    t = table_of(SAMPLE)
    ok = gt.verify(t, fake)
    assert (ok.n_pairs, ok.n_start_states, ok.identical, ok.passed) == (300, 50, 1.0, True)
    assert ok.dx_err_max_mm == 0.0 and ok.criterion == "s_next_agree >= 0.99 and dx_err_p99_mm <= 1"

    def shifted(mm: float):
        return lambda s, a: replace(fake(s, a), dx_m=fake(s, a).dx_m + mm / 1e3)

    assert gt.verify(t, shifted(0.9)).passed and not gt.verify(t, shifted(1.1)).passed  # dx tolerance: 1 mm
    n_allowed = int(len(SAMPLE) * (1 - AGREE_MIN))  # 3 of 300 pairs may reach another s'

    def other_s_next(n: int):
        bad = set(SAMPLE[:n])
        return lambda s, a: replace(fake(s, a), s_next=(fake(s, a).s_next + 1) % 729) if (s, a) in bad else fake(s, a)

    assert gt.verify(t, other_s_next(n_allowed)).passed
    assert not gt.verify(t, other_s_next(n_allowed + 1)).passed


def test_committed_tables_are_the_paper_grids_and_agree_with_this_machine(monkeypatch) -> None:
    """The committed grids carry the current keys (a change of settings, geometry, URDF or CACHE_VERSION makes them
    stale: rebuild with `python -m legbots_cli.tasks.gait_table --write`), and a small sample recomputed here agrees
    bit for bit; the same table with one sampled dx moved by 5 mm fails the check."""
    monkeypatch.setattr(gt, "VERIFY_STATES", 2)
    monkeypatch.setattr(gt, "VERIFY_PER_STATE", 2)
    for faults in ((), (2,)):
        params = Params(faults=list(faults))
        t = gt.read_table(transition_key(params))
        assert t is not None, f"no committed transition table for faults {faults}"
        assert len(t.frame) == feasible_count()
        sim = TransitionSimulator(sim_settings(params), faults)
        try:
            check = gt.verify(t, sim)
            assert check.passed and check.identical == 1.0, check
            s, a = sample_pairs(gt.VERIFY_SEED, 2, 2)[0]
            df = t.frame.copy()
            df.loc[(df.s == s) & (df.a == a), "dx_m"] += 0.005
            tampered = gt.TransitionTable(t.key, df, t.meta, gt.content_sha(df))
            assert not gt.verify(tampered, sim).passed
        finally:
            sim.close()


def test_the_check_runs_once_per_cache_folder(tmp_path: Path) -> None:
    t = table_of(SAMPLE)
    calls: list[tuple[int, int]] = []

    def counting(s: int, a: int) -> Transition:
        calls.append((s, a))
        return fake(s, a)

    first = gt.checked(tmp_path, t, counting)
    assert len(calls) == 300 and first.passed
    again = gt.checked(tmp_path, t, counting)  # another unit: reads the record
    assert again == first and len(calls) == 300


class Ctx:
    def __init__(self) -> None:
        self.ticks = 0
        self.workers = 1

    def progress(self, n: int) -> None:
        self.ticks += n


@pytest.mark.parametrize("tampered", [False, True])
def test_a_whole_grid_unit_uses_a_verified_table_or_says_why_not(tmp_path: Path, monkeypatch, tampered) -> None:
    params = Params(precompute="all")
    key = transition_key(params)
    t = table_of(SAMPLE, key=key)
    if tampered:
        t = table_of(SAMPLE, lambda s, a: replace(fake(s, a), dx_m=0.5), key=key)
    monkeypatch.setattr(gait_learning, "read_table", lambda k: t if k == key else None)
    filled = []
    monkeypatch.setattr(gait_learning, "_fill", lambda *args: filled.append(args))
    cache = TransitionCache(tmp_path, key)
    ctx = Ctx()
    prov = gait_learning._whole_grid(cache, params, sim_settings(params), fake, ctx)  # type: ignore[arg-type]
    assert prov["transition_key"] == key and prov["table_check"]["n_pairs"] == 300
    if tampered:
        assert prov["transitions"] == "simulated (the table's sample disagreed)" and len(filled) == 1
        assert not prov["table_check"]["passed"]
    else:
        assert prov["transitions"] == "committed table, verified" and not filled
        assert len(cache) == 300 and ctx.ticks == feasible_count()
    forced = gait_learning._whole_grid(
        TransitionCache(tmp_path / "other", key),
        params.model_copy(update={"recompute": True}),
        sim_settings(params),
        fake,
        ctx,  # type: ignore[arg-type]
    )
    assert forced["transitions"] == "simulated (--set recompute=true)" and "table_check" not in forced
