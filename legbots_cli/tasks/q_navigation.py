"""Q-learning navigation task (Wicaksono et al. 2011, secs. 2.3, 3.1, 4.4-4.7, Fig. 7): an NXT robot runs a sequence
of trials under subsumption with learned obstacle avoidance and/or learned search target; one unit = one robot.

The Q-tables carry over from trial to trial within a unit (the robot keeps its memory; a person puts it back at
its home pose between trials).  Trial end: `goal: line` - the obstacle task is finished when the robot's axle
midpoint has advanced `goal_distance_m` along the home heading (a goal line past the obstacle), or (only with
`lower_layers: hierarchy`) the stop behaviour fires at the candle beyond it; `goal: candle` - finished when stop
fires (with `lower_layers: wander`, when a light sensor reads the stop level: the candle reached).  Otherwise the
trial ends unfinished at `timeout_s`, or earlier when it is stuck against a wall or obstacle (in contact for the
last `stall_s` while its axle moved less than `stall_m`: the experimenter lifts a robot that keeps pushing).

One learning iteration (sec. 2.2: choose a, take it, observe r and s') holds the chosen action until the learner's
state changes or for `iteration_s`, whichever comes first (sensing every `control_period_s`); the reward is that
of the readings that close the iteration.  `scope: layer` (the paper's, in every Q experiment: the Fig. 7
pseudo-code of 001 sec. 3.1 / 002 p. 477, "IF distance sensors is near the obstacle THEN robot learns to avoid the
obstacle ELSE {... stop ... / IF light sensors is near with candle light THEN robot learns to move toward candle
light / ELSE Robot is wandering everywhere}") - the learner is released in states 1-3 only and learns Q(0, .) from
the iterations the lower layers drive in state 0 (legbots_cli.behaviors.q_behaviors).  Which lower layers:
`lower_layers: wander` (secs. 4.4-4.6, one behaviour learned alone, "Q learning is applied in obstacle avoidance /
search target behavior only") - wander alone, and no fixed avoid, stop or search target anywhere;
`lower_layers: hierarchy` (sec. 4.7) - the full Fig. 7 subsumption (fixed avoid > stop > search target > wander
wherever the layer is not the learned one).
`scope: alone` is not the paper's (kept to compare): the learner acts in all four states.  The robot reads its
ultrasonic sensors through a RangeLatch: an echo lost right after a near reading, or a side touching a solid, reads
0 cm, so a bump is very near (reward -1 or -2), never the +2 of "no echo".

Structure: a trial is `reset_trial` (a `TrialState`), then `step(state, rng)` once per control step until it
returns True, then `finish_trial` (its rows); the physical half of a step (`nxt_scene.sense` / `drive`) is what
`legbots/NxtCandle-v0` steps.  Draws from the unit's generator, per trial: the start offset (3, only with
`start_ahead_m`), the start jitter (3), then per control step the sensors, wander's redraw (when due) and the
policies of the iterations opened at that step (none for greedy with `tie_break: first`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import pandas as pd

from legbots_cli.behaviors import (
    AvoidSettings,
    Readings,
    SeekSettings,
    StopSettings,
    WanderSettings,
    WanderState,
    avoid,
    seek,
    stop,
    wander,
    wander_update,
)
from legbots_cli.behaviors.q_behaviors import AvoidDesign, QAction, QBehavior, SearchDesign, Transition
from legbots_cli.config.arena import Arena, load_arena
from legbots_cli.contracts import StepHook, Unit, UnitContext, UnitOutput, npy_blob
from legbots_cli.coordination.subsumption import subsumption
from legbots_cli.coordination.types import INACTIVE, Decision, Response
from legbots_cli.sim.geometry import Pose2D
from legbots_cli.sim.world import World, WorldSettings
from legbots_cli.tasks.nxt_scene import NxtBody, drive, heading_progress_m, place_nxt, sense
from legbots_cli.tasks.params.nxt import QNavigationParams as Params

STALL_YAW_RAD: float = 0.3  # a robot turning more than this over stall_s is not stuck (it pivots free), rad
LEARNED_LAYER: dict[str, str] = {"avoid": "avoid", "search": "seek"}  # learn mode -> subsumption layer it replaces
SECONDS_PER_COST: float = 3.0  # s per unit of cost, an upper bound: execution/timeouts.py
# measured: a trial: quick up to 2.8 s, paper 1.0 s on average


def episodes(params: Params) -> int:
    """One progress tick per trial."""
    return params.n_trials


def learned_layers(params: Params) -> tuple[str, ...]:
    """Subsumption layers that learn, in priority order: ('avoid',), ('seek',), both or none."""
    modes = {"none": (), "avoid": ("avoid",), "search": ("search",), "both": ("avoid", "search")}[params.learn]
    return tuple(LEARNED_LAYER[m] for m in modes)


def make_learners(params: Params) -> dict[str, QBehavior]:
    """Fresh learned behaviours keyed by the layer they replace (one Q-table each, all entries q_init)."""
    out: dict[str, QBehavior] = {}
    for layer in learned_layers(params):
        specs = params.avoid_actions if layer == "avoid" else params.search_actions
        out[layer] = QBehavior.create(
            layer,
            [QAction(a.name, a.v, a.omega) for a in specs],
            params.alpha,
            params.gamma,
            params.q_init,
            params.policy,
            params.epsilon,
            params.softmax_beta,
            everywhere=params.scope == "alone",
            tie_break=params.tie_break,
        )
    return out


class Designs:
    """State/reward designs and fixed-behaviour settings derived from the parameters."""

    def __init__(self, p: Params) -> None:
        """The sec. 3.1 state/reward designs and the fixed behaviours' settings of `p`."""
        self.avoid = AvoidDesign(p.us_near_cm, p.us_very_near_cm)
        self.search = SearchDesign(p.light_near, p.light_very_near)
        self.avoid_fixed = AvoidSettings(p.us_near_cm, p.us_very_near_cm, p.avoid_speed, p.avoid_turn)
        self.stop = StopSettings(p.light_stop)
        self.seek_fixed = SeekSettings(p.light_near, p.cruise_speed, p.seek_turn_gain)
        self.wander = WanderSettings(p.cruise_speed, p.wander_turn_max, p.wander_period_s)

    def of(self, layer: str) -> AvoidDesign | SearchDesign:
        """The state/reward design of a learned layer."""
        return self.avoid if layer == "avoid" else self.search


