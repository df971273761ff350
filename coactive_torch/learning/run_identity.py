"""What makes two runs the same run: the config minus the keys that cannot change a result.

Checkpoints are kept per run identity, so two different runs never write into one folder:
the default ``checkpoint_dir`` ends in :func:`config_digest` (the ``${config_digest:}``
resolver), and a run refuses a folder holding another identity's checkpoints, or a resume
from one, naming the keys that differ (:func:`config_differences`).
"""

from __future__ import annotations

import copy
import hashlib
import json
from collections.abc import Mapping
from typing import Any

VOLATILE_KEYS: tuple[str, ...] = (
    "checkpoint_dir",
    "resume",
    "trusted_targets",
    "logger",
    "planner.pool_store",
    "train.progress",
    "train.stop_after",
)
"""Keys that change where a run writes or what it shows, never what it computes.

(The pool store is an optimisation that never changes a result; ``stop_after`` interrupts a
run that ``resume`` then continues.)"""

SAFE_ON_RESUME: tuple[str, ...] = (
    "train.passes",
    "train.eval_every",
    "train.checkpoint_every",
    "train.image_every",
)
"""Keys a resume may change: more passes continue the same schedule; the others change only
when the run evaluates, saves or draws."""


def _drop(tree: dict[str, Any], dotted: str) -> None:
    *parents, leaf = dotted.split(".")
    node: Any = tree
    for p in parents:
        node = node.get(p) if isinstance(node, dict) else None
    if isinstance(node, dict):
        node.pop(leaf, None)


def run_identity(resolved: Mapping[str, Any]) -> dict[str, Any]:
    """``resolved`` (a resolved config as plain data) without :data:`VOLATILE_KEYS`."""
    tree = copy.deepcopy(dict(resolved))
    tree.pop("hydra", None)
    if tree.get("replay") is None:
        # Absent and null are the same run (no replay): configs from before the key existed
        # keep their identity.
        tree.pop("replay", None)
    for key in VOLATILE_KEYS:
        _drop(tree, key)
    return tree


def config_digest(resolved: Mapping[str, Any], length: int = 10) -> str:
    """A short SHA-256 of :func:`run_identity` as canonical JSON."""
    text = json.dumps(run_identity(resolved), sort_keys=True, separators=(",", ":"), default=str)
    return hashlib.sha256(text.encode()).hexdigest()[:length]


def config_differences(a: Mapping[str, Any], b: Mapping[str, Any], prefix: str = "") -> list[str]:
    """Dotted keys whose values differ between two run identities (leaves, sorted)."""
    out: list[str] = []
    for key in sorted(set(a) | set(b), key=str):
        where = f"{prefix}.{key}" if prefix else str(key)
        va, vb = a.get(key, "<absent>"), b.get(key, "<absent>")
        if isinstance(va, Mapping) and isinstance(vb, Mapping):
            out.extend(config_differences(va, vb, where))
        elif va != vb:
            out.append(where)
    return out
