"""Sea-star behaviours (Prihastono et al. 2012, seed 000): stop, obstacle avoidance and target search by FQL, wander.

Each behaviour maps sensor readings to the paper's normalised response (its Fig. 6): a control vector
(forward, lateral, turn) for the SeaStarCommand, each in [-1, 1] (turn > 0 counter-clockwise), and an activation
level in [0, 1].  Pure functions and small learners; no pybullet.

Rewards, as printed (seed 000, eqs. 8 and 9; the sensors read 0..1024, 0 = far / dark, 1024 = touching / bright):

    OA-FQL (8):  r = -1 if a collision or d_s > 1000;  0 if d_s > d_k (= 300);  +1 otherwise
                 d_s = the largest IR reading while the action runs (the text's "shortest distance": on this scale
                 the nearest obstacle gives the largest reading)
    TS-FQL (9):  r = -1 if d_s < 300;  0 if d_s < 800;  +1 otherwise
                 d_s = the largest light reading while the action runs

The action sets are reconstructions (the paper lists 4 of its "five" and 7 of its "ten"; see OA_ACTIONS and
TS_ACTIONS in legbots_cli.signals.seastar, re-exported here).  The FQL learner is legbots_cli.learning.fuzzy_q (Glorennec & Jouffe 1997).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from legbots_cli.behaviors.wander import WanderState
from legbots_cli.coordination.competitive import competitive_vector
from legbots_cli.coordination.hybrid import hierarchy_vector
from legbots_cli.learning.fuzzy_q import FQLSettings, FQLSystem, Partition
from legbots_cli.signals.seastar import OA_ACTIONS as OA_ACTIONS  # re-exported: the old import path
from legbots_cli.signals.seastar import TS_ACTIONS as TS_ACTIONS
from legbots_cli.signals.seastar import SeaAction

SENSOR_MAX: float = 1024.0  # IR and light full scale (the paper's 0..1024), counts
D_K: float = 300.0  # eq. (8): an IR reading above this is "near" (reward 0), counts
D_COLLIDE: float = 1000.0  # eq. (8): an IR reading above this counts as a collision (reward -1), counts
LIGHT_LOW: float = 300.0  # eq. (9): a largest light reading below this is punished (-1), counts
LIGHT_HIGH: float = 800.0  # eq. (9): ... at or above this rewarded (+1), in between 0, counts


def oa_reward(d_s: float, collided: bool = False, d_k: float = D_K, d_collide: float = D_COLLIDE) -> float:
    """Eq. (8) as printed: -1 on a collision or d_s > 1000, 0 if d_s > d_k, else +1 (d_s: largest IR reading)."""
    if collided or d_s > d_collide:
        return -1.0
    if d_s > d_k:
        return 0.0
    return 1.0


def ts_reward(d_s: float, low: float = LIGHT_LOW, high: float = LIGHT_HIGH) -> float:
    """Eq. (9) as printed: -1 if d_s < 300, 0 if d_s < 800, else +1 (d_s: largest light reading)."""
    if d_s < low:
        return -1.0
    if d_s < high:
        return 0.0
    return 1.0


# Fuzzy partitions (assumed; the paper gives none): three triangular sets per sensor whose centres sit at the
# thresholds of the behaviour's own reward, so each rule's region matches one reward case.
IR_CENTRES: tuple[float, ...] = (0.0, D_K, D_COLLIDE)  # far / near / very near, IR counts
IR_LABELS: tuple[str, ...] = ("far", "near", "very_near")
LIGHT_AMBIENT: float = 150.0  # the cluttered arena's ambient light (arenas/cluttered.yaml), counts
# 9c: "dark" is centred at the ambient reading, not at 0: a light sensor never reads below ambient, so with a set at 0
# every reading far from the lamp fired dark and dim in the same ratio on both sides and the 9 rules could hardly
# tell "lamp to the left" from "lamp to the right".
LIGHT_CENTRES: tuple[float, ...] = (LIGHT_AMBIENT, LIGHT_LOW, LIGHT_HIGH)  # dark / dim / bright, light counts
LIGHT_LABELS: tuple[str, ...] = ("dark", "dim", "bright")


@dataclass(frozen=True)
class SeaResponse:
    """A behaviour's normalised response: control vector (forward, lateral, turn) and activation in [0, 1]."""

    command: tuple[float, float, float]
    activation: float

    def __post_init__(self) -> None:
        if not 0.0 <= self.activation <= 1.0:
            raise ValueError(f"activation must be in [0, 1], got {self.activation}")


