"""Units: stable ids, seeds from SeedSequence by position, independent of workers and time."""

from pathlib import Path

import numpy as np

from legbots_cli.config.experiment import load_experiment
from legbots_cli.execution.units import expand_units, unit_seed

TOY = Path(__file__).resolve().parents[1] / "fixtures" / "toy.yaml"


def test_seed_is_child_of_root_by_index() -> None:
    expect = np.random.SeedSequence(7, spawn_key=(3,)).generate_state(2, dtype=np.uint32)
    s = unit_seed(7, 3)
    assert s == int(expect[0]) + (int(expect[1]) << 32)
    assert len({unit_seed(7, i) for i in range(100)}) == 100


def test_expansion_order_ids_and_seeds_are_stable() -> None:
    a = expand_units(load_experiment(TOY))
    b = expand_units(load_experiment(TOY))
    assert [u.unit_id for u in a] == [u.unit_id for u in b]
    assert [(u.condition["mu"], u.replicate) for u in a] == [(0.0, 0), (0.0, 1), (0.0, 2), (1.0, 0), (1.0, 1), (1.0, 2)]
    assert len({u.unit_id for u in a}) == 6 and len({u.seed for u in a}) == 6
    c = expand_units(load_experiment(TOY, seed=8))
    assert {u.seed for u in a}.isdisjoint({u.seed for u in c})
