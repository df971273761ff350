"""From run results to rows, means with 95 % confidence intervals, and learning curves."""

from __future__ import annotations

import csv
import json
import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from scipy import stats

CSV_FIELDS = (
    "variant",
    "seed",
    "corrections",
    "ied",
    "ied_raw",
    "end_m",
    "end_success",
    "ndcg@1",
    "ndcg@3",
    "attribution_accuracy",
    "attribution_accuracy_ambiguous",
)
METRICS = ("ied", "ied_raw", "end_m", "end_success", "ndcg@1", "ndcg@3")
ATTRIBUTION_KEYS = ("attribution_accuracy", "attribution_accuracy_ambiguous")
"""Per-run numbers about credit assignment (NaN for a run without decomposed corrections; the
ambiguous one also for a run without any on items tagged ``ambiguous``)."""
RANGES = {
    "ied": (0.0, 100.0),
    "ied_raw": (0.0, math.inf),
    "end_m": (0.0, math.inf),
    "end_success": (0.0, 1.0),
    "ndcg@1": (0.0, 1.0),
    "ndcg@3": (0.0, 1.0),
}


@dataclass(frozen=True)
class RunResult:
    """One finished run.

    Attributes:
        variant: Experiment name.
        seed: Its seed.
        final: Final test metrics (:data:`METRICS`), ``corrections`` and
            :data:`ATTRIBUTION_KEYS`.
        history: Evaluation records (step, corrections, metrics) over training.
        confusion: ``counts[fault][blamed]`` of the run's decomposed corrections (empty if none).
        confusion_ambiguous: The same, over the corrections on items tagged ``ambiguous``.
    """

    variant: str
    seed: int
    final: dict
    history: list[dict]
    confusion: dict = field(default_factory=dict)
    confusion_ambiguous: dict = field(default_factory=dict)


def load_runs(runs_dir: Path) -> list[RunResult]:
    """Every ``result.json`` under ``runs_dir`` (one folder per run)."""
    out = []
    for f in sorted(Path(runs_dir).glob("*/result.json")):
        r = json.loads(f.read_text())
        final = {k: float(r[k]) for k in METRICS}
        final["corrections"] = int(r["corrections"])
        for k in ATTRIBUTION_KEYS:
            final[k] = float(r[k]) if r.get(k) is not None else float("nan")
        out.append(
            RunResult(
                variant=r["name"],
                seed=int(r["seed"]),
                final=final,
                history=r.get("history", []),
                confusion=r.get("attribution_confusion") or {},
                confusion_ambiguous=r.get("attribution_confusion_ambiguous") or {},
            )
        )
    return out


def write_csv(runs: Iterable[RunResult], path: Path) -> None:
    """One row per run: :data:`CSV_FIELDS`."""
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(CSV_FIELDS)
        for r in sorted(runs, key=lambda r: (r.variant, r.seed)):
            extra = [r.final.get(k, float("nan")) for k in ATTRIBUTION_KEYS]
            w.writerow(
                [
                    r.variant,
                    r.seed,
                    r.final["corrections"],
                    *(f"{r.final[m]:.6g}" for m in METRICS),
                    *(f"{x:.6g}" if math.isfinite(x) else "" for x in extra),
                ]
            )


def mean_ci(values: Sequence[float], level: float = 0.95) -> tuple[float, float]:
    """(mean, half-width of the ``level`` Student-t confidence interval).

    Half-width 0 for one value.
    """
    x = np.asarray([v for v in values if math.isfinite(v)], dtype=float)
    if len(x) == 0:
        return float("nan"), float("nan")
    if len(x) == 1:
        return float(x[0]), 0.0
    sem = float(x.std(ddof=1) / math.sqrt(len(x)))
    return float(x.mean()), float(stats.t.ppf(0.5 + level / 2, len(x) - 1) * sem)


def by_variant(runs: Iterable[RunResult]) -> dict[str, list[RunResult]]:
    """Variant → its runs (sorted by seed)."""
    out: dict[str, list[RunResult]] = {}
    for r in runs:
        out.setdefault(r.variant, []).append(r)
    return {k: sorted(v, key=lambda r: r.seed) for k, v in out.items()}


def summary(runs: Sequence[RunResult]) -> dict[str, tuple[float, float]]:
    """Metric → (mean, CI half-width) over seeds."""
    keys = (*METRICS, "corrections", *ATTRIBUTION_KEYS)
    return {m: mean_ci([r.final.get(m, float("nan")) for r in runs]) for m in keys}


def confusion(runs: Iterable[RunResult], *, ambiguous: bool = False) -> dict[str, dict[str, int]]:
    """``counts[fault][blamed]`` summed over ``runs`` (empty if none has any).

    ``ambiguous``: over the corrections on items tagged ``ambiguous`` only.
    """
    out: dict[str, dict[str, int]] = {}
    for r in runs:
        for fault, row in (r.confusion_ambiguous if ambiguous else r.confusion).items():
            for blame, n in row.items():
                out.setdefault(fault, {}).setdefault(blame, 0)
                out[fault][blame] += int(n)
    return out


def accuracy_elsewhere(runs: Iterable[RunResult]) -> float:
    """F's accuracy pooled over the corrections on items not tagged ``ambiguous`` (NaN: none)."""
    from coactive_torch.metrics.attribution import LABELS, AttributionTally

    runs = list(runs)
    every, amb = confusion(runs), confusion(runs, ambiguous=True)
    rest = {
        f: {b: every.get(f, {}).get(b, 0) - amb.get(f, {}).get(b, 0) for b in LABELS}
        for f in LABELS
    }
    return AttributionTally(counts=rest).accuracy


def curve(
    runs: Sequence[RunResult], metric: str, points: int = 25
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(cumulative corrections grid, mean, CI half-width) of ``metric`` over seeds.

    Each seed's evaluations are interpolated onto a common grid of cumulative corrections
    up to the smallest final count among the seeds (so every point averages all seeds).
    """
    hists = [r.history for r in runs if len(r.history) >= 2]
    if not hists:
        return np.zeros(0), np.zeros(0), np.zeros(0)
    top = min(h[-1]["corrections"] for h in hists)
    grid = np.linspace(0, top, points) if top > 0 else np.zeros(1)
    ys = []
    for h in hists:
        xs = np.array([e["corrections"] for e in h], dtype=float)
        vs = np.array([e[metric] for e in h], dtype=float)
        # Several evaluations can share a correction count (no feedback in between): keep the last.
        uniq, idx = np.unique(xs[::-1], return_index=True)
        ys.append(np.interp(grid, uniq, vs[::-1][idx]))
    y = np.array(ys)
    mean = y.mean(0)
    if len(ys) > 1:
        half = stats.t.ppf(0.975, len(ys) - 1) * y.std(0, ddof=1) / math.sqrt(len(ys))
    else:
        half = np.zeros_like(mean)
    return grid, mean, half
