"""Which runs make up the study, and how its tables group them."""

from __future__ import annotations

TABLE1 = ("baseline", "boolean", "random", "expert", "coactive")
"""The paper's Table 1 rows (plus random corrections, the learning curves' other baseline)."""
ABLATIONS = ("coactive", "ablation_nolang", "ablation_noplan")
NOISE = ("coactive", "noise10", "noise15")
ATTRIBUTION = ("heuristic_only", "learned_only", "coactive")
CURVES = ("coactive", "boolean", "random", "expert")
"""Variants drawn in the learning-curve figures (the paper's Figures 2-3)."""
ALL = (
    "baseline",
    "boolean",
    "random",
    "expert",
    "coactive",
    "ablation_nolang",
    "ablation_noplan",
    "noise10",
    "noise15",
    "heuristic_only",
    "learned_only",
)

TYPICAL_S = {
    "boolean": 39,
    "random": 22,
    "noise10": 19,
    "noise15": 19,
    "coactive": 18,
    "heuristic_only": 16,
    "ablation_noplan": 15,
    "learned_only": 14,
    "ablation_nolang": 13,
    "expert": 12,
    "baseline": 1.5,
}
"""Typical seconds per run of each variant in a sweep worker.

Measured with 2 cores busy; a worker's later runs reuse its scene contexts, and a baseline run
replays remembered pools, groundings and evaluations. The sweep starts the long ones first.
"""


def sweep_order(variants: tuple[str, ...] | list[str]) -> list[str]:
    """``variants`` longest first (unknown ones first of all), so no long run is left for the end.

    With parallel workers the study ends when its last run does; starting with the long runs
    leaves short ones to fill the workers' tails (longest-processing-time-first scheduling).
    """
    return sorted(variants, key=lambda v: -TYPICAL_S.get(v, float("inf")))


LABELS = {
    "baseline": "Baseline (no feedback)",
    "boolean": "Boolean feedback",
    "random": "Random corrections",
    "expert": "Expert feedback",
    "coactive": "Co-active feedback",
    "ablation_nolang": "Co-active, no language updates",
    "ablation_noplan": "Co-active, no planning updates",
    "noise10": "Co-active, 10 % adversarial",
    "noise15": "Co-active, 15 % adversarial",
    "heuristic_only": "Heuristic attribution",
    "learned_only": "Learned attribution",
}
ATTRIBUTION_LABELS = {
    "heuristic_only": "Heuristic only",
    "learned_only": "Learned only",
    "coactive": "Combined (default)",
}

PAPER_TABLE1 = {
    # The paper's Table 1 (its IED/END columns are improvements in %, not our scores).
    "baseline": {"ied": 9.98, "end": 3.79, "ndcg": 0.60},
    "boolean": {"ied": 18.32, "end": 13.57, "ndcg": 0.65},
    "expert": {"ied": 32.41, "end": 29.83, "ndcg": 0.89},
    "coactive": {"ied": 30.21, "end": 27.09, "ndcg": 0.79},
}
