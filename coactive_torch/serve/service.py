"""Builds the interaction service: the learner, the store, the restart from checkpoint + store.

The learner starts from a training checkpoint (its saved config is the recipe, checked like
any checkpoint's) or fresh from the training config. The server's own checkpoints go to
``checkpoint_dir``; on start, the newest one there is restored and the store's events after
it are replayed (:mod:`~coactive_torch.learning.replay`), so a server killed at any moment
continues with every acknowledged correction learned.
"""

from __future__ import annotations

import json
import logging
import time
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from coactive_torch.config_schema import checkpoint_config
from coactive_torch.data.dataset import Dataset
from coactive_torch.errors import CheckpointError
from coactive_torch.feedback.store import FeedbackStore
from coactive_torch.learning.checkpoint import load_checkpoint, restore, save_checkpoint
from coactive_torch.learning.factory import build, load_data
from coactive_torch.learning.replay import learner_origin, replay
from coactive_torch.serve.session import InteractionSession


@dataclass
class Service:
    """A ready interaction service and what it owns.

    Attributes:
        session: The interaction session.
        store: The feedback store.
        dataset: The scenes.
        checkpoint_dir: Where the server's checkpoints go.
        token_file: Where a token made by the server is kept.
        owns_dataset: Whether closing the service closes the dataset.
    """

    session: InteractionSession
    store: FeedbackStore
    dataset: Dataset
    checkpoint_dir: Path
    token_file: Path
    owns_dataset: bool

    def close(self) -> None:
        """Checkpoint the learner, then release the store and the scenes."""
        try:
            self.session.close()
        finally:
            self.store.close()
            if self.owns_dataset:
                self.dataset.close()


def base_recipe(
    checkpoint: str | None, train_config: Mapping[str, Any] | None, trusted: list[str]
) -> tuple[dict[str, Any], Any]:
    """(resolved training config, the base checkpoint or ``None``)."""
    if checkpoint:
        ck = load_checkpoint(checkpoint)
        cfg = checkpoint_config(
            ck.meta, source=str(ck.path.with_suffix(".json")), trusted_targets=trusted
        )
        return cfg, ck
    if train_config is None:
        raise ValueError("checkpoint: not given, and no training config to build a learner from")
    return dict(train_config), None


def open_service(
    cfg: Mapping[str, Any],
    *,
    train_config: Mapping[str, Any] | None = None,
    dataset: Dataset | None = None,
    logger: logging.Logger,
) -> Service:
    """The service ``cfg`` (``conf/serve.yaml``, resolved) describes, restored and replayed.

    Args:
        cfg: The serve config.
        train_config: The resolved training config a fresh learner is built from (used when
            ``cfg["checkpoint"]`` is null).
        dataset: Scenes already loaded (tests); default: the ones the recipe names.
        logger: Where the service logs.

    Raises:
        CheckpointError: a base or server checkpoint that is missing, corrupt or belongs to
            another store or learner.
        StoreError: a store that cannot be opened or began from another learner.
    """
    trusted = list(cfg.get("trusted_targets") or [])
    resolved, base = base_recipe(cfg.get("checkpoint"), train_config, trusted)
    owns = dataset is None
    dataset = dataset or load_data(resolved)
    try:
        return _open(cfg, resolved, base, dataset, owns, trusted, logger)
    except BaseException:
        if owns:
            dataset.close()
        raise


def restart_point(ck_dir: Path, store: FeedbackStore, reopen_hours: float):
    """The server checkpoint to restart from, or ``None`` (start from the base learner).

    The newest checkpoint, unless a trajectory shown in the last ``reopen_hours`` hours is
    still unanswered: then the newest one taken before it was shown, so the replay shows it
    again (exactly as it was shown) and the person's correction can still be learned. Every
    checkpoint the server saved is kept, so one taken before it exists unless the store is
    older than the checkpoints.
    """
    found = []
    for meta_file in sorted(ck_dir.glob("step_*.json")):
        try:
            event = json.loads(meta_file.read_text(encoding="utf-8")).get("last_event")
        except (OSError, ValueError):
            continue  # load_checkpoint below reports a damaged file if it is the one chosen
        if isinstance(event, int):
            found.append((event, meta_file))
    if not found:
        return load_checkpoint(ck_dir) if (ck_dir / "latest.json").is_file() else None
    since = time.time() - 3600.0 * reopen_hours
    pending = store.open_events(since=since) if reopen_hours > 0 else []
    before = [(e, f) for e, f in found if not pending or e < pending[0]]
    if not before:
        return None
    return load_checkpoint(max(before)[1])


