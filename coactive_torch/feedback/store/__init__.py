"""The durable feedback store: every interaction shown, every correction, every accept.

Append-only tables in any database SQLAlchemy reaches by URL (SQLite by default, PostgreSQL
for a lab's many annotators); see :class:`~coactive_torch.feedback.store.database.FeedbackStore`.
"""

from coactive_torch.feedback.store.database import FeedbackStore, store_url
from coactive_torch.feedback.store.records import (
    AcceptRecord,
    CorrectionRecord,
    Event,
    ShownRecord,
    trajectory_from_json,
    trajectory_to_json,
)

__all__ = [
    "AcceptRecord",
    "CorrectionRecord",
    "Event",
    "FeedbackStore",
    "ShownRecord",
    "store_url",
    "trajectory_from_json",
    "trajectory_to_json",
]
