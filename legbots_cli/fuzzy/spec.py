"""A plain description of a Mamdani fuzzy system (universes, membership arrays, AND-rules) and its scikit-fuzzy build.

The same `FisSpec` feeds two evaluators: scikit-fuzzy's `ControlSystemSimulation` (the oracle, built by
`to_skfuzzy`) and the vectorised numpy evaluator of `legbots_cli.fuzzy.vectorised`. Inference is Mamdani:
AND = min, implication = min (clip), accumulation = max, centroid defuzzification; crisp inputs are
clipped to their universe as scikit-fuzzy does (clip_to_bounds=True).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class FuzzyVar:
    """A linguistic variable: its discretised universe and one membership array per term (same length)."""

    name: str
    universe: np.ndarray
    terms: dict[str, np.ndarray]


@dataclass(frozen=True)
class Rule:
    """IF v1 is t1 AND v2 is t2 ... THEN output is `then`."""

    when: tuple[tuple[str, str], ...]  # (input variable, term) pairs joined by AND (min)
    then: str  # output term


@dataclass(frozen=True)
class FisSpec:
    """A Mamdani system with one output."""

    name: str
    inputs: tuple[FuzzyVar, ...]
    output: FuzzyVar
    rules: tuple[Rule, ...]

    def input_names(self) -> tuple[str, ...]:
        return tuple(v.name for v in self.inputs)


def to_skfuzzy(spec: FisSpec):  # -> skfuzzy.control.ControlSystem
    """Build the scikit-fuzzy ControlSystem of a spec (the reference implementation)."""
    from skfuzzy import control as ctrl

    ants = {}
    for v in spec.inputs:
        a = ctrl.Antecedent(v.universe, v.name)
        for t, mf in v.terms.items():
            a[t] = mf
        ants[v.name] = a
    out = ctrl.Consequent(spec.output.universe, spec.output.name, defuzzify_method="centroid")
    for t, mf in spec.output.terms.items():
        out[t] = mf
    rules = []
    for i, r in enumerate(spec.rules):
        antecedent = None
        for var, term in r.when:
            t = ants[var][term]
            antecedent = t if antecedent is None else (antecedent & t)
        rules.append(ctrl.Rule(antecedent, out[r.then], label=f"r{i}"))
    return ctrl.ControlSystem(rules)


def skfuzzy_simulation(spec: FisSpec):  # -> skfuzzy.control.ControlSystemSimulation
    """A ControlSystemSimulation of the spec, result caching off (each compute is a fresh evaluation)."""
    from skfuzzy import control as ctrl

    return ctrl.ControlSystemSimulation(to_skfuzzy(spec), clip_to_bounds=True, cache=False)


def skfuzzy_evaluate(sim, spec: FisSpec, values: dict[str, float]) -> float:
    """One crisp output from scikit-fuzzy for one input vector."""
    for name in spec.input_names():
        sim.input[name] = float(values[name])
    sim.compute()
    return float(sim.output[spec.output.name])
