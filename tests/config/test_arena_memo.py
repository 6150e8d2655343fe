"""load_arena is memoised per process by file identity: a second load is the same object, a changed file is read again."""

from pathlib import Path

from legbots_cli.config.arena import load_arena
from tests.sim.test_sensors import ARENA


def test_memoised_until_the_file_changes(tmp_path: Path) -> None:
    f = tmp_path / "box.yaml"
    f.write_text(ARENA)
    first = load_arena(f)
    assert load_arena(f) is first
    assert load_arena(str(f)) is first  # the same file by another spelling
    f.write_text(ARENA.replace("name: box", "name: box_renamed"))
    again = load_arena(f)
    assert again is not first and again.name == "box_renamed"


def test_shipped_arena_by_name_is_memoised() -> None:
    assert load_arena("complete") is load_arena("complete")
