"""Q-learning behaviours (Wicaksono et al. 2011, secs. 2.2, 2.3, 3.1, Fig. 7): state and reward designs, learner.

State design (sec. 3.1, the same for both behaviours), from two near/far flags:
    0: far on the left and on the right      1: near on the left, far on the right
    2: far on the left, near on the right    3: near on the left and on the right
Rewards (sec. 3.1; signs from the second extraction 002, sec. 3.1, which keeps the minus signs):
    obstacle avoidance:  +2 not very near on either side, -1 very near on one side only, -2 very near on both
    search target:       +4 very near on both sides,      -1 very near on one side only, -2 very near on neither
"Near" / "very near" mean a short ultrasonic range (cm, below a threshold) for obstacles and a bright light
reading (raw counts, above a threshold) for the candle.  The learner is Watkins' one-step Q-learning (sec. 2.2
pseudocode; legbots_cli.learning.q_learning): Q(s,a) <- Q(s,a) + alpha [r + gamma max_a' Q(s',a') - Q(s,a)],
applied online, one update per learning iteration (the task holds an action for one iteration).

Where the behaviour acts:
- as a layer of the Fig. 7 subsumption robot (the paper's, sec. 3.1 pseudo-code after Fig. 7; 002 p. 477: "IF
  distance sensors is near the obstacle THEN robot learns to avoid the obstacle ELSE ... Robot is wandering
  everywhere"; used in secs. 4.4-4.7): released in states 1-3; in state 0 it hands control down to the layers
  below.  It still learns the value of state 0: each iteration the lower layers drive in state 0 is a "hand-off"
  transition (action -1) whose reward moves every entry of Q(0, .) towards r + gamma max Q(s', .) (a TD(0)
  evaluation of the lower layers' policy), so the bootstrap max Q(0, .) is learned, never a frozen zero.
- everywhere (`everywhere=True`, the task's `scope: alone`): NOT the paper's, kept only to compare: released in all
  four states, so it acts and learns in state 0 too.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from legbots_cli.behaviors.readings import Readings
from legbots_cli.coordination.types import INACTIVE, Response
from legbots_cli.learning.policies import select_action
from legbots_cli.learning.q_learning import QLearner

N_STATES: int = 4
STATE_NAMES: tuple[str, ...] = ("far both", "near left", "near right", "near both")
AVOID_REWARDS: tuple[float, float, float] = (2.0, -1.0, -2.0)  # none / one side / both sides very near (sec. 3.1)
SEARCH_REWARDS: tuple[float, float, float] = (4.0, -1.0, -2.0)  # both / one side / neither very near (sec. 3.1)


def pair_state(left_near: bool, right_near: bool) -> int:
    """The sec. 3.1 state number of a (left, right) pair of near flags: 0, 1 (left), 2 (right) or 3 (both)."""
    return int(bool(left_near)) + 2 * int(bool(right_near))


@dataclass(frozen=True)
class AvoidDesign:
    """Ultrasonic thresholds of the obstacle-avoidance state and reward (the paper gives no numbers)."""

    near_cm: float = 30.0  # a range below this is "near" (state), cm
    very_near_cm: float = 15.0  # a range below this is "very near" (reward), cm

    def state(self, r: Readings) -> int:
        """State 0-3 from which ultrasonic sensor reads an obstacle nearer than near_cm."""
        return pair_state(r.us_left_cm < self.near_cm, r.us_right_cm < self.near_cm)

    def reward(self, r: Readings) -> float:
        """+2 / -1 / -2 for no / one / both ultrasonic ranges below very_near_cm."""
        n_very = int(r.us_left_cm < self.very_near_cm) + int(r.us_right_cm < self.very_near_cm)
        return AVOID_REWARDS[n_very]


@dataclass(frozen=True)
class SearchDesign:
    """Light thresholds of the search-target state and reward (raw 0-1024 counts; the paper gives no numbers)."""

    near_level: float = 230.0  # a reading above this is "near" the candle (state)
    very_near_level: float = 330.0  # a reading above this is "very near" the candle (reward)

    def state(self, r: Readings) -> int:
        """State 0-3 from which light sensor reads the candle brighter than near_level."""
        return pair_state(r.light_left > self.near_level, r.light_right > self.near_level)

    def reward(self, r: Readings) -> float:
        """+4 / -1 / -2 for both / one / neither light reading above very_near_level."""
        n_very = int(r.light_left > self.very_near_level) + int(r.light_right > self.very_near_level)
        return SEARCH_REWARDS[2 - n_very]


@dataclass(frozen=True)
class QAction:
    """One discrete action of a learned behaviour: a motor vector (fractions of the top wheel speed)."""

    name: str
    v: float  # forward command, [-1, 1]
    omega: float  # turn command, [-1, 1], > 0 turns left


@dataclass(frozen=True)
class Transition:
    """One applied Q update: s --a--> s' with reward r, and the TD change it made."""

    state: int
    action: int
    reward: float
    next_state: int
    delta: float


