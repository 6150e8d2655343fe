"""Is a run its experiment's profile as filed? (What `legbots report` may write into the committed reports/.)"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from legbots_cli.config.choices import ProfileChoice
from legbots_cli.config.errors import ConfigError
from legbots_cli.config.experiment import load_experiment
from legbots_cli.config.paths import data_dir
from legbots_cli.results.run import RunData

COMPARED = ("replicates", "seed", "grid", "params")  # the sizes and values a report's verdicts depend on


def project_file(run: RunData) -> Path | None:
    """The project's own experiments/<experiment>.yaml, if the project has one by that name."""
    p = data_dir("experiments") / f"{run.experiment}.yaml"
    return p if p.is_file() else None


def _plain(x: Any) -> str:
    return json.dumps(x, sort_keys=True, default=str)


def departures(run: RunData, require_project: bool = False) -> list[str]:
    """How the run departs from its experiment file as filed, at the run's own profile: one phrase each; [] when
    it is what the file says. The invocation (manifest `invocation`: `--set`, `--seed`, `--replicates`) is read
    first; then the run's resolved replicates, seed, grid and params are compared with the file's resolution at
    that profile. The file is the project's experiments/<experiment>.yaml when it has one (a copy of a project
    experiment under its name, edited, is not that experiment), else the run's own saved experiment.yaml;
    `require_project`: a run of no project experiment departs (its report does not belong in the project's
    reports/)."""
    m = run.manifest
    profile = ProfileChoice(str(m.get("profile") or "paper")).literal()  # the manifest checked it (paper/quick)
    inv = m.get("invocation") or {}
    out: list[str] = []
    if inv.get("overrides"):
        out.append("--set " + " --set ".join(str(s) for s in inv["overrides"]))
    ref = project_file(run)
    tail = []
    if ref is None:
        if require_project:
            tail.append(f"{run.experiment} is not an experiment of {data_dir('experiments')}")
        ref = run.path / "experiment.yaml"
        if not ref.is_file():
            return [*out, "the run has no saved experiment.yaml", *tail]
    try:
        filed = load_experiment(ref, profile=profile, check_name=False)
    except ConfigError as e:
        return [*out, f"{ref} no longer loads ({e})", *tail]
    for flag in ("replicates", "seed"):
        asked, says = inv.get(flag), getattr(filed, flag)
        if asked is not None and asked != says:
            out.append(f"--{flag} {asked} (the file says {says})")
    resolved = filed.resolved_dict()
    differ = [k for k in COMPARED if _plain(run.config.get(k)) != _plain(resolved[k])]
    if differ and not out:  # a difference the invocation does not explain: the file changed, or another file
        out.append(f"{', '.join(differ)} differ from {ref}")
    return out + tail


def describe(profile: str, reasons: list[str]) -> str:
    """'the paper profile as filed' or 'not the paper profile as filed: <reasons>'."""
    if not reasons:
        return f"the {profile} profile as filed"
    return f"not the {profile} profile as filed: " + "; ".join(reasons)
