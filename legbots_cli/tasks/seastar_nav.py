"""Sea-star navigation task (Prihastono et al. 2012, seed 000, Figs. 8-10): wander, search a static or moving light,
and learn OA-FQL and TS-FQL under hybrid (Carreras node hierarchy) or competitive coordination; one unit = one robot.

Behaviours, highest priority first: stop > obstacle avoidance (OA-FQL) > target search (TS-FQL) > wander
(legbots_cli.behaviors.seastar).  With `light: none` (Fig. 9, wandering) stop and target search are left out.
`coordinator: monolithic` replaces the two FQL behaviours by one FQL over all five inputs (3 IR + 2 light, 243
rules), offered the union of both action sets (bounded to length 1) and rewarded with eq. (8) + eq. (9); it is
active max(a_OA, a_TS) (where either behaviour would be) and sits between stop and wander in the same hybrid node
hierarchy (issue 20: like-for-like).  Everything else (sensors, iteration, stall rule, alpha, gamma, epsilon,
episodes) is the same, so it is the third arm of the learning comparison.  Each step row also records whether the
other coordinator (competitive for hybrid, hybrid for competitive and monolithic) would have sent a different
command from the same responses (`differs_other`).
Arrival (issue 20): stop fires when the body centre is within `arrive_radius_m` of the lamp (a floor cue, see
behaviors.seastar.on_target_mat), checked at every sensor sample; the iteration and the episode end there.
Feet: `min_feet_on_ground` of a step row is the fewest feet down at any physics step of the iteration, `below3_s`
the time with fewer than 3.

One FQL iteration = one coordinated command held for `iteration_s` (default one gait cycle of the robot) while
the sensors are sampled `samples_per_iteration` times; d_s of eqs. (8)-(9) is the largest IR / light reading over
those samples, and a collision is a new contact of the robot with a wall or obstacle during the iteration.  An FQL
behaviour learns from an iteration in proportion to its share c of the executed command (`credit: share`, ours, an
assumption; `credit: full`: at alpha whenever c > 0) (learning rate alpha c;
competitive: c = 1 for the winner, 0 for the others; hybrid: c = its coefficient in the node hierarchy's output);
the same rule under both coordinators, as FQL itself credits each rule in proportion to its firing strength.  The q-tables carry over
from episode to episode within a unit; each episode restarts from the (jittered) home pose, the robot put down by
hand.  An episode ends when stop fires (the target is reached: success), the robot falls, or at `timeout_s`.
Stall rule (ours, 9c; the paper's Webots robot is not said to get stuck): when the body centre moved less than
`stall_min_m` over the last `stall_iterations` iterations while obstacle avoidance was active or the robot touched a
wall/obstacle, the robot runs a scripted escape for `escape_iterations` iterations (backward at `escape_forward`,
turning away from the side whose IR reads more at `escape_turn`); no behaviour is credited for an escape iteration
(logged as behavior `escape`), and the stall window restarts after it.
An episode's reward is the sum of the eq. (8) and (9) rewards over all its iterations, learned from or not (a
performance measure that does not depend on how often the coordinator let a behaviour learn).  A collision is a
contact onset: a wall or obstacle touching the robot that did not touch it at the previous sensor sample.

The episode is a typed state, `NavEpisode`, made by `reset` and advanced one FQL iteration at a time by `step`
(sense stop, `decide`: behaviours, coordination, credit; `act`: command, physics, sensing, rewards (8)-(9), end of
the episode; `learn`: the FQL updates; the step row; the stall rule).  The Gymnasium environment
`legbots/SeaStarLight-v0` (envs/seastar_light.py) runs the same `reset` and `act` with its agent's command.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np
import pandas as pd

from legbots_cli.behaviors.seastar import (
    SEA_INACTIVE,
    Coordinated,
    FQLBehavior,
    OASettings,
    Proposal,
    SeaResponse,
    SeaWanderSettings,
    StopSettings,
    TSSettings,
    coordinate,
    light_very_near,
    monolithic_actions,
    monolithic_activation,
    monolithic_partitions,
    monolithic_reward,
    oa_activation,
    oa_partitions,
    oa_reward,
    on_target_mat,
    stop,
    ts_activation,
    ts_partitions,
    ts_reward,
    wander,
)
from legbots_cli.behaviors.seastar_hand import HandSettings, hand_action
from legbots_cli.behaviors.seastar_stop import terminal_value
from legbots_cli.behaviors.wander import WanderSettings, WanderState, wander_update
from legbots_cli.config.arena import Arena, load_arena
from legbots_cli.contracts import StepHook, Unit, UnitContext, UnitOutput, npy_blob
from legbots_cli.learning.fuzzy_q import FQLSettings
from legbots_cli.sim.arena import BuiltArena, build_arena
from legbots_cli.sim.geometry import Pose2D
from legbots_cli.sim.light_path import light_position, make_light_carried, place_light
from legbots_cli.sim.world import World, WorldSettings
from legbots_cli.tasks.nxt_scene import ContactCounter, jittered_start
from legbots_cli.tasks.params.seastar import SeastarNavParams as Params

if TYPE_CHECKING:
    from legbots_cli.robots.seastar.robot import SeaStar

MONOLITHIC: str = "fql"  # the monolithic learner's name (coordinator: monolithic)
HAND: str = "hand"  # the ladder's ceiling (coordinator: hand): behaviors.seastar_hand drives, nothing learns
SECONDS_PER_COST: float = 10.0  # s per unit of cost, an upper bound: execution/timeouts.py
# measured: an episode: quick up to 6.8 s, paper up to 7.9 s on average


def episodes(params: Params) -> int:
    """One progress tick per episode."""
    return params.n_episodes


def world_settings(p: Params) -> WorldSettings:
    """The physics settings of the task's World: its time step and solver iterations (bench/seastar_physics.py)."""
    return WorldSettings(dt_s=p.dt_s, solver_iterations=p.solver_iterations)