def _open(cfg, resolved, base, dataset, owns, trusted, logger) -> Service:
    run = build(resolved, dataset, trusted_targets=trusted, source="serve: learner config")
    learner = run.learner
    fingerprint = dataset.fingerprint()
    if base is not None:
        if base.meta.get("dataset_fingerprint") != fingerprint:
            raise CheckpointError(f"{base.path}: saved for a different dataset")
        restore(base, "learner", learner.load_state_dict)
    origin = learner_origin(resolved, base.meta["sha256"] if base is not None else None)
    store = FeedbackStore(url=str(cfg["store"]), origin=origin, logger=logger)
    try:
        if cfg.get("checkpoint_dir"):
            ck_dir = Path(cfg["checkpoint_dir"])
        elif store.path is not None:
            ck_dir = store.path.with_name(store.path.name + ".checkpoints")
        else:
            raise CheckpointError(
                f"checkpoint_dir: required for a store that is not a SQLite file ({store.name})"
            )
        token_file = (
            store.path.with_name(store.path.name + ".token")
            if store.path is not None
            else ck_dir / "token"
        )
        theta_version, last_event = 0, 0
        ck = restart_point(ck_dir, store, float(cfg.get("reopen_hours") or 0.0))
        if ck is not None:
            if ck.meta.get("origin") != origin or ck.meta.get("store") != store.name:
                raise CheckpointError(
                    f"{ck.path}: a checkpoint of another server (store {ck.meta.get('store')}, "
                    f"learner {str(ck.meta.get('origin'))[:24]}…); use another checkpoint_dir"
                )
            restore(ck, "learner", learner.load_state_dict)
            theta_version = int(ck.state["serve"]["theta_version"])
            last_event = int(ck.state["serve"]["last_event"])
            logger.info("restored %s: θ version %d, event %d", ck.path, theta_version, last_event)
        elif (ck_dir / "latest.json").is_file():
            logger.info("an unanswered trajectory predates every checkpoint: replaying it all")
        state = replay(learner, dataset, store.events(after=last_event), logger=logger)
        theta_version += state.corrections
        last_event = max(last_event, state.last_event)
        if state.corrections:
            logger.info("replayed %d corrections from the store", state.corrections)

        meta = {"config": resolved, "dataset_fingerprint": fingerprint, "origin": origin}
        meta["store"] = store.name
        ck_dir.mkdir(parents=True, exist_ok=True)

        def save(version: int, event: int) -> None:
            # Named by event, not θ version: a checkpoint taken after more trajectories were shown
            # (at the same θ) must not replace the one a restart may need to go back to.
            save_checkpoint(
                ck_dir,
                event,
                {
                    "learner": learner.state_dict(),
                    "serve": {"theta_version": version, "last_event": event},
                },
                {**meta, "last_event": event, "saved_at": time.strftime("%Y-%m-%dT%H:%M:%S")},
            )

        session = InteractionSession(
            learner=learner,
            dataset=dataset,
            store=store,
            logger=logger,
            open_interactions=state.open,
            theta_version=theta_version,
            last_event=last_event,
            checkpoint=save,
            checkpoint_every=int(cfg.get("checkpoint_every") or 0),
        )
    except BaseException:
        store.close()
        raise
    return Service(
        session=session,
        store=store,
        dataset=dataset,
        checkpoint_dir=ck_dir,
        token_file=token_file,
        owns_dataset=owns,
    )
