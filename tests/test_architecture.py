"""The layer order of ARCHITECTURE.md, checked on the code: no import runs upward, no physics outside the World."""

from __future__ import annotations

import ast
import re
import subprocess
import sys
from pathlib import Path

import pytest

PKG = Path(__file__).resolve().parents[1] / "legbots_cli"
DATA_FOLDERS: tuple[str, ...] = ("experiments", "arenas", "robots")  # shipped as data by setup.py

# Top to bottom. A module may import its own room and any room below it; rooms on one line are siblings and must
# not import each other. "legbots_cli" is the package root (__init__.py: the version).
LAYERS: list[tuple[str, ...]] = [
    ("__main__",),
    ("main",),
    ("commands",),
    ("bench",),
    ("report",),
    ("render", "envs"),
    ("execution",),
    ("tasks",),
    ("gait",),
    ("robots",),
    ("sim",),
    ("behaviors",),
    ("signals",),
    ("coordination", "learning", "fuzzy"),
    ("results",),
    ("config",),
    ("registry",),
    ("plugins",),
    ("console",),
    ("contracts",),
    ("legbots_cli",),
]
RANK = {room: i for i, rooms in enumerate(LAYERS) for room in rooms}


def _room(module: str) -> str:
    parts = module.split(".")
    return parts[1] if len(parts) > 1 else "legbots_cli"


def imports() -> list[tuple[str, int, str, str]]:
    """(file, line, importing room, imported module) of every legbots_cli import, function-level ones included."""
    out = []
    for f in sorted(PKG.rglob("*.py")):
        rel = f.relative_to(PKG.parent).with_suffix("")
        module = ".".join(rel.parts).removesuffix(".__init__")
        src = _room(module)
        for node in ast.walk(ast.parse(f.read_text(encoding="utf-8"))):
            names: list[str] = []
            if isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
                if node.module == "legbots_cli":
                    names = [f"legbots_cli.{a.name}" for a in node.names]
                elif node.module.startswith("legbots_cli."):
                    names = [node.module]
            elif isinstance(node, ast.Import):
                names = [a.name for a in node.names if a.name.startswith("legbots_cli")]
            for name in names:
                if name == "legbots_cli.__version__":
                    name = "legbots_cli"
                out.append((str(f.relative_to(PKG.parent)), node.lineno, src, name))
    return out


def violations(edges: list[tuple[str, int, str, str]]) -> list[str]:
    """Every import that runs upward or sideways between sibling rooms, as `file:line: room -> module`."""
    bad = []
    for file, line, src, target in edges:
        dst = _room(target)
        if dst == src:
            continue
        if src not in RANK or dst not in RANK:
            bad.append(f"{file}:{line}: room {src if src not in RANK else dst!r} is not in LAYERS")
        elif RANK[dst] <= RANK[src]:
            bad.append(f"{file}:{line}: {src} -> {target} runs {'sideways' if RANK[dst] == RANK[src] else 'upward'}")
    return bad


def test_every_room_is_placed() -> None:
    rooms = {p.name for p in PKG.iterdir() if p.is_dir() and (p / "__init__.py").is_file()}
    rooms |= {p.stem for p in PKG.glob("*.py") if p.stem != "__init__"}
    assert rooms - set(RANK) == set(), "add the new room to LAYERS (and ARCHITECTURE.md)"


def test_no_upward_import() -> None:
    assert violations(imports()) == []


def test_the_check_catches_an_upward_import() -> None:
    assert violations([("legbots_cli/sim/x.py", 3, "sim", "legbots_cli.robots.nxt")]) != []
    assert violations([("legbots_cli/fuzzy/x.py", 3, "fuzzy", "legbots_cli.learning")]) != []
    assert violations([("legbots_cli/robots/x.py", 3, "robots", "legbots_cli.sim.world")]) == []


ROBOTS = PKG / "robots"
SHARED_ROBOT_ROOMS = {"legged"}  # robots/legged/: the legged-robot core every legged robot may import


def robot_packages() -> set[str]:
    """The one-per-robot packages under robots/ (every package except the shared core)."""
    return {p.name for p in ROBOTS.iterdir() if (p / "__init__.py").is_file()} - SHARED_ROBOT_ROOMS


def cross_robot_imports(edges: list[tuple[str, int, str, str]], robots: set[str]) -> list[str]:
    """Every import from one robot package (legbots_cli/robots/<a>/...) of another (legbots_cli.robots.<b>...)."""
    bad = []
    for file, line, _, target in edges:
        parts = Path(file).parts  # legbots_cli/robots/<a>/...
        if len(parts) < 4 or parts[1] != "robots" or parts[2] not in robots:
            continue
        t = target.split(".")
        if len(t) > 2 and t[1] == "robots" and t[2] in robots and t[2] != parts[2]:
            bad.append(f"{file}:{line}: robots.{parts[2]} -> {target}")
    return bad


