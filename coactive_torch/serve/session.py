"""The interaction service: one learner, many people, corrections applied one at a time.

Every call that touches the learner (showing a trajectory, learning from a correction) runs
under one lock, so corrections are applied in the order they arrive and each exactly once.
θ's version is the number of corrections learned from. An interaction keeps the learner's
:class:`~coactive_torch.learning.learner.Interaction` it showed: a correction made while
other people's corrections moved θ is a preference pair over the trajectory *that person*
saw, and is learned from against that one, never against what the learner would show now.

Each event is in the store (one transaction) before the person's request is answered.
"""

from __future__ import annotations

import hashlib
import logging
import secrets
import threading
import time
from collections import OrderedDict
from collections.abc import Callable
from typing import Any

from coactive_torch.data.dataset import Dataset
from coactive_torch.data.instructions import MAX_TEXT_LENGTH, Task
from coactive_torch.feedback.edit_requests import EditError, apply_edits
from coactive_torch.feedback.store import (
    AcceptRecord,
    CorrectionRecord,
    FeedbackStore,
    ShownRecord,
    trajectory_to_json,
)
from coactive_torch.feedback.store.database import AlreadyAnswered, StoreError
from coactive_torch.feedback.types import Correction
from coactive_torch.learning.learner import CoactiveLearner, Interaction
from coactive_torch.serve.views import (
    decomposition_view,
    interaction_view,
    scene_view,
    trajectory_view,
)

MAX_OPEN = 2000
"""Unanswered interactions held in memory (each holds its plan's candidates); beyond this the
oldest is let go: an abandoned tab must not grow the server without bound."""


class ApiError(Exception):
    """A request the service refuses: the HTTP status and what is wrong (naming the field)."""

    def __init__(self, status: int, message: str) -> None:
        self.status = status
        super().__init__(message)


def task_id(scene: str, text: str) -> str:
    """The task id of an instruction typed in a scene (the same text, the same id)."""
    return "web-" + hashlib.sha256(f"{scene}\n{text}".encode()).hexdigest()[:12]


