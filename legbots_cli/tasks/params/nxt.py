"""Parameters of the NXT tasks (reach_target, q_navigation): pydantic models, no physics imports."""

from __future__ import annotations

import math
from typing import Literal

from pydantic import BaseModel, ConfigDict, Field, ValidationInfo, field_validator, model_validator

from legbots_cli.config.arena import load_arena
from legbots_cli.config.errors import ConfigError
from legbots_cli.contracts import TaskParams
from legbots_cli.learning.policies import POLICIES


class NxtSceneParams(TaskParams):
    """Knobs shared by the NXT tasks (scene, sensors, motors, fixed behaviours) with reach-target's defaults:
    plausible values where the paper is silent (see the report)."""

    arena: str = "complete"  # arena name (arenas/<name>.yaml) or path
    home: str = "home1"  # key of the arena's homes
    coordinator: Literal["subsumption", "motor_schema"] = "subsumption"  # behaviour coordination (sec. 2)
    timeout_s: float = Field(default=120.0, gt=0.0, le=3600.0)  # episode ends unsuccessfully after this, s
    dt_s: float = Field(default=1.0 / 240.0, gt=0.0, le=0.02)  # physics time step, s
    control_period_s: float = Field(default=0.05, gt=0.0, le=1.0)  # sense-act cycle of the NXC loop, s
    log_period_s: float = Field(default=0.1, gt=0.0, le=10.0)  # thinning of the steps table, s
    pose_jitter_xy_m: float = Field(default=0.01, ge=0.0, le=0.5)  # std of the start position jitter, m
    pose_jitter_yaw_rad: float = Field(default=0.035, ge=0.0, le=1.0)  # std of the start heading jitter, rad
    us_noise_cm: float = Field(default=1.0, ge=0.0, le=50.0)  # ultrasonic noise std, cm
    us_rays: int = Field(default=7, ge=1, le=64)  # rays per ultrasonic cone, rays
    us_cone_rad: float = Field(default=math.radians(30.0), gt=0.0, le=math.pi)  # ultrasonic cone width, rad
    us_min_range_cm: float = Field(default=6.0, ge=0.0, le=50.0)  # NXT 9846: no echo from nearer surfaces, cm
    light_noise: float = Field(default=2.0, ge=0.0, le=100.0)  # light sensor noise std, raw counts
    light_cos_power: float = Field(default=1.0, ge=0.0, le=10.0)  # exponent of the light sensor's cosine gain,
    #   dimensionless
    cruise_speed: float = Field(default=0.5, ge=0.0, le=1.0)  # forward command of seek and wander, fraction of top
    #   wheel speed
    avoid_speed: float = Field(default=0.2, ge=0.0, le=1.0)  # forward (or reverse when very near) command of avoid,
    #   fraction of top wheel speed
    avoid_turn: float = Field(default=0.4, ge=0.0, le=1.0)  # turn command of avoid, fraction of top wheel speed
    seek_turn_gain: float = Field(default=0.4, ge=0.0, le=1.0)  # turn command of seek at full imbalance, fraction of
    #   top wheel speed
    wander_turn_max: float = Field(default=0.2, ge=0.0, le=1.0)  # wander's random turn bound, fraction of top wheel
    #   speed
    wander_period_s: float = Field(default=1.0, gt=0.0, le=60.0)  # wander redraws its turn this often, s
    us_near_cm: float = Field(default=25.0, gt=0.0, le=255.0)  # avoid releaser: obstacle "near", cm
    us_very_near_cm: float = Field(default=10.0, ge=0.0, le=255.0)  # avoid at full activation / reverses, cm
    light_near: float = Field(default=230.0, ge=0.0, le=1024.0)  # seek releaser: candle "near", raw counts
    light_stop: float = Field(default=700.0, ge=0.0, le=1024.0)  # stop releaser: candle "very near", raw counts
    gain_avoid: float = Field(default=1.0, ge=0.0, le=10.0)  # motor-schema gain of avoid, dimensionless
    gain_seek: float = Field(default=0.7, ge=0.0, le=10.0)  # motor-schema gain of seek, dimensionless
    gain_wander: float = Field(default=0.3, ge=0.0, le=10.0)  # motor schema: gain of the wander vector, dimensionless
    noise_persistence_s: float = Field(
        default=4.0, gt=0.0, le=600.0
    )  # `wander: noise` only: the noise schema holds its
    #   random world-frame direction this long (Arkin 1989); about the time to turn to it and go one body width, s
    schema_turn_gain: float = Field(default=0.4, ge=0.0, le=1.0)  # motor schema: turn command at >= 90 deg error,
    #   fraction of top wheel speed
    sharp_turn_rad_s: float = Field(default=2.0, gt=0.0, le=50.0)  # a yaw rate above this counts as a sharp turn

    @model_validator(mode="after")
    def _consistent(self) -> NxtSceneParams:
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