@dataclass
class _Iteration:
    """An open learning iteration: the state it started in, the held action (-1: hand-off), its first step."""

    state: int
    action: int
    k0: int
    name: str  # the action's name, or the lower behaviour that drove a hand-off


class Tally:
    """Per-unit learning counters that run across trials: iterations and accumulated reward per layer."""

    def __init__(self, layers: tuple[str, ...]) -> None:
        """Zero counters for each learned layer."""
        self.iterations = {k: 0 for k in layers}
        self.cumulative = {k: 0.0 for k in layers}


@dataclass(frozen=True)
class Timing:
    """A trial's control-step counts: action hold, logging, timeout and stall."""

    it_steps: int  # control steps an action is held at most (one learning iteration)
    log_every: int  # every log_every-th control step goes to the steps table
    max_steps: int  # the last control step index (timeout)
    stall_steps: int  # control steps of contact that may mean stuck (0: no stall check)

    @classmethod
    def of(cls, p: Params, period_s: float) -> Timing:
        """The counts of `p` at a control period of `period_s` (a whole number of physics steps)."""
        return cls(
            max(1, round(p.iteration_s / period_s)),
            max(1, round(p.log_period_s / period_s)),
            int(math.ceil(p.timeout_s / period_s)),
            int(math.ceil(p.stall_s / period_s)) if p.stall_s > 0 else 0,
        )


