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

SHARING_ORDER = (
    "coactive",
    "heuristic_only",
    "learned_only",
    "noise10",
    "noise15",
    "ablation_noplan",
    "ablation_nolang",
    "boolean",
    "random",
    "expert",
    "baseline",
)
"""The order in which one seed's runs follow each other in a sweep worker.

The co-active variants differ only in what the learner does with a correction (attribution)
or in a few of the corrections (noise): for long stretches they show the same trajectories
and get the same answers, which the worker's process-wide memos (groundings, evaluations,
the simulated user's ranked edits) then compute once. Co-active comes first because the
others repeat most of it.
"""


def sweep_order(variants: tuple[str, ...] | list[str]) -> list[str]:
    """``variants`` in :data:`SHARING_ORDER`; variants it does not name come after, as given."""
    rank = {v: i for i, v in enumerate(SHARING_ORDER)}
    return sorted(variants, key=lambda v: rank.get(v, len(rank)))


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
