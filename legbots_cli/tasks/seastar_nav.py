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
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from typing import Any

import numpy as np
import pandas as pd

from legbots_cli.behaviors.seastar import (
    SEA_INACTIVE,
    Coordinated,
    FQLBehavior,
    OASettings,
    SeaResponse,
    SeaWanderSettings,
    StopSettings,
    TSSettings,
    coordinate,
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
from legbots_cli.behaviors.wander import WanderSettings, WanderState, wander_update
from legbots_cli.config.arena import Arena, load_arena
from legbots_cli.contracts import StepHook, Unit, UnitContext, UnitOutput, npy_blob
from legbots_cli.sim.arena import BuiltArena, build_arena
from legbots_cli.sim.light_path import light_position, make_light_carried, place_light
from legbots_cli.sim.world import World, WorldSettings
from legbots_cli.tasks.nxt_scene import ContactCounter, jittered_start
from legbots_cli.tasks.params.seastar import SeastarNavParams as Params

MONOLITHIC: str = "fql"  # the monolithic learner's name (coordinator: monolithic)


def episodes(params: Params) -> int:
    """One progress tick per episode."""
    return params.n_episodes


def make_behaviors(p: Params) -> dict[str, FQLBehavior]:
    """Fresh OA-FQL (27 rules x its actions) and TS-FQL (9 rules x its actions) systems, all q at q_init; for the
    monolithic coordinator one FQL over all five inputs (243 rules x the union of both action sets) instead."""
    if p.coordinator == "monolithic":
        acts = monolithic_actions([a.action() for a in p.oa_actions], [a.action() for a in p.ts_actions])
        return {
            MONOLITHIC: FQLBehavior.create(
                MONOLITHIC, monolithic_partitions(), acts, p.alpha, p.gamma, p.epsilon, p.q_init, p.trace_lambda
            )
        }
    out = {
        "avoid": FQLBehavior.create(
            "avoid",
            oa_partitions(),
            [a.action() for a in p.oa_actions],
            p.alpha,
            p.gamma,
            p.epsilon,
            p.q_init,
            p.trace_lambda,
        )
    }
    if p.light != "none":
        out["search"] = FQLBehavior.create(
            "search",
            ts_partitions(),
            [a.action() for a in p.ts_actions],
            p.alpha,
            p.gamma,
            p.epsilon,
            p.q_init,
            p.trace_lambda,
        )
    return out


def _robot_api() -> tuple[Any, Any, Any]:
    """The sea-star robot of the contract (robots/seastar/robot.py): SeaStar, SeaStarCommand, Pose2D."""
    from legbots_cli.robots.seastar.robot import Pose2D, SeaStar, SeaStarCommand

    return SeaStar, SeaStarCommand, Pose2D


class Coverage:
    """Cells of a square grid over the arena visited by the body centre."""

    def __init__(self, arena: Arena, cell_m: float) -> None:
        self.nx = max(1, math.ceil(arena.size_x_m / cell_m))
        self.ny = max(1, math.ceil(arena.size_y_m / cell_m))
        self.cell = cell_m
        self.seen: set[tuple[int, int]] = set()

    def add(self, x: float, y: float) -> None:
        i = min(self.nx - 1, max(0, int(x / self.cell)))
        j = min(self.ny - 1, max(0, int(y / self.cell)))
        self.seen.add((i, j))

    @property
    def fraction(self) -> float:
        return len(self.seen) / (self.nx * self.ny)


Timer = Callable[[str, float], None]  # (what, seconds) - the bench's hook for FQL vs episode wall time


def _no_timer(what: str, seconds: float) -> None:
    return None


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
    SeaStar, SeaStarCommand, Pose2D = _robot_api()
    world.reset()
    built: BuiltArena = build_arena(world, arena)
    moving = p.light == "moving" and arena.light_path is not None
    if moving:
        make_light_carried(world, built)
    home = arena.homes[p.home]
    start = jittered_start(home, p.pose_jitter_xy_m, p.pose_jitter_yaw_rad, rng)
    robot = SeaStar(world, start=Pose2D(start.x_m, start.y_m, start.yaw_rad))
    contacts = ContactCounter(built.solid)
    contacts.update(world, robot.body)  # touching at the start is not a collision of this episode
    contacts.onsets = 0
    cover = Coverage(arena, p.coverage_cell_m)
    stop_s = StopSettings(p.arrive_radius_m)
    oa_s, ts_s = OASettings(p.ir_on, p.ir_full), TSSettings(p.light_on, p.light_full)
    wander_s = SeaWanderSettings(p.wander_speed, p.wander_turn_max, p.wander_period_s)
    wstate = WanderState()
    t0 = world.t_s
    sub_s = p.iteration_s / p.samples_per_iteration
    max_iters = int(math.ceil(p.timeout_s / p.iteration_s))
    use_light = p.light != "none"

    def arrived(b: BuiltArena) -> bool:
        q = robot.pose()
        return use_light and on_target_mat((q.x_m, q.y_m), (b.flame_xyz[0], b.flame_xyz[1]), stop_s)

    def read(t: float) -> tuple[np.ndarray, np.ndarray, BuiltArena]:
        b = place_light(world, built, arena, *light_position(arena, t)) if moving else built
        ir = np.asarray(robot.ir_readings(b, rng), dtype=np.float64)
        light = np.asarray(robot.light_readings(b, rng), dtype=np.float64)
        return ir, light, b

    ir, light, cur = read(0.0)
    history: list[tuple[float, float]] = []  # body (x, y) at the end of each iteration, for the stall rule
    escape_left, escape_turn, escapes = 0, 0.0, 0
    steps: list[dict[str, Any]] = []
    rewards = {"avoid": 0.0, "search": 0.0}
    updates = {"avoid": 0, "search": 0, MONOLITHIC: 0}
    mono = MONOLITHIC in fql
    success, finish, t_reach, path, min_feet, below3 = False, "timeout", math.nan, 0.0, 5, 0
    pose = robot.pose()
    cover.add(pose.x_m, pose.y_m)
    it = 0
    for it in range(1, max_iters + 1):
        t = world.t_s - t0
        tic = time.perf_counter()
        stop_r = stop(arrived(cur)) if use_light else SEA_INACTIVE
        if stop_r.activation >= 1.0:
            success, finish, t_reach = True, "target", t
            timer("fql", time.perf_counter() - tic)
            break
        wstate = wander_update(wstate, t, WanderSettings(wander_s.speed, wander_s.turn_max, wander_s.period_s), rng)
        a_oa = oa_activation(ir, oa_s)
        a_ts = ts_activation(light, ts_s) if use_light else 0.0
        if mono:  # stop > the one learner > wander, the same node hierarchy (issue 20: like-for-like)
            act = monolithic_activation(a_oa, a_ts)
            props = {MONOLITHIC: fql[MONOLITHIC].propose(np.concatenate([ir, light]), act, rng)}
            ordered: list[tuple[str, SeaResponse]] = [
                ("stop", stop_r),
                (MONOLITHIC, props[MONOLITHIC].response),
                ("wander", wander(wstate, wander_s)),
            ]
            out = coordinate("hybrid", ordered, p.k)
            other = coordinate("competitive", ordered)
        else:
            props = {"avoid": fql["avoid"].propose(ir, a_oa, rng)}
            if "search" in fql:
                props["search"] = fql["search"].propose(light, a_ts, rng)
            ordered = [
                ("stop", stop_r),
                ("avoid", props["avoid"].response),
                ("search", props["search"].response if "search" in props else SEA_INACTIVE),
                ("wander", wander(wstate, wander_s)),
            ]
            out = coordinate(p.coordinator, ordered, p.k)
            other = coordinate("competitive" if p.coordinator == "hybrid" else "hybrid", ordered, p.k)
        differs = bool(np.max(np.abs(out.command - other.command)) > 1e-9)  # the other coordinator's command
        leader = out.leader
        if escape_left > 0:  # the stall rule's scripted escape overrides the coordinator; nobody learns from it
            escape_left -= 1
            cmd = (p.escape_forward, 0.0, escape_turn)
            out = Coordinated(np.asarray(cmd, dtype=np.float64), 1.0, {n: 0.0 for n, _ in ordered})
            leader = "escape"
        elif p.learn:
            for name, b in fql.items():
                if out.contributions[name] > 0.0:
                    b.commit(props[name], out.contributions[name] if p.credit == "share" else 1.0)
        timer("fql", time.perf_counter() - tic)
        robot.command(
            SeaStarCommand(forward=float(out.command[0]), lateral=float(out.command[1]), turn=float(out.command[2]))
        )
        max_ir, max_light, collided, it_feet, it_below3, reached = 0.0, 0.0, False, 5, 0, False
        for _ in range(p.samples_per_iteration):
            adv = robot.advance(sub_s)
            it_feet, it_below3 = min(it_feet, adv.min_feet_on_ground), it_below3 + adv.steps_below_3
            collided = contacts.update(world, robot.body) > 0 or collided
            ir, light, cur = read(world.t_s - t0)
            max_ir, max_light = max(max_ir, float(ir.max())), max(max_light, float(light.max()))
            new = robot.pose()
            path += math.hypot(new.x_m - pose.x_m, new.y_m - pose.y_m)
            pose = new
            cover.add(pose.x_m, pose.y_m)
            if on_step is not None:  # replay only (legbots render, --gui)
                on_step(
                    world,
                    {
                        "episode": episode,
                        "t_s": round(world.t_s - t0, 9),
                        "x_m": pose.x_m,
                        "y_m": pose.y_m,
                        "yaw_rad": pose.yaw_rad,
                        "step": it,
                        "label": f"episode {episode}/{p.n_episodes}: {out.leader} ({p.coordinator}); FQL updates "
                        + ", ".join(f"{k} {v}" for k, v in updates.items()),
                    },
                )
            if arrived(cur):  # stop's floor cue, checked at every sensor sample: the iteration ends on arrival
                reached = True
                break
        feet = int(robot.feet_on_ground())
        min_feet, below3 = min(min_feet, it_feet), below3 + it_below3
        tic = time.perf_counter()
        r_oa = oa_reward(max_ir, collided, p.d_k, p.d_collide)
        r_ts = ts_reward(max_light, p.light_low, p.light_high)
        rewards["avoid"] += r_oa  # every iteration's rewards, learned from or not: a performance measure
        if use_light:  # no target search without a light (wander): eq. (9) is not part of the episode's reward
            rewards["search"] += r_ts
        td: dict[str, float | None] = {}
        for name, b in fql.items():
            if name == MONOLITHIC:
                x_next, r = np.concatenate([ir, light]), monolithic_reward(r_oa, r_ts)
            else:
                x_next, r = (ir, r_oa) if name == "avoid" else (light, r_ts)
            td[name] = b.observe(r, x_next, terminal=reached)
            updates[name] += td[name] is not None
        timer("fql", time.perf_counter() - tic)
        lx, ly = cur.flame_xyz[0], cur.flame_xyz[1]
        steps.append(
            {
                "episode": episode,
                "step": it,
                "time_s": round(world.t_s - t0, 9),
                "x_m": pose.x_m,
                "y_m": pose.y_m,
                "yaw_rad": pose.yaw_rad,
                "ir_left": float(ir[0]),
                "ir_front": float(ir[1]),
                "ir_right": float(ir[2]),
                "light_left": float(light[0]),
                "light_right": float(light[1]),
                "light_x_m": lx,
                "light_y_m": ly,
                "behavior": leader,
                "action_avoid": fql["avoid"].dominant_action(props["avoid"]) if "avoid" in fql else -1,
                "action_search": fql["search"].dominant_action(props["search"]) if "search" in fql else -1,
                "action_fql": fql[MONOLITHIC].dominant_action(props[MONOLITHIC]) if mono else -1,
                "w_stop": out.contributions["stop"],
                "w_avoid": out.contributions.get("avoid", 0.0),
                "w_search": out.contributions.get("search", 0.0),
                "w_fql": out.contributions.get(MONOLITHIC, 0.0),
                "w_wander": out.contributions["wander"],
                "forward_cmd": float(out.command[0]),
                "lateral_cmd": float(out.command[1]),
                "turn_cmd": float(out.command[2]),
                "d_s_ir": max_ir,
                "d_s_light": max_light,
                "reward_avoid": r_oa,
                "reward_search": r_ts if use_light else math.nan,
                "learned_avoid": td.get("avoid") is not None,
                "learned_search": td.get("search") is not None,
                "learned_fql": td.get(MONOLITHIC) is not None,
                "collision": collided,
                "feet_on_ground": feet,
                "min_feet_on_ground": it_feet,
                "below3_s": it_below3 * p.dt_s,
                "touching": bool(contacts.touching),
                "differs_other": differs,
                "a_avoid": a_oa,
                "a_search": a_ts,
            }
        )
        if reached:
            success, finish, t_reach = True, "target", world.t_s - t0
            break
        if robot.fallen():
            finish = "fallen"
            break
        history.append((pose.x_m, pose.y_m))
        n = p.stall_iterations
        if n > 0 and escape_left == 0 and leader != "escape" and len(history) > n:
            moved = math.dist(history[-1], history[-1 - n])
            pressed = oa_activation(ir, oa_s) > 0.0 or bool(contacts.touching)
            if moved < p.stall_min_m and pressed:
                escape_left, escapes = p.escape_iterations, escapes + 1
                escape_turn = -p.escape_turn if ir[0] >= ir[2] else p.escape_turn  # away from the nearer side
                history.clear()
    for b in fql.values():
        b.drop()
    final = robot.pose()
    lx, ly = cur.flame_xyz[0], cur.flame_xyz[1]
    row = {
        "coordinator": p.coordinator,
        "k": p.k,
        "light": p.light,
        "arena": arena.name,
        "home": p.home,
        "episode": episode,
        "success": success,
        "finish": finish,
        "time_s": t_reach,
        "duration_s": world.t_s - t0,
        "collisions": contacts.onsets,
        "escapes": escapes,
        "iterations": it,
        "reward_avoid": rewards["avoid"],
        "reward_search": rewards["search"] if use_light else math.nan,
        "reward": rewards["avoid"] + rewards["search"],
        "updates_avoid": updates["avoid"],
        "updates_search": updates["search"],
        "updates_fql": updates[MONOLITHIC],
        "coverage": cover.fraction,
        "path_length_m": path,
        "min_feet_on_ground": min_feet,
        "below3_s": below3 * p.dt_s,
        "final_x_m": final.x_m,
        "final_y_m": final.y_m,
        "final_distance_m": math.hypot(final.x_m - lx, final.y_m - ly),
        "start_x_m": start.x_m,
        "start_y_m": start.y_m,
        "start_yaw_rad": start.yaw_rad,
    }
    return row, steps


def run(unit: Unit[Params], ctx: UnitContext, timer: Timer = _no_timer) -> UnitOutput:
    """Run `n_episodes` episodes of one robot with the q-tables kept. Tables: episodes, steps; blobs: final q."""
    p = unit.params
    arena = load_arena(p.arena)
    if p.home not in arena.homes:
        raise ValueError(f"arena {arena.name!r} has no home {p.home!r}; homes: {', '.join(arena.homes)}")
    fql = make_behaviors(p)
    eps: list[dict[str, Any]] = []
    steps: list[dict[str, Any]] = []
    world = World(WorldSettings(dt_s=p.dt_s), connection=ctx.connection)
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
