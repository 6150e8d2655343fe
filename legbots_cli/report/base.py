"""The contract between `legbots report` and each experiment's reporter module (the run reader is results.run)."""

from __future__ import annotations

from dataclasses import dataclass, field

from legbots_cli.report.verdicts import Verdict, finding_text
from legbots_cli.results.run import RunData

__all__ = ["Finding", "RunData", "Section"]


@dataclass(frozen=True)
class Finding:
    """A paper's qualitative claim and whether the reproduction supports it."""

    claim: str
    source: str  # seed file, table/figure, page
    held: bool | None  # None: not testable at this n (no data of this size could pass the test)
    evidence: str  # the numbers behind the verdict
    verdict: Verdict | None = None  # the four-way verdict; when given it decides what is printed, not `held`

    def text(self) -> str:
        """The verdict as printed in reports and the README."""
        return finding_text(self.held, self.verdict)


@dataclass
class Section:
    """What a reporter returns: Markdown (figures referenced relative to the report folder) and metadata."""

    title: str
    markdown: str
    assumptions: list[str] = field(default_factory=list)
    findings: list[Finding] = field(default_factory=list)
    summary: str = ""  # short Markdown for the README's results block (figures relative to the report folder)
