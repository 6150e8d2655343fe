"""Build reports/<experiment>/index.md from run directories, and the reports/README.md index."""

from __future__ import annotations

import importlib
import shutil
from pathlib import Path

import pandas as pd

from legbots_cli.config.confine import confined
from legbots_cli.registry import reporter_module
from legbots_cli.report.base import Section
from legbots_cli.report.generic import build as generic_build
from legbots_cli.results.atomic import write_text
from legbots_cli.results.run import RunData


def _findings_md(section: Section) -> str:
    if not section.findings:
        return ""
    rows = ["| paper finding | source | reproduced? | evidence |", "|---|---|---|---|"]
    for f in section.findings:
        verdict = {True: "**held**", False: "**not reproduced**", None: "not testable here"}[f.held]
        rows.append(f"| {f.claim} | {f.source} | {verdict} | {f.evidence} |")
    return "## Paper findings\n\n" + "\n".join(rows) + "\n"


def _provenance_md(run: RunData) -> str:
    m = run.manifest
    v = m.get("versions", {})
    versions = ", ".join(f"{k} {v[k]}" for k in ("legbots", "pybullet", "numpy", "pandas", "scikit-fuzzy") if k in v)
    dirty = " (uncommitted changes)" if m.get("git_dirty") else ""
    return (
        f"- run: `runs/{m['experiment']}/{m['run_id']}` ({m['n_units']} units, profile `{m.get('profile')}`)\n"
        f"- root seed: {m['root_seed']}; replicates per condition: {m.get('replicates')}\n"
        f"- commit: `{str(m.get('git_commit') or 'unknown')[:12]}`{dirty}\n"
        f"- versions: {versions}\n"
        f"- resolved configuration: `config.yaml` in the run directory\n"
    )


def build_one(run: RunData, out_root: Path) -> Path:
    """Write reports/<experiment>/ for one run (built in a temp folder, then swapped in)."""
    exp = run.experiment  # a plain name (results/manifest.py), and confined to out_root here as well
    final = confined(out_root, exp, field="experiment", what="experiment")
    tmp = confined(out_root, f".tmp-{exp}", field="experiment", what="experiment")
    if tmp.exists():
        shutil.rmtree(tmp)
    tmp.mkdir(parents=True)
    try:
        task = run.config["task"]
        mod_name = reporter_module(task)
        builder = generic_build
        if mod_name:
            try:
                builder = importlib.import_module(mod_name).build
            except ModuleNotFoundError as e:
                if e.name != mod_name:
                    raise
        section = builder(run, tmp)
        title = run.config.get("title") or exp
        parts = [
            f"# {title}\n",
            f"Source: {run.config.get('source') or 'n/a'}\n",
            "## Provenance\n",
            _provenance_md(run),
            section.markdown.rstrip() + "\n",
            _findings_md(section),
        ]
        if section.assumptions:
            parts.append(
                "## Assumptions (values the paper does not give)\n\n"
                + "\n".join(f"- {a}" for a in section.assumptions)
                + "\n"
            )
        write_text(tmp / "index.md", "\n".join(p for p in parts if p))
        write_text(tmp / "SUMMARY.txt", section.title + "\n")
        if final.exists():
            shutil.rmtree(final)
        tmp.rename(final)
    finally:
        if tmp.exists():
            shutil.rmtree(tmp, ignore_errors=True)
    return final / "index.md"


def write_index(out_root: Path) -> Path:
    """reports/README.md: one line per experiment report and per benchmark table."""
    lines = [
        "# legbots reports\n",
        "Built by `legbots report` from run directories under `runs/`; every figure "
        "names its run (experiment/run-id, root seed, commit) in its report.\n",
        "## Experiments\n",
    ]
    for d in sorted(p for p in out_root.iterdir() if p.is_dir() and (p / "index.md").is_file()):
        summary = (d / "SUMMARY.txt").read_text().strip() if (d / "SUMMARY.txt").is_file() else ""
        lines.append(f"- [{d.name}]({d.name}/index.md) — {summary}")
    lines.append(
        "\n## Watching a unit\n\nEvery unit of a run can be replayed headless as a video (its saved config "
        "and seed, nothing new drawn): `legbots render runs/<experiment>/<run-id> --unit <id> --out "
        "clip.mp4` (`--episode N` for a trial of a learning unit, `--camera follow`; MP4 needs "
        "`pip install 'legbots[video]'`, GIF needs nothing more)."
    )
    bench = out_root / "bench"
    if bench.is_dir() and any(bench.glob("*.csv")):
        lines.append("\n## Benchmarks (`legbots bench`)\n")
        for f in sorted(bench.glob("*.csv")):
            df = pd.read_csv(f)
            lines.append(f"### {f.stem}\n\n" + df.to_markdown(index=False) + "\n")
    path = out_root / "README.md"
    write_text(path, "\n".join(lines) + "\n")
    return path
