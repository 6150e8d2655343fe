"""legbots: reproduce robot behaviour-coordination and learning papers in PyBullet."""

from __future__ import annotations

from importlib import import_module
from typing import Any

__version__ = "0.1.0"

# The notebook API, loaded on first use (PEP 562) so that `import legbots_cli` stays free of pandas and the CLI
# starts fast: name -> module that defines it (docs/notebook.md).
NOTEBOOK_API = {
    "load_run": "legbots_cli.results.run",
    "RunData": "legbots_cli.results.run",
    "reached_times": "legbots_cli.results.censored",
    "median_reached": "legbots_cli.results.censored",
}
__all__ = ["__version__", *NOTEBOOK_API]


def __getattr__(name: str) -> Any:
    if name in NOTEBOOK_API:
        return getattr(import_module(NOTEBOOK_API[name]), name)
    raise AttributeError(f"module 'legbots_cli' has no attribute {name!r}")