class ReachTargetParams(NxtSceneParams):
    """Knobs of the reach-target task; defaults are plausible values where the paper is silent (see the report)."""

    wander: Literal["subsumption", "noise"] = "subsumption"  # motor schema's wander contribution: subsumption's
    #   own wander as a vector (001 lines 88, 119, 129: the same behaviours, mixed), or `noise`, a labelled variant
    #   that is NOT the paper's: Arkin's (1989) noise schema (behaviors/noise.py), used by no paper experiment


class ActionSpec(BaseModel):
    """One discrete action of a learned behaviour (fractions of the top wheel speed, 0.50 m/s)."""

    model_config = ConfigDict(extra="forbid", frozen=True)
    name: str = Field(min_length=1, max_length=40)
    v: float = Field(ge=-1.0, le=1.0)  # forward command
    omega: float = Field(ge=-1.0, le=1.0)  # turn command, > 0 turns left


# Assumed action sets (the paper lists none): the fewest motor vectors that can both hit and clear an obstacle /
# both lose and face the candle.  Avoid backs off only while turning: the sec. 3.1 reward pays +2 for any step that
# is not very near, so a straight reverse is learned as "retreat forever" (tried: the robot never passed), while a
# set without any backing action cannot free a robot whose obstacle sits in the blind gap between the two
# ultrasonic cones (tried: avoid and search target dither in front of it until the timeout).
DEFAULT_AVOID_ACTIONS: tuple[ActionSpec, ...] = (
    ActionSpec(name="forward", v=0.4, omega=0.0),
    ActionSpec(name="turn_left", v=0.15, omega=0.3),
    ActionSpec(name="turn_right", v=0.15, omega=-0.3),
    ActionSpec(name="back_left", v=-0.2, omega=0.3),
    ActionSpec(name="back_right", v=-0.2, omega=-0.3),
)
DEFAULT_SEARCH_ACTIONS: tuple[ActionSpec, ...] = (
    ActionSpec(name="forward", v=0.4, omega=0.0),
    ActionSpec(name="forward_left", v=0.3, omega=0.15),
    ActionSpec(name="forward_right", v=0.3, omega=-0.15),
    ActionSpec(name="spin_left", v=0.0, omega=0.25),
    ActionSpec(name="spin_right", v=0.0, omega=-0.25),
)