@dataclass
class TrialState:
    """One trial in progress: the robot in its scene, the learners' open iterations, the trial's counters and rows."""

    trial: int
    params: Params
    arena: Arena
    dz: Designs
    timing: Timing
    body: NxtBody
    learners: dict[str, QBehavior]  # shared with the unit's other trials (the Q-tables carry over)
    tally: Tally  # the unit's counters (carry over too)
    goal_ref: Pose2D  # the home pose without jitter: the goal line's origin and heading
    wstate: WanderState = field(default_factory=WanderState)
    k: int = 0  # index of the current control step
    done: bool = False
    success: bool = False
    how: str = "timeout"  # candle | goal_line | stalled | timeout
    t_finish: float = math.nan
    trace: list[Pose2D] = field(default_factory=list)  # axle pose of every control step (the stall check)
    steps: list[dict[str, Any]] = field(default_factory=list)
    learning: list[dict[str, Any]] = field(default_factory=list)
    trial_iter: dict[str, int] = field(default_factory=dict)
    trial_reward: dict[str, float] = field(default_factory=dict)
    collided_since: dict[str, bool] = field(default_factory=dict)  # a collision onset during the open iteration
    iteration: dict[str, _Iteration] = field(default_factory=dict)  # open learning iteration per learned layer

    @property
    def single(self) -> bool:
        """One behaviour learned alone (`lower_layers: wander`): only the learner and wander drive."""
        return self.params.lower_layers == "wander"


@dataclass(frozen=True)
class _Look:
    """What a control step's readings say before anything drives: learner states, releasers, the trial end."""

    t: float  # time since the trial started, s
    r: Readings
    stop_reading: Response  # the candle read very near (stop's releaser)
    stop_resp: Response  # stop as a subsumption layer (inactive when one behaviour is learned alone)
    states: dict[str, int]  # each learner's state (001 sec. 3.1 designs)
    fixed_avoid: Response
    avoid_drives: bool  # the avoid layer takes the wheels this step
    above: dict[str, bool]  # a layer above the learner (Fig. 7: avoid > stop > seek > wander) takes the wheels
    at_candle: bool  # the trial ends at the candle on these readings


def reset_trial(
    world: World,
    trial: int,
    p: Params,
    arena: Arena,
    learners: dict[str, QBehavior],
    tally: Tally,
    rng: np.random.Generator,
) -> TrialState:
    """Start trial `trial`: the robot placed at its jittered home in a fresh scene (3 draws from rng), or, with
    `start_ahead_m`, at a start drawn in front of the home first (3 more draws before those: `trial_start`)."""
    home = arena.homes[p.home]
    body = place_nxt(world, trial_start(arena, p, rng), p, rng)
    return TrialState(
        trial,
        p,
        arena,
        Designs(p),
        Timing.of(p, body.period_s),
        body,
        learners,
        tally,
        Pose2D(home.x_m, home.y_m, home.heading_rad),
        trial_iter={k: 0 for k in learners},
        trial_reward={k: 0.0 for k in learners},
        collided_since={k: False for k in learners},
    )


def trial_start(arena: Arena, p: Params, rng: np.random.Generator) -> Arena:
    """The arena with this trial's start as its home: `p.home` moved ahead along its heading by U[start_ahead_m],
    to its left by U[-start_lateral_m, start_lateral_m] and turned by U[-start_yaw_rad, start_yaw_rad] (3 draws in
    that order); unchanged (no draw) when start_ahead_m is None."""
    if p.start_ahead_m is None:
        return arena
    home = arena.homes[p.home]
    ahead = float(rng.uniform(*p.start_ahead_m))
    left = float(rng.uniform(-p.start_lateral_m, p.start_lateral_m))
    turn = float(rng.uniform(-p.start_yaw_rad, p.start_yaw_rad))
    c, s = math.cos(home.heading_rad), math.sin(home.heading_rad)
    moved = home.model_copy(
        update={"x_m": home.x_m + ahead * c - left * s, "y_m": home.y_m + ahead * s + left * c,
                "heading_rad": home.heading_rad + turn}
    )  # fmt: skip
    return arena.model_copy(update={"homes": {**arena.homes, p.home: moved}})