@dataclass
class QBehavior:
    """A learned behaviour: a Q-table over the 4 states x the actions, a policy, and the pending transition.

    Per control step the task calls `observe(state, reward)` (closes the previous step's transition, if this
    behaviour drove then), `propose(state, rng)` (its response if released), and after arbitration
    `commit(state, action)` when the coordinator applied this behaviour's response.
    """

    name: str
    actions: Sequence[QAction]
    learner: QLearner
    policy: str = "greedy"  # one of legbots_cli.learning.policies.POLICIES
    epsilon: float = 0.1  # for epsilon-greedy
    beta: float = 1.0  # for softmax (1 / temperature)
    everywhere: bool = False  # released in all four states (not the paper's) rather than in states 1-3 (Fig. 7)
    tie_break: str = "random"  # greedy ties: "random" (uniform, a draw) or "first" (the first action in the
    #   program's order, no draw: an NXC argmax loop `if (Q[s][i] > best)` keeps the first maximum)
    pending: tuple[int, int] | None = field(default=None, init=False)
    t: int = field(default=0, init=False)  # updates applied so far (UCB's t)

    @classmethod
    def create(
        cls,
        name: str,
        actions: Sequence[QAction],
        alpha: float,
        gamma: float,
        q_init: float = 0.0,
        policy: str = "greedy",
        epsilon: float = 0.1,
        beta: float = 1.0,
        everywhere: bool = False,
        tie_break: str = "random",
    ) -> QBehavior:
        """A behaviour with a fresh Q-table (all entries q_init)."""
        if not actions:
            raise ValueError("a learned behaviour needs at least one action")
        return cls(
            name,
            tuple(actions),
            QLearner(N_STATES, len(actions), alpha, gamma, q_init),
            policy,
            epsilon,
            beta,
            everywhere,
            tie_break,
        )

    def released(self, state: int) -> bool:
        """As a Fig. 7 layer (the paper's): in states 1-3 (something near on one side at least); everywhere: all."""
        return self.everywhere or state != 0

    def observe(self, state: int, reward: float, terminal: bool = False) -> Transition | None:
        """Close the pending transition with the newly observed state and reward: one Watkins update.

        A hand-off transition (action -1: the lower layers drove) updates every entry of Q(s, .) alike.
        """
        if self.pending is None:
            return None
        s, a = self.pending
        self.pending = None
        if a < 0:
            ql = self.learner
            target = reward + (0.0 if terminal else ql.gamma * ql.max_q(state))
            old = float(ql.q[s, 0])
            ql.q[s] += ql.alpha * (target - ql.q[s])
            delta = float(ql.q[s, 0]) - old
        else:
            delta = self.learner.update(s, a, reward, state, terminal=terminal)
        self.t += 1
        return Transition(s, a, reward, state, delta)

    def propose(self, state: int, rng: np.random.Generator) -> tuple[int, Response]:
        """The action the policy picks in `state` and its motor vector; (-1, INACTIVE) when not released."""
        if not self.released(state):
            return -1, INACTIVE
        values = self.learner.q[state]
        if self.policy == "greedy" and self.tie_break == "first":
            a = int(np.argmax(values))  # the first maximum in the actions' order; no draw
            act = self.actions[a]
            return a, Response(v=act.v, omega=act.omega, activation=1.0)
        a = select_action(
            self.policy,
            values,
            rng,
            epsilon=self.epsilon,
            beta=self.beta,
            counts=self.learner.visits[state],
            t=self.t + 1,
        )
        act = self.actions[a]
        return a, Response(v=act.v, omega=act.omega, activation=1.0)

    def commit(self, state: int, action: int) -> None:
        """Record that the coordinator applied `action` in `state` (its outcome is observed next iteration)."""
        self.pending = (state, action)

    def hand_off(self, state: int) -> None:
        """Record that the lower layers drive in the unreleased `state` this iteration (learned as action -1)."""
        if self.released(state):
            raise ValueError(f"{self.name} is released in state {state}: it acts there itself")
        self.pending = (state, -1)

    def drop(self) -> None:
        """Forget a pending transition without learning from it (e.g. a trial cut off by its timeout)."""
        self.pending = None
