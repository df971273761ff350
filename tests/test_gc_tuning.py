"""tuned_collector: fewer collections inside the block, CPython's settings restored after it."""

import gc

from coactive_torch.gc_tuning import tuned_collector


def test_gc_is_tuned_inside_and_restored_after():
    before = gc.get_threshold()
    keep = [[i] for i in range(1000)]  # long-lived objects alive when the block starts
    with tuned_collector(young_threshold=12_345):
        assert gc.get_threshold()[0] == 12_345
        assert gc.get_freeze_count() >= len(keep)
        cycle: list = []
        cycle.append(cycle)  # cyclic garbage made inside the block is still collected
        del cycle
        assert gc.collect() >= 1
    assert gc.get_threshold() == before and gc.get_freeze_count() == 0


def test_gc_is_restored_when_the_block_raises():
    before = gc.get_threshold()
    try:
        with tuned_collector():
            raise RuntimeError("boom")
    except RuntimeError:
        pass
    assert gc.get_threshold() == before and gc.get_freeze_count() == 0


class _Node:
    def __init__(self) -> None:
        self.me = self  # a reference cycle: only the cyclic collector frees it


def test_stay_frozen_keeps_objects_frozen_and_frees_their_cycles_at_the_next_full_collection(
    monkeypatch,
):
    import weakref

    import coactive_torch.gc_tuning as gc_tuning

    monkeypatch.setattr(gc_tuning, "_entries", 0)
    before = gc.get_threshold()
    try:
        node = _Node()
        alive = weakref.ref(node)
        with tuned_collector(
            stay_frozen=True, full_every=3
        ):  # entry 1: full collection, then freeze
            del node  # the cycle was alive (frozen) at the start: not collected now
        assert gc.get_threshold() == before and gc.get_freeze_count() > 0
        gc.collect()
        assert alive() is not None
        with tuned_collector(stay_frozen=True, full_every=3):  # entry 2: only the unfrozen part
            pass
        assert alive() is not None
        with tuned_collector(stay_frozen=True, full_every=3):  # entry 3: still not a full one
            pass
        assert alive() is not None
        with tuned_collector(stay_frozen=True, full_every=3):  # entry 4: unfreezes first
            assert alive() is None
    finally:
        gc.unfreeze()
