"""The multiverse's verdicts: each universe's findings from its reporter, the claim x universe table, the
specification curve, multiverse.md, and the builder's hook (robustness beside each verdict).

Every universe's report Section is built in memory by the experiment's own reporter (figures to a scratch folder)
and its findings read; nothing is simulated. The verdicts are kept with the runs (runs/multiverse/<experiment>/
findings.json) and with the report (reports/<experiment>/multiverse.json), so a report rebuilt without the runs
keeps them. Multiverse analysis: Steegen, Tuerlinckx, Gelman and Vanpaemel (2016), "Increasing transparency
through a multiverse analysis", Perspectives on Psychological Science 11(5); specification curve: Simonsohn,
Simmons and Nelson (2020), "Specification curve analysis", Nature Human Behaviour 4.
"""

from __future__ import annotations

import json
import math
import re
import tempfile
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from legbots_cli.config.errors import ConfigError
from legbots_cli.execution import multiverse as mvx
from legbots_cli.report.generic import reporter_for
from legbots_cli.report.robustness import Robustness, robustness, verdict_label
from legbots_cli.report.verdicts import CONTRADICTED, HELD, INCONCLUSIVE, NOT_TESTABLE
from legbots_cli.results.atomic import write_text
from legbots_cli.results.run import RunData

FINDINGS = "findings.json"  # beside the runs-side manifest: every universe's findings
DATA_NAME, MD_NAME, PNG_NAME = "multiverse.json", "multiverse.md", "multiverse_curve.png"
CHOSEN = "u00"
SHORT = {HELD: "H", CONTRADICTED: "C", INCONCLUSIVE: "I", NOT_TESTABLE: "NT"}
COLOURS = {HELD: "tab:green", CONTRADICTED: "tab:red", INCONCLUSIVE: "tab:orange", NOT_TESTABLE: "tab:gray"}
MAX_CURVES: int = 8  # claims drawn in the specification-curve figure (the table has them all)
CITATION = (
    "Steegen et al. (2016), *Increasing transparency through a multiverse analysis*, Perspect. Psychol. Sci. 11(5); "
    "Simonsohn, Simmons and Nelson (2020), *Specification curve analysis*, Nat. Hum. Behav. 4"
)
_NUM = r"-?\d+(?:\.\d+)?(?:e[-+]?\d+)?"
_TRIPLE = re.compile(rf"({_NUM}) \[([^\],]+), ([^\]]+)\]")
_P = re.compile(rf"\bp = ({_NUM})")


@dataclass(frozen=True)
class UniverseResult:
    """One universe: what it changed, its run, and its findings (claim, verdict text, key figure)."""

    id: str
    changes: dict[str, Any]
    label: str
    run: str | None
    status: str
    findings: list[dict[str, str]] = field(default_factory=list)
    commit: str | None = None  # the git commit its run was made at


@dataclass(frozen=True)
class Multiverse:
    """An experiment's multiverse with every universe's findings."""

    experiment: str
    profile: str
    replicates: int
    mode: str
    assumptions: list[str]  # the assumptions' labels, in file order
    chosen_hash: str  # the chosen universe's units (a report's run matches when its units are these)
    universes: list[UniverseResult]

    def claims(self) -> list[str]:
        """The claims, as the chosen universe states them."""
        return [f["claim"] for f in self._chosen().findings]

    def _chosen(self) -> UniverseResult:
        return next(u for u in self.universes if u.id == CHOSEN)

    def finding(self, u: UniverseResult, i: int) -> dict[str, str] | None:
        """Universe u's finding for the chosen universe's claim i: by text, else by position when both list as
        many findings (a claim whose text carries a number that the universe moved)."""
        claim = self.claims()[i]
        for f in u.findings:
            if f["claim"] == claim:
                return f
        if len(u.findings) == len(self.claims()) and u.findings[i]["claim"] not in self.claims():
            return u.findings[i]
        return None

    def verdicts(self, i: int) -> dict[str, str]:
        """Universe id -> verdict text of claim i (universes without it left out)."""
        out = {}
        for u in self.universes:
            f = self.finding(u, i) if u.status == "complete" else None
            if f is not None:
                out[u.id] = f["verdict"]
        return out

    def robustness(self, i: int) -> Robustness:
        changes = {u.id: u.changes for u in self.universes}
        return robustness(self.verdicts(i), changes, CHOSEN, self.assumptions)

    def to_json(self) -> dict[str, Any]:
        return {
            "experiment": self.experiment,
            "profile": self.profile,
            "replicates": self.replicates,
            "mode": self.mode,
            "assumptions": self.assumptions,
            "chosen_units_hash": self.chosen_hash,
            "universes": [u.__dict__ for u in self.universes],
        }

    @classmethod
    def from_json(cls, doc: dict[str, Any]) -> Multiverse:
        us = [UniverseResult(**u) for u in doc["universes"]]
        return cls(
            doc["experiment"], doc["profile"], doc["replicates"], doc["mode"], doc["assumptions"],
            doc["chosen_units_hash"], us,
        )  # fmt: skip


