"""`legbots multiverse FILE`: run an experiment in every universe of its assumptions, print the claim x universe
verdicts, write multiverse.md with the specification curve (execution/multiverse.py, report/multiverse.py)."""

from __future__ import annotations

import json
import os
from dataclasses import dataclass
from pathlib import Path

import typer
from rich import box

from legbots_cli import console
from legbots_cli.commands.common import guarded
from legbots_cli.commands.run import MAX_MEMORY, RichProgress
from legbots_cli.commands.tables import Col, fitted, left_out_line, wrap
from legbots_cli.config.assumptions import MAX_FULL_UNIVERSES
from legbots_cli.config.choices import ExecutorChoice, Profile, ProfileChoice
from legbots_cli.config.errors import ConfigError
from legbots_cli.contracts import ExitStatus
from legbots_cli.execution import multiverse as mvx
from legbots_cli.execution import runner
from legbots_cli.report import multiverse as mvr
from legbots_cli.report.verdicts import NOT_TESTABLE


@dataclass(frozen=True)
class Ask:
    """What a multiverse is asked for: the experiment, its profile, the n of every universe (None: the file's) and
    whether every combination of the assumptions is run (`--full`) or one change at a time."""

    experiment: str
    profile: Profile = "paper"
    replicates: int | None = None
    full: bool = False


def do_multiverse(
    ask: Ask,
    out: Path,
    reports_root: Path,
    exe: runner.Execution | None = None,
    *,
    report_only: bool = False,
    quiet: bool = False,
    rebuild: bool = True,
) -> Path:
    """Run (or with `report_only`, only read) an experiment's multiverse, print its verdict table and write its
    report; returns multiverse.md. The experiment's own report is rebuilt when its run is the chosen universe's
    design (so its verdicts show their robustness), unless `rebuild` is False (reproduce builds it after)."""
    profile = ask.profile
    p = mvx.plan(ask.experiment, out, profile=profile, replicates=ask.replicates, full=ask.full)
    manifest = mvx.folder(out, p.name) / mvx.MANIFEST
    if report_only:
        if not manifest.is_file():
            raise ConfigError(
                "no multiverse has run for this experiment (run it without --report-only)", file=str(manifest)
            )
    else:
        console.note(f"{p.name}: {len(p.slots)} universes at n = {p.replicates} per condition ({profile} profile)")
        mvx.run(p, out, exe or runner.Execution(), lambda u: RichProgress(f"{p.name} {u.id}", not quiet), console.note)
    mv = mvr.collect(manifest, console.note)
    print_table(mv)
    folder = report_folder(mv, out, reports_root)
    if rebuild:
        _rebuild_report(mv, out, reports_root, folder)
    path = mvr.write_report(mv, folder)
    console.note(f"multiverse report {path}")
    failed = [u.id for u in mv.universes if u.status != "complete"]
    if failed:  # left out of the verdicts; running the multiverse again resumes them
        console.error(f"universe(s) {', '.join(failed)} not complete (see {manifest}); run the multiverse again")
        raise typer.Exit(ExitStatus.UNIT_FAILED)
    return path


def report_folder(mv: mvr.Multiverse, out: Path, reports_root: Path) -> Path:
    """Where multiverse.md goes: beside the experiment's report when the chosen universe is its profile as filed
    (reports/<experiment>/ for the paper profile, reports/quick/<experiment>/ for the quick one), else where that
    run's own report would go, reports/local/<experiment>/<run-id>/ (e.g. a multiverse at a smaller n)."""
    from legbots_cli.report.builder import LOCAL_DIR, default_out
    from legbots_cli.report.filed import departures
    from legbots_cli.results.run import RunData

    chosen = next(u for u in mv.universes if u.id == mvr.CHOSEN)
    run = RunData(out / chosen.run) if chosen.run and chosen.status == "complete" else None
    if run is None or departures(run):
        return reports_root / LOCAL_DIR / mv.experiment / (run.run_id if run else "multiverse")
    return default_out(mv.profile, reports_root) / mv.experiment


def _rebuild_report(mv: mvr.Multiverse, out: Path, reports_root: Path, folder: Path) -> None:
    """Rebuild the experiment's report when its run has the chosen universe's units (its verdicts then show their
    robustness); any other report is left as it is (multiverse.md beside it states its own n)."""
    meta = folder / "report.json"
    if not meta.is_file():
        return
    run_dir = out / mv.experiment / str(json.loads(meta.read_text(encoding="utf-8")).get("run_id"))
    if not (run_dir / "manifest.json").is_file():
        return
    from legbots_cli.commands.report import do_report
    from legbots_cli.results.manifest import load_manifest

    units = [u["unit_id"] for u in load_manifest(run_dir)["units"]]
    if mvx.units_hash(units) == mv.chosen_hash:
        do_report([run_dir], out, None, reports_root=reports_root)