def make_behaviors(p: Params) -> dict[str, FQLBehavior]:
    """Fresh OA-FQL (27 rules x its actions) and TS-FQL (9 rules x its actions) systems, all q at q_init; for the
    monolithic coordinator one FQL over all five inputs (243 rules x the union of both action sets) instead; none
    for the hand controller."""
    if p.coordinator == HAND:
        return {}
    s = FQLSettings.of(p)  # alpha, gamma, epsilon, q_init, trace_lambda: one object, checked once
    if p.coordinator == "monolithic":
        acts = monolithic_actions([a.action() for a in p.oa_actions], [a.action() for a in p.ts_actions])
        return {MONOLITHIC: FQLBehavior.create(MONOLITHIC, monolithic_partitions(), acts, s)}
    out = {"avoid": FQLBehavior.create("avoid", oa_partitions(), [a.action() for a in p.oa_actions], s)}
    if p.light != "none":
        out["search"] = FQLBehavior.create("search", ts_partitions(), [a.action() for a in p.ts_actions], s)
    return out


def _robot_api() -> tuple[Any, Any]:
    """The sea-star robot of the contract (robots/seastar/robot.py): SeaStar, SeaStarCommand."""
    from legbots_cli.robots.seastar.robot import SeaStar, SeaStarCommand

    return SeaStar, SeaStarCommand


class Coverage:
    """Cells of a square grid over the arena visited by the body centre."""

    def __init__(self, arena: Arena, cell_m: float) -> None:
        """An empty grid of `cell_m` cells over the arena's floor."""
        self.nx = max(1, math.ceil(arena.size_x_m / cell_m))
        self.ny = max(1, math.ceil(arena.size_y_m / cell_m))
        self.cell = cell_m
        self.seen: set[tuple[int, int]] = set()

    def add(self, x: float, y: float) -> None:
        """Mark the cell holding (x, y) (clamped to the grid) as visited."""
        i = min(self.nx - 1, max(0, int(x / self.cell)))
        j = min(self.ny - 1, max(0, int(y / self.cell)))
        self.seen.add((i, j))

    @property
    def fraction(self) -> float:
        """Share of the grid's cells visited."""
        return len(self.seen) / (self.nx * self.ny)


