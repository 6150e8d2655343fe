"""The compiled (numba) Mamdani evaluator agrees with scikit-fuzzy's ControlSystemSimulation and the numpy one."""

import numpy as np
import pytest

from legbots_cli.fuzzy.compiled import REFERENCE_ATOL, CompiledFis
from legbots_cli.fuzzy.rewards import RewardScales, fuzzy6_spec, lambda_of, lambda_spec, reward, reward_one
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
    np.testing.assert_allclose(got, _skfuzzy(spec, ins, 150), atol=REFERENCE_ATOL, rtol=0)
    np.testing.assert_allclose(got, VectorisedFis(spec)(**ins), atol=REFERENCE_ATOL, rtol=0)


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
    fis = CompiledFis(spec)
    np.testing.assert_allclose(fis(**ins), _skfuzzy(spec, ins, 120), atol=REFERENCE_ATOL, rtol=0)
    assert np.array_equal(fis(**ins), [fis.one(ins["a"][i], ins["b"][i]) for i in range(120)])


def test_scalar_and_shape() -> None:
    fis = CompiledFis(lambda_spec())
    out = fis(dx=np.zeros((2, 3)), lam=np.zeros((2, 3)))
    assert out.shape == (2, 3) and np.allclose(out, out.flat[0])
    assert fis(dx=0.01, lam=0.0).shape == ()


@pytest.mark.parametrize("scales", [RewardScales(), RewardScales(forward_m=0.011, tilt_rad=0.3, lambda_full=0.05)])
def test_reward_one_is_the_batched_reward_and_skfuzzy(scales: RewardScales) -> None:
    """The single-call entry the learning uses equals the batched compiled reward bit for bit (same kernel, same
    machine), and scikit-fuzzy within REFERENCE_ATOL (the last bits depend on the CPU)."""
    rng = np.random.default_rng(5)
    k6 = ("dx", "dy", "dz", "tx", "ty", "tz")
    span = {"dx": 3 * scales.forward_m, "dy": 3 * scales.drift_m, "dz": 3 * scales.drift_m}
    x = {k: rng.uniform(-span.get(k, 3 * scales.tilt_rad), span.get(k, 3 * scales.tilt_rad), 120) for k in k6}
    x["dx"][:12] = 0.0  # on grid points and at zero cuts
    x["dy"][:6] = x["dz"][:6] = x["tx"][:6] = x["ty"][:6] = x["tz"][:6] = 0.0
    for kind, spec in (("fuzzy6", fuzzy6_spec(scales)), ("fuzzy_lambda", lambda_spec(scales))):
        one = np.array([reward_one(kind, *(float(x[k][i]) for k in k6), scales) for i in range(120)])
        assert isinstance(reward_one(kind, 0.01, 0.0, 0.0, 0.0, 0.0, 0.0, scales), float)
        assert np.array_equal(one, reward(kind, *(x[k] for k in k6), scales=scales))
        ins = x if kind == "fuzzy6" else {"dx": x["dx"], "lam": lambda_of(*(x[k] for k in k6[1:]))}
        np.testing.assert_allclose(
            one, _skfuzzy(spec, {k: ins[k] for k in spec.input_names()}, 120), atol=REFERENCE_ATOL, rtol=0
        )
    assert reward_one("functional", 0.03, 0.01, 0.0, 0.0, 0.02, 0.0, scales) == float(
        reward("functional", 0.03, 0.01, 0.0, 0.0, 0.02, 0.0, scales)
    )
    with pytest.raises(ValueError):
        reward_one("nope", 0.0, 0.0, 0.0, 0.0, 0.0, 0.0)


def test_one_equals_rows_bit_for_bit() -> None:
    fis = CompiledFis(lambda_spec())
    ins = _random_inputs(fis.spec, np.random.default_rng(8), 200)
    rows = fis(**ins)
    assert np.array_equal(rows, [fis.one(ins["dx"][i], ins["lam"][i]) for i in range(200)])


def test_compiled_and_numpy_agree_within_the_stated_tolerance_not_bit_for_bit_claims() -> None:
    """The numpy reference and the compiled kernel: within REFERENCE_ATOL on every CPU (bit for bit on some only)."""
    for spec in (lambda_spec(), fuzzy6_spec()):
        ins = _random_inputs(spec, np.random.default_rng(0), 2000)
        diff = np.abs(CompiledFis(spec)(**ins) - VectorisedFis(spec)(**ins))
        assert diff.max() <= REFERENCE_ATOL
