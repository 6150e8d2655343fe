"""Issue 21 sec. 6: the overlay fits the frame and sits below the arena; the hexapod's cycle counter stays within
its cycles; the printed frame count is the file's; legged robots are drawn with their legs."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from PIL import Image

from legbots_cli.render.legs import LEG_COLOURS, draw_legs, legged_bodies
from legbots_cli.render.overlay import PAD_PX, _font, band_height, with_band, wrap
from legbots_cli.render.video import frames_in, write_video
from legbots_cli.tasks.hexapod_episode import WalkSpec, cycle_number

TITLE = "table1_coordination 3f5a8c2b91d0 home=home3 coordinator=motor_schema timeout_s=90"


def test_overlay_lines_fit_the_default_width_and_leave_the_arena_uncovered() -> None:
    lines = wrap(TITLE, 480)
    assert " ".join(lines) == TITLE and "coordinator=motor_schema" in " ".join(lines)
    assert all(_font().getlength(line) <= 480 - 2 * PAD_PX for line in lines)
    assert all(_font().getlength(line) <= 160 - 2 * PAD_PX for line in wrap("x" * 200, 160))  # one long word
    cam = np.full((280, 480, 3), 200, np.uint8)
    out = with_band(cam, TITLE, "t = 1.00 s · avoid", band_height(TITLE, 480))
    assert out.shape == (280 + band_height(TITLE, 480), 480, 3)
    assert (out[:280] == cam).all()  # the camera image (the arena) is not drawn over


def test_hexapod_cycle_counter_never_exceeds_its_cycles() -> None:
    spec = WalkSpec(gait="tripod", step_length_m=0.08, period_s=2.0, n_cycles=3)
    assert [cycle_number(t, spec) for t in (0.0, 1.99, 2.0, 5.99, 6.0)] == [1, 1, 2, 3, 3]


def test_frame_count_is_the_files(tmp_path: Path) -> None:
    a, b = np.zeros((8, 8, 3), np.uint8), np.full((8, 8, 3), 255, np.uint8)
    frames = [a, a, a, b, b, a]  # held frames: a GIF stores each run once
    gif = write_video(frames, tmp_path / "x.gif", fps=10.0)
    with Image.open(gif) as im:
        assert frames_in(gif, len(frames)) == im.n_frames == 3
        durations = []
        for k in range(im.n_frames):
            im.seek(k)
            durations.append(im.info["duration"])
    assert durations == [300, 200, 100]  # playback time unchanged: 0.6 s


def test_legged_robots_are_drawn_with_their_legs() -> None:
    from legbots_cli.robots.hexapod.geometry import load_geometry
    from legbots_cli.robots.hexapod.robot import Hexapod
    from legbots_cli.sim.camera import Camera
    from legbots_cli.sim.world import World
    from legbots_cli.tasks.hexapod_episode import add_ground

    with World() as world:
        add_ground(world)
        assert legged_bodies(world) == []
        cam = Camera.around(0.0, 0.0, 0.6, 240, 180)
        empty = cam.frame(world)
        assert (draw_legs(empty, world, cam) == empty).all()
        Hexapod(world, load_geometry())
        assert len(legged_bodies(world)) == 1
        drawn = draw_legs(cam.frame(world), world, cam)
    colours = {tuple(c) for c in drawn.reshape(-1, 3)}
    assert sum(c in colours for c in LEG_COLOURS) == 6  # six legs, six colours
