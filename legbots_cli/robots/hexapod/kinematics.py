"""Hexapod kinematics of thesis 003 §3.2, pure numpy, vectorised over legs and time.

Conventions (those of Table 5.1):
  * trunk pose = (x, y, z, roll, pitch, yaw) of {O'} in the ground frame {O}; R = Rz(yaw) Ry(pitch) Rx(roll), eq. (3.1);
  * a leg vector (x_lt, y_lt, z_lt) is the tip relative to the leg base P_i, in the trunk's axes, eq. (3.4);
  * theta1 is the coxa azimuth measured in the trunk frame (not relative to the mount angle): Table 5.1 gives
    theta_11 = 0.5236 = the 30 deg mount of leg 1 for a radially outward foot; theta2 is the femur's depression below
    the coxa plane; theta3 the knee bend (positive folds the tibia down).
Printed-equation notes: (3.13) prints z = -l1 s2 + l2 s23, but DH table 3.1 (alpha_1 = -pi/2) and the IK (3.14)-(3.20)
both give z = -(l1 s2 + l2 s23), which is what is used here; (3.6)-(3.8) print the rotation expanded as
(Rx Ry Rz)^T with OO' subtracted after rotating and mixed signs on P_i; we use the exact rigid transform of (3.1)-(3.4),
L' = R^T (L - OO') - P_i, which agrees with the print for a level trunk.
"""

from __future__ import annotations

import numpy as np

from legbots_cli.robots.hexapod.geometry import Geometry
from legbots_cli.robots.legged import kinematics as legged
from legbots_cli.robots.legged.kinematics import yaw_pitch_pitch_fk


class UnreachableError(legged.UnreachableError):
    """A foot target the leg cannot reach with the IK of eqs. (3.14)-(3.20); `leg` is 1-based."""

    def __init__(self, leg: int, target: np.ndarray, reason: str) -> None:
        super().__init__(leg, target, reason, f"relative to P_{leg}")


def rotation(rpy: np.ndarray) -> np.ndarray:
    """R = Rz(yaw) Ry(pitch) Rx(roll) of eq. (3.1); rpy (..., 3) -> (..., 3, 3)."""
    rpy = np.asarray(rpy, dtype=float)
    cx, cy, cz = np.cos(rpy[..., 0]), np.cos(rpy[..., 1]), np.cos(rpy[..., 2])
    sx, sy, sz = np.sin(rpy[..., 0]), np.sin(rpy[..., 1]), np.sin(rpy[..., 2])
    r = np.empty(rpy.shape[:-1] + (3, 3))
    r[..., 0, 0] = cz * cy
    r[..., 0, 1] = cz * sy * sx - sz * cx
    r[..., 0, 2] = cz * sy * cx + sz * sx
    r[..., 1, 0] = sz * cy
    r[..., 1, 1] = sz * sy * sx + cz * cx
    r[..., 1, 2] = sz * sy * cx - cz * sx
    r[..., 2, 0] = -sy
    r[..., 2, 1] = cy * sx
    r[..., 2, 2] = cy * cx
    return r


def world_to_leg(tips: np.ndarray, trunk_pose: np.ndarray, geom: Geometry) -> np.ndarray:
    """Eqs. (3.1)-(3.8): foot tips in {O} (..., 6, 3) and trunk pose (..., 6) -> leg vectors (..., 6, 3)."""
    tips = np.asarray(tips, dtype=float)
    pose = np.asarray(trunk_pose, dtype=float)
    rt = np.swapaxes(rotation(pose[..., 3:6]), -1, -2)  # R^T: ground axes -> trunk axes
    rel = tips - pose[..., None, 0:3]
    local = np.einsum("...ij,...lj->...li", rt, rel)
    return local - geom.hips


def leg_to_world(legvec: np.ndarray, trunk_pose: np.ndarray, geom: Geometry) -> np.ndarray:
    """Inverse of world_to_leg: leg vectors (..., 6, 3) -> tips in {O}."""
    pose = np.asarray(trunk_pose, dtype=float)
    r = rotation(pose[..., 3:6])
    return np.einsum("...ij,...lj->...li", r, np.asarray(legvec) + geom.hips) + pose[..., None, 0:3]


