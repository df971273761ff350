"""Replays a feedback store's events into a learner, in the order they happened.

The live server interleaves showing and learning: it shows a trajectory under the θ of that
moment and learns from its correction later, perhaps after other people's corrections. Replay
does the same in the same order: a *shown* event makes the learner act on the stored
instruction (under the θ it has then), a *correction* event makes it learn from the stored
correction of that interaction. A learner that starts from the state the store began with
therefore shows the same trajectories and ends with the same θ as the server, bit for bit.

When the replaying learner shows a different trajectory than the stored one (another starting
state, another planner), the stored edits are applied again to the trajectory it shows: the
correction is the person's edits, and those carry over; the stored ȳ_N does not.
"""

from __future__ import annotations

import logging
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field

from coactive_torch.data.dataset import Dataset
from coactive_torch.data.instructions import Task
from coactive_torch.feedback.edit_requests import EditError, apply_edits
from coactive_torch.feedback.store.records import (
    AcceptRecord,
    CorrectionRecord,
    Event,
    ShownRecord,
    trajectory_from_json,
)
from coactive_torch.feedback.types import Correction
from coactive_torch.learning.learner import CoactiveLearner, Interaction, UpdateReport


@dataclass
class ReplayState:
    """What a replay did and what it leaves open.

    Attributes:
        open: Interaction id → the learner's interaction, for every shown event not answered yet.
        stored: Interaction id → the stored shown trajectory of each open interaction.
        last_event: The last event number replayed.
        corrections: Corrections learned from.
        same_shown: Shown events whose trajectory the learner reproduced exactly.
        reapplied: Corrections whose edits were applied again to a different shown trajectory.
        skipped: Corrections not replayed, with the reason (shown before the replay began, or
            edits that do not fit the trajectory shown now).
    """

    open: dict[str, Interaction] = field(default_factory=dict)
    stored: dict[str, dict] = field(default_factory=dict)
    last_event: int = 0
    corrections: int = 0
    same_shown: int = 0
    reapplied: int = 0
    skipped: list[str] = field(default_factory=list)


def task_of(rec: ShownRecord) -> Task:
    """The task the learner was given for a shown event."""
    return Task(rec.task_id, rec.scene, rec.text)


def replay(
    learner: CoactiveLearner,
    dataset: Dataset,
    events: Iterable[Event],
    *,
    state: ReplayState | None = None,
    logger: logging.Logger | None = None,
    on_update: Callable[[Event, UpdateReport], None] | None = None,
) -> ReplayState:
    """Apply ``events`` to ``learner`` in order; returns what was replayed and what is open.

    Args:
        learner: The learner, in the state the events start from.
        dataset: Scenes for the stored scene ids.
        events: The store's events (:meth:`FeedbackStore.events`).
        state: A replay to continue (its open interactions), or ``None``.
        logger: Where skipped corrections are reported.
        on_update: Called after each correction is learned from.
    """
    log = logger or logging.getLogger(__name__)
    st = state or ReplayState()
    for ev in events:
        rec = ev.record
        st.last_event = ev.number
        if isinstance(rec, ShownRecord):
            inter = learner.act(task_of(rec), dataset.context(rec.scene))
            st.open[rec.id] = inter
            st.stored[rec.id] = rec.trajectory
            if inter.trajectory == trajectory_from_json(rec.trajectory, where=f"event {ev.number}"):
                st.same_shown += 1
        elif isinstance(rec, CorrectionRecord):
            inter = st.open.pop(rec.interaction, None)
            if inter is None:
                st.skipped.append(f"event {ev.number}: interaction {rec.interaction} shown earlier")
                log.warning("replay: %s", st.skipped[-1])
                continue
            stored_shown = st.stored.pop(rec.interaction, None)
            same = stored_shown is not None and inter.trajectory == trajectory_from_json(
                stored_shown
            )
            if same:
                corrected = trajectory_from_json(rec.corrected, where=f"event {ev.number}")
            else:
                try:
                    corrected = apply_edits(inter.trajectory, rec.edits, inter.ctx.scene)
                except EditError as exc:
                    st.skipped.append(f"event {ev.number}: the edits do not fit ({exc})")
                    log.warning("replay: %s", st.skipped[-1])
                    continue
                st.reapplied += 1
            report = learner.learn(inter, Correction(corrected))
            st.corrections += 1
            if on_update is not None:
                on_update(ev, report)
        elif isinstance(rec, AcceptRecord):
            st.open.pop(rec.interaction, None)
            st.stored.pop(rec.interaction, None)
    return st


def learner_origin(resolved: dict, checkpoint_sha256: str | None) -> str:
    """What learner state a store's events apply to: a checkpoint's checksum, or a config's.

    A fresh learner is named by the digest of the config keys that build it
    (:data:`LEARNER_KEYS`): the same keys build the same learner, whatever the run is called.
    """
    from coactive_torch.learning.run_identity import config_digest

    if checkpoint_sha256 is not None:
        return f"checkpoint:{checkpoint_sha256}"
    parts = {k: resolved.get(k) for k in LEARNER_KEYS}
    return f"config:{config_digest(parts, length=64)}"


LEARNER_KEYS = ("grounding", "planner", "attribution", "learning", "seed", "data")
"""The config keys a fresh learner is built from."""
