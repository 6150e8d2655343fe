"""Units: stable ids, seeds from SeedSequence by cell and replicate, independent of position, workers and time."""

import hashlib
from pathlib import Path

import numpy as np

from legbots_cli.config.experiment import load_experiment
from legbots_cli.execution.units import condition_key, expand_units, unit_seed

TOY = Path(__file__).resolve().parents[1] / "fixtures" / "toy.yaml"
TABLE1 = Path(__file__).resolve().parents[2] / "experiments" / "table1_coordination.yaml"


def test_seed_is_child_of_root_by_cell_hash_and_replicate() -> None:
    cell = {"mu": 1.0, "home": "home2"}
    assert condition_key(cell) == '{"home":"home2","mu":1.0}'  # canonical: sorted keys, compact
    digest = hashlib.sha256(b'{"home":"home2","mu":1.0}').digest()
    words = tuple(int.from_bytes(digest[i : i + 4], "little") for i in range(0, 16, 4))
    expect = np.random.SeedSequence(7, spawn_key=(*words, 3)).generate_state(2, dtype=np.uint32)
    s = unit_seed(7, {"home": "home2", "mu": 1.0}, 3)  # key order does not matter
    assert s == int(expect[0]) + (int(expect[1]) << 32)
    assert len({unit_seed(7, cell, r) for r in range(100)}) == 100
    assert unit_seed(7, cell, 0) != unit_seed(7, {"home": "home1", "mu": 1.0}, 0)


def test_a_sub_grid_gives_each_cell_the_seed_it_has_in_the_full_grid() -> None:
    full = {(u.params.home, u.params.coordinator, u.replicate): u.seed for u in expand_units(load_experiment(TABLE1))}
    for sets in (["home=home2"], ["coordinator=motor_schema"], ["home=[home3, home1]"]):
        sub = expand_units(load_experiment(TABLE1, overrides=sets))
        assert len(sub) < len(full)
        for u in sub:
            assert u.seed == full[(u.params.home, u.params.coordinator, u.replicate)], (sets, u.condition)
    # a knob added as a grid makes new cells (a 30 s and a 60 s episode are different conditions)
    added = expand_units(load_experiment(TABLE1, overrides=["home=home2", "timeout_s=[30, 60]"]))
    assert len({u.seed for u in added}) == len(added)


def test_expansion_order_ids_and_seeds_are_stable() -> None:
    a = expand_units(load_experiment(TOY))
    b = expand_units(load_experiment(TOY))
    assert [u.unit_id for u in a] == [u.unit_id for u in b]
    assert [(u.condition["mu"], u.replicate) for u in a] == [(0.0, 0), (0.0, 1), (0.0, 2), (1.0, 0), (1.0, 1), (1.0, 2)]
    assert len({u.unit_id for u in a}) == 6 and len({u.seed for u in a}) == 6
    c = expand_units(load_experiment(TOY, seed=8))
    assert {u.seed for u in a}.isdisjoint({u.seed for u in c})