def step(st: TrialState, rng: np.random.Generator, on_step: StepHook | None = None) -> bool:
    """One control step (001 Fig. 7): sense, end the trial or learn, coordinate, log, drive; True when it ended."""
    if st.done:
        return True
    look = _look(st, rng)
    done = _trial_ends(st, look)
    _close_iterations(st, look, done)
    if not done:
        _open_iterations(st, look, rng)
    d, held = _coordinate(st, look)
    if on_step is not None:
        _call_hook(st, look, d, on_step)
    if st.k % st.timing.log_every == 0 or done:
        st.steps.append(_step_row(st, look, d, held.get(d.behavior, -1)))
    st.done = done
    if done:
        return True
    if drive(st.body, d.left, d.right):
        for layer in st.learners:
            st.collided_since[layer] = st.collided_since[layer] or layer in st.iteration
    st.k += 1
    return False


def _look(st: TrialState, rng: np.random.Generator) -> _Look:
    """Read the sensors (draws from rng), update wander (draws when it redraws), evaluate the releasers."""
    t = st.body.t_s()
    r = sense(st.body, rng)
    st.wstate = wander_update(st.wstate, t, st.dz.wander, rng)
    dz, learners, single = st.dz, st.learners, st.single
    stop_reading = stop(r, dz.stop)
    stop_resp = INACTIVE if single else stop_reading
    states = {layer: dz.of(layer).state(r) for layer in learners}
    fixed_avoid = INACTIVE if single else avoid(r, dz.avoid_fixed)
    avoid_drives = learners["avoid"].released(states["avoid"]) if "avoid" in learners else fixed_avoid.active
    # trial end on this step's readings: hierarchy - stop fires (and drives, or the learner is alone); wander below
    # (one behaviour learned alone) - only the experiment's own finish, the candle for goal: candle
    if single:
        at_candle = st.params.goal == "candle" and stop_reading.active
    else:
        at_candle = stop_resp.active and (not avoid_drives or ("avoid" in learners and learners["avoid"].everywhere))
    above = {"avoid": False, "seek": stop_resp.active or avoid_drives}
    return _Look(t, r, stop_reading, stop_resp, states, fixed_avoid, avoid_drives, above, at_candle)


def _trial_ends(st: TrialState, look: _Look) -> bool:
    """Whether the trial ends at this step: candle, goal line, stalled against a solid, or timeout."""
    p, pose, tm = st.params, st.body.pose, st.timing
    if look.at_candle:
        st.success, st.how, st.t_finish = True, "candle", look.t
    elif p.goal == "line" and heading_progress_m(st.goal_ref, pose) >= p.goal_distance_m:
        st.success, st.how, st.t_finish = True, "goal_line", look.t
    st.trace.append(pose)
    if not st.success and tm.stall_steps and st.body.touch_run >= tm.stall_steps:
        old = st.trace[st.k - tm.stall_steps]
        turned = abs(math.remainder(pose.yaw_rad - old.yaw_rad, math.tau))
        if math.hypot(pose.x_m - old.x_m, pose.y_m - old.y_m) < p.stall_m and turned < STALL_YAW_RAD:
            st.how = "stalled"
    return st.success or st.how == "stalled" or st.k == tm.max_steps


def _close_iterations(st: TrialState, look: _Look, done: bool) -> None:
    """Close open iterations whose state changed, held it_steps, lost the wheels or end with the trial; learn
    from each (001 sec. 2.2: Q(s, a) <- Q(s, a) + alpha [r + gamma max_a' Q(s', a') - Q(s, a)])."""
    for layer, qb in st.learners.items():
        it = st.iteration.get(layer)
        if it is None:
            continue
        if not (done or look.above[layer] or look.states[layer] != it.state or st.k - it.k0 >= st.timing.it_steps):
            continue
        del st.iteration[layer]
        tr = qb.observe(look.states[layer], st.dz.of(layer).reward(look.r), terminal=look.at_candle)
        if tr is not None:
            _record(st, layer, it, tr, look)


