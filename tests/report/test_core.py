"""The shared report core: smallest achievable p, verdicts, order-statistic intervals, citations, routing, README."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

from legbots_cli.report import rank_tests as rt
from legbots_cli.report.builder import README_BEGIN, README_END, default_out, readme_results, update_readme
from legbots_cli.report.paper import citation, references_md
from legbots_cli.report.stats import fmt_ci, median_ci
from legbots_cli.report.verdicts import NOT_TESTABLE, all_of, by_interval, by_test, label


def test_smallest_achievable_p_is_exact() -> None:
    assert rt.min_p_mann_whitney(3, 3) == pytest.approx(0.05)
    assert rt.min_p_fisher(3, 3) == pytest.approx(0.05)
    assert rt.min_p_wilcoxon(3) == pytest.approx(0.125)
    assert rt.min_p_mann_whitney(10, 10) == pytest.approx(1 / 184756)
    assert rt.min_p_spearman(np.repeat([0.25, 0.5], 2)) == pytest.approx(2 * 2 / 24)
    # complete separation at 3 vs 3 reaches exactly the smallest p, which is not below 0.05
    t = rt.less(np.array([9.0, 9.1, 9.2]), np.array([21.0, 21.4, 22.0]))
    assert t.p_value == pytest.approx(0.05) and by_test(t) is None and label(by_test(t)) == NOT_TESTABLE


def test_tied_signed_rank_p_is_scipys_permutation_p() -> None:
    """The exact tied path of paired_less gives scipy.stats.wilcoxon's p (its enumerated permutation test) bit for
    bit on tied differences of mixed signs, sizes 2 to 7; and by hand: 12 equal negative differences give R+ = 0,
    which 1 of the 2^12 sign flips reaches."""
    from scipy.stats import wilcoxon

    rng = np.random.default_rng(7)
    cases = [rng.choice([-3.0, -2, -1.5, -1, -0.5, 0.5, 1, 1.5, 2, 3], int(rng.integers(2, 8))) for _ in range(40)]
    cases = [d for d in cases if np.unique(np.abs(d)).size < d.size]
    assert len(cases) >= 20
    for d in cases:
        assert rt.signed_rank_less_tied(d) == float(wilcoxon(d, alternative="less").pvalue), d
    assert rt.signed_rank_less_tied(np.full(12, -2.0)) == 0.5**12 and rt.signed_rank_less_tied(np.full(12, 2.0)) == 1
    assert rt.paired_less(np.zeros(12), np.full(12, 2.0)).p_value == 0.5**12  # tied: the exact path
    with pytest.raises(ValueError):
        rt.signed_rank_less_tied(np.array([1.0, 0.0, 1.0]))


def test_verdicts_held_not_reproduced_untestable() -> None:
    fast, slow = np.arange(6.0), np.arange(6.0) + 10
    assert by_test(rt.less(fast, slow)) is True
    assert by_test(rt.less(slow, fast)) is False
    assert by_test(rt.paired_less(np.arange(8.0), np.arange(8.0) + 1)) is True
    assert by_test(rt.paired_less(np.arange(3.0), np.arange(3.0) + 1)) is None
    assert by_test(rt.more_often(np.ones(8, bool), np.zeros(8, bool))) is True
    assert by_test(rt.more_often(np.zeros(8, bool), np.ones(8, bool))) is False
    assert all_of([True, None]) is None and all_of([True, False, None]) is False and all_of([True, True]) is True
    assert by_interval(math.nan, math.nan, above=0) is None and by_interval(1.0, 2.0, above=0) is True


def test_not_reached_ranks_slowest() -> None:
    assert rt.less(np.array([1.0, 2, 3, 4, 5, 6]), np.array([7.0, 8, 9, np.inf, np.inf, np.inf])).p_value < 0.01


def test_median_interval_needs_six_values() -> None:
    assert all(math.isnan(v) for v in median_ci(np.arange(5.0))[1:])
    assert median_ci(np.arange(6.0)) == (2.5, 0.0, 5.0)
    assert median_ci(np.arange(30.0))[1:] == (9.0, 20.0)
    assert fmt_ci(*median_ci([1.0, 2.0, 3.0])) == "2.00 (n < 6: no interval)"
    assert fmt_ci(*median_ci([1.0])) == "1.00 (n < 6: no interval)"


def test_citations_name_authors_title_venue_year() -> None:
    c = citation("001_35fba935060f4212.txt")
    assert "Wicaksono" in c and "Behaviors Coordination" in c and "TELKOMNIKA" in c and "2011" in c
    refs = references_md("see 003_0efb416e21d204ad.txt, section 5.2 and 001_35fba935060f4212.txt")
    assert refs.index("Hexapod") < refs.index("TELKOMNIKA") and "Sharif University" in refs


def test_quick_reports_never_go_over_the_paper_reports() -> None:
    assert default_out("paper") == Path("reports")
    assert default_out("quick") == Path("reports") / "quick"


def _report(root: Path, name: str, profile: str, text: str) -> None:
    d = root / name
    d.mkdir(parents=True)
    (d / "summary.md").write_text(text)
    (d / "report.json").write_text(json.dumps({"profile": profile, "run_id": "r1"}))


def test_readme_block_is_generated_from_paper_reports_only(tmp_path: Path) -> None:
    reports = tmp_path / "reports"
    _report(reports, "table1_coordination", "paper", "### Table 1\n\n| a |\n\n![t](trajectories.png)")
    _report(reports, "table2_learning_rate", "quick", "### quick numbers")
    block = readme_results(reports)
    assert "![t](reports/table1_coordination/trajectories.png)" in block and "quick numbers" not in block
    readme = tmp_path / "README.md"
    readme.write_text(f"intro\n{README_BEGIN}\nstale 16 / 29 / 68 %\n{README_END}\nrest\n")
    assert update_readme(readme, reports)
    text = readme.read_text()
    assert "stale" not in text and "### Table 1" in text and text.startswith("intro") and text.endswith("rest\n")


def test_readme_results_match_the_committed_reports() -> None:
    """The README's numbers come from the committed (paper-profile) reports: its block is exactly what they give."""
    root = Path(__file__).resolve().parents[2]
    text = (root / "README.md").read_text(encoding="utf-8")
    block = text[text.index(README_BEGIN) + len(README_BEGIN) : text.index(README_END)]
    assert block == "\n" + readme_results(root / "reports")


def test_index_says_which_profile(tmp_path: Path) -> None:
    from legbots_cli.report.builder import write_index

    _report(tmp_path / "paper", "a", "paper", "x")
    (tmp_path / "paper" / "a" / "index.md").write_text("# a")
    assert "This folder is the paper profile" in write_index(tmp_path / "paper").read_text()
    _report(tmp_path / "quick", "a", "quick", "x")
    (tmp_path / "quick" / "a" / "index.md").write_text("# a")
    assert "not the paper profile" in write_index(tmp_path / "quick").read_text()