SEA_INACTIVE = SeaResponse((0.0, 0.0, 0.0), 0.0)


def ramp(x: float, lo: float, hi: float) -> float:
    """0 at or below lo, 1 at or above hi, linear in between."""
    if x <= lo:
        return 0.0
    if x >= hi:
        return 1.0
    return (x - lo) / (hi - lo)


@dataclass(frozen=True)
class StopSettings:
    """Stop's two cues (behaviors.seastar_stop chooses one): the light 'very near' (the largest light reading at or
    above `very_near`, counts) or registration 1's floor disc (the body centre within arrive_radius_m, m)."""

    arrive_radius_m: float = 0.3
    very_near: float = LIGHT_HIGH


def on_target_mat(body_xy: tuple[float, float], lamp_xy: tuple[float, float], s: StopSettings) -> bool:
    """Registration 1's floor cue of stop (ours, issue 20; an assumption): the lamp stands in a painted disc of radius
    arrive_radius_m, and a downward-looking reflectance sensor under the body centre sees the paint once the centre
    is inside it (as the 30 cm candle circle of the Trinity College fire-fighting robot contest)."""
    return math.hypot(body_xy[0] - lamp_xy[0], body_xy[1] - lamp_xy[1]) <= s.arrive_radius_m


def light_very_near(light: np.ndarray, s: StopSettings) -> bool:
    """Stop's light cue (issue 33): the largest light reading is 'very near' the light, at or above eq. (9)'s
    upper threshold, the band in which (9) rewards (+1).  NXT paper 001's stop: "IF light sensors is very near with
    candle light THEN robot is stop"; 000 (line 23): stop has the highest priority."""
    return float(np.max(light)) >= s.very_near


def stop(on_target: bool) -> SeaResponse:
    """Stop (highest priority; seed 000: "stop" = target reached): zero command, fully active once its cue fires
    (light_very_near, or registration 1's on_target_mat), otherwise inactive."""
    return SeaResponse((0.0, 0.0, 0.0), 1.0 if on_target else 0.0)


IR_NOISE_FLOOR: float = (
    24.0  # 3 x the IR noise sd (sim/ir.py IRModel.noise_counts, 8 counts): nothing seen below, counts
)
LIGHT_SEEN: float = 160.0  # the cluttered arena's ambient 150 + 5 noise sd (2 counts): the light not seen below, counts


@dataclass(frozen=True)
class OASettings:
    """Activation of obstacle avoidance over the largest IR reading (counts): 0 up to `ir_on`, then proportional
    to the reading above it, 1 at `ir_full`."""

    ir_on: float = IR_NOISE_FLOOR  # the sensor's noise floor: below it nothing is seen
    ir_full: float = SENSOR_MAX  # "the 1024 value means that the robot has collided the object" (000)


def oa_activation(ir: np.ndarray, s: OASettings) -> float:
    """Seed 000 (after eq. 8): "The value of activation parameter is proportional to the distance between the
    sensors and the obstacle" - read as proportional to the nearness reading (the IR count grows as the obstacle
    nears): a linear ramp of max(ir) from the noise floor to full scale (issue 33; was a 300-600 count step)."""
    return ramp(float(np.max(ir)), s.ir_on, s.ir_full)


