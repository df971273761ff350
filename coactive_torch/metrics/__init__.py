"""Evaluation metrics: IED, END, nDCG, regret (definitions in :data:`DEFINITIONS`)."""

from __future__ import annotations

import importlib
from typing import Any

from coactive_torch.metrics.definitions import DEFINITIONS
from coactive_torch.metrics.sequence import edit_distance, ied

__all__ = [
    "DEFINITIONS",
    "END_TOLERANCE",
    "RegretTracker",
    "edit_distance",
    "end_distance",
    "end_success",
    "ied",
    "ndcg_at_k",
]


_HOME = {
    "END_TOLERANCE": "spatial",
    "end_distance": "spatial",
    "end_success": "spatial",
    "ndcg_at_k": "ranking",
    "RegretTracker": "regret",
}


def __getattr__(name: str) -> Any:
    # END reads where the robot's gripper is (its kinematics), nDCG and regret work on tensors:
    # imported on first use, so what needs only the sequence metrics (the grounder) loads no torch.
    if name in _HOME:
        return getattr(importlib.import_module(f"coactive_torch.metrics.{_HOME[name]}"), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
