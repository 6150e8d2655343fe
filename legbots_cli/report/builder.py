"""Build reports/<experiment>/index.md from run directories, the reports/README.md index and the README's results."""

from __future__ import annotations

import json
import re
import shutil
from collections.abc import Callable
from pathlib import Path

import pandas as pd

from legbots_cli.config.confine import confined
from legbots_cli.report.base import Finding, Section
from legbots_cli.report.filed import departures
from legbots_cli.report.generic import reporter_for
from legbots_cli.report.multiverse import DATA_NAME as MV_DATA
from legbots_cli.report.multiverse import MultiverseNote, multiverse_for
from legbots_cli.report.paper import SEED_RE, references_md, sources
from legbots_cli.report.slices import added_knobs, build_sliced, varying_values
from legbots_cli.report.stability import Twin, twin_of
from legbots_cli.report.tables import md_table
from legbots_cli.report.verdicts import N_SIM, VERDICT_TEXT
from legbots_cli.results.atomic import write_text
from legbots_cli.results.run import RunData

PAPER_PROFILE = "paper"
PERTURBED_DIR = "perturbed"  # reports of runs made under the test-only physics perturbation
LOCAL_DIR = (
    "local"  # reports of runs that are not their profile as filed: local/<experiment>/<run-id>/ (ignored by git)
)
QUICK_DIR = "quick"  # reports of any other profile go to reports/quick/, never over the committed paper reports
README_BEGIN, README_END = "<!-- results:begin -->", "<!-- results:end -->"
README_ORDER = (
    "table1_coordination",
    "table1_coordination_simple",
    "target_vs_obstacle",
    "qlearning_fixed_alpha",
    "table2_learning_rate",
    "qlearning_search_target",
    "qlearning_navigation",
    "hexapod_gaits",
    "hexapod_gait_learning",
    "gait_learning_fault",
)


def default_out(profile: str | None, reports_root: Path = Path("reports"), perturbed: bool = False) -> Path:
    """Where a run of this profile is reported: reports/ for the paper profile, reports/quick/ otherwise, and
    reports/perturbed/ for a run made under the test-only physics perturbation (never over the committed reports)."""
    if perturbed:
        return reports_root / PERTURBED_DIR
    return reports_root if profile == PAPER_PROFILE else reports_root / QUICK_DIR


def _findings_md(section: Section, twin: Twin | None = None, mv: MultiverseNote | None = None) -> str:
    if not section.findings:
        return ""
    if twin is None:
        rows = ["| paper finding | source | verdict | evidence |", "|---|---|---|---|"]
    else:
        rows = [
            "| paper finding | source | verdict | under a last-digit perturbation | evidence |",
            "|---|---|---|---|---|",
        ]
    if mv is not None:  # the multiverse's column after the verdict's (report/multiverse.py)
        rows = [
            r.replace("| verdict |", "| verdict | across the multiverse |", 1).replace("|---|", "|---|---|", 1)
            for r in rows
        ]
    for f in section.findings:
        verdict = f.text()
        stable = "" if twin is None else f" {twin.note(f.claim, verdict)} |"
        robust = "" if mv is None else f" {mv.note(f.claim)} |"
        rows.append(f"| {f.claim} | {f.source} | **{verdict}** |{robust}{stable} {f.evidence} |")
    note = "" if mv is None else mv.preamble()
    if twin is not None:
        m = twin.run.manifest
        note += (
            f"Stability: the same experiment, seed and configuration rerun with every placed body shifted "
            f"{twin.perturbation_m:g} m (`LEGBOTS_PHYSICS_PERTURBATION_M`, the stand-in for another CPU), run "
            f"`runs/{m['experiment']}/{m['run_id']}`; a verdict that flips there is not a finding of this run alone.\n\n"
        )
    return (
        "## Paper findings\n\n"
        + note
        + f"Verdicts: {VERDICT_TEXT}. Each directional test is run both ways; powers come from "
        f"{N_SIM} bootstrap resamples.\n\n" + "\n".join(rows) + "\n"
    )


def _banner(run: RunData, reasons: list[str]) -> str:
    m = run.manifest
    if m.get("profile") == PAPER_PROFILE and not reasons:
        return ""
    if reasons:
        return (
            f"> **Not the {m.get('profile')} profile as filed** ({'; '.join(reasons)}; {m.get('replicates')} "
            "replicate(s) per condition): the report of a changed run, not the reproduction. The committed "
            "`reports/` folder holds the paper profile as filed.\n"
        )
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