Timer = Callable[[str, float], None]  # (what, seconds) - the bench's hook for FQL vs episode wall time


def _no_timer(what: str, seconds: float) -> None:
    """The default timer: records nothing."""
    return None


@dataclass
class NavEpisode:
    """The state of one episode of one robot: its scene, the last sensor sample, the stall rule's memory and the
    running measures of the episode row.  Made by `reset`, advanced by `step` (the task) or `act` (the env)."""

    episode: int  # from 1
    params: Params
    arena: Arena
    world: World
    built: BuiltArena  # the arena as built; `cur` is it with the light where it is now
    robot: SeaStar
    contacts: ContactCounter
    cover: Coverage
    fql: dict[str, FQLBehavior]
    rng: np.random.Generator
    start: Pose2D
    t0: float  # world time at the start of the episode, s
    cur: BuiltArena
    pose: Pose2D  # body pose at the last sensor sample
    ir: np.ndarray = field(default_factory=lambda: np.zeros(3))  # last [ir_left, ir_front, ir_right], counts
    light: np.ndarray = field(default_factory=lambda: np.zeros(2))  # last [light_left, light_right], counts
    wstate: WanderState = field(default_factory=WanderState)
    history: list[tuple[float, float]] = field(default_factory=list)  # body (x, y) after each iteration (stall rule)
    escape_left: int = 0
    escape_turn: float = 0.0
    escapes: int = 0
    it: int = 0  # FQL iterations begun
    steps: list[dict[str, Any]] = field(default_factory=list)  # one row per completed iteration
    rewards: dict[str, float] = field(default_factory=lambda: {"avoid": 0.0, "search": 0.0})
    updates: dict[str, int] = field(default_factory=lambda: {"avoid": 0, "search": 0, MONOLITHIC: 0})
    success: bool = False
    finish: str = "timeout"
    t_reach: float = math.nan
    path: float = 0.0  # body path length, m
    min_feet: int = 5
    below3: int = 0  # physics steps with fewer than 3 feet down

    @property
    def use_light(self) -> bool:
        """Whether there is a light (stop and target search take part)."""
        return self.params.light != "none"

    @property
    def moving(self) -> bool:
        """Whether the light moves along the arena's light_path."""
        return self.params.light == "moving" and self.arena.light_path is not None

    @property
    def max_iters(self) -> int:
        """FQL iterations before the timeout."""
        return int(math.ceil(self.params.timeout_s / self.params.iteration_s))

    @property
    def t_s(self) -> float:
        """Episode time, s."""
        return self.world.t_s - self.t0


@dataclass(frozen=True)
class Decision:
    """One iteration's command from the behaviours and the coordinator (after the stall rule's override)."""

    out: Coordinated
    leader: str  # the coordinator's leader, or "escape"
    props: dict[str, Proposal]
    differs: bool  # the other coordinator would have sent another command
    a_oa: float
    a_ts: float


@dataclass(frozen=True)
class Outcome:
    """What one iteration's walk saw, its eq. (8) and (9) rewards, and whether the episode ended there."""

    max_ir: float  # d_s of eq. (8): the largest IR reading over the samples, counts
    max_light: float  # d_s of eq. (9): the largest light reading, counts
    collided: bool  # a new contact with a wall or obstacle
    min_feet: int  # fewest feet down at any physics step
    below3: int  # physics steps with fewer than 3 feet down
    feet: int  # feet down at the end
    reached: bool  # stop's floor cue fired at a sample
    r_oa: float
    r_ts: float
    ended: bool  # arrival or fall


