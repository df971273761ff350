"""Tuning Python's cyclic garbage collector for a long training run."""

from __future__ import annotations

import gc
from collections.abc import Iterator
from contextlib import contextmanager

YOUNG_THRESHOLD = 20_000
"""Allocations between young-generation collections (CPython's default is 700)."""


@contextmanager
def tuned_collector(*, young_threshold: int = YOUNG_THRESHOLD) -> Iterator[None]:
    """Run the block with fewer, cheaper cyclic collections; restore the settings afterwards.

    A run allocates millions of short-lived objects (chart items, meanings, small tensors)
    while holding large long-lived ones (scenes, planning caches, memos). With CPython's
    defaults the collector spends 5–10 % of a run rescanning the long-lived objects. Inside
    the block, what is alive at its start is frozen (never rescanned; unfrozen at the end,
    so nothing leaks across runs) and young collections run less often. Reference counting
    still frees everything that is not in a cycle at once; results do not change.
    """
    old = gc.get_threshold()
    gc.collect()
    gc.freeze()
    gc.set_threshold(young_threshold, old[1], old[2])
    try:
        yield
    finally:
        gc.set_threshold(*old)
        gc.unfreeze()
