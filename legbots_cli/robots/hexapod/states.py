"""The three leg states of thesis 003 §5.2 / Table 5.1 ("lifted", "front", "back") as foot targets and joint angles.

Leg-state codes are those of legbots_cli.robots.legged.states, which legbots_cli.gait.states uses too (0 = lifted =
the thesis's "state 1", 1 = front = "state 2", 2 = back = "state 3"). Foot targets are leg vectors (tip relative to P_i, trunk axes, eq. 3.4) for a level trunk:
  lifted: radially outward at `lifted_reach_m`, height `lifted_z_m`;
  front / back: the rest foot (radially outward at `foot_reach_m`, `height_m` below P_i) shifted by
  +/- step_length_m / 2 along the trunk's forward axis X'.
"""

from __future__ import annotations

import numpy as np

from legbots_cli.robots.hexapod.geometry import N_LEGS, Geometry
from legbots_cli.robots.hexapod.kinematics import leg_ik
from legbots_cli.robots.legged.geometry import radial_points
from legbots_cli.robots.legged.states import BACK, FRONT, LEG_STATE_NAMES, LIFTED

STATE_NAMES: tuple[str, str, str] = LEG_STATE_NAMES


def rest_leg_vectors(geom: Geometry) -> np.ndarray:
    """Rest (neutral stance) foot of each leg as a leg vector, m, shape (6, 3)."""
    return radial_points(geom.mount_angles_rad, geom.stance.foot_reach_m, -geom.stance.height_m)


def leg_state_vectors(geom: Geometry) -> np.ndarray:
    """Foot targets of the three states for every leg, m, shape (6 legs, 3 states, 3 xyz)."""
    st = geom.stance
    return state_vectors(
        geom.mount_angles_rad, st.foot_reach_m, st.height_m, st.step_length_m, st.lifted_reach_m, st.lifted_z_m
    )


def state_vectors(
    mount_rad: np.ndarray, reach_m: float, height_m: float, step_m: float, lifted_reach_m: float, lifted_z_m: float
) -> np.ndarray:
    """The §5.2 state foot targets from raw dimensions, shape (n_legs, 3 states, 3 xyz)."""
    a = np.asarray(mount_rad, dtype=float)
    c, s = np.cos(a), np.sin(a)
    out = np.empty((a.size, 3, 3))
    out[:, LIFTED] = np.stack([lifted_reach_m * c, lifted_reach_m * s, np.full(a.size, lifted_z_m)], axis=1)
    rest = np.stack([reach_m * c, reach_m * s, np.full(a.size, -height_m)], axis=1)
    half = np.array([step_m / 2.0, 0.0, 0.0])
    out[:, FRONT] = rest + half
    out[:, BACK] = rest - half
    return out


def leg_state_angles(geom: Geometry) -> np.ndarray:
    """Joint angles (theta1, theta2, theta3) of the three states, rad, shape (6 legs, 3 states, 3 joints): Table 5.1."""
    return leg_ik(leg_state_vectors(geom), geom)


def configuration(geom: Geometry, leg_states: np.ndarray | list[int] | tuple[int, ...]) -> np.ndarray:
    """Joint targets (6, 3) of a robot state given six leg-state codes (0 lifted, 1 front, 2 back), leg 1 first."""
    s = np.asarray(leg_states, dtype=int)
    if s.shape != (N_LEGS,) or s.min() < 0 or s.max() > 2:
        raise ValueError(f"need six leg states in 0..2, got {s.tolist()}")
    return leg_state_angles(geom)[np.arange(N_LEGS), s]
