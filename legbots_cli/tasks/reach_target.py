"""Reach-target task (Wicaksono et al. 2011, secs. 3.1 and 4.1-4.3): an NXT robot drives from a home pose to
the candle under subsumption or motor-schema coordination; one episode per unit."""

from __future__ import annotations

import math
from dataclasses import dataclass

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
)
from legbots_cli.behaviors.readings import RangeLatch
from legbots_cli.config.arena import load_arena
from legbots_cli.contracts import Unit, UnitContext, UnitOutput, table
from legbots_cli.coordination.motor_schema import SchemaDrive, motor_schema
from legbots_cli.coordination.subsumption import subsumption
from legbots_cli.coordination.types import Decision
from legbots_cli.robots.nxt import NXT_MOUNTS
from legbots_cli.sim.sensors import LightModel, UltrasonicModel
from legbots_cli.sim.world import World, WorldSettings
from legbots_cli.tasks.nxt_scene import ContactCounter, jittered_start, open_scene
from legbots_cli.tasks.params.nxt import ReachTargetParams as Params

BEHAVIORS: tuple[str, ...] = ("avoid", "stop", "seek", "wander")
CLEARANCE_CAP_M: float = 0.5  # clearances beyond this are not resolved (reported as this value), m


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
    """Sec. 3.1: subsumption of avoid > stop > seek > wander, or the motor-schema sum of avoid, seek and noise."""
    av = AvoidSettings(
        params.us_near_cm, params.us_very_near_cm, params.avoid_speed, params.avoid_turn, NXT_MOUNTS.us_left.yaw_rad
    )
    sk = SeekSettings(params.light_near, params.cruise_speed, params.seek_turn_gain, NXT_MOUNTS.light_left.yaw_rad)
    wa = WanderSettings(params.cruise_speed, params.wander_turn_max, params.wander_period_s)
    s = stop(r, StopSettings(params.light_stop))
    if params.coordinator == "subsumption":
        return subsumption(avoid(r, av), s, seek(r, sk), wander(wstate, wa))
    vectors = {
        "avoid": avoid_vector(r, av, params.gain_avoid),
        "seek": seek_vector(r, sk, params.gain_seek),
        "wander": noise_vector(nstate, yaw_rad, params.gain_wander),  # Arkin's noise schema = the wander contribution
    }
    return motor_schema(vectors, s.active, SchemaDrive(params.cruise_speed, params.schema_turn_gain))


def _clearance(world: World, robot: int, solids: tuple[int, ...]) -> float:
    best = CLEARANCE_CAP_M
    for body in solids:
        for distance_m, _ in world.closest_points(robot, body, CLEARANCE_CAP_M):
            best = min(best, distance_m)
    return max(best, 0.0)


