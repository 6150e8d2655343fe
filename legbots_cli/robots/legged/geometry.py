"""Geometry-file models shared by the legged robots (hexapod, sea-star): link masses and sizes, the servo, and the
radial layout of legs on a body (mount angles, hips, rest feet)."""

from __future__ import annotations

from typing import Annotated, Protocol

import numpy as np
from pydantic import AfterValidator, BaseModel, ConfigDict, Field


class Frozen(BaseModel):
    """An immutable geometry-file section that rejects unknown keys."""

    model_config = ConfigDict(extra="forbid", frozen=True)


class Links(Frozen):
    """Masses and sizes of one leg's links and foot (SI units)."""

    coxa_mass_kg: float = Field(gt=0)
    femur_mass_kg: float = Field(gt=0)
    femur_com_fraction: float = Field(ge=0, le=1)
    tibia_mass_kg: float = Field(gt=0)
    link_width_m: float = Field(gt=0)
    foot_radius_m: float = Field(gt=0)
    foot_mass_kg: float = Field(gt=0)
    foot_friction: float = Field(ge=0)


class Servo(Frozen):
    """A joint servo as PyBullet drives it: stall torque, no-load speed, position and velocity gains."""

    torque_n_m: float = Field(gt=0)
    speed_rad_s: float = Field(gt=0)
    position_gain: float = Field(gt=0)
    velocity_gain: float = Field(gt=0)


def degrees_to_rad(values_deg: tuple[float, ...] | list[float]) -> np.ndarray:
    """Angles read from a geometry file in degrees -> radians, float64 (the one conversion at the file boundary)."""
    return np.deg2rad(np.asarray(values_deg, dtype=float))


def deg_range_to_rad(v: tuple[float, float]) -> tuple[float, float]:
    """A joint range (lower, upper) written in degrees in a geometry file -> radians; lower must be below upper."""
    lo, hi = v
    if not lo < hi:
        raise ValueError(f"lower {lo} must be below upper {hi}")
    r = degrees_to_rad(v)
    return (float(r[0]), float(r[1]))


RadRange = Annotated[tuple[float, float], AfterValidator(deg_range_to_rad)]
"""A joint-range field stored in the file in degrees (key `<joint>_range_deg`) and held in radians."""


def radial_points(mount_rad: np.ndarray, radius_m: float, z_m: float) -> np.ndarray:
    """Points at `radius_m` from the body axis along each mount direction, at height z_m, m, shape (n_legs, 3)."""
    a = np.asarray(mount_rad, dtype=float)
    return np.stack([radius_m * np.cos(a), radius_m * np.sin(a), np.full(a.size, z_m)], axis=1)


class LeggedGeometry(Protocol):
    """What the legged core needs of a robot's geometry model (SI units, angles in radians)."""

    @property
    def links(self) -> Links: ...

    @property
    def servo(self) -> Servo: ...

    @property
    def n_legs(self) -> int: ...

    @property
    def mount_angles_rad(self) -> np.ndarray: ...

    @property
    def hips(self) -> np.ndarray: ...

    @property
    def lengths(self) -> np.ndarray: ...

    @property
    def stance_z_m(self) -> float: ...

    @property
    def total_mass_kg(self) -> float: ...


def leg_mass_kg(links: Links) -> float:
    """Mass of one leg (coxa, femur, tibia, foot), kg."""
    return links.coxa_mass_kg + links.femur_mass_kg + links.tibia_mass_kg + links.foot_mass_kg
