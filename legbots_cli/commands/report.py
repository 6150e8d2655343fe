"""`legbots report`: rebuild reports/<experiment>/ from run directories (no simulation)."""

from __future__ import annotations

from pathlib import Path

import typer

from legbots_cli import console
from legbots_cli.commands.common import guarded
from legbots_cli.config.errors import ConfigError
from legbots_cli.config.paths import project_root
from legbots_cli.report.builder import PAPER_PROFILE, build_one, default_out, update_readme, write_index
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

    With `out` None, paper-profile runs go to `reports_root` and every other profile to `reports_root`/quick, so
    a quick run never overwrites the committed paper reports; when paper reports are written into `reports_root`,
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
    targets = {
        r.path: (out if out is not None else default_out(r.manifest.get("profile"), reports_root, is_perturbed(r)))
        for r in runs
    }
    created = {t for t in set(targets.values()) if not t.exists()}
    for t in set(targets.values()):
        check_writable(t)
    written = []
    try:
        for r in runs:
            path = (built or {}).get(r.path) or build_one(r, targets[r.path])
            if r.path not in (built or {}):
                console.note(f"report {path}")
            written.append(path)
    except BaseException:
        for t in created:  # leave no empty folder behind a refused report
            if t.is_dir() and not any(t.iterdir()):
                t.rmdir()
        raise
    for t in sorted(set(targets.values())):
        console.out.print(str(write_index(t)))
    paper_root = out if out is not None else reports_root
    # only the project's own reports/ feeds the project's README (never a file outside an arbitrary --out)
    own = paper_root.resolve() == (project_root() / "reports").resolve()
    if (own or readme is not None) and any(
        r.manifest.get("profile") == PAPER_PROFILE and not is_perturbed(r) and targets[r.path] == paper_root
        for r in runs
    ):
        readme = readme or project_root() / "README.md"
        if update_readme(readme, paper_root):
            console.note(f"results block of {readme} regenerated from {paper_root}")
    return written


@guarded
def report(
    run_dirs: list[Path] = typer.Argument(None, help="Run directories (default: latest run of each experiment)."),
    out: Path = typer.Option(
        None, "--out", help="Report folder (default: reports/ for paper-profile runs, reports/quick/ for the others)."
    ),
    runs: Path = typer.Option(Path("runs"), "--runs", help="Where to look for the latest runs."),
) -> None:
    """Rebuild tables and figures from Parquet results."""
    do_report(list(run_dirs or []), runs, out)
