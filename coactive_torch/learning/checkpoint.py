"""Checkpoints: state dicts plus the recipe (resolved config) and data fingerprint.

Written atomically.

A checkpoint is two files in a checkpoint directory:

* ``step_000120.pt``   — ``torch.save`` of plain state dicts and tensors only (loaded back
  with ``weights_only=True``, so no pickled modules or arbitrary objects);
* ``step_000120.json`` — metadata: step, resolved config, dataset fingerprint, metrics,
  the ``.pt`` file's SHA-256 and a SHA-256 of the metadata itself (``meta_sha256``).

``latest.json`` names the newest checkpoint, by a file name in its own folder (nothing
else is followed). Every file is written atomically and durably
(:mod:`coactive_torch.atomic_io`), so a crash leaves either the old or the new version,
never a torn one; a checksum mismatch is reported as a corrupt checkpoint. The checksums
find damage and careless edits; they are no signature (anyone can recompute them), which is
why a checkpoint's config is only ever built through the target allow-list
(:mod:`coactive_torch.learning.targets`).
"""

from __future__ import annotations

import hashlib
import io
import json
import re
import sys
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import torch

from coactive_torch.atomic_io import atomic_write_bytes, atomic_write_json
from coactive_torch.checks import first_non_finite
from coactive_torch.errors import CheckpointError

FORMAT_VERSION = 2
"""2: the metadata carries its own checksum."""
STEP_FILE = re.compile(r"step_\d{6}\.pt")
"""The only names ``latest.json`` may give (a file in its own folder)."""
MAX_METADATA_BYTES = 16 * 2**20


@dataclass(frozen=True)
class Checkpoint:
    """A loaded checkpoint.

    Attributes:
        state: The saved state (plain dicts, tensors, numbers, strings).
        meta: Its metadata (step, config, dataset fingerprint, metrics...).
        path: The ``.pt`` file.
    """

    state: dict[str, Any]
    meta: dict[str, Any]
    path: Path


def canonical_state(obj: Any) -> Any:
    """``obj`` rebuilt so that its ``torch.save`` bytes depend on its content alone.

    Pickle refers back to an object it has already written (by identity), so two equal
    states can serialise differently: a string read from a loaded checkpoint is another
    object than the same string in code, a tensor may share storage with another. Here
    every dict is rebuilt as a plain dict with its keys sorted (a module's state dict loads
    the same from it), every string interned, every container new and every tensor its own
    contiguous copy: equal content, equal bytes (a resumed run's checkpoint is byte-identical
    to an uninterrupted run's).

    Raises:
        TypeError: for a set (its pickled order follows string hashing, which differs between
            processes): store a sorted list instead.
    """
    if isinstance(obj, dict):
        items = sorted(obj.items(), key=lambda kv: (type(kv[0]).__name__, str(kv[0])))
        return {canonical_state(k): canonical_state(v) for k, v in items}
    if isinstance(obj, set | frozenset):
        raise TypeError(
            f"checkpoint state holds a {type(obj).__name__} ({sorted(map(repr, obj))[:3]}...): "
            "sets have no canonical order; store a sorted list"
        )
    if isinstance(obj, tuple) and hasattr(obj, "_fields"):  # a named tuple
        return type(obj)(*(canonical_state(v) for v in obj))
    if isinstance(obj, list | tuple):
        return type(obj)(canonical_state(v) for v in obj)
    if isinstance(obj, str):
        return sys.intern(str(obj))
    if isinstance(obj, torch.Tensor):
        return obj.detach().clone(memory_format=torch.contiguous_format)
    return obj


def save_checkpoint(
    directory: str | Path, step: int, state: dict[str, Any], meta: dict[str, Any]
) -> Path:
    """Save a checkpoint atomically and point ``latest.json`` at it; returns the ``.pt`` path.

    The ``.pt`` bytes are a function of the state's content (:func:`canonical_state`).
    """
    directory = Path(directory)
    bad = first_non_finite(state)
    if bad is not None:
        raise CheckpointError(
            f"{directory}: not saving step {step}: the state holds NaN or inf at {bad} "
            "(training diverged; the last checkpoint saved is intact)"
        )
    buf = io.BytesIO()
    torch.save(canonical_state(state), buf)
    data = buf.getvalue()
    name = f"step_{step:06d}"
    pt = directory / f"{name}.pt"
    atomic_write_bytes(pt, data)
    full_meta = {
        **meta,
        "step": step,
        "format_version": FORMAT_VERSION,
        "sha256": hashlib.sha256(data).hexdigest(),
        "file": pt.name,
    }
    full_meta["meta_sha256"] = metadata_digest(full_meta)
    atomic_write_json(directory / f"{name}.json", full_meta)
    atomic_write_json(directory / "latest.json", {"checkpoint": pt.name, "step": step})
    return pt


