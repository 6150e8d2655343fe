"""Sea-star walking task (Prihastono et al. 2012, "Mechanical Design"): one body command walked by the legs on flat
ground for a few gait cycles; per servo update the feet on the ground, COM-in-support and pose; per episode the
fewest feet on the ground, measured speed and turn rate against the command, and falls.

The walk is a typed state, `Walk`, made by `reset` (the start pose drawn first: x, y, yaw, then the phase) and
advanced one servo update at a time by `step` (physics advance, the step row, the replay hook); `episode_row`
measures the walk from its steps table."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
import pandas as pd

from legbots_cli.contracts import StepHook, Unit, UnitContext, UnitOutput, table
from legbots_cli.robots.legged.support import com_in_support
from legbots_cli.robots.seastar.gait import Twist, command_twist, gait_count
from legbots_cli.robots.seastar.geometry import N_LEGS, Geometry, load_geometry
from legbots_cli.robots.seastar.robot import SeaStar, SeaStarCommand
from legbots_cli.sim.geometry import Pose2D
from legbots_cli.sim.world import World, WorldSettings
from legbots_cli.tasks.params.seastar import SeastarWalkParams as Params

# unit body commands (forward, lateral, turn) of each named motion; the paper's "shift" and "rotate" are among
# TS-FQL's actions, "backward" too; arc_left (forward while turning left) is the mix the learned behaviours use
MOTIONS: dict[str, tuple[float, float, float]] = {
    "forward": (1.0, 0.0, 0.0),
    "backward": (-1.0, 0.0, 0.0),
    "shift_left": (0.0, 1.0, 0.0),
    "shift_right": (0.0, -1.0, 0.0),
    "rotate_left": (0.0, 0.0, 1.0),
    "rotate_right": (0.0, 0.0, -1.0),
    "arc_left": (1.0, 0.0, 0.5),
}
PAPER_K: int = 5  # legs of the sea-star
SATURATED_SHARE: float = 0.99  # a servo at >= 99 % of its stall torque counts as saturated
SECONDS_PER_COST: float = 2.0  # s per unit of cost, an upper bound: execution/timeouts.py
# measured: quick up to 1.4 s, paper 0.6 s on average


def episodes(params: Params) -> int:
    """One episode per unit."""
    return 1


@dataclass(frozen=True)
class StepRow:
    """One servo update of a walk (per-leg flags in leg order FC, FR, BR, BL, FL)."""

    episode: int
    step: int
    time_s: float
    phase: float
    x_m: float
    y_m: float
    z_m: float
    roll_rad: float
    pitch_rad: float
    yaw_rad: float
    feet_on_ground: int
    com_in_support: bool
    com_x_m: float
    com_y_m: float
    fallen: bool
    max_servo_torque_n_m: float
    max_tracking_error_rad: float
    servo_saturated_share: float  # share of the 15 servos at >= SATURATED_SHARE of stall torque
    contact_FC: bool
    contact_FR: bool
    contact_BR: bool
    contact_BL: bool
    contact_FL: bool
    swing_planned_FC: bool
    swing_planned_FR: bool
    swing_planned_BR: bool
    swing_planned_BL: bool
    swing_planned_FL: bool


@dataclass(frozen=True)
class EpisodeRow:
    """One walk's summary: the command, what was measured against it, and the stability measures."""

    episode: int
    motion: str
    magnitude: float
    command_forward: float
    command_lateral: float
    command_turn: float
    commanded_vx_m_s: float
    commanded_vy_m_s: float
    commanded_speed_m_s: float
    commanded_turn_rate_rad_s: float
    speed_m_s: float  # along the commanded direction of travel, steady cycles
    cross_speed_m_s: float  # across it
    forward_speed_m_s: float
    lateral_speed_m_s: float
    turn_rate_rad_s: float
    speed_ratio: float  # measured / commanded (NaN for a pure rotation)
    turn_ratio: float  # measured / commanded (NaN without a turn command)
    distance_m: float
    yaw_change_rad: float
    duration_s: float
    n_cycles: int
    period_s: float
    min_feet_on_ground: int
    mean_feet_on_ground: float
    com_in_support_share: float
    fallen: bool
    max_tilt_rad: float
    mean_height_m: float
    max_servo_torque_share: float
    servo_saturated_share: float
    max_tracking_error_rad: float
    planned_min_stance_feet: int
    gait: str
    gait_count_formula: int  # the paper's N = (2k-1)! for k = 5
    n_legs: int
    start_x_m: float
    start_y_m: float
    start_yaw_rad: float
    start_phase: float


