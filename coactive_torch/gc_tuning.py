"""Tuning Python's cyclic garbage collector for a long training run."""

from __future__ import annotations

import gc
from collections.abc import Iterator
from contextlib import contextmanager

YOUNG_THRESHOLD = 20_000
"""Allocations between young-generation collections (CPython's default is 700)."""
FULL_COLLECT_EVERY = 8
"""With ``stay_frozen``, every this many blocks start by unfreezing everything.

That is, a full collection.
"""

_entries = 0
"""Blocks entered in this process (counts towards the next full collection)."""


@contextmanager
def tuned_collector(
    *,
    young_threshold: int = YOUNG_THRESHOLD,
    stay_frozen: bool = False,
    full_every: int = FULL_COLLECT_EVERY,
) -> Iterator[None]:
    """Run the block with fewer, cheaper cyclic collections; restore the thresholds afterwards.

    A run allocates millions of short-lived objects (chart items, meanings, small tensors)
    while holding large long-lived ones (scenes, planning caches, memos). With CPython's
    defaults the collector spends 5–10 % of a run rescanning the long-lived objects. Inside
    the block, what is alive at its start is frozen (never rescanned) and young collections
    run less often. Reference counting still frees everything that is not in a cycle at
    once; results do not change.

    Args:
        young_threshold: Allocations between young collections inside the block.
        stay_frozen: Keep what was frozen frozen after the block (a sweep worker running
            many runs in a row). The next block's entry then collects only what the
            previous block left behind, not the worker's whole heap (0.05–0.4 s instead of
            0.5–0.9 s per run after a few runs). Cyclic garbage among once-frozen objects
            (≈ 7 700 objects after 5 runs, measured) waits for the next full collection:
            every ``full_every``-th block unfreezes everything first. Without it, everything
            is unfrozen at the end, so nothing outlives the block frozen.
        full_every: See ``stay_frozen``.
    """
    global _entries
    old = gc.get_threshold()
    _entries += 1
    if not stay_frozen or (_entries - 1) % max(1, full_every) == 0:
        gc.unfreeze()
    gc.collect()  # examines only what is not frozen
    gc.freeze()
    gc.set_threshold(young_threshold, old[1], old[2])
    try:
        yield
    finally:
        gc.set_threshold(*old)
        if not stay_frozen:
            gc.unfreeze()
