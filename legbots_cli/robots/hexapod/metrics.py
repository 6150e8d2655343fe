"""Old import path of the walking measures; they live in `robots/legged/support.py` (shared by both legged robots)."""

from __future__ import annotations

from legbots_cli.robots.legged.support import HULL_TOL_M, com_in_support, stability_margin, tilt

__all__ = ["HULL_TOL_M", "com_in_support", "stability_margin", "tilt"]
