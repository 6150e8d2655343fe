"""Reach-target task (Wicaksono et al. 2011, secs. 3.1 and 4.1-4.3): an NXT robot drives from a home pose to
the candle under subsumption or motor-schema coordination; one episode per unit."""

from __future__ import annotations

import math
from typing import Literal

import pandas as pd
from pydantic import Field, ValidationInfo, field_validator, model_validator

from legbots_cli.behaviors import (AvoidSettings, Readings, SeekSettings, StopSettings, WanderSettings,
                                   WanderState, avoid, seek, stop, wander, wander_update)
from legbots_cli.config.arena import load_arena
from legbots_cli.config.errors import ConfigError
from legbots_cli.coordination.motor_schema import motor_schema
from legbots_cli.coordination.subsumption import subsumption
from legbots_cli.coordination.types import Decision
from legbots_cli.sim.sensors import LightModel, UltrasonicModel
from legbots_cli.sim.world import World, WorldSettings
from legbots_cli.tasks.base import TaskParams, Unit, UnitContext, UnitOutput
from legbots_cli.tasks.nxt_scene import ContactCounter, jittered_start, open_scene

BEHAVIORS: tuple[str, ...] = ("avoid", "stop", "seek", "wander")
CLEARANCE_CAP_M: float = 0.5  # clearances beyond this are not resolved (reported as this value), m


class Params(TaskParams):
    """Knobs of the reach-target task; defaults are plausible values where the paper is silent (see the report)."""

    arena: str = "complete"  # arena name (arenas/<name>.yaml) or path
    home: str = "home1"  # key of the arena's homes
    coordinator: Literal["subsumption", "motor_schema"] = "subsumption"
    timeout_s: float = Field(default=120.0, gt=0.0, le=3600.0)  # episode ends unsuccessfully after this, s
    dt_s: float = Field(default=1.0 / 240.0, gt=0.0, le=0.02)  # physics time step, s
    control_period_s: float = Field(default=0.05, gt=0.0, le=1.0)  # sense-act cycle of the NXC loop, s
    log_period_s: float = Field(default=0.1, gt=0.0, le=10.0)  # thinning of the steps table, s
    pose_jitter_xy_m: float = Field(default=0.01, ge=0.0, le=0.5)  # std of the start position jitter, m
    pose_jitter_yaw_rad: float = Field(default=0.035, ge=0.0, le=1.0)  # std of the start heading jitter, rad
    us_noise_cm: float = Field(default=1.0, ge=0.0, le=50.0)  # ultrasonic noise std, cm
    us_rays: int = Field(default=7, ge=1, le=64)  # rays per ultrasonic cone
    us_cone_rad: float = Field(default=math.radians(30.0), gt=0.0, le=math.pi)  # ultrasonic cone width, rad
    light_noise: float = Field(default=2.0, ge=0.0, le=100.0)  # light sensor noise std, raw counts
    light_cos_power: float = Field(default=1.0, ge=0.0, le=10.0)  # exponent of the light sensor's cosine gain
    cruise_speed: float = Field(default=0.5, ge=0.0, le=1.0)  # forward command of seek and wander
    avoid_speed: float = Field(default=0.2, ge=0.0, le=1.0)  # forward (or reverse when very near) command of avoid
    avoid_turn: float = Field(default=0.4, ge=0.0, le=1.0)  # turn command of avoid
    seek_turn_gain: float = Field(default=0.4, ge=0.0, le=1.0)  # turn command of seek at full imbalance
    wander_turn_max: float = Field(default=0.2, ge=0.0, le=1.0)  # wander's random turn bound
    wander_period_s: float = Field(default=1.0, gt=0.0, le=60.0)  # wander redraws its turn this often, s
    us_near_cm: float = Field(default=25.0, gt=0.0, le=255.0)  # avoid releaser: obstacle "near", cm
    us_very_near_cm: float = Field(default=10.0, ge=0.0, le=255.0)  # avoid at full activation / reverses, cm
    light_near: float = Field(default=230.0, ge=0.0, le=1024.0)  # seek releaser: candle "near", raw counts
    light_stop: float = Field(default=700.0, ge=0.0, le=1024.0)  # stop releaser: candle "very near", raw counts
    gain_avoid: float = Field(default=1.0, ge=0.0, le=10.0)  # motor-schema gain of avoid
    gain_seek: float = Field(default=0.7, ge=0.0, le=10.0)  # motor-schema gain of seek
    gain_wander: float = Field(default=0.3, ge=0.0, le=10.0)  # motor-schema gain of wander
    sharp_turn_rad_s: float = Field(default=2.0, gt=0.0, le=50.0)  # a yaw rate above this counts as a sharp turn

    @model_validator(mode="after")
    def _consistent(self) -> "Params":
        if self.us_very_near_cm >= self.us_near_cm:
            raise ValueError("us_very_near_cm must be below us_near_cm")
        if self.light_stop <= self.light_near:
            raise ValueError("light_stop must be above light_near")
        if self.control_period_s < self.dt_s:
            raise ValueError("control_period_s must be at least dt_s")
        return self

    @field_validator("arena")
    @classmethod
    def _known_arena(cls, v: str) -> str:
        try:
            load_arena(v)  # a broken arena file raises ConfigError naming that file's line
        except ConfigError as e:
            if e.file is None or e.message == "no such arena file":  # unknown name: point at this field
                raise ValueError(e.message) from None
            raise
        return v

    @field_validator("home")
    @classmethod
    def _known_home(cls, v: str, info: ValidationInfo) -> str:
        name = info.data.get("arena")
        if name is not None:
            arena = load_arena(name)
            if v not in arena.homes:
                raise ValueError(f"unknown home {v!r} in arena {arena.name!r}; known: {', '.join(arena.homes)}")
        return v


