"""Learning-curve figures (the paper's Figures 2-3).

Test IED and END against cumulative corrections.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

from coactive_torch.experiments.aggregate import RunResult, by_variant, curve
from coactive_torch.experiments.variants import LABELS
from coactive_torch.world.render import save_figure

COLOURS = {
    "coactive": "#2ca02c",
    "boolean": "#1f77b4",
    "random": "#7f7f7f",
    "expert": "#d62728",
    "baseline": "#000000",
}
YLABEL = {
    "ied": "test IED (higher is better)",
    "end_m": "test END, m (lower is better)",
    "end_success": "test END success rate",
    "ndcg@1": "test nDCG@1",
}


def learning_curve(
    runs: Sequence[RunResult], variants: Sequence[str], metric: str, out: Path
) -> Path:
    """Mean over seeds with a 95 % confidence band, one line per variant; writes ``out`` (PNG)."""
    groups = by_variant(runs)
    fig, ax = plt.subplots(figsize=(6.0, 4.0), dpi=130)
    for v in variants:
        if v not in groups:
            continue
        x, m, h = curve(groups[v], metric)
        if len(x) == 0:
            continue
        c = COLOURS.get(v)
        ax.plot(x, m, color=c, lw=1.8, label=f"{LABELS.get(v, v)} (n={len(groups[v])})")
        ax.fill_between(x, m - h, m + h, color=c, alpha=0.18, lw=0)
    ax.set_xlabel("cumulative user feedback (corrections / judgements / demonstrations)")
    ax.set_ylabel(YLABEL.get(metric, metric))
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    ax.set_title(f"{metric}: mean over seeds, 95 % confidence band", fontsize=9)
    return save_figure(fig, out)
