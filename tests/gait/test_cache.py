"""The transition cache returns what the simulator returns, never simulates a pair twice, and keys on geometry."""

from pathlib import Path

import pytest

from legbots_cli.gait.cache import Transition, TransitionCache, cache_key


class CountingSim:
    def __init__(self, offset: float = 0.0) -> None:
        self.calls: list[tuple[int, int]] = []
        self.offset = offset

    def __call__(self, s: int, a: int) -> Transition:
        self.calls.append((s, a))
        return Transition(0.01 * s + self.offset, 0.001 * a, 0.0, 0.1, -0.2, 0.3, (s + a) % 729, s == 7)


def test_returns_simulator_output_and_memoises(tmp_path: Path) -> None:
    sim = CountingSim()
    cache = TransitionCache(tmp_path, cache_key(geometry={"femur_m": 0.074}))
    first = cache.get(3, 5, sim)
    assert first == sim(3, 5)
    sim.calls.clear()
    assert cache.get(3, 5, sim) == first
    assert sim.calls == []
    assert cache.simulated == 1 and cache.hits == 1


def test_persists_across_processes_and_merges(tmp_path: Path) -> None:
    key = cache_key(geometry={"femur_m": 0.074})
    sim = CountingSim()
    a = TransitionCache(tmp_path, key)
    t = a.get(7, 9, sim)
    b = TransitionCache(tmp_path, key)  # another unit, started before a flushed
    b.get(1, 2, sim)
    a.flush()
    b.flush()  # merges a's row instead of overwriting it
    c = TransitionCache(tmp_path, key)
    assert len(c) == 2
    sim.calls.clear()
    assert c.get(7, 9, sim) == t and sim.calls == []
    assert not list((tmp_path / "gait_transitions").glob("*.tmp"))


def test_change_of_geometry_invalidates(tmp_path: Path) -> None:
    k1 = cache_key(geometry={"femur_m": 0.074}, settings={"dt_s": 1 / 120}, faults=[])
    k2 = cache_key(geometry={"femur_m": 0.075}, settings={"dt_s": 1 / 120}, faults=[])
    k3 = cache_key(geometry={"femur_m": 0.074}, settings={"dt_s": 1 / 120}, faults=[2])
    assert len({k1, k2, k3}) == 3
    assert k1 == cache_key(faults=[], settings={"dt_s": 1 / 120}, geometry={"femur_m": 0.074})
    c1 = TransitionCache(tmp_path, k1)
    c1.get(0, 1, CountingSim())
    c1.flush()
    sim2 = CountingSim(offset=1.0)
    c2 = TransitionCache(tmp_path, k2)
    assert len(c2) == 0
    assert c2.get(0, 1, sim2).dx_m == pytest.approx(1.0) and sim2.calls == [(0, 1)]


def test_task_key_follows_geometry_file() -> None:
    from legbots_cli.tasks import gait_learning as G

    p = G.Params(iterations=10)
    assert G.transition_key(p) == G.transition_key(G.Params(iterations=99))
    assert G.transition_key(p) != G.transition_key(G.Params(iterations=10, faults=[2]))
    assert G.transition_key(p) != G.transition_key(G.Params(iterations=10, dt_s=1 / 240))


def _share_worker(idx: int, folder: str, key: str, pairs: list, out) -> None:
    import time as _time

    def slow(s: int, a: int) -> Transition:
        _time.sleep(0.003)
        return CountingSim()(s, a)

    cache = TransitionCache(folder, key)
    got = [cache.get(s, a, slow) for s, a in pairs]
    cache.flush()
    out.put((idx, cache.simulated, got))


def test_concurrent_units_never_simulate_a_pair_twice(tmp_path: Path) -> None:
    import multiprocessing as mp

    key = cache_key(geometry={"femur_m": 0.074})
    pairs = [(s, a) for s in range(12) for a in range(8)]
    ctx = mp.get_context("fork")
    q = ctx.Queue()
    orders = [pairs, pairs[::-1], pairs[1::2] + pairs[::2]]
    procs = [ctx.Process(target=_share_worker, args=(i, str(tmp_path), key, o, q)) for i, o in enumerate(orders)]
    for p in procs:
        p.start()
    results = sorted(q.get(timeout=60) for _ in procs)
    for p in procs:
        p.join(10)
    assert sum(n for _, n, _ in results) == len(pairs)  # each pair simulated by exactly one process
    expected = {sa: CountingSim()(*sa) for sa in pairs}
    for (_, _, got), order in zip(results, orders, strict=True):
        assert got == [expected[sa] for sa in order]
    assert not list((tmp_path / "gait_transitions" / key / "pairs").glob("*.claim"))
    assert len(TransitionCache(tmp_path, key)) == len(pairs)  # all flushed into parts


def test_claim_of_a_dead_process_is_taken_over(tmp_path: Path) -> None:
    import socket

    key = cache_key(geometry={"femur_m": 0.074})
    pairs = tmp_path / "gait_transitions" / key / "pairs"
    pairs.mkdir(parents=True)
    (pairs / "3-4.claim").write_text(f"{socket.gethostname()} 999999999")  # no such pid
    sim = CountingSim()
    assert TransitionCache(tmp_path, key).get(3, 4, sim) == CountingSim()(3, 4) and sim.calls == [(3, 4)]


def test_driving_is_part_of_the_key_so_no_stale_transition_is_reused(tmp_path: Path) -> None:
    """A cache filled under the earlier step driving is not read by a unit with the smooth driving (a new key, an
    empty folder), and the key of the default parameters is not the one the settings without `drive` gave."""
    from dataclasses import asdict

    from legbots_cli.tasks import gait_learning as G

    p = G.Params(iterations=10)
    assert p.drive == "cosine" and G.sim_settings(p).drive == "cosine"
    keys = {G.transition_key(G.Params(iterations=10, drive=d)) for d in ("cosine", "linear", "step")}
    assert len(keys) == 3
    old = {k: v for k, v in asdict(G.sim_settings(p)).items() if k != "drive"}  # the settings before `drive`
    import hashlib

    from legbots_cli.robots.hexapod.geometry import load_geometry
    from legbots_cli.robots.hexapod.urdf import URDF_PATH

    urdf = hashlib.sha256(URDF_PATH.read_bytes()).hexdigest()
    old_key = cache_key(geometry=load_geometry().model_dump(), urdf=urdf, settings=old, faults=[])
    assert old_key != G.transition_key(p)
    stale = TransitionCache(tmp_path, G.transition_key(G.Params(iterations=10, drive="step")))
    stale.get(0, 1, CountingSim(offset=5.0))
    stale.flush()
    fresh, sim = TransitionCache(tmp_path, G.transition_key(p)), CountingSim()
    assert len(fresh) == 0
    assert fresh.get(0, 1, sim).dx_m == pytest.approx(0.0) and sim.calls == [(0, 1)]
