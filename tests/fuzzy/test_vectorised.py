"""The vectorised Mamdani evaluator agrees with scikit-fuzzy's ControlSystemSimulation to 1e-6."""

import numpy as np
import pytest

from legbots_cli.fuzzy.rewards import RewardScales, fuzzy6_spec, lambda_spec
from legbots_cli.fuzzy.spec import FisSpec, FuzzyVar, Rule, skfuzzy_evaluate, skfuzzy_simulation
from legbots_cli.fuzzy.vectorised import VectorisedFis


def _random_inputs(spec: FisSpec, rng: np.random.Generator, n: int) -> dict[str, np.ndarray]:
    out = {}
    for v in spec.inputs:
        lo, hi = float(v.universe.min()), float(v.universe.max())
        span = hi - lo
        x = rng.uniform(lo - 0.3 * span, hi + 0.3 * span, n)  # some beyond the universe: clipped
        x[: n // 10] = rng.choice(v.universe, n // 10)  # some exactly on grid points
        out[v.name] = x
    return out


@pytest.mark.parametrize(
    "make", [fuzzy6_spec, lambda_spec, lambda: fuzzy6_spec(RewardScales(forward_m=0.011, tilt_rad=0.3))]
)
def test_matches_skfuzzy_on_random_inputs(make) -> None:
    spec = make()
    rng = np.random.default_rng(1234)
    ins = _random_inputs(spec, rng, 150)
    sim = skfuzzy_simulation(spec)
    ref = np.array([skfuzzy_evaluate(sim, spec, {k: ins[k][i] for k in ins}) for i in range(150)])
    got = VectorisedFis(spec)(**ins)
    np.testing.assert_allclose(got, ref, atol=1e-6, rtol=0)


def test_matches_skfuzzy_on_a_generic_system_with_plateaus() -> None:
    u = np.linspace(0.0, 10.0, 41)
    import skfuzzy as fuzz

    a = FuzzyVar("a", u, {"lo": fuzz.trapmf(u, [0, 0, 2, 6]), "hi": fuzz.trapmf(u, [3, 7, 10, 10])})
    b = FuzzyVar("b", u, {"lo": fuzz.trimf(u, [0, 0, 10]), "hi": fuzz.trimf(u, [0, 10, 10])})
    y = np.linspace(-5.0, 5.0, 33)
    o = FuzzyVar(
        "o",
        y,
        {
            "neg": fuzz.trapmf(y, [-5, -5, -3, 0]),
            "mid": fuzz.trapmf(y, [-2, -1, 1, 2]),
            "pos": fuzz.trimf(y, [0, 5, 5]),
        },
    )
    spec = FisSpec(
        "generic",
        (a, b),
        o,
        (
            Rule((("a", "lo"), ("b", "lo")), "neg"),
            Rule((("a", "hi"),), "pos"),
            Rule((("b", "hi"),), "mid"),
            Rule((("a", "lo"), ("b", "hi")), "pos"),
        ),
    )
    rng = np.random.default_rng(5)
    ins = _random_inputs(spec, rng, 120)
    sim = skfuzzy_simulation(spec)
    ref = np.array([skfuzzy_evaluate(sim, spec, {k: ins[k][i] for k in ins}) for i in range(120)])
    np.testing.assert_allclose(VectorisedFis(spec)(**ins), ref, atol=1e-6, rtol=0)


def test_scalar_and_shape() -> None:
    fis = VectorisedFis(lambda_spec())
    out = fis(dx=np.zeros((2, 3)), lam=np.zeros((2, 3)))
    assert out.shape == (2, 3)
    assert np.allclose(out, out.flat[0])


def test_matches_skfuzzy_when_terms_overlap_out_of_order() -> None:
    """Wide, overlapping output terms (not ordered along the universe): the evaluator falls back to sorting."""
    import skfuzzy as fuzz

    u = np.linspace(0.0, 1.0, 21)
    a = FuzzyVar("a", u, {"lo": fuzz.trimf(u, [0, 0, 1]), "hi": fuzz.trimf(u, [0, 1, 1])})
    y = np.linspace(0.0, 10.0, 51)
    o = FuzzyVar(
        "o",
        y,
        {"wide": fuzz.trimf(y, [0, 5, 10]), "left": fuzz.trimf(y, [1, 2, 6]), "right": fuzz.trapmf(y, [3, 8, 9, 10])},
    )
    spec = FisSpec(
        "overlap", (a,), o, (Rule((("a", "lo"),), "wide"), Rule((("a", "hi"),), "right"), Rule((("a", "lo"),), "left"))
    )
    fis = VectorisedFis(spec)
    assert not fis.ordered
    assert VectorisedFis(lambda_spec()).ordered
    rng = np.random.default_rng(8)
    ins = _random_inputs(spec, rng, 80)
    sim = skfuzzy_simulation(spec)
    ref = np.array([skfuzzy_evaluate(sim, spec, {"a": ins["a"][i]}) for i in range(80)])
    np.testing.assert_allclose(fis(**ins), ref, atol=1e-6, rtol=0)
