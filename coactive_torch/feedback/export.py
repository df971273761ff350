"""A feedback store as JSON lines: one line per correction or accept, in the store's order.

Each line holds what a training run elsewhere needs: the instruction (scene, text), the
trajectory shown and the θ version it was shown under, the person's edits, the corrected
trajectory, F's decomposition and the update applied (an accept: only the first part).
"""

from __future__ import annotations

import json
from collections.abc import Iterator
from dataclasses import asdict
from typing import Any

from coactive_torch.feedback.store import FeedbackStore
from coactive_torch.feedback.store.records import CorrectionRecord, ShownRecord


def export_lines(store: FeedbackStore) -> Iterator[dict[str, Any]]:
    """Every correction and accept of ``store``, with the interaction it answers."""
    shown: dict[str, ShownRecord] = {}
    for ev in store.events():
        rec = ev.record
        if isinstance(rec, ShownRecord):
            shown[rec.id] = rec
            continue
        seen = shown.pop(rec.interaction)
        line: dict[str, Any] = {
            "event": ev.number,
            "kind": ev.kind,
            "interaction": rec.interaction,
            "scene": seen.scene,
            "text": seen.text,
            "task_id": seen.task_id,
            "sequence": seen.sequence,
            "shown": seen.trajectory,
            "shown_theta_version": seen.theta_version,
            "shown_at": seen.created,
        }
        body = asdict(rec)
        body.pop("interaction")
        if isinstance(rec, CorrectionRecord):
            line.update(body)
        else:
            line.update({"theta_version": rec.theta_version, "created": rec.created})
        yield line


def export_jsonl(store: FeedbackStore) -> bytes:
    """:func:`export_lines` as JSON lines."""
    return b"".join(
        (json.dumps(line, separators=(",", ":"), allow_nan=False) + "\n").encode()
        for line in export_lines(store)
    )
