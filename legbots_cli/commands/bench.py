"""`legbots bench`: speed benchmarks; each writes its figures to reports/bench/<name>.csv."""

from __future__ import annotations

import importlib
from pathlib import Path

import pandas as pd
import typer
from rich.table import Table

from legbots_cli import console
from legbots_cli.commands.common import guarded
from legbots_cli.config.errors import ConfigError
from legbots_cli.results.atomic import write_text
from legbots_cli.results.provenance import git_commit, host, package_versions
from legbots_cli.results.rundir import utc_now
from legbots_cli.config.paths import project_root

BENCHES: dict[str, tuple[str, str, dict]] = {
    "sim": ("legbots_cli.bench.sim", "bench_nxt", {}),
    "learning": ("legbots_cli.bench.learning", "bench_learning", {}),
    "qlearning": ("legbots_cli.bench.qlearning", "bench_qlearning", {}),
    "hexapod": ("legbots_cli.bench.hexapod", "bench_hexapod", {}),
    "rewards": ("legbots_cli.bench.rewards", "bench_rewards", {}),
    "table1": ("legbots_cli.bench.experiments", "bench_experiment",
               {"name": "table1_coordination", "replicates": 10}),
    "table2": ("legbots_cli.bench.experiments", "bench_experiment",
               {"name": "table2_learning_rate", "replicates": 10}),
    "gait": ("legbots_cli.bench.experiments", "bench_experiment", {"name": "hexapod_gait_learning"}),
    "gait-physics": ("legbots_cli.bench.gait_physics", "bench_gait_physics", {}),
    "scaling": ("legbots_cli.bench.scaling", "bench_scaling", {}),
    "reproduce": ("legbots_cli.bench.scaling", "bench_reproduce", {"profile": "quick"}),
}
QUICK = ("sim", "learning", "qlearning", "hexapod", "rewards")


def run_bench(name: str, out: Path) -> pd.DataFrame:
    """Run one benchmark and write reports/bench/<name>.csv (with host and commit columns)."""
    mod, fn, kwargs = BENCHES[name]
    df = getattr(importlib.import_module(mod), fn)(**kwargs)
    df = df.copy()
    df.insert(0, "benchmark", name)
    h, g = host(), git_commit(project_root())
    df["cpus"] = h["cpus"]
    df["cpu_model"] = h["cpu_model"]
    df["date_utc"] = utc_now()
    df["commit"] = str(g["git_commit"] or "")[:10]
    df["pybullet"] = package_versions().get("pybullet")
    write_text(out / f"{name}.csv", df.to_csv(index=False))
    return df


@guarded
def bench(
    names: list[str] = typer.Argument(None, help=f"Benchmarks: {', '.join(BENCHES)} (default: {', '.join(QUICK)})."),
    out: Path = typer.Option(Path("reports/bench"), "--out", help="Where the CSV tables go."),
) -> None:
    """Measure speed: physics steps/s, real-time factor, Q-updates/s, IK solves/s, reward evaluation times."""
    chosen = list(names or QUICK)
    for n in chosen:
        if n not in BENCHES:
            raise ConfigError(f"unknown benchmark {n!r}; known: {', '.join(BENCHES)}", field="NAMES")
    for n in chosen:
        console.note(f"bench {n} ...")
        df = run_bench(n, out)
        t = Table(title=f"bench {n} -> {out / (n + '.csv')}")
        cols = [c for c in df.columns if c not in ("benchmark", "cpus", "cpu_model", "date_utc", "commit", "pybullet")]
        for c in cols:
            t.add_column(c)
        for r in df[cols].itertuples(index=False):
            t.add_row(*[f"{x:.4g}" if isinstance(x, float) else str(x) for x in r])
        console.out.print(t)