@dataclass(frozen=True)
class TSSettings:
    """Activation of target search over the largest light reading (counts): 0 up to `light_on`, then linear in
    the reading, 1 at `light_full`."""

    light_on: float = LIGHT_SEEN  # the light is not seen below this
    light_full: float = SENSOR_MAX  # the sensor's full scale


def ts_activation(light: np.ndarray, s: TSSettings) -> float:
    """Graded with the brightest light reading (issue 33, by analogy with OA's "proportional" activation; the paper
    states no TS activation): a linear ramp of max(light) from 'not seen' to full scale (was a 160-200 count step,
    1 whenever the lamp was in view)."""
    return ramp(float(np.max(light)), s.light_on, s.light_full)


@dataclass(frozen=True)
class SeaWanderSettings:
    """Wander: forward at `speed` with a random turn in [-turn_max, turn_max] redrawn every period_s."""

    speed: float = 0.8
    turn_max: float = 0.5
    period_s: float = 4.0


def wander(state: WanderState, s: SeaWanderSettings, idle: bool = True) -> SeaResponse:
    """Lowest priority (state from behaviors.wander.wander_update): fully active while `idle` (issue 33: no other
    behaviour responds, so it fills in only where none does; registration 1: always, idle=True every iteration)."""
    return SeaResponse((s.speed, 0.0, state.turn), 1.0 if idle else 0.0)


@dataclass(frozen=True)
class Proposal:
    """What an FQL behaviour proposes at one control step: firing strengths, chosen actions, its response."""

    phi: np.ndarray
    chosen: np.ndarray  # per rule, the chosen candidate action (-1: rule not firing)
    response: SeaResponse


@dataclass
class FQLBehavior:
    """A learned behaviour: an FQL system over its sensor inputs, with the transition waiting for its reward.

    Per FQL iteration the task calls `observe(reward, x_next)` (closes the pending transition, if any),
    `propose(x, activation, rng)`, and `commit(proposal)` when the coordinator let the response contribute."""

    name: str
    system: FQLSystem
    action_names: tuple[str, ...]
    pending: Proposal | None = field(default=None, init=False)
    pending_weight: float = field(default=1.0, init=False)

    @classmethod
    def create(
        cls,
        name: str,
        partitions: Sequence[Partition],
        actions: Sequence[SeaAction],
        settings: FQLSettings,
    ) -> FQLBehavior:
        acts = np.array([a.bounded().vector for a in actions], dtype=np.float64)
        return cls(name, FQLSystem.create(partitions, acts, settings), tuple(a.name for a in actions))

    def propose(self, x: Sequence[float] | np.ndarray, activation: float, rng: np.random.Generator) -> Proposal:
        """Per-rule epsilon-greedy choice and the inferred command; no draw (and INACTIVE) when activation is 0."""
        phi = self.system.firing(x)
        if activation <= 0.0:
            return Proposal(phi, np.full(phi.size, -1, dtype=np.int64), SEA_INACTIVE)
        chosen = self.system.learner.select(phi, rng)
        v = np.clip(self.system.inferred_action(phi, chosen), -1.0, 1.0)
        return Proposal(phi, chosen, SeaResponse((float(v[0]), float(v[1]), float(v[2])), float(activation)))

    def commit(self, proposal: Proposal, weight: float = 1.0) -> None:
        """The coordinator applied (part of) this response: learn from its outcome at the next observe, with the
        step scaled by `weight`, the response's share of the executed command (its contribution, clipped to 1)."""
        self.pending = proposal
        self.pending_weight = min(1.0, max(0.0, float(weight)))

    def observe(
        self, reward: float, x_next: Sequence[float] | np.ndarray, terminal: bool = False, terminal_value: float = 0.0
    ) -> float | None:
        """One FQL update of the pending transition; returns the TD error, None when nothing was pending.  At a
        terminal state the update bootstraps on `terminal_value` (behaviors.seastar_stop.terminal_value)."""
        if self.pending is None:
            return None
        p, self.pending = self.pending, None
        return self.system.learner.update(
            p.phi, p.chosen, reward, self.system.firing(x_next), terminal, self.pending_weight, terminal_value
        )

    def drop(self) -> None:
        """Forget the pending transition (episode cut off before its outcome was seen)."""
        self.pending = None
        self.system.learner.reset_traces()

    def dominant_action(self, proposal: Proposal) -> int:
        """The chosen action of the most strongly firing rule (the action logged for the step)."""
        if not np.any(proposal.chosen >= 0):
            return -1
        return int(proposal.chosen[int(np.argmax(np.where(proposal.chosen >= 0, proposal.phi, -1.0)))])


