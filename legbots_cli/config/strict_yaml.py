"""The strict YAML reader behind every input file: size cap, UTF-8 only, no aliases, bounded nesting, no duplicate keys.

What it refuses, each with a one-line ConfigError naming the file (and line): a file over MAX_YAML_BYTES (checked
before it is read), bytes that are not UTF-8 text (binary, Latin-1, UTF-16), anchors and aliases (`&a` / `*a`: they
are what recursive documents and billion-laughs bombs are made of, and experiment files do not need them), nesting
deeper than MAX_DEPTH, and a key repeated in one mapping (YAML says keys are unique; PyYAML silently keeps the last).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import yaml
from yaml.events import AliasEvent, MappingStartEvent, ScalarEvent, SequenceStartEvent
from yaml.nodes import MappingNode, Node, ScalarNode, SequenceNode

from legbots_cli.config.errors import ConfigError

MAX_YAML_BYTES = 1_000_000  # bytes; the largest shipped file is a few kB
MAX_DEPTH = 50  # nested mappings / sequences


class _Refused(Exception):
    """A structural refusal found while composing (turned into ConfigError with the file name)."""

    def __init__(self, message: str, line: int | None) -> None:
        super().__init__(message)
        self.message = message
        self.line = line


class _BoundedLoader(yaml.SafeLoader):
    """SafeLoader that refuses anchors, aliases and deep nesting while it composes (before anything is built)."""

    depth = 0

    def compose_node(self, parent: Node | None, index: Any) -> Node | None:
        event = self.peek_event()
        line = event.start_mark.line + 1 if event.start_mark else None
        if isinstance(event, AliasEvent):
            raise _Refused("aliases (*name) are not supported in legbots files; write the value out", line)
        if isinstance(event, (ScalarEvent, MappingStartEvent, SequenceStartEvent)) and event.anchor is not None:
            raise _Refused("anchors (&name) are not supported in legbots files; write the value out", line)
        nested = isinstance(event, (MappingStartEvent, SequenceStartEvent))
        if nested:
            self.depth += 1
            if self.depth > MAX_DEPTH:
                raise _Refused(f"nested more than {MAX_DEPTH} levels deep", line)
        try:
            return super().compose_node(parent, index)
        finally:
            if nested:
                self.depth -= 1


def _check_unique_keys(node: Node | None) -> None:
    """Refuse a mapping that repeats a key (PyYAML would keep the last one silently)."""
    if isinstance(node, MappingNode):
        seen: dict[tuple[str, str], int] = {}
        for k, v in node.value:
            if not isinstance(k, ScalarNode):
                raise _Refused("a key must be a plain value, not a list or a mapping", k.start_mark.line + 1)
            key = (k.tag, k.value)
            if key in seen:
                shown = k.value if len(k.value) <= 40 else k.value[:37] + "..."
                raise _Refused(f"duplicate key {shown!r} (first on line {seen[key]})", k.start_mark.line + 1)
            seen[key] = k.start_mark.line + 1
            _check_unique_keys(v)
    elif isinstance(node, SequenceNode):
        for v in node.value:
            _check_unique_keys(v)


def read_text(path: Path, max_bytes: int = MAX_YAML_BYTES) -> str:
    """The file as text, refused (ConfigError) if too large or not UTF-8 text; the size is checked before reading."""
    try:
        size = path.stat().st_size
        if size > max_bytes:
            raise ConfigError(f"file is {size} bytes, over the {max_bytes}-byte limit for input files", file=str(path))
        with path.open("rb") as f:
            raw = f.read(max_bytes + 1)
    except OSError as e:
        raise ConfigError(f"cannot read: {e.strerror}", file=str(path)) from None
    if len(raw) > max_bytes:  # grew while we looked, or not a regular file
        raise ConfigError(f"file is over the {max_bytes}-byte limit for input files", file=str(path))
    if raw.startswith((b"\xff\xfe", b"\xfe\xff")):
        raise ConfigError("file is UTF-16; save it as UTF-8", file=str(path))
    if b"\x00" in raw:
        raise ConfigError("not a text file (it holds NUL bytes)", file=str(path))
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as e:
        line = raw[: e.start].count(b"\n") + 1
        raise ConfigError(
            f"not UTF-8 text (byte 0x{raw[e.start]:02x}); save it as UTF-8", file=str(path), line=line
        ) from None
    return text.removeprefix("\ufeff")


def parse(path: Path, text: str) -> tuple[Node | None, Any]:
    """Compose and construct one YAML document with the bounds above; syntax errors name a line of the file."""
    n_lines = max(1, text.count("\n") + (0 if text.endswith("\n") else 1))
    loader = _BoundedLoader(text)
    try:
        node = loader.get_single_node()
        _check_unique_keys(node)
        data = loader.construct_document(node) if node is not None else None
    except _Refused as e:
        raise ConfigError(e.message, file=str(path), line=min(e.line or 1, n_lines)) from None
    except yaml.MarkedYAMLError as e:
        mark = e.problem_mark or e.context_mark
        problem = str(e.problem or "")
        if e.context_mark is not None and ("stream end" in problem or "end of stream" in problem):
            mark = e.context_mark  # unclosed quote or bracket: point at where it opened
        line = min(mark.line + 1, n_lines) if mark else None
        what = problem + (f" ({e.context})" if e.context else "")
        raise ConfigError(f"malformed YAML: {what}", file=str(path), line=line) from None
    except yaml.YAMLError as e:
        raise ConfigError(f"malformed YAML: {type(e).__name__}", file=str(path)) from None
    except RecursionError:  # pragma: no cover - MAX_DEPTH is far below the interpreter's limit
        raise ConfigError(f"nested more than {MAX_DEPTH} levels deep", file=str(path)) from None
    finally:
        loader.dispose()
    return node, data


def parse_value(text: str) -> Any:
    """One YAML value from the command line (`--set key=VALUE`) with the same bounds (ValueError if refused);
    text that is not valid YAML is taken as the plain string."""
    if len(text) > MAX_YAML_BYTES:
        raise ValueError("value too long")
    loader = _BoundedLoader(text)
    try:
        node = loader.get_single_node()
        _check_unique_keys(node)
        return loader.construct_document(node) if node is not None else None
    except _Refused as e:
        raise ValueError(e.message) from None
    except yaml.YAMLError:
        return text
    finally:
        loader.dispose()
