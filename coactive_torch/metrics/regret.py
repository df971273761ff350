"""Average regret REG_T under the user's hidden utility (Shivaswamy & Joachims 2012)."""

from __future__ import annotations

from dataclasses import dataclass, field


@dataclass
class RegretTracker:
    """Running mean of ``U*(y*) - U*(y)`` over interactions.

    Attributes:
        total: Sum of per-interaction regrets.
        count: Number of interactions recorded.
        history: Every recorded regret, in order.
    """

    total: float = 0.0
    count: int = 0
    history: list[float] = field(default_factory=list)

    def add(self, optimal_utility: float, shown_utility: float) -> float:
        """Record one interaction; returns its regret."""
        r = float(optimal_utility) - float(shown_utility)
        self.total += r
        self.count += 1
        self.history.append(r)
        return r

    @property
    def average(self) -> float:
        """REG_T (0 before any interaction)."""
        return self.total / self.count if self.count else 0.0

    def state_dict(self) -> dict:
        """Plain data for checkpoints."""
        return {"total": self.total, "count": self.count, "history": list(self.history)}

    def load_state_dict(self, state: dict) -> None:
        """Restore from :meth:`state_dict`."""
        self.total = float(state["total"])
        self.count = int(state["count"])
        self.history = [float(x) for x in state["history"]]
