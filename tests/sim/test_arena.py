"""Arena files: validation with file:line errors, name resolution, and the bodies the builder creates."""

from pathlib import Path

import pytest

from legbots_cli.config.arena import known_arenas, load_arena
from legbots_cli.config.errors import ConfigError
from legbots_cli.sim.arena import build_arena
from legbots_cli.sim.world import World


def test_shipped_arenas_load() -> None:
    assert {"complete", "simple", "target_vs_obstacle"} <= set(known_arenas())
    a = load_arena("complete")
    assert set(a.homes) == {"home1", "home2", "home3"} and len(a.boxes) + len(a.cylinders) >= 3


def test_unknown_arena_lists_known_ones() -> None:
    with pytest.raises(ConfigError, match="known arenas: .*complete"):
        load_arena("no_such_arena")


def test_bad_arena_file_names_line_and_field(tmp_path: Path) -> None:
    f = tmp_path / "bad.yaml"
    f.write_text(
        "name: bad\nsize_x_m: 1.0\nsize_y_m: -1.0\ncandle: {x_m: 0.5, y_m: 0.5}\n"
        "homes: {h: {x_m: 0.2, y_m: 0.2, heading_rad: 0}}\n"
    )
    with pytest.raises(ConfigError) as e:
        load_arena(f)
    assert e.value.line == 3 and e.value.field == "size_y_m"
    f.write_text(
        "name: bad\nsize_x_m: 1.0\nsize_y_m: 1.0\ncandle: {x_m: 0.5, y_m: 0.5}\n"
        "homes: {h: {x_m: 2.0, y_m: 0.2, heading_rad: 0}}\nwalls: 3\n"
    )
    with pytest.raises(ConfigError, match="unknown field"):
        load_arena(f)


def test_home_outside_arena_is_rejected(tmp_path: Path) -> None:
    f = tmp_path / "out.yaml"
    f.write_text(
        "name: out\nsize_x_m: 1.0\nsize_y_m: 1.0\ncandle: {x_m: 0.5, y_m: 0.5}\n"
        "homes: {h: {x_m: 2.0, y_m: 0.2, heading_rad: 0}}\n"
    )
    with pytest.raises(ConfigError, match="outside the arena"):
        load_arena(f)


def test_builder_creates_every_body_and_a_raised_flame() -> None:
    arena = load_arena("complete")
    with World() as w:
        built = build_arena(w, arena)
        assert len(built.walls) == 4
        assert list(built.obstacles) == [b.name for b in arena.boxes] + [c.name for c in arena.cylinders]
        assert w.p.getNumBodies() == 1 + 4 + len(built.obstacles) + 1
        assert built.flame_xyz[2] == pytest.approx(arena.candle.height_m + arena.candle.flame_above_m)
        # a ray across the arena at sensor height stops at the east wall's inner face
        hit = w.p.rayTest((0.1, 0.05, 0.1), (arena.size_x_m + 1.0, 0.05, 0.1))[0]
        assert hit[0] == built.walls[3] and hit[3][0] == pytest.approx(arena.size_x_m, abs=1e-3)