def arrived(ep: NavEpisode) -> bool:
    """Stop's cue at the last sensor sample: the light very near (behaviors.seastar.light_very_near: the largest
    light reading at or above eq. (9)'s upper threshold) or, with `stop_on: floor`, registration 1's floor disc
    (on_target_mat: the body centre within arrive_radius_m of the lamp)."""
    if not ep.use_light:
        return False
    s = StopSettings(ep.params.arrive_radius_m, ep.params.light_high)
    if ep.params.stop_on == "light":
        return light_very_near(ep.light, s)
    q = ep.robot.pose2d()
    return on_target_mat((q.x_m, q.y_m), (ep.cur.flame_xyz[0], ep.cur.flame_xyz[1]), s)


def sense(ep: NavEpisode, t: float) -> None:
    """One sensor sample at episode time t: the light moved to its place at t, then IR and light readings (noise
    drawn from the unit's generator, IR first)."""
    b = place_light(ep.world, ep.built, ep.arena, *light_position(ep.arena, t)) if ep.moving else ep.built
    ep.ir = np.asarray(ep.robot.ir_readings(b, ep.rng), dtype=np.float64)
    ep.light = np.asarray(ep.robot.light_readings(b, ep.rng), dtype=np.float64)
    ep.cur = b


def reset(
    episode: int, p: Params, arena: Arena, world: World, fql: dict[str, FQLBehavior], rng: np.random.Generator
) -> NavEpisode:
    """Rebuild the arena in `world`, put the robot down at its jittered home (3 draws) and take the first sensor
    sample: the episode at t = 0 (the q-tables in `fql` are kept from the previous episode)."""
    SeaStar, _ = _robot_api()
    world.reset()
    built: BuiltArena = build_arena(world, arena)
    if p.light == "moving" and arena.light_path is not None:
        make_light_carried(world, built)
    start = jittered_start(arena.homes[p.home], p.pose_jitter_xy_m, p.pose_jitter_yaw_rad, rng)
    robot = SeaStar(world, start=Pose2D(start.x_m, start.y_m, start.yaw_rad))
    contacts = ContactCounter(built.solid)
    contacts.update(world, robot.body)  # touching at the start is not a collision of this episode
    contacts.onsets = 0
    cover = Coverage(arena, p.coverage_cell_m)
    ep = NavEpisode(episode, p, arena, world, built, robot, contacts, cover, fql, rng, start, world.t_s, built, start)
    sense(ep, 0.0)
    ep.pose = robot.pose2d()
    cover.add(ep.pose.x_m, ep.pose.y_m)
    return ep


def _responses(
    ep: NavEpisode, stop_r: SeaResponse, a_oa: float, a_ts: float
) -> tuple[dict[str, Proposal], list[tuple[str, SeaResponse]]]:
    """The FQL proposals (epsilon-greedy draws: OA then TS, or the monolithic learner's) and every behaviour's
    response, highest priority first: stop > OA-FQL > TS-FQL (or the one learner) > wander."""
    fql, p = ep.fql, ep.params
    idle = p.wander_when == "always" or max(a_oa, a_ts) <= 0.0  # idle: no other behaviour responds (issue 33)
    wander_r = wander(ep.wstate, SeaWanderSettings(p.wander_speed, p.wander_turn_max, p.wander_period_s), idle)
    if p.coordinator == HAND:  # stop > the hand controller (always active) > wander
        hand = hand_action(
            ep.ir,
            ep.light,
            [a.action() for a in p.oa_actions],
            [a.action() for a in p.ts_actions],
            HandSettings(p.d_k, p.light_on),
        )
        return {}, [("stop", stop_r), (HAND, SeaResponse(hand.vector, 1.0)), ("wander", wander_r)]
    if MONOLITHIC in fql:  # stop > the one learner > wander, the same node hierarchy (issue 20: like-for-like)
        act = monolithic_activation(a_oa, a_ts)
        props = {MONOLITHIC: fql[MONOLITHIC].propose(np.concatenate([ep.ir, ep.light]), act, ep.rng)}
        return props, [("stop", stop_r), (MONOLITHIC, props[MONOLITHIC].response), ("wander", wander_r)]
    props = {"avoid": fql["avoid"].propose(ep.ir, a_oa, ep.rng)}
    if "search" in fql:
        props["search"] = fql["search"].propose(ep.light, a_ts, ep.rng)
    ordered = [
        ("stop", stop_r),
        ("avoid", props["avoid"].response),
        ("search", props["search"].response if "search" in props else SEA_INACTIVE),
        ("wander", wander_r),
    ]
    return props, ordered