MAX_README_ROWS: int = 4  # a reporter's summary table longer than this stays in the report, not the README
NO_INTERVAL = " (n < 6: no interval)"  # report/stats.fmt_ci's cell suffix; one footnote in the README instead
NO_INTERVAL_MARK = "†"
REPORT_LINK = "([report](index.md))"  # summary.md links its report; readme_results re-points it into reports/


def short_citation(seed_file: str) -> str:
    """'H. Wicaksono et al. (2011)': a paper by authors and year (the thesis, whose author the extraction does
    not name, by its kind and year); the bare file name if it is not a known paper."""
    s = sources().get(seed_file)
    if s is None:
        return seed_file
    who = str(s["authors"])
    if who.startswith("author not named"):
        who = str(s["venue"]).split(",")[0].split(" in ")[0]
    return f"{who} ({s['year']})"


def _papers(text: str) -> str:
    """Every seed file name in `text` replaced by its paper's authors and year."""
    return SEED_RE.sub(lambda m: short_citation(m.group(0)), text)


def _table_blocks(lines: list[str]) -> list[tuple[int, int]]:
    """(first, end) line ranges of the Markdown tables in `lines`."""
    out, i = [], 0
    while i < len(lines):
        if lines[i].startswith("|"):
            j = i
            while j < len(lines) and lines[j].startswith("|"):
                j += 1
            out.append((i, j))
            i = j
        else:
            i += 1
    return out


def compact_summary(text: str) -> str:
    """A reporter's summary made scannable for the README: tables of more than MAX_README_ROWS rows and images
    left to the report, '(n < 6: no interval)' cells marked once with a footnote, papers by authors and year."""
    lines = text.rstrip().splitlines()
    for first, end in reversed(_table_blocks(lines)):
        rows = end - first - 2
        if rows > MAX_README_ROWS:
            cap = first - 1
            while cap >= 0 and not lines[cap].strip():
                cap -= 1
            what = "Per-condition table"
            if cap >= 0 and lines[cap].rstrip().endswith(":") and not lines[cap].startswith(("|", "-", "#")):
                what, first = lines[cap].rstrip().rstrip(":"), cap
            lines[first:end] = [f"{what}: a table of {rows} rows, in the report."]
    lines = [ln for ln in lines if not re.fullmatch(r"\s*!\[[^\]]*\]\([^)]*\)\s*", ln)]
    out = "\n".join(lines)
    out = re.sub(r"\n{3,}", "\n\n", out).strip()
    if NO_INTERVAL in out:
        out = out.replace(NO_INTERVAL, NO_INTERVAL_MARK)
        out += f"\n\n{NO_INTERVAL_MARK} fewer than 6 values: no 95 % interval of the median."
    return _papers(out)


def finding_line(f: Finding, flip: str = "", robust: str = "") -> str:
    """One README line per claim: 'claim: **verdict** — key figure ([report](index.md))' (`flip`: the perturbed
    twin's disagreement, report/stability; `robust`: the multiverse's robustness, report/multiverse)."""
    figure = f" — {_papers(f.figure)}" if f.figure else ""
    robust = f" ({robust})" if robust else ""
    return f"- {f.claim}: **{f.text()}**{robust}{flip}{figure} {REPORT_LINK}"


def summary_md(
    run: RunData,
    section: Section,
    twin: Twin | None = None,
    reasons: list[str] | None = None,
    mv: MultiverseNote | None = None,
) -> str:
    """The report's entry in the README: title; paper (authors, year), profile and run; the reporter's key table
    when short; one line per finding with its verdict, key figure and a link to the report."""
    m = run.manifest
    seeds = list(dict.fromkeys(SEED_RE.findall(str(run.config.get("source") or ""))))
    papers = ", ".join(short_citation(f"{s}.txt") for s in seeds)
    parts = [
        f"### {section.title}\n"  # the paper line right under the title: the block stays short
        + (f"{papers}; " if papers else "")
        + f"profile `{m.get('profile')}`{' (not as filed: ' + '; '.join(reasons) + ')' if reasons else ''}, "
        f"{m.get('replicates')} replicate(s) per condition, run "
        f"`{m['experiment']}/{m['run_id']}` {REPORT_LINK}.\n",
    ]
    if section.summary:
        short = compact_summary(section.summary)
        if short:
            parts.append(short + "\n")
    if section.findings:
        robust = (lambda f: mv.note(f.claim)) if mv is not None else (lambda f: "")
        parts.append("\n".join(finding_line(f, _flip(twin, f), robust(f)) for f in section.findings) + "\n")
    return "\n".join(parts)