class InteractionSession:
    """Shows trajectories, learns from corrections, records everything in the store.

    Args:
        learner: The learner (its state already restored).
        dataset: Scenes (and instructions offered on the page).
        store: The feedback store.
        logger: Where each event is logged.
        open_interactions: Interactions shown and not answered yet (after a restart: the
            ones replayed from the store).
        theta_version: Corrections the learner has learned from.
        last_event: The store's last event the learner's state includes.
        checkpoint: Called as ``checkpoint(theta_version, last_event)`` under the lock, every
            ``checkpoint_every`` corrections and on :meth:`close`.
        checkpoint_every: Corrections between checkpoints (0: only on close).
        clock: Unix time, for the records' timestamps.
    """

    def __init__(
        self,
        *,
        learner: CoactiveLearner,
        dataset: Dataset,
        store: FeedbackStore,
        logger: logging.Logger,
        open_interactions: dict[str, Interaction] | None = None,
        theta_version: int = 0,
        last_event: int = 0,
        checkpoint: Callable[[int, int], None] | None = None,
        checkpoint_every: int = 0,
        clock: Callable[[], float] = time.time,
    ) -> None:
        self.learner = learner
        self.dataset = dataset
        self.store = store
        self.log = logger
        self.open: OrderedDict[str, Interaction] = OrderedDict(open_interactions or {})
        self.theta_version = int(theta_version)
        self.last_event = int(last_event)
        self._checkpoint = checkpoint
        self.checkpoint_every = int(checkpoint_every)
        self.clock = clock
        self.lock = threading.Lock()
        self.failed: str | None = None
        self.corrections = store.counts()["corrections"]
        texts: dict[str, list[str]] = {}
        for ins in [*dataset.train, *dataset.test]:
            texts.setdefault(ins.task.scene_id, []).append(ins.task.text)
        self._texts = texts

    # ------------------------------------------------------------- reads
    def health(self) -> dict[str, Any]:
        """``{"ok", "theta_version", "corrections"}``."""
        out = {"ok": self.failed is None, "theta_version": self.theta_version}
        out["corrections"] = self.corrections
        if self.failed:
            out["error"] = self.failed
        return out

    def scenes(self) -> list[dict[str, str]]:
        """Every scene's id and room type."""
        return [{"id": s.id, "room_type": s.room_type} for s in self.dataset.scenes.values()]

    def scene(self, scene_id: str) -> dict[str, Any]:
        """One scene for the page (404 if unknown)."""
        return scene_view(self._scene(scene_id), self._texts.get(scene_id, []))

    def _scene(self, scene_id: Any, field: str = "scene"):
        if not isinstance(scene_id, str):
            raise ApiError(400, f"{field}: expected a scene id string, got {scene_id!r}")
        scene = self.dataset.scenes.get(scene_id)
        if scene is None:
            raise ApiError(404, f"{field}: unknown scene {scene_id!r}")
        return scene

    # ------------------------------------------------------------ writes
    def _writable(self) -> None:
        if self.failed:
            raise ApiError(503, f"store: {self.failed}; restart the server")

    def _record(self, write: Callable[[], int]) -> int:
        try:
            number = write()
        except AlreadyAnswered:
            raise
        except StoreError as exc:
            # θ may already hold an update the store lacks: refuse everything until a restart
            # rebuilds the learner from checkpoint + store.
            self.failed = str(exc)
            self.log.error("store write failed: %s", exc)
            raise ApiError(503, f"store: {exc}") from None
        self.last_event = number
        return number

    def show(self, scene_id: Any, text: Any) -> dict[str, Any]:
        """Ground ``text`` in a scene and plan it; the trajectory shown, recorded."""
        scene = self._scene(scene_id)
        if not isinstance(text, str) or not text.strip():
            raise ApiError(400, f"text: expected a non-empty instruction, got {text!r}")
        if len(text) > MAX_TEXT_LENGTH:
            raise ApiError(400, f"text: {len(text)} characters; at most {MAX_TEXT_LENGTH}")
        with self.lock:
            self._writable()
            return self._show(scene.id, text)

    def _show(self, scene_id: str, text: str) -> dict[str, Any]:
        task = Task(task_id(scene_id, text), scene_id, text)
        inter = self.learner.act(task, self.dataset.context(scene_id))
        iid = secrets.token_hex(8)
        rec = ShownRecord(
            id=iid,
            scene=scene_id,
            text=text,
            task_id=task.id,
            sequence=[str(a) for a in inter.sequence],
            trajectory=trajectory_to_json(inter.trajectory),
            theta_version=self.theta_version,
            created=self.clock(),
        )
        self._record(lambda: self.store.add_shown(rec))
        self.open[iid] = inter
        while len(self.open) > MAX_OPEN:
            self.open.popitem(last=False)
        return interaction_view(iid, inter, self.theta_version, self.learner.robot)

    def _open_interaction(self, iid: str) -> Interaction:
        inter = self.open.get(iid)
        if inter is not None:
            return inter
        if self.store.shown(iid) is None:
            raise ApiError(404, f"id: unknown interaction {iid!r}")
        answer = self.store.answer(iid)
        if answer is not None:
            raise ApiError(409, f"id: interaction {iid} was already answered ({answer})")
        raise ApiError(
            409,
            f"id: interaction {iid} is no longer held (shown before the server restarted, longer "
            f"ago than reopen_hours, or among the oldest of over {MAX_OPEN} unanswered); ask for "
            "a new trajectory",
        )

    def preview(self, iid: str, edits: Any) -> dict[str, Any]:
        """The shown trajectory with ``edits`` applied (nothing is learned or recorded)."""
        with self.lock:
            inter = self._open_interaction(iid)
        try:
            edited = apply_edits(inter.trajectory, edits, inter.ctx.scene)
        except EditError as exc:
            raise ApiError(400, str(exc)) from None
        return trajectory_view(edited, self.learner.robot)

    def correct(self, iid: str, edits: Any) -> dict[str, Any]:
        """Learn from a person's edits of interaction ``iid``; then show the next trajectory."""
        with self.lock:
            self._writable()
            inter = self._open_interaction(iid)
            try:
                corrected = apply_edits(inter.trajectory, edits, inter.ctx.scene)
            except EditError as exc:
                raise ApiError(400, str(exc)) from None
            t0 = time.perf_counter()
            try:
                report = self.learner.learn(inter, Correction(corrected))
            except Exception as exc:
                # θ may be half updated and nothing is stored: refuse writes until a restart
                # rebuilds the learner from checkpoint + store.
                self.failed = f"learning from a correction failed ({type(exc).__name__}: {exc})"
                self.log.exception("correction of %s failed", iid)
                raise
            self.theta_version += 1
            dec = decomposition_view(report)
            rec = CorrectionRecord(
                interaction=iid,
                edits=edits,
                corrected=trajectory_to_json(corrected),
                decomposition={k: v for k, v in dec.items() if k not in ("applied", "step_norms")},
                update={"applied": dec["applied"], "step_norms": dec["step_norms"]},
                theta_version=self.theta_version,
                created=self.clock(),
            )
            try:
                self._record(lambda: self.store.add_correction(rec))
            except AlreadyAnswered:
                self.failed = f"interaction {iid} answered twice"
                raise ApiError(409, f"id: interaction {iid} was already answered") from None
            del self.open[iid]
            self.corrections += 1
            if self.checkpoint_every and self.theta_version % self.checkpoint_every == 0:
                self._save()
            nxt = self._show(inter.task.scene_id, inter.task.text)
            self.log.info(
                "correction of %s: θ version %d, weights %s, %.0f ms",
                iid,
                self.theta_version,
                dec["weights"],
                1000 * (time.perf_counter() - t0),
            )
        return {
            "id": iid,
            **dec,
            "updated": dec["applied"],
            "theta_version": self.theta_version,
            "corrected": trajectory_view(corrected, self.learner.robot),
            "next": nxt,
        }

    def accept(self, iid: str) -> dict[str, Any]:
        """Record that the person was satisfied with interaction ``iid``."""
        with self.lock:
            self._writable()
            self._open_interaction(iid)
            rec = AcceptRecord(
                interaction=iid, theta_version=self.theta_version, created=self.clock()
            )
            try:
                self._record(lambda: self.store.add_accept(rec))
            except AlreadyAnswered:
                raise ApiError(409, f"id: interaction {iid} was already answered") from None
            del self.open[iid]
        return {"id": iid, "accepted": True, "theta_version": self.theta_version}

    # --------------------------------------------------------- lifecycle
    def _save(self) -> None:
        if self._checkpoint is not None and self.failed is None:
            self._checkpoint(self.theta_version, self.last_event)

    def close(self) -> None:
        """Wait for the request in progress, then checkpoint the learner."""
        with self.lock:
            self._save()