def leg_fk(q: np.ndarray, geom: Geometry) -> np.ndarray:
    """Eqs. (3.9)-(3.13) (DH table 3.1): joint angles (..., 6, 3) -> leg vectors (..., 6, 3)."""
    return yaw_pitch_pitch_fk(q, geom.lengths)


def leg_ik(p: np.ndarray, geom: Geometry, check: bool = True) -> np.ndarray:
    """Closed-form IK of eqs. (3.14)-(3.20) with the geometry's lengths; see ik_lengths."""
    return ik_lengths(p, geom.lengths, check=check)


def ik_lengths(p: np.ndarray, lengths: np.ndarray, check: bool = True) -> np.ndarray:
    """Closed-form IK of eqs. (3.14)-(3.20): leg vectors (..., n_legs, 3) -> joint angles (..., n_legs, 3).

    Raises UnreachableError (naming the first offending leg and target) if a target is out of reach:
    farther than l1 + l2 or nearer than |l2 - l1| from the femur axis, or horizontally inside the coxa (the
    arcsin of (3.17) assumes the foot lies outward of the femur joint).
    """
    p = np.asarray(p, dtype=float)
    if p.ndim < 2 or p.shape[-1] != 3:
        raise ValueError(f"leg vectors must have shape (..., n_legs, 3), got {p.shape}")
    l0, l1, l2 = (float(v) for v in lengths)
    x, y, z = p[..., 0], p[..., 1], p[..., 2]
    t1 = np.arctan2(y, x)  # (3.14)
    c1, s1 = np.cos(t1), np.sin(t1)
    d = np.sqrt((x - l0 * c1) ** 2 + (y - l0 * s1) ** 2 + z**2)  # (3.15)
    with np.errstate(divide="ignore", invalid="ignore"):
        cos_b = (d**2 + l1**2 - l2**2) / (2.0 * l1 * d)
    if check:
        horiz = np.hypot(x, y)
        bad = (d > l1 + l2) | (d < abs(l2 - l1)) | (horiz < l0) | ~np.isfinite(cos_b)
        if np.any(bad):
            idx = np.argwhere(bad)[0]
            leg = int(idx[-1]) + 1  # legs are the last axis of `bad`, i.e. p.shape[-2]
            di, hi = float(d[tuple(idx)]), float(horiz[tuple(idx)])
            if hi < l0:
                why = f"horizontal reach {hi:.4f} m is inside the coxa length l0 = {l0:.4f} m"
            elif di > l1 + l2:
                why = f"distance {di:.4f} m from the femur axis exceeds l1 + l2 = {l1 + l2:.4f} m"
            elif di < abs(l2 - l1):
                why = f"distance {di:.4f} m from the femur axis is below |l2 - l1| = {abs(l2 - l1):.4f} m"
            else:
                why = "not a finite point"
            raise UnreachableError(leg, p[tuple(idx)], why)
    b = np.arccos(np.clip(cos_b, -1.0, 1.0))  # (3.16)
    t2 = np.arcsin(np.clip(-z / d, -1.0, 1.0)) - b  # (3.17)
    c1_ = np.arccos(np.clip(l1 * np.sin(b) / l2, -1.0, 1.0))  # (3.18)
    c2_ = np.pi / 2.0 - b  # (3.19)
    t3 = np.pi - c1_ - c2_  # (3.20)
    return np.stack([t1, t2, t3], axis=-1)


def body_fk(q: np.ndarray, geom: Geometry) -> np.ndarray:
    """Joint angles (..., 6, 3) -> foot tips in the trunk frame {O'} (P_i + leg vector)."""
    return leg_fk(q, geom) + geom.hips


def world_ik(tips: np.ndarray, trunk_pose: np.ndarray, geom: Geometry, check: bool = True) -> np.ndarray:
    """Foot tips in {O} (..., 6, 3) for a trunk pose (..., 6) -> joint angles (..., 6, 3): (3.1)-(3.20)."""
    return leg_ik(world_to_leg(tips, trunk_pose, geom), geom, check=check)
