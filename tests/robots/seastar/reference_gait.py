"""The sea-star's servo set-points computed one update at a time, as robots/seastar before issue 32 (item 2) did:
the reference the batched `RippleGait.steps` and `SeaStar._setpoints` must equal bit for bit."""

from __future__ import annotations

import numpy as np

from legbots_cli.robots.seastar.gait import STANCE_CLIP_FACTOR, Twist, carry, schedule, stance_time_s
from legbots_cli.robots.seastar.geometry import N_LEGS, Geometry
from legbots_cli.robots.seastar.kinematics import body_ik, leg_frames


class StepGait:
    """The ripple gait advanced by one control step per call (the pre-issue-32 RippleGait.step, unchanged)."""

    def __init__(self, geom: Geometry, phase: float = 0.0) -> None:
        self.geom = geom
        self.rest = geom.rest_feet.copy()
        self.phase = float(phase) % 1.0
        self.feet = self.rest.copy()
        started, progress = schedule(np.array(self.phase), geom)
        self.waiting = started & (progress > 0.0)
        self.swing = np.zeros(N_LEGS, dtype=bool)
        self.liftoff = self.rest[:, :2].copy()
        self.t_s = 0.0

    def touchdown(self, xi: np.ndarray) -> np.ndarray:
        return carry(self.rest[:, :2], xi, -stance_time_s(self.geom) / 2.0)

    def step(self, dt_s: float, twist: Twist) -> tuple[np.ndarray, np.ndarray]:
        g = self.geom
        xi = twist.as_array()
        self.phase = (self.phase + dt_s / g.gait.period_s) % 1.0
        self.t_s += dt_s
        swing, progress = schedule(np.array(self.phase), g, g.swing_offsets)
        self.waiting &= swing
        swing = swing & ~self.waiting
        feet = self.feet.copy()
        stance_now = ~swing
        if np.any(stance_now):
            xy = carry(feet[stance_now, :2], xi, dt_s)
            off = xy - self.rest[stance_now, :2]
            r = np.hypot(off[:, 0], off[:, 1])
            lim = STANCE_CLIP_FACTOR * g.stance.max_stride_m
            scale = np.where(r > lim, lim / np.maximum(r, 1e-12), 1.0)
            feet[stance_now, :2] = self.rest[stance_now, :2] + off * scale[:, None]
            feet[stance_now, 2] = self.rest[stance_now, 2]
        lifting = swing & ~self.swing
        self.liftoff[lifting] = self.feet[lifting, :2]
        if np.any(swing):
            td = self.touchdown(xi)
            s = progress[swing]
            u = (1.0 - np.cos(np.pi * s)) / 2.0
            feet[swing, :2] = self.liftoff[swing] + (td[swing] - self.liftoff[swing]) * u[:, None]
            feet[swing, 2] = self.rest[swing, 2] + g.stance.swing_height_m * (1.0 - np.cos(2.0 * np.pi * s)) / 2.0
        landing = ~swing & self.swing
        if np.any(landing):
            feet[landing, :2] = self.touchdown(xi)[landing]
            feet[landing, 2] = self.rest[landing, 2]
        self.swing = swing
        self.feet = feet
        return feet.copy(), swing.copy()


def servo_update(gait: StepGait, q_set: np.ndarray, twist: Twist, control_dt_s: float) -> np.ndarray:
    """One servo update's set-points (15,) (the pre-issue-32 SeaStar._servo_update): gait step, IK, joint limits,
    the servos' slew from q_set."""
    g = gait.geom
    feet, _ = gait.step(control_dt_s, twist)
    q = body_ik(feet, g, check=False, frames=leg_frames(g))
    lim = g.limits_rad
    q = np.clip(q, lim[:, 0], lim[:, 1]).reshape(-1)
    step = g.servo.speed_rad_s * control_dt_s
    return q_set + np.clip(q - q_set, -step, step)
