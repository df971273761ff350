"""The learned attribution network: which module a correction is about.

A small MLP over features of the deviation between shown and corrected behaviour
predicts, per module, the probability that the module's inferred target will pass the
consistency check (i.e. that the module is responsible). It is trained online, one
step per correction, on the consistency-check outcomes — the only supervision F has —
so over time it learns which kinds of deviations implicate language and which
planning (cf. the paper's §3: "over time the system learns to attribute errors more
accurately"; credit assignment as learned blame in the spirit of Sutton 1984).
"""

from __future__ import annotations

from dataclasses import dataclass

import torch
from torch import nn

from coactive_torch.attribution.edit_geometry import GEOMETRY_FEATURE_NAMES

FEATURE_NAMES: tuple[str, ...] = (
    "endpoint_shift",  # largest displacement of a matched stop (m)
    "target_change",  # 1 if φ inferred a different object/relation/step
    "num_symbolic_edits",  # how many symbolic edits φ inferred
    "path_shape_change",  # mean displacement of non-stop waypoints (m)
    "parse_margin",  # grounding score gap top-1 vs top-2 (clipped)
    "plan_cost_margin",  # mean cost gap chosen vs next candidate over segments (clipped)
    "stops_added_removed",  # |#stops(ȳ) - #stops(y)|
)
MODULES: tuple[str, ...] = ("lang", "plan")
INPUTS = ("deviation", "geometry")
"""Input sets: the deviation features alone, or with the drag's geometry relative to the scene's
objects (:data:`GEOMETRY_FEATURE_NAMES` appended)."""


def feature_names(inputs: str = "deviation") -> tuple[str, ...]:
    """The network's input features for input set ``inputs`` (one of :data:`INPUTS`)."""
    if inputs not in INPUTS:
        raise ValueError(f"attribution.network_inputs must be one of {INPUTS}, got {inputs!r}")
    return FEATURE_NAMES + (GEOMETRY_FEATURE_NAMES if inputs == "geometry" else ())


@dataclass(frozen=True)
class DeviationFeatures:
    """The network's input for one correction.

    Attributes:
        values: (len(feature_names(inputs)),) feature vector.
    """

    values: torch.Tensor


class AttributionNetwork(nn.Module):
    """MLP: deviation features (F,) → responsibility probabilities (2,) for (lang, plan).

    Args:
        hidden: Hidden units.
        lr: Learning rate of its online Adam optimiser.
        seed: Initialisation seed.
        inputs: Its input set (:data:`INPUTS`).
    """

    def __init__(
        self, *, hidden: int = 16, lr: float = 0.02, seed: int = 0, inputs: str = "deviation"
    ) -> None:
        super().__init__()
        self.inputs = inputs
        gen = torch.Generator().manual_seed(seed)
        self.net = nn.Sequential(
            nn.Linear(len(feature_names(inputs)), hidden),
            nn.Tanh(),
            nn.Linear(hidden, len(MODULES)),
        )
        with torch.no_grad():
            for p in self.net.parameters():
                p.copy_(torch.randn(p.shape, generator=gen) * 0.3)
            # Start undecided: both modules equally likely to blame.
            self.net[-1].bias.zero_()
        self.optimizer = torch.optim.Adam(self.net.parameters(), lr=lr)
        self.steps = 0

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        """Responsibility probabilities: x (..., F) → (..., 2)."""
        return torch.sigmoid(self.net(x))

    def predict(self, features: DeviationFeatures) -> dict[str, float]:
        """Module → probability it is responsible."""
        with torch.no_grad():
            p = self(features.values.float())
        return {m: float(v) for m, v in zip(MODULES, p, strict=True)}

    def train_step(self, features: DeviationFeatures, outcomes: dict[str, bool]) -> float:
        """One online step on the consistency outcomes of the modules that had a candidate.

        Args:
            features: The correction's deviation features.
            outcomes: Module → whether its inferred target passed the consistency check
                (modules without a candidate are left out).

        Returns:
            The binary cross-entropy before the step (0 if there was nothing to learn).
        """
        mask = torch.tensor([m in outcomes for m in MODULES], dtype=torch.float32)
        if mask.sum() == 0:
            return 0.0
        target = torch.tensor([float(outcomes.get(m, False)) for m in MODULES])
        logits = self.net(features.values.float())
        loss = (
            nn.functional.binary_cross_entropy_with_logits(logits, target, reduction="none") * mask
        ).sum() / mask.sum()
        self.optimizer.zero_grad()
        loss.backward()
        self.optimizer.step()
        self.steps += 1
        return float(loss.detach())

    def get_extra_state(self) -> dict:
        """Optimiser state and step count travel with the state dict."""
        return {"optimizer": self.optimizer.state_dict(), "steps": self.steps}

    def set_extra_state(self, state: dict) -> None:
        """Restore the optimizer state and step count saved by :meth:`get_extra_state`."""
        self.optimizer.load_state_dict(state["optimizer"])
        self.steps = int(state["steps"])
