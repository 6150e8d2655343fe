"""Help-text style of every command: flags show no type, values show a short metavar instead of `<list[str]>`."""

from __future__ import annotations

from typing import Any

from typer.core import TyperCommand, TyperGroup

METAVARS: dict[str, str] = {  # option name -> what its value looks like
    "sets": "KEY=VALUE",
    "out": "DIR",
    "runs": "DIR",
    "resume": "RUN_DIR",
    "unit": "ID",
    "seed": "N",
    "replicates": "N",
    "workers": "N",
    "episode": "N",
    "fps": "N",
    "profile": "paper|quick",
}
TYPE_WORDS: dict[str, str] = {
    "int": "N",
    "int range": "N",
    "float": "X",
    "float range": "X",
    "str": "TEXT",
    "path": "PATH",
    "file": "FILE",
    "directory": "DIR",
}


def _label(param: Any, shown: str) -> str | None:
    """The metavar shown after an option or argument in --help (None: nothing, for on/off flags)."""
    if getattr(param, "is_flag", False) or getattr(param, "count", False) or shown in ("<bool>", "<bool>..."):
        return None
    if param.name in METAVARS:
        return METAVARS[param.name]
    inner = shown.strip("<>.")
    many = inner.startswith("list[") or shown.endswith("...")
    inner = inner.removeprefix("list[").removesuffix("]")
    word = TYPE_WORDS.get(inner, inner.upper() if "|" in inner else "TEXT")
    return word + ("..." if many else "")


def tidy(params: list[Any]) -> None:
    """Replace Typer's `<type>` labels of these parameters by short metavars (Typer >= 0.20 shows the types)."""
    for p in params:
        explicit = getattr(p, "metavar", None) and getattr(p, "param_type_name", "") == "option"
        if not hasattr(p, "display_type_rich") or explicit or getattr(p, "_legbots_tidy", False):
            continue  # an older Typer (plain click help), an option's own metavar, or done already

        def label(ctx: Any, _p: Any = p, _orig: Any = p.display_type_rich) -> str | None:
            return _label(_p, str(_orig(ctx)))

        p.display_type_rich = label  # an instance attribute shadows the method
        p._legbots_tidy = True


class Command(TyperCommand):
    """A Typer command whose help shows short metavars, and whose line in the command list is its whole first
    sentence (wrapped by the help formatter, never cut off with '...')."""

    def get_short_help_str(self, limit: int = 45) -> str:
        if self.short_help:
            return self.short_help
        text = " ".join((self.help or "").split("\n\n")[0].split())
        return text.split(". ")[0].rstrip(".")

    def get_params(self, ctx: Any) -> list[Any]:
        params = super().get_params(ctx)
        tidy(params)  # includes --help, which click adds here
        return params


class Group(TyperGroup):
    """The root group, with the same help style."""

    def get_params(self, ctx: Any) -> list[Any]:
        params = super().get_params(ctx)
        tidy(params)
        return params