def _coordinate(ep: NavEpisode, ordered: list[tuple[str, SeaResponse]]) -> tuple[Coordinated, Coordinated]:
    """The coordinator's output and the other coordinator's (competitive for hybrid and monolithic, hybrid for
    competitive) from the same responses (Carreras hierarchy with exponent k, or the winner alone)."""
    p = ep.params
    if MONOLITHIC in ep.fql or p.coordinator == HAND:
        return coordinate("hybrid", ordered, p.k), coordinate("competitive", ordered)
    other = "competitive" if p.coordinator == "hybrid" else "hybrid"
    return coordinate(p.coordinator, ordered, p.k), coordinate(other, ordered, p.k)


def decide(ep: NavEpisode, stop_r: SeaResponse, t: float) -> Decision:
    """Behaviours and coordination of one iteration (Prihastono et al. 2012, Figs. 5-8): wander's turn (its draw),
    the FQL proposals, the coordinated command; then the stall rule's escape overrides it, or each FQL behaviour
    that contributes is credited (alpha x its share, or alpha with `credit: full`)."""
    p = ep.params
    ep.wstate = wander_update(
        ep.wstate, t, WanderSettings(p.wander_speed, p.wander_turn_max, p.wander_period_s), ep.rng
    )
    a_oa = oa_activation(ep.ir, OASettings(p.ir_on, p.ir_full))
    a_ts = ts_activation(ep.light, TSSettings(p.light_on, p.light_full)) if ep.use_light else 0.0
    props, ordered = _responses(ep, stop_r, a_oa, a_ts)
    out, other = _coordinate(ep, ordered)
    differs = bool(np.max(np.abs(out.command - other.command)) > 1e-9)  # the other coordinator's command
    leader = out.leader
    if ep.escape_left > 0:  # the stall rule's scripted escape overrides the coordinator; nobody learns from it
        ep.escape_left -= 1
        cmd = (p.escape_forward, 0.0, ep.escape_turn)
        out = Coordinated(np.asarray(cmd, dtype=np.float64), 1.0, {n: 0.0 for n, _ in ordered})
        leader = "escape"
    elif p.learn:
        for name, b in ep.fql.items():
            if out.contributions[name] > 0.0:
                b.commit(props[name], out.contributions[name] if p.credit == "share" else 1.0)
    return Decision(out, leader, props, differs, a_oa, a_ts)


def _replay_info(ep: NavEpisode, label: str) -> dict[str, Any]:
    """The replay hook's info at a sensor sample (contracts: episode, t_s, pose, step, label)."""
    return {
        "episode": ep.episode,
        "t_s": round(ep.t_s, 9),
        "x_m": ep.pose.x_m,
        "y_m": ep.pose.y_m,
        "yaw_rad": ep.pose.yaw_rad,
        "step": ep.it,
        "label": label,
    }


