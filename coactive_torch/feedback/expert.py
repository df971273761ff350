"""The expert: the optimal output of every module (the per-module supervision upper bound)."""

from __future__ import annotations

import numpy as np

from coactive_torch.feedback.base import Query, SimulatedUser
from coactive_torch.feedback.types import Demonstration, Feedback


class ExpertUser(SimulatedUser):
    """Returns the gold sequence and the user's optimal trajectory for it.

    This is the only user whose feedback carries gold labels; it exists to measure how
    close co-active learning comes to module-wise supervision.
    """

    name = "expert"

    def respond(self, query: Query, rng: np.random.Generator) -> Feedback:
        """Demonstrate the gold sequence with its optimal trajectory."""
        return Demonstration(sequence=query.instruction.gold_sequence, trajectory=query.optimal())
