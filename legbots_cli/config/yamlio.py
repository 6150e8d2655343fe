"""Safe YAML loading that remembers the line of every key, so errors can name file:line and field."""

from __future__ import annotations

from pathlib import Path
from typing import Any, TypeVar

import yaml
from pydantic import BaseModel, ValidationError

from legbots_cli.config import strict_yaml
from legbots_cli.config.errors import ConfigError, raise_all

M = TypeVar("M", bound=BaseModel)


class Located:
    """A loaded YAML document plus the 1-based line of each key path (tuple of keys / indices)."""

    def __init__(self, path: Path, data: Any, lines: dict[tuple, int]):
        self.path = path
        self.data = data
        self.lines = lines

    def line_of(self, loc: tuple) -> int | None:
        """Line of the deepest known prefix of `loc` (a pydantic error location or key path)."""
        loc = tuple(loc)
        while loc:
            if loc in self.lines:
                return self.lines[loc]
            loc = loc[:-1]
        return self.lines.get((), 1)


def _walk(node: yaml.Node, path: tuple, lines: dict[tuple, int]) -> None:
    lines.setdefault(path, node.start_mark.line + 1)
    if isinstance(node, yaml.MappingNode):
        for k, v in node.value:
            key = k.value
            lines[path + (key,)] = k.start_mark.line + 1
            _walk(v, path + (key,), lines)
    elif isinstance(node, yaml.SequenceNode):
        for i, v in enumerate(node.value):
            lines[path + (i,)] = v.start_mark.line + 1
            _walk(v, path + (i,), lines)


def load_yaml(path: str | Path) -> Located:
    """Load a YAML file strictly (strict_yaml); a missing file or a syntax error raises ConfigError with its line."""
    path = Path(path)
    if not path.is_file():
        raise ConfigError("a folder, not a file" if path.is_dir() else "no such file", file=str(path))
    node, data = strict_yaml.parse(path, strict_yaml.read_text(path))
    lines: dict[tuple, int] = {}
    if node is not None:
        _walk(node, (), lines)
    return Located(path, data if data is not None else {}, lines)


def validation_errors(
    err: ValidationError, doc: Located, prefix: tuple = (), known: list[str] | None = None
) -> list[ConfigError]:
    """Every pydantic error as a ConfigError naming file:line and the dotted field; an unknown top-level field gets
    the nearest of `known` as a did-you-mean."""
    import difflib

    found: list[ConfigError] = []
    for one in err.errors():
        loc = prefix + tuple(one["loc"])
        field = ".".join(str(x) for x in loc) or None
        msg = one["msg"].removeprefix("Value error, ")
        if one["type"] == "extra_forbidden":
            msg = "unknown field"
            near = difflib.get_close_matches(str(loc[-1]), known, n=1, cutoff=0.6) if known and len(loc) == 1 else []
            if near:
                msg += f"; did you mean {near[0]!r}?"
        elif "input" in one and one["type"] not in ("missing",):
            msg = f"{msg} (got {one['input']!r})"
        found.append(ConfigError(msg, file=str(doc.path), line=doc.line_of(loc), field=field))
    return found


def raise_validation(err: ValidationError, doc: Located, prefix: tuple = ()) -> None:
    """Raise every pydantic error as ConfigError (several: ConfigErrors, one line each)."""
    try:
        raise_all(validation_errors(err, doc, prefix))
    except ConfigError as e:
        raise e from None


def load_model(path: str | Path, model: type[M], context: dict | None = None) -> M:
    """Load a YAML file and validate it against a pydantic model; errors become ConfigError."""
    doc = load_yaml(path)
    try:
        return model.model_validate(doc.data, context=context)
    except ValidationError as e:
        raise_validation(e, doc)
        raise  # unreachable
