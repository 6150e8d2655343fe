"""`legbots list`: the experiments, arenas, robots, tasks and benchmarks this checkout knows."""

from __future__ import annotations

import re
from pathlib import Path

import typer
from rich.table import Table

from legbots_cli import console
from legbots_cli.commands.common import guarded
from legbots_cli.config.errors import ConfigError
from legbots_cli.config.paths import data_dir
from legbots_cli.config.yamlio import load_yaml
from legbots_cli.registry import benches, tasks

KINDS = ("experiments", "arenas", "robots", "tasks", "benchmarks")


def _first_line(path) -> str:
    try:
        d = load_yaml(path).data  # the strict reader: a hostile file in the folder cannot hang `list`
        return str(d.get("title") or d.get("description") or "").splitlines()[0] if isinstance(d, dict) else ""
    except (ConfigError, IndexError):
        return ""


MAX_TEXT: int = 4096  # bytes of a README or URDF read for a robot's description


def robot_text(folder: Path) -> str:
    """What a robot is: its README's title and first sentence, else its URDF's first comment line."""
    readme = folder / "README.md"
    if readme.is_file():
        with readme.open(encoding="utf-8", errors="replace") as fh:
            text = fh.read(MAX_TEXT)
        paras = [p.strip() for p in text.split("\n\n") if p.strip()]
        title = paras[0].lstrip("# ").strip() if paras else folder.name
        first = " ".join(paras[1].split()).split(". ")[0].split("; ")[0].split(": ")[0] if len(paras) > 1 else ""
        return f"{title}: {first}" if first else title
    for urdf in sorted(folder.glob("*.urdf")):
        with urdf.open(encoding="utf-8", errors="replace") as fh:
            m = re.search(r"<!--\s*(.*?)\s*(?:\n|-->)", fh.read(MAX_TEXT))
        if m:
            return m.group(1).rstrip(":,").removesuffix(", plausible geometry")
    return ""


@guarded
def list_(what: str = typer.Argument("all", help="experiments, arenas, robots, tasks, benchmarks or all.")) -> None:
    """List experiments, arenas, robots, and the registry's tasks and benchmarks."""
    kinds = list(KINDS) if what == "all" else [what]
    for kind in kinds:
        if kind not in KINDS:
            raise ConfigError(f"unknown kind {kind!r}; use {', '.join(KINDS)} or all", field="WHAT")
        table = Table(title=kind, show_header=True)
        table.add_column("name")
        table.add_column("description")
        if kind == "tasks":
            for name, t in sorted(tasks().items()):
                table.add_row(name, f"{t.module} (report: {t.reporter or 'generic'})")
            console.out.print(table)
            continue
        if kind == "benchmarks":
            for name, b in benches().items():
                table.add_row(name, b.target + (" (quick)" if b.quick else ""))
            console.out.print(table)
            continue
        folder = data_dir(kind)
        if kind == "robots":
            for d in sorted(p for p in folder.iterdir() if p.is_dir()) if folder.is_dir() else []:
                table.add_row(d.name, robot_text(d))
        else:
            for f in sorted(folder.glob("*.yaml")) if folder.is_dir() else []:
                table.add_row(f.stem, _first_line(f))
        console.out.print(table)
