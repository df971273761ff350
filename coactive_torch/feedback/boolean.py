"""The boolean user: says only whether the behaviour was good enough."""

from __future__ import annotations

import numpy as np

from coactive_torch.feedback.base import Query, SimulatedUser
from coactive_torch.feedback.types import Feedback, Judgement


class BooleanUser(SimulatedUser):
    """Good iff the shown trajectory's hidden utility is within ``tolerance`` of the optimum.

    Args:
        tolerance: Largest regret U*(y*) − U*(y) still judged good.
    """

    name = "boolean"

    def __init__(self, *, tolerance: float = 2.0) -> None:
        self.tolerance = tolerance

    def respond(self, query: Query, rng: np.random.Generator) -> Feedback:
        """Judge the shown trajectory good if its regret is within the tolerance."""
        regret = query.utility(query.optimal()) - query.utility(query.shown)
        return Judgement(good=bool(regret <= self.tolerance))
