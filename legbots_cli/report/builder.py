"""Build reports/<experiment>/index.md from run directories, the reports/README.md index and the README's results."""

from __future__ import annotations

import importlib
import json
import re
import shutil
from pathlib import Path

import pandas as pd

from legbots_cli.config.confine import confined
from legbots_cli.registry import reporter_module
from legbots_cli.report.base import Section
from legbots_cli.report.generic import build as generic_build
from legbots_cli.report.paper import references_md
from legbots_cli.report.tables import md_table
from legbots_cli.report.verdicts import ALPHA
from legbots_cli.results.atomic import write_text
from legbots_cli.results.run import RunData

PAPER_PROFILE = "paper"
QUICK_DIR = "quick"  # reports of any other profile go to reports/quick/, never over the committed paper reports
README_BEGIN, README_END = "<!-- results:begin -->", "<!-- results:end -->"
README_ORDER = (
    "table1_coordination",
    "target_vs_obstacle",
    "qlearning_fixed_alpha",
    "table2_learning_rate",
    "qlearning_search_target",
    "qlearning_navigation",
    "hexapod_gaits",
    "hexapod_gait_learning",
    "gait_learning_fault",
)


def default_out(profile: str | None, reports_root: Path = Path("reports")) -> Path:
    """Where a run of this profile is reported: reports/ for the paper profile, reports/quick/ otherwise."""
    return reports_root if profile == PAPER_PROFILE else reports_root / QUICK_DIR


def _findings_md(section: Section) -> str:
    if not section.findings:
        return ""
    rows = ["| paper finding | source | verdict | evidence |", "|---|---|---|---|"]
    for f in section.findings:
        verdict = f.text()
        rows.append(f"| {f.claim} | {f.source} | **{verdict}** | {f.evidence} |")
    return (
        "## Paper findings\n\n"
        f"Verdicts: **held** (the test's one-sided p < {ALPHA}, or the stated criterion met), **not reproduced**, "
        "or **not testable at this n** (the smallest p the test can reach with this many replicates is not below "
        f"{ALPHA}, or there are too few values for an interval), whatever the data.\n\n" + "\n".join(rows) + "\n"
    )


def _banner(run: RunData) -> str:
    m = run.manifest
    if m.get("profile") == PAPER_PROFILE:
        return ""
    return (
        f"> **{m.get('profile')} profile** ({m.get('replicates')} replicate(s) per condition, shortened runs): "
        "a smoke check of the pipeline, not the reproduction. Many verdicts below are *not testable at this n* "
        "by construction; the committed `reports/` folder holds the paper profile.\n"
    )


def _provenance_md(run: RunData) -> str:
    m = run.manifest
    v = m.get("versions", {})
    versions = ", ".join(f"{k} {v[k]}" for k in ("legbots", "pybullet", "numpy", "pandas", "scikit-fuzzy") if k in v)
    dirty = " (uncommitted changes)" if m.get("git_dirty") else ""
    return (
        f"- run: `runs/{m['experiment']}/{m['run_id']}` ({m['n_units']} units, profile `{m.get('profile')}`)\n"
        f"- root seed: {m['root_seed']}; replicates per condition: {m.get('replicates')}\n"
        f"- commit: `{str(m.get('git_commit') or 'unknown')[:12]}`{dirty}; run started {m.get('started_utc')}\n"
        f"- versions: {versions}\n"
        f"- resolved configuration: `config.yaml` in the run directory\n"
    )


def summary_md(run: RunData, section: Section) -> str:
    """The report's entry in the README: title, the reporter's key table/figure, and every finding's verdict."""
    m = run.manifest
    parts = [
        f"### {section.title}\n",
        f"Profile `{m.get('profile')}`, {m.get('replicates')} replicate(s) per "
        f"condition, run `{m['experiment']}/{m['run_id']}`.\n",
    ]
    if section.summary:
        parts.append(section.summary.rstrip() + "\n")
    if section.findings:
        parts.append("\n".join(f"- {f.claim}: **{f.text()}**" for f in section.findings) + "\n")
    return "\n".join(parts)


def _builder(run: RunData):
    task = run.config["task"]
    mod_name = reporter_module(task)
    if mod_name:
        try:
            return importlib.import_module(mod_name).build
        except ModuleNotFoundError as e:
            if e.name != mod_name:
                raise
    return generic_build


