"""Sea-star leg kinematics (hip yaw, femur pitch, knee pitch), closed form, pure numpy, vectorised over legs and time.

The paper gives only the joint count (3 DoF per leg) and the hip range (+-50 deg); this is the standard closed-form
solution of a yaw-pitch-pitch leg (as in thesis 003, eqs. 3.9-3.20, for the hexapod), written in each leg's frame:
the leg frame sits at the hip-yaw axis, x radially out along the leg's mount direction, z up.

  q1 = hip yaw relative to the mount direction; q2 = femur depression below the hip plane; q3 = knee bend (+ folds
  the tibia down). FK:  rho = l0 + l1 cos q2 + l2 cos(q2 + q3),  z = -(l1 sin q2 + l2 sin(q2 + q3)),
  foot = (rho cos q1, rho sin q1, z).  IK: the knee-up branch (q3 >= 0), the spider posture of a sea-star leg.
"""

from __future__ import annotations

import numpy as np

from legbots_cli.robots.legged import kinematics as legged
from legbots_cli.robots.legged.kinematics import yaw_pitch_pitch_fk
from legbots_cli.robots.seastar.geometry import Geometry

JOINT_NAMES: tuple[str, str, str] = ("hip", "femur", "knee")
LIMIT_TOL_RAD: float = 1e-9  # numerical slack on the joint-limit check, rad


class UnreachableError(legged.UnreachableError):
    """A foot target outside a leg's workspace or joint limits; `leg` is the 0-based index (FC, FR, BR, BL, FL)."""

    def __init__(self, leg: int, target: np.ndarray, reason: str) -> None:
        super().__init__(leg, target, reason, "in the leg frame")


def _rot_z(a: np.ndarray) -> np.ndarray:
    c, s = np.cos(a), np.sin(a)
    out = np.zeros(np.shape(a) + (3, 3))
    out[..., 0, 0], out[..., 0, 1], out[..., 1, 0], out[..., 1, 1], out[..., 2, 2] = c, -s, s, c, 1.0
    return out


LegFrames = tuple[np.ndarray, np.ndarray]


def leg_frames(geom: Geometry) -> LegFrames:
    """What body_to_leg applies: each leg frame's inverse rotation (5, 3, 3) and hip position (5, 3) in the body
    frame, m. A walking robot computes them once instead of at every servo update."""
    return np.swapaxes(_rot_z(geom.mount_angles_rad), -1, -2), geom.hips


def body_to_leg(feet: np.ndarray, geom: Geometry, frames: LegFrames | None = None) -> np.ndarray:
    """Foot positions in the body frame (..., 5, 3) -> positions in each leg's frame (..., 5, 3)."""
    rt, hips = frames if frames is not None else leg_frames(geom)
    return np.einsum("lij,...lj->...li", rt, np.asarray(feet, dtype=float) - hips)


def leg_to_body(p: np.ndarray, geom: Geometry) -> np.ndarray:
    """Inverse of body_to_leg."""
    return np.einsum("lij,...lj->...li", _rot_z(geom.mount_angles_rad), np.asarray(p, dtype=float)) + geom.hips


def leg_fk(q: np.ndarray, geom: Geometry) -> np.ndarray:
    """Joint angles (..., 5, 3) -> foot positions in the leg frames (..., 5, 3)."""
    return yaw_pitch_pitch_fk(q, geom.lengths)


def body_fk(q: np.ndarray, geom: Geometry) -> np.ndarray:
    """Joint angles (..., 5, 3) -> foot positions in the body frame (..., 5, 3)."""
    return leg_to_body(leg_fk(q, geom), geom)


def leg_ik(p: np.ndarray, geom: Geometry, check: bool = True) -> np.ndarray:
    """Foot positions in the leg frames (..., 5, 3) -> joint angles (..., 5, 3), knee-up branch.

    With check, raises UnreachableError (first offending leg) if a target is farther than l1 + l2 or nearer than
    |l1 - l2| from the femur axis, or needs a joint outside geometry.yaml's limits (hip yaw +-50 deg, the paper's).
    """
    p = np.asarray(p, dtype=float)
    if p.ndim < 2 or p.shape[-1] != 3:
        raise ValueError(f"foot positions must have shape (..., n_legs, 3), got {p.shape}")
    l0, l1, l2 = (float(v) for v in geom.lengths)
    x, y, z = p[..., 0], p[..., 1], p[..., 2]
    q1 = np.arctan2(y, x)
    rho = np.hypot(x, y) - l0  # horizontal distance from the femur axis
    d2 = rho**2 + z**2
    cos3 = (d2 - l1**2 - l2**2) / (2.0 * l1 * l2)
    q3 = np.arccos(np.clip(cos3, -1.0, 1.0))
    q2 = np.arctan2(-z, rho) - np.arctan2(l2 * np.sin(q3), l1 + l2 * np.cos(q3))
    q = np.stack([q1, q2, q3], axis=-1)
    if check:
        d = np.sqrt(d2)
        lim = geom.limits_rad
        out_lim = (q < lim[:, 0] - LIMIT_TOL_RAD) | (q > lim[:, 1] + LIMIT_TOL_RAD)
        bad = (d > l1 + l2) | (d < abs(l1 - l2)) | np.any(out_lim, axis=-1) | ~np.isfinite(d)
        if np.any(bad):
            idx = tuple(np.argwhere(bad)[0])
            leg = int(idx[-1])
            di = float(d[idx])
            if di > l1 + l2:
                why = f"distance {di:.4f} m from the femur axis exceeds l1 + l2 = {l1 + l2:.4f} m"
            elif di < abs(l1 - l2):
                why = f"distance {di:.4f} m from the femur axis is below |l1 - l2| = {abs(l1 - l2):.4f} m"
            elif not np.isfinite(di):
                why = "not a finite point"
            else:
                j = int(np.argwhere(out_lim[idx])[0][0])
                lo, hi = np.rad2deg(lim[j])
                why = (
                    f"{JOINT_NAMES[j]} angle {np.rad2deg(q[idx][j]):.1f} deg is outside its range "
                    f"[{lo:.0f}, {hi:.0f}] deg"
                )
            raise UnreachableError(leg, p[idx], why)
    return q


def body_ik(feet: np.ndarray, geom: Geometry, check: bool = True, frames: LegFrames | None = None) -> np.ndarray:
    """Foot positions in the body frame (..., 5, 3) -> joint angles (..., 5, 3); `frames`: leg_frames(geom)."""
    return leg_ik(body_to_leg(feet, geom, frames), geom, check=check)


def rest_angles(geom: Geometry) -> np.ndarray:
    """Joint angles of the rest (standing) posture, (5, 3)."""
    return body_ik(geom.rest_feet, geom)
