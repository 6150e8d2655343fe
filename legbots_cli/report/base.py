"""The contract between `legbots report` and each experiment's reporter module (the run reader is results.run)."""

from __future__ import annotations

from dataclasses import dataclass, field

from legbots_cli.results.run import RunData

__all__ = ["Finding", "RunData", "Section"]


@dataclass(frozen=True)
class Finding:
    """A paper's qualitative claim and whether the reproduction supports it."""

    claim: str
    source: str  # seed file, table/figure, page
    held: bool | None  # None: not testable with this run
    evidence: str  # the numbers behind the verdict


@dataclass
class Section:
    """What a reporter returns: Markdown (figures referenced relative to the report folder) and metadata."""

    title: str
    markdown: str
    assumptions: list[str] = field(default_factory=list)
    findings: list[Finding] = field(default_factory=list)
