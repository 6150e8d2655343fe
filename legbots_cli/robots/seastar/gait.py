"""Five-leg ripple gait: a body command (forward, lateral, turn) in, foot positions in the body frame out.

The paper's low level takes "speed setting and heading" and needs at least 3 feet on the ground at every instant;
it names no gait and only counts the possible ones, N = (2k - 1)! (k legs; 9! = 362880 for k = 5). Ours (an
assumption, geometry.yaml `gait:`): each leg swings for a fraction f < 0.4 of the cycle T, the swing starts 1/5 of a
cycle apart in the pentagram order FC, BR, FL, FR, BL, so at most two legs are in the air at once and they are
never neighbours (3 or 4 feet stand; the three standing feet of any non-adjacent pair surround the body centre).

Stance feet stay fixed on the ground while the body moves with the commanded planar twist xi = (vx, vy, wz) in its
own frame: each control step maps a world-fixed point b to R(-wz dt) (b - d(dt)), d the SE(2) translation of the
step (exact for a constant twist). A swing foot leaves its lift-off point and lands where, under the current
twist, it will pass its rest point at mid-stance (b(-beta T / 2) of the SE(2) flow), with the cosine profile of
thesis 003 eqs. (3.21)-(3.23) as used for the hexapod: horizontal (1 - cos pi s) / 2, lift h (1 - cos 2 pi s) / 2.
A command of 1 means the largest twist whose feet travel at most max_stride_m per stance; mixed commands are
scaled down together so that no foot travels farther.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from legbots_cli.robots.seastar.geometry import N_LEGS, Geometry

STANCE_CLIP_FACTOR: float = 0.9  # a stance foot never drifts farther than 0.9 max_stride_m from its rest point (m/m)


def gait_count(k: int) -> int:
    """The paper's number of possible gaits of a k-legged walker, N = (2k - 1)! (Prihastono et al. 2012)."""
    if k < 1:
        raise ValueError(f"k must be >= 1, got {k}")
    return math.factorial(2 * k - 1)


@dataclass(frozen=True)
class Twist:
    """Planar body velocity in the body frame: vx forward (m/s), vy left (m/s), wz counter-clockwise (rad/s)."""

    vx_m_s: float = 0.0
    vy_m_s: float = 0.0
    wz_rad_s: float = 0.0

    def as_array(self) -> np.ndarray:
        return np.array([self.vx_m_s, self.vy_m_s, self.wz_rad_s])


def duty_factor(geom: Geometry) -> float:
    """beta = stance share of the cycle."""
    return 1.0 - geom.gait.swing_fraction


def stance_time_s(geom: Geometry) -> float:
    return duty_factor(geom) * geom.gait.period_s


def max_speed_m_s(geom: Geometry) -> float:
    """Planned speed of a forward (or lateral) command of 1: max_stride / (beta T)."""
    return geom.stance.max_stride_m / stance_time_s(geom)


def foot_radius_m(geom: Geometry) -> float:
    """Distance of a rest foot from the body centre, m."""
    return float(np.hypot(*geom.rest_feet[0, :2]))


def max_turn_rad_s(geom: Geometry) -> float:
    """Planned turn rate of a turn command of 1: the rest feet travel max_stride along their arc per stance."""
    return max_speed_m_s(geom) / foot_radius_m(geom)


def command_twist(forward: float, lateral: float, turn: float, geom: Geometry) -> Twist:
    """Normalised command (each in [-1, 1], clipped) -> the planned twist, scaled so no foot strides too far."""
    f, lat, t = (float(np.clip(v, -1.0, 1.0)) for v in (forward, lateral, turn))
    v, w = max_speed_m_s(geom), max_turn_rad_s(geom)
    xi = np.array([f * v, lat * v, t * w])
    p = geom.rest_feet[:, :2]
    foot_v = np.stack([xi[0] - xi[2] * p[:, 1], xi[1] + xi[2] * p[:, 0]], axis=1)  # v + w x p at each rest foot
    worst = float(np.max(np.hypot(foot_v[:, 0], foot_v[:, 1])))
    if worst > v:
        xi *= v / worst
    return Twist(*(float(c) for c in xi))


