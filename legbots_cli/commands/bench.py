"""`legbots bench`: speed benchmarks; each writes its figures to reports/bench/<name>.csv."""

from __future__ import annotations

from pathlib import Path

import pandas as pd
import typer

from legbots_cli import console
from legbots_cli.commands.common import guarded
from legbots_cli.commands.tables import Col, fitted, left_out_line
from legbots_cli.config.choices import ProfileChoice
from legbots_cli.config.errors import ConfigError
from legbots_cli.config.paths import data_dir, project_root
from legbots_cli.registry import benches, load_object
from legbots_cli.results.atomic import write_text
from legbots_cli.results.provenance import git_commit, host, package_versions
from legbots_cli.results.rundir import utc_now


def csv_name(name: str) -> str:
    """The file a benchmark writes: `gait-physics` -> gait_physics.csv."""
    return name.replace("-", "_") + ".csv"


def run_bench(name: str, out: Path, **kwargs: object) -> pd.DataFrame:
    """Run one benchmark and write reports/bench/<name>.csv (with host and commit columns)."""
    entry = benches()[name]
    df = load_object(entry.target)(**{**entry.kwargs, **kwargs})
    df = df.copy()
    df.insert(0, "benchmark", name)
    h, g = host(), git_commit(project_root())
    df["cpus"] = h["cpus"]
    df["cpu_model"] = h["cpu_model"]
    df["date_utc"] = utc_now()
    df["commit"] = str(g["git_commit"] or "")[:10]
    df["dirty"] = bool(g.get("git_dirty"))
    df["pybullet"] = package_versions().get("pybullet")
    path = out / csv_name(name)
    if "command" in df.columns and path.is_file():  # a benchmark per command (reproduce quick / paper): keep the others
        old = pd.read_csv(path)
        if "command" in old.columns:
            df = pd.concat([old[~old["command"].isin(df["command"])], df], ignore_index=True)
    write_text(path, df.to_csv(index=False))
    return df


@guarded
def bench(
    names: list[str] = typer.Argument(None, help="Benchmarks (default: the quick set; see `legbots list benchmarks`)."),
    out: Path = typer.Option(Path("reports/bench"), "--out", help="Where the CSV tables go."),
    profile: ProfileChoice | None = typer.Option(
        None, "--profile", help="quick or paper, for the benchmarks that run experiments (reproduce)."
    ),
    only: list[str] = typer.Option(
        [], "--only", help="reproduce: time only these experiments (names), without the reward benchmark."
    ),
    keep: Path | None = typer.Option(
        None, "--keep", help="reproduce: a new folder to keep the runs (KEEP/runs) and reports in (default: none kept)."
    ),
    runs: Path | None = typer.Option(
        None, "--runs", help="multiverse: the folder of run directories whose multiverses are costed (default: runs)."
    ),
) -> None:
    """Measure speed: physics steps/s, real-time factor, Q-updates/s, IK solves/s, reward evaluation times."""
    known = benches()
    chosen = list(names or [n for n, e in known.items() if e.quick])
    for n in chosen:
        if n not in known:
            raise ConfigError(f"unknown benchmark {n!r}; known: {', '.join(known)}", field="NAMES")
    takes_profile = {"reproduce"}
    for flag, given in (("--profile", profile is not None), ("--only", bool(only)), ("--keep", keep is not None)):
        if given and not set(chosen) & takes_profile:
            raise ConfigError(f"{flag} is for the reproduce benchmark", field=flag)
    if runs is not None and "multiverse" not in chosen:
        raise ConfigError("--runs is for the multiverse benchmark", field="--runs")
    if keep is not None and keep.exists():
        raise ConfigError(
            f"{keep} exists; --keep takes a new folder (the reproduction starts from nothing)", field="--keep"
        )
    unknown = sorted(set(only) - {f.stem for f in data_dir("experiments").glob("*.yaml")})
    if unknown:
        raise ConfigError(f"unknown experiment(s): {', '.join(unknown)}", field="--only")
    for n in chosen:
        console.note(f"bench {n} ...")
        kwargs: dict[str, object] = {}
        if n in takes_profile:
            kwargs = {
                **({"profile": profile.literal()} if profile is not None else {}),
                **({"only": tuple(only)} if only else {}),
                **({"keep": str(keep)} if keep is not None else {}),
            }
        if n == "multiverse" and runs is not None:
            kwargs = {"runs": str(runs)}
        df = run_bench(n, out, **kwargs)
        cols = [
            c
            for c in df.columns
            if c not in ("benchmark", "cpus", "cpu_model", "date_utc", "commit", "dirty", "pybullet")
        ]
        rows = [[f"{x:.4g}" if isinstance(x, float) else str(x) for x in r] for r in df[cols].itertuples(index=False)]
        width = console.out.width
        table, left_out = fitted([Col(c, wrap=False, drop=i) for i, c in enumerate(cols)], rows, width)
        console.out.print(f"bench {n} -> {out / csv_name(n)}")
        console.out.print(table)
        if left_out:
            console.out.print(left_out_line(left_out, width))
