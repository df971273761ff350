"""Claiming a checkpoint folder before a run starts: writable, tidy, and this run's own.

A run checks its folder before any work (so a read-only or foreign folder fails in a second,
not after an hour of training): it must be writable; temporary files an interrupted write
left behind are removed; and checkpoints already there must be of the same run identity
(:mod:`~coactive_torch.learning.run_identity`) — or, on resume, differ only in keys that are
safe to change.
"""

from __future__ import annotations

import os
import re
import tempfile
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from coactive_torch.errors import CheckpointError
from coactive_torch.learning.checkpoint import load_checkpoint, resolve_checkpoint
from coactive_torch.learning.run_identity import (
    SAFE_ON_RESUME,
    config_differences,
    run_identity,
)

STALE_TEMPORARY = re.compile(r"\.(step_\d{6}\.(pt|json)|latest\.json)\..+\.tmp")
"""What :func:`coactive_torch.atomic_io.atomic_write` leaves if a write is interrupted."""


def ensure_writable(directory: Path, *, what: str) -> None:
    """Create ``directory`` and check a file can be written in it.

    Raises:
        CheckpointError: naming ``what`` (e.g. ``checkpoint_dir``) and the folder.
    """
    try:
        directory.mkdir(parents=True, exist_ok=True)
        fd, probe = tempfile.mkstemp(prefix=".write_probe.", dir=directory)
        os.close(fd)
        os.unlink(probe)
    except OSError as exc:
        raise CheckpointError(
            f"{what} {directory} is not writable ({exc.strerror or exc}): choose another folder"
        ) from None


def remove_stale_temporaries(directory: Path) -> list[Path]:
    """Delete the temporary files interrupted checkpoint writes left; returns them."""
    removed = []
    for f in directory.iterdir():
        if STALE_TEMPORARY.fullmatch(f.name) and f.is_file():
            f.unlink(missing_ok=True)
            removed.append(f)
    return removed


def claim_checkpoint_dir(
    directory: Path, resolved: Mapping[str, Any], *, resume: bool
) -> Path | None:
    """Check ``directory`` may hold this run's checkpoints; returns the one to resume from.

    Args:
        directory: The run's ``checkpoint_dir``.
        resolved: The run's resolved config.
        resume: Whether the run continues from the folder's latest checkpoint.

    Raises:
        CheckpointError: the folder is not writable; it holds another run's checkpoints;
            ``resume`` finds no checkpoint, or one whose config differs in keys a resume
            cannot change (listed).
    """
    directory = Path(directory)
    ensure_writable(directory, what="checkpoint_dir")
    remove_stale_temporaries(directory)
    if not (directory / "latest.json").exists():
        if resume:
            raise CheckpointError(
                f"resume=true but {directory} holds no checkpoint (no latest.json)"
            )
        return None
    latest = resolve_checkpoint(directory)
    saved = load_checkpoint(latest).meta.get("config")
    if not isinstance(saved, dict):
        raise CheckpointError(f"{latest.with_suffix('.json')}: metadata has no config")
    differ = config_differences(run_identity(saved), run_identity(resolved))
    if resume:
        unsafe = [k for k in differ if k not in SAFE_ON_RESUME]
        if unsafe:
            raise CheckpointError(
                f"resume=true: {latest} was saved under another config (differs in "
                f"{', '.join(unsafe)}); resume with the same values, or start a new run "
                f"(only {', '.join(SAFE_ON_RESUME)} may change on resume)"
            )
        return latest
    if differ:
        raise CheckpointError(
            f"checkpoint_dir {directory} holds another run's checkpoints (its config differs in "
            f"{', '.join(differ)}); not overwriting them: choose another checkpoint_dir (the "
            "default one is per config), resume=true to continue that run, or delete the folder"
        )
    return None