class QNavigationParams(NxtSceneParams):
    """Reach-target knobs (sensors, motors, fixed behaviours) plus the learning set-up; see the experiment YAMLs."""

    arena: str = "simple"
    home: str = "home_centre"
    coordinator: Literal["subsumption"] = "subsumption"  # Fig. 7: Q-learning inside the subsumption architecture
    learn: Literal["none", "avoid", "search", "both"] = "avoid"  # which layers learn (none = Table 1 robot)
    n_trials: int = Field(default=10, ge=1, le=1000)  # trials per robot (unit); Q carries over between them, trials
    goal: Literal["line", "candle"] = "line"  # what finishes a trial (see the module docstring)
    goal_distance_m: float = Field(default=0.75, gt=0.0, le=20.0)  # goal line, along the home heading, m
    timeout_s: float = Field(default=20.0, gt=0.0, le=3600.0)  # a trial ends unfinished after this, s
    stall_s: float = Field(
        default=4.0, ge=0.0, le=3600.0
    )  # ... or when pushing against a solid this long (0: never), s
    stall_m: float = Field(default=0.02, ge=0.0, le=1.0)  # "stuck": the axle moved less than this over stall_s, m
    control_period_s: float = Field(default=0.1, gt=0.0, le=1.0)  # NXC loop: two ultrasonic pings in turn, s
    iteration_s: float = Field(default=0.5, gt=0.0, le=10.0)  # a learning iteration holds its action until the
    #   state changes or this long: 10 cm at the 0.2 m/s forward action, so very near is 1-2 iterations from near, s
    scope: Literal["alone", "layer"] = "layer"  # layer (the paper's, 001 sec. 3.1 Fig. 7 pseudo-code, every
    #   Q experiment): released in states 1-3, Q(0, .) learned from the iterations the lower layers drive in state 0;
    #   alone: NOT the paper's (issue 10's reading, kept for comparison only): the learner acts in all 4 states
    lower_layers: Literal["wander", "hierarchy"] = "hierarchy"  # what drives where the learner is not released:
    #   wander (secs. 4.4-4.6, one behaviour learned alone: obstacle avoidance alone, search target alone): only the
    #   learner (states 1-3) and wander (state 0) drive - no fixed avoid, stop or search target; a trial ends at the
    #   experiment's own finish (`goal: line` the goal line, `goal: candle` the stop reading at the candle);
    #   hierarchy (sec. 4.7, the default: valid for every `learn`, incl. none and both): the full Fig. 7
    #   subsumption around the learner (fixed avoid > stop > search target > wander where not learned)
    log_period_s: float = Field(default=0.2, gt=0.0, le=10.0)  # thinning of the steps table, s
    us_near_cm: float = Field(default=30.0, gt=0.0, le=255.0)  # state "near" / avoid releaser, cm
    us_very_near_cm: float = Field(default=15.0, ge=0.0, le=255.0)  # reward "very near" (and fixed avoid reverses), cm
    light_very_near: float = Field(default=330.0, ge=0.0, le=1024.0)  # search reward "very near", raw counts
    alpha: float = Field(default=0.7, gt=0.0, le=1.0)  # learning rate (sec. 4.4), dimensionless
    gamma: float = Field(default=0.7, ge=0.0, lt=1.0)  # discount factor (sec. 4.4), dimensionless
    q_init: float = Field(default=0.0, ge=-100.0, le=100.0)  # initial Q entries ("arbitrarily", sec. 2.2), reward units
    policy: str = "greedy"  # action selection (sec. 4.4: greedy); one of learning.policies.POLICIES
    tie_break: Literal["random", "first"] = "random"  # greedy ties: uniform draw, or the first action in the action
    #   list's order (what an NXC argmax loop with a strict `>` does: the paper's program, 001 sec. 3.2)
    start_ahead_m: tuple[float, float] | None = None  # a trial starts this far (uniform in [lo, hi]) ahead of the
    #   home along its heading, m; None: at the home (with pose jitter only)
    start_lateral_m: float = Field(default=0.0, ge=0.0, le=1.0)  # ... and uniform in +/- this to its left, m
    start_yaw_rad: float = Field(default=0.0, ge=0.0, le=math.pi)  # ... heading uniform in +/- this, rad
    epsilon: float = Field(default=0.1, ge=0.0, le=1.0)  # for policy egreedy, probability
    softmax_beta: float = Field(default=1.0, gt=0.0, le=100.0)  # for policy softmax (1 / temperature), 1/reward units
    avoid_actions: tuple[ActionSpec, ...] = Field(default=DEFAULT_AVOID_ACTIONS, min_length=1, max_length=16)  # Q avoid
    search_actions: tuple[ActionSpec, ...] = Field(
        default=DEFAULT_SEARCH_ACTIONS, min_length=1, max_length=16
    )  # Q seek

    @model_validator(mode="after")
    def _learning_consistent(self) -> QNavigationParams:
        if self.policy not in POLICIES:
            raise ValueError(f"unknown policy {self.policy!r}; one of {', '.join(POLICIES)}")
        if self.learn == "both" and self.scope == "alone":
            raise ValueError("learn: both needs scope: layer (two learners cannot both act in every state)")
        if self.lower_layers == "wander" and self.learn not in ("avoid", "search"):
            raise ValueError("lower_layers: wander is the single-behaviour set-up: needs learn avoid or search")
        if self.start_ahead_m is not None and not 0.0 <= self.start_ahead_m[0] <= self.start_ahead_m[1] <= 5.0:
            raise ValueError("start_ahead_m must be [lo, hi] with 0 <= lo <= hi <= 5")
        if self.tie_break == "first" and self.policy != "greedy":
            raise ValueError("tie_break: first applies to policy greedy only")
        if self.iteration_s < self.control_period_s:
            raise ValueError("iteration_s must be at least control_period_s")
        if not self.light_near < self.light_very_near < self.light_stop:
            raise ValueError("need light_near < light_very_near < light_stop")
        for key in ("avoid_actions", "search_actions"):
            names = [a.name for a in getattr(self, key)]
            if len(set(names)) != len(names):
                raise ValueError(f"{key}: action names must be unique")
        return self
