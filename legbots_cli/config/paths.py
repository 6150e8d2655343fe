"""Where the project's data folders are: experiments/, arenas/, robots/ beside the package, or under LEGBOTS_HOME."""

from __future__ import annotations

import os
from pathlib import Path

PACKAGED_DATA: Path = Path(__file__).resolve().parents[1] / "_data"  # where a wheel installs the data folders


def project_root() -> Path:
    """The folder holding experiments/, arenas/ and robots/ (LEGBOTS_HOME, else the checkout, else the cwd)."""
    env = os.environ.get("LEGBOTS_HOME")
    if env:
        return Path(env)
    checkout = Path(__file__).resolve().parents[2]
    if (checkout / "experiments").is_dir():  # an editable install or a source checkout
        return checkout
    return Path.cwd()  # a non-editable install (its data: PACKAGED_DATA)


def data_dir(name: str) -> Path:
    """A data folder of the project: 'experiments', 'arenas' or 'robots'.

    Lookup rule: $LEGBOTS_HOME/<name> if LEGBOTS_HOME is set; else <checkout>/<name> when the package runs from
    a source checkout (editable install); else ./<name> if the working folder has one (an installed package run
    inside a checkout uses its files); else the copy a wheel or `pip install .` ships in legbots_cli/_data/<name>
    (setup.py maps the top-level folders there).
    """
    root = project_root()
    if os.environ.get("LEGBOTS_HOME") or (root / name).is_dir() or not (PACKAGED_DATA / name).is_dir():
        return root / name
    return PACKAGED_DATA / name