def episodes(params: Params) -> int:
    """One episode per unit."""
    return 1


def _decide(params: Params, r: Readings, wstate: WanderState) -> Decision:
    a = avoid(r, AvoidSettings(params.us_near_cm, params.us_very_near_cm, params.avoid_speed, params.avoid_turn))
    s = stop(r, StopSettings(params.light_stop))
    k = seek(r, SeekSettings(params.light_near, params.cruise_speed, params.seek_turn_gain))
    w = wander(wstate, WanderSettings(params.cruise_speed, params.wander_turn_max, params.wander_period_s))
    if params.coordinator == "subsumption":
        return subsumption(a, s, k, w)
    gains = {"avoid": params.gain_avoid, "stop": 1.0, "seek": params.gain_seek, "wander": params.gain_wander}
    return motor_schema(a, s, k, w, gains)


def _clearance(world: World, robot: int, solids: tuple[int, ...]) -> float:
    best = CLEARANCE_CAP_M
    for body in solids:
        for pt in world.p.getClosestPoints(robot, body, CLEARANCE_CAP_M):
            best = min(best, float(pt[8]))
    return max(best, 0.0)


def run(unit: Unit, ctx: UnitContext) -> UnitOutput:
    """Run one episode: place the robot at its (jittered) home, sense-coordinate-act until stop fires or timeout."""
    params: Params = unit.params  # type: ignore[assignment]
    rng = ctx.rng
    arena = load_arena(params.arena)
    home = arena.homes[params.home]
    start = jittered_start(home, params.pose_jitter_xy_m, params.pose_jitter_yaw_rad, rng)

    world = World(WorldSettings(dt_s=params.dt_s))
    try:
        scene = open_scene(world, arena, start,
                           UltrasonicModel(params.us_cone_rad, params.us_rays, params.us_noise_cm),
                           LightModel(params.light_cos_power, params.light_noise))
        robot, sensors, solids = scene.robot, scene.sensors, scene.built.solid
        contacts = ContactCounter(tuple(solids))
        t0 = world.t_s
        n_sub = max(1, round(params.control_period_s / params.dt_s))
        period = n_sub * params.dt_s
        log_every = max(1, round(params.log_period_s / period))
        max_steps = int(math.ceil(params.timeout_s / period))

        wstate = WanderState()
        rows: list[dict] = []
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
        pose = robot.pose()
        k = 0
        for k in range(max_steps + 1):
            t = world.t_s - t0
            readings = sensors.read(pose, rng)
            wstate = wander_update(wstate, t, WanderSettings(params.cruise_speed, params.wander_turn_max,
                                                             params.wander_period_s), rng)
            d = _decide(params, readings, wstate)
            in_sight = max(readings.light_left, readings.light_right) > params.light_near
            seen += int(in_sight)
            ever_seen = ever_seen or in_sight
            lost_steps += int(ever_seen and not in_sight)
            contacts.update(world, robot.body)
            min_clear = min(min_clear, _clearance(world, robot.body, solids))
            if ctx.on_step is not None:
                ctx.on_step(world, {"episode": 1, "t_s": round(t, 9), "x_m": pose.x_m, "y_m": pose.y_m,
                                    "yaw_rad": pose.yaw_rad, "behavior": d.behavior,
                                    "label": f"{params.coordinator}: {d.behavior}"})
            if k % log_every == 0 or d.stop or k == max_steps:
                row = {"unit_id": unit.unit_id, "t_s": round(t, 9), "x_m": pose.x_m, "y_m": pose.y_m,
                       "yaw_rad": pose.yaw_rad, "us_left_cm": readings.us_left_cm,
                       "us_right_cm": readings.us_right_cm, "light_left": readings.light_left,
                       "light_right": readings.light_right, "behavior": d.behavior,
                       "wheel_left_cmd": d.left, "wheel_right_cmd": d.right}
                for b in BEHAVIORS:
                    row[f"w_{b}"] = float(d.weights.get(b, 0.0))
                rows.append(row)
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

    episode = {"experiment": unit.experiment, "unit_id": unit.unit_id, "replicate": unit.replicate,
               "seed": unit.seed}
    for key, value in unit.condition.items():
        episode[str(key)] = value
    episode.update({
        "home": params.home, "coordinator": params.coordinator, "arena": arena.name,
        "success": success, "time_to_target_s": t_hit, "duration_s": duration,
        "path_length_m": path, "collisions": contacts.onsets, "min_clearance_m": min_clear,
        "mean_abs_turn_rate_rad_s": abs_turn_sum / n_moves,
        "sharp_turns": sharp_turns,
        "mean_speed_m_s": path / duration if duration > 0 else 0.0,
        "final_distance_m": final_dist,
        "target_seen_frac": seen / (k + 1),
        "target_lost_s": lost_steps * period,
        "start_x_m": start.x_m, "start_y_m": start.y_m, "start_yaw_rad": start.yaw_rad,
    })
    ctx.progress(1)
    return UnitOutput(tables={"episodes": pd.DataFrame([episode]), "steps": pd.DataFrame(rows)})
