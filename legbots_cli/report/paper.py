"""Paper values and citations for reporters: report/paper/<topic>.yaml and report/paper/sources.yaml."""

from __future__ import annotations

import re
from functools import lru_cache
from pathlib import Path
from typing import Any

import yaml

PAPER_DIR: Path = Path(__file__).resolve().parent / "paper"
SEED_RE = re.compile(r"\b(\d{3}_[0-9a-f]{16})\.txt\b")


def paper_values(topic: str) -> dict[str, Any]:
    """The paper's values with provenance (legbots_cli/report/paper/<topic>.yaml)."""
    return yaml.safe_load((PAPER_DIR / f"{topic}.yaml").read_text(encoding="utf-8"))


@lru_cache(maxsize=1)
def sources() -> dict[str, dict[str, Any]]:
    """Seed file name -> authors, title, venue and year."""
    return yaml.safe_load((PAPER_DIR / "sources.yaml").read_text(encoding="utf-8"))


def citation(seed_file: str) -> str:
    """'Authors, "Title", venue, year (text: seed file)'; the bare file name if it is not a known paper."""
    s = sources().get(seed_file)
    if s is None:
        return seed_file
    return f'{s["authors"]}, "{s["title"]}", {s["venue"]}, {s["year"]} (text: seed `{seed_file}`)'


def cited(text: str) -> list[str]:
    """The seed files a piece of text names, in order of first mention."""
    seen: list[str] = []
    for m in SEED_RE.finditer(text):
        name = m.group(0)
        if name not in seen:
            seen.append(name)
    return seen


def references_md(*texts: str) -> str:
    """A '## References' section for every seed file the texts name ('' if none)."""
    names = [n for n in cited("\n".join(texts)) if n in sources()]
    if not names:
        return ""
    return "## References\n\n" + "\n".join(f"- {citation(n)}" for n in names) + "\n"
