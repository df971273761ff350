"""A simulated user's persona: the hidden path weights θ* their utility scores trajectories with."""

from __future__ import annotations

from collections.abc import Mapping

import torch

from coactive_torch.errors import DataError
from coactive_torch.planning.cost.plan_cost import weights_to_tensor


def persona_weights(*, name: str, theta: Mapping[str, float]) -> torch.Tensor:
    """θ* (F,) of a persona (``conf/persona/NAME.yaml``).

    Plan feature name → weight, 0 for the rest.

    Raises:
        DataError: naming the persona's file and the unknown feature.
    """
    try:
        return weights_to_tensor(dict(theta))
    except ValueError as exc:
        raise DataError(f"conf/persona/{name}.yaml", "theta", str(exc)) from None
