"""Reach-target task (Wicaksono et al. 2011, secs. 3.1 and 4.1-4.3): an NXT robot drives from a home pose to
the candle under subsumption or motor-schema coordination; one episode per unit.

Structure: `reset` (an `EpisodeState`: the robot placed, 3 draws of start jitter), `step(state, rng)` once per
control step (draws: the sensors, then wander's redraw when due, or with `wander: noise` the motor-schema robot's
noise-schema redraw) until it returns True, `finish` (the episode row)."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from legbots_cli.behaviors import (
    AvoidSettings,
    NoiseSettings,
    NoiseState,
    Readings,
    SeekSettings,
    StopSettings,
    WanderSettings,
    WanderState,
    avoid,
    avoid_vector,
    noise_update,
    noise_vector,
    seek,
    seek_vector,
    stop,
    wander,
    wander_update,
    wander_vector,
)
from legbots_cli.config.arena import Arena, load_arena
from legbots_cli.contracts import StepHook, Unit, UnitContext, UnitOutput, table
from legbots_cli.coordination.motor_schema import SchemaDrive, motor_schema
from legbots_cli.coordination.subsumption import subsumption
from legbots_cli.coordination.types import Decision
from legbots_cli.robots.nxt import NXT_MOUNTS
from legbots_cli.sim.world import World, WorldSettings
from legbots_cli.tasks.nxt_scene import NxtBody, drive, place_nxt, sense
from legbots_cli.tasks.params.nxt import ReachTargetParams as Params

BEHAVIORS: tuple[str, ...] = ("avoid", "stop", "seek", "wander")
CLEARANCE_CAP_M: float = 0.5  # clearances beyond this are not resolved (reported as this value), m
SECONDS_PER_COST: float = 5.0  # s per unit of cost, an upper bound: execution/timeouts.py
# measured: quick 4.6 s, paper 1.6 s on average


@dataclass(frozen=True)
class StepRow:
    """One logged control step (the `steps` table)."""

    time_s: float
    x_m: float
    y_m: float
    yaw_rad: float
    us_left_cm: float
    us_right_cm: float
    light_left: float
    light_right: float
    behavior: str
    wheel_left_cmd: float
    wheel_right_cmd: float
    w_avoid: float  # motor-schema weight (subsumption: 1 for the winner, else 0) of each behaviour
    w_stop: float
    w_seek: float
    w_wander: float


@dataclass(frozen=True)
class EpisodeRow:
    """The outcome of one episode (the `episodes` table; the run writer adds the unit's identity)."""

    home: str
    coordinator: str
    arena: str
    success: bool
    time_to_target_s: float
    duration_s: float
    path_length_m: float
    collisions: int
    min_clearance_m: float
    mean_abs_turn_rate_rad_s: float
    sharp_turns: int
    mean_speed_m_s: float
    final_distance_m: float
    target_seen_frac: float
    target_lost_s: float
    start_x_m: float
    start_y_m: float
    start_yaw_rad: float


def episodes(params: Params) -> int:
    """One episode per unit."""
    return 1


def _decide(params: Params, r: Readings, wstate: WanderState, nstate: NoiseState, yaw_rad: float) -> Decision:
    """Sec. 3.1: subsumption of avoid > stop > seek > wander, or the motor-schema sum of avoid, seek and wander
    (subsumption's own wander as a vector; `wander: noise`, a labelled variant only: Arkin's noise schema)."""
    av = AvoidSettings(
        params.us_near_cm, params.us_very_near_cm, params.avoid_speed, params.avoid_turn, NXT_MOUNTS.us_left.yaw_rad
    )
    sk = SeekSettings(params.light_near, params.cruise_speed, params.seek_turn_gain, NXT_MOUNTS.light_left.yaw_rad)
    wa = WanderSettings(params.cruise_speed, params.wander_turn_max, params.wander_period_s)
    s = stop(r, StopSettings(params.light_stop))
    if params.coordinator == "subsumption":
        return subsumption(avoid(r, av), s, seek(r, sk), wander(wstate, wa))
    if params.wander == "noise":
        wander_vec = noise_vector(nstate, yaw_rad, params.gain_wander)
    else:
        wander_vec = wander_vector(wstate, params.schema_turn_gain, params.gain_wander)
    vectors = {
        "avoid": avoid_vector(r, av, params.gain_avoid),
        "seek": seek_vector(r, sk, params.gain_seek),
        "wander": wander_vec,
    }
    return motor_schema(vectors, s.active, SchemaDrive(params.cruise_speed, params.schema_turn_gain))


def _clearance(world: World, robot: int, solids: tuple[int, ...]) -> float:
    """Distance from the robot to the nearest wall or obstacle, capped at CLEARANCE_CAP_M, m."""
    best = CLEARANCE_CAP_M
    for body in solids:
        for distance_m, _ in world.closest_points(robot, body, CLEARANCE_CAP_M):
            best = min(best, distance_m)
    return max(best, 0.0)


@dataclass
class EpisodeState:
    """The episode in progress: the robot in its scene, the wander / noise memories, the measures, the rows."""

    params: Params
    arena: Arena
    body: NxtBody
    log_every: int  # every log_every-th control step goes to the steps table
    max_steps: int  # the last control step index (timeout)
    wstate: WanderState = field(default_factory=WanderState)
    nstate: NoiseState = field(default_factory=NoiseState)
    k: int = 0  # index of the current control step
    done: bool = False
    rows: list[StepRow] = field(default_factory=list)
    min_clear: float = CLEARANCE_CAP_M
    abs_turn_sum: float = 0.0  # sum of |yaw rate| over the moves, rad/s
    sharp_turns: int = 0
    sharp: bool = False  # the last move turned faster than sharp_turn_rad_s
    seen: int = 0  # control steps with the candle in sight
    lost_steps: int = 0  # control steps without the candle in sight after it was first seen
    ever_seen: bool = False
    success: bool = False
    t_hit: float = math.nan


def reset(world: World, p: Params, arena: Arena, rng: np.random.Generator) -> EpisodeState:
    """Place the robot at its jittered home (3 draws from rng) in a fresh scene and read its first contacts."""
    body = place_nxt(world, arena, p, rng)
    body.contacts.update(world, body.scene.robot.body)  # later steps' contacts are read by `drive`
    log_every = max(1, round(p.log_period_s / body.period_s))
    return EpisodeState(p, arena, body, log_every, int(math.ceil(p.timeout_s / body.period_s)))


def step(st: EpisodeState, rng: np.random.Generator, on_step: StepHook | None = None) -> bool:
    """One control step (sec. 3.1): sense, coordinate, measure, log, then stop at the candle or drive; True at the
    episode's end (stop fired or timeout)."""
    if st.done:
        return True
    p, body = st.params, st.body
    t = body.t_s()
    readings = sense(body, rng)
    if p.coordinator == "motor_schema" and p.wander == "noise":
        st.nstate = noise_update(st.nstate, t, NoiseSettings(p.noise_persistence_s), rng)
    else:
        st.wstate = wander_update(
            st.wstate, t, WanderSettings(p.cruise_speed, p.wander_turn_max, p.wander_period_s), rng
        )
    d = _decide(p, readings, st.wstate, st.nstate, body.pose.yaw_rad)
    in_sight = max(readings.light_left, readings.light_right) > p.light_near
    st.seen += int(in_sight)
    st.ever_seen = st.ever_seen or in_sight
    st.lost_steps += int(st.ever_seen and not in_sight)
    st.min_clear = min(st.min_clear, _clearance(body.world, body.scene.robot.body, body.scene.built.solid))
    if on_step is not None:
        _call_hook(st, t, d, on_step)
    if st.k % st.log_every == 0 or d.stop or st.k == st.max_steps:
        st.rows.append(_step_row(t, body, readings, d))
    if d.stop:
        st.success, st.t_hit, st.done = True, t, True
        body.scene.robot.set_wheels(0.0, 0.0)
        return True
    if st.k == st.max_steps:
        st.done = True
        return True
    _move(st, d)
    st.k += 1
    return False


def _move(st: EpisodeState, d: Decision) -> None:
    """Drive one control period and measure the move's yaw rate (mean |rate|, sharp-turn onsets)."""
    old = st.body.pose
    drive(st.body, d.left, d.right)
    new = st.body.pose
    dyaw = math.atan2(math.sin(new.yaw_rad - old.yaw_rad), math.cos(new.yaw_rad - old.yaw_rad))
    rate = abs(dyaw) / st.body.period_s
    st.abs_turn_sum += rate
    if rate > st.params.sharp_turn_rad_s and not st.sharp:
        st.sharp_turns += 1
    st.sharp = rate > st.params.sharp_turn_rad_s


def _call_hook(st: EpisodeState, t: float, d: Decision, on_step: StepHook) -> None:
    """The replay hook of one control step (legbots render, --gui)."""
    pose = st.body.pose
    on_step(
        st.body.world,
        {
            "episode": 1,
            "t_s": round(t, 9),
            "x_m": pose.x_m,
            "y_m": pose.y_m,
            "yaw_rad": pose.yaw_rad,
            "behavior": d.behavior,
            "label": f"{st.params.coordinator}: {d.behavior}",
        },
    )


def _step_row(t: float, body: NxtBody, r: Readings, d: Decision) -> StepRow:
    """One row of the steps table."""
    w = {b: float(d.weights.get(b, 0.0)) for b in BEHAVIORS}
    pose = body.pose
    return StepRow(
        round(t, 9),
        pose.x_m,
        pose.y_m,
        pose.yaw_rad,
        r.us_left_cm,
        r.us_right_cm,
        r.light_left,
        r.light_right,
        d.behavior,
        d.left,
        d.right,
        w["avoid"],
        w["stop"],
        w["seek"],
        w["wander"],
    )


def finish(st: EpisodeState) -> EpisodeRow:
    """The episode's row of the episodes table (read before the world closes)."""
    p, body = st.params, st.body
    pose, start = body.pose, body.start
    duration = body.t_s()
    path = body.path_m
    return EpisodeRow(
        home=p.home,
        coordinator=p.coordinator,
        arena=st.arena.name,
        success=st.success,
        time_to_target_s=st.t_hit,
        duration_s=duration,
        path_length_m=path,
        collisions=body.contacts.onsets,
        min_clearance_m=st.min_clear,
        mean_abs_turn_rate_rad_s=st.abs_turn_sum / max(st.k, 1),
        sharp_turns=st.sharp_turns,
        mean_speed_m_s=path / duration if duration > 0 else 0.0,
        final_distance_m=math.hypot(pose.x_m - st.arena.candle.x_m, pose.y_m - st.arena.candle.y_m),
        target_seen_frac=st.seen / (st.k + 1),
        target_lost_s=st.lost_steps * body.period_s,
        start_x_m=start.x_m,
        start_y_m=start.y_m,
        start_yaw_rad=start.yaw_rad,
    )


def run(unit: Unit[Params], ctx: UnitContext) -> UnitOutput:
    """Run one episode: place the robot at its (jittered) home, sense-coordinate-act until stop fires or timeout."""
    params = unit.params
    arena = load_arena(params.arena)
    world = World(WorldSettings(dt_s=params.dt_s), connection=ctx.connection)
    try:
        st = reset(world, params, arena, ctx.rng)
        while not step(st, ctx.rng, ctx.on_step):
            pass
        episode = finish(st)
    finally:
        world.close()
    ctx.progress(1)
    return UnitOutput(tables={"episodes": table([episode], EpisodeRow), "steps": table(st.rows, StepRow)})