def act(ep: NavEpisode, command: np.ndarray, on_step: StepHook | None = None, label: str = "") -> Outcome:
    """Send the body command (forward, lateral, turn) and hold it for one iteration: `samples_per_iteration` physics
    advances, each followed by contacts, a sensor sample, path and coverage (arrival ends the iteration there);
    then the rewards eq. (8) (largest IR, collision) and eq. (9) (largest light) and whether the episode ended."""
    p, robot = ep.params, ep.robot
    _, SeaStarCommand = _robot_api()
    robot.command(SeaStarCommand(forward=float(command[0]), lateral=float(command[1]), turn=float(command[2])))
    max_ir, max_light, collided, it_feet, it_below3, reached = 0.0, 0.0, False, 5, 0, False
    for _ in range(p.samples_per_iteration):
        adv = robot.advance(p.iteration_s / p.samples_per_iteration, watch_fall=False)  # falls: _ended
        it_feet, it_below3 = min(it_feet, adv.min_feet_on_ground), it_below3 + adv.steps_below_3
        collided = ep.contacts.update(ep.world, robot.body) > 0 or collided
        sense(ep, ep.t_s)
        max_ir, max_light = max(max_ir, float(ep.ir.max())), max(max_light, float(ep.light.max()))
        new = robot.pose2d()
        ep.path += math.hypot(new.x_m - ep.pose.x_m, new.y_m - ep.pose.y_m)
        ep.pose = new
        ep.cover.add(new.x_m, new.y_m)
        if on_step is not None:  # replay only (legbots render, --gui)
            on_step(ep.world, _replay_info(ep, label))
        if arrived(ep):  # stop's floor cue, checked at every sensor sample: the iteration ends on arrival
            reached = True
            break
    feet = int(robot.feet_on_ground())
    ep.min_feet, ep.below3 = min(ep.min_feet, it_feet), ep.below3 + it_below3
    r_oa = oa_reward(max_ir, collided, p.d_k, p.d_collide)
    r_ts = ts_reward(max_light, p.light_low, p.light_high)
    ep.rewards["avoid"] += r_oa  # every iteration's rewards, learned from or not: a performance measure
    if ep.use_light:  # no target search without a light (wander): eq. (9) is not part of the episode's reward
        ep.rewards["search"] += r_ts
    ended = _ended(ep, reached)
    return Outcome(max_ir, max_light, collided, it_feet, it_below3, feet, reached, r_oa, r_ts, ended)


def _ended(ep: NavEpisode, reached: bool) -> bool:
    """The episode ends at arrival (success) or when the robot has fallen."""
    if reached:
        ep.success, ep.finish, ep.t_reach = True, "target", ep.t_s
        return True
    if ep.robot.fallen():
        ep.finish = "fallen"
        return True
    return False


def learn(ep: NavEpisode, o: Outcome) -> dict[str, float | None]:
    """Close each FQL behaviour's pending transition with its reward and next input (Glorennec & Jouffe 1997; OA:
    eq. (8) on the IR, TS: eq. (9) on the light, monolithic: (8) + (9) on all five); the TD errors (None: nothing
    was pending)."""
    td: dict[str, float | None] = {}
    p = ep.params
    held = {  # the rewards (8)-(9) at the stop pose: what the robot standing at the light would be paid
        "avoid": oa_reward(float(ep.ir.max()), False, p.d_k, p.d_collide),
        "search": ts_reward(float(ep.light.max()), p.light_low, p.light_high),
    }
    held[MONOLITHIC] = monolithic_reward(held["avoid"], held["search"])
    for name, b in ep.fql.items():
        if name == MONOLITHIC:
            x_next, r = np.concatenate([ep.ir, ep.light]), monolithic_reward(o.r_oa, o.r_ts)
        else:
            x_next, r = (ep.ir, o.r_oa) if name == "avoid" else (ep.light, o.r_ts)
        v_end = terminal_value(held[name], p.gamma, p.stop_value) if o.reached else 0.0
        td[name] = b.observe(r, x_next, terminal=o.reached, terminal_value=v_end)
        ep.updates[name] += td[name] is not None
    return td


