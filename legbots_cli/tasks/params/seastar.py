"""Parameters of the sea-star tasks (seastar_walk; seastar_nav's below): pydantic models, no physics imports."""

from __future__ import annotations

import math
from typing import Literal

from pydantic import BaseModel, ConfigDict, Field, ValidationInfo, field_validator, model_validator

from legbots_cli.config.arena import load_arena
from legbots_cli.config.errors import ConfigError
from legbots_cli.contracts import TaskParams
from legbots_cli.signals.seastar import OA_ACTIONS, TS_ACTIONS, SeaAction

Motion = Literal["forward", "backward", "shift_left", "shift_right", "rotate_left", "rotate_right", "arc_left"]


class SeastarWalkParams(TaskParams):
    """Knobs of one walking episode (defaults: the robot's geometry.yaml gait; start jitter where the paper is
    silent)."""

    motion: Motion = "forward"  # the commanded motion (forward, backward, shift, rotate, ...)
    magnitude: float = Field(default=1.0, gt=0.0, le=1.0)  # scales the motion's unit command, fraction of full command
    n_cycles: int = Field(default=5, ge=1, le=200)  # walk length (geometry.yaml gait.period_s each), gait cycles
    settle_s: float = Field(default=0.5, ge=0.0, le=10.0)  # standing time before walking, s
    jitter_xy_m: float = Field(default=0.01, ge=0.0, le=0.5)  # uniform +- start position jitter, m
    jitter_yaw_rad: float = Field(default=0.2, ge=0.0, le=math.pi)  # uniform +- start heading jitter, rad
    jitter_phase: float = Field(default=0.0, ge=0.0, le=1.0)  # uniform [0, x) start phase of the gait cycle, fraction
    #   of a gait cycle
    dt_s: float = Field(default=1.0 / 240.0, gt=0.0, le=0.01)  # physics time step, s
    solver_iterations: int = Field(default=50, ge=1, le=500)  # PyBullet constraint-solver iterations per step, solver
    #   iterations


class ActionSpec(BaseModel):
    """One candidate action of an FQL behaviour (normalised body command)."""

    model_config = ConfigDict(extra="forbid", frozen=True)
    name: str = Field(min_length=1, max_length=40)
    forward: float = Field(ge=-1.0, le=1.0)
    lateral: float = Field(ge=-1.0, le=1.0)  # > 0 shifts left
    turn: float = Field(ge=-1.0, le=1.0)  # > 0 turns left

    def action(self) -> SeaAction:
        return SeaAction(self.name, self.forward, self.lateral, self.turn)


def _specs(actions: tuple[SeaAction, ...]) -> tuple[ActionSpec, ...]:
    return tuple(ActionSpec(name=a.name, forward=a.forward, lateral=a.lateral, turn=a.turn) for a in actions)