def run(unit: Unit[Params], ctx: UnitContext) -> UnitOutput:
    """Run one episode: place the robot at its (jittered) home, sense-coordinate-act until stop fires or timeout."""
    params = unit.params
    rng = ctx.rng
    arena = load_arena(params.arena)
    home = arena.homes[params.home]
    start = jittered_start(home, params.pose_jitter_xy_m, params.pose_jitter_yaw_rad, rng)

    world = World(WorldSettings(dt_s=params.dt_s), connection=ctx.connection)
    try:
        scene = open_scene(
            world,
            arena,
            start,
            UltrasonicModel(params.us_cone_rad, params.us_rays, params.us_noise_cm, params.us_min_range_cm),
            LightModel(params.light_cos_power, params.light_noise),
        )
        robot, sensors, solids = scene.robot, scene.sensors, scene.built.solid
        contacts = ContactCounter(tuple(solids))
        t0 = world.t_s
        n_sub = max(1, round(params.control_period_s / params.dt_s))
        period = n_sub * params.dt_s
        log_every = max(1, round(params.log_period_s / period))
        max_steps = int(math.ceil(params.timeout_s / period))

        wstate = WanderState()
        nstate = NoiseState()
        rows: list[StepRow] = []
        min_clear = CLEARANCE_CAP_M
        path = 0.0
        abs_turn_sum = 0.0
        sharp_turns = 0
        sharp = False
        seen = 0
        lost_steps = 0  # control steps without the candle in sight after it was first seen
        ever_seen = False
        success = False
        t_hit = float("nan")
        latch = RangeLatch(params.us_near_cm)
        pose = robot.pose()
        k = 0
        for k in range(max_steps + 1):
            t = world.t_s - t0
            contacts.update(world, robot.body)
            readings = latch.apply(sensors.read(pose, rng), *contacts.sides(pose))
            if params.coordinator == "subsumption":
                wstate = wander_update(
                    wstate, t, WanderSettings(params.cruise_speed, params.wander_turn_max, params.wander_period_s), rng
                )
            else:
                nstate = noise_update(nstate, t, NoiseSettings(params.noise_persistence_s), rng)
            d = _decide(params, readings, wstate, nstate, pose.yaw_rad)
            in_sight = max(readings.light_left, readings.light_right) > params.light_near
            seen += int(in_sight)
            ever_seen = ever_seen or in_sight
            lost_steps += int(ever_seen and not in_sight)
            min_clear = min(min_clear, _clearance(world, robot.body, solids))
            if ctx.on_step is not None:
                ctx.on_step(
                    world,
                    {
                        "episode": 1,
                        "t_s": round(t, 9),
                        "x_m": pose.x_m,
                        "y_m": pose.y_m,
                        "yaw_rad": pose.yaw_rad,
                        "behavior": d.behavior,
                        "label": f"{params.coordinator}: {d.behavior}",
                    },
                )
            if k % log_every == 0 or d.stop or k == max_steps:
                w = {b: float(d.weights.get(b, 0.0)) for b in BEHAVIORS}
                rows.append(
                    StepRow(
                        round(t, 9),
                        pose.x_m,
                        pose.y_m,
                        pose.yaw_rad,
                        readings.us_left_cm,
                        readings.us_right_cm,
                        readings.light_left,
                        readings.light_right,
                        d.behavior,
                        d.left,
                        d.right,
                        w["avoid"],
                        w["stop"],
                        w["seek"],
                        w["wander"],
                    )
                )
            if d.stop:
                success, t_hit = True, t
                robot.set_wheels(0.0, 0.0)
                break
            if k == max_steps:
                break
            robot.set_wheels(d.left, d.right)
            world.step(n_sub)
            new = robot.pose()
            path += math.hypot(new.x_m - pose.x_m, new.y_m - pose.y_m)
            dyaw = math.atan2(math.sin(new.yaw_rad - pose.yaw_rad), math.cos(new.yaw_rad - pose.yaw_rad))
            rate = abs(dyaw) / period
            abs_turn_sum += rate
            if rate > params.sharp_turn_rad_s and not sharp:
                sharp_turns += 1
            sharp = rate > params.sharp_turn_rad_s
            pose = new
        n_moves = max(k, 1)
        duration = world.t_s - t0
        final_dist = math.hypot(pose.x_m - arena.candle.x_m, pose.y_m - arena.candle.y_m)
    finally:
        world.close()

    episode = EpisodeRow(
        home=params.home,
        coordinator=params.coordinator,
        arena=arena.name,
        success=success,
        time_to_target_s=t_hit,
        duration_s=duration,
        path_length_m=path,
        collisions=contacts.onsets,
        min_clearance_m=min_clear,
        mean_abs_turn_rate_rad_s=abs_turn_sum / n_moves,
        sharp_turns=sharp_turns,
        mean_speed_m_s=path / duration if duration > 0 else 0.0,
        final_distance_m=final_dist,
        target_seen_frac=seen / (k + 1),
        target_lost_s=lost_steps * period,
        start_x_m=start.x_m,
        start_y_m=start.y_m,
        start_yaw_rad=start.yaw_rad,
    )
    ctx.progress(1)
    return UnitOutput(tables={"episodes": table([episode], EpisodeRow), "steps": table(rows, StepRow)})
