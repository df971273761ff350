"""Attribution accuracy: did credit assignment F blame the module that was at fault?

Per correction the harness knows which modules erred (``learning.fault``: ``lang``, ``plan``,
``both`` or ``neither``) and F decided how much each module is updated (its final weights).
F blamed a module when it gave it a positive weight of at least a third of the total: a
0.9 / 0.1 split blames one module, a 0.6 / 0.4 split both; no weight blames neither. A
correction is attributed rightly when the blamed set is the faulty set.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field

LABELS = ("lang", "plan", "both", "neither")
"""Rows (fault) and columns (blame) of the confusion matrix."""
SHARE = 1.0 / 3.0
"""A module is blamed when its share of F's total weight is at least this."""


def blamed(weights: Mapping[str, float]) -> str:
    """The modules F's final weights blame: ``lang``, ``plan``, ``both`` or ``neither``."""
    w_lang, w_plan = (
        max(float(weights.get("lang", 0.0)), 0.0),
        max(float(weights.get("plan", 0.0)), 0.0),
    )
    total = w_lang + w_plan
    if total <= 0.0:
        return "neither"
    lang, plan = w_lang / total >= SHARE, w_plan / total >= SHARE
    return "both" if lang and plan else "lang" if lang else "plan"


@dataclass
class AttributionTally:
    """Counts of (fault, blame) over a run's corrections (checkpointed with the loop).

    Attributes:
        counts: ``counts[fault][blame]``.
    """

    counts: dict[str, dict[str, int]] = field(
        default_factory=lambda: {f: dict.fromkeys(LABELS, 0) for f in LABELS}
    )

    def add(self, fault: str, blame: str) -> bool:
        """Count one correction; returns whether F blamed rightly."""
        if fault not in LABELS or blame not in LABELS:
            raise ValueError(f"labels must be in {LABELS}, got fault={fault!r} blame={blame!r}")
        self.counts[fault][blame] += 1
        return fault == blame

    @property
    def total(self) -> int:
        """Corrections counted."""
        return sum(sum(row.values()) for row in self.counts.values())

    @property
    def accuracy(self) -> float:
        """Fraction attributed rightly (NaN before the first correction)."""
        n = self.total
        return sum(self.counts[f][f] for f in LABELS) / n if n else float("nan")

    def state_dict(self) -> dict:
        """The counts as plain data."""
        return {f: dict(row) for f, row in self.counts.items()}

    def load_state_dict(self, state: Mapping[str, Mapping[str, int]]) -> None:
        """Restore counts saved by :meth:`state_dict`."""
        self.counts = {f: {b: int(state[f][b]) for b in LABELS} for f in LABELS}

    def markdown(self) -> str:
        """F's confusion matrix as Markdown (rows: fault, columns: blame), then the accuracy."""
        head = "| fault \\ blamed | " + " | ".join(LABELS) + " |"
        rule = "|---" * (len(LABELS) + 1) + "|"
        rows = [
            f"| {f} | " + " | ".join(str(self.counts[f][b]) for b in LABELS) + " |" for f in LABELS
        ]
        acc = self.accuracy
        tail = (
            f"accuracy {acc:.3f} over {self.total} corrections" if self.total else "no corrections"
        )
        return "\n".join([head, rule, *rows, "", tail])