def universe_findings(run_dir: Path) -> list[dict[str, str]]:
    """A run's findings from its reporter (its figures go to a scratch folder)."""
    run = RunData(run_dir)
    with tempfile.TemporaryDirectory() as tmp:
        section = reporter_for(run.config["task"])(run, Path(tmp))
    return [{"claim": f.claim, "verdict": f.text(), "figure": f.figure} for f in section.findings]


def collect(manifest: Path, on_note: Callable[[str], None] = lambda s: None) -> Multiverse:
    """Every universe's findings from the run directories a multiverse manifest names (no simulation); written to
    findings.json beside the manifest."""
    doc = mvx.load(manifest)
    root = mvx.runs_root_of(manifest)
    us = []
    for u in doc["universes"]:
        found: list[dict[str, str]] = []
        commit = None
        if u.get("status") == "complete" and u.get("run"):
            path = Path(u["run"]) if Path(u["run"]).is_absolute() else root / u["run"]
            if not (path / "manifest.json").is_file():
                raise ConfigError("the multiverse names a run directory that is not there", file=str(path))
            on_note(f"findings of universe {u['id']} ({path})")
            found = universe_findings(path)
            commit = RunData(path).manifest.get("git_commit")
        label = ", ".join(f"{k}={_short(v)}" for k, v in u["changes"].items()) or "chosen"
        us.append(UniverseResult(u["id"], u["changes"], label, u.get("run"), u.get("status", "pending"), found, commit))
    chosen = next((u for u in doc["universes"] if u["id"] == CHOSEN), None)
    if chosen is None:
        raise ConfigError("the multiverse has no chosen universe (u00)", file=str(manifest))
    labels = [a.get("label") or a["parameter"] for a in doc["assumptions"]]
    mv = Multiverse(doc["experiment"], doc["profile"], doc["replicates"], doc["mode"], labels, chosen["units_hash"], us)
    write_text(manifest.parent / FINDINGS, json.dumps(mv.to_json(), indent=2, default=str) + "\n")
    return mv


def _short(value: Any) -> str:
    text = value if isinstance(value, str) else json.dumps(value, default=str)
    return text if len(text) <= 40 else text[:37] + "..."


def load_result(path: Path) -> Multiverse:
    """A findings.json / multiverse.json; ConfigError naming the file when it does not read."""
    try:
        return Multiverse.from_json(json.loads(path.read_text(encoding="utf-8")))
    except (OSError, ValueError, KeyError, TypeError) as e:
        raise ConfigError(f"cannot read the multiverse's findings: {e}", file=str(path)) from None


@dataclass(frozen=True)
class Effect:
    """A key figure's numbers: one 'value [low, high]' (kind 'value'), two of them, A vs B (kind 'pair'), or only
    its one-sided p (kind 'p'; at one n, p orders the universes as the test statistic does)."""

    kind: str
    points: tuple[tuple[float, float, float], ...]  # (value, low, high); NaN bounds where the interval is open

    @property
    def order(self) -> float:
        """What the curve sorts by: the value, the difference A - B, or p."""
        if self.kind == "pair":
            return self.points[0][0] - self.points[1][0]
        return self.points[0][0]


def effect(figure: str) -> Effect | None:
    """The numbers of a key figure: its 'value [low, high]' triples (one: 'value', two or more: the first two as a
    'pair'), else its first 'p = x', else None; a bound that is not a number ('not reached') is NaN, and a value
    that is not a number leaves the triple out."""

    def num(text: str) -> float:
        try:
            return float(text.strip().split()[0])
        except (ValueError, IndexError):
            return math.nan

    triples = tuple((float(m.group(1)), num(m.group(2)), num(m.group(3))) for m in _TRIPLE.finditer(figure))
    if triples:
        return Effect("value" if len(triples) == 1 else "pair", triples[:2])
    p = _P.search(figure)
    return Effect("p", ((float(p.group(1)), math.nan, math.nan),)) if p else None


