"""The sea-star's geometry model, read from robots/seastar/geometry.yaml (the one file URDF, IK and gait share)."""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path

import numpy as np
from pydantic import Field, model_validator

from legbots_cli.config.paths import data_dir
from legbots_cli.config.yamlio import load_model
from legbots_cli.robots.legged.geometry import (
    Frozen,
    Links,
    RadRange,
    Servo,
    degrees_to_rad,
    leg_mass_kg,
    radial_points,
)

N_LEGS: int = 5
LEG_NAMES: tuple[str, ...] = ("FC", "FR", "BR", "BL", "FL")
GEOMETRY_PATH: Path = data_dir("robots") / "seastar" / "geometry.yaml"


class Legs(Frozen):
    names: tuple[str, str, str, str, str]
    mount_angles_deg: tuple[float, float, float, float, float]
    hip_radius_m: float = Field(gt=0)
    coxa_m: float = Field(ge=0)
    femur_m: float = Field(gt=0)
    tibia_m: float = Field(gt=0)


class Stance(Frozen):
    height_m: float = Field(gt=0)
    reach_m: float = Field(gt=0)
    swing_height_m: float = Field(ge=0)
    max_stride_m: float = Field(gt=0)


class Body(Frozen):
    radius_m: float = Field(gt=0)
    bottom_z_m: float = Field(lt=0)
    top_z_m: float = Field(gt=0)
    mass_kg: float = Field(gt=0)


class Joints(Frozen):
    """Joint ranges, radians (geometry.yaml writes them in degrees, `<joint>_range_deg`, converted on reading)."""

    hip_range_rad: RadRange = Field(alias="hip_range_deg")
    femur_range_rad: RadRange = Field(alias="femur_range_deg")
    knee_range_rad: RadRange = Field(alias="knee_range_deg")
    damping_n_m_s: float = Field(ge=0)


class GaitSpec(Frozen):
    period_s: float = Field(gt=0)
    swing_fraction: float = Field(gt=0, lt=0.4)  # >= 0.4 would leave fewer than 3 feet on the ground
    swing_order: tuple[str, str, str, str, str]


class Sensors(Frozen):
    rim_radius_m: float = Field(gt=0)
    height_m: float = Field(gt=0)
    ir_angles_deg: tuple[float, float, float]
    light_angles_deg: tuple[float, float]  # where on the rim (angle from ahead), deg
    light_axes_deg: tuple[float, float]  # where each light sensor looks (angle of its axis from ahead), deg
    light_cos_power: float = Field(gt=0)  # directional gain cos^k of the light sensors
    light_baffle_cutoff_deg: float = Field(default=0.0, ge=0.0, lt=90.0)  # baffle between the cells (0: none), deg


class Geometry(Frozen):
    """All dimensions of the sea-star (SI units); see robots/seastar/geometry.yaml for the source of each value."""

    legs: Legs
    stance: Stance
    body: Body
    links: Links
    joints: Joints
    servo: Servo
    gait: GaitSpec
    sensors: Sensors

    @model_validator(mode="after")
    def _names(self) -> Geometry:
        if sorted(self.gait.swing_order) != sorted(self.legs.names):
            raise ValueError(f"gait.swing_order {self.gait.swing_order} must name each leg {self.legs.names} once")
        return self

    @property
    def swing_offsets(self) -> np.ndarray:
        """Cycle phase at which each leg (FC, FR, BR, BL, FL) starts its swing, shape (5,): 1/5 apart in swing_order."""
        order = list(self.gait.swing_order)
        return np.array([order.index(n) / N_LEGS for n in self.legs.names])

    @property
    def n_legs(self) -> int:
        return N_LEGS

    @property
    def mount_angles_rad(self) -> np.ndarray:
        """Direction of each leg in the body frame (FC, FR, BR, BL, FL), rad, shape (5,)."""
        return degrees_to_rad(self.legs.mount_angles_deg)

    @property
    def hips(self) -> np.ndarray:
        """Hip-yaw axis positions in the body frame (on the hip plane z = 0), m, shape (5, 3)."""
        return radial_points(self.mount_angles_rad, self.legs.hip_radius_m, 0.0)

    @property
    def lengths(self) -> np.ndarray:
        """(coxa, femur, tibia) lengths, m."""
        return np.array([self.legs.coxa_m, self.legs.femur_m, self.legs.tibia_m])

    @property
    def limits_rad(self) -> np.ndarray:
        """Joint limits (3 joints, lower/upper), rad: hip yaw, femur, knee."""
        j = self.joints
        return np.array([j.hip_range_rad, j.femur_range_rad, j.knee_range_rad], dtype=float)

    @property
    def rest_feet(self) -> np.ndarray:
        """Foot-sphere centres at rest in the body frame, m, shape (5, 3): radially out by reach_m, height_m below."""
        return radial_points(self.mount_angles_rad, self.legs.hip_radius_m + self.stance.reach_m, -self.stance.height_m)

    @property
    def stance_z_m(self) -> float:
        """Height of the hip plane above the ground when standing (foot sphere resting on the floor), m."""
        return self.stance.height_m + self.links.foot_radius_m

    @property
    def leg_mass_kg(self) -> float:
        return leg_mass_kg(self.links)

    @property
    def total_mass_kg(self) -> float:
        return self.body.mass_kg + N_LEGS * self.leg_mass_kg


@lru_cache(maxsize=8)
def _load(path: str) -> Geometry:
    return load_model(path, Geometry)


def load_geometry(path: str | Path | None = None) -> Geometry:
    """Load (and cache) the sea-star geometry; a bad file raises ConfigError naming file:line: field."""
    return _load(str(Path(path) if path else GEOMETRY_PATH))
