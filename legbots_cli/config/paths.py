"""Where the project's data folders are: experiments/, arenas/, robots/ beside the package, or under LEGBOTS_HOME."""

from __future__ import annotations

import os
from pathlib import Path


def project_root() -> Path:
    """The folder holding experiments/, arenas/ and robots/ (LEGBOTS_HOME, else the checkout, else the cwd)."""
    env = os.environ.get("LEGBOTS_HOME")
    if env:
        return Path(env)
    checkout = Path(__file__).resolve().parents[2]
    if (checkout / "experiments").is_dir():  # an editable install or a source checkout
        return checkout
    return Path.cwd()  # a non-editable install: run from the checkout (or set LEGBOTS_HOME)


def data_dir(name: str) -> Path:
    """A data folder of the project: 'experiments', 'arenas' or 'robots'."""
    return project_root() / name
