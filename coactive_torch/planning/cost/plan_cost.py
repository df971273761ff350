"""θ_plan: the planner's linear trajectory cost C(τ; θ) = θ·ψ(τ) (PlanIt's scoring function).

As in PlanIt (Jain, Sharma, Joachims, Saxena, ISRR 2015) the cost is linear in the
features, so the co-active update Δθ = ∇θU(ȳ) − ∇θU(y) = ψ(y) − ψ(ȳ) moves the weights
toward what the user's correction shows, and re-ranking cached candidates under new
weights is one matrix product.
"""

from __future__ import annotations

from collections.abc import Mapping

import torch
from torch import nn

from coactive_torch.planning.cost.features import FEATURE_INDEX, FEATURE_NAMES, NUM_FEATURES

DEFAULT_WEIGHTS: Mapping[str, float] = {
    "length": 1.0,
    "obstacle_proximity": 2.0,
    "smoothness": 0.3,
    "rotation": 0.05,
    "arm_motion": 0.05,
}
"""The engineering default: short, clear of furniture, a little smooth; blind to people."""


class PlanCost(nn.Module):
    """C(τ; θ) = θ·ψ(τ) with θ a torch parameter over :data:`FEATURE_NAMES`.

    Args:
        theta: (F,) initial weights (default :data:`DEFAULT_WEIGHTS`, others 0).
    """

    def __init__(self, theta: torch.Tensor | None = None) -> None:
        super().__init__()
        if theta is None:
            theta = weights_to_tensor(DEFAULT_WEIGHTS)
        theta = torch.as_tensor(theta, dtype=torch.float32).detach().clone().reshape(-1)
        if theta.shape != (NUM_FEATURES,):
            raise ValueError(
                f"theta must have {NUM_FEATURES} entries ({', '.join(FEATURE_NAMES)}), got "
                f"{tuple(theta.shape)}"
            )
        if not torch.isfinite(theta).all():
            raise ValueError("theta has a non-finite entry")
        self.theta = nn.Parameter(theta)

    @classmethod
    def from_dict(cls, weights: Mapping[str, float], *, default: float = 0.0) -> PlanCost:
        """A cost from ``{feature_name: weight}`` (unnamed features get ``default``)."""
        return cls(weights_to_tensor(weights, default=default))

    def to_dict(self) -> dict[str, float]:
        """``{feature_name: weight}``."""
        return {n: float(v) for n, v in zip(FEATURE_NAMES, self.theta.detach(), strict=True)}

    @staticmethod
    def projected(theta: torch.Tensor) -> torch.Tensor:
        """Π(θ) = max(θ, 0): the feasible set of :meth:`project_` (for a tentative θ')."""
        return theta.clamp(min=0.0)

    def project_(self) -> PlanCost:
        """Clamp θ to θ ≥ 0 in place (after an update).

        Every feature is a cost (≥ 0, higher is worse), so a negative weight would reward
        it — e.g. spinning on the spot for a negative ``rotation`` — and the ranking would
        drift to degenerate candidates; the projection keeps θ in the cone every
        preference lives in (projected perceptron).
        """
        with torch.no_grad():
            self.theta.copy_(self.projected(self.theta))
        return self

    def forward(self, psi: torch.Tensor) -> torch.Tensor:
        """Costs (...,) of features ``psi: (..., F)``."""
        return (psi * self.theta.to(psi.dtype)).sum(-1)

    def extra_repr(self) -> str:
        """The non-zero weights, for ``repr``."""
        nz = {n: round(v, 3) for n, v in self.to_dict().items() if v != 0.0}
        return f"theta={nz}"


def weights_to_tensor(weights: Mapping[str, float], *, default: float = 0.0) -> torch.Tensor:
    """(F,) tensor from ``{feature_name: weight}``.

    Raises:
        ValueError: naming an unknown feature.
    """
    theta = torch.full((NUM_FEATURES,), float(default))
    for name, w in weights.items():
        if name not in FEATURE_INDEX:
            raise ValueError(f"unknown plan feature {name!r} (known: {', '.join(FEATURE_NAMES)})")
        theta[FEATURE_INDEX[name]] = float(w)
    return theta
