"""Golden checks that another CPU cannot break and a real regression does: paired agreement and paired shift tests.

A golden case (tests/golden/<case>/) is a small experiment, its committed result tables, and a `golden.yaml`
stating, per metric, how the rerun is compared with the committed tables (the design: tests/golden/README.md):

- rows are paired by their identity (unit index, episode / trial / iteration / walk): the same seed on both sides;
- **agreement**: a pair agrees when |new - golden| <= atol + rtol |golden| (NaN agrees with NaN). The share of
  agreeing pairs must be at least `min_share`. PyBullet's last-digit differences between CPUs leave most pairs of a
  robust quantity (a reward, a time to target) within a physical tolerance; a changed mechanism moves most of them;
- **shift**: where the metric has a stated minimal effect `min_effect` (in the metric's unit), a two-sided
  Wilcoxon signed-rank test on the paired differences. It fails when Holm's adjusted p (over the case's shift
  tests) is below `alpha` *and* the Hodges-Lehmann shift exceeds `min_effect`. Last-digit noise, however far
  learning or walking amplify it, moves the pairs both ways (a symmetric difference); a regression moves them one
  way. A shift test that no data could fail at the case's n (smallest p >= alpha) is reported as such.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from legbots_cli.config.errors import ConfigError
from legbots_cli.config.strict_yaml import parse, read_text
from legbots_cli.results.multiplicity import holm
from legbots_cli.results.run import RunData

PAIR_KEYS: tuple[str, ...] = ("unit_index", "episode", "trial", "iteration", "walk", "step")
NOT_METRICS: frozenset[str] = frozenset({"unit_id", "replicate", "seed", *PAIR_KEYS})


@dataclass(frozen=True)
class MetricRule:
    """How one metric of a golden case is compared (units are the metric's own)."""

    atol: float = 0.0
    rtol: float = 0.0
    min_share: float = 1.0  # share of paired rows that must agree within atol + rtol |golden|
    min_effect: float | None = None  # smallest shift that counts as a regression (None: no shift test)


@dataclass(frozen=True)
class GoldenSpec:
    """A golden case's comparison design (golden.yaml)."""

    tables: tuple[str, ...]
    alpha: float = 0.01  # family-wise level of the case's shift tests (Holm)
    default: MetricRule = MetricRule()
    metrics: dict[str, MetricRule] = field(default_factory=dict)  # "table.metric" -> rule

    def rule(self, table: str, metric: str) -> MetricRule:
        """The metric's own rule, else the case default."""
        return self.metrics.get(f"{table}.{metric}", self.default)


def _rule(raw: Any, where: str, base: MetricRule) -> MetricRule:
    if not isinstance(raw, dict):
        raise ConfigError(f"{where}: expected a mapping of atol, rtol, min_share, min_effect")
    unknown = set(raw) - {"atol", "rtol", "min_share", "min_effect"}
    if unknown:
        raise ConfigError(f"{where}: unknown keys {sorted(unknown)}")
    merged = {**base.__dict__, **raw}
    rule = MetricRule(
        atol=float(merged["atol"]),
        rtol=float(merged["rtol"]),
        min_share=float(merged["min_share"]),
        min_effect=None if merged["min_effect"] is None else float(merged["min_effect"]),
    )
    if rule.atol < 0 or rule.rtol < 0 or not 0.0 <= rule.min_share <= 1.0:
        raise ConfigError(f"{where}: atol, rtol >= 0 and 0 <= min_share <= 1 required")
    return rule


def load_spec(path: Path) -> GoldenSpec:
    """Read and check a golden.yaml (the project's strict YAML reader: a repeated key is refused)."""
    _, raw = parse(path, read_text(path))
    if not isinstance(raw, dict) or "tables" not in raw:
        raise ConfigError("a golden spec needs 'tables'", file=str(path))
    default = _rule(raw.get("default", {}), f"{path}: default", MetricRule())
    metrics = {str(k): _rule(v, f"{path}: metrics.{k}", default) for k, v in (raw.get("metrics") or {}).items()}
    alpha = float(raw.get("alpha", 0.01))
    if not 0.0 < alpha < 1.0:
        raise ConfigError(f"{path}: alpha must be in (0, 1)")
    return GoldenSpec(tables=tuple(raw["tables"]), alpha=alpha, default=default, metrics=metrics)


def hodges_lehmann(d: np.ndarray) -> float:
    """Hodges-Lehmann estimate of the centre of paired differences: median of the Walsh averages."""
    d = np.asarray(d, float)
    if d.size == 0:
        return math.nan
    i, j = np.triu_indices(d.size)
    return float(np.median((d[i] + d[j]) / 2.0))


def signed_rank_p(d: np.ndarray) -> tuple[float, float]:
    """Two-sided Wilcoxon signed-rank p of paired differences d (zeros dropped) and the smallest p any data could
    give at this many pairs (2 / 2^n: every pair moved the same way)."""
    d = np.asarray(d, float)
    p_min = min(1.0, 2.0 * 0.5**d.size) if d.size else math.nan
    nz = d[d != 0]
    if nz.size == 0:
        return 1.0, p_min
    from scipy.stats import wilcoxon  # imported on use: scipy.stats costs every CLI start ~1 s

    return float(wilcoxon(nz, alternative="two-sided").pvalue), p_min


def _paired(new: pd.DataFrame, ref: pd.DataFrame) -> tuple[pd.DataFrame, list[str]]:
    keys = [k for k in PAIR_KEYS if k in new.columns and k in ref.columns]
    if not keys:
        raise ConfigError("golden tables share no identity column to pair rows on")
    return new.merge(ref, on=keys, how="outer", suffixes=("_new", "_ref"), indicator=True), keys


def check_golden(new: Path, golden: Path, spec: GoldenSpec) -> pd.DataFrame:
    """One row per (table, metric): pairs, agreement share, shift (HL), Wilcoxon p, Holm p, ok, why."""
    rn, rg = RunData(new), RunData(golden)
    rows: list[dict[str, Any]] = []
    for name in spec.tables:
        if not (rn.has_table(name) and rg.has_table(name)):
            rows.append({"table": name, "metric": "(table)", "ok": False, "why": "table missing"})
            continue
        a, b = rn.table(name), rg.table(name)
        merged, _ = _paired(a, b)
        both = (merged["_merge"] == "both").to_numpy()
        metrics = [
            c
            for c in b.columns
            if c in a.columns and c not in NOT_METRICS and b[c].dtype.kind in "fiub" and a[c].dtype.kind in "fiub"
        ]
        for m in metrics:
            rule = spec.rule(name, m)
            x = merged[f"{m}_new"].astype("float64").to_numpy()
            y = merged[f"{m}_ref"].astype("float64").to_numpy()
            nan_x, nan_y = np.isnan(x), np.isnan(y)
            with np.errstate(invalid="ignore"):
                close = np.abs(x - y) <= rule.atol + rule.rtol * np.abs(y)
            agree = both & ((nan_x & nan_y) | (~nan_x & ~nan_y & close))
            n_pairs = len(merged)
            share = float(agree.sum()) / n_pairs if n_pairs else math.nan
            fin = both & ~nan_x & ~nan_y & np.isfinite(x) & np.isfinite(y)
            d = x[fin] - y[fin]
            p, p_min = signed_rank_p(d) if rule.min_effect is not None else (math.nan, math.nan)
            rows.append(
                {
                    "table": name,
                    "metric": m,
                    "pairs": n_pairs,
                    "unpaired": int((~both).sum()),
                    "share": share,
                    "min_share": rule.min_share,
                    "shift": hodges_lehmann(d) if d.size else math.nan,
                    "min_effect": rule.min_effect,
                    "p": p,
                    "p_min": p_min,
                }
            )
    tested = [i for i, r in enumerate(rows) if r.get("min_effect") is not None and np.isfinite(r.get("p", math.nan))]
    adj = holm([rows[i]["p"] for i in tested])
    for r in rows:
        r.setdefault("p_holm", math.nan)
    for i, pa in zip(tested, adj, strict=True):
        rows[i]["p_holm"] = pa
    for r in rows:
        if "why" in r:
            continue
        why = []
        if not r["share"] >= r["min_share"]:
            why.append(f"agreement {r['share']:.2f} < {r['min_share']:.2f}")
        if np.isfinite(r["p_holm"]) and r["p_holm"] < spec.alpha and abs(r["shift"]) > float(r["min_effect"]):
            why.append(f"shift {r['shift']:.3g} beyond {r['min_effect']:g} (Holm p {r['p_holm']:.2g})")
        r["ok"] = not why
        r["why"] = "; ".join(why)
    return pd.DataFrame(rows)


def untestable_shift_checks(df: pd.DataFrame, alpha: float) -> list[str]:
    """Metrics whose shift test no data could fail at this n (its smallest p is not below alpha)."""
    if "p_min" not in df:
        return []
    bad = df[df["min_effect"].notna() & ~(df["p_min"] < alpha)]
    return [f"{r.table}.{r.metric}" for r in bad.itertuples()]
