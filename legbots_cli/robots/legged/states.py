"""The three leg states of thesis 003 §5.2 (eq. 5.1): one definition for the gait learning and the hexapod's targets.

0 = lifted (the thesis's "state 1"), 1 = on the ground in front of the rest position ("state 2"), 2 = on the
ground behind it ("state 3"). The robot's leg count lives with the robot (`robots/hexapod/geometry.N_LEGS`).
"""

from __future__ import annotations

LIFTED, FRONT, BACK = 0, 1, 2
N_LEG_STATES: int = 3
LEG_STATE_NAMES: tuple[str, str, str] = ("lifted", "front", "back")

__all__ = ["BACK", "FRONT", "LEG_STATE_NAMES", "LIFTED", "N_LEG_STATES"]