def _step_row(ep: NavEpisode, d: Decision, o: Outcome, td: dict[str, float | None]) -> dict[str, Any]:
    """The steps table's row of one iteration (results/schema.py names the columns)."""
    fql, out, p = ep.fql, d.out, ep.params
    mono = MONOLITHIC in fql
    return {
        "episode": ep.episode,
        "step": ep.it,
        "time_s": round(ep.t_s, 9),
        "x_m": ep.pose.x_m,
        "y_m": ep.pose.y_m,
        "yaw_rad": ep.pose.yaw_rad,
        "ir_left": float(ep.ir[0]),
        "ir_front": float(ep.ir[1]),
        "ir_right": float(ep.ir[2]),
        "light_left": float(ep.light[0]),
        "light_right": float(ep.light[1]),
        "light_x_m": ep.cur.flame_xyz[0],
        "light_y_m": ep.cur.flame_xyz[1],
        "behavior": d.leader,
        "action_avoid": fql["avoid"].dominant_action(d.props["avoid"]) if "avoid" in fql else -1,
        "action_search": fql["search"].dominant_action(d.props["search"]) if "search" in fql else -1,
        "action_fql": fql[MONOLITHIC].dominant_action(d.props[MONOLITHIC]) if mono else -1,
        "w_stop": out.contributions["stop"],
        "w_avoid": out.contributions.get("avoid", 0.0),
        "w_search": out.contributions.get("search", 0.0),
        "w_fql": out.contributions.get(MONOLITHIC, 0.0),
        "w_wander": out.contributions["wander"],
        "forward_cmd": float(out.command[0]),
        "lateral_cmd": float(out.command[1]),
        "turn_cmd": float(out.command[2]),
        "d_s_ir": o.max_ir,
        "d_s_light": o.max_light,
        "reward_avoid": o.r_oa,
        "reward_search": o.r_ts if ep.use_light else math.nan,
        "learned_avoid": td.get("avoid") is not None,
        "learned_search": td.get("search") is not None,
        "learned_fql": td.get(MONOLITHIC) is not None,
        "collision": o.collided,
        "feet_on_ground": o.feet,
        "min_feet_on_ground": o.min_feet,
        "below3_s": o.below3 * p.dt_s,
        "touching": bool(ep.contacts.touching),
        "differs_other": d.differs,
        "a_avoid": d.a_oa,
        "a_search": d.a_ts,
    }


def _stall_rule(ep: NavEpisode, leader: str) -> None:
    """Stall rule (ours, 9c): moved less than stall_min_m over stall_iterations iterations while an IR read above
    eq. (8)'s d_k or a wall/obstacle touched the robot: a scripted escape for escape_iterations, away from the side reading more IR."""
    p = ep.params
    ep.history.append((ep.pose.x_m, ep.pose.y_m))
    n = p.stall_iterations
    if n > 0 and ep.escape_left == 0 and leader != "escape" and len(ep.history) > n:
        moved = math.dist(ep.history[-1], ep.history[-1 - n])
        pressed = float(ep.ir.max()) > p.d_k or bool(ep.contacts.touching)  # near by eq. (8), or touching
        if moved < p.stall_min_m and pressed:
            ep.escape_left, ep.escapes = p.escape_iterations, ep.escapes + 1
            ep.escape_turn = -p.escape_turn if ep.ir[0] >= ep.ir[2] else p.escape_turn  # away from the nearer side
            ep.history.clear()


def _label(ep: NavEpisode, d: Decision) -> str:
    """The replay frame's one-line label: episode, leader, coordinator, FQL updates so far."""
    return (
        f"episode {ep.episode}/{ep.params.n_episodes}: {d.out.leader} ({ep.params.coordinator}); FQL updates "
        + ", ".join(f"{k} {v}" for k, v in ep.updates.items())
    )


def step(ep: NavEpisode, timer: Timer = _no_timer, on_step: StepHook | None = None) -> bool:
    """One FQL iteration: stop's check, `decide`, `act`, `learn`, the step row, the stall rule; False once the
    episode is over (arrival, fall; the caller stops at max_iters)."""
    ep.it += 1
    t = ep.t_s
    tic = time.perf_counter()
    stop_r = stop(arrived(ep)) if ep.use_light else SEA_INACTIVE
    if stop_r.activation >= 1.0:
        ep.success, ep.finish, ep.t_reach = True, "target", t
        timer("fql", time.perf_counter() - tic)
        return False
    d = decide(ep, stop_r, t)
    timer("fql", time.perf_counter() - tic)
    o = act(ep, d.out.command, on_step, _label(ep, d) if on_step is not None else "")
    tic = time.perf_counter()
    td = learn(ep, o)
    timer("fql", time.perf_counter() - tic)
    ep.steps.append(_step_row(ep, d, o, td))
    if o.ended:
        return False
    _stall_rule(ep, d.leader)
    return True