class SeastarNavParams(TaskParams):
    """Knobs of the sea-star navigation task; see experiments/seastar_*.yaml."""

    arena: str = "cluttered"  # arena name (arenas/<name>.yaml) or path
    home: str = "home1"  # key of the arena's homes
    light: Literal["none", "static", "moving"] = "static"  # none: wander only (Fig. 9); moving: arena.light_path
    # hybrid: stop > OA-FQL > TS-FQL > wander through Carreras nodes; competitive: the highest active one drives;
    # monolithic: stop > one FQL over all five inputs (3 IR + 2 light; the union of both action sets, reward (8) + (9))
    # hand: the ladder's ceiling, the hand-written controller of behaviors.seastar_hand (no FQL; stop still first)
    coordinator: Literal["hybrid", "competitive", "monolithic", "hand"] = "hybrid"
    k: int = Field(default=1, ge=1, le=20)  # Carreras node exponent (hybrid only), dimensionless
    learn: bool = True  # FQL updates on (off: the q-tables stay at q_init)
    n_episodes: int = Field(default=10, ge=1, le=10_000)  # per unit; the q-tables carry over, episodes
    timeout_s: float = Field(default=120.0, gt=0.0, le=36_000.0)  # an episode ends unfinished after this, s
    iteration_s: float = Field(default=1.2, gt=0.0, le=10.0)  # one FQL iteration: one command held (1 gait cycle), s
    samples_per_iteration: int = Field(default=4, ge=1, le=100)  # sensor reads while the command runs, samples
    alpha: float = Field(default=0.2, gt=0.0, le=1.0)  # FQL learning rate, dimensionless
    gamma: float = Field(default=0.9, ge=0.0, lt=1.0)  # discount, dimensionless
    epsilon: float = Field(default=0.1, ge=0.0, le=1.0)  # per-rule exploration probability, probability
    q_init: float = Field(default=0.0, ge=-100.0, le=100.0)  # initial q-value of every rule and action, reward units
    trace_lambda: float = Field(default=0.0, ge=0.0, le=1.0)  # eligibility traces (Jouffe 1998); 0 = off, dimensionless
    d_k: float = Field(default=300.0, ge=0.0, le=1024.0)  # eq. (8) threshold, IR counts
    d_collide: float = Field(default=1000.0, ge=0.0, le=1024.0)  # eq. (8) "collision" reading, IR counts
    light_low: float = Field(default=300.0, ge=0.0, le=1024.0)  # eq. (9) lower threshold, light counts
    light_high: float = Field(default=800.0, ge=0.0, le=1024.0)  # eq. (9) upper threshold, light counts
    stop_on: Literal["light", "floor"] = "light"  # stop's cue (issue 33): light = the largest light reading at or
    #   above light_high, eq. (9)'s +1 band (001's "very near"); floor = registration 1's disc, the body centre within
    #   arrive_radius_m of the lamp (on_target_mat)
    arrive_radius_m: float = Field(default=0.3, gt=0.0, le=1.0)  # the floor cue's disc radius, m
    stop_value: Literal["held", "zero"] = "held"  # the learners' bootstrap at stop (behaviors.seastar_stop): held =
    #   the value of standing at the light for ever under eqs. (8)-(9), r_stop / (1 - gamma), reward units; zero = 0
    #   (registration 1)
    credit: Literal["share", "full"] = "share"  # share: a behaviour learns at alpha x its share of the executed
    #   command (ours); full: at alpha whenever its share is > 0 (Jouffe's FQL step unchanged)
    ir_on: float = Field(default=24.0, ge=0.0, le=1024.0)  # OA activation 0 up to this (3 IR noise sd); the
    #   activations (issue 33) are linear in the reading from on to full (000: OA's "proportional to the distance"),
    #   IR counts
    ir_full: float = Field(default=1024.0, ge=0.0, le=1024.0)  # OA activation 1 at full scale ("collided"), IR counts
    light_on: float = Field(default=160.0, ge=0.0, le=1024.0)  # TS activation 0 up to this (ambient + 5 sd), light
    #   counts
    light_full: float = Field(default=1024.0, ge=0.0, le=1024.0)  # TS activation 1 at full scale, light counts
    stall_iterations: int = Field(default=4, ge=0, le=100)  # stall window (0: no stall rule), FQL iterations
    stall_min_m: float = Field(
        default=0.04, ge=0.0, le=1.0
    )  # less body displacement than this over the window = stuck, m
    escape_iterations: int = Field(
        default=3, ge=1, le=20
    )  # a stuck robot backs off and turns this long, FQL iterations
    escape_forward: float = Field(default=-1.0, ge=-1.0, le=1.0)  # escape command: full speed backward, fraction of
    #   top speed
    escape_turn: float = Field(default=1.0, ge=0.0, le=1.0)  # ... turning away from the brighter IR side, fraction of
    #   top turn rate
    wander_when: Literal["idle", "always"] = "idle"  # wander's activation (issue 33): idle = 1 only where neither OA
    #   nor TS (nor the monolithic learner) responds, so the lowest priority fills in and does not dilute a partly
    #   active TS; always = 1 every iteration (registration 1)
    wander_speed: float = Field(default=0.8, ge=0.0, le=1.0)  # wander's forward command, fraction of top speed
    wander_turn_max: float = Field(default=0.5, ge=0.0, le=1.0)  # wander's random turn bound, fraction of top turn rate
    wander_period_s: float = Field(default=4.0, gt=0.0, le=600.0)  # wander redraws its turn this often, s
    pose_jitter_xy_m: float = Field(default=0.02, ge=0.0, le=0.5)  # hand placement at home, std, m
    pose_jitter_yaw_rad: float = Field(default=0.05, ge=0.0, le=1.0)  # std, rad
    coverage_cell_m: float = Field(default=0.1, gt=0.0, le=2.0)  # grid cell of the coverage measure, m
    dt_s: float = Field(default=1.0 / 240.0, gt=0.0, le=0.05)  # physics step, s
    solver_iterations: int = Field(default=50, ge=1, le=500)  # PyBullet constraint-solver iterations per step
    #   (bench/seastar_physics.py: the study of both settings), solver iterations
    oa_actions: tuple[ActionSpec, ...] = Field(default=_specs(OA_ACTIONS), min_length=1, max_length=20)  # OA-FQL
    ts_actions: tuple[ActionSpec, ...] = Field(default=_specs(TS_ACTIONS), min_length=1, max_length=20)  # TS-FQL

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

    @model_validator(mode="after")
    def _consistent(self) -> SeastarNavParams:
        if self.coordinator in ("monolithic", "hand") and self.light == "none":
            raise ValueError(f"coordinator: {self.coordinator} needs a light (it reads the light sensors too)")
        if self.light == "moving" and load_arena(self.arena).light_path is None:
            raise ValueError(f"light: moving needs an arena with a light_path; {self.arena!r} has none")
        if not self.ir_on < self.ir_full:
            raise ValueError("need ir_on < ir_full")
        if not self.light_on < self.light_full:
            raise ValueError("need light_on < light_full")
        if not self.light_low < self.light_high:
            raise ValueError("need light_low < light_high")
        if not self.d_k < self.d_collide:
            raise ValueError("need d_k < d_collide")
        for key in ("oa_actions", "ts_actions"):
            names = [a.name for a in getattr(self, key)]
            if len(set(names)) != len(names):
                raise ValueError(f"{key}: action names must be unique")
        return self
