"""Memo helpers: a bounded memo whose entries belong to an owner object (keys may hold
``id(owner)``), and content keys of tensors."""

from __future__ import annotations

from collections.abc import Callable, Hashable
from typing import Any

import torch


def tensor_key(t: torch.Tensor | None) -> tuple | None:
    """A hashable key equal for tensors with the same dtype, shape and bytes (``None`` → ``None``):
    memos of functions of a tensor's content."""
    if t is None:
        return None
    return (str(t.dtype), tuple(t.shape), t.detach().cpu().numpy().tobytes())


class OwnedMemo:
    """Remembers values by key; a hit also needs the same owner object (not just an equal id).

    Keys built from ``id(obj)`` are safe here: the memo holds the owner, so its id cannot be
    reused by another object while the entry lives. Cleared when ``size`` entries are held.

    Args:
        size: Most entries kept before starting afresh.
    """

    def __init__(self, size: int) -> None:
        self.size = int(size)
        self._entries: dict[Hashable, tuple[object, Any]] = {}

    def get(self, key: Hashable, owner: object) -> tuple[bool, Any]:
        """``(True, value)`` if ``key`` was stored for ``owner``, else ``(False, None)``."""
        hit = self._entries.get(key)
        if hit is not None and hit[0] is owner:
            return True, hit[1]
        return False, None

    def get_or_compute(self, key: Hashable, owner: object, compute: Callable[[], Any]) -> Any:
        """The value stored for ``key`` and ``owner``, else ``compute()`` (then stored)."""
        found, value = self.get(key, owner)
        if not found:
            value = compute()
            self.put(key, owner, value)
        return value

    def put(self, key: Hashable, owner: object, value: Any) -> None:
        """Remember ``value`` for ``key`` and ``owner``."""
        if len(self._entries) >= self.size:
            self._entries.clear()
        self._entries[key] = (owner, value)

    def clear(self) -> None:
        """Forget everything."""
        self._entries.clear()

    def __len__(self) -> int:
        return len(self._entries)