def table_rows(mv: Multiverse) -> list[tuple[str, Robustness, dict[str, str]]]:
    """(claim, robustness, universe id -> verdict label) per claim of the chosen universe."""
    out = []
    for i, claim in enumerate(mv.claims()):
        v = mv.verdicts(i)
        out.append((claim, mv.robustness(i), {k: verdict_label(t) for k, t in v.items()}))
    return out


YLABEL = {"value": "key value", "pair": "key values (A | B)", "p": "one-sided p"}


def _curves(mv: Multiverse) -> list[tuple[str, list[tuple[str, str, Effect]]]]:
    """Per claim whose key figure has numbers of one kind in every universe: (claim, points sorted)."""
    curves = []
    for i, claim in enumerate(mv.claims()):
        pts = []
        for u in mv.universes:
            f = mv.finding(u, i) if u.status == "complete" else None
            e = effect(f["figure"]) if f else None
            if f and e:
                pts.append((u.id, verdict_label(f["verdict"]), e))
        if pts and len({e.kind for _, _, e in pts}) == 1:
            curves.append((claim, sorted(pts, key=lambda t: t[2].order)))
    return curves


def _draw(ax: Any, pts: list[tuple[str, str, Effect]]) -> None:
    for x, (uid, lab, e) in enumerate(pts):
        c = COLOURS.get(lab, "black")
        offsets = (0.0,) if len(e.points) == 1 else (-0.15, 0.15)
        for dx, (y, lo, hi) in zip(offsets, e.points, strict=False):
            if not math.isnan(lo) and not math.isnan(hi):
                ax.vlines(x + dx, lo, hi, colors=c, linewidth=2, alpha=0.6)
            marker = "o" if dx <= 0 else "s"
            ax.plot(x + dx, y, marker, color=c, markeredgecolor="black" if uid == CHOSEN else c, markersize=6)
    ax.set_xticks(range(len(pts)), [p[0] for p in pts], fontsize=7)
    kind = pts[0][2].kind
    ax.set_ylabel(YLABEL[kind], fontsize=8)
    if kind == "p":
        ax.set_yscale("log")


def spec_curve(mv: Multiverse, path: Path) -> list[str]:
    """The specification curve (Simonsohn et al. 2020): per claim, each universe's key figure sorted, coloured by
    verdict: a value with its 95 % interval; for 'A vs B' figures both, A (circle) beside B (square), sorted by
    A - B; else the one-sided p. Returns the claims drawn."""
    import matplotlib.pyplot as plt

    from legbots_cli.report.figures import save_png

    curves = _curves(mv)[:MAX_CURVES]
    if not curves:
        return []
    fig, axes = plt.subplots(len(curves), 1, figsize=(7.5, 1.9 * len(curves) + 0.6), squeeze=False)
    for ax, (claim, pts) in zip(axes[:, 0], curves, strict=True):
        _draw(ax, pts)
        ax.set_title(claim if len(claim) <= 95 else claim[:92] + "...", fontsize=8, loc="left")
    handles = [plt.Line2D([], [], marker="o", ls="", color=c, label=lab) for lab, c in COLOURS.items()]
    fig.legend(handles=handles, loc="lower center", ncol=4, fontsize=7, frameon=False)
    fig.tight_layout(rect=(0, 0.05, 1, 1))
    save_png(fig, path, source=f"multiverse of {mv.experiment}", description=CITATION)
    return [c for c, _ in curves]