def se2_step(xi: np.ndarray, tau: float) -> tuple[np.ndarray, float]:
    """Body displacement (dx, dy) in the start frame and rotation dtheta after moving tau seconds with twist xi."""
    vx, vy, w = (float(c) for c in xi)
    th = w * tau
    if abs(th) < 1e-12:
        return np.array([vx * tau, vy * tau]), th
    s, c = math.sin(th), 1.0 - math.cos(th)
    return np.array([(vx * s - vy * c) / w, (vx * c + vy * s) / w]), th


def carry(points_xy: np.ndarray, xi: np.ndarray, tau: float) -> np.ndarray:
    """World-fixed points (n, 2) in the body frame, re-expressed after the body moved tau seconds with twist xi."""
    d, th = se2_step(xi, tau)
    c, s = math.cos(th), math.sin(th)
    rel = np.asarray(points_xy, dtype=float) - d
    return np.stack([c * rel[:, 0] + s * rel[:, 1], -s * rel[:, 0] + c * rel[:, 1]], axis=1)


def schedule(phase: np.ndarray, geom: Geometry, offsets: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """For cycle phases (N,) in [0, 1): swing flags (N, 5) and progress in the current swing or stance (N, 5);
    `offsets`: geom.swing_offsets, when the caller keeps them."""
    tau = np.mod(np.asarray(phase, dtype=float)[..., None] - (geom.swing_offsets if offsets is None else offsets), 1.0)
    f = geom.gait.swing_fraction
    swing = tau < f
    progress = np.where(swing, tau / f, (tau - f) / (1.0 - f))
    return swing, progress


def _stance_step(
    rel_x: float, rel_y: float, c: float, s: float, rest_x: float, rest_y: float, lim: float
) -> tuple[float, float]:
    """One stance foot carried by one step of the body's motion (carry's rotation of the point relative to the
    step's translation, `rel`), then pulled back to at most `lim` from its rest point: the arithmetic of `carry` and
    of RippleGait's clip, in floats. The distance from rest is numpy's hypot whenever it may reach `lim`."""
    off_x = c * rel_x + s * rel_y - rest_x
    off_y = -s * rel_x + c * rel_y - rest_y
    if off_x * off_x + off_y * off_y < (lim * (1.0 - 1e-9)) ** 2:  # surely within lim: the scale is 1
        return rest_x + off_x, rest_y + off_y
    r = float(np.hypot(off_x, off_y))
    scale = lim / max(r, 1e-12) if r > lim else 1.0
    return rest_x + off_x * scale, rest_y + off_y * scale


class RippleGait:
    """Stateful ripple gait: call step(dt, twist) every control period; it returns the foot targets (body frame)."""

    def __init__(self, geom: Geometry, phase: float = 0.0) -> None:
        self.geom = geom
        self.rest = geom.rest_feet.copy()
        self._rest: list[list[float]] = self.rest.tolist()
        self._offsets = geom.swing_offsets
        self._touchdown: tuple[tuple[float, float, float], np.ndarray] | None = None  # (twist, its touchdown points)
        self.phase = float(phase) % 1.0
        self.feet = self.rest.copy()  # start standing on the rest points
        # a leg whose swing began before the start stays on the ground until its next stance begins
        started, progress = schedule(np.array(self.phase), geom)
        self.waiting = started & (progress > 0.0)
        self.swing = np.zeros(N_LEGS, dtype=bool)
        self.liftoff = self.rest[:, :2].copy()
        self.t_s = 0.0

    def touchdown(self, xi: np.ndarray) -> np.ndarray:
        """Where each foot must land so that it passes its rest point at mid-stance under twist xi, (5, 2); computed
        once per twist (a command holds its twist for many servo updates)."""
        key = (float(xi[0]), float(xi[1]), float(xi[2]))
        if self._touchdown is None or self._touchdown[0] != key:
            self._touchdown = (key, carry(self.rest[:, :2], xi, -stance_time_s(self.geom) / 2.0))
        return self._touchdown[1].copy()

    def step(self, dt_s: float, twist: Twist) -> tuple[np.ndarray, np.ndarray]:
        """Advance the gait by dt_s under `twist`: foot targets in the body frame (5, 3) and swing flags (5,)."""
        feet, swing = self.steps(dt_s, twist, 1)
        return feet[0], swing[0]

    def steps(self, dt_s: float, twist: Twist, n: int) -> tuple[np.ndarray, np.ndarray]:
        """Advance the gait n times by dt_s under one `twist`: foot targets in the body frame (n, 5, 3) and swing
        flags (n, 5), the numbers of n calls of `step` (what does not depend on the previous foot positions - the
        phases, the schedule, the swing profile - computed for all n at once, elementwise; the feet step by step)."""
        g = self.geom
        xi = twist.as_array()
        phases = np.empty(n)
        for k in range(n):
            self.phase = (self.phase + dt_s / g.gait.period_s) % 1.0
            self.t_s += dt_s
            phases[k] = self.phase
        scheduled, progress = schedule(phases, g, self._offsets)
        waiting = np.logical_and.accumulate(scheduled, axis=0) & self.waiting  # a waiting leg waits out its swing
        swing = scheduled & ~waiting
        if n:
            self.waiting = waiting[-1].copy()
        u = (1.0 - np.cos(np.pi * progress)) / 2.0  # horizontal swing profile, (n, 5)
        lift = g.stance.swing_height_m * (1.0 - np.cos(2.0 * np.pi * progress)) / 2.0  # swing height, (n, 5)
        td = self.touchdown(xi).tolist()
        d, th = se2_step(xi, dt_s)  # the stance feet's motion per step (carry's), the same at every step
        dx, dy = float(d[0]), float(d[1])
        c, s = math.cos(th), math.sin(th)
        lim = STANCE_CLIP_FACTOR * g.stance.max_stride_m
        feet = self.feet.tolist()
        prev, liftoff = self.swing.tolist(), self.liftoff.tolist()
        rows = []
        for sw, uk, hk in zip(swing.tolist(), u.tolist(), lift.tolist(), strict=True):
            new = []
            for leg in range(N_LEGS):
                (fx, fy, _), (rx, ry, rz) = feet[leg], self._rest[leg]
                if sw[leg]:
                    if not prev[leg]:  # lifting off where it stood
                        liftoff[leg] = [fx, fy]
                    lx, ly = liftoff[leg]
                    (tx, ty), uu = td[leg], uk[leg]
                    new.append([lx + (tx - lx) * uu, ly + (ty - ly) * uu, rz + hk[leg]])
                elif prev[leg]:  # swing just ended: land exactly on the touchdown point
                    new.append([*td[leg], rz])
                else:  # stance: carried by the body's motion (it stays put on the ground), at most lim from rest
                    new.append([*_stance_step(fx - dx, fy - dy, c, s, rx, ry, lim), rz])
            rows.append(new)
            feet, prev = new, sw
        self.swing[:] = prev
        self.liftoff[:] = liftoff
        out = np.array(rows, dtype=float).reshape(n, N_LEGS, 3)
        if n:
            self.feet = out[-1].copy()
        return out, swing


def plan(
    geom: Geometry, twist: Twist, duration_s: float, dt_s: float, phase0: float = 0.0
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Run a RippleGait open loop: times (N,), foot targets (N, 5, 3), swing flags (N, 5); sample 0 is the start."""
    gait = RippleGait(geom, phase0)
    n = round(duration_s / dt_s)
    t = np.arange(n + 1) * dt_s
    feet = np.empty((n + 1, N_LEGS, 3))
    swing = np.empty((n + 1, N_LEGS), dtype=bool)
    feet[0], swing[0] = gait.feet, gait.swing
    for k in range(1, n + 1):
        feet[k], swing[k] = gait.step(dt_s, twist)
    return t, feet, swing
