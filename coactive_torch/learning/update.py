"""The co-active update of one module (the paper's Algorithm 1, lines 6-7).

Δθ_i = ∇θ U_i(x_i, ȳ_i) − ∇θ U_i(x_i, y_i), taken by autograd through the module's own
utility, and θ_i ← θ_i + η · w_i · Δθ_i. For a linear utility this is the co-active
perceptron (Shivaswamy & Joachims, ICML 2012); for any differentiable U_i it is the
corresponding preference-gradient step.
"""

from __future__ import annotations

from collections.abc import Callable

import torch
from torch import nn

Delta = dict[str, torch.Tensor]


def coactive_delta(
    module: nn.Module, better: Callable[[], torch.Tensor], worse: Callable[[], torch.Tensor]
) -> Delta:
    """Δθ = ∇U(ȳ) − ∇U(y) for every trainable parameter of ``module`` (zeros where unused).

    Args:
        module: The module whose parameters are θ_i.
        better: Computes U_i(x_i, ȳ_i) as a 0-dim tensor.
        worse: Computes U_i(x_i, y_i) as a 0-dim tensor.
    """
    named = [(n, p) for n, p in module.named_parameters() if p.requires_grad]
    if not named:
        return {}
    diff = better() - worse()
    if not diff.requires_grad:
        return {n: torch.zeros_like(p) for n, p in named}
    grads = torch.autograd.grad(diff, [p for _, p in named], allow_unused=True)
    return {
        n: (g.detach().clone() if g is not None else torch.zeros_like(p))
        for (n, p), g in zip(named, grads, strict=True)
    }


def apply_delta(module: nn.Module, delta: Delta, step: float) -> float:
    """θ ← Π(θ + step · Δθ) in place; returns ‖step · Δθ‖₂ (before the projection).

    Π is the module's ``project_parameters_()`` if it has one (the planner keeps its cost
    weights non-negative), else the identity.
    """
    total = 0.0
    params = dict(module.named_parameters())
    with torch.no_grad():
        for name, d in delta.items():
            params[name].add_(d, alpha=step)
            total += float((d * step).pow(2).sum())
    project = getattr(module, "project_parameters_", None)
    if callable(project):
        project()
    return total**0.5


def add_deltas(acc: Delta, delta: Delta, weight: float = 1.0) -> Delta:
    """Return acc + weight · delta (for batch mode)."""
    out = dict(acc)
    for k, v in delta.items():
        out[k] = out[k] + weight * v if k in out else weight * v
    return out


def parameter_norm(module: nn.Module) -> float:
    """‖θ‖₂ over every trainable parameter."""
    return float(
        sum(float(p.detach().pow(2).sum()) for p in module.parameters() if p.requires_grad) ** 0.5
    )