def build_one(run: RunData, out_root: Path) -> Path:
    """Write reports/<experiment>/ for one run (built in a temp folder, then swapped in)."""
    exp = run.experiment  # a plain name (results/manifest.py), and confined to out_root here as well
    final = confined(out_root, exp, field="experiment", what="experiment")
    tmp = confined(out_root, f".tmp-{exp}", field="experiment", what="experiment")
    if tmp.exists():
        shutil.rmtree(tmp)
    tmp.mkdir(parents=True)
    try:
        section = _builder(run)(run, tmp)
        title = run.config.get("title") or exp
        source = run.config.get("source") or "n/a"
        findings_md = _findings_md(section)
        parts = [
            f"# {title}\n",
            _banner(run),
            f"Source: {source}\n",
            "## Provenance\n",
            _provenance_md(run),
            section.markdown.rstrip() + "\n",
            findings_md,
        ]
        if section.assumptions:
            parts.append(
                "## Assumptions (values the paper does not give)\n\n"
                + "\n".join(f"- {a}" for a in section.assumptions)
                + "\n"
            )
        parts.append(references_md(source, section.markdown, findings_md, "\n".join(section.assumptions)))
        write_text(tmp / "index.md", "\n".join(p for p in parts if p))
        write_text(tmp / "SUMMARY.txt", section.title + "\n")
        meta = {
            "experiment": exp,
            "run_id": run.run_id,
            "profile": run.manifest.get("profile"),
            "title": section.title,
            "replicates": run.manifest.get("replicates"),
            "verdicts": [{"claim": f.claim, "verdict": f.text()} for f in section.findings],
        }
        write_text(tmp / "report.json", json.dumps(meta, indent=2) + "\n")
        write_text(tmp / "summary.md", summary_md(run, section))
        if final.exists():
            shutil.rmtree(final)
        tmp.rename(final)
    finally:
        if tmp.exists():
            shutil.rmtree(tmp, ignore_errors=True)
    return final / "index.md"


def _profiles(out_root: Path) -> set[str]:
    """The profiles of the reports in `out_root` ('unknown' for a report without report.json)."""
    out = set()
    for d in out_root.iterdir():
        if d.is_dir() and (d / "index.md").is_file():
            meta = d / "report.json"
            out.add(str(json.loads(meta.read_text()).get("profile")) if meta.is_file() else "unknown")
    return out


def write_index(out_root: Path) -> Path:
    """reports/README.md: which profile it holds, one line per experiment report and per benchmark table."""
    profiles = _profiles(out_root)
    if profiles == {PAPER_PROFILE}:
        head = (
            "**This folder is the paper profile** (`legbots reproduce --profile paper`): the papers' sizes. "
            "The README's results section is generated from these reports.\n"
        )
    else:
        head = (
            f"**Profile: {', '.join(sorted(profiles)) or 'none'}** - not the paper profile; a quick check of the "
            "pipeline. The committed paper-profile reports are in `reports/`.\n"
        )
    lines = [
        "# legbots reports\n",
        head,
        "Built by `legbots report` from run directories under `runs/`; every "
        "figure names its run (experiment/run-id, root seed, commit) in its report.\n",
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
            lines.append(f"### {f.stem}\n\n" + md_table(df))
    path = out_root / "README.md"
    write_text(path, "\n".join(lines) + "\n")
    return path


_IMG = re.compile(r"(!\[[^\]]*\]\()([^)/:]+\.png)\)")


def readme_results(reports_root: Path) -> str:
    """The README's results block: every paper-profile report's summary.md, figures re-pointed into reports/."""
    rel = reports_root.name
    parts = [f"_Generated by `legbots report` from `{rel}/*/summary.md` (paper profile); do not edit by hand._\n"]
    names = [n for n in README_ORDER if (reports_root / n / "summary.md").is_file()]
    names += sorted(p.parent.name for p in reports_root.glob("*/summary.md") if p.parent.name not in names)
    for n in names:
        meta = json.loads((reports_root / n / "report.json").read_text())
        if meta.get("profile") != PAPER_PROFILE:
            continue
        text = (reports_root / n / "summary.md").read_text().rstrip()
        text = _IMG.sub(f"\\1{rel}/{n}/\\2)", text)
        parts.append(f"{text}\n\n(Full report: [{rel}/{n}/index.md]({rel}/{n}/index.md), run `{meta['run_id']}`.)\n")
    if len(parts) == 1:
        parts.append("_No paper-profile reports yet: run `legbots reproduce --profile paper`._\n")
    return "\n".join(parts)


def update_readme(readme: Path, reports_root: Path) -> bool:
    """Replace the README's marked results block with `readme_results`; False if the README has no markers."""
    if not readme.is_file():
        return False
    text = readme.read_text(encoding="utf-8")
    i, j = text.find(README_BEGIN), text.find(README_END)
    if i < 0 or j < i:
        return False
    new = text[: i + len(README_BEGIN)] + "\n" + readme_results(reports_root) + text[j:]
    if new != text:
        write_text(readme, new)
    return True