def metadata_digest(meta: dict[str, Any]) -> str:
    """SHA-256 of ``meta`` (without its ``meta_sha256``) as canonical JSON."""
    body = {k: v for k, v in meta.items() if k != "meta_sha256"}
    text = json.dumps(body, sort_keys=True, separators=(",", ":"), ensure_ascii=False)
    return hashlib.sha256(text.encode()).hexdigest()


def _read_json(path: Path) -> Any:
    """A checkpoint JSON file's content, or a :class:`CheckpointError` naming the file."""
    try:
        size = path.stat().st_size
        if size > MAX_METADATA_BYTES:
            raise CheckpointError(
                f"{path}: {size} bytes is too large for checkpoint metadata "
                f"(at most {MAX_METADATA_BYTES})"
            )
        return json.loads(path.read_text(encoding="utf-8"))
    except CheckpointError:
        raise
    except (OSError, UnicodeDecodeError, ValueError, RecursionError) as exc:
        raise CheckpointError(f"{path}: unreadable ({type(exc).__name__}: {exc})") from None


def resolve_checkpoint(path: str | Path) -> Path:
    """The ``.pt`` file for a checkpoint path, a ``.json`` beside it, or a checkpoint directory.

    For a directory, its latest checkpoint: ``latest.json`` must name a ``step_NNNNNN.pt``
    file in that same directory (no other path is followed).
    """
    path = Path(path)
    if path.is_dir():
        latest = path / "latest.json"
        if not latest.exists():
            raise CheckpointError(
                f"{path}: no latest.json - not a checkpoint directory, or nothing saved yet"
            )
        record = _read_json(latest)
        name = record.get("checkpoint") if isinstance(record, dict) else None
        if not isinstance(name, str) or not STEP_FILE.fullmatch(name):
            raise CheckpointError(
                f"{latest}: checkpoint: expected a file name like 'step_000120.pt' in this "
                f"folder, got {name!r}"
            )
        return path / name
    if path.suffix == ".json":
        return path.with_suffix(".pt")
    return path


def load_checkpoint(path: str | Path) -> Checkpoint:
    """Load and verify a checkpoint.

    Raises:
        CheckpointError: if a file is missing, truncated, fails its checksum (weights or
            metadata), holds something other than plain state, or holds NaN or inf.
    """
    pt = resolve_checkpoint(path)
    meta_path = pt.with_suffix(".json")
    if not pt.is_file():
        raise CheckpointError(f"{pt}: checkpoint file not found")
    if not meta_path.is_file():
        raise CheckpointError(
            f"{meta_path}: checkpoint metadata not found (expected beside {pt.name})"
        )
    meta = _read_json(meta_path)
    if not isinstance(meta, dict):
        raise CheckpointError(
            f"{meta_path}: corrupt metadata (expected a JSON object, got {type(meta).__name__})"
        )
    if meta.get("format_version") != FORMAT_VERSION:
        raise CheckpointError(
            f"{meta_path}: format version {meta.get('format_version')!r} (this code reads "
            f"{FORMAT_VERSION})"
        )
    if meta.get("meta_sha256") != metadata_digest(meta):
        raise CheckpointError(
            f"{meta_path}: corrupt metadata (its checksum does not match its content: the file "
            "was changed after it was written)"
        )
    data = pt.read_bytes()
    digest = hashlib.sha256(data).hexdigest()
    if meta.get("sha256") != digest:
        raise CheckpointError(
            f"{pt}: corrupt checkpoint (checksum {digest[:12]}… does not match "
            f"{str(meta.get('sha256'))[:12]}…)"
        )
    try:
        state = torch.load(io.BytesIO(data), map_location="cpu", weights_only=True)
    except Exception as exc:  # torch raises many types for bad files
        raise CheckpointError(f"{pt}: cannot be loaded ({type(exc).__name__}: {exc})") from None
    if not isinstance(state, dict):
        raise CheckpointError(f"{pt}: expected a dict of state, got {type(state).__name__}")
    bad = first_non_finite(state)
    if bad is not None:
        raise CheckpointError(f"{pt}: the state holds NaN or inf at {bad}")
    return Checkpoint(state=state, meta=meta, path=pt)


def restore(ck: Checkpoint, key: str, load_state_dict: Callable[[dict], Any]) -> None:
    """Load ``ck.state[key]`` with ``load_state_dict``; a part that does not fit is an error.

    Raises:
        CheckpointError: naming the checkpoint and the part, for a missing or malformed part.
    """
    part = ck.state.get(key)
    if not isinstance(part, dict):
        raise CheckpointError(
            f"{ck.path}: state.{key}: expected a dict of state, got {type(part).__name__}"
        )
    try:
        load_state_dict(part)
    except (KeyError, TypeError, ValueError, AttributeError, IndexError, RuntimeError) as exc:
        raise CheckpointError(
            f"{ck.path}: state.{key} does not fit the configured modules "
            f"({type(exc).__name__}: {exc})"
        ) from None
