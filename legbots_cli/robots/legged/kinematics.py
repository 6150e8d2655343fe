"""The leg-IK interface of the legged robots and what their yaw-pitch-pitch legs share: forward kinematics, the error.

Both legs are a hip-yaw joint and two pitch joints (femur, knee) with lengths (l0, l1, l2) (thesis 003, eqs.
3.9-3.13, DH table 3.1): rho = l0 + l1 cos q2 + l2 cos(q2 + q3), z = -(l1 sin q2 + l2 sin(q2 + q3)),
tip = (rho cos q1, rho sin q1, z). The closed-form inverses differ (the hexapod's is the thesis's eqs. 3.14-3.20 with
theta1 a trunk-frame azimuth; the sea-star's the knee-up branch with joint limits), so each robot keeps its own; both
follow `LegKinematics`.
"""

from __future__ import annotations

from typing import Protocol, TypeVar

import numpy as np

G_contra = TypeVar("G_contra", contravariant=True)


class UnreachableError(ValueError):
    """A foot target outside a leg's workspace (or joint limits); `frame` says what the target is relative to."""

    def __init__(self, leg: int, target: np.ndarray, reason: str, frame: str) -> None:
        self.leg = leg
        self.target = np.asarray(target, dtype=float)
        self.reason = reason
        x, y, z = self.target
        super().__init__(f"leg {leg}: foot target ({x:.4f}, {y:.4f}, {z:.4f}) m {frame} is unreachable: {reason}")


def yaw_pitch_pitch_fk(q: np.ndarray, lengths: np.ndarray) -> np.ndarray:
    """Joint angles (..., n_legs, 3) -> tips (..., n_legs, 3) in each leg's frame (x along q1 = 0, z up)."""
    q = np.asarray(q, dtype=float)
    l0, l1, l2 = lengths
    q1, q2, q3 = q[..., 0], q[..., 1], q[..., 2]
    rho = l0 + l1 * np.cos(q2) + l2 * np.cos(q2 + q3)
    z = -(l1 * np.sin(q2) + l2 * np.sin(q2 + q3))
    return np.stack([np.cos(q1) * rho, np.sin(q1) * rho, z], axis=-1)


class LegKinematics(Protocol[G_contra]):
    """The leg-IK interface: a robot's kinematics module (`robots/<robot>/kinematics.py`) provides these functions.

    Joint angles are (..., n_legs, 3) in radians; foot positions (..., n_legs, 3) in metres; `leg_*` work in the
    robot's leg frames, `body_fk` in its body (trunk) frame. `leg_ik` raises an `UnreachableError` subclass when
    `check` and a target is out of reach.
    """

    def leg_fk(self, q: np.ndarray, geom: G_contra) -> np.ndarray: ...

    def leg_ik(self, p: np.ndarray, geom: G_contra, check: bool = True) -> np.ndarray: ...

    def body_fk(self, q: np.ndarray, geom: G_contra) -> np.ndarray: ...
