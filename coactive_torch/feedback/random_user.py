"""A user whose corrections are random edits: drags with no regard for what is better."""

from __future__ import annotations

import numpy as np
import torch

from coactive_torch.feedback.base import Query, SimulatedUser
from coactive_torch.feedback.edits import drag_stop, drag_waypoint
from coactive_torch.feedback.types import Correction, Feedback
from coactive_torch.world.trajectory import Trajectory


def random_edit(
    trajectory: Trajectory, rng: np.random.Generator, *, scale: float = 0.7
) -> Trajectory:
    """Drag a random stop or waypoint by a Gaussian displacement of ``scale`` metres."""
    delta = torch.as_tensor(rng.normal(0.0, scale, size=2), dtype=trajectory.q.dtype)
    inner = [i for i in range(1, trajectory.num_waypoints) if i not in trajectory.keyframes]
    if inner and rng.random() < 0.5:
        return drag_waypoint(trajectory, int(rng.choice(inner)), delta)
    return drag_stop(trajectory, int(rng.integers(trajectory.num_segments)), delta)


class RandomUser(SimulatedUser):
    """Returns a randomly edited trajectory as if it were a correction.

    Args:
        scale: Standard deviation (m) of the random drag.
    """

    name = "random"

    def __init__(self, *, scale: float = 0.7) -> None:
        self.scale = scale

    def respond(self, query: Query, rng: np.random.Generator) -> Feedback:
        """Return a random edit of the shown trajectory (nothing for a single waypoint)."""
        if query.shown.num_waypoints < 2:
            return None
        return Correction(trajectory=random_edit(query.shown, rng, scale=self.scale).detach())
