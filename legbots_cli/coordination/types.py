"""The shared behaviour response: a motor vector (v, omega) with an activation level in [0, 1]."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Response:
    """One behaviour's output: forward and turn commands plus how strongly the behaviour is active.

    `v` is the forward command and `omega` the turn command, both as fractions of the maximum wheel speed
    (dimensionless, in [-1, 1]; omega > 0 turns left / counter-clockwise).  The pair is the behaviour's
    motor vector: cooperative coordinators (motor schema, a Carreras hybrid node) add such vectors, a
    competitive one (subsumption) passes one through.  `activation` is 0 when the behaviour's releaser is
    false and 1 when it is fully released.
    """

    v: float
    omega: float
    activation: float

    def __post_init__(self) -> None:
        if not 0.0 <= self.activation <= 1.0:
            raise ValueError(f"activation must be in [0, 1], got {self.activation}")

    @property
    def active(self) -> bool:
        """True when the behaviour's releaser fires (activation above zero)."""
        return self.activation > 0.0

    def wheels(self) -> tuple[float, float]:
        """Differential-drive wheel commands (left, right) in [-1, 1]; scaled down together if either exceeds 1."""
        return wheel_commands(self.v, self.omega)


INACTIVE = Response(0.0, 0.0, 0.0)


def wheel_commands(v: float, omega: float) -> tuple[float, float]:
    """Map (v, omega) to (left, right) = (v - omega, v + omega), scaled so that neither exceeds 1 in magnitude."""
    left, right = v - omega, v + omega
    m = max(abs(left), abs(right), 1.0)
    return left / m, right / m


@dataclass(frozen=True)
class Decision:
    """A coordinator's output for one control step: the wheel commands and who contributed how much."""

    left: float  # left wheel command, [-1, 1]
    right: float  # right wheel command, [-1, 1]
    behavior: str  # the active behaviour (subsumption) or the largest contributor (motor schema)
    weights: dict[str, float]  # per behaviour, its effective weight (gain x activation; 1/0 for subsumption)
    stop: bool  # the stop behaviour fired (the robot is at the candle)