def oa_partitions() -> tuple[Partition, ...]:
    """OA-FQL inputs: the three IR sensors [ir_left, ir_front, ir_right], 3 sets each (27 rules)."""
    return tuple(Partition(n, IR_CENTRES, IR_LABELS) for n in ("ir_left", "ir_front", "ir_right"))


def ts_partitions() -> tuple[Partition, ...]:
    """TS-FQL inputs: the two light sensors [light_left, light_right], 3 sets each (9 rules)."""
    return tuple(Partition(n, LIGHT_CENTRES, LIGHT_LABELS) for n in ("light_left", "light_right"))


def monolithic_partitions() -> tuple[Partition, ...]:
    """One FQL over all five inputs [ir_left, ir_front, ir_right, light_left, light_right]: 3^5 = 243 rules, the same
    sets as OA-FQL's and TS-FQL's (the comparison the paper's introduction makes: one learner over every input
    meets the curse of dimensionality that behaviour decomposition avoids)."""
    return oa_partitions() + ts_partitions()


def monolithic_actions(oa: Sequence[SeaAction], ts: Sequence[SeaAction]) -> tuple[SeaAction, ...]:
    """The union of the two behaviours' action sets, named oa_* / ts_*; a TS action whose command equals an OA one
    (move_forward) is kept once, so nothing is offered twice (14 actions with the default sets)."""
    seen = {a.vector for a in oa}
    out = [SeaAction("oa_" + a.name, *a.vector) for a in oa]
    out += [SeaAction("ts_" + a.name, *a.vector) for a in ts if a.vector not in seen]
    return tuple(out)


def monolithic_activation(a_oa: float, a_ts: float) -> float:
    """The monolithic learner's activation (issue 20, like-for-like): active wherever either behaviour would be,
    max(a_OA, a_TS), so stop and wander share the hierarchy with it as with the two behaviours."""
    return max(a_oa, a_ts)


def monolithic_reward(r_oa: float, r_ts: float) -> float:
    """The monolithic learner's reward: eq. (8) + eq. (9) of the same iteration (each behaviour's own signal,
    summed, so it is told everything the two behaviours are told together)."""
    return r_oa + r_ts


@dataclass(frozen=True)
class Coordinated:
    """A coordinator's output: the command, its activation and each behaviour's contribution coefficient."""

    command: np.ndarray  # (forward, lateral, turn)
    activation: float
    contributions: dict[str, float]

    @property
    def leader(self) -> str:
        """The behaviour with the largest contribution ('none' when nothing is active)."""
        if not self.contributions or max(self.contributions.values()) <= 0.0:
            return "none"
        return max(self.contributions, key=lambda k: self.contributions[k])


def coordinate(kind: str, ordered: Sequence[tuple[str, SeaResponse]], k: int = 1) -> Coordinated:
    """Hybrid (Carreras hierarchy, k) or competitive coordination of responses given highest priority first."""
    vecs = [np.asarray(r.command, dtype=np.float64) for _, r in ordered]
    acts = [r.activation for _, r in ordered]
    if kind == "hybrid":
        v, a, c = hierarchy_vector(vecs, acts, k)
    elif kind == "competitive":
        v, a, c = competitive_vector(vecs, acts)
    else:
        raise ValueError(f"unknown coordinator {kind!r}; hybrid or competitive")
    return Coordinated(v, a, {name: float(ci) for (name, _), ci in zip(ordered, c, strict=True)})
