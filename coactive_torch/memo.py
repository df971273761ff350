"""Caches, and the rule they follow: a cache may make a run faster, never change its result.

Every cache of the package is one of these, with an explicit owner and lifetime:

* :class:`OwnedMemo` — bounded, for values computed from a key and an owner object (the
  owner's identity is part of a hit, so keys may hold ``id(owner)``).
* :class:`BoundedCache` — bounded, for the per-scene query caches of the planner (owned by
  a scene context's :class:`~coactive_torch.planning.workspace.PlanningWorkspace`).
* :func:`pure_lru` — ``functools.lru_cache`` for pure functions of their arguments.

Each is a pure function of its key: the value stored is what computing it afresh would
give, whatever the process computed before. A cache keyed by rounded poses therefore
computes from the rounded pose (:func:`quantized`), never from the first requester's exact
one. The caches that outlive a run (process-wide, or owned by a scene context that a
sweep worker keeps for its next runs) are registered in :data:`CACHES`, and
``COACTIVE_TORCH_CACHES=off`` (or :func:`caching`) switches them off (all but the
:func:`pure_lru` ones, which read nothing but their arguments):
``tests/test_determinism.py`` checks that a run gives the same result either way.
"""

from __future__ import annotations

import functools
import os
from collections import OrderedDict
from collections.abc import Callable, Hashable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, TypeVar

import numpy as np

if TYPE_CHECKING:
    import torch

T = TypeVar("T")

KEY_DECIMALS = 5
"""Decimals to which caches of poses round them (10 µm, 10 µrad; :func:`quantized`).

A float32 and a float64 rendering of one pose (≤ 5e-7 apart) usually share a key (a coordinate near
a rounding boundary does not: a miss, never a wrong value), and what is computed from the rounded
pose differs from the exact one's by far less than any tolerance of the planner.
"""

_enabled = os.environ.get("COACTIVE_TORCH_CACHES", "on").strip().lower() not in (
    "off",
    "0",
    "false",
    "no",
)


def caching_enabled() -> bool:
    """Whether the caches of :data:`CACHES` remember anything.

    ``COACTIVE_TORCH_CACHES=off`` turns them off.
    """
    return _enabled


@contextmanager
def caching(enabled: bool) -> Iterator[None]:
    """Switch every registered cache on or off inside the block (what they hold is kept)."""
    global _enabled
    old = _enabled
    _enabled = bool(enabled)
    try:
        yield
    finally:
        _enabled = old


@dataclass(frozen=True)
class CacheInfo:
    """A registered cache.

    Attributes:
        name: ``module.name`` of the cache.
        owner: Whose lifetime it has: ``"process"`` or ``"scene context"``.
        key: What its key holds (so what its value may depend on).
        clear: Forgets everything it holds.
    """

    name: str
    owner: str
    key: str
    clear: Callable[[], None]


CACHES: dict[str, CacheInfo] = {}
"""Every cache that outlives a run, by name (see the module doc)."""


def register(name: str, *, owner: str, key: str, clear: Callable[[], None]) -> None:
    """Record a cache in :data:`CACHES` (``owner``: ``"process"`` or ``"scene context"``)."""
    if owner not in ("process", "scene context"):
        raise ValueError(f"cache {name}: owner must be 'process' or 'scene context', got {owner!r}")
    CACHES[name] = CacheInfo(name, owner, key, clear)


def quantized(x, decimals: int | None = None) -> np.ndarray:
    """``x`` rounded to ``decimals`` as float64, with −0.0 made 0.0.

    The value a rounded cache key stands for.

    A cache keyed by rounded poses must also *compute* from the rounded pose: computed from
    the first requester's exact pose, its value would depend on which of two nearby poses
    came first (a float32 and a float64 rendering of one stop), i.e. on the process's history.
    """
    return (
        np.round(np.asarray(x, dtype=float), KEY_DECIMALS if decimals is None else decimals) + 0.0
    )