def _record(st: TrialState, layer: str, it: _Iteration, tr: Transition, look: _Look) -> None:
    """Count a learned transition and append its row to the learning table."""
    st.tally.iterations[layer] += 1
    st.tally.cumulative[layer] += tr.reward
    st.trial_iter[layer] += 1
    st.trial_reward[layer] += tr.reward
    st.learning.append(
        {
            "alpha": st.params.alpha,
            "trial": st.trial,
            "iteration": st.tally.iterations[layer],
            "trial_iteration": st.trial_iter[layer],
            "time_s": round(look.t, 9),
            "behavior": layer,
            "state": tr.state,
            "action": tr.action,
            "action_name": it.name,
            "next_state": tr.next_state,
            "reward": tr.reward,
            "cumulative_reward": st.tally.cumulative[layer],
            "collision": st.collided_since[layer],
            "terminal": bool(look.at_candle),
            "q_delta": tr.delta,
            "duration_s": round((st.k - it.k0) * st.body.period_s, 9),
        }
    )
    st.collided_since[layer] = False


def _open_iterations(st: TrialState, look: _Look, rng: np.random.Generator) -> None:
    """Open an iteration for each idle learner the layers above leave the wheels to: it acts where released
    (its policy draws from rng), else (a Fig. 7 layer in state 0) it hands off to the layers below."""
    for layer, qb in st.learners.items():
        if layer in st.iteration or look.above[layer]:
            continue
        s = look.states[layer]
        if qb.released(s):
            a, _ = qb.propose(s, rng)
            qb.commit(s, a)
            st.iteration[layer] = _Iteration(s, a, st.k, qb.actions[a].name)
        else:
            qb.hand_off(s)
            st.iteration[layer] = _Iteration(s, -1, st.k, "")


def _coordinate(st: TrialState, look: _Look) -> tuple[Decision, dict[str, int]]:
    """Sec. 3.1 subsumption of avoid > stop > seek > wander over the held and fixed actions; returns the decision
    and the held action index per learned layer."""
    learners, dz = st.learners, st.dz
    held = {
        layer: (it.action, qb.actions[it.action])
        for layer, qb in learners.items()
        if (it := st.iteration.get(layer)) is not None and it.action >= 0
    }
    resp = {layer: Response(act.v, act.omega, 1.0) for layer, (_, act) in held.items()}
    avoid_resp = resp.get("avoid", INACTIVE) if "avoid" in learners else look.fixed_avoid
    if "seek" in learners:
        seek_resp = resp.get("seek", INACTIVE)
    else:
        seek_resp = INACTIVE if st.single else seek(look.r, dz.seek_fixed)
    wander_resp = wander(st.wstate, dz.wander)
    if "seek" in learners and learners["seek"].everywhere:
        wander_resp = INACTIVE  # the learned search target acts in all states: nothing below it drives
    d = subsumption(avoid_resp, look.stop_resp, seek_resp, wander_resp)
    for it in st.iteration.values():
        if it.action < 0 and not it.name:
            it.name = d.behavior  # who drove the hand-off iteration (its first step)
    return d, {layer: a for layer, (a, _) in held.items()}


def _call_hook(st: TrialState, look: _Look, d: Decision, on_step: StepHook) -> None:
    """The replay hook of one control step (legbots render, --gui)."""
    iters = ", ".join(f"{layer} {st.tally.iterations[layer]}" for layer in st.learners) or "none"
    pose = st.body.pose
    on_step(
        st.body.world,
        {
            "episode": st.trial,
            "t_s": round(look.t, 9),
            "x_m": pose.x_m,
            "y_m": pose.y_m,
            "yaw_rad": pose.yaw_rad,
            "behavior": d.behavior,
            "label": f"trial {st.trial}/{st.params.n_trials}: {d.behavior}; learning iterations: {iters}",
        },
    )


