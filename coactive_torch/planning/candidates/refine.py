"""Gradient refinement of a chosen candidate under the learned cost, keeping it collision-free.

The features are differentiable torch functions of the waypoints, so a sampled
candidate can be polished by descending C(τ; θ) = θ·ψ(τ) with respect to its
base-phase waypoints (PlanIt's cost is a function of the whole trajectory; Jain et al.
IJRR 2015 re-rank sampled trajectories, this adds local improvement). Only the
interior waypoints of the base phase move, only in (x, y); the start, the stop and the
arm keep their values. A step is taken only if every moved waypoint and every motion
between consecutive waypoints stays valid on the planner's grid (see
:class:`~coactive_torch.planning.validity.base.BaseValidity`); otherwise the step is halved
(backtracking).
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import torch

from coactive_torch.planning.config import PlannerConfig
from coactive_torch.planning.cost.features import segment_features
from coactive_torch.planning.cost.plan_cost import PlanCost
from coactive_torch.planning.validity.base import make_base_validity
from coactive_torch.planning.workspace import PlanningWorkspace
from coactive_torch.world.stops import GRIPPER_CLOSED_BELOW


@dataclass(frozen=True)
class Refinement:
    """Outcome of :func:`refine_segment`.

    Attributes:
        q: (T, 9) refined waypoints.
        cost_before: Cost of the input.
        cost_after: Cost of the output (≤ ``cost_before``).
        steps: Accepted gradient steps.
    """

    q: torch.Tensor
    cost_before: float
    cost_after: float
    steps: int


def refine_segment(
    ws: PlanningWorkspace,
    q: torch.Tensor,
    cost: PlanCost,
    cfg: PlannerConfig,
    *,
    held: str | None = None,
    focus: torch.Tensor | None = None,
    iterations: int = 10,
    step: float = 0.05,
) -> Refinement:
    """Descend the cost of one segment ``q: (T, 9)`` in its base-phase (x, y) waypoints.

    Args:
        ws: The scene's planning workspace.
        q: (T, 9) a candidate segment in the :class:`PlannerConfig` layout.
        cost: θ_plan.
        cfg: The layout the segment follows.
        held: Id of the object held during the segment (its cells are exempt from the carry check).
        focus: (3,) the point the stop serves (as given to the features).
        iterations: Gradient steps tried.
        step: Largest waypoint displacement (m) of a step.
    """
    q = q.detach().double().clone()
    sl = cfg.phase_slices["base"]
    movable = torch.zeros(q.shape[0], dtype=torch.bool)
    movable[sl.start : sl.stop - 1] = True  # the last base waypoint is where the robot stops
    carrying = bool((q[sl, 8] < GRIPPER_CLOSED_BELOW).any())
    valid = make_base_validity(
        ws.geometry, carrying=carrying, exempt=frozenset({held}) if held else frozenset()
    )
    st = ws.tensors(torch.float64)
    f = None if focus is None else torch.as_tensor(focus, dtype=torch.float64)

    def c(x: torch.Tensor) -> torch.Tensor:
        return cost(segment_features(x, st, focus=f))

    with torch.no_grad():
        before = float(c(q))
    current, accepted = before, 0
    if not movable.any():
        return Refinement(q, before, before, 0)
    for _ in range(iterations):
        x = q.clone().requires_grad_(True)
        (grad,) = torch.autograd.grad(c(x), x)
        g = torch.zeros_like(q)
        g[movable, 0:2] = grad[movable, 0:2]
        norm = float(g[:, 0:2].norm(dim=-1).max())
        if norm < 1e-9:
            break
        alpha = step / norm
        while alpha * norm > 1e-3:
            cand = q - alpha * g
            with torch.no_grad():
                new = float(c(cand))
            if new < current and _path_valid(valid, cand[sl.start - 1 : sl.stop], cfg.resolution):
                q, current, accepted = cand, new, accepted + 1
                break
            alpha /= 2
        else:
            break
    return Refinement(q, before, current, accepted)


def _path_valid(valid, pts: torch.Tensor, resolution: float) -> bool:
    """Every waypoint of ``pts: (N, 9)`` and every straight motion between them is valid."""
    p = pts[:, 0:3].tolist()
    return all(valid(*a) for a in p) and all(
        valid.motion(*a, *b, resolution) for a, b in itertools.pairwise(p)
    )