VERDICT_COLUMNS = (Col("claim"), Col("robustness"), Col("verdicts", wrap=False))
LETTER = {**mvr.SHORT, NOT_TESTABLE: "N"}  # one letter per universe in the terminal (the report spells NT)
GROUP = 5  # universes per group of letters in a verdicts cell


def verdict_letters(labels: dict[str, str], ids: list[str]) -> str:
    """One letter per universe in `ids` order (H, C, I, N; '-' not run), in groups of `GROUP` split by spaces."""
    letters = "".join(LETTER.get(labels[k], "?") if k in labels else "-" for k in ids)
    return " ".join(letters[i : i + GROUP] for i in range(0, len(letters), GROUP))


def print_table(mv: mvr.Multiverse) -> None:
    """The claim x universe verdicts on stdout, laid out for the terminal's width (commands/tables.fitted): per
    claim its robustness and one verdict letter per universe, then the universes it names."""
    ids = [u.id for u in mv.universes]
    rows = [(claim, rob.text(), verdict_letters(labels, ids)) for claim, rob, labels in mvr.table_rows(mv)]
    width = console.out.width
    console.out.print(f"{mv.experiment}: verdicts at n = {mv.replicates} per condition")
    table, left_out = fitted(VERDICT_COLUMNS, rows, width, box=box.SIMPLE_HEAD)
    console.out.print(table)
    console.out.print(
        wrap(
            f"verdicts: one letter per universe, {ids[0]} to {ids[-1]} in order, in groups of {GROUP}: H held, "
            "C contradicted, I inconclusive, N not testable, - no verdict",
            width,
        )
        if ids
        else "no universes"
    )
    if left_out:
        console.out.print(left_out_line(left_out, width))
    for u in mv.universes:
        console.note(f"{u.id}: {u.label} ({u.status})")


DRY_RUN_COLUMNS = (Col("universe", wrap=False), Col("changes"), Col("units", justify="right", wrap=False), Col("run"))


def dry_run(ask: Ask, out: Path) -> None:
    """The universes it would run, what each changes, and whether its run exists; writes nothing."""
    profile = ask.profile
    p = mvx.plan(ask.experiment, out, profile=profile, replicates=ask.replicates, full=ask.full)
    rows, n_units = [], 0
    for s in p.slots:
        units = len(s.exp.conditions) * s.exp.replicates
        n_units += units if s.state != "complete" else 0
        where = {"complete": f"reuse {s.run}", "resume": f"resume {s.run}", "new": "new run"}[s.state]
        rows.append((s.universe.id, s.universe.label(), str(units), where))
    table, left_out = fitted(DRY_RUN_COLUMNS, rows, console.out.width, box=box.SIMPLE_HEAD)
    console.out.print(table)
    if left_out:
        console.out.print(left_out_line(left_out, console.out.width))
    console.note(
        f"{p.name}: {len(p.slots)} universes at n = {p.replicates} per condition ({profile} profile), {n_units} "
        "units to run; dry run, nothing written"
    )


@guarded
def multiverse(
    experiment: str = typer.Argument(..., help="Experiment YAML (or its name under experiments/)."),
    full: bool = typer.Option(False, "--full", help=f"Every combination (at most {MAX_FULL_UNIVERSES} universes)."),
    replicates: int | None = typer.Option(
        None, "--replicates", min=1, help="n per condition in every universe, the chosen one included."
    ),
    profile: ProfileChoice = typer.Option(ProfileChoice.paper, "--profile", help="paper or quick."),
    out: Path = typer.Option(Path("runs"), "--out", help="Folder of run directories (universes: OUT/multiverse/)."),
    reports: Path = typer.Option(
        Path("reports"), "--reports", help="Report root: paper profile REPORTS/<experiment>/, else REPORTS/quick/."
    ),
    workers: int = typer.Option(os.cpu_count() or 1, "--workers", min=1, help="Worker processes (1: in-process)."),
    executor: ExecutorChoice = typer.Option(
        ExecutorChoice.auto, "--executor", help="auto, process (in-process), pool or ray."
    ),
    ray_address: str | None = typer.Option(None, "--ray-address", help="Ray cluster address for --executor ray."),
    max_memory: float | None = MAX_MEMORY,
    dry_run_: bool = typer.Option(False, "--dry-run", help="Print the universes and their runs; write nothing."),
    report_only: bool = typer.Option(False, "--report-only", help="Rebuild the verdicts and report; no simulation."),
    quiet: bool = typer.Option(False, "--quiet", "-q", help="No progress bars."),
) -> None:
    """Run an experiment in every universe of its `assumptions:` (one changed at a time, or --full), print the
    claim x universe verdicts and write multiverse.md with a specification curve (Steegen et al. 2016; Simonsohn
    et al. 2020)."""
    if dry_run_:
        dry_run(Ask(experiment, profile.literal(), replicates, full), out)
        return
    exe = runner.Execution(workers, executor.literal(), ray_address, None, max_memory)
    do_multiverse(
        Ask(experiment, profile.literal(), replicates, full), out, reports, exe, report_only=report_only, quiet=quiet
    )