def _flip(twin: Twin | None, f: Finding) -> str:
    """' (flips to X under a last-digit perturbation)' when the perturbed twin disagrees, else ''."""
    if twin is None:
        return ""
    note = twin.note(f.claim, f.text())
    return f" ({note} under a last-digit perturbation)" if note.startswith("flips") else ""


def _builder(run: RunData) -> Callable[[RunData, Path], Section]:
    return reporter_for(run.config["task"])


def _section(run: RunData, out: Path) -> tuple[Section, Twin | None]:
    """The reporter's section; a run with grid knobs its file does not have is built once per slice of them
    (report/slices.py: no perturbed twin then)."""
    knobs = added_knobs(run)
    if knobs:
        return build_sliced(run, out, _builder(run), knobs), None
    return _builder(run)(run, out), twin_of(run, _builder(run))


def build_one(run: RunData, out_root: Path, name: str | None = None) -> Path:
    """Write <out_root>/<name>/ (default name: the experiment) for one run (built in a temp folder, then swapped
    in)."""
    exp = run.experiment  # a plain name (results/manifest.py), and confined to out_root here as well
    folder = name or exp
    final = confined(out_root, folder, field="experiment", what="experiment")
    tmp = confined(out_root, f".tmp-{folder}", field="experiment", what="experiment")
    if tmp.exists():
        shutil.rmtree(tmp)
    tmp.mkdir(parents=True)
    reasons = departures(run)
    try:
        section, twin = _section(run, tmp)
        mv = multiverse_for(run, final)  # the experiment's multiverse, if any (report/multiverse.py)
        if mv is not None:
            mv.write_into(tmp)
        title = run.config.get("title") or exp
        source = run.config.get("source") or "n/a"
        findings_md = _findings_md(section, twin, mv)
        parts = [
            f"# {title}\n",
            _banner(run, reasons),
            f"Source: {source}\n",
            "## Provenance\n",
            _provenance_md(run),
            section.markdown.rstrip() + "\n",
            findings_md,
        ]
        assumptions = [*section.assumptions, *varying_values(run)]
        if assumptions:
            parts.append(
                "## Assumptions (values the paper does not give)\n\n" + "\n".join(f"- {a}" for a in assumptions) + "\n"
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
            "as_filed": not reasons,
            "departures": reasons,
            "verdicts": [
                {
                    "claim": f.claim,
                    "verdict": f.text(),
                    **({"perturbed": twin.note(f.claim, f.text())} if twin else {}),
                    **({"multiverse": mv.note(f.claim)} if mv else {}),
                }
                for f in section.findings
            ],
            **({"perturbed_twin": f"{twin.run.experiment}/{twin.run.run_id}"} if twin else {}),
        }
        write_text(tmp / "report.json", json.dumps(meta, indent=2) + "\n")
        write_text(tmp / "summary.md", summary_md(run, section, twin, reasons, mv))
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


VERDICT_ORDER = ("held", "contradicted", "inconclusive", "not testable")


def verdict_counts(meta: dict) -> str:
    """'2 held, 1 contradicted, 1 inconclusive' from a report.json's verdicts ('no findings' when it has none)."""
    texts = [str(v.get("verdict", "")) for v in meta.get("verdicts", [])]
    counts = [(k, sum(t.startswith(k) for t in texts)) for k in VERDICT_ORDER]
    return ", ".join(f"{n} {k}" for k, n in counts if n) or "no findings"


def write_index(out_root: Path) -> Path:
    """<reports>/README.md: which profile the folder holds and one line per experiment report (title, verdicts,
    link); the benchmark tables are bench/README.md's (`write_bench_index`)."""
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
        "Built by `legbots report` from run directories under `runs/`; every figure names its run (experiment/run-id, "
        "root seed, commit) in its report. One line per experiment: its title, its verdicts, its report.\n",
        "## Experiments\n",
    ]
    for d in sorted(p for p in out_root.iterdir() if p.is_dir() and (p / "index.md").is_file()):
        meta_file = d / "report.json"
        meta = json.loads(meta_file.read_text()) if meta_file.is_file() else {}
        title = meta.get("title") or ((d / "SUMMARY.txt").read_text().strip() if (d / "SUMMARY.txt").is_file() else "")
        lines.append(f"- [{d.name}]({d.name}/index.md) — {title}: {verdict_counts(meta)}")
    bench = out_root / "bench"
    if bench.is_dir() and any(bench.glob("*.csv")):
        write_bench_index(bench)
        lines.append("\nBenchmarks (`legbots bench`): [bench/README.md](bench/README.md).")
    lines.append(
        "\n## Watching a unit\n\nEvery unit of a run can be replayed headless as a video (its saved config "
        "and seed, nothing new drawn): `legbots render runs/<experiment>/<run-id> --unit <id> --out "
        "clip.mp4` (`--episode N` for a trial of a learning unit, `--camera follow`; MP4 needs "
        "`pip install 'legbots[video]'`, GIF needs nothing more)."
    )
    path = out_root / "README.md"
    write_text(path, "\n".join(lines) + "\n")
    return path