def test_no_robot_package_imports_another() -> None:
    """robots/<robot>/ imports its own package, the shared core (robots/legged, robots/base) and lower rooms only."""
    robots = robot_packages()
    assert {"nxt", "hexapod", "seastar"} <= robots
    assert cross_robot_imports(imports(), robots) == []


def test_the_robot_check_catches_a_cross_import() -> None:
    robots = {"hexapod", "seastar"}
    edge = ("legbots_cli/robots/seastar/robot.py", 3, "robots", "legbots_cli.robots.hexapod.metrics")
    assert cross_robot_imports([edge], robots) != []
    ok = ("legbots_cli/robots/seastar/robot.py", 3, "robots", "legbots_cli.robots.legged.support")
    assert cross_robot_imports([ok], robots) == []


def test_robots_import_no_physics() -> None:
    """Importing the robots package, or a reporter that reads robot geometry, leaves pybullet unloaded."""
    code = (
        "import sys\nimport legbots_cli.robots, legbots_cli.robots.base, legbots_cli.robots.legged.geometry\n"
        "import legbots_cli.report.hexapod\nprint('pybullet' in sys.modules)"
    )
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert r.stdout.strip() == "False", r.stderr


RAW_CLIENT = re.compile(r"\.p\.|\bworld\.p\b|\bself\.p\b|\.client\.")


def test_pybullet_only_behind_the_world_wrapper() -> None:
    """Bodies are loaded, stepped, saved and restored through sim/world.py's typed methods only."""
    bad = []
    for f in sorted(PKG.rglob("*.py")):
        if f == PKG / "sim" / "world.py":
            continue
        text = f.read_text(encoding="utf-8")
        for i, line in enumerate(text.splitlines(), 1):
            code = line.split("#", 1)[0]
            if RAW_CLIENT.search(code) or re.search(r"^\s*(import pybullet|from pybullet)", code):
                bad.append(f"{f.relative_to(PKG.parent)}:{i}: {line.strip()}")
    allowed = {"legbots_cli/sim/__init__.py"}  # imports pybullet once, quietly
    assert [b for b in bad if b.split(":")[0] not in allowed] == []


@pytest.mark.parametrize("name", sorted(p.stem for p in (PKG.parent / "experiments").glob("*.yaml")))
def test_config_validates_without_physics(name: str) -> None:
    """Validating an experiment file imports the task's Params only: pybullet stays unloaded."""
    code = (
        "import sys\nfrom legbots_cli.config.experiment import load_experiment\n"
        f"load_experiment({name!r})\nprint('pybullet' in sys.modules)"
    )
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert r.stdout.strip() == "False", r.stderr


def test_no_code_in_the_data_folders() -> None:
    """experiments/, arenas/ and robots/ ship as data (setup.py): a Python file there would import the package from
    outside its layers, unseen by the checks above (the sea-star power script lived there until issue 35)."""
    root = PKG.parent
    scripts = [p.relative_to(root).as_posix() for d in DATA_FOLDERS for p in (root / d).rglob("*.py")]
    assert scripts == [], f"code in a data folder (move it into legbots_cli/): {scripts}"


MAX_PARAMETERS: int = 7  # values a function of commands/ or execution/ takes; more travel as one object (issue 35)


def _commands_of_main() -> set[str]:
    """The typer command functions (`app.command(...)(module.function)` in main.py): one parameter per option."""
    text = (PKG / "main.py").read_text(encoding="utf-8")
    return {f"commands/{m}.py:{f}" for m, f in re.findall(r"app\.command\([^)]*\)\((\w+)\.(\w+)\)", text)}


def test_no_function_of_commands_or_execution_takes_more_than_seven_parameters() -> None:
    """Invocation and Execution carry a run's values from the command down (runner.execute); only the typer
    command functions themselves, one parameter per option, take more."""
    exempt = _commands_of_main()
    assert "commands/run.py:run" in exempt
    wide = []
    for room in ("commands", "execution"):
        for f in sorted((PKG / room).glob("*.py")):
            for node in ast.walk(ast.parse(f.read_text(encoding="utf-8"))):
                if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef):
                    a = node.args
                    names = [x.arg for x in (*a.posonlyargs, *a.args, *a.kwonlyargs)]
                    n = len(names) + (a.vararg is not None) + (a.kwarg is not None) - (names[:1] in (["self"], ["cls"]))
                    where = f"{room}/{f.name}:{node.name}"
                    if n > MAX_PARAMETERS and where not in exempt:
                        wide.append(f"{where} ({n})")
    assert wide == []
