"""Path confinement: the one function through which a name (from a file, a manifest, the CLI) becomes a path."""

from __future__ import annotations

import re
from pathlib import Path, PurePosixPath, PureWindowsPath

from legbots_cli.config.errors import ConfigError

NAME_PATTERN = r"^[A-Za-z0-9][A-Za-z0-9_.\-]*$"  # what a run id, an experiment, arena or robot name may look like
_NAME = re.compile(NAME_PATTERN)
MAX_NAME_CHARS = 128


def is_safe_name(name: object) -> bool:
    """True if `name` is one plain path component: letters, digits, `_ . -`, not starting with a dot, no `..`."""
    return (
        isinstance(name, str) and 0 < len(name) <= MAX_NAME_CHARS and _NAME.match(name) is not None and ".." not in name
    )


def confined(base: Path, name: str, *, field: str | None = None, what: str = "name") -> Path:
    """`base / name`, refused (ConfigError) unless it stays inside `base`.

    Refused: an empty name, an absolute path, a drive, a `..` component, a NUL byte, and any name whose resolved
    path (symlinks followed) leaves the resolved `base`. `name` may hold several components (`a/b.yaml`). The
    message never echoes more than the name itself."""
    if not isinstance(name, str) or not name or "\x00" in name or len(name) > 1024:
        raise ConfigError(f"{what} must be a non-empty plain name", field=field)
    shown = name if len(name) <= 80 else name[:77] + "..."
    for flavour in (PurePosixPath(name), PureWindowsPath(name)):
        if flavour.is_absolute() or flavour.drive or flavour.root:
            raise ConfigError(f"{what} {shown!r} must be a relative name, not an absolute path", field=field)
        if ".." in flavour.parts:
            raise ConfigError(f"{what} {shown!r} must not contain '..'", field=field)
    root = base.resolve()
    target = (base / name).resolve()
    if target != root and root not in target.parents:
        raise ConfigError(f"{what} {shown!r} leads outside {base} (a symbolic link?)", field=field)
    return base / name
