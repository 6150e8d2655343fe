"""Geometry-file models shared by the legged robots (hexapod, sea-star): link masses and sizes, and the servo."""

from __future__ import annotations

from pydantic import BaseModel, ConfigDict, Field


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
