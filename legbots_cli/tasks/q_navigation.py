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
"""

from __future__ import annotations

import math
from dataclasses import dataclass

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
from legbots_cli.behaviors.q_behaviors import AvoidDesign, QAction, QBehavior, SearchDesign
from legbots_cli.behaviors.readings import RangeLatch
from legbots_cli.config.arena import Arena, load_arena
from legbots_cli.contracts import StepHook, Unit, UnitContext, UnitOutput, npy_blob
from legbots_cli.coordination.subsumption import subsumption
from legbots_cli.coordination.types import INACTIVE, Response
from legbots_cli.sim.geometry import Pose2D
from legbots_cli.sim.sensors import LightModel, UltrasonicModel
from legbots_cli.sim.world import World, WorldSettings
from legbots_cli.tasks.nxt_scene import ContactCounter, Scene, heading_progress_m, jittered_start, open_scene
from legbots_cli.tasks.params.nxt import QNavigationParams as Params

STALL_YAW_RAD: float = 0.3  # a robot turning more than this over stall_s is not stuck (it pivots free), rad
LEARNED_LAYER: dict[str, str] = {"avoid": "avoid", "search": "seek"}  # learn mode -> subsumption layer it replaces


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
        )
    return out


class _Designs:
    """State/reward designs and fixed-behaviour settings derived from the parameters."""

    def __init__(self, p: Params) -> None:
        self.avoid = AvoidDesign(p.us_near_cm, p.us_very_near_cm)
        self.search = SearchDesign(p.light_near, p.light_very_near)
        self.avoid_fixed = AvoidSettings(p.us_near_cm, p.us_very_near_cm, p.avoid_speed, p.avoid_turn)
        self.stop = StopSettings(p.light_stop)
        self.seek_fixed = SeekSettings(p.light_near, p.cruise_speed, p.seek_turn_gain)
        self.wander = WanderSettings(p.cruise_speed, p.wander_turn_max, p.wander_period_s)

    def of(self, layer: str) -> AvoidDesign | SearchDesign:
        return self.avoid if layer == "avoid" else self.search


@dataclass
class _Iteration:
    """An open learning iteration: the state it started in, the held action (-1: hand-off), its first step."""

    state: int
    action: int
    k0: int
    name: str  # the action's name, or the lower behaviour that drove a hand-off


class _Tally:
    """Per-unit learning counters that run across trials: iterations and accumulated reward per layer."""

    def __init__(self, layers: tuple[str, ...]) -> None:
        self.iterations = {k: 0 for k in layers}
        self.cumulative = {k: 0.0 for k in layers}


def _trial(
    unit: Unit,
    trial: int,
    p: Params,
    arena: Arena,
    world: World,
    learners: dict[str, QBehavior],
    tally: _Tally,
    rng: np.random.Generator,
    on_step: StepHook | None = None,
) -> tuple[dict, list[dict], list[dict]]:
    """Run one trial from the (jittered) home pose; returns its episode row, step rows and learning rows."""
    dz = _Designs(p)
    single = p.lower_layers == "wander"  # one behaviour learned alone: only the learner and wander drive
    home = arena.homes[p.home]
    goal_ref = Pose2D(home.x_m, home.y_m, home.heading_rad)
    start = jittered_start(home, p.pose_jitter_xy_m, p.pose_jitter_yaw_rad, rng)
    scene: Scene = open_scene(
        world,
        arena,
        start,
        UltrasonicModel(p.us_cone_rad, p.us_rays, p.us_noise_cm, p.us_min_range_cm),
        LightModel(p.light_cos_power, p.light_noise),
    )
    contacts = ContactCounter(scene.built.solid)
    latch = RangeLatch(p.us_near_cm)
    n_sub = max(1, round(p.control_period_s / p.dt_s))
    period = n_sub * p.dt_s
    it_steps = max(1, round(p.iteration_s / period))  # control steps an action is held at most
    log_every = max(1, round(p.log_period_s / period))
    max_steps = int(math.ceil(p.timeout_s / period))
    stall_steps = int(math.ceil(p.stall_s / period)) if p.stall_s > 0 else 0
    trace: list[Pose2D] = []  # axle poses per control step (for the stall check)
    touch_run = 0  # consecutive control steps in contact with a wall or obstacle
    t0 = world.t_s
    wstate = WanderState()
    steps: list[dict] = []
    learning: list[dict] = []
    trial_iter = {k: 0 for k in learners}
    trial_reward = {k: 0.0 for k in learners}
    collided_since = {k: False for k in learners}  # a collision onset during the open iteration
    iteration: dict[str, _Iteration] = {}  # open learning iteration per learned layer
    success, how, t_finish, path = False, "timeout", float("nan"), 0.0
    pose = scene.robot.pose()
    k = 0
    for k in range(max_steps + 1):
        t = world.t_s - t0
        r: Readings = latch.apply(scene.sensors.read(pose, rng), *contacts.sides(pose))
        wstate = wander_update(wstate, t, dz.wander, rng)
        stop_reading = stop(r, dz.stop)  # the candle read very near (stop's releaser)
        stop_resp = INACTIVE if single else stop_reading
        states = {layer: dz.of(layer).state(r) for layer in learners}
        fixed_avoid = INACTIVE if single else avoid(r, dz.avoid_fixed)
        avoid_drives = learners["avoid"].released(states["avoid"]) if "avoid" in learners else fixed_avoid.active
        # trial end, decided on this step's readings and pose. hierarchy: stop fires (and drives, or the learner is
        # alone); wander below (single behaviour): only the experiment's own finish, the candle for goal: candle
        if single:
            at_candle = p.goal == "candle" and stop_reading.active
        else:
            at_candle = stop_resp.active and (
                not avoid_drives or ("avoid" in learners and learners["avoid"].everywhere)
            )
        if at_candle:
            success, how, t_finish = True, "candle", t
        elif p.goal == "line" and heading_progress_m(goal_ref, pose) >= p.goal_distance_m:
            success, how, t_finish = True, "goal_line", t
        trace.append(pose)
        if not success and stall_steps and touch_run >= stall_steps:
            old = trace[k - stall_steps]
            turned = abs(math.remainder(pose.yaw_rad - old.yaw_rad, math.tau))
            if math.hypot(pose.x_m - old.x_m, pose.y_m - old.y_m) < p.stall_m and turned < STALL_YAW_RAD:
                how = "stalled"
        done = success or how == "stalled" or k == max_steps
        # layers above each learner (Fig. 7 order avoid > stop > seek > wander) that take the wheels this step
        above = {"avoid": False, "seek": stop_resp.active or avoid_drives}
        # close iterations: the state changed, the action was held it_steps, a higher layer took over, or the end
        for layer, qb in learners.items():
            it = iteration.get(layer)
            if it is None:
                continue
            if not (done or above[layer] or states[layer] != it.state or k - it.k0 >= it_steps):
                continue
            del iteration[layer]
            tr = qb.observe(states[layer], dz.of(layer).reward(r), terminal=at_candle)
            if tr is None:
                continue
            tally.iterations[layer] += 1
            tally.cumulative[layer] += tr.reward
            trial_iter[layer] += 1
            trial_reward[layer] += tr.reward
            learning.append(
                {
                    "alpha": p.alpha,
                    "trial": trial,
                    "iteration": tally.iterations[layer],
                    "trial_iteration": trial_iter[layer],
                    "time_s": round(t, 9),
                    "behavior": layer,
                    "state": tr.state,
                    "action": tr.action,
                    "action_name": it.name,
                    "next_state": tr.next_state,
                    "reward": tr.reward,
                    "cumulative_reward": tally.cumulative[layer],
                    "collision": collided_since[layer],
                    "terminal": bool(at_candle),
                    "q_delta": tr.delta,
                    "duration_s": round((k - it.k0) * period, 9),
                }
            )
            collided_since[layer] = False
        # open iterations: the learner acts where released, else (a Fig. 7 layer in state 0) it hands off
        for layer, qb in learners.items():
            if done or layer in iteration or above[layer]:
                continue
            st = states[layer]
            if qb.released(st):
                a, _ = qb.propose(st, rng)
                qb.commit(st, a)
                iteration[layer] = _Iteration(st, a, k, qb.actions[a].name)
            else:
                qb.hand_off(st)
                iteration[layer] = _Iteration(st, -1, k, "")
        held = {
            layer: (it.action, qb.actions[it.action])
            for layer, qb in learners.items()
            if (it := iteration.get(layer)) is not None and it.action >= 0
        }
        resp = {layer: Response(act.v, act.omega, 1.0) for layer, (_, act) in held.items()}
        avoid_resp = resp.get("avoid", INACTIVE) if "avoid" in learners else fixed_avoid
        if "seek" in learners:
            seek_resp = resp.get("seek", INACTIVE)
        else:
            seek_resp = INACTIVE if single else seek(r, dz.seek_fixed)
        wander_resp = wander(wstate, dz.wander)
        if "seek" in learners and learners["seek"].everywhere:
            wander_resp = INACTIVE  # the learned search target acts in all states: nothing below it drives
        d = subsumption(avoid_resp, stop_resp, seek_resp, wander_resp)
        for it in iteration.values():
            if it.action < 0 and not it.name:
                it.name = d.behavior  # who drove the hand-off iteration (its first step)
        if on_step is not None:
            iters = ", ".join(f"{layer} {tally.iterations[layer]}" for layer in learners) or "none"
            on_step(
                world,
                {
                    "episode": trial,
                    "t_s": round(t, 9),
                    "x_m": pose.x_m,
                    "y_m": pose.y_m,
                    "yaw_rad": pose.yaw_rad,
                    "behavior": d.behavior,
                    "label": f"trial {trial}/{p.n_trials}: {d.behavior}; learning iterations: {iters}",
                },
            )
        if k % log_every == 0 or done:
            act = held[d.behavior][0] if d.behavior in held else -1
            steps.append(
                {
                    "trial": trial,
                    "time_s": round(t, 9),
                    "x_m": pose.x_m,
                    "y_m": pose.y_m,
                    "yaw_rad": pose.yaw_rad,
                    "us_left_cm": r.us_left_cm,
                    "us_right_cm": r.us_right_cm,
                    "light_left": r.light_left,
                    "light_right": r.light_right,
                    "behavior": d.behavior,
                    "action": act,
                    "state_avoid": dz.avoid.state(r),
                    "state_search": dz.search.state(r),
                    "wheel_left_cmd": d.left,
                    "wheel_right_cmd": d.right,
                }
            )
        if done:
            break
        scene.robot.set_wheels(d.left, d.right)
        world.step(n_sub)
        if contacts.update(world, scene.robot.body):
            for layer in learners:
                collided_since[layer] = collided_since[layer] or layer in iteration
        touch_run = touch_run + 1 if contacts.touching else 0
        new = scene.robot.pose()
        path += math.hypot(new.x_m - pose.x_m, new.y_m - pose.y_m)
        pose = new
    scene.robot.set_wheels(0.0, 0.0)
    for qb in learners.values():  # a transition whose outcome was never observed teaches nothing
        qb.drop()
    episode = {
        "learn": p.learn,
        "alpha": p.alpha,
        "gamma": p.gamma,
        "policy": p.policy,
        "arena": arena.name,
        "home": p.home,
        "trial": trial,
        "success": success,
        "finish": how,
        "time_s": t_finish,
        "duration_s": world.t_s - t0,
        "collisions": contacts.onsets,
        "total_reward": float(sum(trial_reward.values())),
        "reward_avoid": trial_reward.get("avoid", float("nan")),
        "reward_seek": trial_reward.get("seek", float("nan")),
        "iterations": int(sum(trial_iter.values())),
        "iterations_avoid": trial_iter.get("avoid", 0),
        "iterations_seek": trial_iter.get("seek", 0),
        "control_steps": k + 1,
        "path_length_m": path,
        "final_x_m": pose.x_m,
        "final_y_m": pose.y_m,
        "final_distance_m": math.hypot(pose.x_m - arena.candle.x_m, pose.y_m - arena.candle.y_m),
        "start_x_m": start.x_m,
        "start_y_m": start.y_m,
        "start_yaw_rad": start.yaw_rad,
    }
    return episode, steps, learning


def run(unit: Unit[Params], ctx: UnitContext) -> UnitOutput:
    """Run `n_trials` trials of one robot; Q-tables persist across them. Tables: episodes, learning, steps."""
    p = unit.params
    arena = load_arena(p.arena)
    learners = make_learners(p)
    tally = _Tally(tuple(learners))
    eps, steps, learning = [], [], []
    world = World(WorldSettings(dt_s=p.dt_s), connection=ctx.connection)
    try:
        for trial in range(1, p.n_trials + 1):
            e, s, lr = _trial(unit, trial, p, arena, world, learners, tally, ctx.rng, ctx.on_step)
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