def write_bench_index(bench: Path) -> Path:
    """bench/README.md: every benchmark CSV as a table, numbers to 4 significant digits, units in the headers."""
    lines = [
        "# legbots benchmarks\n",
        "Generated by `legbots report` from the CSV files of this folder (`legbots bench`; each row names its "
        "commit, date and machine). Numbers to 4 significant digits; a column's unit in brackets after its name.\n",
    ]
    for f in sorted(bench.glob("*.csv")):
        lines.append(f"## {f.stem}\n\n" + md_table(bench_table(pd.read_csv(f))))
    path = bench / "README.md"
    write_text(path, "\n".join(lines))
    return path


UNIT_SUFFIXES = {  # a column-name suffix -> the unit it means (the bench CSVs' naming)
    "_s": "s",
    "_ms": "ms",
    "_mm": "mm",
    "_m": "m",
    "_mrad": "mrad",
    "_rad": "rad",
    "_mb": "MB",
    "_per_s": "1/s",
}


def _header(col: str) -> str:
    """'wall_s' -> 'wall [s]', 'cpu_ms_per_move' -> 'cpu per move [ms]' (a unit only from the name's ending)."""
    per = re.fullmatch(r"(?:(\w+?)_)?ms_per_([a-z]+)(?:_(\w+))?", col)
    if per:
        who, each, note = per.groups()
        return f"{who or 'time'} per {each}{' (' + note.replace('_', ' ') + ')' if note else ''} [ms]"
    for suffix, unit in sorted(UNIT_SUFFIXES.items(), key=lambda kv: -len(kv[0])):
        if col.endswith(suffix) and len(col) > len(suffix):
            return f"{col[: -len(suffix)]} [{unit}]"
    return col


def _cell(v: object) -> str:
    if v is None or (isinstance(v, float) and v != v):
        return ""
    if isinstance(v, str):  # a number in a column of mixed values (a CSV's `value` beside a 'complete')
        try:
            x = float(v)
        except ValueError:
            return v
        return _cell(x) if "." in v or "e" in v.lower() else v
    if isinstance(v, float):
        return f"{v:.4g}" if abs(v) < 1e6 else f"{v:.3e}"
    return str(v)


def bench_table(df: pd.DataFrame) -> pd.DataFrame:
    """A benchmark CSV for reading: floats to 4 significant digits, empty cells for missing values (no `nan`),
    units in the headers."""
    out = df.astype(object).map(_cell)
    return out.rename(columns={c: _header(str(c)) for c in out.columns})


_IMG = re.compile(r"(!\[[^\]]*\]\()([^)/:]+\.png)\)")


NO_MULTIVERSE = (
    "Robustness not measured: no multiverse of this experiment in the committed reports (`legbots multiverse "
    "{name}`; what each multiverse run so far cost: reports/bench/multiverse.csv)."
)


def readme_results(reports_root: Path) -> str:
    """The README's results block: every paper-profile report's summary.md, figures re-pointed into reports/."""
    rel = reports_root.name
    parts = [f"_Generated by `legbots report` from `{rel}/*/summary.md` (paper profile); do not edit by hand._\n"]
    names = [n for n in README_ORDER if (reports_root / n / "summary.md").is_file()]
    names += sorted(p.parent.name for p in reports_root.glob("*/summary.md") if p.parent.name not in names)
    for n in names:
        meta = json.loads((reports_root / n / "report.json").read_text())
        if meta.get("profile") != PAPER_PROFILE or meta.get("as_filed") is False:
            continue
        text = (reports_root / n / "summary.md").read_text().rstrip()
        text = _IMG.sub(f"\\1{rel}/{n}/\\2)", text)
        if not (reports_root / n / MV_DATA).is_file():  # no line of it can say what it depends on
            text += f"\n\n_{NO_MULTIVERSE.format(name=n)}_"
        if REPORT_LINK in text:  # the summary links its report on every line
            parts.append(text.replace("](index.md)", f"]({rel}/{n}/index.md)") + "\n")
        else:  # a summary written before issue 21
            parts.append(
                f"{text}\n\n(Full report: [{rel}/{n}/index.md]({rel}/{n}/index.md), run `{meta['run_id']}`.)\n"
            )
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
