"""`legbots report`: rebuild reports/<experiment>/ from run directories (no simulation)."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import typer

from legbots_cli import console
from legbots_cli.commands.common import guarded
from legbots_cli.config.errors import ConfigError
from legbots_cli.config.paths import project_root
from legbots_cli.report.builder import LOCAL_DIR, PAPER_PROFILE, build_one, default_out, update_readme, write_index
from legbots_cli.report.filed import departures, describe
from legbots_cli.report.stability import is_perturbed
from legbots_cli.results.manifest import load_config, load_manifest
from legbots_cli.results.run import RunData
from legbots_cli.results.rundir import check_writable, latest_runs


def do_report(
    run_dirs: list[Path],
    runs_root: Path,
    out: Path | None,
    reports_root: Path = Path("reports"),
    readme: Path | None = None,
    built: dict[Path, Path] | None = None,
) -> list[Path]:
    """Build one report per run (default: the latest complete run of each experiment) and the index; `built`:
    runs whose report was already written (by `reproduce`, as each run finished) -> that report.

    With `out` None, paper-profile runs as filed go to `reports_root`, quick-profile runs as filed to
    `reports_root`/quick and any other run to `reports_root`/local/<experiment>/<run-id>/ (`_target`), so only a
    run that is what its file says reaches the committed reports; when paper reports are written into `reports_root`,
    the README's marked results block is regenerated: the project's README.md when the folder is the project's own
    reports/, or `readme` when given."""
    if not run_dirs:
        run_dirs = latest_runs(runs_root)
        if not run_dirs:
            raise ConfigError("no complete runs found; run an experiment first (legbots run ...)", file=str(runs_root))
    for rd in run_dirs:  # every run checked (manifest, config, status) before anything is written
        m = load_manifest(rd)
        if m["status"] != "complete":
            raise ConfigError(
                f"run is {m['status']}, not complete; finish it with legbots run --resume {rd}", file=str(rd)
            )
        load_config(rd)
    runs = [RunData(rd) for rd in run_dirs]
    own_root = (out if out is not None else reports_root).resolve() == (project_root() / "reports").resolve()
    targets = {r.path: _target(r, out, reports_root, own_root) for r in runs}
    roots = {t.root for t in targets.values()}
    created = {t for t in roots if not t.exists()}
    for root in roots:
        check_writable(root)
    written = []
    try:
        for r in runs:
            t = targets[r.path]
            path = (built or {}).get(r.path) or build_one(r, t.root, t.name)
            if r.path not in (built or {}):
                console.note(f"report {path}" + (f" ({t.why})" if t.why else ""))
            written.append(path)
    except BaseException:
        for root in created:  # leave no empty folder behind a refused report
            if root.is_dir() and not any(root.iterdir()):
                root.rmdir()
        raise
    for root in sorted({t.root for t in targets.values() if t.indexed}):
        console.out.print(str(write_index(root)))
    for t in targets.values():
        if not t.indexed:
            console.out.print(str(t.root / (t.name or "")))
    paper_root = out if out is not None else reports_root
    # only the project's own reports/ feeds the project's README (never a file outside an arbitrary --out)
    if (own_root or readme is not None) and any(t.feeds_readme and t.root == paper_root for t in targets.values()):
        readme = readme or project_root() / "README.md"
        if update_readme(readme, paper_root):
            console.note(f"results block of {readme} regenerated from {paper_root}")
    return written


@dataclass(frozen=True)
class Target:
    """Where one run's report goes: <root>/<name or experiment>/; `why`: the note printed with it."""

    root: Path
    name: str | None = None
    why: str = ""
    indexed: bool = True  # the root gets a README.md index
    feeds_readme: bool = False  # a paper report as filed in the paper root: the README's results block


def _target(run: RunData, out: Path | None, reports_root: Path, own_root: bool) -> Target:
    """Paper profile as filed -> `reports_root` (and the README); quick profile as filed -> reports_root/quick;
    a perturbed run -> reports_root/perturbed; any other run (`--set`, `--replicates`, `--seed`, a file that is not
    the project's as filed) -> reports_root/local/<experiment>/<run-id>/, never over the committed reports.
    `--out` is taken as given, except that the project's own reports/ takes paper runs as filed only."""
    profile = str(run.manifest.get("profile"))
    reasons = departures(run, require_project=own_root)
    what = describe(profile, reasons)
    if out is not None:
        if own_root and (reasons or profile != PAPER_PROFILE or is_perturbed(run)):
            raise ConfigError(
                f"{out} holds the committed paper reports; this run is {what}: report it elsewhere (default: "
                f"{reports_root / LOCAL_DIR / run.experiment / run.run_id})",
                file=str(run.path),
                field="--out",
            )
        return Target(out, feeds_readme=profile == PAPER_PROFILE and not reasons and not is_perturbed(run))
    if is_perturbed(run):
        return Target(default_out(profile, reports_root, True))
    if reasons:
        return Target(reports_root / LOCAL_DIR / run.experiment, run.run_id, f"{what}; reports/ untouched", False)
    return Target(default_out(profile, reports_root), feeds_readme=profile == PAPER_PROFILE)


@guarded
def report(
    run_dirs: list[Path] = typer.Argument(None, help="Run directories (default: latest run of each experiment)."),
    out: Path = typer.Option(
        None,
        "--out",
        help="Report folder (default: reports/ for paper-profile runs as filed, reports/quick/ for quick ones, "
        "reports/local/<experiment>/<run-id>/ for any other run).",
    ),
    runs: Path = typer.Option(Path("runs"), "--runs", help="Where to look for the latest runs."),
    index_only: bool = typer.Option(
        False, "--index-only", help="Only rebuild README.md and bench/README.md of the report folder (no runs read)."
    ),
) -> None:
    """Rebuild tables and figures from Parquet results."""
    if index_only:
        if run_dirs:
            raise ConfigError("--index-only reads no runs; drop the run directories", field="--index-only")
        root = out if out is not None else Path("reports")
        if not root.is_dir():
            raise ConfigError("no such report folder", file=str(root), field="--out")
        console.out.print(str(write_index(root)))
        return
    do_report(list(run_dirs or []), runs, out)