@dataclass
class Walk:
    """The state of one walk: the robot in its world, the command, the start draws and the rows so far."""

    params: Params
    world: World
    robot: SeaStar
    geom: Geometry
    command: tuple[float, float, float]  # (forward, lateral, turn), the motion's unit command x magnitude
    twist: Twist  # the command's planned body twist
    start_xy: tuple[float, float]  # start position jitter, m
    yaw0: float  # start heading, rad
    phase0: float  # start phase of the gait cycle
    n: int  # servo updates walked (n_cycles gait periods)
    k: int = 0  # next servo update to record
    rows: list[StepRow] = field(default_factory=list)

    @property
    def names(self) -> tuple[str, ...]:
        """Leg names in leg order (FC, FR, BR, BL, FL)."""
        return tuple(self.geom.legs.names)

    @property
    def done(self) -> bool:
        """Whether every servo update (0..n) has been recorded."""
        return self.k > self.n


def _in_start_frame(p0: Pose2D, x: np.ndarray, y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """World (x, y) in the frame of pose p0: along and across its heading."""
    c, s = math.cos(p0.yaw_rad), math.sin(p0.yaw_rad)
    dx, dy = x - p0.x_m, y - p0.y_m
    return c * dx + s * dy, -s * dx + c * dy


def _step_row(robot: SeaStar, k: int, phase0: float, names: tuple[str, ...]) -> StepRow:
    """The steps table's row of servo update k: pose, feet, COM in support (robots.legged.support), servo load."""
    g = robot.geom
    pose = robot.pose3d()
    feet = robot.foot_positions()
    on = robot.foot_contacts()
    com = robot.com()
    torque = np.abs(robot.joint_torques())
    t = round(k * robot.control_dt_s, 9)
    legs = {f"contact_{n}": bool(on[i]) for i, n in enumerate(names)}
    legs.update({f"swing_planned_{n}": bool(robot.gait.swing[i]) for i, n in enumerate(names)})
    return StepRow(
        episode=0,
        step=k,
        time_s=t,
        phase=round(float(np.mod(phase0 + t / g.gait.period_s, 1.0)), 9),
        x_m=float(pose[0]),
        y_m=float(pose[1]),
        z_m=float(pose[2]),
        roll_rad=float(pose[3]),
        pitch_rad=float(pose[4]),
        yaw_rad=float(pose[5]),
        feet_on_ground=int(on.sum()),
        com_in_support=com_in_support(com[:2], feet[on, :2]),
        com_x_m=float(com[0]),
        com_y_m=float(com[1]),
        fallen=robot.fallen(),
        max_servo_torque_n_m=float(torque.max()),
        max_tracking_error_rad=float(np.abs(robot.tracking_error_rad()).max()),
        servo_saturated_share=float((torque >= SATURATED_SHARE * g.servo.torque_n_m).mean()),
        **legs,
    )


def reset(params: Params, world: World, rng: np.random.Generator) -> Walk:
    """Draw the start (x, y uniform in +-jitter_xy_m, yaw in +-jitter_yaw_rad, then the phase if jittered), load the
    floor and the robot, let it stand settle_s, and set the command of the motion."""
    geom = load_geometry()
    xy = rng.uniform(-params.jitter_xy_m, params.jitter_xy_m, size=2)
    yaw0 = float(rng.uniform(-params.jitter_yaw_rad, params.jitter_yaw_rad))
    phase0 = float(rng.uniform(0.0, params.jitter_phase)) if params.jitter_phase > 0 else 0.0
    f, lat, turn = (params.magnitude * c for c in MOTIONS[params.motion])
    twist = command_twist(f, lat, turn, geom)
    world.load_urdf("plane.urdf")
    robot = SeaStar(world, Pose2D(float(xy[0]), float(xy[1]), yaw0), geom, settle_s=params.settle_s, phase=phase0)
    robot.command(SeaStarCommand(f, lat, turn))
    n = round(params.n_cycles * geom.gait.period_s / robot.control_dt_s)
    return Walk(params, world, robot, geom, (f, lat, turn), twist, (float(xy[0]), float(xy[1])), yaw0, phase0, n)


def step(walk: Walk, on_step: StepHook | None = None) -> bool:
    """One servo update (none before the first row): advance the physics, record the row, call the replay hook;
    False once the walk is over."""
    if walk.k > 0:
        walk.robot.advance(walk.robot.control_dt_s)
    row = _step_row(walk.robot, walk.k, walk.phase0, walk.names)
    walk.rows.append(row)
    if on_step is not None:  # replay only (legbots render, --gui)
        p = walk.params
        info = {"episode": 1, "t_s": row.time_s, "x_m": row.x_m, "y_m": row.y_m, "yaw_rad": row.yaw_rad}
        on_step(walk.world, {**info, "label": f"{p.motion} x {p.magnitude}, feet on the ground {row.feet_on_ground}"})
    walk.k += 1
    return not walk.done


def _speeds(walk: Walk, steps: pd.DataFrame) -> dict[str, float]:
    """Speeds over the steady cycles (after the first, which starts from standing) in the start frame: forward,
    lateral, along and across the commanded direction of travel, and the turn rate."""
    t = steps.time_s.to_numpy()
    p0 = Pose2D(float(steps.x_m.iloc[0]), float(steps.y_m.iloc[0]), float(steps.yaw_rad.iloc[0]))
    along, side = _in_start_frame(p0, steps.x_m.to_numpy(), steps.y_m.to_numpy())
    yaw = np.unwrap(steps.yaw_rad.to_numpy())
    steady = t >= walk.geom.gait.period_s - 1e-9  # the first cycle starts from standing: measure over the later ones
    i0 = int(np.argmax(steady))
    dur = float(t[-1] - t[i0])
    speed_fwd = float((along[-1] - along[i0]) / dur) if dur > 0 else 0.0
    speed_lat = float((side[-1] - side[i0]) / dur) if dur > 0 else 0.0
    turn_rate = float((yaw[-1] - yaw[i0]) / dur) if dur > 0 else 0.0
    twist = walk.twist
    planned_speed = math.hypot(twist.vx_m_s, twist.vy_m_s)
    if planned_speed > 0:  # speed along the commanded direction of travel
        ux, uy = twist.vx_m_s / planned_speed, twist.vy_m_s / planned_speed
        speed = speed_fwd * ux + speed_lat * uy
        cross = -speed_fwd * uy + speed_lat * ux
    else:
        speed, cross = math.hypot(speed_fwd, speed_lat), 0.0
    return {
        "planned": planned_speed,
        "speed": speed,
        "cross": cross,
        "forward": speed_fwd,
        "lateral": speed_lat,
        "turn": turn_rate,
        "distance": float(math.hypot(along[-1], side[-1])),
        "yaw_change": float(yaw[-1] - yaw[0]),
    }


def episode_row(walk: Walk, steps: pd.DataFrame) -> EpisodeRow:
    """The walk's summary: the command, the measured speeds against it, feet, support, tilt and servo load."""
    params, geom, twist = walk.params, walk.geom, walk.twist
    v = _speeds(walk, steps)
    swings = steps[[f"swing_planned_{n}" for n in walk.names]].to_numpy(dtype=bool)
    tilt = np.arccos(np.clip(np.cos(steps.roll_rad) * np.cos(steps.pitch_rad), -1.0, 1.0))
    return EpisodeRow(
        episode=0,
        motion=params.motion,
        magnitude=params.magnitude,
        command_forward=walk.command[0],
        command_lateral=walk.command[1],
        command_turn=walk.command[2],
        commanded_vx_m_s=twist.vx_m_s,
        commanded_vy_m_s=twist.vy_m_s,
        commanded_speed_m_s=v["planned"],
        commanded_turn_rate_rad_s=twist.wz_rad_s,
        speed_m_s=v["speed"],
        cross_speed_m_s=v["cross"],
        forward_speed_m_s=v["forward"],
        lateral_speed_m_s=v["lateral"],
        turn_rate_rad_s=v["turn"],
        speed_ratio=v["speed"] / v["planned"] if v["planned"] > 0 else float("nan"),
        turn_ratio=v["turn"] / twist.wz_rad_s if abs(twist.wz_rad_s) > 0 else float("nan"),
        distance_m=v["distance"],
        yaw_change_rad=v["yaw_change"],
        duration_s=float(steps.time_s.to_numpy()[-1]),
        n_cycles=params.n_cycles,
        period_s=geom.gait.period_s,
        min_feet_on_ground=int(steps.feet_on_ground.min()),
        mean_feet_on_ground=float(steps.feet_on_ground.mean()),
        com_in_support_share=float(steps.com_in_support.mean()),
        fallen=bool(steps.fallen.any()),
        max_tilt_rad=float(np.max(tilt)),
        mean_height_m=float(steps.z_m.mean()),
        max_servo_torque_share=float(steps.max_servo_torque_n_m.max() / geom.servo.torque_n_m),
        servo_saturated_share=float(steps.servo_saturated_share.iloc[1:].mean()) if len(steps) > 1 else 0.0,
        max_tracking_error_rad=float(steps.max_tracking_error_rad.max()),
        planned_min_stance_feet=int((~swings).sum(axis=1).min()),
        gait="ripple5",
        gait_count_formula=gait_count(PAPER_K),
        n_legs=N_LEGS,
        start_x_m=walk.start_xy[0],
        start_y_m=walk.start_xy[1],
        start_yaw_rad=walk.yaw0,
        start_phase=walk.phase0,
    )


def run(unit: Unit[Params], ctx: UnitContext) -> UnitOutput:
    """Stand, walk n_cycles of the commanded motion, and return the episodes and steps tables."""
    params = unit.params
    settings = WorldSettings(dt_s=params.dt_s, solver_iterations=params.solver_iterations)
    with World(settings, connection=ctx.connection) as world:
        walk = reset(params, world, ctx.rng)
        while step(walk, ctx.on_step):
            pass
    steps = table(walk.rows, StepRow)
    # the unit's identity columns (experiment, unit_id, replicate, seed, grid knobs) are added by the run writer
    ep = episode_row(walk, steps)
    ctx.progress(1)
    return UnitOutput(tables={"episodes": table([ep], EpisodeRow), "steps": steps})
