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
