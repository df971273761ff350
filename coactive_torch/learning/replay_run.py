"""``+exp=replay``: a training run whose user is a feedback store's corrections, replayed.

The learner is built from the run's config (fresh) or restored from ``replay.checkpoint``,
and must be the one the store began from (the store records its origin); the events are
replayed in order (:func:`~coactive_torch.learning.replay.replay`); the run then evaluates
on the test split and saves a checkpoint like any training run's, so ``eval`` reads it.
"""

from __future__ import annotations

import logging
import time
from pathlib import Path
from typing import Any

from coactive_torch.errors import CheckpointError
from coactive_torch.feedback.store import FeedbackStore
from coactive_torch.learning.checkpoint import load_checkpoint, restore, save_checkpoint
from coactive_torch.learning.evaluate import METRIC_KEYS, evaluate
from coactive_torch.learning.factory import Run
from coactive_torch.learning.logger import Logger
from coactive_torch.learning.replay import learner_origin, replay


def replay_training(
    *,
    run: Run,
    resolved: dict[str, Any],
    checkpoint_dir: Path,
    logger: Logger,
    meta: dict[str, Any],
    log: logging.Logger | None = None,
) -> dict[str, Any]:
    """Replay ``resolved["replay"]["store"]`` into ``run.learner``; returns the result record.

    Raises:
        CheckpointError: a ``replay.checkpoint`` that is missing, corrupt or for other data.
        StoreError: a missing store, or one that began from another learner.
    """
    log = log or logging.getLogger(__name__)
    spec = resolved["replay"]
    dataset = run.dataset
    fingerprint = dataset.fingerprint()
    sha = None
    if spec.get("checkpoint"):
        ck = load_checkpoint(spec["checkpoint"])
        if ck.meta.get("dataset_fingerprint") != fingerprint:
            raise CheckpointError(f"{ck.path}: saved for a different dataset")
        restore(ck, "learner", run.learner.load_state_dict)
        sha = ck.meta["sha256"]
    store = FeedbackStore(
        url=str(spec["store"]), origin=learner_origin(resolved, sha), create=False, logger=log
    )

    def on_update(ev, report) -> None:
        for m, w in report.weights.items():
            logger.scalar(f"attribution/weight_{m}", w, ev.number)

    try:
        state = replay(run.learner, dataset, store.events(), logger=log, on_update=on_update)
    finally:
        store.close()
    limit = resolved["train"].get("test_limit")
    test = dataset.test[:limit] if limit else list(dataset.test)
    with run.learner.evaluation():
        metrics = evaluate(run.learner, dataset, test, run.oracle)
    for k in METRIC_KEYS:
        logger.scalar(f"test/{k}", metrics[k], state.corrections)
    record = {"step": state.corrections, "corrections": state.corrections, **metrics}
    path = save_checkpoint(
        checkpoint_dir,
        state.corrections,
        {"learner": run.learner.state_dict()},
        {
            **meta,
            "dataset_fingerprint": fingerprint,
            "seed": int(resolved["seed"]),
            "metrics": record,
            "replayed": {"store": store.name, "last_event": state.last_event},
            "saved_at": time.strftime("%Y-%m-%dT%H:%M:%S"),
        },
    )
    logger.flush()
    return {
        **{k: metrics[k] for k in METRIC_KEYS},
        "checkpoint": str(path),
        "name": resolved["name"],
        "seed": int(resolved["seed"]),
        "steps": state.last_event,
        "corrections": state.corrections,
        "replay": {
            "store": store.name,
            "same_shown": state.same_shown,
            "reapplied": state.reapplied,
            "skipped": state.skipped,
        },
        "history": [record],
    }
