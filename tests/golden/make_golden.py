"""Regenerate a golden result set: `python tests/golden/make_golden.py NAME [NAME ...]` (review the diff before
committing, and say why in the commit: tests/golden/README.md)."""

from __future__ import annotations

import shutil
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parents[1]))

from legbots_cli.execution.runner import run_experiment  # noqa: E402

KEEP = ("manifest.json", "config.yaml", "experiment.yaml")


def make(name: str) -> Path:
    """Run tests/golden/NAME/experiment.yaml and store its tables (not steps) under NAME/expected/."""
    case = HERE / name
    with tempfile.TemporaryDirectory() as tmp:
        out = run_experiment(case / "experiment.yaml", Path(tmp), workers=2)
        if out.status != "complete":
            raise SystemExit(f"golden run {name} ended {out.status}")
        dest = case / "expected"
        if dest.exists():
            shutil.rmtree(dest)
        dest.mkdir()
        for f in out.path.iterdir():
            if f.name in KEEP or (f.suffix == ".parquet" and f.stem != "steps"):
                shutil.copy2(f, dest / f.name)
    return dest


if __name__ == "__main__":
    for n in sys.argv[1:]:
        print(make(n))
