"""The sea-star's discrete body commands: `SeaAction` and the reconstructed OA and TS action sets of seed 000.

Used by the behaviours (legbots_cli.behaviors.seastar) and as the defaults of the task parameters
(legbots_cli.tasks.params.seastar), which must not import behaviours.
"""

from __future__ import annotations

import math
from dataclasses import dataclass


@dataclass(frozen=True)
class SeaAction:
    """One candidate discrete action: a normalised body command (fractions of the robot's top speed / turn rate)."""

    name: str
    forward: float  # [-1, 1], > 0 ahead
    lateral: float  # [-1, 1], > 0 to the left ("shift-left")
    turn: float  # [-1, 1], > 0 counter-clockwise (left)

    @property
    def vector(self) -> tuple[float, float, float]:
        return (self.forward, self.lateral, self.turn)

    def bounded(self) -> SeaAction:
        """The action scaled to Euclidean length <= 1 (issue 20): the Carreras node scales any output longer than 1
        back to 1, the competitive coordinator does not, so with a longer action the two arms would send different
        commands even at a_d = 1.  Bounded actions leave both arms the same command there."""
        n = math.sqrt(self.forward**2 + self.lateral**2 + self.turn**2)
        if n <= 1.0:
            return self
        return SeaAction(self.name, self.forward / n, self.lateral / n, self.turn / n)


# Obstacle avoidance (seed 000: "five actions: {turn-right, little turn-right, move-forward, little turn-left}").
# Reconstructed fifth: turn-left.  The printed four are the mirror-symmetric set {turn-right, little turn-right,
# move-forward, little turn-left, ...} minus its left end; the three IR sensors are mounted symmetrically, so a set
# without turn-left could clear an obstacle on the right only slowly, and five = 2 x 2 turns + forward.
# Magnitudes (assumed, 9c): OA acts when the feet are near or touching (the feet reach 6.5 cm past the rim sensors),
# so its turns must not push the legs further in: "turn" rotates while stepping back (forward -0.3), so a leg that
# presses a corner is pulled off it while the body swings round; "little turn" is a slow arc (forward 0.4) that
# turns away at 60 % of the full turn rate.  (Before 9c both kept a forward component and the robot pressed into
# obstacle corners with OA fully active.)
OA_ACTIONS: tuple[SeaAction, ...] = (
    SeaAction("turn_right", -0.3, 0.0, -1.0),
    SeaAction("little_turn_right", 0.4, 0.0, -0.6),
    SeaAction("move_forward", 1.0, 0.0, 0.0),
    SeaAction("little_turn_left", 0.4, 0.0, 0.6),
    SeaAction("turn_left", -0.3, 0.0, 1.0),
)

# Target search (seed 000: "ten actions: {turn-right, little turn-right, little turn-right, rotate, shift-right,
# shift-left, and backward}": seven printed, one of them twice).  Reconstructed ten: the printed set made
# mirror-symmetric, as the two light sensors are: the repeated "little turn-right" read as little turn-left;
# turn-left added beside turn-right; "rotate" split into rotate-right and rotate-left (the robot rotates on the spot
# either way); move-forward added (the OA set has it, and without it the robot cannot close in on a light ahead).
# Result: forward and backward + four mirrored left/right pairs (turn, little turn, rotate, shift) = 10.
TS_ACTIONS: tuple[SeaAction, ...] = (
    SeaAction("move_forward", 1.0, 0.0, 0.0),
    SeaAction("turn_right", 0.2, 0.0, -1.0),
    SeaAction("little_turn_right", 0.7, 0.0, -0.4),
    SeaAction("little_turn_left", 0.7, 0.0, 0.4),
    SeaAction("turn_left", 0.2, 0.0, 1.0),
    SeaAction("rotate_right", 0.0, 0.0, -1.0),
    SeaAction("rotate_left", 0.0, 0.0, 1.0),
    SeaAction("shift_right", 0.0, -1.0, 0.0),
    SeaAction("shift_left", 0.0, 1.0, 0.0),
    SeaAction("backward", -1.0, 0.0, 0.0),
)
