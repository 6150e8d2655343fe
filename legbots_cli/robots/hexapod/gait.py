"""Tripod and wave gaits of thesis 003 §3.3 (Fig. 3.7): cosine swing (3.21)-(3.23), a trunk trajectory, joints from IK.

A gait is a duty factor beta and, for each leg, the fraction of the cycle T at which its swing starts.
Leg tips are planned in the ground frame {O} as in §3.3: stance feet stay put while the trunk moves at a constant
speed V; a swing foot follows the cosine of (3.21)-(3.23), with zero velocity at lift-off and touch-down. Joint
targets come from the trunk transform (3.1)-(3.8) and the leg IK (3.14)-(3.20).

Printed-equation notes: (3.21)-(3.22) print the horizontal swing as 2 P' dt (1 - cos(pi t / dt)), which would end
at 4 P' dt, and (3.23) prints the lift as h (1 - cos(pi t / dt)), which would end at 2 h instead of on the ground.
We use the forms with the properties the text states (zero velocity at both ends, the foot lands one stride ahead):
    x_tip = x_0 + S (1 - cos(pi s)) / 2,   z_tip = h (1 - cos(2 pi s)) / 2,   s = t / dt_swing in [0, 1],
where S = V T is the foot's ground stride per cycle (for the tripod, S = 2 P' dt_swing: the printed amplitude
with the (1 - cos) halved). With step length L_s the foot's stroke relative to the trunk, V = L_s / (beta T), the
printed first form of eq. (1.1).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from legbots_cli.robots.hexapod.geometry import N_LEGS, Geometry
from legbots_cli.robots.hexapod.kinematics import world_ik
from legbots_cli.robots.hexapod.states import rest_leg_vectors


@dataclass(frozen=True)
class Gait:
    """Duty factor beta (stance fraction of the cycle) and each leg's swing start as a fraction of the cycle."""

    name: str
    duty_factor: float
    swing_start: tuple[float, float, float, float, float, float]  # legs 1..6


# §1.3.3 / Fig. 3.7: tripod = legs {1, 3, 5} and {2, 4, 6} alternate, beta = 1/2.
TRIPOD = Gait("tripod", 0.5, (0.0, 0.5, 0.0, 0.5, 0.0, 0.5))
# Fig. 3.11: the prototype's wave gait moves legs 4, 5, 6, 3, 2, 1 one at a time, beta = 5/6.
WAVE_ORDER: tuple[int, ...] = (4, 5, 6, 3, 2, 1)
_W1, _W2, _W3, _W4, _W5, _W6 = (WAVE_ORDER.index(leg) / 6.0 for leg in range(1, 7))  # each leg's swing start
WAVE = Gait("wave", 5.0 / 6.0, (_W1, _W2, _W3, _W4, _W5, _W6))
GAITS: dict[str, Gait] = {"tripod": TRIPOD, "wave": WAVE}


@dataclass(frozen=True)
class GaitPlan:
    """A gait sampled at times t_s: trunk pose (N, 6), foot tips in {O} (N, 6, 3), swing flags (N, 6), joints (N, 6, 3)."""

    gait: Gait
    period_s: float
    step_length_m: float
    speed_m_s: float  # planned trunk speed V = L_s / (beta T)
    t_s: np.ndarray
    trunk_pose: np.ndarray
    tips: np.ndarray
    swing: np.ndarray
    q: np.ndarray

    @property
    def max_joint_speed_rad_s(self) -> float:
        """Largest planned joint rate (compare with the servo's 3.88 rad/s)."""
        if self.t_s.size < 2:
            return 0.0
        dq = np.diff(np.unwrap(self.q, axis=0), axis=0) / np.diff(self.t_s)[:, None, None]
        return float(np.max(np.abs(dq)))


def leg_offsets(
    gait: Gait, phase: np.ndarray, step_length_m: float, swing_height_m: float
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Foot offset from its rest point along the walking direction u (m), lift z (m) and swing flag, each (N, 6),
    for cycle phases `phase` = t / T (N,). Stroke: u runs +L/2 -> -L/2 in stance; swing follows (3.21)-(3.23)."""
    beta = gait.duty_factor
    tau = np.mod(np.asarray(phase, dtype=float)[:, None] - np.asarray(gait.swing_start)[None, :], 1.0)
    swing = tau < (1.0 - beta)
    half = step_length_m / 2.0
    sigma = np.where(swing, tau / (1.0 - beta), 0.0)
    stride = step_length_m / beta  # S = V T, the ground distance a foot covers per cycle
    u_swing = -half + stride * (1.0 - np.cos(np.pi * sigma)) / 2.0 - stride * tau  # ground cosine minus trunk motion
    u_stance = half - (stride * (tau - (1.0 - beta)))
    u = np.where(swing, u_swing, u_stance)
    z = np.where(swing, swing_height_m * (1.0 - np.cos(2.0 * np.pi * sigma)) / 2.0, 0.0)
    return u, z, swing


def plan_gait(
    gait: Gait,
    geom: Geometry,
    period_s: float,
    step_length_m: float,
    swing_height_m: float,
    duration_s: float,
    dt_s: float,
    direction_rad: float = 0.0,
) -> GaitPlan:
    """Sample the gait every dt_s over [0, duration_s]: trunk moves at V along direction_rad (trunk frame) at
    constant height, level; stance feet fixed on the ground; joints from the IK (raises UnreachableError)."""
    t = np.arange(int(round(duration_s / dt_s)) + 1) * dt_s
    speed = step_length_m / (gait.duty_factor * period_s)
    d = np.array([np.cos(direction_rad), np.sin(direction_rad), 0.0])
    pose = np.zeros((t.size, 6))
    pose[:, 0:3] = speed * t[:, None] * d + np.array([0.0, 0.0, geom.stance_z_m])
    u, z, swing = leg_offsets(gait, t / period_s, step_length_m, swing_height_m)
    local = geom.hips + rest_leg_vectors(geom)  # rest feet in {O'}
    tips = pose[:, None, 0:3] + local[None] + u[..., None] * d + z[..., None] * np.array([0.0, 0.0, 1.0])
    q = world_ik(tips, pose, geom)
    return GaitPlan(gait, period_s, step_length_m, speed, t, pose, tips, swing, q)


def predicted_speed(step_length_m: float, period_s: float, beta: float, form: str = "printed") -> float:
    """Eq. (1.1): 'printed' V = L_s / (T beta); 'text' V = (L_s / T)(1 - beta) / beta (the text's numbers)."""
    if form == "printed":
        return step_length_m / (period_s * beta)
    if form == "text":
        return step_length_m / period_s * (1.0 - beta) / beta
    raise ValueError(f"form must be 'printed' or 'text', got {form!r}")


def initial_leg_states_tripod() -> tuple[int, ...]:
    """Table 5.1 states (0 lifted, 1 front, 2 back) of the tripod plan at t = 0: legs 1,3,5 back, 2,4,6 front."""
    u, _, _ = leg_offsets(TRIPOD, np.zeros(1), 1.0, 0.0)
    return tuple(1 if v > 0 else 2 for v in u[0])


__all__ = [
    "Gait",
    "GaitPlan",
    "GAITS",
    "TRIPOD",
    "WAVE",
    "WAVE_ORDER",
    "N_LEGS",
    "leg_offsets",
    "plan_gait",
    "predicted_speed",
    "initial_leg_states_tripod",
]
