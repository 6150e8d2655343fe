"""The hexapod's geometry model, read from robots/hexapod/geometry.yaml (the one file URDF and kinematics share)."""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path

import numpy as np
from pydantic import Field

from legbots_cli.config.paths import data_dir
from legbots_cli.config.yamlio import load_model
from legbots_cli.robots.legged.geometry import Frozen, Links, Servo, degrees_to_rad, leg_mass_kg, radial_points

N_LEGS: int = 6
GEOMETRY_PATH: Path = data_dir("robots") / "hexapod" / "geometry.yaml"


class Legs(Frozen):
    mount_angles_deg: tuple[float, float, float, float, float, float]
    coxa_m: float = Field(gt=0)
    femur_m: float = Field(gt=0)
    tibia_m: float = Field(gt=0)


class Stance(Frozen):
    height_m: float = Field(gt=0)
    foot_reach_m: float = Field(gt=0)
    step_length_m: float = Field(ge=0)
    lifted_reach_m: float = Field(gt=0)
    lifted_z_m: float


class Trunk(Frozen):
    corner_radius_m: float = Field(gt=0)
    bottom_z_m: float = Field(lt=0)
    top_z_m: float = Field(gt=0)
    mass_kg: float = Field(gt=0)


class Joints(Frozen):
    coxa_range_rad: tuple[float, float]
    femur_range_rad: tuple[float, float]
    tibia_range_rad: tuple[float, float]
    damping_n_m_s: float = Field(ge=0)


class Geometry(Frozen):
    """All dimensions of the robot (SI units); see robots/hexapod/geometry.yaml for the sources of each value."""

    legs: Legs
    stance: Stance
    trunk: Trunk
    links: Links
    joints: Joints
    servo: Servo

    @property
    def n_legs(self) -> int:
        return N_LEGS

    @property
    def mount_angles_rad(self) -> np.ndarray:
        """Coxa mount angle alpha_i of legs 1..6 in the trunk frame, rad, shape (6,)."""
        return degrees_to_rad(self.legs.mount_angles_deg)

    @property
    def hips(self) -> np.ndarray:
        """P_i of eq. (3.5): hexagon corners (leg bases) in the trunk frame {O'}, m, shape (6, 3)."""
        return radial_points(self.mount_angles_rad, self.trunk.corner_radius_m, 0.0)

    @property
    def limits_rad(self) -> np.ndarray:
        """Joint limits (3 joints, lower/upper), rad: coxa, femur, tibia."""
        j = self.joints
        return np.array([j.coxa_range_rad, j.femur_range_rad, j.tibia_range_rad], dtype=float)

    @property
    def lengths(self) -> np.ndarray:
        """(l0, l1, l2) = coxa, femur, tibia lengths, m."""
        return np.array([self.legs.coxa_m, self.legs.femur_m, self.legs.tibia_m])

    @property
    def stance_z_m(self) -> float:
        """Height of the P_i plane above the ground when standing (foot-sphere centre at its radius), m."""
        return self.stance.height_m + self.links.foot_radius_m

    @property
    def leg_mass_kg(self) -> float:
        return leg_mass_kg(self.links)

    @property
    def total_mass_kg(self) -> float:
        return self.trunk.mass_kg + N_LEGS * self.leg_mass_kg

    def with_legs(self, **kw: float) -> Geometry:
        """A copy with some leg/stance values replaced (used by the Table 5.1 fit)."""
        legs = self.legs.model_copy(update={k: v for k, v in kw.items() if k in Legs.model_fields})
        stance = self.stance.model_copy(update={k: v for k, v in kw.items() if k in Stance.model_fields})
        return self.model_copy(update={"legs": legs, "stance": stance})


@lru_cache(maxsize=8)
def _load(path: str) -> Geometry:
    return load_model(path, Geometry)


def load_geometry(path: str | Path | None = None) -> Geometry:
    """Load (and cache) the hexapod geometry; a bad file raises ConfigError naming file:line: field."""
    return _load(str(Path(path) if path else GEOMETRY_PATH))