def multiverse_md(mv: Multiverse, drawn: list[str]) -> str:
    """multiverse.md: the design, the universes, the claim x universe verdicts with robustness, the curve."""
    ids = [u.id for u in mv.universes]
    n_ok = sum(u.status == "complete" for u in mv.universes)
    lines = [
        f"# Multiverse of {mv.experiment}\n",
        f"Every choice the paper leaves open that the experiment file declares (its `assumptions:` block) varied "
        f"{'in every combination' if mv.mode == 'full' else 'one at a time around the chosen point'}: "
        f"{len(mv.universes)} universes ({n_ok} complete), profile `{mv.profile}`, **n = {mv.replicates} "
        "replicate(s) per condition in every universe, the chosen one included**; every universe keeps the "
        "experiment's condition seeds (common random numbers). Verdicts from the experiment's own reporter "
        f"(multiverse analysis and specification curve: {CITATION}).\n",
        "## Universes\n",
        "| universe | what it changes | run (under the runs folder) | status |",
        "|---|---|---|---|",
    ]
    for u in mv.universes:
        lines.append(f"| {u.id} | {u.label} | `{u.run or '-'}` | {u.status} |")
    lines += [
        "\n## Verdicts across the universes\n",
        "H held, C contradicted, I inconclusive, NT not testable at this n, - no verdict.\n",
        "| paper finding | robustness | " + " | ".join(ids) + " |",
        "|---|---|" + "---|" * len(ids),
    ]
    for claim, rob, labels in table_rows(mv):
        cells = " | ".join(SHORT.get(labels[k], labels[k]) if k in labels else "-" for k in ids)
        lines.append(f"| {claim} | {rob.text()} | {cells} |")
    if drawn:
        lines += [
            "\n## Specification curve\n",
            f"![specification curve]({PNG_NAME})\n",
            "Per claim, each universe's key figure, sorted, coloured by verdict, the chosen universe ringed in "
            "black: its value with the 95 % interval; where the figure compares A vs B, both (A a circle, B a "
            "square, each with its interval), sorted by A - B; where it has no interval, its one-sided p (at one "
            "n, p orders the universes as the test statistic does). Claims whose key figure has no number, or "
            f"numbers of different kinds across universes, are in the table only. {len(drawn)} of "
            f"{len(mv.claims())} claims drawn.\n",
        ]
    return "\n".join(lines) + "\n"


def write_report(mv: Multiverse, folder: Path) -> Path:
    """multiverse.md, its figure and multiverse.json (the verdicts, for a rebuild without the runs) in `folder`."""
    folder.mkdir(parents=True, exist_ok=True)
    drawn = spec_curve(mv, folder / PNG_NAME)
    write_text(folder / DATA_NAME, json.dumps(mv.to_json(), indent=2, default=str) + "\n")
    write_text(folder / MD_NAME, multiverse_md(mv, drawn))
    return folder / MD_NAME


@dataclass(frozen=True)
class MultiverseNote:
    """A report's multiverse: the robustness of each of its verdicts (the builder's hook)."""

    mv: Multiverse
    same_design: bool  # the chosen universe is this run's design (same units); else its own n is stated
    other_commit: str | None = None  # the chosen universe's commit when it is not this run's (then stated)

    def _where(self) -> str:
        if not self.same_design:
            return f"at n = {self.mv.replicates}: "
        return f"at commit {self.other_commit[:7]}: " if self.other_commit else ""

    def note(self, claim: str) -> str:
        """'held in 5 of 5 universes' / 'depends on: arena (held 2 of 5)' ('n/a' for a claim it lacks)."""
        claims = self.mv.claims()
        if claim not in claims:
            return "n/a"
        text = self.mv.robustness(claims.index(claim)).text()
        return self._where() + text

    def write_into(self, folder: Path) -> Path:
        """multiverse.md, its figure and data into the report folder being built."""
        return write_report(self.mv, folder)

    def preamble(self) -> str:
        n = len(self.mv.universes)
        at = "" if self.same_design else f" at n = {self.mv.replicates} per condition (not this run's design)"
        return (
            f"Robustness: the verdicts across {n} universes of this experiment's declared assumptions{at}: "
            f"[multiverse.md]({MD_NAME}).\n\n"
        )


def _runs_root(run: RunData) -> Path:
    p = run.path.resolve()
    return p.parents[2] if p.parents[1].name == mvx.MULTIVERSE_DIR else p.parents[1]


def multiverse_for(run: RunData, final: Path) -> MultiverseNote | None:
    """The multiverse of a run's experiment, if one exists at the run's profile: its findings from the runs
    folder (runs/multiverse/<experiment>/findings.json), else from the report being replaced (`final`)."""
    if run.manifest.get("physics_perturbation_m"):  # a perturbed twin is no universe's run (report/stability)
        return None
    for src in (mvx.folder(_runs_root(run), run.experiment) / FINDINGS, final / DATA_NAME):
        if src.is_file():
            mv = load_result(src)
            if mv.profile != run.manifest.get("profile") or CHOSEN not in {u.id for u in mv.universes}:
                continue
            units = [u["unit_id"] for u in run.manifest.get("units", [])]
            theirs = next(u.commit for u in mv.universes if u.id == CHOSEN)
            other = theirs if theirs and theirs != run.manifest.get("git_commit") else None
            return MultiverseNote(mv, mvx.units_hash(units) == mv.chosen_hash, other)
    return None
