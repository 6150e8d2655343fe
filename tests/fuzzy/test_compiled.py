"""The compiled (numba) Mamdani evaluator agrees with scikit-fuzzy's ControlSystemSimulation and the numpy one."""

import numpy as np
import pytest

from legbots_cli.fuzzy.compiled import CompiledFis
from legbots_cli.fuzzy.rewards import RewardScales, fuzzy6_spec, lambda_spec
from legbots_cli.fuzzy.spec import FisSpec, FuzzyVar, Rule, skfuzzy_evaluate, skfuzzy_simulation
from legbots_cli.fuzzy.vectorised import VectorisedFis
from tests.fuzzy.test_vectorised import _random_inputs


def _skfuzzy(spec: FisSpec, ins: dict, n: int) -> np.ndarray:
    sim = skfuzzy_simulation(spec)
    return np.array([skfuzzy_evaluate(sim, spec, {k: ins[k][i] for k in ins}) for i in range(n)])


@pytest.mark.parametrize(
    "make", [fuzzy6_spec, lambda_spec, lambda: fuzzy6_spec(RewardScales(forward_m=0.011, tilt_rad=0.3))]
)
def test_matches_skfuzzy_and_numpy(make) -> None:
    spec = make()
    ins = _random_inputs(spec, np.random.default_rng(99), 150)
    got = CompiledFis(spec)(**ins)
    np.testing.assert_allclose(got, _skfuzzy(spec, ins, 150), atol=1e-12, rtol=0)
    np.testing.assert_allclose(got, VectorisedFis(spec)(**ins), atol=1e-12, rtol=0)


def test_any_shapes_plateaus_and_unordered_overlapping_terms() -> None:
    import skfuzzy as fuzz

    u = np.linspace(0.0, 10.0, 41)
    a = FuzzyVar("a", u, {"lo": fuzz.trapmf(u, [0, 0, 2, 6]), "hi": fuzz.trapmf(u, [3, 7, 10, 10])})
    b = FuzzyVar("b", u, {"lo": fuzz.trimf(u, [0, 0, 10]), "hi": fuzz.trimf(u, [0, 10, 10])})
    y = np.linspace(0.0, 10.0, 51)
    o = FuzzyVar(
        "o",
        y,
        {
            "wide": fuzz.trimf(y, [0, 5, 10]),
            "left": fuzz.trimf(y, [1, 2, 6]),
            "right": fuzz.trapmf(y, [3, 8, 9, 10]),
            "unused": fuzz.trimf(y, [0, 1, 2]),
        },
    )
    spec = FisSpec(
        "generic",
        (a, b),
        o,
        (
            Rule((("a", "lo"), ("b", "lo")), "wide"),
            Rule((("a", "hi"),), "right"),
            Rule((("b", "hi"),), "left"),
            Rule((("a", "lo"), ("b", "hi")), "right"),
        ),
    )
    ins = _random_inputs(spec, np.random.default_rng(3), 120)
    np.testing.assert_allclose(CompiledFis(spec)(**ins), _skfuzzy(spec, ins, 120), atol=1e-12, rtol=0)


def test_scalar_and_shape() -> None:
    fis = CompiledFis(lambda_spec())
    out = fis(dx=np.zeros((2, 3)), lam=np.zeros((2, 3)))
    assert out.shape == (2, 3) and np.allclose(out, out.flat[0])
    assert fis(dx=0.01, lam=0.0).shape == ()