def episode_row(ep: NavEpisode) -> dict[str, Any]:
    """Close the episode (pending FQL transitions dropped) and return its row of the episodes table."""
    for b in ep.fql.values():
        b.drop()
    p, final = ep.params, ep.robot.pose2d()
    lx, ly = ep.cur.flame_xyz[0], ep.cur.flame_xyz[1]
    return {
        "coordinator": p.coordinator,
        "k": p.k,
        "light": p.light,
        "arena": ep.arena.name,
        "home": p.home,
        "episode": ep.episode,
        "success": ep.success,
        "finish": ep.finish,
        "time_s": ep.t_reach,
        "duration_s": ep.t_s,
        "collisions": ep.contacts.onsets,
        "escapes": ep.escapes,
        "iterations": ep.it,
        "reward_avoid": ep.rewards["avoid"],
        "reward_search": ep.rewards["search"] if ep.use_light else math.nan,
        "reward": ep.rewards["avoid"] + ep.rewards["search"],
        "updates_avoid": ep.updates["avoid"],
        "updates_search": ep.updates["search"],
        "updates_fql": ep.updates[MONOLITHIC],
        "coverage": ep.cover.fraction,
        "path_length_m": ep.path,
        "min_feet_on_ground": ep.min_feet,
        "below3_s": ep.below3 * p.dt_s,
        "final_x_m": final.x_m,
        "final_y_m": final.y_m,
        "final_distance_m": math.hypot(final.x_m - lx, final.y_m - ly),
        "start_x_m": ep.start.x_m,
        "start_y_m": ep.start.y_m,
        "start_yaw_rad": ep.start.yaw_rad,
    }


def run_episode(
    unit: Unit,
    episode: int,
    p: Params,
    arena: Arena,
    world: World,
    fql: dict[str, FQLBehavior],
    rng: np.random.Generator,
    timer: Timer = _no_timer,
    on_step: StepHook | None = None,
) -> tuple[dict[str, Any], list[dict[str, Any]]]:
    """One episode from the jittered home pose; returns its episode row and one step row per FQL iteration."""
    ep = reset(episode, p, arena, world, fql, rng)
    while ep.it < ep.max_iters and step(ep, timer, on_step):
        pass
    return episode_row(ep), ep.steps


def run(unit: Unit[Params], ctx: UnitContext, timer: Timer = _no_timer) -> UnitOutput:
    """Run `n_episodes` episodes of one robot with the q-tables kept. Tables: episodes, steps; blobs: final q."""
    p = unit.params
    arena = load_arena(p.arena)
    if p.home not in arena.homes:
        raise ValueError(f"arena {arena.name!r} has no home {p.home!r}; homes: {', '.join(arena.homes)}")
    fql = make_behaviors(p)
    eps: list[dict[str, Any]] = []
    steps: list[dict[str, Any]] = []
    world = World(world_settings(p), connection=ctx.connection)
    try:
        for e in range(1, p.n_episodes + 1):
            row, s = run_episode(unit, e, p, arena, world, fql, ctx.rng, timer, ctx.on_step)
            eps.append(row)
            steps.extend(s)
            ctx.progress(1)
    finally:
        world.close()
    blobs = {f"q_final_{name}.npy": npy_blob(b.system.learner.q) for name, b in fql.items()}
    return UnitOutput(tables={"episodes": pd.DataFrame(eps), "steps": pd.DataFrame(steps)}, blobs=blobs)
