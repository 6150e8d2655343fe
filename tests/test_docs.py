"""The documents stay true: the entry points, rooms, modules and names ARCHITECTURE.md gives exist, and no document
(the top-level ones, docs/, the pre-registrations, the tests' READMEs) cites a file the repository lacks."""

from __future__ import annotations

import re
import tomllib
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
ARCH = (ROOT / "ARCHITECTURE.md").read_text(encoding="utf-8")
CONTRIB = (ROOT / "CONTRIBUTING.md").read_text(encoding="utf-8")
PKG = ROOT / "legbots_cli"

PATH = re.compile(r"`(/?[\w.<>-]+/[\w./<>*-]*)`")  # a backticked token with a folder in it
SUFFIX = re.compile(r"\.(py|md|yaml|json|toml|csv|urdf|parquet)$")  # ... naming a file
GENERATED = ("legbots_cli/_data/", "reports/quick/", "reports/local/")  # made by an install or a run, not checked in
DOC_GLOBS = ("*.md", "docs/**/*.md", "experiments/**/*.md", "tests/**/*.md")  # reports/ are generated, not written
DOCS = {p.relative_to(ROOT).as_posix(): p.read_text(encoding="utf-8") for g in DOC_GLOBS for p in sorted(ROOT.glob(g))}
OUTSIDE = {"DESIGN.md": "kept outside this repository"}  # files cited but not in the repository: what the citer says


def _entry_points() -> dict[str, str]:
    """The `legbots.plugins` entry points of pyproject.toml."""
    meta = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))
    return dict(meta["project"]["entry-points"]["legbots.plugins"])


def test_architecture_lists_every_plugin_entry_point_and_no_other() -> None:
    """The registry section's entry-point block is pyproject's, name for name."""
    block = ARCH.split('[project.entry-points."legbots.plugins"]', 1)[1].split("\n\n", 1)[0]
    listed = dict(re.findall(r"^\s+(\w+) = \"([\w.:]+)\"", block, flags=re.M))
    assert listed == _entry_points()


def _rooms() -> list[str]:
    """Every module or package named in the first column of ARCHITECTURE.md's rooms table."""
    table = ARCH.split("## Rooms, top to bottom", 1)[1].split("\n\n## ", 1)[0]
    rows = [line for line in table.splitlines() if line.startswith("| `")]
    return [name.strip("/") for row in rows for name in re.findall(r"`([\w/]+)`", row.split("|")[1])]


@pytest.mark.parametrize("room", _rooms())
def test_every_room_in_architecture_exists(room: str) -> None:
    """A room of the table is a package or a module of legbots_cli."""
    assert (PKG / room).is_dir() or (PKG / f"{room}.py").is_file(), room


def test_the_rooms_table_is_the_layer_test() -> None:
    """The rooms table and tests/test_architecture.py's LAYERS name the same rooms."""
    from tests.test_architecture import LAYERS

    layered = {room for line in LAYERS for room in line} - {"legbots_cli"}  # the package itself: no row
    assert set(_rooms()) == layered


def _rooted(path: str) -> bool:
    """The path starts at a folder of the checkout or of the package (not at one named by the sentence)."""
    head = path.split("/", 1)[0]
    return (ROOT / head).is_dir() or (PKG / head).is_dir()


def _cited(text: str) -> list[str]:
    """The file and folder paths a document cites in backticks (`<name>` placeholders kept)."""
    found = {m.group(1) for m in PATH.finditer(text)}
    return sorted(p for p in found if p.startswith("/") or (_rooted(p) and (p.endswith("/") or SUFFIX.search(p))))


CITED = [(d, p) for d, t in DOCS.items() for p in _cited(t)]


@pytest.mark.parametrize(("doc", "path"), CITED)
def test_every_file_a_doc_cites_exists(doc: str, path: str) -> None:
    """A path cited in the docs exists in the checkout (`<name>` parts match anything); none is machine-absolute."""
    assert not path.startswith("/"), f"{doc} cites {path}, a path outside the checkout"
    if path.startswith(GENERATED):
        return
    pattern = re.sub(r"<[^>]+>", "*", path).rstrip("/")
    assert list(ROOT.glob(pattern)) or list(PKG.glob(pattern)), f"{doc} cites {path}"


def test_the_docs_cite_files() -> None:
    """The path check has something to check (a changed pattern that matches nothing would pass vacuously)."""
    assert len(CITED) > 20


def test_the_docs_are_found() -> None:
    assert {"ARCHITECTURE.md", "CONTRIBUTING.md", "README.md", "RELIABILITY.md"} <= set(DOCS)


@pytest.mark.parametrize("doc", sorted(DOCS))
def test_no_document_cites_a_markdown_file_the_repository_lacks(doc: str) -> None:
    """A document named in prose (`DESIGN.md`, `RELIABILITY.md`) is in the checkout, or it is a known outside file
    and the citing document says it is outside (so no reader looks for it here)."""
    present = {p.name for p in ROOT.rglob("*.md") if ".git" not in p.parts}
    for name in sorted(set(re.findall(r"(?<![\w/.-])([\w-]+\.md)\b", DOCS[doc]))):
        if name in present:
            continue
        assert name in OUTSIDE, f"{doc} cites {name}, which the repository lacks"
        assert OUTSIDE[name] in DOCS[doc], f"{doc} cites {name} without saying it is {OUTSIDE[name]}"


def _defined(name: str, source: str, modules: set[str]) -> bool:
    """`name` (or a dotted name's parts) is a module or package of legbots_cli, or the package defines it (a def,
    class, assignment, attribute, keyword or a string such as an environment variable's name)."""
    parts = name.split(".")
    if parts[0] in modules or parts[-1] in modules:
        return True
    last = re.escape(parts[-1])
    return bool(
        re.search(
            rf"^\s*(async\s+)?(def|class)\s+{last}\b|^\s*(self\.)?{last}\s*[:=]|\b{last}=|[\"']{last}[\"']",
            source,
            re.M,
        )
    )


def test_every_module_and_name_of_the_rooms_table_exists() -> None:
    """Each backticked name in a room's description (`runner`, `plan_workers`, `REPORTERS`...) is a module of the
    package or a name it defines: a renamed or removed module leaves no stale line behind."""
    table = ARCH.split("## Rooms, top to bottom", 1)[1].split("\n\n## ", 1)[0]
    rows = [line for line in table.splitlines() if line.startswith("| `")]
    files = list(PKG.rglob("*.py"))
    modules = {p.stem for p in files} | {p.name for p in PKG.rglob("*") if p.is_dir()}
    source = "\n".join(p.read_text(encoding="utf-8") for p in files)
    names = [n for row in rows for n in re.findall(r"`([A-Za-z_][\w.]*)`", row.split("|")[2])]
    assert len(names) > 50
    missing = [n for n in names if not _defined(n, source, modules)]
    assert missing == [], f"ARCHITECTURE.md names what the package lacks: {missing}"


def test_the_name_check_catches_a_stale_name() -> None:
    files = list(PKG.rglob("*.py"))
    modules = {p.stem for p in files}
    source = "\n".join(p.read_text(encoding="utf-8") for p in files)
    assert not _defined("REPORTERS", source, modules) and _defined("plan_workers", source, modules)
