"""Where the project's data folders are: experiments/, arenas/, robots/ beside the package, or under LEGBOTS_HOME."""

from __future__ import annotations

import os
from pathlib import Path


def project_root() -> Path:
    """The folder holding experiments/, arenas/ and robots/ (LEGBOTS_HOME, else the checkout)."""
    env = os.environ.get("LEGBOTS_HOME")
    if env:
        return Path(env)
    return Path(__file__).resolve().parents[2]


def data_dir(name: str) -> Path:
    """A data folder of the project: 'experiments', 'arenas' or 'robots'."""
    return project_root() / name
