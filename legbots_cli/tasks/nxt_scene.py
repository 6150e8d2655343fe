"""Episode plumbing shared by the NXT tasks and `legbots/NxtCandle-v0`: jittered start pose, arena + robot + sensors
in a world, contacts, and the physical half of one control step (`sense`, `drive` over an `NxtBody`)."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from legbots_cli.behaviors.readings import RangeLatch, Readings
from legbots_cli.config.arena import Arena, Home
from legbots_cli.robots.nxt import NXT_MOUNTS, NxtRobot
from legbots_cli.sim.arena import BuiltArena, build_arena
from legbots_cli.sim.geometry import Pose2D
from legbots_cli.sim.sensors import LightModel, SensorSuite, UltrasonicModel
from legbots_cli.sim.world import World
from legbots_cli.tasks.params.nxt import NxtSceneParams

SETTLE_S: float = 0.05  # wheels held still this long after placing the robot, before the clock starts, s
SIDE_BAND_M: float = 0.02  # a contact within this of the robot's centre line is in front of both sensors, m


def jittered_start(home: Home, xy_std_m: float, yaw_std_rad: float, rng: np.random.Generator) -> Pose2D:
    """The home pose plus Gaussian jitter (3 draws from rng: x, y, then yaw), as a person placing the robot."""
    jx, jy = rng.normal(0.0, xy_std_m, 2)
    jyaw = rng.normal(0.0, yaw_std_rad)
    return Pose2D(home.x_m + float(jx), home.y_m + float(jy), home.heading_rad + float(jyaw))


@dataclass
class Scene:
    """A world holding the arena, an NXT robot at its start pose and the robot's sensors."""

    world: World
    built: BuiltArena
    robot: NxtRobot
    sensors: SensorSuite


def open_scene(world: World, arena: Arena, start: Pose2D, us: UltrasonicModel, light: LightModel) -> Scene:
    """Empty `world`, build `arena`, place the robot at `start` with wheels still, and let it settle on the floor."""
    world.reset()
    built = build_arena(world, arena)
    robot = NxtRobot(world, start)
    sensors = SensorSuite(world, robot.body, built, us, light, mounts=NXT_MOUNTS)
    world.step(max(1, round(SETTLE_S / world.settings.dt_s)))
    return Scene(world, built, robot, sensors)


@dataclass
class ContactCounter:
    """Counts collision onsets: a wall or obstacle newly touching the robot since the previous check."""

    solids: tuple[int, ...]
    touching: frozenset[int] = field(default_factory=frozenset)
    onsets: int = 0
    points: tuple[tuple[float, float], ...] = ()  # world (x, y) of the current contact points with solids, m

    def update(self, world: World, body: int) -> int:
        """Check contacts now; returns how many solids started touching the robot (and adds them to onsets)."""
        pts = [(b, xyz) for b, xyz in world.contact_points(body) if b in self.solids]
        now = frozenset(b for b, _ in pts)
        self.points = tuple((xyz[0], xyz[1]) for _, xyz in pts)
        new = len(now - self.touching)
        self.touching = now
        self.onsets += new
        return new

    def sides(self, pose: Pose2D) -> tuple[bool, bool]:
        """(left, right): whether a current contact ahead of the axle lies on the robot's left / right (both when
        near the centre line); contacts behind the axle are out of the forward-looking sensors' reach."""
        left = right = False
        c, s = math.cos(pose.yaw_rad), math.sin(pose.yaw_rad)
        for x, y in self.points:
            if c * (x - pose.x_m) + s * (y - pose.y_m) <= 0.0:
                continue
            lateral = -s * (x - pose.x_m) + c * (y - pose.y_m)
            left = left or lateral > -SIDE_BAND_M
            right = right or lateral < SIDE_BAND_M
        return left, right


def heading_progress_m(start: Pose2D, pose: Pose2D) -> float:
    """Distance travelled from `start` along the start heading (the goal-line coordinate), m."""
    return (pose.x_m - start.x_m) * math.cos(start.yaw_rad) + (pose.y_m - start.y_m) * math.sin(start.yaw_rad)


@dataclass
class NxtBody:
    """The physical side of one NXT episode: the scene, its contacts and range latch, the clock, the pose now."""

    scene: Scene
    contacts: ContactCounter
    latch: RangeLatch
    start: Pose2D  # the jittered start pose the robot was placed at
    n_sub: int  # physics steps per control step
    period_s: float  # length of one control step (n_sub physics steps), s
    t0_s: float  # world time when the episode's clock starts (after settling), s
    pose: Pose2D  # the axle pose at the start of the current control step
    path_m: float = 0.0  # distance the axle travelled so far, m
    touch_run: int = 0  # consecutive control steps ending in contact with a wall or obstacle

    @property
    def world(self) -> World:
        """The world the scene lives in."""
        return self.scene.world

    def t_s(self) -> float:
        """Time since the episode's clock started, s."""
        return self.world.t_s - self.t0_s


def place_nxt(world: World, arena: Arena, p: NxtSceneParams, rng: np.random.Generator) -> NxtBody:
    """Place the robot at its jittered home (3 draws from rng) in a fresh scene of `arena`, sensors from `p`."""
    start = jittered_start(arena.homes[p.home], p.pose_jitter_xy_m, p.pose_jitter_yaw_rad, rng)
    scene = open_scene(
        world,
        arena,
        start,
        UltrasonicModel(p.us_cone_rad, p.us_rays, p.us_noise_cm, p.us_min_range_cm),
        LightModel(p.light_cos_power, p.light_noise),
    )
    n_sub = max(1, round(p.control_period_s / p.dt_s))
    contacts, latch = ContactCounter(scene.built.solid), RangeLatch(p.us_near_cm)
    return NxtBody(scene, contacts, latch, start, n_sub, n_sub * p.dt_s, world.t_s, scene.robot.pose2d())


def sense(body: NxtBody, rng: np.random.Generator) -> Readings:
    """The readings the behaviours see at the current pose: the sensor models (draws from rng) through the latch."""
    return body.latch.apply(body.scene.sensors.read(body.pose, rng), *body.contacts.sides(body.pose))


def drive(body: NxtBody, left: float, right: float) -> int:
    """Command the wheels, advance one control step, check contacts, move the pose on; returns the new onsets."""
    body.scene.robot.set_wheels(left, right)
    body.world.step(body.n_sub)
    onsets = body.contacts.update(body.world, body.scene.robot.body)
    body.touch_run = body.touch_run + 1 if body.contacts.touching else 0
    new = body.scene.robot.pose2d()
    body.path_m += math.hypot(new.x_m - body.pose.x_m, new.y_m - body.pose.y_m)
    body.pose = new
    return onsets