def tensor_key(t: torch.Tensor | None) -> tuple | None:
    """A hashable key equal for tensors with the same dtype, shape and bytes (``None`` → ``None``).

    Memos of functions of a tensor's content.
    """
    if t is None:
        return None
    return (str(t.dtype), tuple(t.shape), t.detach().cpu().numpy().tobytes())


class OwnedMemo:
    """Remembers values by key; a hit also needs the same owner object (not just an equal id).

    Keys built from ``id(obj)`` are safe here: the memo holds the owner, so its id cannot be
    reused by another object while the entry lives. Cleared when ``size`` entries are held.
    A named memo is registered in :data:`CACHES` as process-wide.

    Args:
        size: Most entries kept before starting afresh.
        name: ``module.name`` to register under (``None``: a memo owned by an object, not
            registered).
        key: What the key holds (for :data:`CACHES`).
    """

    def __init__(self, size: int, *, name: str | None = None, key: str = "") -> None:
        self.size = int(size)
        self._entries: dict[Hashable, tuple[object, Any]] = {}
        self.registered = name is not None
        if name is not None:
            register(name, owner="process", key=key, clear=self.clear)

    def get(self, key: Hashable, owner: object) -> tuple[bool, Any]:
        """``(True, value)`` if ``key`` was stored for ``owner``, else ``(False, None)``."""
        if self.registered and not _enabled:
            return False, None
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
        if self.registered and not _enabled:
            return
        if len(self._entries) >= self.size:
            self._entries.clear()
        self._entries[key] = (owner, value)

    def clear(self) -> None:
        """Forget everything."""
        self._entries.clear()

    def __len__(self) -> int:
        return len(self._entries)


class BoundedCache:
    """A cache of at most ``size`` entries (least recently used dropped first), off when caching is.

    For the query caches of a scene context's planning workspace: their values are pure
    functions of their keys, so they may serve every run that shares the context.

    Args:
        size: Most entries kept.
    """

    def __init__(self, size: int) -> None:
        self.size = int(size)
        self._entries: OrderedDict[Hashable, Any] = OrderedDict()

    def get(self, key: Hashable) -> Any:
        """The value stored for ``key`` (marked recently used), or ``None``."""
        if not _enabled:
            return None
        value = self._entries.get(key)
        if value is not None:
            self._entries.move_to_end(key)
        return value

    def put(self, key: Hashable, value: Any) -> None:
        """Remember ``value`` (``None`` is not a value: it reads as a miss)."""
        if not _enabled:
            return
        self._entries[key] = value
        self._entries.move_to_end(key)
        while len(self._entries) > self.size:
            self._entries.popitem(last=False)

    def get_or_compute(self, key: Hashable, compute: Callable[[], T]) -> T:
        """The value stored for ``key``, else ``compute()`` (then stored)."""
        value = self.get(key)
        if value is None:
            value = compute()
            self.put(key, value)
        return value

    def clear(self) -> None:
        """Forget everything."""
        self._entries.clear()

    def __iter__(self) -> Iterator[Hashable]:
        return iter(list(self._entries))

    def __len__(self) -> int:
        return len(self._entries)


def pure_lru(
    maxsize: int, *, key: str = "the arguments"
) -> Callable[[Callable[..., T]], Callable[..., T]]:
    """``functools.lru_cache(maxsize)``, registered in :data:`CACHES`, for a pure function.

    The function reads nothing but its (immutable) arguments. Such a memo cannot change a result,
    so it stays on when caching is off (it sits in the parser's inner loop: no extra call layer).
    """

    def decorate(fn: Callable[..., T]) -> Callable[..., T]:
        cached = functools.lru_cache(maxsize=maxsize)(fn)
        register(
            f"{fn.__module__}.{fn.__qualname__}", owner="process", key=key, clear=cached.cache_clear
        )
        return cached

    return decorate