def _step_row(st: TrialState, look: _Look, d: Decision, action: int) -> dict[str, Any]:
    """One row of the steps table."""
    pose, r = st.body.pose, look.r
    return {
        "trial": st.trial,
        "time_s": round(look.t, 9),
        "x_m": pose.x_m,
        "y_m": pose.y_m,
        "yaw_rad": pose.yaw_rad,
        "us_left_cm": r.us_left_cm,
        "us_right_cm": r.us_right_cm,
        "light_left": r.light_left,
        "light_right": r.light_right,
        "behavior": d.behavior,
        "action": action,
        "state_avoid": st.dz.avoid.state(r),
        "state_search": st.dz.search.state(r),
        "wheel_left_cmd": d.left,
        "wheel_right_cmd": d.right,
    }


def finish_trial(st: TrialState) -> tuple[dict[str, Any], list[dict[str, Any]], list[dict[str, Any]]]:
    """Stop the wheels, drop unobserved transitions; the trial's episode row, step rows and learning rows."""
    st.body.scene.robot.set_wheels(0.0, 0.0)
    for qb in st.learners.values():  # a transition whose outcome was never observed teaches nothing
        qb.drop()
    return _episode_row(st), st.steps, st.learning


def _episode_row(st: TrialState) -> dict[str, Any]:
    """The trial's row of the episodes table."""
    p, body, arena = st.params, st.body, st.arena
    pose, start = body.pose, body.start
    return {
        "learn": p.learn,
        "alpha": p.alpha,
        "gamma": p.gamma,
        "policy": p.policy,
        "arena": arena.name,
        "home": p.home,
        "trial": st.trial,
        "success": st.success,
        "finish": st.how,
        "time_s": st.t_finish,
        "duration_s": body.t_s(),
        "collisions": body.contacts.onsets,
        "total_reward": float(sum(st.trial_reward.values())),
        "reward_avoid": st.trial_reward.get("avoid", float("nan")),
        "reward_seek": st.trial_reward.get("seek", float("nan")),
        "iterations": int(sum(st.trial_iter.values())),
        "iterations_avoid": st.trial_iter.get("avoid", 0),
        "iterations_seek": st.trial_iter.get("seek", 0),
        "control_steps": st.k + 1,
        "path_length_m": body.path_m,
        "final_x_m": pose.x_m,
        "final_y_m": pose.y_m,
        "final_distance_m": math.hypot(pose.x_m - arena.candle.x_m, pose.y_m - arena.candle.y_m),
        "start_x_m": start.x_m,
        "start_y_m": start.y_m,
        "start_yaw_rad": start.yaw_rad,
    }


def run(unit: Unit[Params], ctx: UnitContext) -> UnitOutput:
    """Run `n_trials` trials of one robot; Q-tables persist across them. Tables: episodes, learning, steps."""
    p = unit.params
    arena = load_arena(p.arena)
    learners = make_learners(p)
    tally = Tally(tuple(learners))
    eps, steps, learning = [], [], []
    world = World(WorldSettings(dt_s=p.dt_s), connection=ctx.connection)
    try:
        for trial in range(1, p.n_trials + 1):
            st = reset_trial(world, trial, p, arena, learners, tally, ctx.rng)
            while not step(st, ctx.rng, ctx.on_step):
                pass
            e, s, lr = finish_trial(st)
            eps.append(e)
            steps.extend(s)
            learning.extend(lr)
            ctx.progress(1)
    finally:
        world.close()
    blobs = {f"q_final_{layer}.npy": npy_blob(qb.learner.q) for layer, qb in learners.items()}
    if learners:
        blobs["q_final.npy"] = npy_blob(next(iter(learners.values())).learner.q)
    tables = {"episodes": pd.DataFrame(eps), "steps": pd.DataFrame(steps)}
    if learners:
        tables["learning"] = pd.DataFrame(learning) if learning else pd.DataFrame(columns=_LEARNING_COLUMNS)
    return UnitOutput(tables=tables, blobs=blobs)


_LEARNING_COLUMNS = [
    "alpha",
    "trial",
    "iteration",
    "trial_iteration",
    "time_s",
    "behavior",
    "state",
    "action",
    "action_name",
    "next_state",
    "reward",
    "cumulative_reward",
    "collision",
    "terminal",
    "q_delta",
    "duration_s",
]
