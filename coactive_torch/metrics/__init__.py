"""Evaluation metrics: IED, END, nDCG, regret (definitions in :data:`DEFINITIONS`)."""

from coactive_torch.metrics.definitions import DEFINITIONS
from coactive_torch.metrics.ranking import ndcg_at_k
from coactive_torch.metrics.regret import RegretTracker
from coactive_torch.metrics.sequence import edit_distance, ied
from coactive_torch.metrics.spatial import END_TOLERANCE, end_distance, end_success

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
