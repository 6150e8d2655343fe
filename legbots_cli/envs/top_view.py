"""The top-down camera of an environment over an arena: `render()` for render_mode="rgb_array"."""

from __future__ import annotations

from typing import Any

import numpy as np

from legbots_cli.config.arena import Arena


class TopView:
    """Renders a frame (H, W, 3) uint8 of the env's world from above its arena (PyBullet's software renderer)."""

    arena: Arena
    render_mode: str | None
    _world: Any  # the env's sim.world.World, None before the first reset
    _camera: Any = None

    def render(self) -> np.ndarray | None:
        """An RGB frame (H, W, 3) uint8 looking down on the arena; None unless render_mode is "rgb_array"."""
        if self.render_mode != "rgb_array" or self._world is None:
            return None
        from legbots_cli.sim.camera import Camera

        if self._camera is None:
            self._camera = Camera.top(self.arena.size_x_m, self.arena.size_y_m)
        return self._camera.frame(self._world)
