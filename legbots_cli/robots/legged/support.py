"""Support polygon and centre-of-mass test (static stability, thesis 003 §1.3.1), trunk tilt, whole-body COM."""

from __future__ import annotations

import numpy as np
from scipy.spatial import ConvexHull, QhullError

HULL_TOL_M: float = 1e-9  # points this close to the hull's edge count as inside, m


def com_in_support(com_xy: np.ndarray, contacts_xy: np.ndarray) -> bool:
    """Whether the COM's ground projection lies inside the convex hull of the contact points (fewer than 3 -> False)."""
    pts = np.asarray(contacts_xy, dtype=float).reshape(-1, 2)
    pts = pts[np.all(np.isfinite(pts), axis=1)]
    if len(pts) < 3:
        return False
    try:
        hull = ConvexHull(pts)
    except QhullError:  # collinear contacts: a degenerate polygon of zero area
        return False
    eq = hull.equations  # rows (a, b, c): a x + b y + c <= 0 inside
    return bool(np.all(eq[:, :2] @ np.asarray(com_xy, dtype=float) + eq[:, 2] <= HULL_TOL_M))


def stability_margin(com_xy: np.ndarray, contacts_xy: np.ndarray) -> float:
    """Signed distance of the COM projection to the support polygon's nearest edge, m (negative outside; -inf if
    fewer than 3 non-collinear contacts)."""
    pts = np.asarray(contacts_xy, dtype=float).reshape(-1, 2)
    pts = pts[np.all(np.isfinite(pts), axis=1)]
    if len(pts) < 3:
        return float("-inf")
    try:
        hull = ConvexHull(pts)
    except QhullError:
        return float("-inf")
    eq = hull.equations
    return float(np.min(-(eq[:, :2] @ np.asarray(com_xy, dtype=float) + eq[:, 2])))


def tilt(roll: np.ndarray, pitch: np.ndarray) -> np.ndarray:
    """Angle between the trunk's Z' axis and the vertical, rad: arccos(cos roll * cos pitch)."""
    return np.arccos(np.clip(np.cos(roll) * np.cos(pitch), -1.0, 1.0))


def mass_weighted_com(masses: np.ndarray, points: np.ndarray) -> np.ndarray:
    """Centre of mass of point masses: masses (n,) kg at points (n, 3) m -> (3,) m."""
    return (masses[:, None] * points).sum(axis=0) / masses.sum()
